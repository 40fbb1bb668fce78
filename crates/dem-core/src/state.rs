//! The engine's state: bodies (grains and the two blocks), their shapes, the contact list
//! with its history, the forces of the last evaluation and the energy ledger.

use polyclip::{ConvexPolygon, Vec2};
use serde::{Deserialize, Serialize};

use crate::contact::Pair;
use crate::{DemError, Ledger, Params, step};

/// What a body is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum BodyKind {
    /// A grain: translates and rotates.
    Grain,
    /// The lower block: fixed.
    LowerBlock,
    /// The upper block: translates in x and y, never rotates.
    UpperBlock,
}

/// One rigid body's kinematic state. Positions are kept wrapped into the period
/// (`0 ≤ x < L` for a grain's centroid and for a block's origin) with the number of
/// periods crossed in `image`: the unwrapped x is `position.x + image·L`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// What the body is.
    pub kind: BodyKind,
    /// The reference point (a grain's centroid, a block's origin), x wrapped (m).
    pub position: Vec2,
    /// Periods crossed: the unwrapped x is `position.x + image·L`.
    pub image: i64,
    /// The angle turned counter-clockwise since the setup (rad).
    pub angle: f64,
    /// Velocity (m/s).
    pub velocity: Vec2,
    /// Angular velocity, counter-clockwise (rad/s).
    pub angular_velocity: f64,
    /// Mass (kg); infinite for the lower block.
    pub mass_kg: f64,
    /// Polar moment of inertia about the reference point (kg·m²); infinite for blocks.
    pub inertia_kg_m2: f64,
    pub(crate) inv_mass: f64,
    pub(crate) inv_inertia: f64,
    /// The displacement and turn of the last drift (scratch, valid within a step).
    #[serde(skip)]
    pub(crate) drift: (Vec2, f64),
    /// A bound on how far any point of the body's shapes has moved since the state was
    /// built or restored, summed over the drifts (m): a pair apart by more than its
    /// bodies' travel since is still apart. Not saved; the pairs' bounds are not either.
    #[serde(skip)]
    pub(crate) travel_m: f64,
}

impl Body {
    /// The unwrapped position (m).
    #[must_use]
    pub fn unwrapped_position(&self, period_m: f64) -> Vec2 {
        Vec2::new(
            self.position.x + self.image as f64 * period_m,
            self.position.y,
        )
    }

    /// Translational plus rotational kinetic energy (J); zero for the fixed block.
    #[must_use]
    pub fn kinetic_energy(&self) -> f64 {
        self.translational_energy() + self.rotational_energy()
    }

    /// ½·m·v² (J); zero for a body of infinite mass.
    #[must_use]
    pub fn translational_energy(&self) -> f64 {
        if self.mass_kg.is_finite() {
            0.5 * self.mass_kg * self.velocity.length_squared()
        } else {
            0.0
        }
    }

    /// ½·I·ω² (J); zero for a body that cannot turn.
    #[must_use]
    pub fn rotational_energy(&self) -> f64 {
        if self.inertia_kg_m2.is_finite() {
            0.5 * self.inertia_kg_m2 * self.angular_velocity * self.angular_velocity
        } else {
            0.0
        }
    }
}

/// A polygon fixed to a body: a grain's own shape, or one polygon of a block's face.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct Shape {
    /// The polygon in the body's frame (origin at the body's reference point, angle 0).
    pub(crate) local: ConvexPolygon,
    /// The owning body.
    pub(crate) body: u32,
    /// √(A/π), paper Eq. 3's r.
    pub(crate) radius_m: f64,
    /// 1/r, which the contact law needs per contact (1/m).
    pub(crate) inv_radius_per_m: f64,
    /// The polygon's centroid in the body frame.
    pub(crate) centre: Vec2,
    /// The largest distance from `centre` to a vertex.
    pub(crate) bound_m: f64,
}

/// The bodies of a shear band at rest, in world coordinates, as the application builds
/// them from a tessellation.
#[derive(Clone, Debug, PartialEq)]
pub struct Setup {
    /// The period L of the strip in x (m).
    pub period_m: f64,
    /// The grains (each narrower than half the period).
    pub grains: Vec<ConvexPolygon>,
    /// The lower block's face polygons, fused to the fixed block.
    pub lower_face: Vec<ConvexPolygon>,
    /// The y of the lower block's flat back: its face polygons tile the strip from here
    /// up to the jagged face (m).
    pub lower_back_y_m: f64,
    /// The upper block's face polygons, fused to the block.
    pub upper_face: Vec<ConvexPolygon>,
    /// The y of the upper block's flat back: its face polygons tile the strip from the
    /// jagged face up to here (m).
    pub upper_back_y_m: f64,
    /// The upper block's mass M (kg): its inertia. Its weight is the caller's load.
    pub upper_mass_kg: f64,
}

/// The whole state of a run: everything the next step reads.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct State {
    pub(crate) period_m: f64,
    /// Grains first (in the setup's order), then the lower block, then the upper block.
    pub(crate) bodies: Vec<Body>,
    pub(crate) shapes: Vec<Shape>,
    pub(crate) lower_back_y_m: f64,
    pub(crate) upper_back_y_m: f64,
    /// Σ of the shapes' areas (m²), for the pore area.
    pub(crate) shape_area_m2: f64,
    /// Candidate pairs, sorted by (a, b, image), with their contact history.
    pub(crate) pairs: Vec<Pair>,
    /// Unwrapped positions and angles of the bodies at the last rebuild.
    pub(crate) rebuilt_at: Vec<(Vec2, f64)>,
    /// The forces of the last evaluation on each body.
    pub(crate) forces: Vec<BodyForces>,
    pub(crate) ledger: Ledger,
    pub(crate) time_s: f64,
    pub(crate) steps: u64,
    /// The shapes in world coordinates (derived; rebuilt after a restore).
    #[serde(skip)]
    pub(crate) world: Vec<ConvexPolygon>,
    /// For each body, what its travel needs to bound its drifts' rounding (derived: taken
    /// at the first drift, while the travel is still zero, after the state is built or
    /// restored).
    #[serde(skip)]
    pub(crate) odometry: Vec<Odometry>,
    /// The largest bounding radius of a shape (m).
    pub(crate) max_bound_m: f64,
    /// Contacts and their summed overlap area at the last evaluation.
    pub(crate) touching: usize,
    pub(crate) overlap_m2: f64,
    /// For each body, its pairs as `pair << 1 | side` (side 1 when it is the pair's `b`),
    /// in pair order, between `adjacency_offsets[i]` and `adjacency_offsets[i + 1]`
    /// (derived from the pairs; rebuilt with them, and only for packings large enough
    /// that the contact sums run in parallel: see `step::contact_sums`).
    #[serde(skip)]
    pub(crate) adjacency: Vec<u32>,
    #[serde(skip)]
    pub(crate) adjacency_offsets: Vec<u32>,
    /// For each pair, the bodies of its `a` and `b` (derived from the pairs and shapes;
    /// rebuilt with the pairs): a pair that stays apart is told so from its bodies'
    /// travel without looking its shapes up.
    #[serde(skip)]
    pub(crate) pair_bodies: Vec<[u32; 2]>,
    /// The length of the last drift (s; scratch, valid within a step).
    #[serde(skip)]
    pub(crate) time_drift_s: f64,
}

/// The forces of the last evaluation on one body, by kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct BodyForces {
    /// Contact forces (elastic, damping, tangential) and their torque.
    pub(crate) contact: Vec2,
    pub(crate) contact_torque: f64,
    /// The pressure force per pascal of excess pressure, and its torque.
    pub(crate) pressure_unit: Vec2,
    pub(crate) pressure_unit_torque: f64,
    /// The global damping force and torque.
    pub(crate) damping: Vec2,
    pub(crate) damping_torque: f64,
    /// Σ of the contact stiffnesses k_n + k_t (N/m), for ω.
    pub(crate) stiffness: f64,
}

impl BodyForces {
    /// Adds a contact's `force` and pressure pull per pascal `pull` on this body, acting at
    /// `arm` from its reference point, and the contact's `stiffness`.
    #[inline]
    pub(crate) fn add_contact(&mut self, force: Vec2, pull: Vec2, arm: Vec2, stiffness: f64) {
        self.contact += force;
        self.contact_torque += arm.cross(force);
        self.pressure_unit += pull;
        self.pressure_unit_torque += arm.cross(pull);
        self.stiffness += stiffness;
    }

    /// The force and torque of the last evaluation at excess pressure `p`, with `lift`
    /// the body's lift per pascal: what a kick applies before gravity or the load.
    pub(crate) fn at_pressure(&self, p: f64, lift: Vec2) -> (Vec2, f64) {
        (
            self.contact + (self.pressure_unit + lift) * p + self.damping,
            self.contact_torque + self.pressure_unit_torque * p + self.damping_torque,
        )
    }
}

impl State {
    /// Builds the state of `setup` at rest and evaluates its forces once, after checking
    /// the parameters and the a-priori stability of `params.dt_s`
    /// ([`crate::a_priori_stability`]).
    ///
    /// A time step above half the integrator's limit is accepted but worth a warning:
    /// [`crate::a_priori_stability`]`(..).warns()` says so, with the distribution of ω·dt
    /// over the grains; every step that rebuilds the neighbour list reports the same for
    /// the actual contacts ([`crate::StepReport::stability`]).
    ///
    /// # Errors
    ///
    /// [`DemError::Param`] for a bad parameter or period, [`DemError::BadBody`] for a
    /// polygon too wide for the period, too many polygons or a bad upper mass, and
    /// [`DemError::Unstable`] when the time step is above the integrator's limit.
    pub fn new(params: &Params, setup: Setup) -> Result<Self, DemError> {
        params.validate()?;
        let period = setup.period_m;
        if !(period.is_finite() && period > 0.0) {
            return Err(DemError::Param {
                field: "period_m",
                value: period,
                allowed: "a finite number > 0",
            });
        }
        for (name, y) in [
            ("lower_back_y_m", setup.lower_back_y_m),
            ("upper_back_y_m", setup.upper_back_y_m),
        ] {
            if !y.is_finite() {
                return Err(DemError::Param {
                    field: name,
                    value: y,
                    allowed: "a finite number",
                });
            }
        }
        let m_upper = setup.upper_mass_kg;
        if !(m_upper.is_finite() && m_upper > 0.0) {
            return Err(DemError::BadBody {
                body: "upper block".into(),
                reason: format!("mass {m_upper} kg must be finite and > 0"),
            });
        }
        let rho_h = params.density_kg_m3 * params.thickness_m;
        let n_grains = setup.grains.len();
        // Adjacency entries hold a pair index in 31 bits, and a shape has a handful of
        // candidate pairs: 2^28 shapes (some 100 GB of polygons) is far beyond need.
        let n_shapes = n_grains + setup.lower_face.len() + setup.upper_face.len();
        if n_shapes >= 1 << 28 {
            return Err(DemError::BadBody {
                body: "setup".into(),
                reason: format!("{n_shapes} polygons: at most 2^28 − 1 are supported"),
            });
        }
        let mut bodies = Vec::with_capacity(n_grains + 2);
        let mut shapes =
            Vec::with_capacity(n_grains + setup.lower_face.len() + setup.upper_face.len());
        for (i, polygon) in setup.grains.iter().enumerate() {
            check_width(polygon, period, || format!("grain {i}"))?;
            let c = polygon.centroid();
            let (x, image) = wrap(c.x, period);
            let mass = rho_h * polygon.area();
            let inertia = rho_h * polygon.polar_moment();
            bodies.push(Body {
                kind: BodyKind::Grain,
                position: Vec2::new(x, c.y),
                image,
                angle: 0.0,
                velocity: Vec2::ZERO,
                angular_velocity: 0.0,
                mass_kg: mass,
                inertia_kg_m2: inertia,
                inv_mass: 1.0 / mass,
                inv_inertia: 1.0 / inertia,
                drift: (Vec2::ZERO, 0.0),
                travel_m: 0.0,
            });
            shapes.push(Shape::new(polygon.translated(-c), i));
        }
        let block = |kind| Body {
            kind,
            position: Vec2::ZERO,
            image: 0,
            angle: 0.0,
            velocity: Vec2::ZERO,
            angular_velocity: 0.0,
            mass_kg: if kind == BodyKind::UpperBlock {
                m_upper
            } else {
                f64::INFINITY
            },
            inertia_kg_m2: f64::INFINITY,
            inv_mass: if kind == BodyKind::UpperBlock {
                1.0 / m_upper
            } else {
                0.0
            },
            inv_inertia: 0.0,
            drift: (Vec2::ZERO, 0.0),
            travel_m: 0.0,
        };
        bodies.push(block(BodyKind::LowerBlock));
        bodies.push(block(BodyKind::UpperBlock));
        for (face, body, name) in [
            (&setup.lower_face, n_grains, "lower"),
            (&setup.upper_face, n_grains + 1, "upper"),
        ] {
            for (i, polygon) in face.iter().enumerate() {
                check_width(polygon, period, || format!("{name} face polygon {i}"))?;
                shapes.push(Shape::new(polygon.clone(), body));
            }
        }
        let shape_area_m2 = shapes.iter().map(|s| s.local.area()).sum();
        let max_bound_m = shapes.iter().map(|s| s.bound_m).fold(0.0, f64::max);
        let n_bodies = bodies.len();
        let mut state = Self {
            period_m: period,
            bodies,
            shapes,
            lower_back_y_m: setup.lower_back_y_m,
            upper_back_y_m: setup.upper_back_y_m,
            shape_area_m2,
            pairs: Vec::new(),
            rebuilt_at: Vec::new(),
            forces: vec![BodyForces::default(); n_bodies],
            ledger: Ledger::default(),
            time_s: 0.0,
            steps: 0,
            world: Vec::new(),
            odometry: Vec::new(),
            time_drift_s: 0.0,
            max_bound_m,
            touching: 0,
            overlap_m2: 0.0,
            adjacency: Vec::new(),
            adjacency_offsets: Vec::new(),
            pair_bodies: Vec::new(),
        };
        crate::broad::check_period(&state, params)?;
        let report = crate::stability::a_priori_stability(params, &state);
        report.check(params)?;
        state.refresh_world();
        step::evaluate_at_rest(params, &mut state)?;
        Ok(state)
    }

    /// The bodies where they are now, at rest, as a new setup (the upper block's face and
    /// back moved with it): to restart from a settled packing with other laws, or to tile
    /// it.
    #[must_use]
    pub fn to_setup(&self) -> Setup {
        let of = |kind: BodyKind| -> Vec<ConvexPolygon> {
            self.polygons()
                .filter(|(_, k)| *k == kind)
                .map(|(p, _)| p.clone())
                .collect()
        };
        let upper = self.upper_block();
        Setup {
            period_m: self.period_m,
            grains: of(BodyKind::Grain),
            lower_face: of(BodyKind::LowerBlock),
            lower_back_y_m: self.lower_back_y_m,
            upper_face: of(BodyKind::UpperBlock),
            upper_back_y_m: self.upper_back_y_m + upper.position.y,
            upper_mass_kg: upper.mass_kg,
        }
    }

    /// Recomputes every shape's world polygon from the bodies' state.
    pub(crate) fn refresh_world(&mut self) {
        if self.world.len() != self.shapes.len() {
            self.world = self.shapes.iter().map(|s| s.local.clone()).collect();
        }
        let (shapes, bodies) = (&self.shapes, &self.bodies);
        crate::chunks::map_chunks(&mut self.world, |first, chunk| {
            for (shape, world) in shapes[first..].iter().zip(chunk) {
                let body = &bodies[shape.body as usize];
                match body.kind {
                    // The lower block never moves: its world polygons are its local ones.
                    BodyKind::LowerBlock => {}
                    BodyKind::UpperBlock => {
                        shape.local.transform_into(1.0, 0.0, body.position, world);
                    }
                    BodyKind::Grain => {
                        let (sin, cos) = body.angle.sin_cos();
                        shape.local.transform_into(cos, sin, body.position, world);
                    }
                }
            }
        });
    }

    /// Each body's [`Odometry`] now.
    pub(crate) fn odometry_now(&self) -> Vec<Odometry> {
        let n_grains = self.grain_count();
        self.bodies
            .iter()
            .enumerate()
            .map(|(i, body)| {
                // Grain `i` is shape `i`, turning about the origin of its local polygon.
                let arm_m = if i < n_grains {
                    let vertices = self.shapes[i].local.vertices();
                    vertices.iter().map(|v| v.length()).fold(0.0, f64::max)
                } else {
                    0.0
                };
                let magnitude =
                    2.0 * self.period_m + body.position.y.abs() + arm_m * body.angle.abs();
                Odometry {
                    arm_m,
                    rounding_m: crate::step::TRAVEL_ROUNDING * magnitude,
                }
            })
            .collect()
    }

    /// Each pair's bodies (see `pair_bodies`).
    pub(crate) fn build_pair_bodies(&mut self) {
        let body = |shape: u32| self.shapes[shape as usize].body;
        self.pair_bodies = self.pairs.iter().map(|p| [body(p.a), body(p.b)]).collect();
    }

    /// Lists each body's pairs in pair order (see `adjacency`).
    pub(crate) fn build_adjacency(&mut self) {
        let n = self.bodies.len();
        let mut offsets = vec![0u32; n + 1];
        for pair in &self.pairs {
            offsets[self.shapes[pair.a as usize].body as usize + 1] += 1;
            offsets[self.shapes[pair.b as usize].body as usize + 1] += 1;
        }
        for i in 0..n {
            offsets[i + 1] += offsets[i];
        }
        let mut fill: Vec<u32> = offsets[..n].to_vec();
        let mut adjacency = vec![0u32; 2 * self.pairs.len()];
        for (k, pair) in self.pairs.iter().enumerate() {
            for (shape, side) in [(pair.a, 0), (pair.b, 1)] {
                let body = self.shapes[shape as usize].body as usize;
                adjacency[fill[body] as usize] = (k as u32) << 1 | side;
                fill[body] += 1;
            }
        }
        self.adjacency = adjacency;
        self.adjacency_offsets = offsets;
    }

    /// The period L (m).
    #[must_use]
    pub fn period_m(&self) -> f64 {
        self.period_m
    }

    /// The number of grains.
    #[must_use]
    pub fn grain_count(&self) -> usize {
        self.bodies.len() - 2
    }

    /// All bodies: the grains, then the lower block, then the upper block.
    #[must_use]
    pub fn bodies(&self) -> &[Body] {
        &self.bodies
    }

    /// The grains.
    #[must_use]
    pub fn grains(&self) -> &[Body] {
        &self.bodies[..self.grain_count()]
    }

    /// The upper block.
    #[must_use]
    pub fn upper_block(&self) -> &Body {
        &self.bodies[self.bodies.len() - 1]
    }

    /// The lift per pascal on body `i`: `L·h·ŷ` on the upper block's face (the integral
    /// of the excess pressure over its whole jagged face; the wetted-sides reading takes
    /// the dried parts off through the contacts' pulls), zero elsewhere.
    pub(crate) fn lift_unit(&self, params: &Params, i: usize) -> Vec2 {
        if i == self.upper_index() {
            Vec2::new(0.0, self.period_m * params.thickness_m)
        } else {
            Vec2::ZERO
        }
    }

    /// The index of the upper block among [`State::bodies`].
    pub(crate) fn upper_index(&self) -> usize {
        self.bodies.len() - 1
    }

    /// Grain `i`'s polygon in world coordinates (x wrapped with its centroid).
    #[must_use]
    pub fn grain_polygon(&self, i: usize) -> &ConvexPolygon {
        &self.world[i]
    }

    /// Every shape's polygon in world coordinates with its owner: the grains (one each,
    /// in order), then the lower face, then the upper face.
    pub fn polygons(&self) -> impl Iterator<Item = (&ConvexPolygon, BodyKind)> {
        self.world
            .iter()
            .zip(&self.shapes)
            .map(|(p, s)| (p, self.bodies[s.body as usize].kind))
    }

    /// The force of the last evaluation's contacts on body `i` (N), pressure not included.
    #[must_use]
    pub fn contact_force(&self, i: usize) -> Vec2 {
        self.forces[i].contact
    }

    /// The pressure force on body `i` at excess pressure `p` (N), as the last
    /// evaluation's geometry gives it: the lift `p·L·h` on the upper block, and under the
    /// wetted-sides reading the pulls `p·h·|S|` across its contacts.
    #[must_use]
    pub fn pressure_force(&self, params: &Params, i: usize, excess_pressure_pa: f64) -> Vec2 {
        (self.forces[i].pressure_unit + self.lift_unit(params, i)) * excess_pressure_pa
    }

    /// Sets grain `i`'s velocity (m/s) and angular velocity (rad/s), between steps; the
    /// change of kinetic energy is booked as drive work, so the ledger still closes.
    ///
    /// # Errors
    ///
    /// [`DemError::Param`] when `i` is not a grain or a value is not finite.
    pub fn set_grain_velocity(
        &mut self,
        i: usize,
        velocity: Vec2,
        angular_velocity: f64,
    ) -> Result<(), DemError> {
        if i >= self.grain_count() {
            return Err(DemError::Param {
                field: "grain index",
                value: i as f64,
                allowed: "less than the number of grains",
            });
        }
        if !(velocity.is_finite() && angular_velocity.is_finite()) {
            let value = [velocity.x, velocity.y, angular_velocity]
                .into_iter()
                .find(|v| !v.is_finite())
                .unwrap_or(f64::NAN);
            return Err(DemError::Param {
                field: "grain velocity",
                value,
                allowed: "finite components",
            });
        }
        let body = &mut self.bodies[i];
        let before = body.kinetic_energy();
        body.velocity = velocity;
        body.angular_velocity = angular_velocity;
        self.ledger.drive_work_j += body.kinetic_energy() - before;
        Ok(())
    }

    /// The energy ledger, accumulated since the setup.
    #[must_use]
    pub fn ledger(&self) -> &Ledger {
        &self.ledger
    }

    /// Simulated time since the setup (s).
    #[must_use]
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Steps taken since the setup.
    #[must_use]
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The kinetic energy of all bodies (J).
    #[must_use]
    pub fn kinetic_energy(&self) -> f64 {
        self.bodies.iter().map(Body::kinetic_energy).sum()
    }

    /// The kinetic energy of all bodies split into its translational and rotational
    /// parts (J).
    #[must_use]
    pub fn kinetic_energy_parts(&self) -> (f64, f64) {
        self.bodies.iter().fold((0.0, 0.0), |(t, r), b| {
            (t + b.translational_energy(), r + b.rotational_energy())
        })
    }

    /// The kinetic energy of the grains alone (J).
    #[must_use]
    pub fn grain_kinetic_energy(&self) -> f64 {
        self.grains().iter().map(Body::kinetic_energy).sum()
    }

    /// The ledger's residual, ΔE_kin − ΣW (J): the integrator's energy error.
    #[must_use]
    pub fn energy_residual(&self) -> f64 {
        self.kinetic_energy() - self.ledger.kinetic_start_j - self.ledger.total_work_j()
    }

    /// The contacts of the last evaluation: the pairs whose polygons overlap.
    pub fn contacts(&self) -> impl Iterator<Item = ContactView> + '_ {
        self.pairs
            .iter()
            .filter(|p| p.touching)
            .map(|p| ContactView {
                bodies: [
                    self.shapes[p.a as usize].body as usize,
                    self.shapes[p.b as usize].body as usize,
                ],
                image: p.image,
                area_m2: p.area_m2,
                chord_m: p.chord_m,
                normal: p.normal,
                characteristic_length_m: 2.0
                    / (1.0 / self.shapes[p.a as usize].radius_m
                        + 1.0 / self.shapes[p.b as usize].radius_m),
                elastic_force_n: p.elastic_n,
                tangential_force_n: p.tangential_n,
            })
    }

    /// The pore area between the two faces (m²): the strip between the blocks' backs,
    /// less every shape's area, plus every overlap's (each pairwise overlap once; exact
    /// while no point lies in three bodies).
    #[must_use]
    pub fn pore_area_m2(&self) -> f64 {
        let top = self.upper_block().position.y + self.upper_back_y_m;
        let overlaps: f64 = self
            .pairs
            .iter()
            .filter(|p| p.touching)
            .map(|p| p.area_m2)
            .sum();
        self.period_m * (top - self.lower_back_y_m) - self.shape_area_m2 + overlaps
    }
}

/// One contact of the last evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactView {
    /// The two bodies, as indices into [`State::bodies`]: the normal points from the
    /// first into the second.
    pub bodies: [usize; 2],
    /// The periodic image of the second body, relative to the unwrapped positions.
    pub image: i64,
    /// The overlap's area (m²).
    pub area_m2: f64,
    /// The chord length |S| (m).
    pub chord_m: f64,
    /// The unit normal.
    pub normal: Vec2,
    /// L_c, with 1/L_c = ½(1/r_i + 1/r_j) (m).
    pub characteristic_length_m: f64,
    /// The elastic normal force (N).
    pub elastic_force_n: f64,
    /// The tangential force on the second body along the normal turned a quarter
    /// counter-clockwise (N).
    pub tangential_force_n: f64,
}

/// What a body's travel needs, besides the travel itself, to bound the rounding of its
/// drifts since the state was built or restored (see `step::travelled`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Odometry {
    /// The furthest any vertex of the body's shapes lies from its reference point, the
    /// centre of its turns (m; 0 for the blocks, which do not turn): a turn by `dθ` moves
    /// no vertex by more than `arm·|dθ|`.
    pub(crate) arm_m: f64,
    /// `8ε·(2L + |y| + arm·|θ|)` at that time, `L` the period (m).
    pub(crate) rounding_m: f64,
}

impl Shape {
    fn new(local: ConvexPolygon, body: usize) -> Self {
        let centre = local.centroid();
        let bound_m = local
            .vertices()
            .iter()
            .map(|&v| (v - centre).length())
            .fold(0.0, f64::max);
        Self {
            radius_m: local.equivalent_radius(),
            inv_radius_per_m: 1.0 / local.equivalent_radius(),
            local,
            // State::new refuses 2^28 shapes or more, so the index fits.
            body: body as u32,
            centre,
            bound_m,
        }
    }
}

/// Refuses a polygon as wide as half the period or wider: it could not be told from its
/// own periodic image. `body` names it in the error.
fn check_width(
    polygon: &ConvexPolygon,
    period: f64,
    body: impl FnOnce() -> String,
) -> Result<(), DemError> {
    let bounds = polygon.bounding_box();
    let width = bounds.max.x - bounds.min.x;
    if width >= 0.5 * period {
        return Err(DemError::BadBody {
            body: body(),
            reason: format!("width {width} m is not less than half the period {period} m"),
        });
    }
    Ok(())
}

/// `x` wrapped into `[0, period)`, with the number of periods taken off (`period` finite
/// and positive).
pub(crate) fn wrap(x: f64, period: f64) -> (f64, i64) {
    // Nearly always `x` is inside already. Then `x / period` rounds below 1: it is at most
    // the double before `period` over `period`, at most 1 − 2⁻⁵³, a double, and rounding
    // is monotone. So the floor is +0 and the rest gives `(x, 0)` bit for bit; the test
    // spares the division and the call to `floor`.
    if 0.0 < x && x < period {
        return (x, 0);
    }
    wrap_by_floor(x, period)
}

/// [`wrap`] by the division and the floor alone, without its shortcut.
#[inline]
fn wrap_by_floor(x: f64, period: f64) -> (f64, i64) {
    let image = (x / period).floor();
    let mut wrapped = x - image * period;
    let mut image = image as i64;
    // Rounding can leave `x − image·period` equal to `period`.
    if wrapped >= period {
        wrapped -= period;
        image += 1;
    }
    (wrapped.max(0.0), image)
}

impl State {
    /// Checks the indices a decoded state relies on, so that a corrupt checkpoint is an
    /// error rather than a panic later.
    pub(crate) fn check_consistent(&self) -> Result<(), DemError> {
        let bad = |what: &str| Err(DemError::Checkpoint(format!("inconsistent state: {what}")));
        let n = self.bodies.len();
        if n < 2
            || self.bodies[n - 2].kind != BodyKind::LowerBlock
            || self.bodies[n - 1].kind != BodyKind::UpperBlock
            || self.bodies[..n - 2]
                .iter()
                .any(|b| b.kind != BodyKind::Grain)
        {
            return bad("bodies are not grains followed by the two blocks");
        }
        if self.forces.len() != n || !(self.rebuilt_at.is_empty() || self.rebuilt_at.len() == n) {
            return bad("per-body arrays of the wrong length");
        }
        if self.shapes.iter().any(|s| s.body as usize >= n)
            || self
                .shapes
                .iter()
                .take(n - 2)
                .enumerate()
                .any(|(i, s)| s.body as usize != i)
            || self.shapes.len() < n - 2
        {
            return bad("shapes and bodies do not match");
        }
        let m = self.shapes.len() as u32;
        if self.pairs.iter().any(|p| p.a >= p.b || p.b >= m)
            || self.pairs.windows(2).any(|w| w[0].key() >= w[1].key())
        {
            return bad("pairs out of order or out of range");
        }
        if !(self.period_m.is_finite() && self.period_m > 0.0) {
            return bad("period");
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::{wrap, wrap_by_floor};

    #[test]
    fn wrap_is_the_floor_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut uniform = || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for period in [0.0123, 0.03, 0.1, 1.0, 7.0 / 3.0] {
            let mut xs = vec![0.0, -0.0, 5e-324, f64::MIN_POSITIVE, -1e-300, period];
            // The last 200 values below the period, and the first above it.
            let mut x = period;
            for _ in 0..200 {
                x = f64::from_bits(x.to_bits() - 1);
                xs.push(x);
            }
            xs.push(f64::from_bits(period.to_bits() + 1));
            xs.extend((0..100_000).map(|_| period * (5.0 * uniform() - 2.0)));
            for x in xs {
                let (a, i) = wrap(x, period);
                let (b, j) = wrap_by_floor(x, period);
                assert_eq!((a.to_bits(), i), (b.to_bits(), j), "{x:e} in {period}");
            }
        }
    }
}
