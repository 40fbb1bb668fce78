//! Region 2, vapour: the basic equation g(p,T) (R7-97 Eq. 15) and the metastable-vapour
//! equation (R7-97 Eq. 18).

use crate::coef::{R2_IDEAL, R2_META_IDEAL_N1, R2_META_IDEAL_N2, R2_META_RES, R2_RES};
use crate::point::{Gibbs, Point, Sums, Terms, powers};

/// Reducing pressure p* = 1 MPa (R7-97 Eq. 15).
const P_STAR: f64 = 1e6;
/// Reducing temperature T* = 540 K (R7-97 Eq. 15).
const T_STAR: f64 = 540.0;

/// The ideal-gas part γ⁰ = ln π + Σ n⁰ᵢ τ^J⁰ᵢ (R7-97 Eq. 16) with its derivatives;
/// `n1`, `n2` replace the first two coefficients (Eq. 18 uses other values).
#[inline]
fn ideal(pi: f64, tau: f64, n1: f64, n2: f64) -> Gibbs {
    // τ^J for J = −7 … 3 covers every exponent and the J−1, J−2 of the derivatives.
    let t_pow = powers::<11>(tau, -7);
    let (mut g, mut gt, mut gtt) = (pi.ln(), 0.0, 0.0);
    for (idx, &(j, n)) in R2_IDEAL.iter().enumerate() {
        let n = match idx {
            0 => n1,
            1 => n2,
            _ => n,
        };
        let fj = f64::from(j);
        let base = (j + 7) as usize;
        g += n * t_pow[base];
        gt += n * fj * t_pow[base - 1];
        gtt += n * fj * (fj - 1.0) * t_pow[base - 2];
    }
    Gibbs {
        g,
        gp: 1.0 / pi,
        gpp: -1.0 / (pi * pi),
        gt,
        gtt,
        gpt: 0.0,
    }
}

/// The residual terms of Eq. 17 (stable) and Eq. 19 (metastable), for power tables from
/// π⁰ and (τ − 0.5)⁰.
pub(crate) static RESIDUAL: Terms<43> = Terms::new(&R2_RES, 0, 0);
static META_RESIDUAL: Terms<13> = Terms::new(&R2_META_RES, 0, 0);

/// The residual part γʳ = Σ nᵢ π^Iᵢ (τ − 0.5)^Jᵢ over `terms` (R7-97 Eqs. 17 and 19).
#[inline]
fn residual<const N: usize, const NI: usize, const NJ: usize>(
    terms: &Terms<N>,
    pi: f64,
    tau: f64,
) -> Gibbs {
    let b = tau - 0.5;
    let a_pow = powers::<NI>(pi, 0);
    let b_pow = powers::<NJ>(b, 0);
    residual_from(terms.sums(&a_pow, &b_pow), pi, b)
}

/// γʳ and its derivatives from the sums `s` taken in π and `b` = τ − 0.5.
#[inline]
fn residual_from(s: Sums, pi: f64, b: f64) -> Gibbs {
    Gibbs {
        g: s.s,
        gp: s.si / pi,
        gpp: s.sii / (pi * pi),
        gt: s.sj / b,
        gtt: s.sjj / (b * b),
        gpt: s.sij / (pi * b),
    }
}

/// Eq. 15 at one (p, T) up to the sums of its residual part: the power tables of π and
/// b = τ − 0.5 that [`RESIDUAL`] is summed over, and what the state is then built from.
pub(crate) struct Prepared {
    p: f64,
    t: f64,
    pi: f64,
    tau: f64,
    b: f64,
    pub(crate) a_pow: [f64; 25],
    pub(crate) b_pow: [f64; 59],
}

impl Prepared {
    /// The power tables at pressure `p` (Pa) and temperature `t` (K).
    #[inline]
    pub(crate) fn new(p: f64, t: f64) -> Prepared {
        let pi = p / P_STAR;
        let tau = T_STAR / t;
        let b = tau - 0.5;
        Prepared {
            p,
            t,
            pi,
            tau,
            b,
            a_pow: powers::<25>(pi, 0),
            b_pow: powers::<59>(b, 0),
        }
    }

    /// The state from the sums `s` of [`RESIDUAL`] over the tables, with the ideal part.
    #[inline(always)]
    pub(crate) fn point(&self, s: Sums) -> Point {
        let (pi, tau) = (self.pi, self.tau);
        let g = sum(
            ideal(pi, tau, R2_IDEAL[0].1, R2_IDEAL[1].1),
            residual_from(s, pi, self.b),
        );
        Point::from_gibbs(self.p, self.t, pi, tau, g)
    }
}

fn sum(a: Gibbs, b: Gibbs) -> Gibbs {
    Gibbs {
        g: a.g + b.g,
        gp: a.gp + b.gp,
        gpp: a.gpp + b.gpp,
        gt: a.gt + b.gt,
        gtt: a.gtt + b.gtt,
        gpt: a.gpt + b.gpt,
    }
}

/// The state from the region-2 equation at pressure `p` (Pa) and temperature `t` (K).
#[inline]
pub(crate) fn point(p: f64, t: f64) -> Point {
    let eq = Prepared::new(p, t);
    eq.point(RESIDUAL.sums(&eq.a_pow, &eq.b_pow))
}

/// The state from the metastable-vapour equation (R7-97 Eq. 18) at `p` (Pa), `t` (K).
pub(crate) fn metastable_point(p: f64, t: f64) -> Point {
    let pi = p / P_STAR;
    let tau = T_STAR / t;
    let g = sum(
        ideal(pi, tau, R2_META_IDEAL_N1, R2_META_IDEAL_N2),
        residual::<13, 6, 17>(&META_RESIDUAL, pi, tau),
    );
    Point::from_gibbs(p, t, pi, tau, g)
}
