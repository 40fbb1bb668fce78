//! dem-core's benchmarks: one step (the optimized Verlet, two force evaluations) of a
//! settled 10 × 30 Voronoi packing under σ = 4 MPa, and of 100 × 300 and 300 × 990
//! packings tiled from it (`support/tiling.rs`), on one thread and on two. The
//! throughput is in polygons (grains and face polygons), so criterion's elements/s are
//! polygon-steps per second.
//!
//! The 10 × 30 packing is settled once (about 62 000 steps, 20 s); the tiled packings
//! are built the first time a benchmark of theirs runs, so a filtered run
//! (`cargo bench -p dem-core --bench step -- step/1thread/10x30`) builds only what it
//! steps.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, SamplingMode, Throughput, criterion_group, criterion_main};
use dem_core::{BodyKind, Params, Setup, State, StepInput, UpperDrive, step};
use rayon::{ThreadPool, ThreadPoolBuilder};

#[path = "support/packing.rs"]
mod packing;
#[path = "support/tiling.rs"]
mod tiling;

/// The normal stress on the packings (Pa).
const SIGMA_PA: f64 = 4e6;

/// A packing to bench: its name, the copies of the settled 10 × 30 packing across and
/// up (none for the settled packing itself), the thread counts, and the sampling.
struct Size {
    name: &'static str,
    copies: Option<(usize, usize)>,
    threads: &'static [usize],
    sample_size: usize,
    measurement: Duration,
}

const SIZES: [Size; 3] = [
    Size {
        name: "10x30",
        copies: None,
        threads: &[1, 2],
        sample_size: 20,
        measurement: Duration::from_secs(5),
    },
    Size {
        name: "100x300",
        copies: Some((10, 10)),
        threads: &[1, 2],
        sample_size: 10,
        measurement: Duration::from_secs(5),
    },
    // 1000 columns are not a whole number of 30-column copies: 33 copies make 990.
    Size {
        name: "300x990",
        copies: Some((33, 30)),
        threads: &[1, 2],
        sample_size: 10,
        measurement: Duration::from_secs(10),
    },
];

fn steps(c: &mut Criterion) {
    let params = Params::default();
    let setup = packing::voronoi_setup(&params, 10, 30, 1, 0.5, 0.9, SIGMA_PA);
    let load = packing::load_n(&params, &setup, SIGMA_PA);
    let mut settled = State::new(&params, setup).expect("the 10 × 30 setup");
    let started = Instant::now();
    let settling = packing::settle(&params, &mut settled, load, 200_000);
    eprintln!(
        "10x30: settled in {settling} steps ({:.1} s); {} polygons, {} contacts",
        started.elapsed().as_secs_f64(),
        settled.polygons().count(),
        settled.contacts().count(),
    );
    let tile = settled.to_setup();
    let pools: Vec<ThreadPool> = [1, 2]
        .iter()
        .map(|&n| {
            ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .expect("a thread pool")
        })
        .collect();

    let mut group = c.benchmark_group("step");
    for size in &SIZES {
        let (nx, ny) = size.copies.unwrap_or((1, 1));
        group.throughput(Throughput::Elements(
            (nx * ny * tiling::polygon_count(&tile)) as u64,
        ));
        group
            .sample_size(size.sample_size)
            .measurement_time(size.measurement);
        // A step of the large packings takes long enough that criterion's growing
        // iteration counts would overrun: every sample the same.
        group.sampling_mode(if size.copies.is_some() {
            SamplingMode::Flat
        } else {
            SamplingMode::Auto
        });
        // Built on the first benchmark that steps it, then stepped on in place.
        let mut packing: Option<(State, f64)> = None;
        for &threads in size.threads {
            let pool = &pools[threads - 1];
            let label = if threads == 1 { "1thread" } else { "2threads" };
            let id = format!("{label}/{}", size.name);
            let (mut stepped, mut rebuilds) = (0u64, 0u64);
            group.bench_function(&id, |bench| {
                let (state, load) = packing.get_or_insert_with(|| match size.copies {
                    None => (settled.clone(), load),
                    Some((nx, ny)) => tiled(&params, &tile, &settled, nx, ny, size.name),
                });
                let input = StepInput {
                    excess_pressure_pa: 0.0,
                    upper: UpperDrive::Sheared {
                        velocity_x_m_s: 0.0,
                        normal_load_n: -*load,
                    },
                };
                bench.iter_custom(|iters| {
                    pool.install(|| {
                        let start = Instant::now();
                        for _ in 0..iters {
                            let report = step(&params, state, &input).expect("a step");
                            rebuilds += u64::from(report.stability.is_some());
                            black_box(report);
                        }
                        stepped += iters;
                        start.elapsed()
                    })
                });
            });
            if stepped > 0 {
                eprintln!("step/{id}: {stepped} steps, {rebuilds} neighbour-list rebuilds");
            }
        }
    }
    group.finish();
}

/// `nx × ny` copies of the settled packing as a new state, with the load on its upper
/// block, after checking that the copies start with the settled packing's contacts.
fn tiled(
    params: &Params,
    tile: &Setup,
    settled: &State,
    nx: usize,
    ny: usize,
    name: &str,
) -> (State, f64) {
    let started = Instant::now();
    let setup = tiling::tiled(tile, params, nx, ny, SIGMA_PA);
    let load = packing::load_n(params, &setup, SIGMA_PA);
    let state = State::new(params, setup).expect("the tiled setup");
    let largest = |s: &State| s.contacts().map(|c| c.elastic_force_n).fold(0.0, f64::max);
    let (contacts, expected) = (
        state.contacts().count(),
        nx * ny * settled.contacts().count(),
    );
    eprintln!(
        "{name}: {nx} × {ny} copies built in {:.1} s; {} polygons ({} grains), {contacts} \
         contacts ({expected} in the copies), largest elastic force {:.4} N ({:.4} N settled)",
        started.elapsed().as_secs_f64(),
        state.polygons().count(),
        state
            .polygons()
            .filter(|(_, kind)| *kind == BodyKind::Grain)
            .count(),
        largest(&state),
        largest(settled),
    );
    // Copies moved by whole periods and heights overlap as the original did, up to the
    // rounding of the moves: no contact lost or made but a grazing one, no force changed.
    assert!(
        contacts.abs_diff(expected) <= expected / 1000,
        "the copies' contacts differ"
    );
    assert!(
        (largest(&state) - largest(settled)).abs() <= 1e-6 * largest(settled),
        "a force changed"
    );
    (state, load)
}

criterion_group!(benches, steps);
criterion_main!(benches);
