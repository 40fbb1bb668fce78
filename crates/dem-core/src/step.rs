//! One time step: the integrator's kicks and drifts, the force evaluations between them
//! (broad phase, contacts in parallel, a fixed-order reduction) and the ledger.

use polyclip::Vec2;

use crate::chunks::{PARALLEL_MIN, map_chunks};
use crate::contact::{self, Frame, Laws};
use crate::stability::{Stability, contact_stability};
use crate::state::{BodyForces, BodyKind, Odometry, State};
use crate::{DemError, Integrator, OMELYAN_LAMBDA, Params, broad};

/// What drives the upper block during a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum UpperDrive {
    /// The block moves under its contacts, the pressure and the caller's load.
    Free {
        /// The applied force (N): its weight, ramped and tilted as the protocol wants.
        load_n: Vec2,
    },
    /// The block moves at this velocity, whatever the forces (m/s): held (zero) or
    /// lowered. The work needed to do so is the ledger's drive work.
    Driven {
        /// The prescribed velocity (m/s).
        velocity_m_s: Vec2,
    },
    /// A shear box: the block moves in x at a prescribed velocity and in y under its
    /// contacts, the pressure and the caller's normal load.
    Sheared {
        /// The prescribed velocity in x (m/s).
        velocity_x_m_s: f64,
        /// The applied force in y (N), negative to press the block down.
        normal_load_n: f64,
    },
}

impl UpperDrive {
    /// Which of the block's x and y move under its forces.
    fn freedom(self) -> (bool, bool) {
        match self {
            Self::Free { .. } => (true, true),
            Self::Driven { .. } => (false, false),
            Self::Sheared { .. } => (false, true),
        }
    }

    /// The applied force on the block's free directions (N).
    fn load(self) -> Vec2 {
        match self {
            Self::Free { load_n } => load_n,
            Self::Driven { .. } => Vec2::ZERO,
            Self::Sheared { normal_load_n, .. } => Vec2::new(0.0, normal_load_n),
        }
    }
}

/// The caller's input to one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepInput {
    /// The excess pore pressure p − p0 (Pa), uniform over the band.
    pub excess_pressure_pa: f64,
    /// What drives the upper block.
    pub upper: UpperDrive,
}

/// What one step reports.
#[derive(Clone, Debug, PartialEq)]
pub struct StepReport {
    /// dQ: the heat of the contacts' dissipative forces over the step (J), the water's
    /// heat source.
    pub heat_j: f64,
    /// The pore area between the faces at the end of the step (m²).
    pub pore_area_m2: f64,
    /// The force of the grains' contacts on the upper block (N), averaged over the step
    /// as its kicks weigh it (the step's impulse over dt), pressure not included.
    pub upper_contact_force_n: Vec2,
    /// The number of contacts at the end of the step.
    pub contacts: usize,
    /// The stability of the contacts found after a neighbour-list rebuild in this step
    /// (see [`Stability::warns`]).
    pub stability: Option<Stability>,
}

/// A stage of a splitting scheme, in fractions of the step.
#[derive(Clone, Copy, Debug)]
enum Stage {
    Kick(f64),
    Drift(f64),
    Evaluate,
}

const OMELYAN: [Stage; 7] = [
    Stage::Kick(OMELYAN_LAMBDA),
    Stage::Drift(0.5),
    Stage::Evaluate,
    Stage::Kick(1.0 - 2.0 * OMELYAN_LAMBDA),
    Stage::Drift(0.5),
    Stage::Evaluate,
    Stage::Kick(OMELYAN_LAMBDA),
];

const VELOCITY_VERLET: [Stage; 4] = [
    Stage::Kick(0.5),
    Stage::Drift(1.0),
    Stage::Evaluate,
    Stage::Kick(0.5),
];

/// Advances `state` by one step of `params.dt_s`.
///
/// The last evaluation of a step is reused by the next step's first kick, its pressure
/// forces taken at the new step's pressure (they are linear in it). Velocity-dependent
/// forces use the velocity of the preceding kick.
///
/// # Errors
///
/// [`DemError::Param`] for a bad parameter or input (the state is untouched),
/// [`DemError::Unstable`] when the contacts found at a rebuild make the time step
/// unstable, [`DemError::NonFinite`] if the state blows up. After either of the last two
/// the state is part way through the step: restore a checkpoint to go on.
pub fn step(params: &Params, state: &mut State, input: &StepInput) -> Result<StepReport, DemError> {
    params.validate()?;
    check_input(input)?;
    let laws = Laws::new(params);
    let dt = params.dt_s;
    let upper = state.upper_index();
    let heat_before = state.ledger.heat_j();
    let prescribed = match input.upper {
        UpperDrive::Free { .. } => None,
        UpperDrive::Driven { velocity_m_s } => Some(velocity_m_s),
        UpperDrive::Sheared { velocity_x_m_s, .. } => {
            Some(Vec2::new(velocity_x_m_s, state.bodies[upper].velocity.y))
        }
    };
    if let Some(velocity) = prescribed {
        let block = &mut state.bodies[upper];
        let before = block.kinetic_energy();
        block.velocity = velocity;
        state.ledger.drive_work_j += block.kinetic_energy() - before;
    }
    let stages: &[Stage] = match params.integrator {
        Integrator::Omelyan => &OMELYAN,
        Integrator::VelocityVerlet => &VELOCITY_VERLET,
    };
    let mut impulse = Vec2::ZERO;
    let mut stability = None;
    for &stage in stages {
        match stage {
            Stage::Kick(c) => {
                kick(params, state, input, c * dt);
                impulse += state.forces[upper].contact * c;
            }
            Stage::Drift(c) => drift(params, state, input, c * dt),
            Stage::Evaluate => {
                if let Some(s) = evaluate(params, state, input, laws)? {
                    stability = Some(s);
                }
            }
        }
    }
    state.time_s += dt;
    state.steps += 1;
    if let Some(body) = state.bodies.iter().position(|b| {
        !(b.position.is_finite() && b.velocity.is_finite() && b.angular_velocity.is_finite())
    }) {
        return Err(DemError::NonFinite {
            body,
            step: state.steps,
        });
    }
    Ok(StepReport {
        heat_j: state.ledger.heat_j() - heat_before,
        pore_area_m2: state.pore_area_m2(),
        upper_contact_force_n: impulse,
        contacts: state.touching,
        stability,
    })
}

fn check_input(input: &StepInput) -> Result<(), DemError> {
    let p = input.excess_pressure_pa;
    if !p.is_finite() {
        return Err(DemError::Param {
            field: "excess_pressure_pa",
            value: p,
            allowed: "a finite number",
        });
    }
    let (field, v) = match input.upper {
        UpperDrive::Free { load_n } => ("upper.load_n", load_n),
        UpperDrive::Driven { velocity_m_s } => ("upper.velocity_m_s", velocity_m_s),
        UpperDrive::Sheared {
            velocity_x_m_s,
            normal_load_n,
        } => (
            "upper.velocity_x_m_s or upper.normal_load_n",
            Vec2::new(velocity_x_m_s, normal_load_n),
        ),
    };
    if !v.is_finite() {
        let value = if v.x.is_finite() { v.y } else { v.x };
        return Err(DemError::Param {
            field,
            value,
            allowed: "finite components",
        });
    }
    Ok(())
}

/// The force and torque on body `i` for a kick: the last evaluation's contact, pressure
/// and damping forces at the step's pressure, plus gravity (grains) or the load (the
/// free upper block).
fn kick_force(params: &Params, state: &State, input: &StepInput, i: usize) -> (Vec2, f64) {
    let body = &state.bodies[i];
    let lift = state.lift_unit(params, i);
    let (mut force, torque) = state.forces[i].at_pressure(input.excess_pressure_pa, lift);
    match body.kind {
        BodyKind::Grain => force += params.gravity() * body.mass_kg,
        BodyKind::UpperBlock => force += input.upper.load(),
        BodyKind::LowerBlock => {}
    }
    (force, torque)
}

/// Which of body `i`'s x and y move under its forces.
fn freedom(state: &State, input: &StepInput, i: usize) -> (bool, bool) {
    match state.bodies[i].kind {
        BodyKind::Grain => (true, true),
        BodyKind::LowerBlock => (false, false),
        BodyKind::UpperBlock => input.upper.freedom(),
    }
}

/// The part of `force` along the directions the drive prescribes (the constraint's
/// reaction is its opposite).
fn constrained(force: Vec2, (free_x, free_y): (bool, bool)) -> Vec2 {
    Vec2::new(
        if free_x { 0.0 } else { force.x },
        if free_y { 0.0 } else { force.y },
    )
}

fn kick(params: &Params, state: &mut State, input: &StepInput, h: f64) {
    let n_grains = state.grain_count();
    let g = params.gravity();
    let p = input.excess_pressure_pa;
    let forces = &state.forces;
    map_chunks(&mut state.bodies[..n_grains], |first, chunk| {
        for (body, f) in chunk.iter_mut().zip(&forces[first..]) {
            let (force, torque) = f.at_pressure(p, Vec2::ZERO);
            let force = force + g * body.mass_kg;
            body.velocity += force * (body.inv_mass * h);
            body.angular_velocity += torque * body.inv_inertia * h;
        }
    });
    let upper = state.upper_index();
    let (free_x, free_y) = freedom(state, input, upper);
    if free_x || free_y {
        let (force, _) = kick_force(params, state, input, upper);
        let body = &mut state.bodies[upper];
        let dv = force * (body.inv_mass * h);
        body.velocity += Vec2::new(
            if free_x { dv.x } else { 0.0 },
            if free_y { dv.y } else { 0.0 },
        );
    }
}

fn drift(params: &Params, state: &mut State, input: &StepInput, tau: f64) {
    let g = params.gravity();
    let p = input.excess_pressure_pa;
    let period = state.period_m;
    let n_grains = state.grain_count();
    // Neither the travel nor the odometry is saved: the travel starts at zero, and the
    // odometry is taken at the first drift, from the pose the travel starts at.
    if state.odometry.len() != state.bodies.len() {
        state.odometry = state.odometry_now();
    }
    // The grains, in parallel, each chunk summing its gravity and damping work in order.
    let (forces, odometry) = (&state.forces, &state.odometry);
    let partial = map_chunks(&mut state.bodies[..n_grains], |first, chunk| {
        let (mut gravity, mut damping) = (0.0, 0.0);
        let bodies = chunk
            .iter_mut()
            .zip(&forces[first..])
            .zip(&odometry[first..]);
        for ((body, f), odometry) in bodies {
            let dx = body.velocity * tau;
            let dtheta = body.angular_velocity * tau;
            gravity += body.mass_kg * g.dot(dx);
            damping += 0.5 * (f.damping.dot(dx) + f.damping_torque * dtheta);
            body.drift = (dx, dtheta);
            let (x, wraps) = crate::state::wrap(body.position.x + dx.x, period);
            body.position = Vec2::new(x, body.position.y + dx.y);
            body.image += wraps;
            body.angle += dtheta;
            let step = dx.length() + odometry.arm_m * dtheta.abs();
            body.travel_m = travelled(body.travel_m, step, odometry);
        }
        (gravity, damping)
    });
    let (mut gravity, mut damping) = (0.0, 0.0);
    for (w_g, w_d) in partial {
        gravity += w_g;
        damping += w_d;
    }
    // The lower block never moves; the upper block translates.
    state.bodies[n_grains].drift = (Vec2::ZERO, 0.0);
    let upper = state.upper_index();
    let dx = state.bodies[upper].velocity * tau;
    let f = state.forces[upper];
    let (force, _) = kick_force(params, state, input, upper);
    let lift = state.lift_unit(params, upper);
    let ledger = &mut state.ledger;
    ledger.gravity_work_j += gravity;
    ledger.load_work_j += input.upper.load().dot(dx);
    ledger.pressure_work_j += p * lift.dot(dx);
    ledger.global_damping_work_j += damping + 0.5 * f.damping.dot(dx);
    ledger.drive_work_j -= 0.5 * constrained(force, input.upper.freedom()).dot(dx);
    let body = &mut state.bodies[upper];
    body.drift = (dx, 0.0);
    let (x, wraps) = crate::state::wrap(body.position.x + dx.x, period);
    body.position = Vec2::new(x, body.position.y + dx.y);
    body.image += wraps;
    body.travel_m = travelled(body.travel_m, dx.length(), &state.odometry[upper]);
    state.time_drift_s = tau;
}

/// The rounding allowance of a body's travel, per drift, in units of the magnitudes it
/// multiplies (see [`travelled`]).
pub(crate) const TRAVEL_ROUNDING: f64 = 8.0 * f64::EPSILON;

/// A body's travel after the drift just taken: `travel` before it, `step` the drift's
/// computed bound on its vertices' motion (|dx| + arm·|dθ|; m), `odometry` the body's.
///
/// **Why it is a bound, rounding included.** polyclip's coherence certificates take the
/// travel for a bound without slack on how far the exact copies of the body's shapes (its
/// local polygons moved exactly to the stored position and angle, which the world
/// polygons lie within their drift of) have moved. A vertex at `r ≤ arm` from the
/// reference point moves by at most |Δp| + r·|Δθ| (a chord is shorter than its arc), and
/// the stored pose moves by the computed dx and dθ but for rounding (u = ε/2): y' by
/// `u·|y'|`, the angle by `u·|θ'|` (a vertex by `arm·u·|θ'|`), the unwrapped x, with the
/// wrap's division, floor, product and difference, by `u·(6L + 4|dx|)` (x and the
/// wrapped x lie in `[0, L)`, the periods taken off are at most `|x + dx|/L + 1`); the
/// pair's shift gives a wrap's periods back exactly, being at most two periods for any
/// pair near enough to touch. `step` itself is within `4u·step` of its exact value (a
/// root of a sum of squares, a product and a sum; `arm` rounded by `2u` of itself), and
/// the sum into the travel rounds by `u` of the new travel. Since the state was built or
/// restored, `|y'|` and `arm·|θ'|` have grown by no more than the travel (each drift adds
/// at least |dy| and arm·|dθ| to it), so that is less than `u·(6L + |y₀| + arm·|θ₀| +
/// 11·step + 3·travel)`, `y₀` and `θ₀` the pose then. The allowance
/// `8ε·(2L + |y₀| + arm·|θ₀| + travel + step)`, 16u of each term, more than covers it
/// (its own rounding included), and its first part is the odometry's `rounding_m`: four
/// operations a drift. It adds some 1e-17 m a drift: the travel only sizes certificates
/// and the pairs' cached gaps, and changes no result.
#[inline]
fn travelled(travel: f64, step: f64, odometry: &Odometry) -> f64 {
    let moved = travel + step;
    moved + TRAVEL_ROUNDING * moved + odometry.rounding_m
}

/// The force evaluation after a drift: world polygons, a rebuild if due, every pair's
/// contact (in parallel chunks, each summing its ledger terms in order), and the forces
/// gathered onto each body from its pairs in pair order. Returns the contacts' stability
/// when the neighbour list was rebuilt.
fn evaluate(
    params: &Params,
    state: &mut State,
    input: &StepInput,
    laws: Laws,
) -> Result<Option<Stability>, DemError> {
    state.refresh_world();
    let rebuilt = broad::needs_rebuild(state, params);
    if rebuilt {
        broad::rebuild(state, params);
    }
    if state.pair_bodies.len() != state.pairs.len() {
        state.build_pair_bodies();
    }
    let frame = Frame {
        world: &state.world,
        shapes: &state.shapes,
        bodies: &state.bodies,
        period_m: state.period_m,
        laws,
        tau_s: state.time_drift_s,
        pressure_pa: input.excess_pressure_pa,
    };
    let pair_bodies = &state.pair_bodies;
    let partial = map_chunks(&mut state.pairs, |first, chunk| {
        let mut sums = PairSums::default();
        for (pair, &bodies) in chunk.iter_mut().zip(&pair_bodies[first..]) {
            // A pair that stays apart adds nothing: its terms would be zeros, and adding a
            // zero changes no sum (a sum that starts at +0 is never −0).
            if let Some(delta) = contact::evaluate(pair, bodies, &frame) {
                sums.delta += delta;
                if pair.touching {
                    sums.touching += 1;
                    sums.overlap_m2 += pair.area_m2;
                }
            }
        }
        sums
    });
    let mut sums = PairSums::default();
    for s in partial {
        sums.delta += s.delta;
        sums.touching += s.touching;
        sums.overlap_m2 += s.overlap_m2;
    }
    let ledger = &mut state.ledger;
    let d = sums.delta;
    ledger.normal_work_j += d.normal_work;
    ledger.normal_damping_work_j += d.normal_damping_work;
    ledger.normal_damping_heat_j -= d.normal_damping_work;
    ledger.tangential_work_j += d.tangential_work;
    ledger.tangential_damping_heat_j -= d.tangential_damping_work;
    ledger.pressure_work_j += d.pressure_work;
    ledger.spring_energy_j += d.spring_change;
    ledger.slip_heat_j += d.slip_heat;
    state.touching = sums.touching;
    state.overlap_m2 = sums.overlap_m2;
    gather(params, state, input);
    if !rebuilt {
        return Ok(None);
    }
    let stability = contact_stability(params, state);
    stability.check(params)?;
    Ok(Some(stability))
}

/// Ledger terms, contacts and overlap area summed over a chunk of pairs.
#[derive(Clone, Copy, Debug, Default)]
struct PairSums {
    delta: contact::Delta,
    touching: usize,
    overlap_m2: f64,
}

/// Each body's forces from its pairs (in pair order, as a serial sum over the pairs
/// would add them), plus the global damping, and the damping's and drive's share of the
/// new forces' work.
fn gather(params: &Params, state: &mut State, input: &StepInput) {
    let c = params.global_damping_per_s;
    let upper = state.upper_index();
    // The damping first: it sets each body's forces whole, the contact sums zero, for
    // `contact_sums` to add to.
    let bodies = &state.bodies;
    let partial = map_chunks(&mut state.forces, |first, chunk| {
        let mut damping_work = 0.0;
        for (f, body) in chunk.iter_mut().zip(&bodies[first..]) {
            let mut sum = BodyForces::default();
            let (free_x, free_y) = match body.kind {
                BodyKind::Grain => (true, true),
                BodyKind::LowerBlock => (false, false),
                BodyKind::UpperBlock => input.upper.freedom(),
            };
            if (free_x || free_y) && c > 0.0 {
                let v = body.velocity;
                sum.damping = Vec2::new(
                    if free_x { -c * body.mass_kg * v.x } else { 0.0 },
                    if free_y { -c * body.mass_kg * v.y } else { 0.0 },
                );
                sum.damping_torque = if body.inertia_kg_m2.is_finite() {
                    -c * body.inertia_kg_m2 * body.angular_velocity
                } else {
                    0.0
                };
                let (dx, dtheta) = body.drift;
                damping_work += 0.5 * (sum.damping.dot(dx) + sum.damping_torque * dtheta);
            }
            *f = sum;
        }
        damping_work
    });
    state.ledger.global_damping_work_j += partial.iter().sum::<f64>();
    contact_sums(state);
    // The fixed block's forces are never used: they stay zero.
    let lower = state.grain_count();
    state.forces[lower] = BodyForces::default();
    let (force, _) = kick_force(params, state, input, upper);
    let dx = state.bodies[upper].drift.0;
    state.ledger.drive_work_j -= 0.5 * constrained(force, input.upper.freedom()).dot(dx);
}

/// Adds each body's contact and pressure forces and stiffness, summed over its pairs in
/// pair order, to `state.forces`, whose contact sums are zero. A pair that does not touch
/// carries zero forces and stiffness, and adding a zero changes no sum (a sum that starts
/// at +0 is never −0), so it is skipped.
///
/// Below the size at which the passes split over threads, the pairs are taken once, in
/// order, each adding to both its bodies: every body's sum gets its pairs in pair order.
/// Above it, each body sums its own pairs from its adjacency list, in the same order, in
/// parallel. The same expressions in the same order either way, so the same bits.
fn contact_sums(state: &mut State) {
    if state.forces.len() < PARALLEL_MIN {
        let forces = &mut state.forces;
        for (pair, &[a, b]) in state.pairs.iter().zip(&state.pair_bodies) {
            if !pair.touching {
                continue;
            }
            let (force, pull) = (pair.contact_force(), pair.pull_unit());
            forces[a as usize].add_contact(-force, -pull, pair.arm_a, pair.stiffness_n_m);
            forces[b as usize].add_contact(force, pull, pair.arm_b, pair.stiffness_n_m);
        }
        return;
    }
    if state.adjacency.is_empty() {
        state.build_adjacency();
    }
    let (pairs, adjacency, offsets) = (&state.pairs, &state.adjacency, &state.adjacency_offsets);
    map_chunks(&mut state.forces, |first, chunk| {
        for (k, f) in chunk.iter_mut().enumerate() {
            let i = first + k;
            let mut sum = *f;
            for &entry in &adjacency[offsets[i] as usize..offsets[i + 1] as usize] {
                let pair = &pairs[(entry >> 1) as usize];
                if !pair.touching {
                    continue;
                }
                let (force, pull) = (pair.contact_force(), pair.pull_unit());
                if entry & 1 == 0 {
                    sum.add_contact(-force, -pull, pair.arm_a, pair.stiffness_n_m);
                } else {
                    sum.add_contact(force, pull, pair.arm_b, pair.stiffness_n_m);
                }
            }
            *f = sum;
        }
    });
}

/// The first evaluation of a new state: bodies at rest, no drift, no pressure.
pub(crate) fn evaluate_at_rest(params: &Params, state: &mut State) -> Result<(), DemError> {
    let input = StepInput {
        excess_pressure_pa: 0.0,
        upper: UpperDrive::Driven {
            velocity_m_s: Vec2::ZERO,
        },
    };
    state.time_drift_s = 0.0;
    evaluate(params, state, &input, Laws::new(params))?;
    state.ledger.kinetic_start_j = state.kinetic_energy();
    state.ledger.spring_energy_start_j = state.ledger.spring_energy_j;
    Ok(())
}

#[cfg(test)]
mod tests {
    use polyclip::{ConvexPolygon, Vec2};

    use super::{StepInput, UpperDrive, drift};
    use crate::{Params, Setup, State};

    /// A square of side `d` with its lower-left corner at (x, y).
    fn square(x: f64, y: f64, d: f64) -> ConvexPolygon {
        let corners = [(0.0, 0.0), (d, 0.0), (d, d), (0.0, d)];
        ConvexPolygon::new(corners.map(|(a, b)| Vec2::new(x + a, y + b)).to_vec())
            .expect("a square is convex")
    }

    /// Every vertex of every world polygon, its x unwrapped.
    fn vertices(state: &State) -> Vec<Vec2> {
        let period = state.period_m;
        let mut out = Vec::new();
        for (shape, world) in state.shapes.iter().zip(&state.world) {
            let image = state.bodies[shape.body as usize].image as f64;
            out.extend(
                world
                    .vertices()
                    .iter()
                    .map(|&v| v + Vec2::new(image * period, 0.0)),
            );
        }
        out
    }

    #[test]
    fn the_travel_bounds_every_vertex_motion() {
        let (d, n) = (1e-3, 8);
        let period = n as f64 * d;
        let row = |y: f64| (0..n).map(|i| square(i as f64 * d, y, d)).collect();
        let setup = Setup {
            period_m: period,
            grains: vec![
                square(0.5 * d, 3.0 * d, 0.8 * d),
                square(5.0 * d, 5.0 * d, 0.6 * d),
            ],
            lower_face: row(0.0),
            lower_back_y_m: 0.0,
            upper_face: row(9.0 * d),
            upper_back_y_m: 10.0 * d,
            upper_mass_kg: 1.0,
        };
        let params = Params {
            gravity_m_s2: 0.0,
            ..Params::default()
        };
        let mut state = State::new(&params, setup).expect("setup");
        // The grains translate and spin across the seam, the upper block translates.
        for (i, (velocity, spin)) in [(Vec2::new(5.0, 0.5), 4e3), (Vec2::new(-4.0, -0.3), -7e3)]
            .into_iter()
            .enumerate()
        {
            state.bodies[i].velocity = velocity;
            state.bodies[i].angular_velocity = spin;
        }
        let upper = state.upper_index();
        state.bodies[upper].velocity = Vec2::new(5.0, 0.1);
        let input = StepInput {
            excess_pressure_pa: 0.0,
            upper: UpperDrive::Driven {
                velocity_m_s: Vec2::new(5.0, 0.1),
            },
        };
        let start = vertices(&state);
        let travel: Vec<f64> = state.bodies.iter().map(|b| b.travel_m).collect();
        for _ in 0..2000 {
            drift(&params, &mut state, &input, 1e-6);
            state.refresh_world();
            let owners = state
                .shapes
                .iter()
                .flat_map(|s| std::iter::repeat_n(s.body as usize, s.local.vertex_count()));
            for ((now, then), body) in vertices(&state).iter().zip(&start).zip(owners) {
                let since = state.bodies[body].travel_m - travel[body];
                // The world polygons' own rounding, far below a step's motion.
                assert!((*now - *then).length() <= since + 1e-15, "body {body}");
            }
        }
        assert!(
            [0, 1, upper].iter().all(|&i| state.bodies[i].image != 0),
            "the grains and the block crossed the seam"
        );
    }
}
