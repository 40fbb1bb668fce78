//! Shared builders for the engine's tests.

use dem_core::{Params, Setup, State, StepInput, UpperDrive};
use polyclip::{ConvexPolygon, Vec2};

/// An axis-aligned square of side `d` with its lower-left corner at (x, y).
pub(crate) fn square(x: f64, y: f64, d: f64) -> ConvexPolygon {
    rectangle(x, y, d, d)
}

/// An axis-aligned rectangle `width × height` with its lower-left corner at (x, y).
pub(crate) fn rectangle(x: f64, y: f64, width: f64, height: f64) -> ConvexPolygon {
    ConvexPolygon::new(vec![
        Vec2::new(x, y),
        Vec2::new(x + width, y),
        Vec2::new(x + width, y + height),
        Vec2::new(x, y + height),
    ])
    .expect("a rectangle is convex")
}

/// The conservative law's potential U = Σ Y·h·A²/(2·L_c·ℓ₀) over the contacts, computed
/// from their areas independently of the engine's ledger (J).
pub(crate) fn conservative_potential(
    params: &Params,
    state: &State,
    reference_chord_m: f64,
) -> f64 {
    state
        .contacts()
        .map(|c| {
            params.young_modulus_pa * params.thickness_m * c.area_m2 * c.area_m2
                / (2.0 * c.characteristic_length_m * reference_chord_m)
        })
        .sum()
}

/// A row of `n` squares of side `d` from x = 0 at height y.
pub(crate) fn row(n: usize, y: f64, d: f64) -> Vec<ConvexPolygon> {
    (0..n).map(|i| square(i as f64 * d, y, d)).collect()
}

/// A strip of period `n·d` with flat square-row faces at y ∈ [0, d] and
/// [top, top + d], holding `grains`.
pub(crate) fn flat_setup(
    n: usize,
    d: f64,
    top: f64,
    grains: Vec<ConvexPolygon>,
    upper_mass_kg: f64,
) -> Setup {
    Setup {
        period_m: n as f64 * d,
        grains,
        lower_face: row(n, 0.0, d),
        lower_back_y_m: 0.0,
        upper_face: row(n, top, d),
        upper_back_y_m: top + d,
        upper_mass_kg,
    }
}

/// An input holding the upper block still, at zero excess pressure.
pub(crate) fn held() -> StepInput {
    StepInput {
        excess_pressure_pa: 0.0,
        upper: UpperDrive::Driven {
            velocity_m_s: Vec2::ZERO,
        },
    }
}

/// Runs `n` steps with the same input.
pub(crate) fn run(params: &Params, state: &mut State, input: &StepInput, n: usize) {
    for _ in 0..n {
        dem_core::step(params, state, input).expect("step");
    }
}

/// The band's normal stress in the packing tests (Pa): the paper's 4 MPa.
pub(crate) const SIGMA_PA: f64 = 4e6;

/// A 4 × 12 Voronoi packing (seed 1, jitter 0.5, shrink 0.9) settled under 4 MPa with
/// the default parameters, built once per test binary, with its normal load (N).
pub(crate) fn settled_packing() -> (State, f64) {
    static PACKING: std::sync::OnceLock<(State, f64)> = std::sync::OnceLock::new();
    PACKING
        .get_or_init(|| settle_packing(&Params::default(), 4, 12, SIGMA_PA))
        .clone()
}

/// A `layers × columns` packing settled under `sigma_pa` with `params`.
pub(crate) fn settle_packing(
    params: &Params,
    layers: usize,
    columns: usize,
    sigma_pa: f64,
) -> (State, f64) {
    let setup = crate::packing::voronoi_setup(params, layers, columns, 1, 0.5, 0.9, sigma_pa);
    let load = crate::packing::load_n(params, &setup, sigma_pa);
    let mut state = State::new(params, setup).expect("packing setup");
    let steps = crate::packing::settle(params, &mut state, load, 300_000);
    assert!(steps < 300_000, "the packing did not settle");
    (state, load)
}

/// Shears the upper block at `speed` under `normal_load_n` (pointing down) and excess
/// pressure `p`, for `n` steps; returns the mean shear force of the grains on the block
/// over the last half of the steps (N).
pub(crate) fn shear(
    params: &Params,
    state: &mut State,
    speed: f64,
    normal_load_n: f64,
    p: f64,
    n: usize,
) -> f64 {
    let input = StepInput {
        excess_pressure_pa: p,
        upper: UpperDrive::Sheared {
            velocity_x_m_s: speed,
            normal_load_n: -normal_load_n,
        },
    };
    let mut sum = 0.0;
    for k in 0..n {
        let report = dem_core::step(params, state, &input).expect("shear step");
        if k >= n / 2 {
            sum += report.upper_contact_force_n.x;
        }
    }
    -sum / (n - n / 2) as f64
}
