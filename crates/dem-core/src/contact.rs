//! The contact laws (paper Eqs. 3-5): one candidate pair's overlap, forces, spring
//! history and the work its forces did, evaluated independently of every other pair.
//!
//! **Work.** Every force is charged by one discrete rule: the force of an evaluation
//! times half the displacement of each adjacent drift (the trapezoidal rule in time).
//! For a contact the displacement is that of the contact point of the second body
//! relative to the first, `δ = (v_b + ω_b × r_b − v_a − ω_a × r_a)·τ`, with the arms `r`
//! of the evaluation whose force is charged; summed over a body's contacts this is the
//! force times the body's displacement plus the torque times its turn, so the ledger
//! closes against the kinetic energy up to the integrator's error alone.
//!
//! **Heat.** The tangential force is a spring part and a viscous part. The viscous
//! parts' work (normal and tangential) is heat. The spring's work is its energy's change
//! plus what slipped: the slip heat of an evaluation is defined as the spring's work less
//! its energy change, so that tangential work = −(Δ spring energy + heat) holds exactly,
//! pair by pair and evaluation by evaluation. It is the Coulomb cap's dissipation
//! (`½k_t(ξ_trial² − ξ²)` to first order), the spring energy released when a contact
//! opens, and, to second order in a step, what the stiffness's change with the chord
//! does.

use polyclip::{Coherence, ConvexPolygon, Vec2, contact_coherent};
use serde::{Deserialize, Serialize};

use crate::state::{Body, Shape};
use crate::{NormalLaw, Params, PoreForce, TangentialLaw};

/// A candidate pair of shapes `a < b`, `b` seen at its periodic image `image` (relative
/// to the unwrapped positions), with the contact's history and the results of the last
/// evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct Pair {
    pub(crate) a: u32,
    pub(crate) b: u32,
    pub(crate) image: i64,
    /// Whether the polygons overlapped at the last evaluation.
    pub(crate) touching: bool,
    /// The accumulated tangential displacement of `b` relative to `a` along `t` (m).
    pub(crate) xi_m: f64,
    /// The unit normal from `a` into `b`.
    pub(crate) normal: Vec2,
    pub(crate) chord_m: f64,
    pub(crate) area_m2: f64,
    /// The contact point relative to each body's reference point.
    pub(crate) arm_a: Vec2,
    pub(crate) arm_b: Vec2,
    /// Forces on `b` (those on `a` are opposite), along `normal` and along `normal.perp()`:
    /// the elastic normal force, the normal damping, the tangential force (spring plus
    /// damping), the tangential damping alone, and the pressure pull per pascal (N, and
    /// N/Pa for the pull).
    pub(crate) elastic_n: f64,
    pub(crate) damping_n: f64,
    pub(crate) tangential_n: f64,
    pub(crate) tangential_damping_n: f64,
    pub(crate) pull_per_pa: f64,
    /// ½·k_t·ξ² (J).
    pub(crate) spring_energy_j: f64,
    /// k_n + k_t (N/m).
    pub(crate) stiffness_n_m: f64,
    /// An edge that separated the two polygons at a recent evaluation, tried first: a
    /// pair that stays apart is then rejected by one edge's dot products. Only a strict
    /// separation skips the overlap, whose answer would be the same (no contact), so the
    /// cache changes no result and is not saved.
    #[serde(skip)]
    pub(crate) separating: Option<Separating>,
    /// A lower bound on the distance between the polygons when `separating` was last
    /// found to separate them, less a margin for rounding (m), and the sum of the two
    /// bodies' travel then: while their travel since stays below it, the pair is still
    /// apart and is not looked at. Like `separating`, it changes no result.
    #[serde(skip)]
    pub(crate) clear_m: f64,
    #[serde(skip)]
    pub(crate) travel_then_m: f64,
    /// The edges the overlap's boundary crossed at the last evaluation, where
    /// [`contact_coherent`] looks first at the next, and the margins by which their tests
    /// passed: the overlap is the same bits with any hint, and with any certificate the
    /// bodies' travel keeps (see [`evaluate`]), so it changes no result and is not saved.
    #[serde(skip)]
    pub(crate) crossing: Coherence,
}

/// An edge of one polygon of a pair whose line has the other polygon strictly outside.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Separating {
    /// Whether the edge is the second polygon's (`b`).
    of_b: bool,
    /// The edge's index: from vertex `edge` to vertex `edge + 1`.
    edge: u8,
}

/// The smallest signed distance (times the edge's length) of `other`'s vertices, moved
/// by `shift`, beyond edge `k` of `polygon` (positive when all lie outside its line).
#[inline]
fn beyond_edge(polygon: &ConvexPolygon, k: usize, other: &ConvexPolygon, shift: Vec2) -> f64 {
    let v = polygon.vertices();
    let p = v[k];
    let e = v[(k + 1) % v.len()] - p;
    // The outward normal of a counter-clockwise edge, unnormalized.
    let outward = Vec2::new(e.y, -e.x);
    other
        .vertices()
        .iter()
        .map(|&y| (y + shift - p).dot(outward))
        .fold(f64::INFINITY, f64::min)
}

/// An edge of `a` or `b + shift` that strictly separates them, the most separating one.
fn find_separating(a: &ConvexPolygon, b: &ConvexPolygon, shift: Vec2) -> Option<Separating> {
    let mut best: Option<(f64, Separating)> = None;
    let mut consider = |gap: f64, axis: Separating| {
        if gap > 0.0 && best.is_none_or(|(g, _)| gap > g) {
            best = Some((gap, axis));
        }
    };
    for k in 0..a.vertex_count() {
        consider(
            beyond_edge(a, k, b, shift),
            Separating {
                of_b: false,
                edge: k as u8,
            },
        );
    }
    for k in 0..b.vertex_count() {
        consider(
            beyond_edge(b, k, a, -shift),
            Separating {
                of_b: true,
                edge: k as u8,
            },
        );
    }
    best.map(|(_, axis)| axis)
}

/// Whether `axis` still strictly separates `a` and `b + shift`, and if so a lower bound on
/// their distance (m).
#[inline]
fn still_separates(
    axis: Separating,
    a: &ConvexPolygon,
    b: &ConvexPolygon,
    shift: Vec2,
) -> Option<f64> {
    let k = usize::from(axis.edge);
    let (polygon, other, shift) = if axis.of_b {
        (b, a, -shift)
    } else {
        (a, b, shift)
    };
    let gap = beyond_edge(polygon, k, other, shift);
    // The gap is a distance times the edge's length.
    (gap > 0.0).then(|| {
        let v = polygon.vertices();
        gap / (v[(k + 1) % v.len()] - v[k]).length()
    })
}

impl Pair {
    pub(crate) fn new(a: u32, b: u32, image: i64) -> Self {
        Self {
            a,
            b,
            image,
            ..Self::default()
        }
    }

    pub(crate) fn key(&self) -> (u32, u32, i64) {
        (self.a, self.b, self.image)
    }
}

/// One evaluation's ledger terms for one pair, or summed over pairs (J).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Delta {
    pub(crate) normal_work: f64,
    pub(crate) normal_damping_work: f64,
    pub(crate) tangential_work: f64,
    pub(crate) tangential_damping_work: f64,
    pub(crate) pressure_work: f64,
    pub(crate) spring_change: f64,
    pub(crate) slip_heat: f64,
}

impl std::ops::AddAssign for Delta {
    fn add_assign(&mut self, d: Self) {
        self.normal_work += d.normal_work;
        self.normal_damping_work += d.normal_damping_work;
        self.tangential_work += d.tangential_work;
        self.tangential_damping_work += d.tangential_damping_work;
        self.pressure_work += d.pressure_work;
        self.spring_change += d.spring_change;
        self.slip_heat += d.slip_heat;
    }
}

/// The contact laws' constants, derived once per step from [`Params`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Laws {
    /// Y·h (N/m).
    yh: f64,
    h: f64,
    kappa: f64,
    /// √κ: the tangential damper is √κ times the normal one.
    sqrt_kappa: f64,
    zeta: f64,
    mu: f64,
    /// 1/ℓ₀ for the conservative normal law.
    inv_reference_chord: Option<f64>,
    /// v_reg for the sliding law.
    sliding: Option<f64>,
    wetted: bool,
}

impl Laws {
    pub(crate) fn new(params: &Params) -> Self {
        Self {
            yh: params.young_modulus_pa * params.thickness_m,
            h: params.thickness_m,
            kappa: params.tangential_stiffness_ratio,
            sqrt_kappa: params.tangential_stiffness_ratio.sqrt(),
            zeta: params.damping_ratio(),
            mu: params.friction,
            inv_reference_chord: match params.normal_law {
                NormalLaw::Paper => None,
                NormalLaw::Conservative { reference_chord_m } => Some(1.0 / reference_chord_m),
            },
            sliding: match params.tangential_law {
                TangentialLaw::Spring => None,
                TangentialLaw::Sliding { regularization_m_s } => Some(regularization_m_s),
            },
            wetted: params.pore_force == PoreForce::WettedSides,
        }
    }
}

/// What one evaluation of a pair reads.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame<'a> {
    pub(crate) world: &'a [ConvexPolygon],
    pub(crate) shapes: &'a [Shape],
    pub(crate) bodies: &'a [Body],
    pub(crate) period_m: f64,
    pub(crate) laws: Laws,
    /// The drift just taken (s).
    pub(crate) tau_s: f64,
    /// The excess pore pressure (Pa).
    pub(crate) pressure_pa: f64,
}

/// The velocity of the contact point of `b` relative to that of `a`.
#[inline]
fn relative_velocity(a: &Body, b: &Body, arm_a: Vec2, arm_b: Vec2) -> Vec2 {
    (b.velocity + arm_b.perp() * b.angular_velocity)
        - (a.velocity + arm_a.perp() * a.angular_velocity)
}

/// Evaluates `pair` in `frame`: charges the previous forces' work over the drift just
/// taken, finds the overlap, sets the new forces and history, and returns the ledger
/// terms; `None` for a pair that did not touch and that its cached travel bound or
/// separating edge shows still apart: nothing is charged and nothing changes (its terms
/// would all be zero). `bodies` are the bodies of the pair's shapes.
pub(crate) fn evaluate(pair: &mut Pair, bodies: [u32; 2], frame: &Frame<'_>) -> Option<Delta> {
    let laws = &frame.laws;
    let (ba, bb) = (
        &frame.bodies[bodies[0] as usize],
        &frame.bodies[bodies[1] as usize],
    );
    // Apart before by more than the bodies have moved since: still apart (the bound is
    // only kept for pairs that do not touch, and starts at zero).
    let travel = ba.travel_m + bb.travel_m;
    if travel - pair.travel_then_m < pair.clear_m {
        return None;
    }
    let (sa, sb) = (
        &frame.shapes[pair.a as usize],
        &frame.shapes[pair.b as usize],
    );
    let periods = pair.image + bb.image - ba.image;
    // polyclip's coherence certificates take `b`'s shifted polygon for the exact image of
    // its body's pose: the product k·L is exact for |k| ≤ 2 (twice L is exact, three times
    // it need not be), and a candidate pair is at most two periods off, its world polygons
    // lying in or next to [0, L).
    debug_assert!(
        periods.abs() <= 2,
        "pair ({}, {}) is {periods} periods apart",
        pair.a,
        pair.b
    );
    let shift = periods as f64 * frame.period_m;
    let (pa, pb) = (&frame.world[pair.a as usize], &frame.world[pair.b as usize]);
    let offset = Vec2::new(shift, 0.0);
    let gap = pair
        .separating
        .and_then(|axis| still_separates(axis, pa, pb, offset));
    let separated = gap.is_some();
    if let (Some(gap), false) = (gap, pair.touching) {
        // Apart before and still apart: nothing to charge, nothing changes. The margin
        // covers the rounding of the gap and of the world polygons, and that of the
        // positions summed over the drifts (about 1e-18 m a drift).
        pair.clear_m = gap * (1.0 - 1e-9) - 1e-6 * (sa.bound_m + sb.bound_m);
        pair.travel_then_m = travel;
        return None;
    }
    let tau = frame.tau_s;
    let p = frame.pressure_pa;
    let spring_before = pair.spring_energy_j;
    // The bodies' travel is the odometer: each body's bounds its shapes' vertices' motion,
    // the drifts' rounding included (see `step::travelled`), and their sum rounds by at
    // most the `2ε` of the reading that `contact_coherent` allows. The hint and its
    // certificate are updated where they are kept, and stay there (see below): a copy on
    // the stack, stored whole and read back a field at a time, stalled the load wherever
    // the stack's alignment split the store across cache lines (a third of a step's time
    // in `cargo bench`'s frame).
    let contact = if separated {
        None
    } else {
        contact_coherent(pa, pb, offset, travel, &mut pair.crossing)
    };

    // The previous evaluation's forces over the drift just taken, at its arms: charged
    // after the overlap (which does not need them) and before the pair is overwritten,
    // so that no partial sum is kept across the call.
    let mut d = Delta::default();
    if pair.touching {
        pair.charge(
            relative_velocity(ba, bb, pair.arm_a, pair.arm_b) * (0.5 * tau),
            p,
            &mut d,
        );
    }
    match contact {
        None => {
            let (a, b, image) = pair.key();
            let separating = if separated {
                pair.separating
            } else {
                find_separating(pa, pb, offset)
            };
            *pair = Pair::new(a, b, image);
            pair.separating = separating;
        }
        Some(ov) => {
            let n = ov.normal;
            let t = n.perp();
            let chord = ov.chord_length;
            let arm_a = ov.chord_midpoint - ba.position;
            let arm_b = ov.chord_midpoint - (bb.position + Vec2::new(shift, 0.0));
            let inv_lc = 0.5 * (sa.inv_radius_per_m + sb.inv_radius_per_m);
            let (elastic, k_n) = match laws.inv_reference_chord {
                None => (laws.yh * ov.area * inv_lc, laws.yh * chord * inv_lc),
                Some(inv_l0) => (
                    laws.yh * ov.area * chord * inv_lc * inv_l0,
                    laws.yh * chord * chord * inv_lc * inv_l0,
                ),
            };
            let v = relative_velocity(ba, bb, arm_a, arm_b);
            let (v_n, v_t) = (v.dot(n), v.dot(t));
            let inv_m = ba.inv_mass + bb.inv_mass;
            // The normal damper 2ζ·√(m_eff·k_n); two bodies of infinite mass (the blocks,
            // one driven) get none.
            let c_n = if inv_m > 0.0 {
                2.0 * laws.zeta * (k_n / inv_m).sqrt()
            } else {
                0.0
            };
            let damping_n = -c_n * v_n;
            let pull = if laws.wetted { -laws.h * chord } else { 0.0 };
            // The friction cap: the elastic force, less the pressure pull when it acts.
            let cap = laws.mu * (elastic + p * pull).max(0.0);
            let (tangential, tangential_damping, xi, k_t) = match laws.sliding {
                None => {
                    let k_t = laws.kappa * k_n;
                    let xi_trial = if pair.touching { pair.xi_m } else { 0.0 } + v_t * tau;
                    // 2ζ·√(m_eff·k_t), with k_t = κ·k_n.
                    let damping_t = -c_n * laws.sqrt_kappa * v_t;
                    let trial = -k_t * xi_trial + damping_t;
                    if trial.abs() <= cap {
                        (trial, damping_t, xi_trial, k_t)
                    } else {
                        let capped = cap.copysign(trial);
                        // ξ rescaled so that the spring carries what the damper does not.
                        let xi = if k_t > 0.0 {
                            -(capped - damping_t) / k_t
                        } else {
                            0.0
                        };
                        (capped, damping_t, xi, k_t)
                    }
                }
                Some(v_reg) => (
                    -cap * v_t / (v_t * v_t + v_reg * v_reg).sqrt(),
                    0.0,
                    0.0,
                    0.0,
                ),
            };
            // Every field but the pair's identity and its crossing hint, which
            // `contact_coherent` has just updated in place: reading the hint back whole
            // after the call's narrower stores would stall. The pattern names every field,
            // so that a new one cannot be missed.
            let Pair {
                a: _,
                b: _,
                image: _,
                touching,
                xi_m,
                normal,
                chord_m,
                area_m2,
                arm_a: pair_arm_a,
                arm_b: pair_arm_b,
                elastic_n,
                damping_n: pair_damping_n,
                tangential_n,
                tangential_damping_n,
                pull_per_pa,
                spring_energy_j,
                stiffness_n_m,
                separating,
                clear_m,
                travel_then_m,
                crossing: _,
            } = pair;
            *touching = true;
            *xi_m = xi;
            *normal = n;
            *chord_m = chord;
            *area_m2 = ov.area;
            *pair_arm_a = arm_a;
            *pair_arm_b = arm_b;
            *elastic_n = elastic;
            *pair_damping_n = damping_n;
            *tangential_n = tangential;
            *tangential_damping_n = tangential_damping;
            *pull_per_pa = pull;
            *spring_energy_j = 0.5 * k_t * xi * xi;
            *stiffness_n_m = k_n + k_t;
            *separating = None;
            *clear_m = 0.0;
            *travel_then_m = 0.0;
            // The new forces over the drift just taken, at the new arms.
            pair.charge(v * (0.5 * tau), p, &mut d);
        }
    }
    d.spring_change = pair.spring_energy_j - spring_before;
    let spring_work = d.tangential_work - d.tangential_damping_work;
    d.slip_heat = -spring_work - d.spring_change;
    Some(d)
}

impl Pair {
    /// The contact force on `b` (on `a` it is opposite), pressure not included.
    #[inline]
    pub(crate) fn contact_force(&self) -> Vec2 {
        self.normal * (self.elastic_n + self.damping_n) + self.normal.perp() * self.tangential_n
    }

    /// The pressure pull on `b` per pascal.
    #[inline]
    pub(crate) fn pull_unit(&self) -> Vec2 {
        self.normal * self.pull_per_pa
    }

    /// Adds the work of this pair's forces over the relative displacement `dv` of `b`'s
    /// contact point (at excess pressure `p`) to `d`.
    #[inline]
    fn charge(&self, dv: Vec2, p: f64, d: &mut Delta) {
        let (along_n, along_t) = (dv.dot(self.normal), dv.dot(self.normal.perp()));
        d.normal_work += self.elastic_n * along_n;
        d.normal_damping_work += self.damping_n * along_n;
        d.tangential_work += self.tangential_n * along_t;
        d.tangential_damping_work += self.tangential_damping_n * along_t;
        d.pressure_work += p * self.pull_per_pa * along_n;
    }
}
