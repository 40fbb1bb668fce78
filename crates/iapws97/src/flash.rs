//! The inverse pairs: the (u,v) flash the simulation calls every step, and (p,h), (p,s).
//!
//! Each is a one-dimensional solve in T of a function that is increasing along the line it
//! follows (u at fixed v, because c_v > 0; h and s at fixed p, because c_p > 0), built on
//! a classifier that returns the stable state at (T, v) or (p, T). The classifier brings
//! in the two-phase region, so the solves cross the saturation line like any other.
//! Warm starts skip the classifier: Newton on the previous state's own equation, checked
//! against that region's bounds afterwards, and the full solve if the check fails.

use crate::boundaries::{b23_p, b23_t};
use crate::constants::{
    P_MAX, P_MAX_5, P_MIN, PC, R, RHOC, T_13, T_25, T_B23_MAX, T_MAX, T_MIN, TC, p_max,
};
use crate::error::{Bound, Error, Pair, Quantity, finite};
use crate::pairs::{Side, check_pressure, single_phase_on};
use crate::point::Point;
use crate::saturation::{self, Line, Phases, Saturation};
use crate::solve::{self, Outcome, Tolerance};
use crate::state::{Region, State};
use crate::{backward, region1, region2, region3, region4, region5};

/// The outer solves in T: residuals relative to max(|target|, R·T). The x tolerance is two
/// ulp of T: near the critical point c_p is so large that h and s move measurably between
/// neighbouring temperatures.
const OUTER_TOL: Tolerance = Tolerance {
    f: 1e-14,
    x: 4e-16,
    max_iter: 200,
};
/// The inner pressure solves at fixed (T, v): residual relative to v.
const INNER_TOL: Tolerance = Tolerance {
    f: 2.0 * f64::EPSILON,
    x: 1e-15,
    max_iter: 200,
};
/// A residual above this at the end of an outer solve means it stopped on a jump, not a
/// root: IF97's equations differ across their boundaries by up to R7-97's consistency
/// tolerances, and a target inside that gap gets the boundary state.
const JUMP_TOL: f64 = 1e-4;
/// The pressure range the inner solves may use beyond IF97's, so that the outer solves
/// can pass through states a little out of range and report the bound they cross.
const P_EXT_LO: f64 = P_MIN;
const P_EXT_HI: f64 = 1.5 * P_MAX;

/// The stable state at (T, v), with IF97's pressure limit not yet applied.
#[derive(Debug, Clone, Copy)]
enum TvState {
    Single(Region, Point, u32),
    Mixture(Saturation, f64),
}

/// Why no (T, v) state could be had at one temperature.
#[derive(Debug, Clone, Copy)]
enum TvMiss {
    /// v is below the volume at the extended pressure limit: T is too high for v.
    PressureHigh,
    /// v is above the volume at the lowest pressure: T is too low for v.
    PressureLow,
    /// Something else failed.
    Failed(Error),
}

impl From<Error> for TvMiss {
    fn from(err: Error) -> Self {
        TvMiss::Failed(err)
    }
}

impl TvState {
    fn u_and_cv(&self) -> (f64, f64) {
        match self {
            TvState::Single(_, pt, _) => (pt.u, pt.cv),
            TvState::Mixture(sat, x) => (sat.u(*x), sat.cv(*x)),
        }
    }

    fn into_state(self, iterations: u32) -> State {
        match self {
            TvState::Single(region, pt, inner) => State::single(region, &pt, iterations + inner),
            TvState::Mixture(sat, x) => State::mixture(&sat, x, iterations),
        }
    }

    fn p(&self) -> f64 {
        match self {
            TvState::Single(_, pt, _) => pt.p,
            TvState::Mixture(sat, _) => sat.p,
        }
    }

    fn t(&self) -> f64 {
        match self {
            TvState::Single(_, pt, _) => pt.t,
            TvState::Mixture(sat, _) => sat.t,
        }
    }
}

/// The pressure in `[lo, hi]` at which the Gibbs equation `eq` gives volume `v` at `t`;
/// `log` solves in ln p (gases), else in p (the liquid).
fn pressure_at_volume(
    eq: fn(f64, f64) -> Point,
    t: f64,
    v: f64,
    lo: f64,
    hi: f64,
    p0: f64,
    log: bool,
) -> Result<(Point, u32), TvMiss> {
    let outcome = if log {
        solve::increasing(lo.ln(), hi.ln(), p0.ln(), INNER_TOL, |y| {
            let pt = eq(y.exp(), t);
            Ok::<_, TvMiss>(((v - pt.v) / v, -pt.p * pt.dv_dp() / v, pt))
        })?
    } else {
        // Scaled by 1 MPa so the x tolerance means about 1e-9 Pa.
        solve::increasing(lo / 1e6, hi / 1e6, p0 / 1e6, INNER_TOL, |y| {
            let pt = eq(y * 1e6, t);
            Ok::<_, TvMiss>(((v - pt.v) / v, -1e6 * pt.dv_dp() / v, pt))
        })?
    };
    match outcome {
        Outcome::Found {
            value, iterations, ..
        } => Ok((value, iterations)),
        Outcome::Below => Err(TvMiss::PressureLow),
        Outcome::Above => Err(TvMiss::PressureHigh),
        Outcome::Stalled {
            iterations,
            residual,
        } => Err(TvMiss::Failed(Error::NoConvergence {
            pair: Pair::TV,
            first: t,
            second: v,
            iterations,
            residual,
        })),
    }
}

/// Region 3 is evaluated directly at ρ = 1/v; denser than this, its pressure is beyond
/// IF97's at every region-3 temperature (the densest region-3 state, 623.15 K and
/// 100 MPa, has 763 kg/m³), and Eq. 28 is kept away from overflow.
const RHO3_DIRECT_MAX: f64 = 1100.0;

/// The stable state at temperature `t` and specific volume `v`.
fn state_tv(t: f64, v: f64) -> Result<TvState, TvMiss> {
    let region3 = |t: f64| {
        if v * RHO3_DIRECT_MAX < 1.0 {
            Err(TvMiss::PressureHigh)
        } else {
            Ok(TvState::Single(
                Region::Three,
                region3::point(1.0 / v, t),
                0,
            ))
        }
    };
    let gas_p0 = |hi: f64| (R * t / v).clamp(P_EXT_LO, hi);
    if t <= T_13 {
        let p_s = region4::p_sat(t);
        let liquid = region1::point(p_s, t);
        if v <= liquid.v {
            let p0 = (p_s + (liquid.v - v) / (liquid.kappa_t * liquid.v)).min(P_EXT_HI);
            let (pt, it) =
                pressure_at_volume(region1::point, t, v, p_s / SLACK, P_EXT_HI, p0, false)?;
            return Ok(TvState::Single(Region::One, pt, it));
        }
        let vapour = region2::point(p_s, t);
        if v >= vapour.v {
            let (pt, it) = pressure_at_volume(
                region2::point,
                t,
                v,
                P_EXT_LO,
                p_s * SLACK,
                gas_p0(p_s),
                true,
            )?;
            return Ok(TvState::Single(Region::Two, pt, it));
        }
        let sat = Saturation {
            t,
            p: p_s,
            dpdt: region4::p_sat_and_slope(t).1,
            liquid,
            vapour,
            iterations: 0,
        };
        let x = sat.quality_at_volume(v);
        return Ok(TvState::Mixture(sat, x));
    }
    if t <= T_B23_MAX {
        if t < TC {
            let sat = saturation::at_temperature(t)?;
            if v <= sat.liquid.v {
                return region3(t);
            }
            if v < sat.vapour.v {
                let x = sat.quality_at_volume(v);
                return Ok(TvState::Mixture(sat, x));
            }
        }
        let p_b = b23_p(t);
        let boundary = region2::point(p_b, t);
        if v < boundary.v {
            return region3(t);
        }
        let (pt, it) = pressure_at_volume(
            region2::point,
            t,
            v,
            P_EXT_LO,
            p_b * SLACK,
            gas_p0(p_b),
            true,
        )?;
        return Ok(TvState::Single(Region::Two, pt, it));
    }
    let (region, eq): (Region, fn(f64, f64) -> Point) = if t <= T_25 {
        (Region::Two, region2::point)
    } else {
        (Region::Five, region5::point)
    };
    // Region 5 is not continued past 50 MPa: there the line of fixed v leaves IF97 through
    // the 1073.15 K isotherm, and the outer solve must look below it.
    let hi = if t <= T_25 {
        P_EXT_HI
    } else {
        P_MAX_5 * (1.0 + 1e-12)
    };
    let (pt, it) = pressure_at_volume(eq, t, v, P_EXT_LO, hi, gas_p0(hi), true)?;
    Ok(TvState::Single(region, pt, it))
}

/// A rough temperature for (u, v), to start the cold solve from.
fn guess_t_uv(u: f64, v: f64) -> f64 {
    let t = if v < 3e-3 {
        T_MIN + u / 4.2e3
    } else {
        T_MIN + (u - 2.375e6) / 1.6e3
    };
    t.clamp(T_MIN, T_MAX)
}

fn no_state(pair: Pair, first: f64, second: f64, bound: Bound) -> Error {
    Error::NoState {
        pair,
        first,
        second,
        bound,
    }
}

/// The (u, v) flash without a warm start.
fn uv_cold(u: f64, v: f64) -> Result<State, Error> {
    let mut miss: Option<Error> = None;
    // Whether even 273.15 K needs more than the extended pressure: then the volume, not
    // the energy, is what lies beyond IF97.
    let mut too_dense_when_coldest = false;
    // The largest volume in IF97's range is the gas at 1 µPa and 2273.15 K.
    if v > region5::point(P_MIN, T_MAX).v {
        return Err(no_state(Pair::UV, u, v, Bound::PressureMin));
    }
    let outcome = solve::increasing(T_MIN, T_MAX, guess_t_uv(u, v), OUTER_TOL, |t| {
        let scale = u.abs().max(R * t);
        match state_tv(t, v) {
            Ok(state) => {
                let (u_t, cv) = state.u_and_cv();
                Ok(((u_t - u) / scale, cv / scale, Some(state)))
            }
            // Out of the inner solve's pressure range: T is too high (or too low) for v;
            // a flat residual of the right sign makes the solve bisect away from it.
            Err(TvMiss::PressureHigh) => {
                too_dense_when_coldest |= t <= T_MIN;
                Ok((1.0, 0.0, None))
            }
            Err(TvMiss::PressureLow) => Ok((-1.0, 0.0, None)),
            Err(TvMiss::Failed(err)) => {
                miss = Some(err);
                Err(err)
            }
        }
    });
    let outcome = match outcome {
        Ok(outcome) => outcome,
        Err(err) => return Err(miss.unwrap_or(err)),
    };
    match outcome {
        Outcome::Found {
            value: Some(state),
            iterations,
            residual,
            ..
        } => {
            let (p, t) = (state.p(), state.t());
            // The bound holds to round-off: a state made at exactly 100 MPa comes back
            // within the equations' round-off of it (1e-11 in region 3).
            if p > p_max(t) * (1.0 + 1e-9) {
                return Err(no_state(Pair::UV, u, v, Bound::PressureMax));
            }
            if residual.abs() > 1e3 * OUTER_TOL.f {
                // The solve stopped on a jump between two of IF97's equations. A root may
                // still lie just beside it, in a region whose T-interval the bisection
                // passed over: look for it with each region's own local solve.
                if let Some(found) = uv_near_boundary(u, v, t) {
                    return Ok(found);
                }
                if residual.abs() > JUMP_TOL {
                    let beyond = t >= T_25 - 1e-6 && p >= P_MAX_5 * (1.0 - 1e-3);
                    return Err(if beyond {
                        no_state(Pair::UV, u, v, Bound::PressureMax)
                    } else {
                        Error::NoConvergence {
                            pair: Pair::UV,
                            first: u,
                            second: v,
                            iterations,
                            residual,
                        }
                    });
                }
            }
            Ok(state.into_state(iterations))
        }
        Outcome::Found {
            value: None,
            x: t,
            residual,
            ..
        } => uv_near_boundary(u, v, t).ok_or(no_state(
            Pair::UV,
            u,
            v,
            if residual > 0.0 {
                Bound::PressureMax
            } else {
                Bound::PressureMin
            },
        )),
        Outcome::Below if too_dense_when_coldest => {
            Err(no_state(Pair::UV, u, v, Bound::PressureMax))
        }
        Outcome::Below => Err(no_state(Pair::UV, u, v, Bound::TemperatureMin)),
        Outcome::Above => Err(no_state(Pair::UV, u, v, Bound::TemperatureMax)),
        Outcome::Stalled {
            iterations,
            residual,
        } => Err(Error::NoConvergence {
            pair: Pair::UV,
            first: u,
            second: v,
            iterations,
            residual,
        }),
    }
}

/// The smallest residual a Newton iteration has met, with its point, and the test that
/// ends the iteration at round-off: once a step fails to halve a residual already below
/// `floor`, the better of the last two points is the answer.
struct Best<V> {
    seen: Option<(f64, V)>,
}

impl<V> Default for Best<V> {
    fn default() -> Self {
        Self { seen: None }
    }
}

impl<V: Copy> Best<V> {
    /// The point to stop at, if the residual `size` at `pt` shows the iteration has
    /// stalled below `floor`; else `pt` is kept if it is the best so far.
    #[inline]
    fn stalled(&mut self, size: f64, pt: V, floor: f64) -> Option<V> {
        if let Some((last, last_pt)) = self.seen {
            if size > 0.5 * last && last < floor {
                return Some(if size < last { pt } else { last_pt });
            }
        }
        if self.seen.is_none_or(|(last, _)| size < last) {
            self.seen = Some((size, pt));
        }
        None
    }
}

/// Newton in (p, T) on one Gibbs equation from a warm start; `None` if it does not settle.
///
/// It stops once both residuals are within 2e-14 of their scales, or once a step fails to
/// halve the larger of them while it is below 1e-12: the residuals have then reached the
/// equation's round-off (a liquid's p is so ill-conditioned by its small compressibility
/// that a criterion on the step in p would never be met).
fn uv_newton_gibbs(
    eq: fn(f64, f64) -> Point,
    u: f64,
    v: f64,
    p0: f64,
    t0: f64,
) -> Option<(Point, u32)> {
    let (mut p, mut t) = (p0, t0);
    let mut best = Best::default();
    for iter in 1..=12 {
        let pt = eq(p, t);
        let (rv, ru) = (pt.v - v, pt.u - u);
        let size = (rv.abs() / v).max(ru.abs() / u.abs().max(R * t));
        if size <= 2e-14 {
            return Some((pt, iter));
        }
        if let Some(settled) = best.stalled(size, pt, 1e-12) {
            return Some((settled, iter));
        }
        let (a, b, c, d) = (pt.dv_dp(), pt.dv_dt(), pt.du_dp(), pt.du_dt());
        let det = a * d - b * c;
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        let p_new = p - (rv * d - ru * b) / det;
        t -= (a * ru - c * rv) / det;
        // A step that leaves the positive pressures is too long: shorten it.
        p = if p_new > 0.0 { p_new } else { 0.1 * p };
        if !(t.is_finite() && T_MIN * 0.5 < t && t < T_MAX * 1.5) {
            return None;
        }
    }
    None
}

/// The (u, v) state in Gibbs region `region` (1, 2 or 5) by Newton from (p0, t0); `None`
/// unless it converges inside that region.
fn uv_in_gibbs_region(region: Region, u: f64, v: f64, p0: f64, t0: f64) -> Option<State> {
    let eq: fn(f64, f64) -> Point = match region {
        Region::One => region1::point,
        Region::Two => region2::point,
        Region::Five => region5::point,
        Region::Three | Region::Four => return None,
    };
    let (pt, iterations) = uv_newton_gibbs(eq, u, v, p0, t0)?;
    in_region(region, pt.p, pt.t).then(|| State::single(region, &pt, iterations))
}

/// A Newton solution on a region's bound lands on either side of it by round-off (up to
/// 1e-11 in region 3, where the terms of Eq. 28 cancel by 10⁴).
const SLACK: f64 = 1.0 + 1e-10;

/// Whether (p, T) lies in `region` (regions 1, 2, 5) by R7-97 Figure 1, to round-off.
fn in_region(region: Region, p: f64, t: f64) -> bool {
    match region {
        Region::One => {
            T_MIN <= t && t <= T_13 * SLACK && region4::p_sat(t) <= p * SLACK && p <= P_MAX * SLACK
        }
        Region::Two => {
            T_MIN <= t
                && t <= T_25
                && P_MIN <= p * SLACK
                && p <= P_MAX * SLACK
                && (t > T_13 || p <= region4::p_sat(t) * SLACK)
                && (t <= T_13 || t > T_B23_MAX || p <= b23_p(t) * SLACK)
        }
        Region::Five => {
            T_25 < t && t <= T_MAX * SLACK && P_MIN <= p * SLACK && p <= P_MAX_5 * SLACK
        }
        Region::Three | Region::Four => false,
    }
}

/// The two-phase (u, v) solve in T on [273.15 K, T_c] from `t0`; `None` unless the
/// result is a mixture (0 ≤ x ≤ 1). Above 623.15 K each saturation's density solve starts
/// from the phases `near` keeps (a warm mixture's), where they lie close; with `None`, or
/// below 623.15 K where no density is solved for, every step is the cold one.
fn uv_mixture(u: f64, v: f64, t0: f64, near: Option<&Phases>) -> Option<State> {
    let outcome = solve::increasing(T_MIN, TC, t0, OUTER_TOL, |t| {
        let sat = saturation::at_temperature_near(t, near)?;
        let x = sat.quality_at_volume(v);
        let scale = u.abs().max(R * t);
        Ok::<_, Error>(((sat.u(x) - u) / scale, sat.cv(x) / scale, (sat, x)))
    })
    .ok()?;
    mixture_found(outcome)
}

/// [`uv_mixture`] from the saturation `first` at its T, which is the solve's first
/// evaluation (see [`uv_mixture_stepped`]): the same solve, one saturation fewer. Out of
/// line, so that the usual path does not carry a copy of `first`, and apart from
/// [`uv_mixture`], so that the solve below 623.15 K is the code it was.
#[cold]
#[inline(never)]
fn uv_mixture_after(u: f64, v: f64, near: &Phases, first: &Saturation) -> Option<State> {
    let (t0, mut first) = (first.t, Some(*first));
    let outcome = solve::increasing(T_MIN, TC, t0, OUTER_TOL, |t| {
        let sat = match first.take() {
            Some(sat) if sat.t == t => sat,
            _ => saturation::at_temperature_near(t, Some(near))?,
        };
        let x = sat.quality_at_volume(v);
        let scale = u.abs().max(R * t);
        Ok::<_, Error>(((sat.u(x) - u) / scale, sat.cv(x) / scale, (sat, x)))
    })
    .ok()?;
    mixture_found(outcome)
}

/// The mixture a two-phase (u, v) solve found, if it found one (0 ≤ x ≤ 1, the residual
/// within 100 times the tolerance, as a stalled solve may end).
#[inline(always)]
fn mixture_found(outcome: Outcome<(Saturation, f64)>) -> Option<State> {
    match outcome {
        Outcome::Found {
            value: (sat, x),
            iterations,
            residual,
            ..
        } if (0.0..=1.0).contains(&x) && residual.abs() <= OUTER_TOL.f * 100.0 => {
            Some(State::mixture(&sat, x, iterations))
        }
        _ => None,
    }
}

/// The region-3 (u, v) solve in T at ρ = 1/v from `t0`; `None` unless the result lies in
/// region 3 as a stable single phase.
fn uv_region3(u: f64, v: f64, t0: f64) -> Option<State> {
    let rho = 1.0 / v;
    let outcome = solve::increasing(T_13, T_B23_MAX, t0, OUTER_TOL, |t| {
        let pt = region3::point(rho, t);
        let scale = u.abs().max(R * t);
        Ok::<_, ()>(((pt.u - u) / scale, pt.cv / scale, pt))
    })
    .ok()?;
    let Outcome::Found {
        value: pt,
        iterations,
        ..
    } = outcome
    else {
        return None;
    };
    let stable = if pt.t < TC {
        let p_s = region4::p_sat(pt.t);
        pt.kappa_t > 0.0
            && if rho >= RHOC {
                pt.p >= p_s
            } else {
                pt.p <= p_s
            }
    } else {
        true
    };
    (stable && b23_p(pt.t) < pt.p && pt.p <= P_MAX)
        .then(|| State::single(Region::Three, &pt, iterations))
}

/// The (u, v) state near temperature `t` found by each region's local solve in turn:
/// where regions 2, 3 and 4 meet, or across B23, the line of fixed v crosses several of
/// IF97's equations within millikelvins, and a bisection can stop on a jump between them.
fn uv_near_boundary(u: f64, v: f64, t: f64) -> Option<State> {
    let gas_p0 = (R * t / v).min(P_MAX);
    uv_region3(u, v, t.clamp(T_13, T_B23_MAX))
        .or_else(|| uv_mixture(u, v, t.min(TC), None))
        .or_else(|| uv_in_gibbs_region(Region::Two, u, v, gas_p0, t))
        .or_else(|| uv_in_gibbs_region(Region::One, u, v, region4::p_sat(t.min(T_13)), t))
        .or_else(|| uv_in_gibbs_region(Region::Five, u, v, gas_p0, t))
}

/// The first Newton step from a single-phase warm state, taken with the derivatives the
/// state already carries: it saves evaluating the equation at the warm state itself, so a
/// small change costs two evaluations instead of three. Falls back to the warm (p, T).
fn predict(warm: &State, u: f64, v: f64) -> (f64, f64) {
    let (Some(alpha), Some(kappa), Some(cp)) = (warm.alpha_v(), warm.kappa_t(), warm.cp()) else {
        return (warm.p(), warm.t());
    };
    let (p, t, wv) = (warm.p(), warm.t(), warm.v());
    let (a, b) = (-kappa * wv, alpha * wv);
    let (c, d) = (wv * (p * kappa - t * alpha), cp - p * alpha * wv);
    let (rv, ru) = (wv - v, warm.u() - u);
    let det = a * d - b * c;
    let p_new = p - (rv * d - ru * b) / det;
    let t_new = t - (a * ru - c * rv) / det;
    if det.is_finite() && det != 0.0 && p_new > 0.0 && (t_new - t).abs() < 0.05 * t {
        (p_new, t_new)
    } else {
        (p, t)
    }
}

/// The temperature of (u, v) predicted from a warm state by
/// dT = (du − (T·(∂p/∂T)_v − p)·dv)/c_v, the energy equation with (∂u/∂v)_T from the
/// Maxwell relation (for a mixture, Clapeyron's (u″ − u′)/(v″ − v′)).
fn predict_t(warm: &State, u: f64, v: f64) -> f64 {
    let du_dv = warm.t() * warm.dpdt_v() - warm.p();
    let dt = (u - warm.u() - du_dv * (v - warm.v())) / warm.cv();
    if dt.is_finite() && dt.abs() < 0.05 * warm.t() {
        warm.t() + dt
    } else {
        warm.t()
    }
}

/// A cold (u, v) start that tries the likeliest single phase first: Newton in region 1
/// for a liquid's volume, in region 2 from the ideal gas for a vapour's. `None` if that
/// does not land inside the region; the full solve then decides.
fn uv_guess(u: f64, v: f64) -> Option<State> {
    if v < 1.5e-3 {
        let t0 = guess_t_uv(u, v).min(T_13);
        uv_in_gibbs_region(Region::One, u, v, 10e6, t0)
    } else if v > 5e-3 {
        let t0 = guess_t_uv(u, v).min(T_25);
        uv_in_gibbs_region(Region::Two, u, v, (R * t0 / v).min(P_MAX), t0)
    } else {
        None
    }
}

/// The warm (u, v) solve from `warm`'s region; `None` where the cold solve must decide.
fn uv_warm(u: f64, v: f64, warm: &State) -> Option<State> {
    let (p0, t0) = predict(warm, u, v);
    match warm.region() {
        Region::One => uv_in_gibbs_region(Region::One, u, v, p0, t0)
            .or_else(|| uv_mixture(u, v, warm.t(), None)),
        Region::Two => uv_in_gibbs_region(Region::Two, u, v, p0, t0),
        Region::Five => uv_in_gibbs_region(Region::Five, u, v, p0, t0),
        Region::Three => uv_region3(u, v, predict_t(warm, u, v)),
        Region::Four => uv_mixture_warm(u, v, warm).or_else(|| {
            let x = warm.x().unwrap_or(0.0);
            if x < 0.5 && warm.t() <= T_13 {
                uv_in_gibbs_region(Region::One, u, v, warm.p(), warm.t())
            } else {
                None
            }
        }),
    }
}

/// The warm two-phase (u, v) solve: [`uv_mixture`] from the predicted T, and above
/// 623.15 K, where `warm` keeps its saturated phases, from one first step beyond it.
///
/// There the predicted T is off by about ½(c_v′/c_v)ΔT² (9e-9 K for a step of 0.9 mK at
/// 640 K), so the solve's first evaluation, a full saturation, only yields a Newton step
/// and a second evaluation the answer. The first step instead takes at the predicted T
/// the mixture's energy alone ([`saturation::mixture_energy_near`]: the density solve and
/// one of Eq. 28's six sums) and the slope from what `warm` keeps ([`uv_first_step`]);
/// the solve then starts where that step lands, the T its own Newton step lands on but for
/// a last bit now and then, and its first evaluation is the answer wherever its second was:
/// the same solve, with its same tolerance, from a start one step further on. Where the
/// step is not taken, or the solve from it ends below 623.15 K or not on a mixture, the
/// solve from the predicted T decides as before, so that no state at or below 623.15 K
/// changes.
fn uv_mixture_warm(u: f64, v: f64, warm: &State) -> Option<State> {
    let t1 = predict_t(warm, u, v);
    if let (Some(near), Some(line)) = (warm.phases(), warm.line()) {
        if let Some(t2) = uv_first_step(u, v, warm, line, near, t1) {
            if let Some(state) = uv_mixture_stepped(u, v, near, t2) {
                return Some(state);
            }
        }
    }
    uv_mixture(u, v, t1, warm.phases())
}

/// [`uv_mixture`] from `t2`, where [`uv_first_step`] landed, counting that step; `None`
/// unless its state lies above 623.15 K. Its first evaluation is taken here, and where
/// that is the answer the state made of it directly, as the solve would.
fn uv_mixture_stepped(u: f64, v: f64, near: &Phases, t2: f64) -> Option<State> {
    let sat = saturation::at_temperature_near(t2, Some(near)).ok()?;
    let x = sat.quality_at_volume(v);
    let f = (sat.u(x) - u) / u.abs().max(R * t2);
    let state = if f.abs() <= OUTER_TOL.f && (0.0..=1.0).contains(&x) {
        State::mixture(&sat, x, 2)
    } else {
        uv_mixture_after(u, v, near, &sat)?.with_iterations_added(1)
    };
    (state.t() > T_13).then_some(state)
}

/// Below this distance (K) of the predicted T from the warm mixture's, the predicted T is
/// the solve's answer already (off by 1e-13 K at 640 K, 6e-13 K at 646 K, for 3e-6 K), and
/// [`uv_first_step`] is not taken.
const FIRST_STEP_MIN_K: f64 = 3e-6;
/// Beyond this distance (K) [`uv_first_step`] is not taken: its slope, off by F‴ΔT²/6,
/// leaves the step further from the root than the exact slope's (1e-11 K and more at
/// 646 K for 4 mK, 2e-10 K at 640 K for 30 mK, where the solve's own Newton step lands
/// within the round-off of F).
const FIRST_STEP_MAX_K: f64 = 2e-3;

/// Newton's step in T from `t1`, the T predicted from the warm mixture `warm` (which
/// keeps `line` and `near`), on F(T) = u_mix(T; v) − u: F(T₁) from the saturated phases
/// at T₁ started from `near` ([`saturation::mixture_energy_near`]), and F′(T₁) as the
/// slope at T₁ of the parabola through F(T₀), F′(T₀) = c_v and F(T₁), with no derivative
/// evaluated. That slope is off F′(T₁) by F‴ΔT²/6 (Taylor's theorem) and by F's round-off
/// over ΔT: 2e-9 of c_v at 640 K for ΔT = 0.9 mK, 5e-7 for 47 µK, where the step it scales
/// is 9e-9 K and 2e-11 K, so that the step lands where Newton's with the exact slope does,
/// but for its last bit now and then. F(T₀) is `warm`'s u moved along its isotherm to v, where
/// a mixture's u is linear in v, with slope (u″ − u′)/(v″ − v′) =
/// (g″ − g′ + T(s″ − s′))/(v″ − v′) − p from `line`. `None` where the step is below
/// [`FIRST_STEP_MIN_K`], `near` gives no start at T₁, or the slope or the step is not
/// what a smooth F gives (not positive, or the step longer than T₁ − T₀).
fn uv_first_step(u: f64, v: f64, warm: &State, line: &Line, near: &Phases, t1: f64) -> Option<f64> {
    let (t0, dt) = (warm.t(), t1 - warm.t());
    if !(FIRST_STEP_MIN_K <= dt.abs() && dt.abs() <= FIRST_STEP_MAX_K && line.dv > 0.0) {
        return None;
    }
    // What does not wait for the saturation at T₁, ahead of it.
    let du_dv = (line.dg + t0 * line.ds) / line.dv - warm.p();
    let f0 = warm.u() + du_dv * (v - warm.v()) - u;
    let two_over_dt = 2.0 / dt;
    let f1 = saturation::mixture_energy_near(t1, v, near)? - u;
    if (f1 / u.abs().max(R * t1)).abs() <= OUTER_TOL.f {
        // The predicted T is the answer, as the solve from it finds in one evaluation.
        return None;
    }
    let slope = (f1 - f0) * two_over_dt - warm.cv();
    let t2 = t1 - f1 / slope;
    (slope > 0.0 && (t2 - t1).abs() <= dt.abs()).then_some(t2)
}

fn check_uv(u: f64, v: f64) -> Result<(f64, f64), Error> {
    Ok((finite(Quantity::InternalEnergy, u)?, check_volume(v)?))
}

/// Checks that the specific volume `v` is finite and positive.
fn check_volume(v: f64) -> Result<f64, Error> {
    let v = finite(Quantity::SpecificVolume, v)?;
    if v <= 0.0 {
        return Err(Error::OutOfRange {
            quantity: Quantity::SpecificVolume,
            value: v,
            min: 0.0,
            max: f64::INFINITY,
        });
    }
    Ok(v)
}

/// Which property a (p, ·) solve matches.
#[derive(Debug, Clone, Copy)]
enum AtP {
    H,
    S,
    U,
    V,
}

impl AtP {
    fn pair(self) -> Pair {
        match self {
            AtP::H => Pair::PH,
            AtP::S => Pair::PS,
            AtP::U => Pair::PU,
            AtP::V => Pair::PV,
        }
    }
    fn value(self, pt: &Point) -> f64 {
        match self {
            AtP::H => pt.h,
            AtP::S => pt.s,
            AtP::U => pt.u,
            AtP::V => pt.v,
        }
    }
    fn slope(self, pt: &Point) -> f64 {
        match self {
            AtP::H => pt.cp,
            AtP::S => pt.cp / pt.t,
            // (∂u/∂T)_p = c_p − p·v·α_v: positive throughout IF97's range (c_p exceeds
            // p·v·α_v by a factor of ten or more), so u rises with T along an isobar.
            AtP::U => pt.cp - pt.p * pt.v * pt.alpha_v,
            // Increasing above liquid water's density maximum, the solve's lower end.
            AtP::V => pt.v * pt.alpha_v,
        }
    }
    fn scale(self, target: f64, t: f64) -> f64 {
        match self {
            AtP::H | AtP::U => target.abs().max(R * t),
            AtP::S => target.abs().max(R),
            AtP::V => target,
        }
    }
    fn guess(self, p: f64, target: f64, liquid: bool) -> f64 {
        match (self, liquid) {
            (AtP::H, true) => backward::t_ph_region1(p, target),
            (AtP::H, false) => backward::t_ph_region2(p, target),
            (AtP::S, true) => backward::t_ps_region1(p, target),
            (AtP::S, false) => backward::t_ps_region2(p, target),
            // h = u + p·v: the liquid's v is near 1 L/kg, the gas's p·v near R·T (and T
            // near (u − 2.0e6)/1.4e3 for steam, close enough for a start).
            (AtP::U, true) => backward::t_ph_region1(p, target + p * 1.0e-3),
            (AtP::U, false) => {
                let t = ((target - 2.0e6) / 1.4e3).clamp(T_MIN, T_MAX);
                backward::t_ph_region2(p, target + R * t)
            }
            // No good cheap start for the liquid; the gas is near ideal.
            (AtP::V, true) => f64::NAN,
            (AtP::V, false) => (p * target / R).clamp(T_MIN, T_MAX),
        }
    }
}

/// The Newton step (Δρ, ΔT) on R7-97 Eq. 28 for the residuals (`rp`, `ry`) of p and of
/// `kind`'s value (relative to p and to the value's scale) at `pt` = (`rho`, `t`); `None`
/// for a singular Jacobian.
fn region3_step(
    kind: AtP,
    p: f64,
    target: f64,
    pt: &Point,
    (rho, t): (f64, f64),
    (rp, ry): (f64, f64),
) -> Option<(f64, f64)> {
    let scale = kind.scale(target, t);
    // ∂p/∂ρ = 1/(ρκ_T), ∂p/∂T = α_v/κ_T; ∂h/∂ρ = (1 − Tα_v)/(ρ²κ_T), ∂h/∂T = c_v +
    // α_v/(ρκ_T); ∂s/∂ρ = −α_v/(ρ²κ_T), ∂s/∂T = c_v/T.
    let (a, b) = (1.0 / (rho * pt.kappa_t) / p, pt.alpha_v / pt.kappa_t / p);
    let (c, d) = match kind {
        AtP::H => (
            (1.0 - t * pt.alpha_v) / (rho * rho * pt.kappa_t),
            pt.cv + pt.alpha_v / (rho * pt.kappa_t),
        ),
        AtP::S => (-pt.alpha_v / (rho * rho * pt.kappa_t), pt.cv / t),
        // u = h − p/ρ: ∂u/∂ρ = (p − Tα_v/κ_T)/ρ², ∂u/∂T = c_v.
        AtP::U => ((pt.p - t * pt.alpha_v / pt.kappa_t) / (rho * rho), pt.cv),
        AtP::V => (-1.0 / (rho * rho), 0.0),
    };
    let (c, d) = (c / scale, d / scale);
    let det = a * d - b * c;
    if !(det.is_finite() && det != 0.0) {
        return None;
    }
    Some(((rp * d - ry * b) / det, (a * ry - c * rp) / det))
}

/// The residuals of p and of `kind`'s value at a region-3 point, relative to p and to the
/// value's scale.
fn region3_residuals(kind: AtP, p: f64, target: f64, pt: &Point) -> (f64, f64) {
    let scale = kind.scale(target, pt.t);
    ((pt.p - p) / p, (kind.value(pt) - target) / scale)
}

/// Newton in (ρ, T) on R7-97 Eq. 28 for (p, h) or (p, s), from the 1-D solve's state.
///
/// Near the critical point ρ(p, T) is so ill-conditioned that a state found through the
/// density solve carries the density's round-off into h and s; solving for ρ and T
/// together brings both residuals down to the equation's own round-off.
fn polish_region3(kind: AtP, p: f64, target: f64, start: Point) -> (Point, u32) {
    let residuals = |pt: &Point| region3_residuals(kind, p, target, pt);
    let size = |r: (f64, f64)| r.0.abs().max(r.1.abs());
    let (mut best, mut best_size) = (start, size(residuals(&start)));
    let (mut rho, mut t) = (1.0 / start.v, start.t);
    let mut iterations = 0;
    for _ in 0..6 {
        let pt = region3::point(rho, t);
        let (rp, ry) = residuals(&pt);
        iterations += 1;
        if size((rp, ry)) < best_size {
            (best, best_size) = (pt, size((rp, ry)));
        } else if iterations > 1 {
            break;
        }
        let Some((d_rho, d_t)) = region3_step(kind, p, target, &pt, (rho, t), (rp, ry)) else {
            break;
        };
        rho -= d_rho;
        t -= d_t;
    }
    (best, iterations)
}

/// Within this fraction of p_c a failed isobar solve is retried by [`near_critical_at_p`].
const NEAR_CRITICAL_P: f64 = 1e-3;

/// (p, ·) within 0.1 % of p_c by Newton in (ρ, T) on R7-97 Eq. 28 alone, for a target the
/// solve along the isobar in T misses.
///
/// Near the critical point that solve follows the states (p,T) gives, and those change
/// branch where Eq. 28 and Eqs. 30-31 disagree: the saturated densities are bridged to ρc
/// within 1e-4 K of T_c, Eq. 28's own critical point lies about 1e-9 K above T_c and
/// 0.2 mPa above p_c, T_s(p) is known to a few ulps only, while c_p reaches 1e11 J/(kg·K),
/// so that one ulp of T moves h by 5e-9 of itself. The isobar's h, s, u and v then jump
/// across T_s(p) and T_c, and a value on its states can lie in a gap of the solve in T.
/// In (ρ, T) the system is well conditioned even at the critical point ((∂p/∂T)_ρ stays
/// near 2.7e5 Pa/K while (∂p/∂ρ)_T vanishes), so Newton finds the state from a start on
/// the side the value points to (the saturated phase it lies beyond, below p_s(T_c)),
/// then from ρc. `None` unless it converges to round-off on a mechanically stable
/// region-3 state (κ_T > 0) within 0.1 K of T_c.
fn near_critical_at_p(kind: AtP, p: f64, target: f64) -> Option<State> {
    if (p - PC).abs() > NEAR_CRITICAL_P * PC {
        return None;
    }
    // Below p_s(T_c), first the saturated phase the value lies beyond, then the other.
    let saturated = (p < region4::p_sat(TC))
        .then(|| saturation::at_pressure(p).ok())
        .flatten()
        .map(|sat| {
            let liquid = (1.0 / sat.liquid.v, sat.t);
            let vapour = (1.0 / sat.vapour.v, sat.t);
            if target < kind.value(&sat.liquid) {
                [liquid, vapour]
            } else {
                [vapour, liquid]
            }
        });
    let critical = [
        (RHOC, TC),
        (RHOC * (1.0 + 1e-3), TC),
        (RHOC * (1.0 - 1e-3), TC),
    ];
    let t_b23 = b23_t(p);
    saturated
        .into_iter()
        .flatten()
        .chain(critical)
        .find_map(|(rho0, t0)| {
            let (pt, iterations) = region3_newton(kind, p, target, rho0, t0)?;
            let stable = pt.kappa_t > 0.0 && pt.kappa_t.is_finite();
            (stable && T_13 <= pt.t && pt.t <= t_b23 && (pt.t - TC).abs() < 0.1)
                .then(|| State::single(Region::Three, &Point { p, ..pt }, iterations))
        })
}

/// Damped Newton in (ρ, T) on R7-97 Eq. 28 for p and `kind`'s value from (`rho0`, `t0`):
/// each step is halved until it reduces the larger residual. `None` unless both reach
/// 1e-12 (Eq. 28's p carries round-off up to 2e-13 of itself) within 40 steps.
fn region3_newton(kind: AtP, p: f64, target: f64, rho0: f64, t0: f64) -> Option<(Point, u32)> {
    const DONE: f64 = 4.0 * f64::EPSILON;
    const ROUND_OFF: f64 = 1e-12;
    let size = |r: (f64, f64)| r.0.abs().max(r.1.abs());
    let (mut rho, mut t) = (rho0, t0);
    let mut pt = region3::point(rho, t);
    let mut r = region3_residuals(kind, p, target, &pt);
    for iterations in 1..=40 {
        if size(r) <= DONE {
            return Some((pt, iterations));
        }
        let (d_rho, d_t) = region3_step(kind, p, target, &pt, (rho, t), r)?;
        let mut lambda = 1.0;
        loop {
            let (rho_n, t_n) = (rho - lambda * d_rho, t - lambda * d_t);
            if rho_n > 0.0 && t_n > 0.0 {
                let pt_n = region3::point(rho_n, t_n);
                let r_n = region3_residuals(kind, p, target, &pt_n);
                if size(r_n) < size(r) {
                    (rho, t, pt, r) = (rho_n, t_n, pt_n, r_n);
                    break;
                }
            }
            lambda *= 0.5;
            if lambda < 1e-4 {
                // No step reduces the residuals: they are at round-off, or this start
                // leads nowhere.
                return (size(r) <= ROUND_OFF).then_some((pt, iterations));
            }
        }
    }
    (size(r) <= ROUND_OFF).then_some((pt, 40))
}

/// The two-phase state with (h,s), if (h,s) lies under the saturation dome: the
/// temperature whose saturated phases give the same quality from h and from s (the wet
/// isobars are straight lines of slope T in the h-s plane, which do not cross under the
/// dome), with 0 ≤ x ≤ 1.
fn hs_mixture(h: f64, s: f64) -> Result<Option<State>, Error> {
    let qualities = |t: f64| -> Result<(f64, f64, Saturation), Error> {
        let sat = saturation::at_temperature(t)?;
        let x_h = (h - sat.liquid.h) / (sat.vapour.h - sat.liquid.h);
        let x_s = (s - sat.liquid.s) / (sat.vapour.s - sat.liquid.s);
        Ok((x_h, x_s, sat))
    };
    let wet = |sat: Saturation, x: f64| {
        (-1e-12..=1.0 + 1e-12)
            .contains(&x)
            .then(|| State::mixture(&sat, x.clamp(0.0, 1.0), sat.iterations))
    };
    // Under the dome x_h − x_s rises with T: a hotter wet isobar lies above the point.
    let top = TC - 1e-3;
    let (cold, hot) = (qualities(T_MIN)?, qualities(top)?);
    let (g_cold, g_hot) = (cold.0 - cold.1, hot.0 - hot.1);
    if g_cold == 0.0 {
        return Ok(wet(cold.2, cold.0));
    }
    if !(g_cold < 0.0 && g_hot >= 0.0) {
        return Ok(None);
    }
    let outcome = solve::increasing(T_MIN, top, 0.5 * (T_MIN + top), OUTER_TOL, |t| {
        let (x_h, x_s, sat) = qualities(t)?;
        // The slope by a small difference: this solve is not on a hot path.
        let dt = 1e-6 * t;
        let (x_h2, x_s2, _) = qualities((t + dt).min(top))?;
        let slope = ((x_h2 - x_s2) - (x_h - x_s)) / dt;
        Ok::<_, Error>((x_h - x_s, slope, (sat, 0.5 * (x_h + x_s))))
    })?;
    match outcome {
        // A root, not a jump between IF97's equations (at 623.15 K the saturated phases
        // change equation).
        Outcome::Found {
            value: (sat, x),
            residual,
            ..
        } if residual.abs() <= 1e-10 => Ok(wet(sat, x)),
        _ => Ok(None),
    }
}

/// Newton in two variables (x, y) from (`x0`, `y0`): `eval` gives the point, the two
/// scaled residuals and the Jacobian [[∂r₁/∂x, ∂r₁/∂y], [∂r₂/∂x, ∂r₂/∂y]]. Stops once
/// both residuals are within 2e-14, or once a step fails to halve the larger of them while
/// it is below 1e-12 (round-off); `None` if it has not settled in 12 steps.
fn newton2(
    x0: f64,
    y0: f64,
    eval: impl Fn(f64, f64) -> (Point, (f64, f64), [f64; 4]),
) -> Option<(Point, u32)> {
    // A step that leaves the positive quadrant ends the search, as the next evaluation
    // would be meaningless.
    newton2_capped(12, x0, y0, |x, y| (x > 0.0 && y > 0.0).then(|| eval(x, y)))
}

/// [`newton2`] with a cap of `max_iter` steps, for an `eval` that says where it cannot
/// evaluate (`None`, which ends the search).
pub(crate) fn newton2_capped(
    max_iter: u32,
    x0: f64,
    y0: f64,
    eval: impl Fn(f64, f64) -> Option<(Point, (f64, f64), [f64; 4])>,
) -> Option<(Point, u32)> {
    let (mut x, mut y) = (x0, y0);
    let mut best = Best::default();
    for iter in 1..=max_iter {
        let (pt, (r1, r2), [a, b, c, d]) = eval(x, y)?;
        let size = r1.abs().max(r2.abs());
        if size <= 2e-14 {
            return Some((pt, iter));
        }
        if let Some(settled) = best.stalled(size, pt, 1e-12) {
            return Some((settled, iter));
        }
        let det = a * d - b * c;
        if !(det.is_finite() && det != 0.0) {
            return None;
        }
        x -= (r1 * d - r2 * b) / det;
        y -= (a * r2 - c * r1) / det;
        if !(x.is_finite() && y.is_finite()) {
            return None;
        }
    }
    None
}

/// The (h,s) state near `near` on each of IF97's equations in turn (`near`'s own first):
/// Newton in (p, T) on the Gibbs equations of regions 1, 2 and 5, in (ρ, T) on Eq. 28, from
/// `near`'s state; the first that converges inside its region (to round-off, as
/// [`in_region`]; region 3 a stable state above B23 and 623.15 K) is the answer.
fn hs_near_boundary(h: f64, s: f64, near: &State) -> Option<State> {
    let (h_scale, s_scale) = (h.abs().max(R * T_MIN), s.abs().max(R));
    let gibbs = |region: Region| {
        let eq: fn(f64, f64) -> Point = match region {
            Region::One => region1::point,
            Region::Two => region2::point,
            _ => region5::point,
        };
        let (pt, iterations) = newton2(near.p(), near.t(), |p, t| {
            let pt = eq(p, t);
            // ∂h/∂p = v(1 − Tα_v), ∂h/∂T = c_p; ∂s/∂p = −vα_v, ∂s/∂T = c_p/T.
            let jacobian = [
                pt.v * (1.0 - t * pt.alpha_v) / h_scale,
                pt.cp / h_scale,
                -pt.v * pt.alpha_v / s_scale,
                pt.cp / t / s_scale,
            ];
            let residuals = ((pt.h - h) / h_scale, (pt.s - s) / s_scale);
            (pt, residuals, jacobian)
        })?;
        // On 1073.15 K, which `in_region` holds exactly (region 2 up to it, region 5 above),
        // a Newton solution lands on either side by round-off.
        let t = match region {
            Region::Two if T_25 < pt.t && pt.t <= T_25 * SLACK => T_25,
            Region::Five if T_25 / SLACK < pt.t && pt.t <= T_25 => {
                f64::from_bits(T_25.to_bits() + 1)
            }
            _ => pt.t,
        };
        in_region(region, pt.p, t).then(|| State::single(region, &pt, iterations))
    };
    let three = || {
        let (pt, iterations) = newton2(1.0 / near.v(), near.t(), |rho, t| {
            let pt = region3::point(rho, t);
            let rho2_kappa = rho * rho * pt.kappa_t;
            // As in `region3_step`.
            let jacobian = [
                (1.0 - t * pt.alpha_v) / rho2_kappa / h_scale,
                (pt.cv + pt.alpha_v / (rho * pt.kappa_t)) / h_scale,
                -pt.alpha_v / rho2_kappa / s_scale,
                pt.cv / t / s_scale,
            ];
            let residuals = ((pt.h - h) / h_scale, (pt.s - s) / s_scale);
            (pt, residuals, jacobian)
        })?;
        in_region3(&pt).then(|| State::single(Region::Three, &pt, iterations))
    };
    let try_region = |region: Region| match region {
        Region::Three => three(),
        Region::Four => None,
        _ => gibbs(region),
    };
    try_region(near.region()).or_else(|| {
        [Region::One, Region::Three, Region::Two, Region::Five]
            .into_iter()
            .filter(|&region| region != near.region())
            .find_map(try_region)
    })
}

/// A starting pressure for (h,s): the backward equation p(h,s) of the region (h,s) most
/// likely lies in (SR2-01 for regions 1 and 2, SR4-04 for region 3), chosen roughly by
/// entropy; the solve that uses it is safeguarded, so a poor guess costs iterations only.
fn hs_pressure_guess(h: f64, s: f64) -> f64 {
    use backward::{sr2_01, sr4_04};
    if s < 3.778e3 && h < 1.67e6 {
        sr2_01::p_hs_region1(h, s)
    } else if s > 5.2e3 {
        sr2_01::p_hs_region2(h, s)
    } else {
        sr4_04::p_hs_region3(h, s)
    }
}

/// Whether a region-3 point is a stable state inside region 3 (623.15 K to B23, up to
/// 100 MPa, on the side of the saturation line its density belongs to), to round-off.
fn in_region3(pt: &Point) -> bool {
    let (p, t) = (pt.p, pt.t);
    let stable = pt.kappa_t > 0.0
        && (t >= TC
            || if 1.0 / pt.v >= RHOC {
                p * SLACK >= region4::p_sat(t)
            } else {
                p <= region4::p_sat(t) * SLACK
            });
    let inside =
        T_13 <= t * SLACK && t <= T_B23_MAX * SLACK && b23_p(t) <= p * SLACK && p <= P_MAX * SLACK;
    stable && inside
}

/// How far from 273.15 K, 623.15 K, B23 and 1073.15 K a fast path's state must lie. IF97's
/// equations differ across those lines by up to R7-97's consistency tolerances (tens of
/// J/kg in h, 1e-4 of v), so that beside them a pair can have a state on either side, or
/// none, within a band of Δh/c_p or Δv/(v·α_v): a few hundredths of a kelvin at most. There
/// the general solves decide which state is the answer, and a fast path must not pick the
/// other; 0.2 K is well clear of every such band.
const FAST_T_MARGIN: f64 = 0.2;
/// How far from the saturation line a fast path's state must lie: this fraction of p_s, and
/// at least 1 Pa, so that the mixtures' tests (qualities to 1e-12) cannot take it for a
/// saturated phase.
const FAST_SAT_MARGIN: f64 = 1e-6;
/// The fast paths' cap on Newton steps: from their starts they settle in two to six (a few
/// per cent of the (p,v) vapour states, the densest, in seven or eight); more means a poor
/// start, and the general solve decides.
const FAST_MAX_ITER: u32 = 8;

/// Whether `pt`, a state of `region`'s equation, lies clear inside that region: inside it
/// by [`in_region`] or [`in_region3`], [`FAST_T_MARGIN`] from the isotherms and B23 that
/// bound it, [`FAST_SAT_MARGIN`] from the saturation line, and (region 3) not within 1 K
/// and 1 MPa of the critical point, where the saturation line and Eq. 28 disagree and the
/// general solves' near-critical handling decides. The pressure limits are the caller's:
/// (p,v) is given its p, (h,s) must keep clear of them ([`clear_of_pressure_limits`]).
pub(crate) fn clear_inside(region: Region, pt: &Point) -> bool {
    const M: f64 = FAST_T_MARGIN;
    let (p, t) = (pt.p, pt.t);
    let p_b = b23_p(T_13);
    let clear_of_saturation = |liquid: bool| {
        let p_s = region4::p_sat(t);
        let gap = (FAST_SAT_MARGIN * p_s).max(1.0);
        if liquid {
            p >= p_s + gap
        } else {
            p <= p_s - gap
        }
    };
    match region {
        Region::One => {
            in_region(region, p, t) && T_MIN + M <= t && t <= T_13 - M && clear_of_saturation(true)
        }
        Region::Two => {
            in_region(region, p, t)
                && T_MIN + M <= t
                && t <= T_25 - M
                && (t > T_13 || clear_of_saturation(false))
                // Below 16.43 MPa region 2 continues across 623.15 K; above, B23 bounds it.
                && (p <= p_b - 0.1e6 || t >= b23_t(p.max(p_b)) + M)
        }
        Region::Five => in_region(region, p, t) && T_25 + M <= t && t <= T_MAX - M,
        Region::Three => {
            in_region3(pt)
                && T_13 + M <= t
                && p_b <= p
                && t <= b23_t(p) - M
                && (t >= TC || clear_of_saturation(1.0 / pt.v >= RHOC))
                && !((t - TC).abs() < 1.0 && (p - PC).abs() < 1e6)
        }
        Region::Four => false,
    }
}

/// Whether an (h,s) state's pressure lies a part in 10⁹ inside IF97's limits for
/// `region`: on them the general solve decides (it accepts a state a little beyond).
pub(crate) fn clear_of_pressure_limits(region: Region, p: f64) -> bool {
    let p_max = if region == Region::Five {
        P_MAX_5
    } else {
        P_MAX
    };
    P_MIN * (1.0 + 1e-9) <= p && p <= p_max * (1.0 - 1e-9)
}

/// (h,s) in Gibbs region `region` (1, 2 or 5) by Newton in (p, T) (region 1) or (ln p, T)
/// (the gases, whose s is nearly linear in ln p) from (`p0`, `t0`); `None` unless it reaches
/// round-off within [`FAST_MAX_ITER`] steps on a state [`clear_inside`] the region.
fn hs_in_gibbs_region(region: Region, h: f64, s: f64, p0: f64, t0: f64) -> Option<State> {
    let (eq, log_p): (fn(f64, f64) -> Point, bool) = match region {
        Region::One => (region1::point, false),
        Region::Two => (region2::point, true),
        Region::Five => (region5::point, true),
        Region::Three | Region::Four => return None,
    };
    if !(p0 > 0.0 && p0.is_finite() && t0.is_finite()) {
        return None;
    }
    let (h_scale, s_scale) = (h.abs().max(R * T_MIN), s.abs().max(R));
    let x0 = if log_p { p0.ln() } else { p0 };
    let (pt, iterations) = newton2_capped(FAST_MAX_ITER, x0, t0, |x, t| {
        let p = if log_p { x.exp() } else { x };
        if !(p > 0.0 && 0.5 * T_MIN < t && t < 1.5 * T_MAX) {
            return None;
        }
        let pt = eq(p, t);
        // ∂h/∂p = v(1 − Tα_v), ∂h/∂T = c_p; ∂s/∂p = −vα_v, ∂s/∂T = c_p/T; by ln p, times p.
        let dx = if log_p { p } else { 1.0 };
        let jacobian = [
            dx * pt.v * (1.0 - t * pt.alpha_v) / h_scale,
            pt.cp / h_scale,
            -dx * pt.v * pt.alpha_v / s_scale,
            pt.cp / t / s_scale,
        ];
        Some((pt, ((pt.h - h) / h_scale, (pt.s - s) / s_scale), jacobian))
    })?;
    (clear_inside(region, &pt) && clear_of_pressure_limits(region, pt.p))
        .then(|| State::single(region, &pt, iterations))
}

/// (h,s) in region 3 by Newton in (ρ, T) on Eq. 28, started from SR4-04's p(h,s) and
/// SR3-03's T(p,h) and v(p,h); `None` unless it reaches round-off within
/// [`FAST_MAX_ITER`] steps on a state [`clear_inside`] region 3.
fn hs_in_region3(h: f64, s: f64) -> Option<State> {
    use backward::{sr3_03, sr4_04};
    let p0 = sr4_04::p_hs_region3(h, s);
    if !(p0 > 0.0 && p0.is_finite()) {
        return None;
    }
    let (t0, v0) = (sr3_03::t_ph_region3(p0, h), sr3_03::v_ph_region3(p0, h));
    if !(t0 > 0.0 && t0.is_finite() && v0 > 0.0 && v0.is_finite()) {
        return None;
    }
    let (h_scale, s_scale) = (h.abs().max(R * T_MIN), s.abs().max(R));
    let (pt, iterations) = newton2_capped(FAST_MAX_ITER, 1.0 / v0, t0, |rho, t| {
        if !(rho > 0.0 && 0.5 * T_13 < t && t < 1.5 * T_B23_MAX) {
            return None;
        }
        let pt = region3::point(rho, t);
        let rho2_kappa = rho * rho * pt.kappa_t;
        // As in `region3_step`.
        let jacobian = [
            (1.0 - t * pt.alpha_v) / rho2_kappa / h_scale,
            (pt.cv + pt.alpha_v / (rho * pt.kappa_t)) / h_scale,
            -pt.alpha_v / rho2_kappa / s_scale,
            pt.cv / t / s_scale,
        ];
        Some((pt, ((pt.h - h) / h_scale, (pt.s - s) / s_scale), jacobian))
    })?;
    (clear_inside(Region::Three, &pt) && clear_of_pressure_limits(Region::Three, pt.p))
        .then(|| State::single(Region::Three, &pt, iterations))
}

/// Whether (h,s), with s between s'(623.15 K) and 5.85 kJ/(kg·K), lies more than 1 kJ/kg
/// below the saturation line as SR4-04's h'_3a(s) and h''_2c3b(s) give it: a wet state
/// (region 3 lies above that line), on which a region-3 Newton would be wasted.
fn below_region3_dome(h: f64, s: f64) -> bool {
    use backward::{sr3_03, sr4_04};
    if !(3.778_281_340e3 < s && s <= 5.85e3) {
        return false;
    }
    let h_sat = if s <= sr3_03::S_C {
        sr4_04::h3a_liquid_s(s)
    } else {
        sr4_04::h2c3b_vapour_s(s)
    };
    h < h_sat - 1e3
}

/// The (h,s) fast path for single-phase states: Newton in two variables on the equation of
/// the region (h,s) most likely lies in, chosen by SR4-04's boundary h_B13(s) and the
/// entropies of region 3 (about 3.40 to 5.26 kJ/(kg·K)), started from the backward
/// equations. `None` (the general solve decides) unless it settles clear inside that
/// region; mixtures always take the general path.
fn hs_fast(h: f64, s: f64) -> Option<State> {
    use backward::{sr2_01, sr4_04};
    // s'(623.15 K), and the entropies at which B13 and B23 meet region 3 (SR4-04).
    const S_1_TOP: f64 = 3.778_281_340e3;
    const S_B13_LO: f64 = 3.397_782_955e3;
    const S_B23_LO: f64 = 5.048_096_828e3;
    const S_B23_HI: f64 = 5.260_578_707e3;
    // Region 5 has no backward equation: its Newton starts from 1 MPa and T from h with
    // c_p near 2.6 kJ/(kg·K), which for a gas this near ideal is as good (the first step
    // puts p where s is).
    let region5 = || {
        let t5 = (T_25 + (h - 4.16e6) / 2.6e3).clamp(T_25, T_MAX);
        hs_in_gibbs_region(Region::Five, h, s, 1e6, t5)
    };
    let region2 = || {
        // Region 2's h at 1073.15 K is at most 4.1607 MJ/kg (the ideal gas's): above that
        // only region 5 can have (h,s).
        if h > 4.161e6 {
            return region5();
        }
        let p0 = sr2_01::p_hs_region2(h, s);
        let t0 = backward::t_ph_region2(p0, h);
        if t0 > T_25 {
            region5().or_else(|| hs_in_gibbs_region(Region::Two, h, s, p0, t0))
        } else {
            hs_in_gibbs_region(Region::Two, h, s, p0, t0)
        }
    };
    if s <= S_1_TOP && (s < S_B13_LO || h < sr4_04::h_b13_s(s)) {
        let p0 = sr2_01::p_hs_region1(h, s);
        hs_in_gibbs_region(Region::One, h, s, p0, backward::t_ph_region1(p0, h))
    } else if below_region3_dome(h, s) {
        // Under the dome's top: wet, for the general solve (the mixtures' own).
        None
    } else if s < S_B23_LO {
        hs_in_region3(h, s)
    } else if s <= S_B23_HI {
        hs_in_region3(h, s).or_else(region2)
    } else {
        region2()
    }
}

/// The (p,v) fast paths' tolerances: 4 ulp on the residual, none on the step.
const ULP4: (f64, f64) = (4.0 * f64::EPSILON, 0.0);

/// Newton in one variable from `x0`, kept above `floor` (a step that would leave it goes a
/// tenth of the way to it instead): `eval` gives the point, the scaled residual and its
/// derivative, or `None` where it cannot evaluate. Stops once the residual is within
/// `tol` or the step it asks for within `step_tol` of |x| (the point is then as close to
/// the root as x can be: no evaluation is spent to confirm it), or once a step fails to
/// halve the residual while it is below 1e-13 (round-off); `None` if it has not settled
/// in [`FAST_MAX_ITER`] steps.
pub(crate) fn newton1<V: Copy>(
    x0: f64,
    floor: f64,
    (tol, step_tol): (f64, f64),
    eval: impl Fn(f64) -> Option<(V, f64, f64)>,
) -> Option<(V, u32)> {
    let mut x = x0;
    let mut best = Best::default();
    for iter in 1..=FAST_MAX_ITER {
        let (pt, r, dr) = eval(x)?;
        let size = r.abs();
        if size <= tol {
            return Some((pt, iter));
        }
        if let Some(settled) = best.stalled(size, pt, 1e-13) {
            return Some((settled, iter));
        }
        let next = x - r / dr;
        if !(next.is_finite() && dr != 0.0) {
            return None;
        }
        if step_tol > 0.0 && (next - x).abs() <= step_tol * x.abs() {
            return Some((pt, iter));
        }
        x = if next > floor {
            next
        } else {
            floor + 0.1 * (x - floor)
        };
    }
    None
}

/// The vertex (T_m, v_m) of the parabola that liquid water's v(T) at pressure `p` roughly
/// follows: its density maximum, near 277 K at low pressure and about 0.2 K/MPa lower at
/// higher (below 273.15 K from 19 MPa on, where the vertex is virtual), taken a little low
/// so that every state above the maximum lies above the vertex.
fn liquid_vertex(p: f64) -> (f64, f64) {
    let t_m = 277.0 - 0.22e-6 * p;
    let v_m = 1.000_07e-3 * (1.0 - 4.96e-10 * p + 6.24e-19 * p * p);
    (t_m, v_m)
}

/// (p,v) in region 1 by Newton in T at fixed p from `t0`, on v in x = (T − T_m)² about
/// [`liquid_vertex`]'s T_m (liquid water's v is nearly linear in x). `None` unless it
/// settles on a state [`clear_inside`] region 1.
fn pv_in_region1(p: f64, v: f64, t0: f64) -> Option<State> {
    let (t_m, _) = liquid_vertex(p);
    let (pt, iterations) = newton1((t0 - t_m).max(0.0).powi(2), 0.0, ULP4, |x| {
        let root = x.sqrt();
        let t = t_m + root;
        let pt = (x > 0.0 && t < 1.5 * T_MAX).then(|| region1::point(p, t))?;
        Some((pt, (pt.v - v) / v, pt.v * pt.alpha_v / (2.0 * root * v)))
    })?;
    clear_inside(Region::One, &pt).then(|| State::single(Region::One, &pt, iterations))
}

/// (p,v) in gas region `region` (2 or 5) on T ≥ `t_low` (its lower bound at p) by Newton
/// in ln T on ln v (nearly linear, as for the ideal gas), from the ideal gas's
/// T = p·v/R or `t_low` if higher. v rises with T in the gas, so a trial at or below
/// `t_low` with too large a volume puts the root below the region (a wet state, the
/// liquid or region 3): it stops there. `None` unless it settles on a state
/// [`clear_inside`] the region.
fn pv_in_gas_region(region: Region, p: f64, v: f64, t_low: f64) -> Option<State> {
    let (eq, t_high): (fn(f64, f64) -> Point, f64) = match region {
        Region::Two => (region2::point, T_25),
        Region::Five => (region5::point, T_MAX),
        Region::One | Region::Three | Region::Four => return None,
    };
    // `max` and `min`, not `clamp`: a start that is not a number must not panic, and
    // Newton fails on it.
    let t0 = (p * v / R).max(t_low).min(t_high);
    let (pt, iterations) = newton1(t0.ln(), f64::NEG_INFINITY, ULP4, |y| {
        let t = y.exp();
        let pt = (0.5 * T_MIN < t && t < 1.5 * T_MAX).then(|| eq(p, t))?;
        (t > t_low || pt.v <= v).then_some((pt, (pt.v / v).ln(), t * pt.alpha_v))
    })?;
    clear_inside(region, &pt).then(|| State::single(region, &pt, iterations))
}

/// (p,v) in region 3: Eq. 28 at ρ = 1/v, Newton in T for p from `t0` (the isochores are
/// nearly straight, (∂p/∂T)_ρ = α_v/κ_T); `None` unless it settles on a state
/// [`clear_inside`] region 3.
fn pv_in_region3(p: f64, v: f64, t0: f64) -> Option<State> {
    let rho = 1.0 / v;
    let (pt, iterations) = newton1(t0, 0.0, ULP4, |t| {
        let pt = (0.5 * T_13 < t && t < 1.5 * T_B23_MAX).then(|| region3::point(rho, t))?;
        Some((pt, (pt.p - p) / p, pt.alpha_v / pt.kappa_t / p))
    })?;
    clear_inside(Region::Three, &pt).then(|| State::single(Region::Three, &pt, iterations))
}

/// The (p,v) fast path for single-phase states above liquid water's density maximum.
/// Volumes at or below the 273.15 K liquid's (and a part in 10⁶ above) are left to the
/// general solve, which decides between one state, two ([`Error::Ambiguous`]) and none.
/// The region is the liquid's where v is below its volume at the top of region 1 at p
/// (T_s(p), or 623.15 K), started from the parabola through [`liquid_vertex`] and that
/// point; above 16.53 MPa region 3's, started from the middle of its band, or else the
/// gases', started from the ideal gas. `None` wherever that does not settle clear inside
/// the region, two-phase volumes included.
fn pv_fast(p: f64, v: f64) -> Option<State> {
    // The largest volume of liquid water at 273.15 K, at 611.2 Pa: 1.000208 L/kg.
    const V_COLD_MAX: f64 = 1.0003e-3;
    let p_s_min = region4::p_sat(T_MIN);
    if v <= V_COLD_MAX && p >= p_s_min && v <= region1::point(p, T_MIN).v * (1.0 + 1e-6) {
        return None;
    }
    let p_s_13 = region4::p_sat(T_13);
    // Below 611.2 Pa there is no liquid, and the gas reaches down to 273.15 K.
    let t_s = (p < p_s_13).then(|| {
        if p >= p_s_min {
            region4::t_sat(p)
        } else {
            T_MIN
        }
    });
    // Region 1's largest volume, the saturated liquid's at 623.15 K, is 1.740 L/kg.
    if p >= p_s_min && v < 1.75e-3 {
        let t_top = t_s.unwrap_or(T_13);
        let top = region1::point(p, t_top);
        if v < top.v {
            // The parabola through the vertex and the top point; its vertex volume from a
            // fit to Eq. 7 (within about 1e-4 up to 100 MPa).
            let (t_m, v_m) = liquid_vertex(p);
            let ratio = ((v - v_m) / (top.v - v_m)).max(1e-4);
            return pv_in_region1(p, v, t_m + (t_top - t_m) * ratio.sqrt());
        }
    }
    let t_ideal = p * v / R;
    let gas = |t_low: f64| {
        let region2 = || pv_in_gas_region(Region::Two, p, v, t_low);
        let region5 = || {
            (p <= P_MAX_5)
                .then(|| pv_in_gas_region(Region::Five, p, v, T_25))
                .flatten()
        };
        // Steam's compressibility factor p·v/(R·T) at 1073.15 K is above 0.91 up to
        // 50 MPa: only a volume whose ideal-gas T is near 1073.15 K or above can be
        // region 5's.
        if t_ideal > T_25 {
            region5().or_else(region2)
        } else if t_ideal > 0.8 * T_25 {
            region2().or_else(region5)
        } else {
            region2()
        }
    };
    match t_s {
        Some(t_s) => gas(t_s),
        None => {
            let t_b23 = b23_t(p);
            pv_in_region3(p, v, 0.5 * (T_13 + t_b23)).or_else(|| gas(t_b23))
        }
    }
}

/// Liquid water's density maximum along the isobar `p`, as (T, v), if it lies in IF97's
/// range (α_v < 0 at 273.15 K): the root of α_v(p, T) on region 1, where α_v rises with T.
fn density_maximum(p: f64) -> Result<Option<(f64, f64)>, Error> {
    if p < region4::p_sat(T_MIN) || region1::point(p, T_MIN).alpha_v >= 0.0 {
        return Ok(None);
    }
    // α_v rises by about 1.6e-5 per kelvin here; its slope by a central difference.
    let outcome = solve::increasing(T_MIN, 300.0, 277.0, OUTER_TOL, |t| {
        let (lo, hi) = (region1::point(p, t - 1e-3), region1::point(p, t + 1e-3));
        let pt = region1::point(p, t);
        Ok::<_, Error>((pt.alpha_v * 1e4, (hi.alpha_v - lo.alpha_v) / 2e-3 * 1e4, pt))
    })?;
    match outcome {
        Outcome::Found { value, .. } => Ok(Some((value.t, value.v))),
        _ => Ok(None),
    }
}

/// (p,h), (p,s) or (p,u) in region 1 or 2 straight from R7-97's backward T ((p,u) at
/// h ≈ u + p·v), refined by Newton in T on the region's Gibbs equation (the backward
/// equations are within millikelvin, so two or three steps reach round-off; (p,u)'s start
/// is rougher); in region 5, where region 2's backward T lies beyond 1073.15 K, the same
/// Newton on Eq. 32 from [`region5_start`]. `None` wherever the general solve must decide:
/// a start or a result outside the region or within 1e-9 of one of its boundaries (the
/// saturation line, 623.15 K, B23, 1073.15 K), or a Newton that has not settled in 5 steps
/// (6 in region 5).
fn gibbs_from_backward(kind: AtP, p: f64, target: f64) -> Option<State> {
    if !matches!(kind, AtP::H | AtP::S | AtP::U) {
        return None;
    }
    const MARGIN: f64 = 1.0 + 1e-9;
    let p_s_top = region4::p_sat(T_13);
    // Region 1 when the backward region-1 T lies in it, else region 2's, or region 5 beyond
    // region 2's hottest state (or where region 2's start is no number).
    let t1 = kind.guess(p, target, true);
    let (region, eq, t0): (Region, fn(f64, f64) -> Point, f64) = if p >= region4::p_sat(T_MIN)
        && T_MIN <= t1
        && t1 <= T_13
        && (p > p_s_top || t1 < region4::t_sat(p))
    {
        (Region::One, region1::point, t1)
    } else if p <= P_MAX {
        let t2 = kind.guess(p, target, false);
        if p <= P_MAX_5 && (t2.is_nan() || t2 > T_25) {
            (Region::Five, region5::point, region5_start(kind, p, target))
        } else {
            (Region::Two, region2::point, t2)
        }
    } else {
        return None;
    };
    // Inside the region, a part in 10⁹ clear of each of its boundaries.
    let inside = |t: f64| match region {
        Region::One => T_MIN <= t && t * MARGIN <= T_13 && region4::p_sat(t) * MARGIN <= p,
        Region::Five => T_25 * MARGIN <= t && t <= T_MAX,
        _ => {
            let clear_of_623 = t * MARGIN <= T_13 || t >= T_13 * MARGIN;
            T_MIN <= t
                && t * MARGIN <= T_25
                && clear_of_623
                && (t > T_13 || p * MARGIN <= region4::p_sat(t))
                && (t <= T_13 || t > T_B23_MAX || p * MARGIN <= b23_p(t))
        }
    };
    if !(t0.is_finite() && inside(t0)) {
        return None;
    }
    let max_iter = if region == Region::Five { 6 } else { 5 };
    let mut t = t0;
    for iterations in 1..=max_iter {
        let pt = eq(p, t);
        let scale = kind.scale(target, t);
        let residual = (kind.value(&pt) - target) / scale;
        if residual.abs() <= 1e-14 {
            return inside(t).then(|| State::single(region, &pt, iterations));
        }
        t -= residual * scale / kind.slope(&pt);
        if !(t.is_finite() && inside(t)) {
            return None;
        }
    }
    None
}

/// A start in region 5 for (p,h), (p,s) or (p,u): from the state at 1073.15 K and its c_p
/// (h and u grow almost linearly with T there, s almost as ln T), so that three or four
/// Newton steps reach round-off.
fn region5_start(kind: AtP, p: f64, target: f64) -> f64 {
    let edge = region5::point(p, T_25);
    // ds = c_p dT/T at fixed p; dh = c_p dT and du = (c_p − p·v·α_v) dT.
    match kind {
        AtP::S => T_25 * ((target - edge.s) / edge.cp).exp(),
        _ => T_25 + (target - kind.value(&edge)) / kind.slope(&edge),
    }
}

/// (p,h) or (p,s) in region 3 straight from SR3-03's backward T and v, polished by Newton
/// in (ρ, T) on Eq. 28; `None` wherever the general solve must decide: outside region 3's
/// band of h or s at this p (region 1's 623.15 K isotherm to region 2's B23), within 0.1 %
/// of the saturation pressure SR3-03 gives for the target (below p_c), or if the polish
/// does not reach round-off or leaves region 3.
fn region3_ph_ps_from_backward(kind: AtP, p: f64, target: f64) -> Option<State> {
    use backward::sr3_03;
    type Backward = fn(f64, f64) -> f64;
    let (t_of, v_of, p_sat_of): (Backward, Backward, fn(f64) -> f64) = match kind {
        AtP::H => (sr3_03::t_ph_region3, sr3_03::v_ph_region3, sr3_03::p_sat_h),
        AtP::S => (sr3_03::t_ps_region3, sr3_03::v_ps_region3, sr3_03::p_sat_s),
        AtP::U | AtP::V => return None,
    };
    if p <= region4::p_sat(T_13) {
        return None;
    }
    let t_b23 = b23_t(p);
    let (low, high) = (region1::point(p, T_13), region2::point(p, t_b23));
    if !(kind.value(&low) < target && target < kind.value(&high)) {
        return None;
    }
    // Below p_c a state is single-phase where p exceeds the saturation pressure of the
    // saturated phase with this h (or s); near that line the general solve decides.
    if p < PC && p < p_sat_of(target) * (1.0 + 1e-3) {
        return None;
    }
    let (t0, v0) = (t_of(p, target), v_of(p, target));
    if !(t0.is_finite() && v0.is_finite() && v0 > 0.0) {
        return None;
    }
    let (pt, iterations) = polish_region3(kind, p, target, region3::point(1.0 / v0, t0));
    let scale = kind.scale(target, pt.t);
    let converged =
        (pt.p - p).abs() <= 1e-12 * p && (kind.value(&pt) - target).abs() <= 1e-13 * scale;
    (converged && T_13 <= pt.t && pt.t <= t_b23)
        .then(|| State::single(Region::Three, &Point { p, ..pt }, iterations))
}

/// The (p, ·) solve from 273.15 K.
fn solve_at_p(kind: AtP, p: f64, target: f64) -> Result<State, Error> {
    solve_at_p_above(kind, p, target, T_MIN)
}

/// The (p, ·) solve on T ≥ `t_floor`, where the property rises with T.
fn solve_at_p_above(kind: AtP, p: f64, target: f64, t_floor: f64) -> Result<State, Error> {
    let p = finite(Quantity::Pressure, p)?;
    let target = finite(
        match kind {
            AtP::H => Quantity::Enthalpy,
            AtP::S => Quantity::Entropy,
            AtP::U => Quantity::InternalEnergy,
            AtP::V => Quantity::SpecificVolume,
        },
        target,
    )?;
    let p = check_pressure(p, T_MIN)?;
    if let Some(state) = gibbs_from_backward(kind, p, target) {
        return Ok(state);
    }
    if let Some(state) = region3_ph_ps_from_backward(kind, p, target) {
        return Ok(state);
    }
    match isobar_solve(kind, p, target, t_floor) {
        // Near the critical point a miss of the solve in T is not the answer: every (p, ·)
        // there has a state, on Eq. 28 if not on the isobar's branches.
        Err(err @ (Error::NoState { .. } | Error::NoConvergence { .. })) => {
            near_critical_at_p(kind, p, target).ok_or(err)
        }
        result => result,
    }
}

/// The general (p, ·) solve, in T along the isobar on T ≥ `t_floor`: the mixture where
/// the value lies between the saturated phases', else a monotone solve on the side of
/// T_s(p) the value points to (p, `target` checked).
fn isobar_solve(kind: AtP, p: f64, target: f64, t_floor: f64) -> Result<State, Error> {
    let pair = kind.pair();
    let t_top = if p <= P_MAX_5 { T_MAX } else { T_25 };
    // Up to p_s(T_c) of Eq. 30, 0.32 mPa above p_c, where the mixtures of (T,x) end.
    let (lo, hi, side) = if region4::p_sat(T_MIN) <= p && p < region4::p_sat(TC) {
        let sat = saturation::at_pressure(p)?;
        let (y_l, y_v) = (kind.value(&sat.liquid), kind.value(&sat.vapour));
        if y_l <= target && target <= y_v {
            let x = if y_v > y_l {
                (target - y_l) / (y_v - y_l)
            } else {
                0.0
            };
            return Ok(State::mixture(&sat, x, 0));
        }
        if target < y_l {
            (t_floor, sat.t, Some(Side::Liquid))
        } else {
            (sat.t, t_top, Some(Side::Vapour))
        }
    } else {
        (t_floor, t_top, None)
    };
    let t0 = kind.guess(p, target, side.map_or(p > 1e3, |s| s == Side::Liquid));
    let t0 = if t0.is_finite() { t0 } else { 0.5 * (lo + hi) };
    // The saturated phase that ends the single-phase interval, for a target within
    // round-off of it but outside the phase's own solve.
    let saturated_end = |x: f64| {
        let sat = saturation::at_pressure(p).ok()?;
        let y = kind.value(if x == 0.0 { &sat.liquid } else { &sat.vapour });
        ((y - target).abs() <= 1e-9 * kind.scale(target, sat.t)).then(|| State::mixture(&sat, x, 0))
    };
    let outcome = solve::increasing(lo, hi, t0, OUTER_TOL, |t| {
        let (region, pt, it) = single_phase_on(p, t, side)?;
        let scale = kind.scale(target, t);
        Ok::<_, Error>((
            (kind.value(&pt) - target) / scale,
            kind.slope(&pt) / scale,
            (region, pt, it),
        ))
    })?;
    match outcome {
        Outcome::Found {
            value: (region, pt, inner),
            iterations,
            residual,
            ..
        } => {
            if residual.abs() > JUMP_TOL {
                return Err(Error::NoConvergence {
                    pair,
                    first: p,
                    second: target,
                    iterations,
                    residual,
                });
            }
            let (pt, polish) = if region == Region::Three {
                polish_region3(kind, p, target, pt)
            } else {
                (pt, 0)
            };
            Ok(State::single(region, &pt, iterations + inner + polish))
        }
        Outcome::Below if side == Some(Side::Vapour) => {
            saturated_end(1.0).ok_or(no_state(pair, p, target, Bound::TemperatureMin))
        }
        Outcome::Below => Err(no_state(pair, p, target, Bound::TemperatureMin)),
        Outcome::Above if side == Some(Side::Liquid) => {
            saturated_end(0.0).ok_or(no_state(pair, p, target, Bound::TemperatureMax))
        }
        Outcome::Above => Err(no_state(
            pair,
            p,
            target,
            if p > P_MAX_5 {
                Bound::PressureMax
            } else {
                Bound::TemperatureMax
            },
        )),
        Outcome::Stalled {
            iterations,
            residual,
        } => Err(Error::NoConvergence {
            pair,
            first: p,
            second: target,
            iterations,
            residual,
        }),
    }
}

impl State {
    /// The stable state of specific internal energy `u` (J/kg) and specific volume `v`
    /// (m³/kg): the flash of a closed, rigid-walled volume of water, in any region,
    /// two-phase included.
    ///
    /// The domain is every state of IF97's (p, T) range of validity and every
    /// liquid–vapour mixture between 273.15 K and T_c. Inside it the solve converges from
    /// any input; outside, [`Error::NoState`] names the bound the state would cross. The
    /// result's [`State::iterations`] counts the solver's iterations.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite input, [`Error::OutOfRange`] for v ≤ 0,
    /// [`Error::NoState`] outside the domain, [`Error::NoConvergence`] if a solve fails.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::State;
    ///
    /// let water = State::from_pt(0.1e6, 293.15)?;
    /// let again = State::from_uv(water.u(), water.v())?;
    /// assert!((again.t() - 293.15).abs() < 1e-9);
    /// assert!((again.p() - 0.1e6).abs() < 1e-3);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_uv(u: f64, v: f64) -> Result<State, Error> {
        let (u, v) = check_uv(u, v)?;
        match uv_guess(u, v) {
            Some(state) => Ok(state),
            None => uv_cold(u, v),
        }
    }

    /// [`State::from_uv`] started from `warm`, a nearby state (typically the previous
    /// step's): Newton on `warm`'s own equation, checked against its region's bounds, and
    /// the full solve where the check fails. The result is the same state either way, to
    /// the solver's tolerance, but beside a region boundary: where IF97's two equations
    /// overlap by their inconsistency, (u,v) can have a state on each side, and the warm
    /// solve keeps to `warm`'s (seen at B23 by 100 MPa, 2.5 kPa and 6 mK from the cold
    /// solve's; on 623.15 K, where the saturated phases change equation, two mixtures 5 mK
    /// apart). Both have (u,v) to round-off. (The other pairs' warm starts,
    /// [`State::from_pair_warm`], keep clear of the boundaries instead; this one is left as
    /// it is, as the shearband simulation's results depend on its last bits.) From a
    /// mixture above 623.15 K, the solve's saturated densities start from the ones `warm`
    /// keeps (see [`State::from_pair_warm`]): the same states to the density solve's
    /// round-off, in about half the time; and for a step of 3 µK to 2 mK its first Newton
    /// step takes the mixture's energy alone, with the slope from what `warm` keeps, so that
    /// the answer comes from one full saturation where it came from two: the same state,
    /// mostly bit for bit, else to the solve's tolerance. Below 623.15 K nothing changes.
    ///
    /// # Errors
    /// As [`State::from_uv`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::State;
    ///
    /// let before = State::from_pt(0.1e6, 293.15)?;
    /// // Heat 1 kJ/kg into the water at constant volume: about 0.24 K, 0.1 MPa more.
    /// let after = State::from_uv_warm(before.u() + 1e3, before.v(), &before)?;
    /// assert!((after.t() - before.t() - 0.239).abs() < 0.01);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_uv_warm(u: f64, v: f64, warm: &State) -> Result<State, Error> {
        let (u, v) = check_uv(u, v)?;
        match uv_warm(u, v, warm) {
            Some(state) => Ok(state),
            None => uv_cold(u, v),
        }
    }

    /// The state at temperature `t` (K) and specific volume `v` (m³/kg), in any region,
    /// two-phase included: the stable state, found by a monotone solve in p on the
    /// region's basic equation (region 3 directly, as Eq. 28 is in (ρ, T)); the inner
    /// step of the (u,v) flash.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for T outside 273.15–2273.15 K or
    /// v ≤ 0, [`Error::NoState`] where the state would lie beyond IF97's pressure range,
    /// [`Error::NoConvergence`] if a solve fails.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::State;
    ///
    /// let water = State::from_pt(10e6, 400.0)?;
    /// let again = State::from_tv(400.0, water.v())?;
    /// assert!((again.p() / 10e6 - 1.0).abs() < 1e-9);
    /// // Between the saturated volumes the state is a mixture.
    /// let wet = State::from_tv(373.15, 0.5)?;
    /// assert!(wet.x().is_some());
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_tv(t: f64, v: f64) -> Result<State, Error> {
        let t = crate::error::in_range(Quantity::Temperature, t, T_MIN, T_MAX)?;
        let v = check_volume(v)?;
        // A state on a pressure bound solves to it within round-off, either side.
        match state_tv(t, v) {
            Ok(state) if state.p() > p_max(t) * SLACK => {
                Err(no_state(Pair::TV, t, v, Bound::PressureMax))
            }
            Ok(state) if state.p() * SLACK < P_MIN => {
                Err(no_state(Pair::TV, t, v, Bound::PressureMin))
            }
            Ok(state) => Ok(state.into_state(0)),
            Err(TvMiss::PressureHigh) => Err(no_state(Pair::TV, t, v, Bound::PressureMax)),
            Err(TvMiss::PressureLow) => Err(no_state(Pair::TV, t, v, Bound::PressureMin)),
            Err(TvMiss::Failed(err)) => Err(err),
        }
    }

    /// The state at pressure `p` (Pa) and specific enthalpy `h` (J/kg), in any region,
    /// two-phase included; T starts from the backward equations T(p,h) of R7-97 and is
    /// refined by Newton on the basic equations. Within 0.1 % of p_c, where the states
    /// (p,T) gives change branch across T_s(p) and T_c, a value the solve in T misses is
    /// found by Newton in (ρ, T) on Eq. 28 (the same for [`State::from_ps`],
    /// [`State::from_pu`] and [`State::from_pv`]).
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for p outside (0, 100 MPa],
    /// [`Error::NoState`] for an h beyond the range at that p, [`Error::NoConvergence`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let steam = iapws97::State::from_ph(3e6, 3e6)?;
    /// assert!((steam.t() - 575.373370).abs() < 0.03); // R7-97 Table 24, backward value
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_ph(p: f64, h: f64) -> Result<State, Error> {
        solve_at_p(AtP::H, p, h)
    }

    /// The state at pressure `p` (Pa) and specific entropy `s` (J/(kg·K)), in any region,
    /// two-phase included; as [`State::from_ph`] with the backward equations T(p,s).
    ///
    /// # Errors
    /// As [`State::from_ph`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let liquid = iapws97::State::from_ps(3e6, 0.5e3)?;
    /// assert!((liquid.t() - 307.842258).abs() < 0.03); // R7-97 Table 9, backward value
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_ps(p: f64, s: f64) -> Result<State, Error> {
        solve_at_p(AtP::S, p, s)
    }

    /// The state at pressure `p` (Pa) and specific internal energy `u` (J/kg), in any
    /// region, two-phase included; as [`State::from_ph`] (u rises with T along an isobar,
    /// as (∂u/∂T)_p = c_p − p·v·α_v > 0).
    ///
    /// # Errors
    /// As [`State::from_ph`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let water = iapws97::State::from_pt(20e6, 500.0)?;
    /// let again = iapws97::State::from_pu(20e6, water.u())?;
    /// assert!((again.t() - 500.0).abs() < 1e-9);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_pu(p: f64, u: f64) -> Result<State, Error> {
        solve_at_p(AtP::U, p, u)
    }

    /// The state at specific enthalpy `h` (J/kg) and specific entropy `s` (J/(kg·K)), in
    /// any region, two-phase included.
    ///
    /// A single-phase state is first sought by Newton in (p, T) on the Gibbs equation of
    /// region 1, 2 or 5 (in (ρ, T) on Eq. 28 in region 3), the region chosen by s and
    /// SR4-04's h_B13(s), started from SR2-01's p(h,s) and R7-97's T(p,h) (region 3:
    /// SR4-04's p(h,s), SR3-03's T(p,h) and v(p,h); region 5: the ideal gas). It is taken
    /// if it reaches round-off within 8 steps on a state inside that region and clear of
    /// its boundaries (0.2 K from 273.15 K, 623.15 K, B23 and 1073.15 K, a part in 10⁶ of
    /// p_s from the saturation line, a part in 10⁹ inside the pressure limits, 1 K and
    /// 1 MPa from the critical point), where no other state has (h,s). Everywhere else the
    /// general solve decides: under the saturation dome the state is the temperature whose
    /// saturated phases give one quality from h and from s; elsewhere, as h rises with p
    /// along an isentrope ((∂h/∂p)_s = v), a monotone solve in ln p of
    /// [`State::from_ps`]'s enthalpy, started from the backward equations p(h,s) of
    /// SR2-01 and SR4-04. So (h,s) is single-valued everywhere. Where that solve stops on
    /// a jump between two of IF97's equations (623.15 K, B23, 1073.15 K, and 100 MPa),
    /// the state beside it is found by Newton in two variables on each equation.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::NoState`] where no IF97 state has (h,s) (naming the
    /// bound the isentrope crosses), [`Error::NoConvergence`] (not seen in testing).
    ///
    /// Within a few tenths of a kelvin of 273.15 K an isentrope of compressed liquid can
    /// leave IF97's range between two pressures (liquid water's T falls along it as p
    /// rises while α_v < 0, and rises again once α_v > 0); a trial pressure in that gap is
    /// placed by the side of the density maximum it lies on, so the solve still finds the
    /// state (2 000 000 random liquid states within 0.1 K of 273.15 K, 611 Pa to 100 MPa,
    /// all came back within 1e-6 K).
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::State;
    ///
    /// let steam = State::from_pt(3e6, 700.0)?;
    /// let again = State::from_hs(steam.h(), steam.s())?;
    /// assert!((again.p() / 3e6 - 1.0).abs() < 1e-9 && (again.t() - 700.0).abs() < 1e-9);
    /// let wet = State::from_tx(373.15, 0.25)?;
    /// assert!((State::from_hs(wet.h(), wet.s())?.x().unwrap() - 0.25).abs() < 1e-9);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_hs(h: f64, s: f64) -> Result<State, Error> {
        let h = finite(Quantity::Enthalpy, h)?;
        let s = finite(Quantity::Entropy, s)?;
        if let Some(state) = hs_fast(h, s) {
            return Ok(state);
        }
        if let Some(wet) = hs_mixture(h, s)? {
            return Ok(wet);
        }
        let scale = h.abs().max(R * T_MIN);
        // Where the isentrope leaves IF97 the enthalpy is undefined; the side is known
        // from the pressures that did give a state (below them: too low; above: too
        // high). Before any, 273.15 K means too low a pressure (too high where liquid
        // water at 273.15 K contracts on heating: there T falls along the isentrope as p
        // rises), any other bound too high.
        let (mut p_ok_lo, mut p_ok_hi) = (f64::INFINITY, 0.0f64);
        let mut last_bound = Bound::PressureMin;
        let p0 = hs_pressure_guess(h, s);
        let p0 = if p0.is_finite() {
            p0.clamp(P_MIN, P_MAX)
        } else {
            1e6
        };
        let outcome = solve::increasing(P_MIN.ln(), P_MAX.ln(), p0.ln(), OUTER_TOL, |y| {
            let p = y.exp().clamp(P_MIN, P_MAX);
            match solve_at_p(AtP::S, p, s) {
                Ok(state) => {
                    (p_ok_lo, p_ok_hi) = (p_ok_lo.min(p), p_ok_hi.max(p));
                    // dh/d(ln p) at fixed s = p·v.
                    Ok(((state.h() - h) / scale, p * state.v() / scale, Some(state)))
                }
                Err(Error::NoState { bound, .. }) => {
                    last_bound = bound;
                    let below = if p_ok_hi > 0.0 {
                        p < p_ok_lo
                    } else {
                        bound == Bound::TemperatureMin
                            && !(p >= region4::p_sat(T_MIN)
                                && region1::point(p, T_MIN).alpha_v < 0.0)
                    };
                    Ok((if below { -1.0 } else { 1.0 }, 0.0, None))
                }
                Err(err) => Err(err),
            }
        })?;
        let fail = |iterations, residual| Error::NoConvergence {
            pair: Pair::HS,
            first: h,
            second: s,
            iterations,
            residual,
        };
        // A state on a pressure bound, or across a region boundary, is accepted within
        // IF97's consistency (at 100 MPa and 623.15 K regions 1 and 3 give the same (p,s)
        // enthalpies 6 J/kg apart; regions 2 and 5 at 1073.15 K up to 41 J/kg), unless a
        // state beside it has (h,s) exactly.
        let at_bound = |p: f64, bound| match solve_at_p(AtP::S, p, s) {
            Ok(state) if (state.h() - h).abs() <= 5e-5 * scale => {
                let off = (state.h() - h).abs() > 1e3 * OUTER_TOL.f * scale;
                Ok(off
                    .then(|| hs_near_boundary(h, s, &state))
                    .flatten()
                    .unwrap_or(state))
            }
            _ => Err(no_state(Pair::HS, h, s, bound)),
        };
        match outcome {
            Outcome::Found {
                value: Some(state),
                residual,
                iterations,
                ..
            } => {
                // Across 623.15 K, B23 or 1073.15 K the two equations give the isentrope's
                // h(p) and the (p,s) states themselves with jumps of R7-97's consistency
                // tolerances, and the solve in p can stop on one with h, or the state's s,
                // off by up to 1e-4. The state asked for may still lie just beside it, on
                // one of the equations: Newton in two variables on each finds it.
                let s_scale = s.abs().max(R);
                let off = residual.abs() > 1e3 * OUTER_TOL.f
                    || (state.s() - s).abs() > 1e3 * OUTER_TOL.f * s_scale;
                if off {
                    if let Some(exact) = hs_near_boundary(h, s, &state) {
                        return Ok(exact);
                    }
                }
                if residual.abs() > JUMP_TOL {
                    return Err(fail(iterations, residual));
                }
                Ok(state)
            }
            Outcome::Found { value: None, .. } => Err(no_state(Pair::HS, h, s, last_bound)),
            Outcome::Below => at_bound(P_MIN, Bound::PressureMin),
            Outcome::Above => at_bound(P_MAX, Bound::PressureMax),
            Outcome::Stalled {
                iterations,
                residual,
            } => Err(fail(iterations, residual)),
        }
    }

    /// The state at pressure `p` (Pa) and specific volume `v` (m³/kg), in any region,
    /// two-phase included, where it is single-valued. Along an isobar v rises with T,
    /// except in liquid water below its density maximum (near 4 °C at low pressure, below
    /// 273.15 K from between 18 and 19 MPa on): there a volume between the maximum's and
    /// 273.15 K's belongs to two states.
    ///
    /// Above the 273.15 K liquid's volume (by a part in 10⁶), where (p,v) has one state, a
    /// single-phase state is first sought by Newton in T at fixed p on one region's
    /// equation: region 1 where v is below the liquid's at T_s(p) (or 623.15 K), in
    /// (T − T_m)² about a rough density maximum T_m, from the parabola through it and that
    /// point; region 3 on Eq. 28 at ρ = 1/v; regions 2 and 5 in ln T from the ideal gas's
    /// T = p·v/R. It is taken if it settles to round-off within 8 steps on a state clear
    /// of the region's boundaries (as [`State::from_hs`]'s, but for the pressure limits,
    /// which p is given within). Everywhere else, the cold liquid included, the general
    /// solve in T decides, with the ambiguity below.
    ///
    /// # Errors
    /// [`Error::NonFinite`], [`Error::OutOfRange`] for p outside IF97's range or v ≤ 0,
    /// [`Error::Ambiguous`] with both temperatures where two states have (p, v),
    /// [`Error::NoState`] beyond the range (with [`Bound::DensityMax`] for a volume below
    /// the density maximum's), [`Error::NoConvergence`].
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// use iapws97::{Error, State};
    ///
    /// let steam = State::from_pv(1e6, 0.25)?;
    /// assert!((State::from_pt(1e6, steam.t())?.v() - 0.25).abs() < 1e-12);
    /// // Water at 0.1 MPa has the same volume at 1.6 °C and at about 6.4 °C.
    /// let v = State::from_pt(0.1e6, 274.75)?.v();
    /// assert!(matches!(State::from_pv(0.1e6, v), Err(Error::Ambiguous { .. })));
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_pv(p: f64, v: f64) -> Result<State, Error> {
        let p = finite(Quantity::Pressure, p)?;
        let v = check_volume(v)?;
        let p = check_pressure(p, T_MIN)?;
        if let Some(state) = pv_fast(p, v) {
            return Ok(state);
        }
        let Some((t_max_density, v_min)) = density_maximum(p)? else {
            return solve_at_p(AtP::V, p, v);
        };
        let ambiguous = |temperatures| Error::Ambiguous {
            pair: Pair::PV,
            first: p,
            second: v,
            temperatures,
        };
        // The liquid below its density maximum, where v falls as T rises.
        let cold_liquid = |t_hi: f64| {
            let outcome = solve::increasing(T_MIN, t_hi, 0.5 * (T_MIN + t_hi), OUTER_TOL, |t| {
                let pt = region1::point(p, t);
                Ok::<_, Error>(((v - pt.v) / v, -pt.alpha_v, pt))
            })?;
            match outcome {
                Outcome::Found { value, .. } => Ok(value),
                _ => Err(no_state(Pair::PV, p, v, Bound::DensityMax)),
            }
        };
        let v_cold = region1::point(p, T_MIN).v;
        if t_max_density >= region4::t_sat(p) {
            // Between 611 Pa and about 0.8 kPa the liquid boils before its density
            // maximum: its v falls all the way to the saturated liquid's, which the
            // mixtures at T_s then continue upward.
            let sat = saturation::at_pressure(p)?;
            let v_boil = sat.liquid.v;
            if (v - v_boil).abs() <= 1e-12 * v_boil {
                return Ok(State::mixture(&sat, 0.0, sat.iterations));
            }
            if v < v_boil {
                return Err(no_state(Pair::PV, p, v, Bound::DensityMax));
            }
            if v > v_cold {
                return solve_at_p(AtP::V, p, v);
            }
            let liquid = cold_liquid(sat.t)?;
            return Err(ambiguous([liquid.t, sat.t]));
        }
        if v < v_min {
            return Err(no_state(Pair::PV, p, v, Bound::DensityMax));
        }
        if v <= v_cold {
            // One root on each side of the maximum.
            let cold = cold_liquid(t_max_density)?;
            let warm = solve_at_p_above(AtP::V, p, v, t_max_density)?;
            return Err(ambiguous([cold.t, warm.t()]));
        }
        solve_at_p_above(AtP::V, p, v, t_max_density)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The warm two-phase (u,v) solve one step from a mixture above 623.15 K, the step
    /// within the first step's range (3 µK to 2 mK in T, either way, v moved too), against
    /// the solve from the predicted T (`uv_mixture`, the warm path before the first step,
    /// which the integration tests hold to the general solve). The first step lands on the
    /// T that solve's Newton step from the predicted T lands on: bit for bit in 98.5 % of
    /// these steps, one ulp off where the slopes' difference rounds the step the other way,
    /// and 1.2e-11 K off once, where the solve's saturation declined the densities Newton
    /// settled on from the kept phases and solved afresh from the auxiliary ones (within
    /// round-off of them; the first step does not check them); always within 1e-10 K.
    /// Where that T was the solve's answer (its second evaluation, in 57 % of these steps)
    /// the state is the same, bit for bit, iteration count included; elsewhere (the solve
    /// went on, its residual at round-off) it has the same (u,v) to the solve's acceptance
    /// (its residual within 100 times its tolerance, as `uv_mixture` requires) and T within
    /// 1e-9 K.
    #[test]
    fn the_first_step_lands_where_the_solves_newton_step_did() {
        let (mut n, mut landed, mut answered) = (0, 0, 0);
        let mut worst = 0.0f64;
        let mut k = 0u32;
        let mut t0 = T_13 + 0.003;
        while t0 <= TC - 1.0 {
            for x0 in [0.03, 0.5, 0.97] {
                let warm = State::from_tx(t0, x0).unwrap();
                let (near, line) = (warm.phases().unwrap(), warm.line().unwrap());
                for dt in [-1.9e-3, -4e-4, -3e-5, 5e-6, 2e-4, 9e-4, 1.9e-3] {
                    k += 1;
                    let dv = [0.0, 1e-9, -3e-7][(k % 3) as usize];
                    let (u, v) = (warm.u() + warm.cv() * dt, warm.v() * (1.0 + dv));
                    let context = format!("T = {t0}, x = {x0}, ΔT = {dt}, Δv/v = {dv}");
                    // The solve's first evaluation and Newton step, as `solve::increasing`
                    // takes them.
                    let t1 = predict_t(&warm, u, v);
                    let sat = saturation::at_temperature_near(t1, Some(near)).unwrap();
                    let (x, scale) = (sat.quality_at_volume(v), u.abs().max(R * t1));
                    let (f, df) = ((sat.u(x) - u) / scale, sat.cv(x) / scale);
                    let newton = t1 - f / df;
                    let Some(t2) = uv_first_step(u, v, &warm, line, near, t1) else {
                        assert!(f.abs() <= OUTER_TOL.f, "{context}: no first step");
                        continue;
                    };
                    n += 1;
                    landed += (t2 == newton) as u32;
                    worst = worst.max((t2 - newton).abs());
                    assert!(
                        (t2 - newton).abs() <= 1e-10,
                        "{context}: {t2} against {newton}"
                    );
                    let before = uv_mixture(u, v, t1, Some(near)).unwrap();
                    let now = uv_warm(u, v, &warm).unwrap();
                    // Where the solve's second evaluation, at its Newton step, is its answer.
                    let sat = saturation::at_temperature_near(newton, Some(near)).unwrap();
                    let x = sat.quality_at_volume(v);
                    if ((sat.u(x) - u) / u.abs().max(R * newton)).abs() <= OUTER_TOL.f {
                        answered += 1;
                        assert_eq!(before.t(), newton, "{context}");
                        if t2 == newton {
                            assert_eq!(now, before, "{context}");
                        }
                    }
                    let scale = u.abs().max(R * now.t());
                    assert!(
                        ((now.u() - u) / scale).abs() <= 100.0 * OUTER_TOL.f
                            && (now.v() / v - 1.0).abs() <= 1e-15
                            && (now.t() - before.t()).abs() <= 1e-9,
                        "{context}: {now:?} against {before:?}"
                    );
                }
            }
            t0 += 0.0931;
        }
        println!(
            "{n} first steps: {landed} on the solve's Newton step bit for bit (the others \
             within {worst:e} K), {answered} on its answer"
        );
        assert!(landed * 100 >= 97 * n, "{landed} of {n} landed");
        assert!(answered * 2 >= n, "{answered} of {n} answered");
    }
}
