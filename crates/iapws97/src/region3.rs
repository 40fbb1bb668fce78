//! Region 3, near-critical: the basic equation f(ρ,T) (R7-97 Eq. 28), its density at
//! given (p,T), and the saturated densities it yields above 623.15 K.

use crate::coef::{R3, R3_N1};
use crate::constants::{R, RHOC, TC};
use crate::point::{Helmholtz, Point, Sums, Terms, powers};
use crate::solve::{self, Outcome, Tolerance};

/// The terms of Eq. 28 after n₁, for power tables from δ⁰ and τ⁰.
static TERMS: Terms<39> = Terms::new(&R3, 0, 0);

/// φ(δ, τ) = n₁ ln δ + Σ nᵢ δ^Iᵢ τ^Jᵢ and its derivatives (R7-97 Eq. 28, Table 32).
#[inline]
fn helmholtz(delta: f64, tau: f64) -> Helmholtz {
    let d_pow = powers::<12>(delta, 0);
    let t_pow = powers::<27>(tau, 0);
    helmholtz_from(TERMS.sums(&d_pow, &t_pow), delta, tau)
}

/// φ and its derivatives from the sums `s` of [`TERMS`] at `delta`, `tau`.
#[inline]
fn helmholtz_from(s: Sums, delta: f64, tau: f64) -> Helmholtz {
    Helmholtz {
        f: R3_N1 * delta.ln() + s.s,
        fd: (R3_N1 + s.si) / delta,
        fdd: (s.sii - R3_N1) / (delta * delta),
        ft: s.sj / tau,
        ftt: s.sjj / (tau * tau),
        fdt: s.sij / (delta * tau),
    }
}

/// The state from the region-3 equation at density `rho` (kg/m³) and temperature `t` (K).
#[inline]
pub(crate) fn point(rho: f64, t: f64) -> Point {
    let delta = rho / RHOC;
    let tau = TC / t;
    Point::from_helmholtz(rho, t, delta, tau, helmholtz(delta, tau))
}

/// The states at densities `rho` and `other` (kg/m³) on one isotherm `t` (K): [`point`]
/// at each, bit for bit, with the two sums taken side by side (see `Terms::sums_beside`).
pub(crate) fn points_beside(rho: f64, other: f64, t: f64) -> (Point, Point) {
    let tau = TC / t;
    let t_pow = powers::<27>(tau, 0);
    let (delta, other_delta) = (rho / RHOC, other / RHOC);
    let (d_pow, other_pow) = (powers::<12>(delta, 0), powers::<12>(other_delta, 0));
    let (s, other_s) = TERMS.sums_beside(&d_pow, &t_pow, &TERMS, &other_pow, &t_pow);
    let state =
        |rho, delta, s| Point::from_helmholtz(rho, t, delta, tau, helmholtz_from(s, delta, tau));
    (state(rho, delta, s), state(other, other_delta, other_s))
}

/// Newton steps on the isotherm polynomial allowed each root before [`Isotherm::newton`]
/// gives up.
const MAX_STEPS: u32 = 12;

/// A Newton step this small (relative to δ) ends the iteration: Newton squares the error,
/// so the one left after it is of order 1e-16 of δ, at the round-off [`Isotherm::check_both`]
/// allows.
const SETTLED_STEP: f64 = 1e-8;

/// The terms of R7-97 Table 30 that φ_δ keeps, those with Iᵢ ≥ 1 (the table lists them
/// by Iᵢ after the seven with Iᵢ = 0), as (Iᵢ, Jᵢ, Iᵢ nᵢ, Iᵢ |nᵢ|).
const PHI_DELTA_TERMS: [(usize, usize, f64, f64); 32] = {
    let mut out = [(0, 0, 0.0, 0.0); 32];
    let mut k = 0;
    while k < 32 {
        let (i, j, n) = R3[k + 7];
        let weight = i as f64 * n;
        out[k] = (i as usize, j as usize, weight, weight.abs());
        k += 1;
    }
    out
};

// `Isotherm::new` sums each a_I as one run of terms.
const _: () = {
    let mut k = 1;
    while k < PHI_DELTA_TERMS.len() {
        assert!(
            PHI_DELTA_TERMS[k - 1].0 <= PHI_DELTA_TERMS[k].0,
            "terms by I"
        );
        k += 1;
    }
};

/// Where each I's run of [`PHI_DELTA_TERMS`] ends: the terms with Iᵢ = I are
/// `RUN_END[I - 1]..RUN_END[I]` (`RUN_END[0]` = 0).
const RUN_END: [usize; 12] = {
    let mut out = [0; 12];
    let mut k = 0;
    let mut i = 1;
    while i < 12 {
        while k < PHI_DELTA_TERMS.len() && PHI_DELTA_TERMS[k].0 == i {
            k += 1;
        }
        out[i] = k;
        i += 1;
    }
    assert!(k == PHI_DELTA_TERMS.len(), "every term has 1 ≤ I ≤ 11");
    out
};

/// R7-97 Eq. 28's pressure on the isotherm T as a polynomial in δ = ρ/ρc:
/// δφ_δ = n₁ + Σ_{I=1}^{11} a_I δ^I with a_I = I Σ nᵢ τ^Jᵢ over the terms of Table 30 whose
/// Iᵢ = I.
pub(crate) struct Isotherm {
    t: f64,
    /// ρc R T, Pa: p = ρc R T δ · δφ_δ.
    scale: f64,
    /// a_I at index I (index 0 unused).
    a: [f64; 12],
    /// (I + 1) a_I: d(δ · δφ_δ)/dδ = n₁ + Σ (I + 1) a_I δ^I.
    slope: [f64; 12],
    /// I Σ |nᵢ| τ^Jᵢ: the size of the terms the sum cancels from, for its round-off.
    magnitude: [f64; 12],
}

impl Isotherm {
    pub(crate) fn new(t: f64) -> Isotherm {
        Isotherm::from_powers(t, &powers::<27>(TC / t, 0))
    }

    /// [`Isotherm::new`] from the power table τ⁰…τ²⁶ of τ = T_c/`t`.
    #[inline(always)]
    fn from_powers(t: f64, t_pow: &[f64; 27]) -> Isotherm {
        let mut a = [0.0; 12];
        let mut magnitude = [0.0; 12];
        // The terms come by I, so each a_I is one run of them: summed in registers, the
        // same additions in the same order as into the arrays, without a store and a load
        // between one and the next (at 640 K a saturation, `State::from_tx`, takes 310 ns
        // in place of 320). The runs' ends are constants, so that each run is a fixed list
        // of terms, with no test of I between one term and the next (480 instructions in
        // place of 600).
        for i in 1..12 {
            let (mut sum, mut size) = (0.0, 0.0);
            for &(_, j, weight, weight_abs) in &PHI_DELTA_TERMS[RUN_END[i - 1]..RUN_END[i]] {
                sum += weight * t_pow[j];
                size += weight_abs * t_pow[j];
            }
            a[i] = sum;
            magnitude[i] = size;
        }
        let mut slope = [0.0; 12];
        for (i, slope) in slope.iter_mut().enumerate() {
            *slope = (i + 1) as f64 * a[i];
        }
        Isotherm {
            t,
            scale: RHOC * R * t,
            a,
            slope,
            magnitude,
        }
    }

    /// Σ_{I=1}^{11} c_I δ^I, from the power table δ⁰…δ¹¹, in two interleaved sums.
    #[inline]
    fn sum(c: &[f64; 12], d: &[f64; 12]) -> f64 {
        let (mut odd, mut even) = (0.0, 0.0);
        for k in (1..11).step_by(2) {
            odd += c[k] * d[k];
            even += c[k + 1] * d[k + 1];
        }
        odd + c[11] * d[11] + even
    }

    /// Newton on p(δ) = `p` from each start in `delta` (for the saturated densities, the
    /// liquid's and the vapour's, in lockstep, so that their steps overlap in the
    /// pipeline): the densities it settles on and the steps taken, or `None` where a step
    /// finds the isotherm not rising or [`MAX_STEPS`] do not settle it.
    pub(crate) fn newton<const N: usize>(
        &self,
        p: f64,
        mut delta: [f64; N],
    ) -> Option<([f64; N], u32)> {
        let mut settled = [false; N];
        let mut steps = 0;
        for _ in 0..MAX_STEPS {
            for (delta, settled) in delta.iter_mut().zip(&mut settled) {
                if *settled {
                    continue;
                }
                let d = powers::<12>(*delta, 0);
                let dp = self.scale * (R3_N1 + Isotherm::sum(&self.slope, &d));
                if !(dp > 0.0 && dp.is_finite()) {
                    return None;
                }
                let residual = self.scale * *delta * (R3_N1 + Isotherm::sum(&self.a, &d)) - p;
                let step = residual / dp;
                *delta -= step;
                *settled = step.abs() <= SETTLED_STEP * *delta;
                steps += 1;
            }
            if settled == [true; N] {
                return Some((delta, steps));
            }
        }
        None
    }

    /// The round-off of Eq. 28's pressure at `delta`, Pa: one unit in the last place of
    /// ρRT (|n₁| + Σ|nᵢ Iᵢ δ^Iᵢ τ^Jᵢ|), the size of the terms δφ_δ is summed from.
    pub(crate) fn round_off(&self, delta: f64) -> f64 {
        let d = powers::<12>(delta, 0);
        f64::EPSILON * self.scale * delta * (R3_N1.abs() + Isotherm::sum(&self.magnitude, &d))
    }

    /// The full states at the liquid's and the vapour's `delta`, evaluated side by side
    /// ([`points_beside`]), if both pass `p` within round-off on the stable branch.
    pub(crate) fn check_both(&self, p: f64, delta: [f64; 2]) -> Option<(Point, Point)> {
        let (liquid, vapour) = points_beside(delta[0] * RHOC, delta[1] * RHOC, self.t);
        (self.passes(p, delta[0], &liquid) && self.passes(p, delta[1], &vapour))
            .then_some((liquid, vapour))
    }

    /// Whether `pt`, the state at `delta`, passes `p` within round-off on the stable
    /// branch.
    fn passes(&self, p: f64, delta: f64, pt: &Point) -> bool {
        (pt.p - p).abs() <= self.round_off(delta) && pt.kappa_t > 0.0
    }
}

/// The saturated phases' specific volumes and internal energies at `t` (623.15 K < T < T_c)
/// and `p` = p_s(T), by [`Isotherm::newton`] from `starts` (liquid, vapour; kg/m³), then
/// v and u = RT·τφ_τ (R7-97 Table 31) at each density from the one of Eq. 28's sums that
/// τφ_τ takes: the bits of the v and u of the states [`Isotherm::check_both`] makes of the
/// same densities, the same operations in the same order, without the other five sums,
/// the other properties or the check. `None` where Newton does not settle.
///
/// Not a saturation: nothing checks that the densities pass p on the stable branches. It
/// is for the residual of a first Newton step in T whose outcome a full saturation then
/// checks; where that check would have failed, the step costs the solve more steps, not
/// its accuracy.
pub(crate) fn saturated_energies(
    t: f64,
    p: f64,
    starts: (f64, f64),
) -> Option<([f64; 2], [f64; 2])> {
    let tau = TC / t;
    let t_pow = powers::<27>(tau, 0);
    let isotherm = Isotherm::from_powers(t, &t_pow);
    let (delta, _) = isotherm.newton(p, [starts.0 / RHOC, starts.1 / RHOC])?;
    // As `check_both` passes each δ to `points_beside` as ρ, and `point` takes δ = ρ/ρc.
    let rho = [delta[0] * RHOC, delta[1] * RHOC];
    let (liquid, vapour) = (
        powers::<12>(rho[0] / RHOC, 0),
        powers::<12>(rho[1] / RHOC, 0),
    );
    let (liquid_sj, vapour_sj) = TERMS.weighted_sums_beside(TAU_PHI_TAU, &liquid, &vapour, &t_pow);
    // As `Point::from_helmholtz` takes u = RT·τ·φ_τ, with φ_τ = Σ nJ δ^I τ^J / τ.
    let rt = R * t;
    Some((
        [1.0 / rho[0], 1.0 / rho[1]],
        [rt * tau * (liquid_sj / tau), rt * tau * (vapour_sj / tau)],
    ))
}

/// The weight of [`Terms`] whose sum is τφ_τ, Σ nᵢ Jᵢ δ^Iᵢ τ^Jᵢ (`Sums::sj`).
const TAU_PHI_TAU: usize = 3;

/// Solver settings for densities: the residual is relative to p, so 4 ulp is round-off.
const DENSITY_TOL: Tolerance = Tolerance {
    f: 4.0 * f64::EPSILON,
    x: 2e-15,
    max_iter: 100,
};

/// Why a density solve failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum DensityError {
    /// The iteration cap was hit, with the last relative residual.
    Stalled { iterations: u32, residual: f64 },
    /// The isotherm does not reach `p` on the branch asked for.
    NoRoot,
}

/// The density in `[lo, hi]` (kg/m³) at which the region-3 isotherm `t` passes `p` (Pa),
/// starting from `rho0`: the isotherm must be increasing on the bracket.
pub(crate) fn density_on(
    p: f64,
    t: f64,
    lo: f64,
    hi: f64,
    rho0: f64,
) -> Result<(f64, Point, u32), DensityError> {
    // The residual is taken in x = ρ/ρc so that the x tolerance is relative.
    let outcome = solve::increasing(lo / RHOC, hi / RHOC, rho0 / RHOC, DENSITY_TOL, |x| {
        let pt = point(x * RHOC, t);
        let dp_dx = RHOC / (pt.kappa_t * x * RHOC);
        Ok::<_, DensityError>(((pt.p - p) / p, dp_dx / p, pt))
    })?;
    match outcome {
        Outcome::Found {
            x,
            value,
            iterations,
            ..
        } => Ok((x * RHOC, value, iterations)),
        Outcome::Below | Outcome::Above => Err(DensityError::NoRoot),
        Outcome::Stalled {
            iterations,
            residual,
        } => Err(DensityError::Stalled {
            iterations,
            residual,
        }),
    }
}

/// Which side of the critical density a density solve looks on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Branch {
    /// ρ ≥ ρc: the liquid branch.
    Liquid,
    /// ρ ≤ ρc: the vapour branch.
    Vapour,
}

/// Starting densities (liquid, vapour) in kg/m³ for Newton at `t`: the auxiliary saturated
/// densities of Wagner and Pruß (J. Phys. Chem. Ref. Data 22 (1993), Eqs. 2.3 and 2.2),
/// used only as starting points, with their fractional powers of
/// ϑ = 1 − T/T_c taken as integer powers of ϑ^(1/3) and ϑ^(1/6): one cube root, one square
/// root and one exponential for both, where ten `powf` calls cost more than the whole
/// Newton solve. They lie within 8e-4 of Eq. 28's saturated densities up to 640 K and
/// within 2.5 % up to the bridge.
pub(crate) fn saturated_density_guess(t: f64) -> (f64, f64) {
    let th = (1.0 - t / TC).max(0.0);
    // c3 = ϑ^(1/3); the liquid's exponents are 1, 2, 5, 16, 43 and 110 thirds.
    let c3 = th.cbrt();
    let c3_2 = c3 * c3;
    let c3_4 = c3_2 * c3_2;
    let c3_5 = c3_4 * c3;
    let c3_16 = {
        let c3_8 = c3_4 * c3_4;
        c3_8 * c3_8
    };
    let c3_43 = {
        let c3_32 = c3_16 * c3_16;
        c3_32 * c3_5 * c3_4 * c3_2
    };
    let c3_110 = {
        let c3_86 = c3_43 * c3_43;
        c3_86 * c3_16 * c3_4 * c3_4
    };
    let liquid = RHOC
        * (1.0 + 1.99274064 * c3 + 1.09965342 * c3_2
            - 0.510839303 * c3_5
            - 1.75493479 * c3_16
            - 45.5170352 * c3_43
            - 6.74694450e5 * c3_110);
    // c6 = ϑ^(1/6); the vapour's exponents are 2, 4, 8, 18, 37 and 71 sixths.
    let c6 = c3.sqrt();
    let c6_2 = c3;
    let c6_4 = c3_2;
    let c6_8 = c3_4;
    let c6_18 = c3_4 * c3_4 * c3;
    let c6_37 = c6_18 * c6_18 * c6;
    let c6_71 = c6_37 * c6_18 * c6_8 * c6_8;
    let vapour = RHOC
        * (-2.03150240 * c6_2
            - 2.68302940 * c6_4
            - 5.38626492 * c6_8
            - 17.2991605 * c6_18
            - 44.7586581 * c6_37
            - 63.9201063 * c6_71)
            .exp();
    (liquid, vapour)
}

/// The saturated liquid and vapour densities at `t` (623.15 K < T < T_c) where the
/// region-3 isotherm passes p_s(T) on each branch.
///
/// Each root is approached by Newton from its stable side: from above on the liquid branch,
/// where the isotherm rises and is convex, and from below on the vapour branch, where it
/// rises and is concave. Newton then moves monotonically onto the root and never crosses
/// into the van der Waals loop, however narrow the loop is near T_c.
pub(crate) fn saturated_densities(t: f64, p_s: f64) -> Result<(Point, Point, u32), DensityError> {
    let mut iterations = 0;
    let guesses = saturated_density_guess(t);
    let mut solve = |branch: Branch| {
        let guess = match branch {
            Branch::Liquid => guesses.0,
            Branch::Vapour => guesses.1,
        };
        let mut rho = match branch {
            Branch::Liquid => guess * 1.02,
            Branch::Vapour => guess * 0.98,
        };
        let mut best: Option<(f64, Point)> = None;
        for iter in 1..=DENSITY_TOL.max_iter {
            let pt = point(rho, t);
            let slope = 1.0 / (pt.kappa_t * rho);
            if slope.is_nan() || slope <= 0.0 {
                return Err(DensityError::NoRoot);
            }
            let residual = (pt.p - p_s).abs();
            let last = best.map_or(f64::INFINITY, |b| b.0);
            // Converged once the step is below round-off, or once Newton stops reducing the
            // residual: it has reached the equation's own round-off (1e-13 to 1e-11 of p,
            // as the terms of δφ_δ cancel by factors of 10³ to 10⁵). Near T_c the density
            // is so sensitive to p that stopping any earlier shows in h and s.
            if residual >= last && residual < 1e-10 * p_s {
                iterations += iter;
                return Ok(best.map_or(pt, |b| b.1));
            }
            if residual < last {
                best = Some((residual, pt));
            }
            let step = (pt.p - p_s) / slope;
            rho -= step;
            if step.abs() <= DENSITY_TOL.x * rho {
                iterations += iter;
                return Ok(point(rho, t));
            }
        }
        Err(DensityError::Stalled {
            iterations: DENSITY_TOL.max_iter,
            residual: f64::NAN,
        })
    };
    let liquid = solve(Branch::Liquid)?;
    let vapour = solve(Branch::Vapour)?;
    if liquid.v < vapour.v {
        Ok((liquid, vapour, iterations))
    } else {
        Err(DensityError::NoRoot)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The isotherm's coefficients, each a_I summed as one run of terms, are the sums
    /// into the arrays term by term, bit for bit.
    #[test]
    fn isotherm_coefficients_are_the_termwise_sums() {
        for t in [623.15, 630.0, 640.0, 646.0, 647.0, 700.0, 863.0] {
            let isotherm = Isotherm::new(t);
            let t_pow = powers::<27>(TC / t, 0);
            let (mut a, mut magnitude) = ([0.0; 12], [0.0; 12]);
            for &(i, j, weight, weight_abs) in &PHI_DELTA_TERMS {
                a[i] += weight * t_pow[j];
                magnitude[i] += weight_abs * t_pow[j];
            }
            assert_eq!(isotherm.a.map(f64::to_bits), a.map(f64::to_bits), "T = {t}");
            assert_eq!(
                isotherm.magnitude.map(f64::to_bits),
                magnitude.map(f64::to_bits),
                "T = {t}"
            );
        }
    }

    /// [`saturated_energies`] gives the bits of the v and u of the saturated phases that
    /// [`Isotherm::newton`] and [`Isotherm::check_both`] make from the same starts (the
    /// full saturation's path, `saturation::settled`), from the auxiliary densities and
    /// from starts 1e-9 off the roots, over the whole range it serves.
    #[test]
    fn saturated_energies_are_the_checked_states_bits() {
        let mut n = 0;
        let mut t = 623.15 + 1e-6;
        while t < TC - 1.0 {
            let p = crate::region4::p_sat(t);
            let guess = saturated_density_guess(t);
            let isotherm = Isotherm::new(t);
            let (roots, _) = isotherm
                .newton(p, [guess.0 / RHOC, guess.1 / RHOC])
                .unwrap();
            let near = (
                roots[0] * RHOC * (1.0 + 1e-9),
                roots[1] * RHOC * (1.0 - 1e-9),
            );
            for starts in [guess, near] {
                let (deltas, _) = isotherm
                    .newton(p, [starts.0 / RHOC, starts.1 / RHOC])
                    .unwrap();
                let (liquid, vapour) = isotherm.check_both(p, deltas).unwrap();
                let (v, u) = saturated_energies(t, p, starts).unwrap();
                assert_eq!(
                    v.map(f64::to_bits),
                    [liquid.v, vapour.v].map(f64::to_bits),
                    "T = {t}"
                );
                assert_eq!(
                    u.map(f64::to_bits),
                    [liquid.u, vapour.u].map(f64::to_bits),
                    "T = {t}"
                );
                n += 1;
            }
            t += 0.0173;
        }
        assert!(n > 2000, "{n}");
    }

    /// Two states on an isotherm taken side by side are [`point`] at each, bit for bit.
    #[test]
    fn points_beside_are_each_point_bit_for_bit() {
        for t in [623.15, 630.0, 640.0, 646.0, 647.0, 700.0, 863.0] {
            for (rho, other) in [(600.0, 100.0), (322.0, 322.0), (40.0, 760.0)] {
                let (a, b) = points_beside(rho, other, t);
                assert_eq!(a, point(rho, t), "T = {t}, ρ = {rho}");
                assert_eq!(b, point(other, t), "T = {t}, ρ = {other}");
            }
        }
    }
}
