//! Every input pair by one call, [`State::from_pair`], and warm-started,
//! [`State::from_pair_warm`]: Newton on the warm state's own equation (or, for a mixture,
//! on its saturation line), accepted only where no other state can have the pair and
//! clear of every boundary, else the pair's general solve.
//!
//! A warm start is what a simulation has: the previous step's state, a small change away.
//! From there Newton on one equation settles in two or three evaluations, where the
//! general solves first find which region, or which piece of an isotherm, holds the state.
//! The acceptance tests are the general solves' own facts about each pair (which pieces of
//! an isotherm or an isobar are monotone, where two states share the pair), so that the
//! result is the state the general solve would give, to its tolerance, or the general
//! solve runs.

use crate::constants::{P_MAX, P_MAX_5, P_MIN, PC, R, T_13, T_MAX, T_MIN, TC};
use crate::error::Pair;
use crate::flash::{clear_inside, clear_of_pressure_limits, newton1, newton2_capped};
use crate::point::Point;
use crate::saturation::{self, Line, Saturation};
use crate::state::{Region, State};
use crate::{Error, region1, region2, region3, region5};

/// One of the two properties a pair fixes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Prop {
    P,
    T,
    V,
    U,
    H,
    S,
}

impl Prop {
    /// The pair's two properties, in its order; `None` for (p,x) and (T,x), which need no
    /// solve.
    fn of(pair: Pair) -> Option<(Prop, Prop)> {
        use Prop::*;
        Some(match pair {
            Pair::PT => (P, T),
            Pair::UV => (U, V),
            Pair::TV => (T, V),
            Pair::PH => (P, H),
            Pair::PS => (P, S),
            Pair::PU => (P, U),
            Pair::PV => (P, V),
            Pair::HS => (H, S),
            Pair::TH => (T, H),
            Pair::TS => (T, S),
            Pair::TU => (T, U),
            Pair::PX | Pair::TX => return None,
        })
    }

    fn value(self, pt: &Point) -> f64 {
        match self {
            Prop::P => pt.p,
            Prop::T => pt.t,
            Prop::V => pt.v,
            Prop::U => pt.u,
            Prop::H => pt.h,
            Prop::S => pt.s,
        }
    }

    /// The scale residuals are measured against: |y|, but not below R·T for h and u, nor
    /// R for s (u and s vanish at the triple point).
    fn scale(self, target: f64, t: f64) -> f64 {
        match self {
            Prop::P | Prop::T | Prop::V => target.abs(),
            Prop::U | Prop::H => target.abs().max(R * t),
            Prop::S => target.abs().max(R),
        }
    }

    /// ((∂y/∂p)_T, (∂y/∂T)_p) on a Gibbs equation: dh = T ds + v dp, the Maxwell relation
    /// (∂s/∂p)_T = −(∂v/∂T)_p and u = h − p·v.
    fn grad_pt(self, pt: &Point) -> (f64, f64) {
        match self {
            Prop::P => (1.0, 0.0),
            Prop::T => (0.0, 1.0),
            Prop::V => (pt.dv_dp(), pt.dv_dt()),
            Prop::U => (pt.du_dp(), pt.du_dt()),
            Prop::H => (pt.v * (1.0 - pt.t * pt.alpha_v), pt.cp),
            Prop::S => (-pt.dv_dt(), pt.cp / pt.t),
        }
    }

    /// ((∂y/∂ρ)_T, (∂y/∂T)_ρ) on Eq. 28, written with (∂p/∂T)_ρ = α_v/κ_T and
    /// (∂p/∂ρ)_T = v/κ_T: (∂u/∂v)_T = T(∂p/∂T)_v − p, (∂s/∂v)_T = (∂p/∂T)_v.
    fn grad_rho_t(self, pt: &Point) -> (f64, f64) {
        let (v, dpdt) = (pt.v, pt.dpdt_v());
        match self {
            Prop::P => (v / pt.kappa_t, dpdt),
            Prop::T => (0.0, 1.0),
            Prop::V => (-v * v, 0.0),
            Prop::U => (v * v * (pt.p - pt.t * dpdt), pt.cv),
            Prop::H => (v * v * (1.0 / pt.kappa_t - pt.t * dpdt), pt.cv + v * dpdt),
            Prop::S => (-v * v * dpdt, pt.cv / pt.t),
        }
    }
}

/// The warm state's equation and the coordinates it takes: (p, T) for the Gibbs
/// equations of regions 1, 2 and 5, (ρ, T) for Eq. 28.
#[derive(Clone, Copy)]
struct Equation {
    eq: fn(f64, f64) -> Point,
    density: bool,
}

impl Equation {
    fn of(region: Region) -> Option<Equation> {
        let gibbs = |eq| Some(Equation { eq, density: false });
        match region {
            Region::One => gibbs(region1::point),
            Region::Two => gibbs(region2::point),
            Region::Five => gibbs(region5::point),
            Region::Three => Some(Equation {
                eq: region3::point,
                density: true,
            }),
            Region::Four => None,
        }
    }

    /// The first coordinate of a point: p, or ρ.
    fn first(self, pt_p: f64, pt_v: f64) -> f64 {
        if self.density { 1.0 / pt_v } else { pt_p }
    }

    /// Whether `prop` is one of the equation's coordinates, and which (0 the first, 1 T).
    fn coordinate(self, prop: Prop) -> Option<usize> {
        match (prop, self.density) {
            (Prop::T, _) => Some(1),
            (Prop::P, false) | (Prop::V, true) => Some(0),
            _ => None,
        }
    }

    /// The first coordinate that `prop` = `value` fixes.
    fn fixed(self, prop: Prop, value: f64) -> f64 {
        if prop == Prop::V { 1.0 / value } else { value }
    }

    fn grad(self, prop: Prop, pt: &Point) -> (f64, f64) {
        if self.density {
            prop.grad_rho_t(pt)
        } else {
            prop.grad_pt(pt)
        }
    }
}

/// The warm Newton's tolerances in T (at a given p, or ρ on Eq. 28): the residual within
/// 1e-14 of its scale, as the general solves' Newton from the backward equations
/// (`gibbs_from_backward`) and their outer solves ask, or a step within 1e-14 of T (3e-12 K
/// at 300 K), as the equations' round-off can be as large as that tolerance (liquid
/// water's h at 300 K carries about 1e-14 of itself).
const WARM_TOL_T: (f64, f64) = (1e-14, 1e-14);
/// The same in p or ρ along an isotherm, which the values fix less closely: the residual
/// within 4 ulp (1e-14 of h would leave p loose where the pair fixes it badly: 2e-4 Pa in
/// the gas at 1 Pa and 2250 K), or a step within 1e-13 of the coordinate (a liquid's p at
/// 620 K is fixed by its h to about 1e-14 of itself).
const WARM_TOL_P: (f64, f64) = (4.0 * f64::EPSILON, 1e-13);

/// `state`'s single phase as a point of its equation, derivatives and all; `None` for a
/// mixture.
fn point_of(state: &State) -> Option<Point> {
    Some(Point {
        p: state.p(),
        t: state.t(),
        v: state.v(),
        u: state.u(),
        h: state.h(),
        s: state.s(),
        cp: state.cp()?,
        cv: state.cv(),
        w2: state.w()?.powi(2),
        alpha_v: state.alpha_v()?,
        kappa_t: state.kappa_t()?,
    })
}

/// Newton for (`a`, `b`) on `warm`'s own equation; the point if it settles to round-off.
/// The first step is taken from `warm` with the derivatives it carries, so that a small
/// change costs two evaluations, not three. A property that is one of the equation's
/// coordinates is then held at its value exactly, and the solve is in the other
/// coordinate alone (both: no solve).
fn single_newton(
    eqn: Equation,
    a: (Prop, f64),
    b: (Prop, f64),
    warm: &State,
) -> Option<(Point, u32)> {
    let eval =
        |x: f64, t: f64| (x > 0.0 && 0.5 * T_MIN < t && t < 1.5 * T_MAX).then(|| (eqn.eq)(x, t));
    let residual = |(prop, target): (Prop, f64), pt: &Point| {
        let scale = prop.scale(target, pt.t);
        ((prop.value(pt) - target) / scale, scale)
    };
    // The scaled residuals and Jacobian (rows a, b; columns the coordinates) at `pt`.
    let system = |pt: &Point| {
        let ((ra, sa), (rb, sb)) = (residual(a, pt), residual(b, pt));
        let ((a1, a2), (b1, b2)) = (eqn.grad(a.0, pt), eqn.grad(b.0, pt));
        ((ra, rb), [a1 / sa, a2 / sa, b1 / sb, b2 / sb])
    };
    let (x0, t0) = (eqn.first(warm.p(), warm.v()), warm.t());
    let predicted = point_of(warm).and_then(|pt| {
        let ((ra, rb), [a1, a2, b1, b2]) = system(&pt);
        let det = a1 * b2 - a2 * b1;
        let (dx, dt) = ((ra * b2 - rb * a2) / det, (a1 * rb - b1 * ra) / det);
        let (x, t) = (x0 - dx, t0 - dt);
        (det.is_finite() && det != 0.0 && dx.abs() < 0.5 * x0 && dt.abs() < 0.05 * t0)
            .then_some((x, t))
    });
    let (x0, t0) = predicted.unwrap_or((x0, t0));
    match (eqn.coordinate(a.0), eqn.coordinate(b.0)) {
        (Some(_), Some(_)) => {
            let (fixed_a, fixed_b) = (eqn.fixed(a.0, a.1), eqn.fixed(b.0, b.1));
            let (x, t) = if eqn.coordinate(a.0) == Some(0) {
                (fixed_a, fixed_b)
            } else {
                (fixed_b, fixed_a)
            };
            eval(x, t).map(|pt| (pt, 1))
        }
        (Some(axis), None) | (None, Some(axis)) => {
            let (fixed, free) = if eqn.coordinate(a.0).is_some() {
                (a, b)
            } else {
                (b, a)
            };
            let held = eqn.fixed(fixed.0, fixed.1);
            if axis == 0 {
                newton1(t0, 0.5 * T_MIN, WARM_TOL_T, |t| {
                    let pt = eval(held, t)?;
                    let (r, scale) = residual(free, &pt);
                    Some((pt, r, eqn.grad(free.0, &pt).1 / scale))
                })
            } else {
                newton1(x0, 0.0, WARM_TOL_P, |x| {
                    let pt = eval(x, held)?;
                    let (r, scale) = residual(free, &pt);
                    Some((pt, r, eqn.grad(free.0, &pt).0 / scale))
                })
            }
        }
        (None, None) => newton2_capped(8, x0, t0, |x, t| {
            let pt = eval(x, t)?;
            let (r, jacobian) = system(&pt);
            Some((pt, r, jacobian))
        }),
    }
}

/// Below this temperature liquid water's s and u are not monotone along an isotherm
/// (α_v < 0 on the saturated liquid below 277.1333 K), and (T,s), (T,u) can have three
/// states.
const T_ISOTHERM_MONOTONE_SU: f64 = 277.5;
/// Above this temperature liquid water's h falls monotonically along an isotherm from h′
/// (its minimum leaves the range at 613.01 K), and (T,h) has one state.
const T_ISOTHERM_MONOTONE_H: f64 = 613.1;
/// Below this temperature liquid water's v along an isobar can pass through its density
/// maximum within IF97's range, and (p,v) have two states; above it v is larger than at
/// 273.15 K at every pressure, so the state on the rising branch is the only one.
const T_ISOBAR_DENSITY: f64 = 300.0;

/// Whether a single-phase point of `region` that has the pair (`a`, `b`) is the only state
/// that has it: clear inside its region ([`clear_inside`]: away from every boundary, where
/// IF97's equations overlap or leave gaps), inside the pressure limits where the pair does
/// not fix p, and off the stretches where the pair is not single-valued.
fn unique_single(region: Region, pt: &Point, a: Prop, b: Prop) -> bool {
    let has = |prop| a == prop || b == prop;
    let fixes_p = has(Prop::P);
    // A given p must lie in the range as given, as the general solve checks it; a solved
    // one a part in 10⁹ inside it, where the general solve decides.
    let p_max = if region == Region::Five {
        P_MAX_5
    } else {
        P_MAX
    };
    let in_range = if fixes_p {
        P_MIN <= pt.p && pt.p <= p_max
    } else {
        clear_of_pressure_limits(region, pt.p)
    };
    let clear = clear_inside(region, pt) && in_range;
    let liquid = region == Region::One;
    let single_valued = if has(Prop::T) && liquid {
        // (T,h): a liquid below 613.01 K shares its h with a wet mixture or another liquid;
        // (T,s), (T,u): only the coldest liquid.
        if has(Prop::H) {
            pt.t >= T_ISOTHERM_MONOTONE_H
        } else if has(Prop::S) || has(Prop::U) {
            pt.t >= T_ISOTHERM_MONOTONE_SU
        } else {
            true
        }
    } else if fixes_p && has(Prop::V) && liquid {
        pt.t >= T_ISOBAR_DENSITY
    } else {
        true
    };
    clear && single_valued && fixes_p_closely(pt, a, b)
}

/// How closely a pair that fixes T must fix p for the warm result to be taken: a change of
/// p by 1e-9 of itself must move the other value by 1e-14 of its scale, so that the
/// value's round-off leaves p within 1e-9. A dilute gas's h and u fail this (they depart
/// from the ideal gas's only in proportion to p: at 1 Pa and 2000 K p·(∂h/∂p)_T is 4e-11
/// of h), and there the general solve, which also decides at the isotherm's ends, runs.
const P_SENSITIVITY_MIN: f64 = 1e-5;

/// Whether (`a`, `b`) fix p at `pt` closely, as [`P_SENSITIVITY_MIN`] asks of the pairs
/// that fix T; true for the others.
fn fixes_p_closely(pt: &Point, a: Prop, b: Prop) -> bool {
    let free = match (a, b) {
        (Prop::T, free) | (free, Prop::T) if free != Prop::V && free != Prop::P => free,
        _ => return true,
    };
    let scale = free.scale(free.value(pt), pt.t);
    (pt.p * free.grad_pt(pt).0).abs() >= P_SENSITIVITY_MIN * scale
}

/// How far inside (0, 1) a warm mixture's quality must lie: nearer the saturated phases,
/// the general solve decides between the mixture and the single phase beyond.
const X_MARGIN: f64 = 1e-9;
/// How far below T_c a warm mixture must lie, where the saturated phases separate and the
/// general solves' near-critical handling is not needed.
const T_MIXTURE_MAX: f64 = TC - 1.0;
/// How far from 623.15 K, where the saturated phases change equation, a warm mixture must
/// lie (and from 273.15 K): there IF97's equations overlap or leave gaps, and the general
/// solve decides between the mixture and the single phase beside it.
const T_13_MARGIN: f64 = 0.2;

fn clear_of_623(t: f64) -> bool {
    T_MIN + T_13_MARGIN <= t && (t - T_13).abs() >= T_13_MARGIN
}

/// The quality at which the mixture of `sat` has `prop` = `target`, if it lies inside
/// ([`X_MARGIN`]) the two-phase range.
fn quality(sat: &Saturation, prop: Prop, target: f64) -> Option<f64> {
    let (l, g) = (prop.value(&sat.liquid), prop.value(&sat.vapour));
    let x = (target - l) / (g - l);
    (X_MARGIN < x && x < 1.0 - X_MARGIN).then_some(x)
}

/// The warm (h,s) mixture: Newton in T on x_h(T) − x_s(T), the difference of the qualities
/// h and s give on the saturation line at T (the general solve's function, see
/// `hs_mixture`), with its derivative from the phases' slopes along the line,
/// dy/dT = (∂y/∂T)_p + (∂y/∂p)_T·dp_s/dT.
///
/// The start is a second-order step from the warm mixture (T₀, h₀, s₀, v₀), so that a
/// small change lands within Newton's tolerance at the first saturation evaluation. With
/// g = h − T·s, x_h = x_s at T is F(T) = h − T·s − g′ − x_s·(g″ − g′) = 0, x_s the quality
/// s gives, and along the line dg′/dT = −s′ + v′·dp_s/dT (Eq. 7 or 28 at p_s(T)); with the
/// [`Line`] the mixture keeps (γ = (g″ − g′)/(s″ − s′),
/// c = (v″ − v′)·p_s′/(s″ − s′), the phases' ds/dT and the mixture's dv/dT), about T₀:
///
/// - F(T₀) = (h − h₀) − (T₀ + γ)·(s − s₀),
/// - −F′(T₀) = v₀·p_s′ + c·(s − s₀) − γ·ds/dT,
/// - −F″(T₀) = dv/dT·p_s′ − (2c − 1)·ds/dT + v₀·p_s″,
///
/// with ds/dT at the quality s gives, dv/dT at the mixture's. F″ drops γ's products with
/// the phases' d²s/dT² and their change of ds/dT with s (γ is 1.9 mK at 373.15 K, 2.1 mK
/// at 640 K), which would need the basic equations' third derivatives: at 640 K they are
/// 3e-4 of F″, a few 1e-11 K of a 4 mK step. The step d₁ = F/(−F′) is then corrected by
/// −½F″·d₁²/F′. One step of 10 J/kg and 0.01 J/(kg·K) from 373.15 K, x = 0.5, lands
/// within 5e-13 K of the root, where the first order alone lands 1.2e-9 K off (γ's term
/// alone 6e-9 K), and Newton's first evaluation is its last. A mixture without a kept
/// line (a deserialized one) starts from its own T.
fn hs_mixture_warm(h: f64, s: f64, warm: &State) -> Option<State> {
    let t0 = warm
        .line()
        .and_then(|line| hs_predict(h, s, warm, line))
        .unwrap_or(warm.t());
    let along = |prop: Prop, pt: &Point, dpdt: f64| {
        let (dp, dt) = prop.grad_pt(pt);
        dt + dp * dpdt
    };
    let (sat, iterations) = newton1(t0, T_MIN, WARM_TOL_T, |t| {
        if !(T_MIN < t && t <= T_MIXTURE_MAX) {
            return None;
        }
        let sat = saturation::at_temperature_near(t, warm.phases()).ok()?;
        let (l, g) = (&sat.liquid, &sat.vapour);
        let (dh, ds) = (g.h - l.h, g.s - l.s);
        let (x_h, x_s) = ((h - l.h) / dh, (s - l.s) / ds);
        let slope = |prop: Prop, y: f64, dy: f64| {
            let (dl, dg) = (along(prop, l, sat.dpdt), along(prop, g, sat.dpdt));
            // d/dT of (y − y′)/(y″ − y′).
            (-dl * dy - (y - prop.value(l)) * (dg - dl)) / (dy * dy)
        };
        let dr = slope(Prop::H, h, dh) - slope(Prop::S, s, ds);
        Some((sat, x_h - x_s, dr))
    })?;
    let ok = clear_of_623(sat.t) && sat.t <= T_MIXTURE_MAX;
    let (x_h, x_s) = (quality(&sat, Prop::H, h)?, quality(&sat, Prop::S, s)?);
    (ok && (x_h - x_s).abs() <= 1e-12).then(|| State::mixture(&sat, 0.5 * (x_h + x_s), iterations))
}

/// [`hs_mixture_warm`]'s start: the second-order step from the mixture `warm` along its
/// `line`; `None` where the step is not finite or not small (5 % of T, its second-order
/// part under half its first).
fn hs_predict(h: f64, s: f64, warm: &State, line: &Line) -> Option<f64> {
    let (t0, dpdt, ds) = (warm.t(), warm.dpdt_v(), s - warm.s());
    let d2pdt2 = crate::region4::p_sat_curvature(t0);
    let (gap, clapeyron) = (line.dg / line.ds, line.dv * dpdt / line.ds);
    let f = (h - warm.h()) - (t0 + gap) * ds;
    // ds/dT along the line at the quality s gives.
    let x_s = warm.x()? + ds / line.ds;
    let [liquid, vapour] = line.t_ds_dt;
    let ds_dt = (liquid + x_s * (vapour - liquid)) / t0;
    let slope = warm.v() * dpdt + clapeyron * ds - gap * ds_dt;
    let curvature = line.dv_dt * dpdt - (2.0 * clapeyron - 1.0) * ds_dt + warm.v() * d2pdt2;
    let first = f / slope;
    let second = -0.5 * curvature * first * first / slope;
    let step = first + second;
    (step.is_finite() && step.abs() < 0.05 * t0 && second.abs() < 0.5 * first.abs())
        .then_some(t0 + step)
}

/// The warm mixture for a pair that fixes p or T: the saturation line there and the
/// quality of the other property, where no single phase shares it.
fn mixture_warm(a: (Prop, f64), b: (Prop, f64), warm: &State) -> Option<State> {
    let sat = match (a.0, b.0) {
        (Prop::P, _) => {
            let p = a.1;
            // Above 623.15 K's p_s the phases are region 3's; within 0.1 % of p_c the
            // general solve's near-critical handling decides.
            if !(crate::region4::p_sat(T_MIN) <= p && p <= PC * (1.0 - 1e-3)) {
                return None;
            }
            saturation::at_pressure_near(p, warm.phases()).ok()?
        }
        (Prop::T, _) => {
            let t = a.1;
            if !(T_MIN <= t && t <= T_MIXTURE_MAX) {
                return None;
            }
            saturation::at_temperature_near(t, warm.phases()).ok()?
        }
        (Prop::H, Prop::S) => return hs_mixture_warm(a.1, b.1, warm),
        _ => return None,
    };
    if !clear_of_623(sat.t) {
        return None;
    }
    let (prop, target) = b;
    let x = quality(&sat, prop, target)?;
    if a.0 == Prop::T {
        // Along an isotherm a liquid shares a mixture's h below 558.45 K (where it reaches
        // above h′ by 100 MPa), and s or u in the coldest water: the general solve names
        // both states.
        let shared = match prop {
            Prop::H => sat.t < T_ISOTHERM_MONOTONE_H && target <= region1::point(P_MAX, sat.t).h,
            Prop::S | Prop::U => sat.t < T_ISOTHERM_MONOTONE_SU,
            _ => false,
        };
        if shared {
            return None;
        }
    }
    Some(State::mixture(&sat, x, 0))
}

/// The warm attempt: `None` where the general solve must decide.
fn warm_attempt(pair: Pair, first: f64, second: f64, warm: &State) -> Option<State> {
    let (pa, pb) = Prop::of(pair)?;
    if !(first.is_finite() && second.is_finite()) {
        return None;
    }
    let (a, b) = ((pa, first), (pb, second));
    match warm.region() {
        Region::Four => mixture_warm(a, b, warm),
        region => {
            let eqn = Equation::of(region)?;
            let (pt, iterations) = single_newton(eqn, a, b, warm)?;
            // Newton settles to round-off; a point that does not have the pair (a
            // divergent step that happened to stall) is no answer.
            let close = |(prop, target): (Prop, f64)| {
                (prop.value(&pt) - target).abs() <= 1e-11 * prop.scale(target, pt.t)
            };
            (close(a) && close(b) && unique_single(region, &pt, pa, pb))
                .then(|| State::single(region, &pt, iterations))
        }
    }
}

impl State {
    /// The state with the values `first` and `second` of `pair`'s two quantities, in
    /// their order ([`Pair::quantities`]): the pair's own constructor, as
    /// [`State::from_pt`], [`State::from_ph`], … .
    ///
    /// # Errors
    /// Those of the pair's constructor.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::{Pair, State};
    ///
    /// let steam = State::from_pair(Pair::PH, 3e6, 3e6)?;
    /// assert_eq!(steam, State::from_ph(3e6, 3e6)?);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_pair(pair: Pair, first: f64, second: f64) -> Result<State, Error> {
        match pair {
            Pair::PT => State::from_pt(first, second),
            Pair::PX => State::from_px(first, second),
            Pair::TX => State::from_tx(first, second),
            Pair::UV => State::from_uv(first, second),
            Pair::TV => State::from_tv(first, second),
            Pair::PH => State::from_ph(first, second),
            Pair::PS => State::from_ps(first, second),
            Pair::PU => State::from_pu(first, second),
            Pair::PV => State::from_pv(first, second),
            Pair::HS => State::from_hs(first, second),
            Pair::TH => State::from_th(first, second),
            Pair::TS => State::from_ts(first, second),
            Pair::TU => State::from_tu(first, second),
        }
    }

    /// [`State::from_pair`] started from `warm`, a nearby state (typically the previous
    /// step's): the same state, to the solvers' tolerance, in fewer evaluations.
    ///
    /// From a single-phase `warm`, Newton on its region's basic equation, in (p, T) or on
    /// Eq. 28 in (ρ, T), with a property that is one of those coordinates held exactly; from
    /// a mixture, the saturation line at the pair's p or T, or ((h,s)) Newton in T along
    /// it. The result is taken only if it has the pair to round-off, lies clear inside its
    /// region (as [`State::from_hs`]'s fast path: 0.2 K from 273.15 K, 623.15 K, B23 and
    /// 1073.15 K, a part in 10⁶ of p_s from the saturation line, 1 K and 1 MPa from the
    /// critical point; a mixture's quality 1e-9 inside (0, 1) and 1 K below T_c) and where
    /// no other state has the pair: a liquid's (T,h) above 613.1 K, its (T,s) and (T,u)
    /// above 277.5 K, its (p,v) above 300 K, a mixture's (T,h) above the liquid's h at
    /// 100 MPa. Everywhere else, and wherever Newton does not settle in 8 steps, the
    /// pair's general solve runs, so an ambiguity or a bound is reported as there. (u,v)
    /// is [`State::from_uv_warm`]; (p,T) needs no start, and (p,x) and (T,x) none but the
    /// saturated densities'.
    ///
    /// A mixture above 623.15 K (and 1 K below T_c) keeps its saturated phases' densities,
    /// which its equality, printed and serialized forms leave out: from it, every pair
    /// that stays a mixture within 0.1 K starts the density solve for the phases (Newton
    /// on R7-97 Eq. 28 at p_s(T)) from them, moved along the saturation line, in place of
    /// the auxiliary densities the cold solve starts from. Both are accepted by the same
    /// round-off test of Eq. 28's pressure, so they agree to that round-off (not always to
    /// the bit: Newton's last iterate depends on its start).
    ///
    /// # Errors
    /// As [`State::from_pair`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::{Pair, State};
    ///
    /// // A turbine's expansion in small steps of enthalpy at falling pressure.
    /// let mut steam = State::from_pt(10e6, 800.0)?;
    /// for _ in 0..10 {
    ///     let (p, h) = (steam.p() * 0.99, steam.h() - 5e3);
    ///     steam = State::from_pair_warm(Pair::PH, p, h, &steam)?;
    ///     let cold = State::from_ph(p, h)?;
    ///     assert!((steam.t() - cold.t()).abs() < 1e-9);
    /// }
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_pair_warm(
        pair: Pair,
        first: f64,
        second: f64,
        warm: &State,
    ) -> Result<State, Error> {
        match pair {
            Pair::UV => State::from_uv_warm(first, second, warm),
            Pair::PT => State::from_pt(first, second),
            Pair::PX => State::px_near(first, second, warm.phases()),
            Pair::TX => State::tx_near(first, second, warm.phases()),
            _ => match warm_attempt(pair, first, second, warm) {
                Some(state) => Ok(state),
                None => State::from_pair(pair, first, second),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A state of each region, and the pairs that can be warm-started from it.
    fn cases() -> Vec<(&'static str, State)> {
        let pt = |p, t| State::from_pt(p, t).unwrap();
        let tx = |t, x| State::from_tx(t, x).unwrap();
        vec![
            ("liquid 3 MPa 300 K", pt(3e6, 300.0)),
            ("liquid 20 MPa 618 K", pt(20e6, 618.0)),
            ("vapour 0.1 MPa 500 K", pt(0.1e6, 500.0)),
            ("vapour 30 MPa 900 K", pt(30e6, 900.0)),
            (
                "region 3 ρ 500 650 K",
                crate::basic::region3(500.0, 650.0).unwrap(),
            ),
            ("region 3 50 MPa 700 K", pt(50e6, 700.0)),
            ("region 5 20 MPa 1500 K", pt(20e6, 1500.0)),
            ("wet 373.15 K", tx(373.15, 0.5)),
            ("wet 600 K", tx(600.0, 0.3)),
            ("wet 640 K", tx(640.0, 0.5)),
        ]
    }

    /// The pair's values of `state`, moved by a small step of each.
    fn stepped(pair: Pair, state: &State) -> (f64, f64) {
        let value = |q: Prop| match q {
            Prop::P => state.p() * (1.0 + 1e-6),
            Prop::T => state.t() + 1e-3,
            Prop::V => state.v() * (1.0 + 1e-6),
            Prop::U => state.u() + 10.0,
            Prop::H => state.h() + 10.0,
            Prop::S => state.s() + 0.01,
        };
        let (a, b) = Prop::of(pair).unwrap();
        (value(a), value(b))
    }

    const PAIRS: [Pair; 9] = [
        Pair::TV,
        Pair::PH,
        Pair::PS,
        Pair::PU,
        Pair::PV,
        Pair::HS,
        Pair::TH,
        Pair::TS,
        Pair::TU,
    ];

    /// Which (state, pair) the warm attempt must take, one step away: all but the
    /// ambiguous one, where the general solve must name both states (a cold liquid's
    /// (T,h) is shared with a wet mixture of low quality).
    fn expected(label: &str, pair: Pair) -> bool {
        !(label == "liquid 3 MPa 300 K" && pair == Pair::TH)
    }

    /// A small step from each state: the warm attempt is taken where it must be, and gives
    /// the general solve's state.
    #[test]
    fn warm_attempt_is_taken_and_agrees_with_the_general_solve() {
        let mut taken = 0;
        for (label, state) in cases() {
            for pair in PAIRS {
                let (a, b) = stepped(pair, &state);
                let cold = State::from_pair(pair, a, b);
                let warm = warm_attempt(pair, a, b, &state);
                match (&warm, &cold) {
                    (Some(w), Ok(c)) => {
                        taken += 1;
                        assert_eq!(w.region(), c.region(), "{label} {pair:?}");
                        assert!(
                            (w.t() / c.t() - 1.0).abs() < 1e-11,
                            "{label} {pair:?}: {w:?} {c:?}"
                        );
                        assert!(
                            (w.p() / c.p() - 1.0).abs() < 1e-9,
                            "{label} {pair:?}: {w:?} {c:?}"
                        );
                        assert!(
                            (w.h() - c.h()).abs() < 1e-6,
                            "{label} {pair:?}: {w:?} {c:?}"
                        );
                    }
                    (Some(w), Err(e)) => panic!("{label} {pair:?}: warm {w:?}, general {e:?}"),
                    (None, _) => {
                        assert!(
                            !expected(label, pair),
                            "{label} {pair:?}: not taken, {cold:?}"
                        )
                    }
                }
            }
        }
        assert!(taken >= 89, "{taken}");
    }

    /// From the 640 K mixture, one step away, every pair that stays a mixture starts its
    /// density solve from the phases the mixture keeps: one Newton step a phase (the cold
    /// solve takes three) and the cold solve's state to its round-off. (h,s) adds its
    /// Newton steps in T, each a saturation evaluation started from the kept phases.
    #[test]
    fn the_640_k_mixture_starts_its_density_solve_from_its_phases() {
        let wet = State::from_tx(640.0, 0.5).unwrap();
        assert!(wet.phases().is_some());
        assert!(State::from_tx(600.0, 0.5).unwrap().phases().is_none());
        assert!(State::from_pt(20e6, 640.0).unwrap().phases().is_none());
        let x_step = |state: &State, first: f64| (first, state.x().unwrap() + 1e-6);
        let cases = PAIRS
            .iter()
            .map(|&pair| (pair, stepped(pair, &wet)))
            .chain([
                (Pair::PX, x_step(&wet, wet.p() * (1.0 + 1e-6))),
                (Pair::TX, x_step(&wet, wet.t() + 1e-3)),
            ]);
        for (pair, (a, b)) in cases {
            let cold = State::from_pair(pair, a, b).unwrap();
            let warm = State::from_pair_warm(pair, a, b, &wet).unwrap();
            assert_eq!(warm.region(), Region::Four, "{pair:?}");
            assert!(warm.phases().is_some(), "{pair:?}");
            let newton_t = if pair == Pair::HS { 3 } else { 0 };
            assert!(
                warm.iterations() <= 2 + newton_t && cold.iterations() >= 6,
                "{pair:?}: {} iterations warm, {} cold",
                warm.iterations(),
                cold.iterations()
            );
            assert!(
                (warm.t() - cold.t()).abs() <= 1e-9,
                "{pair:?}: {warm:?} {cold:?}"
            );
            assert!((warm.p() / cold.p() - 1.0).abs() <= 1e-12, "{pair:?}");
            assert!(
                (warm.x().unwrap() - cold.x().unwrap()).abs() <= 1e-10,
                "{pair:?}"
            );
            assert!((warm.v() / cold.v() - 1.0).abs() <= 1e-11, "{pair:?}");
            assert!((warm.h() / cold.h() - 1.0).abs() <= 1e-12, "{pair:?}");
        }
    }

    /// The warm (h,s) mixture's second-order first step (`hs_predict`): one simulation step
    /// (h + 10 J/kg, s + 0.01 J/(kg·K)) from a mixture below 623.15 K lands within Newton's
    /// tolerance, so its first saturation evaluation is the answer (the first-order step
    /// alone lands 1.2e-9 K off at 373.15 K and needs a second); and towards mixtures
    /// 4-10 mK away it lands within 3e-11 K of their T (the first order: 1e-9 to 1e-6 K).
    #[test]
    fn the_warm_hs_mixture_takes_one_saturation_evaluation() {
        for (t, x) in [(300.0, 0.5), (373.15, 0.5), (500.0, 0.5), (600.0, 0.99)] {
            let wet = State::from_tx(t, x).unwrap();
            let (h, s) = stepped(Pair::HS, &wet);
            let warm = warm_attempt(Pair::HS, h, s, &wet).unwrap();
            let cold = State::from_hs(h, s).unwrap();
            assert_eq!(warm.iterations(), 1, "{t} K, x = {x}");
            assert!((warm.t() - cold.t()).abs() <= 1e-11, "{warm:?} {cold:?}");
            assert!((warm.x().unwrap() - cold.x().unwrap()).abs() <= 1e-11);
            for (dt, dx) in [(4e-3, 1e-6), (-4e-3, 1e-6), (1e-2, -1e-5)] {
                let target = State::from_tx(t + dt, x + dx).unwrap();
                let start = hs_predict(target.h(), target.s(), &wet, wet.line().unwrap()).unwrap();
                assert!(
                    (start - target.t()).abs() <= 3e-11,
                    "{t} K, x = {x}, towards {dt} K, {dx}: {:e} K off",
                    start - target.t()
                );
            }
        }
    }
}
