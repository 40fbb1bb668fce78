//! Voronoi packings for the engine's tests and benchmarks: grains between two face rows
//! of the same tessellation, the upper block lowered onto them and loaded.
//!
//! Shared by `tests/it` and `benches/step.rs` through `#[path]`.

use dem_core::{Params, Setup, State, StepInput, UpperDrive, step};
use polyclip::{ConvexPolygon, Vec2};
use voronoi::{Lattice, Strip, TessellationConfig, tessellate};

/// The cell size of the packings (m), the paper's 1 mm.
pub(crate) const CELL_M: f64 = 1e-3;

/// A `layers × columns` band of Voronoi grains (seeds jittered on a square lattice,
/// cells shrunk by `shrink` about their centroids), between the face rows below and
/// above it (one more row each, unshrunk), with the upper block's mass `σ·L·h/g`.
pub(crate) fn voronoi_setup(
    params: &Params,
    layers: usize,
    columns: usize,
    seed: u64,
    jitter: f64,
    shrink: f64,
    sigma_pa: f64,
) -> Setup {
    let strip = Strip {
        rows: layers + 2,
        columns,
        cell_size_m: CELL_M,
        lattice: Lattice::Square,
    };
    let config = TessellationConfig {
        strip,
        jitter,
        seed,
        lloyd_iterations: 0,
    };
    let tessellation = tessellate(&config).expect("a valid tessellation");
    let top = (layers + 2) as f64 * CELL_M;
    let (mut grains, mut lower, mut upper) = (Vec::new(), Vec::new(), Vec::new());
    for cell in tessellation.cells() {
        let y = cell.seed().y;
        if y < CELL_M {
            lower.push(cell.polygon().clone());
        } else if y > top - CELL_M {
            upper.push(cell.polygon().clone());
        } else {
            grains.push(cell.polygon().scaled(shrink).expect("a positive shrink"));
        }
    }
    let period = columns as f64 * CELL_M;
    Setup {
        period_m: period,
        grains,
        lower_face: lower,
        lower_back_y_m: 0.0,
        upper_face: upper,
        upper_back_y_m: top,
        upper_mass_kg: sigma_pa * period * params.thickness_m / params.gravity_m_s2,
    }
}

/// The normal load `σ·L·h` on a setup's upper block (N).
pub(crate) fn load_n(params: &Params, setup: &Setup, sigma_pa: f64) -> f64 {
    sigma_pa * setup.period_m * params.thickness_m
}

/// Lowers the upper block at 0.2 m/s until the grains carry `load`, then lets it rest
/// on them under the load (its x held), with a global damping of 400/s (about critical for the block on the band), until the kinetic energy is
/// below `1e-9·load·d` J (d the cell size) or `max_steps` have passed. Returns the
/// steps taken.
pub(crate) fn settle(params: &Params, state: &mut State, load: f64, max_steps: usize) -> usize {
    let damped = Params {
        global_damping_per_s: 400.0,
        ..params.clone()
    };
    let lower = StepInput {
        excess_pressure_pa: 0.0,
        upper: UpperDrive::Driven {
            velocity_m_s: Vec2::new(0.0, -0.2),
        },
    };
    let mut steps = 0;
    while steps < max_steps {
        let report = step(&damped, state, &lower).expect("lowering step");
        steps += 1;
        if report.upper_contact_force_n.y >= load {
            break;
        }
    }
    let rest = StepInput {
        excess_pressure_pa: 0.0,
        upper: UpperDrive::Sheared {
            velocity_x_m_s: 0.0,
            normal_load_n: -load,
        },
    };
    let tolerance = 1e-9 * load * CELL_M;
    while steps < max_steps {
        for _ in 0..100 {
            step(&damped, state, &rest).expect("settling step");
        }
        steps += 100;
        let block = state.upper_block();
        if state.grain_kinetic_energy() + block.kinetic_energy() < tolerance {
            break;
        }
    }
    steps
}

/// A convex polygon's copy moved by `offset`.
pub(crate) fn moved(polygon: &ConvexPolygon, offset: Vec2) -> ConvexPolygon {
    polygon.translated(offset)
}
