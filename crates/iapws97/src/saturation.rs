//! Saturated liquid and vapour at a temperature, from the basic equations, and the
//! properties of a liquid–vapour mixture built on them.

use crate::constants::{RHOC, T_13, TC};
use crate::error::{Error, Pair};
use crate::point::Point;
use crate::region3::{self, DensityError, Isotherm};
use crate::{region1, region2, region4};

/// The two saturated phases at one temperature.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Saturation {
    /// Temperature, K.
    pub(crate) t: f64,
    /// Saturation pressure, Pa (R7-97 Eq. 30).
    pub(crate) p: f64,
    /// dp_s/dT, Pa/K.
    pub(crate) dpdt: f64,
    /// The saturated liquid.
    pub(crate) liquid: Point,
    /// The saturated vapour.
    pub(crate) vapour: Point,
    /// Density-solve iterations spent (zero up to 623.15 K).
    pub(crate) iterations: u32,
}

/// Within this distance of T_c the saturated densities are bridged to the critical point.
///
/// There the loop of the region-3 isotherm is lower than the inconsistency between R7-97
/// Eq. 28 and Eq. 30: p₃(ρ, T) no longer reaches p_s(T) on both branches (it does down to
/// 5.6e-5 K below T_c, not at 3.2e-5 K). Inside the band, ρ′ − ρc and ρ″ − ρc are scaled
/// from their values at the band's edge by ((T_c − T)/band)^(1/3), the critical exponent
/// of the auxiliary equations of Wagner and Pruß, so the densities meet at ρc continuously.
pub(crate) const CRITICAL_BAND_K: f64 = 1e-4;

/// The saturated phases at `t`,
/// 273.15 K ≤ T ≤ T_c (the caller checks the range).
///
/// Up to 623.15 K the liquid is region 1 and the vapour region 2 at p_s(T). Above, both
/// come from region 3 at the densities where p₃(ρ, T) = p_s(T), so that two-phase states
/// are consistent with the basic equation, not with the backward equations of SR5-05.
pub(crate) fn at_temperature(t: f64) -> Result<Saturation, Error> {
    let (p, dpdt) = region4::p_sat_and_slope(t);
    build(t, p, dpdt)
}

/// The saturated phases at `p`, p_s(273.15 K) ≤ p ≤ p_c (the caller checks the range): at
/// T_s(p), with the phases evaluated at exactly `p`.
///
/// T_s(p) is R7-97 Eq. 31 refined by one Newton step on Eq. 30, so that p_s(T_s) = p to
/// round-off. Eq. 31 alone inverts Eq. 30 only to about 2e-11 K near T_c, where the
/// saturated liquid's enthalpy changes by 1e8 J/(kg·K): enough to put a state made from
/// (T, x) outside the two-phase range computed from its own pressure.
pub(crate) fn at_pressure(p: f64) -> Result<Saturation, Error> {
    let (t, dpdt) = t_at_pressure(p);
    build(t, p, dpdt)
}

/// T_s(`p`) as [`at_pressure`] takes it, with dp_s/dT there.
fn t_at_pressure(p: f64) -> (f64, f64) {
    let t = region4::t_sat(p).clamp(crate::constants::T_MIN, TC);
    let (p_t, dpdt) = region4::p_sat_and_slope(t);
    let t = if dpdt > 0.0 {
        (t - (p_t - p) / dpdt).clamp(crate::constants::T_MIN, TC)
    } else {
        t
    };
    let (_, dpdt) = region4::p_sat_and_slope(t);
    (t, dpdt)
}

fn build(t: f64, p: f64, dpdt: f64) -> Result<Saturation, Error> {
    if t <= T_13 {
        let (liquid, vapour) = phases_below_62315(p, t);
        return Ok(Saturation {
            t,
            p,
            dpdt,
            liquid,
            vapour,
            iterations: 0,
        });
    }
    if t > TC - CRITICAL_BAND_K {
        let edge_t = TC - CRITICAL_BAND_K;
        let edge = solved(edge_t, region4::p_sat(edge_t), 0.0)?;
        let scale = ((TC - t).max(0.0) / CRITICAL_BAND_K).cbrt();
        let bridged = |pt: &Point| region3::point(RHOC + (1.0 / pt.v - RHOC) * scale, t);
        return Ok(Saturation {
            t,
            p,
            dpdt,
            liquid: bridged(&edge.liquid),
            vapour: bridged(&edge.vapour),
            iterations: edge.iterations,
        });
    }
    if let Some(sat) = settled(t, p, dpdt, region3::saturated_density_guess(t)) {
        return Ok(sat);
    }
    solved(t, p, dpdt)
}

/// The saturated liquid (region 1) and vapour (region 2) at `p`, `t`: `region1::point`
/// and `region2::point` bit for bit, with the two equations' sums taken side by side
/// (see `Terms::sums_beside`).
fn phases_below_62315(p: f64, t: f64) -> (Point, Point) {
    let liquid = region1::Prepared::new(p, t);
    let vapour = region2::Prepared::new(p, t);
    let (liquid_sums, vapour_sums) = region1::TERMS.sums_beside(
        &liquid.a_pow,
        &liquid.b_pow,
        &region2::RESIDUAL,
        &vapour.a_pow,
        &vapour.b_pow,
    );
    (liquid.point(liquid_sums), vapour.point(vapour_sums))
}

/// A mixture's saturation line about its T, kept in its [`State`] for the warm (h,s)
/// solve's first step (see `hs_predict` in `warm.rs`): what a second-order step in T
/// along the line needs beyond the mixture's own v, s, x and dp_s/dT. Taken from the
/// saturated phases the mixture is built on, with no evaluation and no division of its
/// own (every mixture keeps one; the step divides).
///
/// [`State`]: crate::State
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Line {
    /// g″ − g′, J/kg, with g = h − T·s: the phases' Gibbs energies are not equal on IF97's
    /// saturation line (Eqs. 7 and 15 at Eq. 30's p_s differ by 11.4 J/kg at 373.15 K;
    /// Eq. 28's phases by 1.8 J/kg at 640 K), so a mixture's h − T·s depends on its
    /// quality.
    pub(crate) dg: f64,
    /// s″ − s′, J/(kg·K).
    pub(crate) ds: f64,
    /// v″ − v′, m³/kg.
    pub(crate) dv: f64,
    /// T·ds/dT along the line of the liquid and the vapour, c_p − T·(∂v/∂T)_p·dp_s/dT
    /// (Maxwell's (∂s/∂p)_T = −(∂v/∂T)_p), J/(kg·K).
    pub(crate) t_ds_dt: [f64; 2],
    /// The mixture's dv/dT along the line at its quality, m³/(kg·K).
    pub(crate) dv_dt: f64,
}

impl Saturation {
    /// The line at the mixture of vapour fraction `x` on `self`, to keep (see [`Line`]).
    pub(crate) fn line(&self, x: f64) -> Line {
        let (l, g, t) = (&self.liquid, &self.vapour, self.t);
        let t_ds_dt = |pt: &Point| pt.cp - t * pt.dv_dt() * self.dpdt;
        let dv_dt = |pt: &Point| along_line(pt, self.dpdt).0;
        Line {
            dg: (g.h - t * g.s) - (l.h - t * l.s),
            ds: g.s - l.s,
            dv: g.v - l.v,
            t_ds_dt: [t_ds_dt(l), t_ds_dt(g)],
            dv_dt: dv_dt(l) + x * (dv_dt(g) - dv_dt(l)),
        }
    }
}

/// The saturated phases of a mixture above 623.15 K, kept in its [`State`] to start the
/// next density solve near it: each phase's specific volume and its slope along the
/// saturation line, (∂v/∂T)_p + (∂v/∂p)_T·dp_s/dT, at the mixture's T.
///
/// [`State`]: crate::State
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Phases {
    t: f64,
    /// v′ and v″, m³/kg.
    v: [f64; 2],
    /// dv′/dT and dv″/dT along the line, m³/(kg·K).
    slope: [f64; 2],
}

/// How far (K) from a kept [`Phases`] its densities start the solve. The linear
/// prediction from them is off by about ½ (d²ρ/dT²)·ΔT²: 1.1e-5 of ρ at 640 K and 3e-4 at
/// T_c − 1 K for 0.1 K, 1e-9 and 3e-8 for 1 mK, where the auxiliary densities are off by
/// 8e-4 and 9e-3. From 1 mK away each phase's Newton settles in one step (two near
/// T_c − 1 K) in place of three or four.
const NEAR_K: f64 = 0.1;

impl Saturation {
    /// The phases to keep for a later solve near `self.t`: above 623.15 K and 1 K below
    /// T_c (where the warm mixtures stop, see `T_MIXTURE_MAX` in `warm.rs`); `None` where
    /// no density is solved for, or the isotherm flattens towards C.
    pub(crate) fn phases(&self) -> Option<Phases> {
        let (l, g) = (&self.liquid, &self.vapour);
        let along = |pt: &Point| along_line(pt, self.dpdt).0;
        (T_13 < self.t && self.t <= TC - 1.0).then(|| Phases {
            t: self.t,
            v: [l.v, g.v],
            slope: [along(l), along(g)],
        })
    }
}

impl Phases {
    /// Starting densities (liquid, vapour) in kg/m³ at `t` from the kept phases, each
    /// phase's v moved along its slope; `None` unless `t` is within [`NEAR_K`] of the kept
    /// T and inside the kept phases' own range.
    fn starts(&self, t: f64) -> Option<(f64, f64)> {
        let dt = t - self.t;
        let near = dt.abs() <= NEAR_K && T_13 < t && t <= TC - 1.0;
        let rho = |k: usize| 1.0 / (self.v[k] + self.slope[k] * dt);
        near.then(|| (rho(0), rho(1)))
    }
}

/// The internal energy at `t` of the mixture of specific volume `v` (J/kg, quality not
/// limited to [0, 1]), its phases' densities solved from `near`'s starts as
/// [`at_temperature_near`] solves them, but only v and u evaluated there (see
/// [`region3::saturated_energies`]): for the first step of a warm two-phase (u, v) solve,
/// whose next evaluation, a full saturation, checks it. `None` where `near` gives no start
/// at `t` ([`NEAR_K`]) or Newton does not settle.
pub(crate) fn mixture_energy_near(t: f64, v: f64, near: &Phases) -> Option<f64> {
    let starts = near.starts(t)?;
    let (v_phases, u_phases) = region3::saturated_energies(t, region4::p_sat(t), starts)?;
    let dv = v_phases[1] - v_phases[0];
    // As `quality_at_volume` and `Saturation::u` take them.
    (dv > 0.0).then(|| {
        let x = (v - v_phases[0]) / dv;
        u_phases[0] + x * (u_phases[1] - u_phases[0])
    })
}

/// [`at_temperature`], with the density solve started from `near` where it lies within
/// [`NEAR_K`]: the same saturated phases, to the round-off both solves stop at (see
/// [`settled`]), not always the same bits, as Newton's last iterate depends on its start.
pub(crate) fn at_temperature_near(t: f64, near: Option<&Phases>) -> Result<Saturation, Error> {
    let (p, dpdt) = region4::p_sat_and_slope(t);
    build_near(t, p, dpdt, near)
}

/// [`at_pressure`], with the density solve started from `near` as
/// [`at_temperature_near`]'s.
pub(crate) fn at_pressure_near(p: f64, near: Option<&Phases>) -> Result<Saturation, Error> {
    let (t, dpdt) = t_at_pressure(p);
    build_near(t, p, dpdt, near)
}

fn build_near(t: f64, p: f64, dpdt: f64, near: Option<&Phases>) -> Result<Saturation, Error> {
    // `starts` holds t inside (623.15 K, T_c − 1 K], where `build` would call `settled`
    // too; where the start from `near` does not settle, `build` starts afresh.
    let hinted = near
        .and_then(|near| near.starts(t))
        .and_then(|starts| settled(t, p, dpdt, starts));
    match hinted {
        Some(sat) => Ok(sat),
        None => build(t, p, dpdt),
    }
}

/// The saturated phases at `t` above 623.15 K by the bracketing Newton solve of
/// [`region3::saturated_densities`]: the general path, for where [`settled`] declines.
fn solved(t: f64, p: f64, dpdt: f64) -> Result<Saturation, Error> {
    match region3::saturated_densities(t, p) {
        Ok((liquid, vapour, iterations)) => Ok(Saturation {
            t,
            p,
            dpdt,
            liquid,
            vapour,
            iterations,
        }),
        Err(DensityError::Stalled {
            iterations,
            residual,
        }) => Err(Error::NoConvergence {
            pair: Pair::TX,
            first: t,
            second: 0.0,
            iterations,
            residual,
        }),
        Err(DensityError::NoRoot) => Err(Error::NoConvergence {
            pair: Pair::TX,
            first: t,
            second: 0.0,
            iterations: 0,
            residual: f64::INFINITY,
        }),
    }
}

/// The saturated phases at `t` above 623.15 K (and below the critical bridge) by Newton on
/// R7-97 Eq. 28 from `starts` (liquid, vapour; kg/m³), or `None` where that does not
/// settle to round-off.
///
/// On one isotherm Eq. 28's pressure is a polynomial in δ, p = ρc R T δ (n₁ + Σ a_I δ^I)
/// ([`Isotherm`]): built once for both phases, it costs a few multiplications a step where
/// the full equation costs its 39 terms with every derivative. Cold, Newton on it starts
/// from the auxiliary saturated densities ([`region3::saturated_density_guess`];
/// SR5-05's v(p_s, T) would be closer, 1e-5 below 643 K, but one evaluation of it costs
/// 130–280 ns here, more than this whole solve); warm, from a nearby mixture's
/// [`Phases`].
/// Each phase's full state is then evaluated once, at the density Newton settles on, and
/// accepted only if it passes the pressure within the equation's own round-off there:
/// |p₃(ρ, T) − p_s| ≤ ε ρRT (|n₁| + Σ|nᵢ Iᵢ δ^Iᵢ τ^Jᵢ|), ε times the size of the terms
/// δφ_δ is summed from. That is the bound the residuals of
/// [`region3::saturated_densities`] meet (their largest, over 20 001 temperatures from
/// 623.15 K to the bridge, is 0.83 of it): both stop at the round-off of the same
/// equation, so they agree within it. Where a step finds the isotherm not rising, where
/// Newton has not settled in the steps [`Isotherm::newton`] allows, or where the check
/// fails, the bracketing solve decides instead.
fn settled(t: f64, p: f64, dpdt: f64, starts: (f64, f64)) -> Option<Saturation> {
    let isotherm = Isotherm::new(t);
    let (liquid_start, vapour_start) = starts;
    let (deltas, iterations) = isotherm.newton(p, [liquid_start / RHOC, vapour_start / RHOC])?;
    let (liquid, vapour) = isotherm.check_both(p, deltas)?;
    (liquid.v < vapour.v).then_some(Saturation {
        t,
        p,
        dpdt,
        liquid,
        vapour,
        iterations,
    })
}

/// d/dT along the saturation line of a phase's (v, u): ∂/∂T + ∂/∂p · dp_s/dT.
fn along_line(pt: &Point, dpdt: f64) -> (f64, f64) {
    (
        pt.dv_dt() + pt.dv_dp() * dpdt,
        pt.du_dt() + pt.du_dp() * dpdt,
    )
}

impl Saturation {
    /// The vapour fraction of the mixture of specific volume `v` (may lie outside [0, 1]).
    #[inline]
    pub(crate) fn quality_at_volume(&self, v: f64) -> f64 {
        let dv = self.vapour.v - self.liquid.v;
        if dv > 0.0 {
            (v - self.liquid.v) / dv
        } else {
            0.5
        }
    }

    /// The mixture's specific internal energy at vapour fraction `x`, J/kg.
    #[inline]
    pub(crate) fn u(&self, x: f64) -> f64 {
        self.liquid.u + x * (self.vapour.u - self.liquid.u)
    }

    /// The mixture's isochoric heat capacity at vapour fraction `x`: (∂u/∂T)_v of the
    /// two-phase system, with the phases moving along the saturation line, J/(kg·K).
    pub(crate) fn cv(&self, x: f64) -> f64 {
        let (dv_l, du_l) = along_line(&self.liquid, self.dpdt);
        let (dv_v, du_v) = along_line(&self.vapour, self.dpdt);
        let dv = self.vapour.v - self.liquid.v;
        if dv <= 0.0 {
            return self.liquid.cv;
        }
        // x = (v − v′)/(v″ − v′) at fixed v changes as the saturated volumes move.
        let dx_dt = -((1.0 - x) * dv_l + x * dv_v) / dv;
        (1.0 - x) * du_l + x * du_v + (self.vapour.u - self.liquid.u) * dx_dt
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Above 623.15 K the saturated densities are roots of p₃(ρ, T) = p_s(T) on the two
    /// stable branches, to the region-3 equation's round-off (Σ|terms|/|sum| of δφ_δ
    /// reaches 10⁴ there).
    #[test]
    fn saturated_densities_are_roots_of_the_region3_equation() {
        let mut t = T_13 + 1e-9;
        while t < TC - CRITICAL_BAND_K {
            let sat = at_temperature(t).unwrap();
            for phase in [&sat.liquid, &sat.vapour] {
                assert!(
                    (phase.p - sat.p).abs() <= 1e-11 * sat.p,
                    "T = {t}: p = {}",
                    phase.p
                );
                assert!(phase.kappa_t > 0.0, "T = {t}: unstable phase");
            }
            assert!(sat.liquid.v < sat.vapour.v, "T = {t}");
            t += 0.37;
        }
    }

    /// Where Newton from the auxiliary densities settles, it agrees with the bracketing
    /// solve within the round-off both stop at: their densities differ by at most two
    /// round-off bounds of Eq. 28's pressure (one each) over the isotherm's slope, also in
    /// the last millikelvin below the bridge. And it settles almost everywhere.
    #[test]
    fn newton_agrees_with_the_bracketing_solve_to_round_off() {
        let top = TC - CRITICAL_BAND_K;
        let mut ts: Vec<f64> = (0..=2000)
            .map(|k| T_13 + 1e-9 + (top - T_13 - 1e-9) * k as f64 / 2000.0)
            .collect();
        ts.extend((0..200).map(|k| TC - 1e-3 + (top - TC + 1e-3) * k as f64 / 200.0));
        let mut declined = 0;
        for &t in &ts {
            let (p, dpdt) = region4::p_sat_and_slope(t);
            let bracketed = solved(t, p, dpdt).unwrap();
            let Some(newton) = settled(t, p, dpdt, region3::saturated_density_guess(t)) else {
                declined += 1;
                continue;
            };
            let isotherm = Isotherm::new(t);
            for (a, b) in [
                (&newton.liquid, &bracketed.liquid),
                (&newton.vapour, &bracketed.vapour),
            ] {
                // (∂p/∂ρ)_T = v/κ_T.
                let dp = (1.0 / a.v - 1.0 / b.v).abs() * a.v / a.kappa_t;
                let bound = isotherm.round_off(1.0 / (a.v * RHOC));
                assert!(
                    dp <= 2.0 * bound,
                    "T = {t}: Δρ·∂p/∂ρ = {dp} Pa, bound {bound} Pa"
                );
            }
        }
        assert!(
            declined * 200 <= ts.len(),
            "{declined} of {} declined",
            ts.len()
        );
    }

    /// Started from the phases kept at a nearby T (a step of 1e-6 K to 0.1 K either way),
    /// the density solve takes fewer steps and settles on the cold solve's densities within
    /// the round-off both stop at, as `newton_agrees_with_the_bracketing_solve_to_round_off`
    /// bounds it; beyond 0.1 K, and from a state that keeps no phases, it is the cold solve
    /// bit for bit.
    #[test]
    fn a_start_from_nearby_phases_settles_on_the_cold_densities() {
        let (mut same, mut n, mut worst) = (0, 0, 0.0f64);
        let mut t0 = T_13 + 0.01;
        while t0 <= TC - 1.0 {
            let phases = at_temperature(t0).unwrap().phases().unwrap();
            for dt in [-0.09, -1e-3, -1e-6, 1e-6, 1e-3, 0.09] {
                let t = t0 + dt;
                if !(T_13 < t && t <= TC - 1.0) {
                    continue;
                }
                let cold = at_temperature(t).unwrap();
                let warm = at_temperature_near(t, Some(&phases)).unwrap();
                assert!(
                    warm.iterations < cold.iterations,
                    "T = {t}: {} steps from the kept phases, {} cold",
                    warm.iterations,
                    cold.iterations
                );
                let isotherm = Isotherm::new(t);
                for (a, b) in [(&warm.liquid, &cold.liquid), (&warm.vapour, &cold.vapour)] {
                    let dp = (1.0 / a.v - 1.0 / b.v).abs() * a.v / a.kappa_t;
                    let bound = isotherm.round_off(1.0 / (a.v * RHOC));
                    assert!(
                        dp <= 2.0 * bound,
                        "T = {t}: Δρ·∂p/∂ρ = {dp} Pa, bound {bound} Pa"
                    );
                    same += (a.v == b.v) as u32;
                    n += 1;
                    worst = worst.max((a.v / b.v - 1.0).abs());
                }
                assert_eq!(warm.p, cold.p);
            }
            for t in [t0 - 0.11, t0 + 0.11] {
                let cold = at_temperature(t).unwrap();
                let far = at_temperature_near(t, Some(&phases)).unwrap();
                assert_eq!(far.liquid.v.to_bits(), cold.liquid.v.to_bits(), "T = {t}");
                assert_eq!(far.vapour.v.to_bits(), cold.vapour.v.to_bits(), "T = {t}");
            }
            t0 += 0.0737;
        }
        println!(
            "{same} of {n} saturated volumes bit for bit the cold solve's, \
             the others within {worst:e} of it"
        );
        let cold = at_pressure(20e6).unwrap();
        let none = at_pressure_near(20e6, None).unwrap();
        assert_eq!(none.liquid.v.to_bits(), cold.liquid.v.to_bits());
        assert_eq!(none.vapour.v.to_bits(), cold.vapour.v.to_bits());
        assert_eq!(none.t.to_bits(), cold.t.to_bits());
    }

    /// The phases below 623.15 K, their two equations' sums taken side by side, are
    /// `region1::point` and `region2::point` bit for bit.
    #[test]
    fn phases_side_by_side_are_each_equation_bit_for_bit() {
        let mut t = crate::constants::T_MIN;
        while t <= T_13 {
            let p = region4::p_sat(t);
            let (liquid, vapour) = phases_below_62315(p, t);
            assert_eq!(liquid, region1::point(p, t), "T = {t}");
            assert_eq!(vapour, region2::point(p, t), "T = {t}");
            t += 0.0731;
        }
    }

    /// Phases are kept only where a density is solved for, and 1 K short of T_c.
    #[test]
    fn phases_are_kept_above_62315_k_only() {
        assert!(at_temperature(T_13).unwrap().phases().is_none());
        assert!(at_temperature(T_13 + 1e-9).unwrap().phases().is_some());
        assert!(at_temperature(TC - 1.0).unwrap().phases().is_some());
        assert!(at_temperature(TC - 0.999).unwrap().phases().is_none());
    }

    /// At 623.15 K the region-3 phases meet the region-1 liquid and the region-2 vapour
    /// within R7-97's consistency at the region boundaries (Section 10: Δv/v well under
    /// 0.1 %).
    #[test]
    fn the_saturation_line_is_continuous_at_62315_k() {
        let below = at_temperature(T_13).unwrap();
        let above = at_temperature(T_13 + 1e-9).unwrap();
        for (b, a) in [
            (&below.liquid, &above.liquid),
            (&below.vapour, &above.vapour),
        ] {
            assert!((a.v - b.v).abs() < 1e-3 * b.v, "v {} vs {}", a.v, b.v);
            assert!((a.h - b.h).abs() < 1e-3 * b.h, "h {} vs {}", a.h, b.h);
        }
    }

    /// The bridge near T_c is continuous at both ends: with the solved densities at the
    /// band's edge, and at ρc at the critical point.
    #[test]
    fn the_critical_bridge_is_continuous() {
        let edge = TC - CRITICAL_BAND_K;
        let solved = at_temperature(edge).unwrap();
        let bridged = at_temperature(edge + 1e-12).unwrap();
        for (s, b) in [
            (&solved.liquid, &bridged.liquid),
            (&solved.vapour, &bridged.vapour),
        ] {
            assert!((s.v - b.v).abs() < 1e-6 * s.v, "v {} vs {}", s.v, b.v);
        }
        let critical = at_temperature(TC).unwrap();
        assert_eq!(critical.liquid.v, 1.0 / RHOC);
        assert_eq!(critical.vapour.v, 1.0 / RHOC);
    }

    /// The mixture's c_v against a central difference of u(T) at fixed v, the phases
    /// evaluated afresh at T ± dT: an independent check of the saturation-line derivatives.
    #[test]
    fn mixture_cv_is_the_derivative_of_u_at_fixed_volume() {
        for (t, x) in [
            (293.15, 1e-6),
            (373.15, 0.3),
            (573.5, 0.64),
            (640.0, 0.5),
            (646.0, 0.1),
        ] {
            let sat = at_temperature(t).unwrap();
            let v = sat.liquid.v + x * (sat.vapour.v - sat.liquid.v);
            let u_at = |t: f64| {
                let s = at_temperature(t).unwrap();
                s.u(s.quality_at_volume(v))
            };
            let dt = 1e-6 * t;
            let numeric = (u_at(t + dt) - u_at(t - dt)) / (2.0 * dt);
            let analytic = sat.cv(x);
            assert!(
                (numeric - analytic).abs() <= 1e-5 * analytic.abs(),
                "T = {t}, x = {x}: {analytic} analytic, {numeric} numeric"
            );
        }
    }
}
