//! Region 1, compressed liquid: the basic equation g(p,T) (R7-97 Eq. 7).

use crate::coef::R1;
use crate::point::{Gibbs, Point, Sums, Terms, powers};

/// Reducing pressure p* = 16.53 MPa (R7-97 Eq. 7).
const P_STAR: f64 = 16.53e6;
/// Reducing temperature T* = 1386 K (R7-97 Eq. 7).
const T_STAR: f64 = 1386.0;

/// The terms of Eq. 7 for the power tables below: (7.1 − π)^0… and (τ − 1.222)^−41….
pub(crate) static TERMS: Terms<34> = Terms::new(&R1, 0, -41);

/// Eq. 7 at one (p, T) up to its sums: the power tables of a = 7.1 − π and b = τ − 1.222
/// that [`TERMS`] is summed over, and what the state is then built from.
pub(crate) struct Prepared {
    p: f64,
    t: f64,
    pi: f64,
    tau: f64,
    a: f64,
    b: f64,
    pub(crate) a_pow: [f64; 33],
    pub(crate) b_pow: [f64; 59],
}

impl Prepared {
    /// The power tables at pressure `p` (Pa) and temperature `t` (K).
    #[inline]
    pub(crate) fn new(p: f64, t: f64) -> Prepared {
        let pi = p / P_STAR;
        let tau = T_STAR / t;
        let a = 7.1 - pi;
        let b = tau - 1.222;
        Prepared {
            p,
            t,
            pi,
            tau,
            a,
            b,
            a_pow: powers::<33>(a, 0),
            b_pow: powers::<59>(b, -41),
        }
    }

    /// The state from the sums `s` of [`TERMS`] over the tables.
    #[inline]
    pub(crate) fn point(&self, s: Sums) -> Point {
        let g = gibbs_from(s, self.a, self.b);
        Point::from_gibbs(self.p, self.t, self.pi, self.tau, g)
    }
}

/// γ(π, τ) = Σ nᵢ (7.1 − π)^Iᵢ (τ − 1.222)^Jᵢ and its derivatives (R7-97 Eq. 7, Table 4).
#[inline]
fn gibbs(pi: f64, tau: f64) -> Gibbs {
    let a = 7.1 - pi;
    let b = tau - 1.222;
    let a_pow = powers::<33>(a, 0);
    let b_pow = powers::<59>(b, -41);
    gibbs_from(TERMS.sums(&a_pow, &b_pow), a, b)
}

/// γ and its derivatives from the sums `s` of [`TERMS`] taken in `a` = 7.1 − π and
/// `b` = τ − 1.222.
#[inline]
fn gibbs_from(s: Sums, a: f64, b: f64) -> Gibbs {
    // dγ/dπ = −dγ/da.
    Gibbs {
        g: s.s,
        gp: -s.si / a,
        gpp: s.sii / (a * a),
        gt: s.sj / b,
        gtt: s.sjj / (b * b),
        gpt: -s.sij / (a * b),
    }
}

/// The state from the region-1 equation at pressure `p` (Pa) and temperature `t` (K).
#[inline]
pub(crate) fn point(p: f64, t: f64) -> Point {
    let pi = p / P_STAR;
    let tau = T_STAR / t;
    Point::from_gibbs(p, t, pi, tau, gibbs(pi, tau))
}
