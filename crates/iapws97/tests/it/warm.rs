//! `State::from_pair_warm` against the general solves: from any warm state, near or far,
//! in any region or on a boundary, the warm-started call gives the state the pair's own
//! constructor gives, to its tolerance, or the same error (an ambiguity must still be
//! named, a bound still reported). Reference: the general solves, which `inverses.rs`,
//! `t_pairs.rs` and `boundary_round_trips.rs` hold to the forward equations.

use iapws97::constants::{P_MAX, R, T_13, T_MAX, T_MIN, TC};
use iapws97::{Pair, State};
use proptest::prelude::*;

use crate::boundary_round_trips::{PAIRS, boundary_state, letters, solve, value};

/// A state anywhere in IF97's range: (p,T) with p log-uniform from 1 Pa to 100 MPa, or a
/// mixture by (T,x).
fn any_state() -> impl Strategy<Value = State> {
    prop_oneof![
        3 => (0.0..(P_MAX.ln()), T_MIN..T_MAX)
            .prop_filter_map("out of range", |(lnp, t)| State::from_pt(lnp.exp(), t).ok()),
        1 => (T_MIN..TC, 0.0..=1.0f64).prop_filter_map("out of range", |(t, x)| {
            State::from_tx(t, x).ok()
        }),
    ]
}

/// A step from a state: each of the pair's values moved by a relative amount from 1e-12
/// to 1e-2 (either sign), as a simulation's step or a coarse sweep would move them.
fn step() -> impl Strategy<Value = (f64, f64)> {
    let one = (-12.0..-2.0f64, any::<bool>()).prop_map(|(e, neg)| {
        let d = 10f64.powf(e);
        if neg { -d } else { d }
    });
    (one.clone(), one)
}

/// Whether `state` has the pair's values (`a`, `b`) to `tol` of their scales.
fn has_pair(state: &State, pair: Pair, (a, b): (f64, f64), tol: f64) -> bool {
    let [qa, qb] = letters(pair);
    let ((ya, sa), (yb, sb)) = (value(state, qa), value(state, qb));
    (ya - a).abs() <= tol * sa && (yb - b).abs() <= tol * sb
}

/// The warm call and the pair's constructor agree: the same region, T to 1e-9 K and
/// 1e-11 of itself, p to 1e-9 of itself, h and s to 1e-9, the quality to 1e-9 (but
/// within 1 K of T_c); or the same error.
///
/// Where the pair fixes the state badly, T and p may differ more, if both states have
/// the pair to 1e-10 (the general solves accept 1e-11 beside a boundary) and lie within
/// 1e-6 K and 1e-4 of p of each other: (T,h) and (T,u)
/// in a dilute gas, whose h and u depart from the ideal gas's only in proportion to p (p
/// to an absolute few µPa at 2000 K, see `State::from_th`: there 1e-5 Pa); a liquid's p from its volume,
/// through 1/κ_T (tenths of a µPa per ulp of v); (h,s) in a wet state near the saturated
/// liquid, where the wet isobars of neighbouring T run nearly parallel in the h-s plane
/// (T to a few nK).
fn agree(pair: Pair, a: f64, b: f64, warm: &State) -> Result<(), TestCaseError> {
    let ours = State::from_pair_warm(pair, a, b, warm);
    let general = solve(pair, a, b);
    let context =
        || format!("{pair:?} ({a:e}, {b:e}) from {warm:?}: warm {ours:?}, general {general:?}");
    match (&ours, &general) {
        // (u,v) is `from_uv_warm`, older than the rest and kept bit for bit (the
        // simulation's path): beside a boundary, where IF97's two equations overlap by
        // their inconsistency, it can settle on the warm state's side, a state with the
        // same (u,v) to round-off as the general solve's on the other (seen at B23 by
        // 100 MPa: 2.5 kPa and 6 mK apart, at 79 MPa 8 kPa and 33 mK; and on 623.15 K,
        // where the saturated phases
        // change equation: two mixtures 5 mK apart).
        (Ok(w), Ok(g))
            if pair == Pair::UV
                && (w.region() != g.region() || (w.t() - T_13) * (g.t() - T_13) < 0.0) =>
        {
            for state in [w, g] {
                prop_assert!((state.u() / a - 1.0).abs() <= 1e-9, "{}", context());
                prop_assert!((state.v() / b - 1.0).abs() <= 1e-9, "{}", context());
            }
            prop_assert!((w.t() - g.t()).abs() <= 0.1, "{}", context());
            prop_assert!((w.p() / g.p() - 1.0).abs() <= 1e-3, "{}", context());
        }
        (Ok(w), Ok(g)) => {
            prop_assert!(w.region() == g.region(), "{}", context());
            let (dt, dp) = ((w.t() - g.t()).abs(), (w.p() / g.p() - 1.0).abs());
            if dt > 1e-9 + 1e-11 * g.t() || dp > 1e-9 {
                let both = has_pair(w, pair, (a, b), 1e-10) && has_pair(g, pair, (a, b), 1e-10);
                let dilute = matches!(pair, Pair::TH | Pair::TU) && (w.p() - g.p()).abs() <= 1e-5;
                prop_assert!(
                    both && dt <= 1e-6 && (dp <= 1e-4 || dilute),
                    "{}",
                    context()
                );
                return Ok(());
            }
            let (xw, xg) = (w.x().unwrap_or(0.0), g.x().unwrap_or(0.0));
            // Near T_c the saturated densities are fixed by p_s only as well as the flat
            // isotherm lets them be ((∂p/∂ρ)_T → 0), and x = (v − v′)/(v″ − v′) with them
            // (1e-4 apart within 1e-9 K of T_c); the mixture's h and s are not.
            if TC - g.t() > 1.0 {
                prop_assert!((xw - xg).abs() <= 1e-9, "{}", context());
            }
            let rt = R * g.t();
            prop_assert!(
                (w.h() - g.h()).abs() <= 1e-9 * g.h().abs().max(rt),
                "{}",
                context()
            );
            prop_assert!(
                (w.s() - g.s()).abs() <= 1e-9 * g.s().abs().max(R),
                "{}",
                context()
            );
        }
        (Err(w), Err(g)) => prop_assert!(format!("{w:?}") == format!("{g:?}"), "{}", context()),
        _ => prop_assert!(false, "{}", context()),
    }
    Ok(())
}

/// The pair's values of `state`, each moved by its share of `step`.
fn stepped(pair: Pair, state: &State, (da, db): (f64, f64)) -> (f64, f64) {
    let [qa, qb] = letters(pair);
    let (a, sa) = value(state, qa);
    let (b, sb) = value(state, qb);
    // A quality moves absolutely, and stays a quality.
    let moved = |q: char, y: f64, scale: f64, d: f64| match q {
        'x' => (y + d).clamp(0.0, 1.0),
        _ => y + d * scale,
    };
    (moved(qa, a, sa, da), moved(qb, b, sb, db))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    /// One step from a state anywhere.
    #[test]
    fn a_step_from_anywhere(warm in any_state(), d in step()) {
        for pair in PAIRS {
            let (a, b) = stepped(pair, &warm, d);
            agree(pair, a, b, &warm)?;
        }
    }

    /// One step from a state on or beside a boundary, or at the critical point.
    #[test]
    fn a_step_from_a_boundary(warm in boundary_state(), d in step()) {
        for pair in PAIRS {
            let (a, b) = stepped(pair, &warm, d);
            agree(pair, a, b, &warm)?;
        }
    }

    /// One step from a mixture above 623.15 K, whose kept saturated densities start the
    /// density solve of every pair that stays a mixture nearby.
    #[test]
    fn a_step_from_a_mixture_above_62315_k(
        warm in (T_13..TC, 0.0..=1.0f64)
            .prop_filter_map("out of range", |(t, x)| State::from_tx(t, x).ok()),
        d in step(),
    ) {
        for pair in PAIRS {
            let (a, b) = stepped(pair, &warm, d);
            agree(pair, a, b, &warm)?;
        }
    }

    /// A far jump: the warm state and the target are unrelated states.
    #[test]
    fn a_jump_between_unrelated_states(warm in any_state(), target in any_state()) {
        for pair in PAIRS {
            let [qa, qb] = letters(pair);
            let (a, b) = (value(&target, qa).0, value(&target, qb).0);
            if a.is_finite() && b.is_finite() {
                agree(pair, a, b, &warm)?;
            }
        }
    }
}

/// `from_pair` is each pair's own constructor.
#[test]
fn from_pair_is_the_pairs_constructor() {
    let state = State::from_pt(3e6, 700.0).unwrap();
    let wet = State::from_tx(400.0, 0.3).unwrap();
    for pair in PAIRS {
        for s in [state, wet] {
            let [qa, qb] = letters(pair);
            let (a, b) = (value(&s, qa).0, value(&s, qb).0);
            if a.is_finite() && b.is_finite() {
                assert_eq!(
                    format!("{:?}", State::from_pair(pair, a, b)),
                    format!("{:?}", solve(pair, a, b)),
                    "{pair:?}"
                );
            }
        }
    }
}
