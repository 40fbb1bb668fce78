//! Single grains against analytic mechanics: resting on the floor, sliding down and
//! sticking on a frictional slope, a head-on collision, and a harmonic oscillator.

use dem_core::{Integrator, NormalLaw, OMELYAN_LAMBDA, Params, State, TangentialLaw, step};
use polyclip::{ConvexPolygon, Vec2};

use crate::support::{conservative_potential, flat_setup, held, rectangle, run, square};

const D: f64 = 1e-3;

/// A settled flat block (3 cells long, half a cell high) on a floor of squares, in a
/// strip of 16 cells. A flat block keeps its contacts spread over several floor
/// squares; a square grain rocks on its corners as it crosses the floor's seams (see
/// the test below).
fn resting_block(params: &Params) -> State {
    let block = rectangle(4.5 * D, D, 3.0 * D, 0.5 * D);
    let setup = flat_setup(16, D, 10.0 * D, vec![block], 1.0);
    let mut state = State::new(params, setup).expect("setup");
    let settling = Params {
        global_damping_per_s: 2000.0,
        ..params.clone()
    };
    run(&settling, &mut state, &held(), 10_000);
    state
}

#[test]
fn a_grain_resting_on_the_floor_carries_its_weight() {
    // A Voronoi-like pentagon, resting on two floor squares.
    let pentagon = ConvexPolygon::new(vec![
        Vec2::new(4.2e-3, 1.0e-3),
        Vec2::new(5.1e-3, 1.0e-3),
        Vec2::new(5.4e-3, 1.6e-3),
        Vec2::new(4.7e-3, 2.0e-3),
        Vec2::new(4.0e-3, 1.5e-3),
    ])
    .expect("convex");
    let params = Params {
        global_damping_per_s: 1000.0,
        ..Params::default()
    };
    let setup = flat_setup(16, D, 10.0 * D, vec![pentagon], 1.0);
    let mut state = State::new(&params, setup).expect("setup");
    run(&params, &mut state, &held(), 20_000);
    let weight = state.grains()[0].mass_kg * params.gravity_m_s2;
    let carried = state.contact_force(0);
    // Static balance: the contacts carry the weight, with no net sideways force.
    assert!(
        (carried.y - weight).abs() < 1e-9 * weight,
        "{} vs {weight}",
        carried.y
    );
    assert!(carried.x.abs() < 1e-9 * weight, "{}", carried.x);
    assert!(state.grains()[0].angular_velocity.abs() < 1e-9);
    // And Eq. 3 holds contact by contact: F = Y·h·A/L_c.
    for c in state.contacts() {
        let expected =
            params.young_modulus_pa * params.thickness_m * c.area_m2 / c.characteristic_length_m;
        assert!((c.elastic_force_n - expected).abs() <= 1e-12 * expected);
    }
}

/// The acceleration along the slope over the last 20 ms of 30 ms at slope `delta`.
fn acceleration(params: &Params, state: &mut State) -> f64 {
    run(params, state, &held(), 10_000);
    let (t0, v0) = (state.time_s(), state.grains()[0].velocity.x);
    run(params, state, &held(), 20_000);
    let (t1, v1) = (state.time_s(), state.grains()[0].velocity.x);
    (v1 - v0) / (t1 - t0)
}

#[test]
fn a_block_slides_down_a_steep_frictional_slope_at_g_sin_minus_mu_cos() {
    let params = Params::default();
    let slope = 30f64.to_radians();
    let tilted = Params {
        slope_rad: slope,
        ..params.clone()
    };
    let expected = params.gravity_m_s2 * (slope.sin() - params.friction * slope.cos());
    assert!((expected - 0.657).abs() < 5e-4, "{expected}");
    let a = acceleration(&tilted, &mut resting_block(&params));
    assert!(
        (a - expected).abs() < 0.01 * expected,
        "a = {a}, expected {expected}"
    );
    // Eq. 4 read as pure sliding gives the same, once the block slides much faster than
    // the regularization speed.
    let sliding = Params {
        tangential_law: TangentialLaw::Sliding {
            regularization_m_s: 1e-5,
        },
        ..tilted.clone()
    };
    let a = acceleration(&sliding, &mut resting_block(&params));
    assert!(
        (a - expected).abs() < 0.01 * expected,
        "sliding law: a = {a}, expected {expected}"
    );

    // A square grain rocks on its corners as it crosses the floor's seams; the dampers
    // then carry part of its weight, which the friction cap (on the elastic force) does
    // not see, and it slides about 3 % faster. Asserted as the known behaviour of the
    // law, not hidden: a change here is worth a look.
    let setup = flat_setup(16, D, 10.0 * D, vec![square(4.5 * D, D, D)], 1.0);
    let mut state = State::new(&params, setup).expect("setup");
    let settling = Params {
        global_damping_per_s: 2000.0,
        ..params.clone()
    };
    run(&settling, &mut state, &held(), 10_000);
    let a_square = acceleration(&tilted, &mut state);
    assert!(
        1.01 * expected < a_square && a_square < 1.06 * expected,
        "square: a = {a_square}"
    );
}

#[test]
fn a_block_on_a_gentle_slope_stays_put_without_creep() {
    // Tilt slowly to 20° (tan 20° = 0.36 < μ = 0.5) over 20 ms, then hold twice 20 ms.
    let slope = 20f64.to_radians();
    for dt in [1e-6, 5e-7, 2.5e-7] {
        let params = Params {
            dt_s: dt,
            ..Params::default()
        };
        let mut state = resting_block(&Params::default());
        let x = |s: &State| s.grains()[0].unwrapped_position(s.period_m()).x;
        let x_start = x(&state);
        let ramp = (0.02 / dt) as usize;
        for k in 0..ramp {
            let fraction = (k + 1) as f64 / ramp as f64;
            step(
                &Params {
                    slope_rad: slope * fraction,
                    ..params.clone()
                },
                &mut state,
                &held(),
            )
            .expect("step");
        }
        let tilted = Params {
            slope_rad: slope,
            ..params.clone()
        };
        run(&tilted, &mut state, &held(), ramp);
        let x_held = x(&state);
        run(&tilted, &mut state, &held(), ramp);
        let creep = x(&state) - x_held;
        // The stretch is the springs' elastic one, m·g·sin δ/Σk_t, Σk_t = κ·Y·h·Σ|S|/L_c
        // over the contacts (the law, evaluated independently of the engine's sum).
        let k_t: f64 = state
            .contacts()
            .map(|c| {
                params.tangential_stiffness_ratio
                    * params.young_modulus_pa
                    * params.thickness_m
                    * c.chord_m
                    / c.characteristic_length_m
            })
            .sum();
        let elastic = state.grains()[0].mass_kg * params.gravity_m_s2 * slope.sin() / k_t;
        let stretch = x_held - x_start;
        assert!(
            (stretch - elastic).abs() < 0.1 * elastic,
            "dt {dt}: {stretch} vs {elastic}"
        );
        // Held, the spring does not creep at all: not a bounded drift, none.
        assert!(creep.abs() <= 1e-6 * elastic, "dt {dt}: creep {creep} m");
    }
}

#[test]
fn a_head_on_collision_conserves_momentum_and_has_the_set_restitution() {
    for restitution in [0.3, 0.5, 0.9] {
        let params = Params {
            dt_s: 1e-8,
            gravity_m_s2: 0.0,
            restitution,
            ..Params::default()
        };
        let grains = vec![square(2.0 * D, 5.0 * D, D), square(3.01 * D, 5.0 * D, D)];
        let setup = flat_setup(16, D, 10.0 * D, grains, 1.0);
        let mut state = State::new(&params, setup).expect("setup");
        let v = 0.1;
        state
            .set_grain_velocity(0, Vec2::new(v, 0.0), 0.0)
            .expect("grain 0");
        state
            .set_grain_velocity(1, Vec2::new(-v, 0.0), 0.0)
            .expect("grain 1");
        let momentum = |s: &State| {
            s.grains()
                .iter()
                .map(|g| g.velocity * g.mass_kg)
                .fold(Vec2::ZERO, |a, b| a + b)
        };
        let p0 = momentum(&state);
        let mut touched = false;
        for _ in 0..20_000 {
            step(&params, &mut state, &held()).expect("step");
            let n = state.contacts().count();
            touched |= n > 0;
            if touched && n == 0 {
                break;
            }
        }
        assert!(touched);
        let p1 = momentum(&state);
        assert!(
            (p1 - p0).length() < 1e-12 * state.grains()[0].mass_kg * v,
            "{p0:?} → {p1:?}"
        );
        let g = state.grains();
        let e = (g[1].velocity.x - g[0].velocity.x) / (2.0 * v);
        assert!(
            (e - restitution).abs() < 0.01 * restitution,
            "e = {e}, set {restitution}"
        );
    }
}

/// The largest relative energy error of a splitting scheme's own map on the harmonic
/// oscillator x'' = −ω²x over `n` steps from (x, v) = (0, 1): what the integrator alone
/// does, computed here independently of the engine.
fn map_energy_error(integrator: Integrator, omega_dt: f64, n: usize) -> f64 {
    let stages: &[(f64, f64)] = match integrator {
        Integrator::Omelyan => &[
            (OMELYAN_LAMBDA, 0.5),
            (1.0 - 2.0 * OMELYAN_LAMBDA, 0.5),
            (OMELYAN_LAMBDA, 0.0),
        ],
        Integrator::VelocityVerlet => &[(0.5, 1.0), (0.5, 0.0)],
    };
    let (mut x, mut v, mut worst) = (0.0f64, 1.0f64, 0.0f64);
    for _ in 0..n {
        for &(kick, drift) in stages {
            v -= kick * omega_dt * x;
            x += drift * omega_dt * v;
        }
        worst = worst.max((0.5 * (v * v + x * x) - 0.5).abs() / 0.5);
    }
    worst
}

#[test]
fn a_grain_pinched_between_the_faces_is_the_integrators_harmonic_oscillator() {
    // Under the conservative law two aligned squares overlapping by δ are a linear
    // spring, F = Y·h·(d·δ)·d/(L_c·ℓ₀). A square pinched between the two faces (held)
    // oscillates on two of them: ω² = 2·Y·h·d²/(L_c·ℓ₀·m), L_c = r = d/√π.
    let (l0, delta) = (1e-3, 2e-5);
    let setup = flat_setup(
        16,
        D,
        2.0 * D - 2.0 * delta,
        vec![square(4.0 * D, D - delta, D)],
        1.0,
    );
    let energy_error = |integrator: Integrator, dt: f64| {
        let params = Params {
            dt_s: dt,
            integrator,
            friction: 0.0,
            restitution: 1.0,
            gravity_m_s2: 0.0,
            normal_law: NormalLaw::Conservative {
                reference_chord_m: l0,
            },
            ..Params::default()
        };
        let mut state = State::new(&params, setup.clone()).expect("setup");
        state
            .set_grain_velocity(0, Vec2::new(0.0, 1.0), 0.0)
            .expect("grain");
        let energy = |s: &State| s.kinetic_energy() + conservative_potential(&params, s, l0);
        // The oscillation's energy is the kick's; the static compression holds more.
        let (e0, oscillation) = (energy(&state), state.kinetic_energy());
        let n = (1e-3 / dt).round() as usize;
        let mut worst: f64 = 0.0;
        for _ in 0..n {
            step(&params, &mut state, &held()).expect("step");
            worst = worst.max((energy(&state) - e0).abs());
            assert_eq!(state.contacts().count(), 2);
        }
        let mass = state.grains()[0].mass_kg;
        let radius = D / std::f64::consts::PI.sqrt();
        let k = 2.0 * params.young_modulus_pa * params.thickness_m * D * D / (radius * l0);
        (worst / oscillation, (k / mass).sqrt() * dt, n)
    };
    let mut errors = Vec::new();
    for integrator in [Integrator::Omelyan, Integrator::VelocityVerlet] {
        for dt in [1e-6, 5e-7, 2.5e-7] {
            let (engine, omega_dt, n) = energy_error(integrator, dt);
            let map = map_energy_error(integrator, omega_dt, n);
            // The engine's energy error is the scheme's, to a few per cent (the law's
            // rounding and the grain's tiny sideways motion aside).
            assert!(
                (engine / map - 1.0).abs() < 0.05,
                "{integrator:?} dt {dt}: {engine} vs {map}"
            );
            errors.push(engine);
        }
    }
    // Velocity Verlet: second order, (ω·dt)²/4.
    assert!((errors[3] / errors[4] - 4.0).abs() < 0.3 && (errors[4] / errors[5] - 4.0).abs() < 0.3);
    // At equal cost Omelyan's error is far below velocity Verlet's at half the step.
    assert!(
        errors[0] < 0.05 * errors[4] && errors[1] < 0.05 * errors[5],
        "{errors:?}"
    );
}
