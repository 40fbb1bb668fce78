//! The engine's contracts: the periodic seam, determinism on any number of threads,
//! checkpoints that continue bit-identically, and the stability check.

use dem_core::{DemError, Params, State, StepInput, UpperDrive, a_priori_stability, step};
use polyclip::Vec2;

use crate::support::{flat_setup, held, rectangle, run, settled_packing, shear, square};

const D: f64 = 1e-3;

/// Two overlapping squares with their lower-left corners at x and x + 0.9·d.
fn pair_at(x: f64) -> State {
    let grains = vec![square(x, 4.0 * D, D), square(x + 0.9 * D, 4.3 * D, D)];
    let params = Params {
        gravity_m_s2: 0.0,
        ..Params::default()
    };
    State::new(&params, flat_setup(16, D, 9.0 * D, grains, 1.0)).expect("setup")
}

#[test]
fn a_contact_across_the_seam_is_the_same_as_in_the_interior() {
    let interior = pair_at(5.0 * D);
    let period = interior.period_m();
    // The first square straddles x = L, the second lies past it (its centroid wraps).
    let seam = pair_at(period - 0.95 * D);
    assert_eq!(seam.grains()[1].image, 1);
    let (a, b) = (
        interior.contacts().next().expect("contact"),
        seam.contacts().next().expect("contact"),
    );
    assert_eq!(
        (interior.contacts().count(), seam.contacts().count()),
        (1, 1)
    );
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
    assert!(
        close(a.area_m2, b.area_m2) && close(a.chord_m, b.chord_m),
        "{a:?}\n{b:?}"
    );
    assert!(close(a.elastic_force_n, b.elastic_force_n));
    assert!((a.normal - b.normal).length() < 1e-9);
    for i in 0..2 {
        let (fa, fb) = (interior.contact_force(i), seam.contact_force(i));
        assert!(
            (fa - fb).length() <= 1e-9 * fa.length(),
            "grain {i}: {fa:?} vs {fb:?}"
        );
    }
    // And they move apart the same way.
    let params = Params {
        gravity_m_s2: 0.0,
        ..Params::default()
    };
    let (mut interior, mut seam) = (interior, seam);
    run(&params, &mut interior, &held(), 200);
    run(&params, &mut seam, &held(), 200);
    for i in 0..2 {
        let shift = Vec2::new(period - 0.95 * D - 5.0 * D, 0.0);
        let (pa, pb) = (
            interior.grains()[i].unwrapped_position(period) + shift,
            seam.grains()[i].unwrapped_position(period),
        );
        assert!((pa - pb).length() < 1e-12, "grain {i}: {pa:?} vs {pb:?}");
    }
}

#[test]
fn gravity_work_is_continuous_as_a_grain_crosses_the_seam() {
    let block = rectangle(12.0 * D, D, 3.0 * D, 0.5 * D);
    let params = Params::default();
    let mut state =
        State::new(&params, flat_setup(16, D, 10.0 * D, vec![block], 1.0)).expect("setup");
    run(
        &Params {
            global_damping_per_s: 2000.0,
            ..params.clone()
        },
        &mut state,
        &held(),
        5000,
    );
    let tilted = Params {
        slope_rad: 30f64.to_radians(),
        ..params.clone()
    };
    state
        .set_grain_velocity(0, Vec2::new(0.5, 0.0), 0.0)
        .expect("grain");
    let period = state.period_m();
    let (start, w0) = (
        state.grains()[0].unwrapped_position(period),
        state.ledger().gravity_work_j,
    );
    let weight = tilted.gravity() * state.grains()[0].mass_kg;
    let mut previous = state.ledger().gravity_work_j;
    let mut increments = Vec::new();
    for _ in 0..10_000 {
        step(&tilted, &mut state, &held()).expect("step");
        increments.push(state.ledger().gravity_work_j - previous);
        previous = state.ledger().gravity_work_j;
    }
    // The grain crossed the seam (its centroid went from 13.5 mm to past 16 mm).
    assert_eq!(state.grains()[0].image, 1);
    // The work is the weight times the unwrapped displacement…
    let moved = state.grains()[0].unwrapped_position(period) - start;
    let work = state.ledger().gravity_work_j - w0;
    assert!(
        (work - weight.dot(moved)).abs() <= 1e-9 * work.abs(),
        "{work} vs {}",
        weight.dot(moved)
    );
    // …accumulated without a jump: each step's work differs from the last by far less
    // than a step's work (the grain accelerates smoothly).
    let jump = increments
        .windows(2)
        .map(|w| (w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(
        jump < 1e-2 * increments[0].abs(),
        "largest change {jump} of {}",
        increments[0]
    );
}

#[test]
fn the_upper_block_crosses_the_seam_with_the_ledger_closed() {
    let params = Params::default();
    let (mut state, load) = settled_packing();
    let r0 = state.energy_residual();
    let w0 = state.ledger().work_scale_j();
    // 0.5 m/s for 30 ms: 15 mm, more than the 12 mm period.
    shear(&params, &mut state, 0.5, load, 0.0, 30_000);
    assert_eq!(state.upper_block().image, 1);
    let (residual, scale) = (
        state.energy_residual() - r0,
        state.ledger().work_scale_j() - w0,
    );
    assert!(residual.abs() < 1e-3 * scale, "{residual} J of {scale} J");
}

/// The checkpoint bytes after `steps` of a falling 40 × 110 packing on a pool of
/// `threads`: 4400 grains and some 14 000 candidate pairs, above the size from which the
/// engine's passes split over threads.
fn run_on(threads: usize, steps: usize) -> Vec<u8> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool");
    pool.install(|| {
        let params = Params::default();
        let setup = crate::packing::voronoi_setup(&params, 40, 110, 7, 0.5, 0.9, 4e6);
        let mut state = State::new(&params, setup).expect("setup");
        let input = StepInput {
            excess_pressure_pa: 0.0,
            upper: UpperDrive::Driven {
                velocity_m_s: Vec2::new(0.1, -0.5),
            },
        };
        run(&params, &mut state, &input, steps);
        assert!(state.contacts().count() > 100);
        state.to_checkpoint()
    })
}

#[test]
fn a_run_is_the_same_bits_on_one_two_and_three_threads() {
    let one = run_on(1, 600);
    assert!(one == run_on(2, 600), "two threads differ from one");
    assert!(one == run_on(3, 600), "three threads differ from one");
}

#[test]
fn a_restored_checkpoint_continues_bit_identically() {
    let params = Params::default();
    let (mut state, load) = settled_packing();
    shear(&params, &mut state, 0.2, load, 1e5, 300);
    let bytes = state.to_checkpoint();
    let mut restored = State::from_checkpoint(&bytes).expect("restore");
    assert_eq!(restored.to_checkpoint(), bytes);
    shear(&params, &mut state, 0.2, load, 1e5, 500);
    shear(&params, &mut restored, 0.2, load, 1e5, 500);
    assert_eq!(state.to_checkpoint(), restored.to_checkpoint());
    assert_eq!(
        state.energy_residual().to_bits(),
        restored.energy_residual().to_bits()
    );
}

#[test]
fn a_bad_checkpoint_is_an_error_that_says_why() {
    let (state, _) = settled_packing();
    let bytes = state.to_checkpoint();
    let message = |b: &[u8]| match State::from_checkpoint(b) {
        Err(DemError::Checkpoint(m)) => m,
        other => panic!("expected a checkpoint error, got {other:?}"),
    };
    assert!(message(&bytes[..bytes.len() / 2]).contains("checksum"));
    assert!(message(b"not a checkpoint at all").contains("not a dem-core checkpoint"));
    let mut newer = bytes.clone();
    newer[8] += 1;
    assert!(message(&newer).contains("version 3"));
    let mut longer = bytes.clone();
    longer.push(0);
    assert!(message(&longer).contains("checksum"));
    // Any damage is refused, not resumed wrong: a large number written over any 8 bytes
    // of the state (without the checksum, most such states decode, with a wild value).
    for offset in (20..bytes.len() - 8).step_by(37) {
        let mut damaged = bytes.clone();
        damaged[offset..offset + 8].copy_from_slice(&(u64::MAX / 4).to_le_bytes());
        assert!(message(&damaged).contains("checksum"), "offset {offset}");
    }
}

#[test]
fn a_time_step_above_the_stability_limit_is_refused_with_the_limit() {
    let params = Params {
        dt_s: 4e-6,
        ..Params::default()
    };
    let setup = crate::packing::voronoi_setup(&params, 4, 12, 1, 0.5, 0.9, 4e6);
    match State::new(&params, setup) {
        Err(
            e @ DemError::Unstable {
                limit,
                omega_dt,
                dt_max_s,
                ..
            },
        ) => {
            assert_eq!(limit, 2.55);
            assert!(omega_dt > limit && dt_max_s < 4e-6 && dt_max_s > 1e-6);
            let text = e.to_string();
            assert!(
                text.contains("limit 2.55") && text.contains("use dt ≤"),
                "{text}"
            );
        }
        other => panic!("expected Unstable, got {other:?}"),
    }
    // Velocity Verlet's limit is 2, so a step Omelyan accepts can be refused by it.
    let verlet = Params {
        dt_s: 2.4e-6,
        integrator: dem_core::Integrator::VelocityVerlet,
        ..params
    };
    let setup = crate::packing::voronoi_setup(&verlet, 4, 12, 1, 0.5, 0.9, 4e6);
    let omelyan = Params {
        integrator: dem_core::Integrator::Omelyan,
        ..verlet.clone()
    };
    assert!(State::new(&omelyan, setup.clone()).is_ok());
    assert!(matches!(
        State::new(&verlet, setup),
        Err(DemError::Unstable { limit: 2.0, .. })
    ));
}

#[test]
fn the_papers_table_1_passes_the_stability_check_without_a_warning() {
    // Table 1 (dt = 1e-6 s, Y = 160 MPa, ρ = 3000 kg/m³) on 10 × 30 packings of jitter
    // 0.5: the a-priori bound stays below half the limit for every seed tried.
    let params = Params::default();
    for seed in 1..=5 {
        let setup = crate::packing::voronoi_setup(&params, 10, 30, seed, 0.5, 0.9, 4e6);
        let state = State::new(&params, setup).expect("setup");
        let stability = a_priori_stability(&params, &state);
        assert!(
            !stability.warns(),
            "seed {seed}: ω·dt up to {}",
            stability.omega_dt_max
        );
        assert!(stability.quantile(0.5) < stability.omega_dt_max);
    }
    // The contacts of a settled packing are softer than the bound.
    let (state, _) = settled_packing();
    let bound = a_priori_stability(&params, &state).omega_dt_max;
    let actual = dem_core::contact_stability(&params, &state).omega_dt_max;
    assert!(
        0.3 * bound < actual && actual < bound,
        "{actual} vs {bound}"
    );
}

#[test]
fn bad_setups_and_runaway_grains_are_errors_or_harmless() {
    let params = Params::default();
    // A face polygon as wide as the period cannot be told from its periodic image.
    let mut setup = flat_setup(16, D, 9.0 * D, vec![square(4.0 * D, D, D)], 1.0);
    setup
        .upper_face
        .push(crate::support::rectangle(0.0, 10.0 * D, 9.0 * D, D));
    match State::new(&params, setup) {
        Err(DemError::BadBody { body, reason }) => {
            assert_eq!(body, "upper face polygon 16");
            assert!(reason.contains("half the period"), "{reason}");
        }
        other => panic!("expected BadBody, got {other:?}"),
    }
    // A grain thrown a thousand kilometres up is followed without a grid as tall as its
    // flight.
    let mut state = State::new(
        &params,
        flat_setup(16, D, 9.0 * D, vec![square(4.0 * D, 4.0 * D, D)], 1.0),
    )
    .expect("setup");
    state
        .set_grain_velocity(0, Vec2::new(0.0, 1e12), 0.0)
        .expect("grain");
    run(&params, &mut state, &held(), 3);
    assert!(state.grains()[0].position.y > 1e6);
    assert_eq!(state.contacts().count(), 0);
}
