//! Loaded Voronoi packings against analytic results: energy conservation of the
//! conservative law, the ledger's dt² convergence, Terzaghi's effective stress, the
//! wetted-sides pressure identity, and the overlap depth's scaling with σ/Y.

use dem_core::{Integrator, NormalLaw, Params, PoreForce, State, StepInput, UpperDrive, step};
use polyclip::pore::{Placed, wetted_lengths};
use polyclip::{ConvexPolygon, Vec2};

use crate::support::{
    SIGMA_PA, conservative_potential, held, settle_packing, settled_packing, shear,
};

/// E_kin + U − W_gravity, with U the conservative law's potential.
fn mechanical_energy(params: &Params, state: &State, reference_chord_m: f64) -> f64 {
    state.kinetic_energy() + conservative_potential(params, state, reference_chord_m)
        - state.ledger().gravity_work_j
}

/// A frictionless, undamped packing under the conservative law, jammed (settled from
/// the loaded packing with the upper block held, then at rest), built once.
fn jammed(l0: f64) -> dem_core::Setup {
    static JAMMED: std::sync::OnceLock<dem_core::Setup> = std::sync::OnceLock::new();
    JAMMED
        .get_or_init(|| {
            let params = conservative(l0, 1e-6, Integrator::Omelyan);
            let mut state = State::new(&params, settled_packing().0.to_setup()).expect("setup");
            let damped = Params {
                global_damping_per_s: 400.0,
                ..params
            };
            crate::support::run(&damped, &mut state, &held(), 30_000);
            state.to_setup()
        })
        .clone()
}

fn conservative(l0: f64, dt: f64, integrator: Integrator) -> Params {
    Params {
        dt_s: dt,
        integrator,
        friction: 0.0,
        restitution: 1.0,
        normal_law: NormalLaw::Conservative {
            reference_chord_m: l0,
        },
        ..Params::default()
    }
}

/// The largest |E − E₀| over 1 ms of the jammed packing set vibrating (every grain at
/// 1 cm/s in a direction of its own), and the initial kinetic energy.
fn energy_error(integrator: Integrator, dt: f64) -> (f64, f64) {
    let l0 = 6e-4;
    let params = conservative(l0, dt, integrator);
    let mut state = State::new(&params, jammed(l0)).expect("setup");
    for i in 0..state.grain_count() {
        let (sin, cos) = (i as f64 * 2.4).sin_cos();
        state
            .set_grain_velocity(i, Vec2::new(cos, sin) * 0.01, 0.0)
            .expect("grain");
    }
    let contacts = state.contacts().count();
    let (kinetic, e0) = (
        state.kinetic_energy(),
        mechanical_energy(&params, &state, l0),
    );
    let mut worst: f64 = 0.0;
    for _ in 0..(1e-3 / dt).round() as usize {
        step(&params, &mut state, &held()).expect("step");
        worst = worst.max((mechanical_energy(&params, &state, l0) - e0).abs());
    }

    // The vibration keeps every contact: the forces are smooth in time.
    assert_eq!(state.contacts().count(), contacts);
    (worst, kinetic)
}

#[test]
fn a_conservative_frictionless_packing_conserves_energy_to_second_order() {
    for integrator in [Integrator::Omelyan, Integrator::VelocityVerlet] {
        let errors: Vec<(f64, f64)> = [1e-6, 5e-7, 2.5e-7, 1.25e-7]
            .iter()
            .map(|&dt| energy_error(integrator, dt))
            .collect();
        let e: Vec<f64> = errors.iter().map(|x| x.0).collect();
        // At least second order: a quarter of the step, a sixteenth of the error (within
        // a margin: the max over a run wanders from one dt to the next).
        assert!(
            e[0] / e[2] > 10.0 && e[1] / e[3] > 10.0,
            "{integrator:?}: {e:?}"
        );
        // And small: velocity Verlet's error on a spring is (ω·dt)²/4 of the oscillation's
        // energy, and ω·dt ≤ 0.7 here.
        assert!(
            e[0] < 0.125 * errors[0].1,
            "{integrator:?}: {e:?} of {} J",
            errors[0].1
        );
    }
    // Omelyan's advantage at equal cost is not asserted here: it holds for smooth forces
    // (the pinched grain in `single`), but in a packing the overlap's area is only C¹ in
    // the positions (its gradient kinks as vertices cross edges), and those events, not
    // the smooth error the optimized scheme shrinks, set the error: measured 0.5× to
    // 1.2× velocity Verlet's at half the step.
}

/// The ledger residual gained over `time_s` of shearing at `dt` with `params`, and the
/// Σ|W| gained, with the exact identities checked on the way.
fn sheared_residual(params: &Params, dt: f64, time_s: f64) -> (f64, f64) {
    let params = Params {
        dt_s: dt,
        ..params.clone()
    };
    let (mut state, load) = settled_packing();
    let r0 = state.energy_residual();
    let w0 = state.ledger().work_scale_j();
    shear(
        &params,
        &mut state,
        0.2,
        load,
        0.0,
        (time_s / dt).round() as usize,
    );
    let l = *state.ledger();
    // Tangential work = −(Δ spring energy + heat), exactly, and the dampers' work is heat.
    let tangential = l.tangential_work_j
        + (l.spring_energy_j - l.spring_energy_start_j)
        + l.slip_heat_j
        + l.tangential_damping_heat_j;
    assert!(tangential.abs() < 1e-12 * l.work_scale_j(), "{tangential}");
    assert_eq!(l.normal_damping_work_j, -l.normal_damping_heat_j);
    (state.energy_residual() - r0, l.work_scale_j() - w0)
}

#[test]
fn the_ledger_residual_converges_as_dt_squared_in_a_sheared_packing() {
    // Without the dampers the forces vary smoothly between contact events and the
    // residual is the integrator's second-order error.
    let undamped = Params {
        restitution: 1.0,
        ..Params::default()
    };
    let residuals: Vec<f64> = [1e-6, 5e-7, 2.5e-7]
        .iter()
        .map(|&dt| sheared_residual(&undamped, dt, 5e-4).0)
        .collect();
    for w in residuals.windows(2) {
        let ratio = w[0] / w[1];
        assert!(2.8 < ratio && ratio < 5.5, "residuals {residuals:?}");
    }
    // With the dampers (the default) the residual is some 1e-8 of Σ|W| at every dt, with
    // a first-order floor: a damper 2ζ·√(m_eff·k_n) switches on at its full value when
    // two edges meet flat (the chord, hence k_n, is finite at once), a jump in force
    // that a splitting scheme integrates to first order. Recorded, not hidden.
    for dt in [1e-6, 5e-7, 2.5e-7] {
        let (residual, scale) = sheared_residual(&Params::default(), dt, 5e-4);
        assert!(
            residual.abs() < 1e-7 * scale,
            "dt {dt}: {residual} J of {scale} J"
        );
    }
}

#[test]
fn the_ledger_closes_to_a_part_in_a_thousand_over_a_sheared_run() {
    let (residual, scale) = sheared_residual(&Params::default(), 1e-6, 0.02);
    assert!(
        residual.abs() <= 1e-3 * scale,
        "residual {residual} J of Σ|W| = {scale} J"
    );
}

#[test]
fn a_uniform_excess_pressure_acts_as_terzaghi_says() {
    // Under (σ, Δp) the skeleton carries what it carries under (σ − Δp, 0): the lift on
    // the block is Δp·L·h, the only pressure force of the Terzaghi reading.
    let params = Params::default();
    let dp = 0.5 * SIGMA_PA;
    let (settled, load) = settled_packing();
    let lift = dp * settled.period_m() * params.thickness_m;
    // Step for step, the two runs are the same motion (to rounding, before chaos
    // amplifies the different order of the sums).
    let n = 4000;
    let with_pressure = shear(&params, &mut settled.clone(), 0.1, load, dp, n);
    let effective = shear(&params, &mut settled.clone(), 0.1, load - lift, 0.0, n);
    assert!(
        (with_pressure - effective).abs() <= 1e-9 * effective.abs(),
        "{with_pressure} N vs {effective} N"
    );
    // Over a longer shear (the block unloads on its own slow time scale) the pressure
    // softens the band: half the effective stress, far less shear resistance.
    let n = 40_000;
    let with_pressure = shear(&params, &mut settled.clone(), 0.1, load, dp, n);
    let dry = shear(&params, &mut settled.clone(), 0.1, load, 0.0, n);
    assert!(
        with_pressure < 0.75 * dry,
        "{with_pressure} N vs {dry} N dry"
    );
}

#[test]
fn wetted_sides_pressure_is_the_pressure_on_the_sides_outside_every_overlap() {
    // The uniform-pressure identity: with the wetted-sides reading, the engine's pull
    // p·h·|S| across each contact is exactly the pressure on each grain's wetted sides,
    // −p·h·Σ wetted_k·n_k, computed independently from polyclip's wetted lengths.
    let params = Params {
        pore_force: PoreForce::WettedSides,
        ..Params::default()
    };
    let (mut state, load) = settled_packing();
    let p = 1e6;
    // One evaluation with the new reading (its pulls are set at every evaluation).
    let input = StepInput {
        excess_pressure_pa: p,
        upper: UpperDrive::Sheared {
            velocity_x_m_s: 0.0,
            normal_load_n: -load,
        },
    };
    step(&params, &mut state, &input).expect("step");
    let polygons: Vec<(ConvexPolygon, bool)> = state
        .polygons()
        .map(|(poly, kind)| (poly.clone(), kind == dem_core::BodyKind::Grain))
        .collect();
    let period = state.period_m();
    let others = |i: usize| -> Vec<Placed<'_>> {
        let mut v = Vec::new();
        for (j, (poly, _)) in polygons.iter().enumerate() {
            for k in [-1.0, 0.0, 1.0] {
                if j != i || k != 0.0 {
                    v.push(Placed {
                        polygon: poly,
                        shift: Vec2::new(k * period, 0.0),
                    });
                }
            }
        }
        v
    };
    let scale = p * params.thickness_m * 1e-3;
    let mut checked = 0;
    let mut wetted = Vec::new();
    for (i, (polygon, _)) in polygons.iter().enumerate().take(state.grain_count()) {
        wetted_lengths(polygon, &others(i), &mut wetted);
        let vertices = polygon.vertices();
        let mut expected = Vec2::ZERO;
        for (k, &len) in wetted.iter().enumerate() {
            let edge = vertices[(k + 1) % vertices.len()] - vertices[k];
            // Outward normal of a counter-clockwise side: the edge turned clockwise.
            let outward = Vec2::new(edge.y, -edge.x) / edge.length();
            expected -= outward * (p * params.thickness_m * len);
        }
        let engine = state.pressure_force(&params, i, p);
        // Exact while no side is dried by two overlapping neighbours (a triple overlap).
        assert!(
            (engine - expected).length() < 1e-9 * scale,
            "grain {i}: {engine:?} vs {expected:?}"
        );
        checked += 1;
    }
    assert_eq!(checked, state.grain_count());
}

#[test]
fn the_mean_overlap_depth_scales_with_sigma_over_y() {
    let depth = |sigma: f64, young: f64| {
        let params = Params {
            young_modulus_pa: young,
            ..Params::default()
        };
        let (state, _) = settle_packing(&params, 4, 12, sigma);
        let (sum, n) = state
            .contacts()
            .fold((0.0, 0), |(s, n), c| (s + c.area_m2 / c.chord_m, n + 1));
        sum / f64::from(n)
    };
    let base = depth(SIGMA_PA, 160e6);
    let double_load = depth(2.0 * SIGMA_PA, 160e6);
    let double_modulus = depth(SIGMA_PA, 320e6);
    // Linear in σ/Y: twice the load, twice the depth; twice the modulus, half.
    assert!(
        (double_load / base - 2.0).abs() < 0.2,
        "{double_load} vs {base}"
    );
    assert!(
        (double_modulus / base - 0.5).abs() < 0.05,
        "{double_modulus} vs {base}"
    );
    // Its size: about 1.5 % of the cell at 4 MPa and 160 MPa (DESIGN.md: "about 2 % of a
    // side").
    assert!(1e-5 < base && base < 3e-5, "{base}");
}

#[test]
fn the_pore_area_is_the_strip_less_the_union_of_the_bodies() {
    // The engine's pore area (strip between the backs, less every area, plus every
    // contact's overlap) against polyclip's independent inclusion–exclusion over all
    // pairs and periodic images.
    let (mut state, load) = settled_packing();
    shear(&Params::default(), &mut state, 0.2, load, 0.0, 2000);
    let polygons: Vec<ConvexPolygon> = state.polygons().map(|(p, _)| p.clone()).collect();
    let setup = state.to_setup();
    let strip = polyclip::pore::Strip {
        width: state.period_m(),
        y_min: setup.lower_back_y_m,
        y_max: setup.upper_back_y_m,
    };
    let reference = polyclip::pore::pore_area(&strip, &polygons);
    let engine = state.pore_area_m2();
    assert!(
        (engine - reference).abs() < 1e-9 * reference,
        "{engine} vs {reference}"
    );
    // The (translational, rotational) split adds up.
    let (translational, rotational) = state.kinetic_energy_parts();
    assert!(
        (translational + rotational - state.kinetic_energy()).abs()
            <= 1e-12 * state.kinetic_energy()
    );
    assert!(rotational > 0.0 && translational > rotational);
}
