//! The direct pairs: (p,T) with IF97's region selection, the saturation pairs (p,x) and
//! (T,x), and the metastable-vapour equation.

use crate::boundaries::b23_p;
use crate::constants::{P_MAX, P_MIN, PC, RHOC, T_13, T_25, T_B23_MAX, T_MAX, T_MIN, TC, p_max};
use crate::error::{Error, Pair, Quantity, finite, in_range};
use crate::point::Point;
use crate::region3::{self, DensityError};
use crate::saturation::{CRITICAL_BAND_K, Phases};
use crate::state::{Region, State};
use crate::{backward, region1, region2, region4, region5, saturation};

/// The single-phase state at (p, T) for p, T inside IF97's range: the region by R7-97
/// Figure 1 (on the saturation line below 623.15 K, the liquid), and in region 3 the
/// density where the basic equation gives `p`.
pub(crate) fn single_phase(p: f64, t: f64) -> Result<(Region, Point, u32), Error> {
    single_phase_on(p, t, None)
}

/// Which side of the saturation line a state is on, when the caller knows it better than
/// R7-97 Eq. 30 can tell at the last ulp.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Side {
    /// The liquid (p ≥ p_s(T)).
    Liquid,
    /// The vapour (p ≤ p_s(T)).
    Vapour,
}

/// [`single_phase`] with the side of the saturation line given (`None`: from p_s(T)).
///
/// A solve along an isobar knows on which side of T_s(p) it looks; right at T_s, Eq. 30
/// and Eq. 31 are inverses only to round-off, and the side they imply can flip.
pub(crate) fn single_phase_on(
    p: f64,
    t: f64,
    side: Option<Side>,
) -> Result<(Region, Point, u32), Error> {
    let liquid = |t: f64| match side {
        Some(side) => side == Side::Liquid,
        None => p >= region4::p_sat(t),
    };
    if t <= T_13 {
        return Ok(if liquid(t) {
            (Region::One, region1::point(p, t), 0)
        } else {
            (Region::Two, region2::point(p, t), 0)
        });
    }
    if t <= T_B23_MAX && p > b23_p(t) {
        let (pt, iterations) = region3_at(p, t, t >= TC || liquid(t))?;
        return Ok((Region::Three, pt, iterations));
    }
    Ok(if t <= T_25 {
        (Region::Two, region2::point(p, t), 0)
    } else {
        (Region::Five, region5::point(p, t), 0)
    })
}

/// The highest density a region-3 solve looks at: above the 770 kg/m³ of (623.15 K,
/// 100 MPa), the densest state of region 3.
const RHO3_MAX: f64 = 800.0;

/// The region-3 state at (p, T), p above B23: the density where R7-97 Eq. 28 gives `p`,
/// solved to round-off on a bracket where the isotherm rises. Below T_c the bracket is the
/// stable branch of the phase `p` selects, ending at the saturated density the same
/// equation gives (so a state on the line is that saturated phase exactly); its other end
/// is 0.9 times the region-2 density on B23 (vapour and supercritical) or 800 kg/m³.
pub(crate) fn region3_at(p: f64, t: f64, liquid: bool) -> Result<(Point, u32), Error> {
    if let Some(found) = region3_from_backward(p, t, liquid) {
        return Ok(found);
    }
    region3_bracketed(p, t, liquid)
}

/// The region-3 density from SR5-05's backward v(p,T), refined on R7-97 Eq. 28: SR5-05 is
/// within 1e-5 of Eq. 28 outside its near-critical subregions. Newton settles on the
/// isotherm's polynomial in δ ([`region3::Isotherm`], a few multiplications a step), and
/// the full equation is evaluated there, accepted if it passes `p` within 2e-13 of it;
/// where it does not (the polynomial and the full sum round differently, most near
/// 623.15 K, where the terms cancel most), Newton goes on with the full equation. `None` near the critical point (where the bracketed solve decides), if
/// an iterate leaves ±0.2 % of the start or the isotherm is not rising there, if Newton
/// has not settled, or if below T_c the density lies on the other side of ρ_c than the
/// phase the caller asks for (SR5-05 draws its own saturation line, which Eq. 30 may
/// contradict by round-off). The iterations are the polynomial's Newton steps and the
/// full equation's evaluations.
fn region3_from_backward(p: f64, t: f64, liquid: bool) -> Option<(Point, u32)> {
    if (t - TC).abs() < 1.0 && (p - PC).abs() < 1e6 {
        return None;
    }
    let rho0 = 1.0 / backward::sr5_05::v_pt_region3(p, t);
    if !(rho0.is_finite() && rho0 > 0.0) || (t < TC && liquid != (rho0 > RHOC)) {
        return None;
    }
    let (lo, hi) = (rho0 * (1.0 - 2e-3), rho0 * (1.0 + 2e-3));
    let ([delta], steps) = region3::Isotherm::new(t).newton(p, [rho0 / RHOC])?;
    let mut rho = delta * RHOC;
    if !(lo <= rho && rho <= hi) {
        return None;
    }
    for iterations in 1..=4 {
        let pt = region3::point(rho, t);
        // (∂p/∂ρ)_T = 1/(ρ·κ_T).
        let slope = 1.0 / (rho * pt.kappa_t);
        if !(slope > 0.0 && slope.is_finite()) {
            return None;
        }
        let step = (pt.p - p) / slope;
        // Eq. 28's p carries round-off of 1e-14 to 2e-13 of itself (its terms cancel):
        // a residual within that, or a step within 1e-15 of ρ, is the root to round-off.
        if (pt.p - p).abs() <= 2e-13 * p || step.abs() <= 1e-15 * rho {
            // The state reports the pressure asked for; the equation's own p differs
            // from it by round-off.
            return Some((Point { p, ..pt }, steps + iterations));
        }
        rho -= step;
        if !(lo <= rho && rho <= hi) {
            return None;
        }
    }
    None
}

/// [`region3_at`] by a bracketed solve on the stable branch (the general path).
fn region3_bracketed(p: f64, t: f64, liquid: bool) -> Result<(Point, u32), Error> {
    let rho_b23 = 1.0 / region2::point(b23_p(t), t).v;
    let mut saturated = None;
    let (lo, hi, wide, sat_iterations) = if t < TC {
        let sat = saturation::at_temperature(t)?;
        saturated = Some((if liquid { sat.liquid } else { sat.vapour }, sat.iterations));
        // A side given by the caller that p_s(T) contradicts only by round-off: the state
        // is that saturated phase.
        if liquid && p <= sat.p {
            return Ok((Point { p, ..sat.liquid }, sat.iterations));
        }
        if !liquid && p >= sat.p {
            return Ok((Point { p, ..sat.vapour }, sat.iterations));
        }
        let (rho_l, rho_v) = (1.0 / sat.liquid.v, 1.0 / sat.vapour.v);
        if !liquid {
            (0.9 * rho_b23, rho_v, (0.9 * rho_b23, RHOC), sat.iterations)
        } else {
            (rho_l, RHO3_MAX, (RHOC, RHO3_MAX), sat.iterations)
        }
    } else {
        (0.9 * rho_b23, RHO3_MAX, (0.9 * rho_b23, RHO3_MAX), 0)
    };
    let no_convergence = |iterations, residual| Error::NoConvergence {
        pair: Pair::PT,
        first: p,
        second: t,
        iterations,
        residual,
    };
    // Outside the critical band a miss is round-off at the saturated density (a root of
    // Eq. 28 at p_s(T) to 1e-11 of p), and is retried on the whole branch. Inside it the
    // saturated densities are bridged to ρc and are not roots: the branch beyond them
    // holds Eq. 28's van der Waals loop, within 0.04 Pa of p_s(T), with its unstable and
    // metastable roots, so a miss there is the saturated phase (below).
    let in_band = t > TC - CRITICAL_BAND_K;
    let attempt = region3::density_on(p, t, lo, hi, 0.5 * (lo + hi)).or_else(|miss| {
        if in_band {
            Err(miss)
        } else {
            region3::density_on(p, t, wide.0, wide.1, 0.5 * (wide.0 + wide.1))
        }
    });
    match attempt {
        // The state reports the pressure asked for; the equation's own p differs from it
        // by round-off.
        Ok((_, pt, iterations)) => Ok((Point { p, ..pt }, iterations + sat_iterations)),
        Err(DensityError::Stalled {
            iterations,
            residual,
        }) => Err(no_convergence(iterations, residual)),
        // Within 1e-3 K of T_c Eq. 28's branch can start beyond p although Eq. 30 puts p on
        // its side of the line (inside the critical band Eq. 28's isotherm at the bridged
        // saturated density is up to a few mPa from p_s(T), and at T_c its loop lies
        // 0.37 mPa below p_s): the state is that saturated phase, as for a side
        // contradicted by round-off above. So the density of each side stays monotone in
        // p, clipped at the saturated density.
        Err(DensityError::NoRoot) => match saturated {
            Some((phase, iterations)) if TC - t < 1e-3 => Ok((Point { p, ..phase }, iterations)),
            _ => Err(no_convergence(0, f64::INFINITY)),
        },
    }
}

/// Checks 0 < p ≤ p_max(T).
pub(crate) fn check_pressure(p: f64, t: f64) -> Result<f64, Error> {
    let p = finite(Quantity::Pressure, p)?;
    let max = p_max(t);
    if P_MIN <= p && p <= max {
        Ok(p)
    } else {
        Err(Error::OutOfRange {
            quantity: Quantity::Pressure,
            value: p,
            min: P_MIN,
            max,
        })
    }
}

impl State {
    /// The state at pressure `p` (Pa) and temperature `t` (K), in the region R7-97
    /// assigns (on the saturation line below 623.15 K, the liquid of region 1).
    ///
    /// Range: 273.15 K ≤ T ≤ 2273.15 K, 1 µPa ≤ p ≤ 100 MPa (50 MPa above 1073.15 K). In
    /// region 3 the density is solved from the basic equation to round-off.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] naming the input outside the range;
    /// [`Error::NoConvergence`] if a region-3 density solve fails (not seen in testing).
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let steam = iapws97::State::from_pt(3e6, 700.0)?;
    /// assert_eq!(steam.region(), iapws97::Region::Two);
    /// assert!((steam.h() - 3.2925e6).abs() < 1e3);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_pt(p: f64, t: f64) -> Result<State, Error> {
        let t = in_range(Quantity::Temperature, t, T_MIN, T_MAX)?;
        let p = check_pressure(p, t)?;
        let (region, pt, iterations) = single_phase(p, t)?;
        Ok(State::single(region, &pt, iterations))
    }

    /// The liquid–vapour mixture at saturation temperature `t` (K) with vapour fraction
    /// `x` (R7-97 Eq. 30 for p; above 623.15 K, region 3 at the saturated densities).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless 273.15 K ≤ T ≤ T_c and 0 ≤ x ≤ 1.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let boiling = iapws97::State::from_tx(373.15, 0.0)?;
    /// assert!((boiling.p() - 101_418.0).abs() < 1.0);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_tx(t: f64, x: f64) -> Result<State, Error> {
        State::tx_near(t, x, None)
    }

    /// [`State::from_tx`], the saturated densities solved from `near` where it lies close
    /// (`saturation::at_temperature_near`).
    pub(crate) fn tx_near(t: f64, x: f64, near: Option<&Phases>) -> Result<State, Error> {
        let t = in_range(Quantity::Temperature, t, T_MIN, TC)?;
        let x = in_range(Quantity::Quality, x, 0.0, 1.0)?;
        let sat = saturation::at_temperature_near(t, near)?;
        Ok(State::mixture(&sat, x, 0))
    }

    /// The liquid–vapour mixture at saturation pressure `p` (Pa) with vapour fraction `x`
    /// (R7-97 Eq. 31 for T).
    ///
    /// The pressure range ends at p_s(T_c) of Eq. 30, 22 064 000.000 32 Pa, the pressure
    /// [`State::from_tx`] gives at T_c: 0.32 mPa above the p_c of Eq. 3, which Eq. 30 reaches
    /// 1.2e-9 K below T_c. So every mixture (T,x) makes is found again from its (p,x).
    ///
    /// # Errors
    /// [`Error::OutOfRange`] unless p_s(273.15 K) ≤ p ≤ p_s(T_c) and 0 ≤ x ≤ 1.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let wet = iapws97::State::from_px(1e6, 0.5)?;
    /// assert!((wet.t() - 453.03).abs() < 0.01);
    /// # Ok(())
    /// # }
    /// ```
    pub fn from_px(p: f64, x: f64) -> Result<State, Error> {
        State::px_near(p, x, None)
    }

    /// [`State::from_px`], the saturated densities solved from `near` where it lies close
    /// (`saturation::at_pressure_near`).
    pub(crate) fn px_near(p: f64, x: f64, near: Option<&Phases>) -> Result<State, Error> {
        let p = in_range(
            Quantity::Pressure,
            p,
            region4::p_sat(T_MIN),
            region4::p_sat(TC),
        )?;
        let x = in_range(Quantity::Quality, x, 0.0, 1.0)?;
        let sat = saturation::at_pressure_near(p, near)?;
        Ok(State::mixture(&sat, x, 0))
    }

    /// The metastable (supercooled) vapour at `p` (Pa) and `t` (K) from R7-97 Eq. 18, as
    /// its own call: the region-2 equation's stable range ends at the saturation line,
    /// this one continues beyond it.
    ///
    /// Range: 0 < p ≤ 10 MPa, 273.15 K ≤ T ≤ T_s(p). R7-97 validates Eq. 18 only from the
    /// saturated-vapour line to the 5 % equilibrium-moisture line; keeping within that
    /// line is the caller's part. The returned state's region is [`Region::Two`].
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] naming the input outside the range.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let vapour = iapws97::State::metastable_vapour(1e6, 450.0)?;
    /// assert!((vapour.v() - 0.192516540).abs() < 1e-8); // R7-97 Table 18
    /// # Ok(())
    /// # }
    /// ```
    pub fn metastable_vapour(p: f64, t: f64) -> Result<State, Error> {
        let p = finite(Quantity::Pressure, p)?;
        if !(0.0 < p && p <= 10e6) {
            return Err(Error::OutOfRange {
                quantity: Quantity::Pressure,
                value: p,
                min: 0.0,
                max: 10e6,
            });
        }
        let t_s = if p >= region4::p_sat(T_MIN) {
            region4::t_sat(p)
        } else {
            T_MIN
        };
        let t = in_range(Quantity::Temperature, t, T_MIN, t_s)?;
        Ok(State::single(
            Region::Two,
            &region2::metastable_point(p, t),
            0,
        ))
    }
}

/// The basic equations one at a time, without IF97's region selection: for checking a
/// single equation against its verification table, or for states on a boundary where the
/// caller wants one side.
///
/// Each takes its equation's independent variables in SI units and returns the state
/// labelled with the equation's region. Extrapolation beyond the region's range is the
/// caller's choice, within a box wide enough for any boundary work and narrow enough that
/// no property overflows: 1 µPa ≤ p ≤ 1 GPa, 100 K ≤ T ≤ 5000 K, 1e-6 ≤ ρ ≤ 2000 kg/m³.
pub mod basic {
    use super::*;

    fn positive(quantity: Quantity, value: f64) -> Result<f64, Error> {
        let (min, max) = match quantity {
            Quantity::Pressure => (P_MIN, 1e9),
            Quantity::Temperature => (100.0, 5000.0),
            _ => (1e-6, 2000.0),
        };
        let value = finite(quantity, value)?;
        if min <= value && value <= max && value > 0.0 {
            Ok(value)
        } else {
            Err(Error::OutOfRange {
                quantity,
                value,
                min,
                max,
            })
        }
    }

    /// Region 1, R7-97 Eq. 7, at pressure `p` (Pa) and temperature `t` (K).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] if p or T is not finite and positive.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let liquid = iapws97::basic::region1(3e6, 300.0)?;
    /// assert!((liquid.v() - 0.100215168e-2).abs() < 1e-11); // R7-97 Table 5
    /// # Ok(())
    /// # }
    /// ```
    pub fn region1(p: f64, t: f64) -> Result<State, Error> {
        let (p, t) = (
            positive(Quantity::Pressure, p)?,
            positive(Quantity::Temperature, t)?,
        );
        Ok(State::single(Region::One, &region1::point(p, t), 0))
    }

    /// Region 2, R7-97 Eq. 15, at pressure `p` (Pa) and temperature `t` (K).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] if p or T is not finite and positive.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let steam = iapws97::basic::region2(3500.0, 300.0)?;
    /// assert!((steam.v() - 0.394913866e2).abs() < 1e-7); // R7-97 Table 15
    /// # Ok(())
    /// # }
    /// ```
    pub fn region2(p: f64, t: f64) -> Result<State, Error> {
        let (p, t) = (
            positive(Quantity::Pressure, p)?,
            positive(Quantity::Temperature, t)?,
        );
        Ok(State::single(Region::Two, &region2::point(p, t), 0))
    }

    /// Region 3, R7-97 Eq. 28, at density `rho` (kg/m³) and temperature `t` (K).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] if ρ or T is not finite and positive.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let dense = iapws97::basic::region3(500.0, 650.0)?;
    /// assert!((dense.p() - 0.255837018e8).abs() < 1.0); // R7-97 Table 33
    /// # Ok(())
    /// # }
    /// ```
    pub fn region3(rho: f64, t: f64) -> Result<State, Error> {
        let rho = positive(Quantity::Density, rho)?;
        let t = positive(Quantity::Temperature, t)?;
        Ok(State::single(Region::Three, &region3::point(rho, t), 0))
    }

    /// Region 5, R7-97 Eq. 32, at pressure `p` (Pa) and temperature `t` (K).
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::OutOfRange`] if p or T is not finite and positive.
    ///
    /// # Examples
    /// ```
    /// # fn main() -> Result<(), iapws97::Error> {
    /// let hot = iapws97::basic::region5(0.5e6, 1500.0)?;
    /// assert!((hot.v() - 0.138455090e1).abs() < 1e-8); // R7-97 Table 42
    /// # Ok(())
    /// # }
    /// ```
    pub fn region5(p: f64, t: f64) -> Result<State, Error> {
        let (p, t) = (
            positive(Quantity::Pressure, p)?,
            positive(Quantity::Temperature, t)?,
        );
        Ok(State::single(Region::Five, &region5::point(p, t), 0))
    }
}

/// The saturation pressure at `t` (K), in Pa (R7-97 Eq. 30).
///
/// # Errors
/// [`Error::OutOfRange`] unless 273.15 K ≤ T ≤ T_c.
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let p = iapws97::saturation_pressure(300.0)?;
/// assert!((p - 0.353658941e4).abs() < 1e-5); // R7-97 Table 35
/// # Ok(())
/// # }
/// ```
pub fn saturation_pressure(t: f64) -> Result<f64, Error> {
    let t = in_range(Quantity::Temperature, t, T_MIN, TC)?;
    Ok(region4::p_sat(t))
}

/// The saturation temperature at `p` (Pa), in K (R7-97 Eq. 31).
///
/// # Errors
/// [`Error::OutOfRange`] unless p_s(273.15 K) ≤ p ≤ p_s(T_c), the Eq. 30 pressure at T_c
/// (0.32 mPa above p_c), so that T_s(p_s(T)) is defined for every T of
/// [`saturation_pressure`]'s range.
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let t = iapws97::saturation_temperature(0.1e6)?;
/// assert!((t - 0.372755919e3).abs() < 1e-6); // R7-97 Table 36
/// # Ok(())
/// # }
/// ```
pub fn saturation_temperature(p: f64) -> Result<f64, Error> {
    let p = in_range(
        Quantity::Pressure,
        p,
        region4::p_sat(T_MIN),
        region4::p_sat(TC),
    )?;
    Ok(region4::t_sat(p))
}

/// The B23 boundary pressure at `t` (K), in Pa (R7-97 Eq. 5).
///
/// # Errors
/// [`Error::OutOfRange`] unless 623.15 K ≤ T ≤ 863.15 K.
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let p = iapws97::b23_pressure(623.15)?;
/// assert!((p - 0.165291643e8).abs() < 1.0); // R7-97 Section 4
/// # Ok(())
/// # }
/// ```
pub fn b23_pressure(t: f64) -> Result<f64, Error> {
    let t = in_range(Quantity::Temperature, t, T_13, T_B23_MAX)?;
    Ok(b23_p(t))
}

/// The B23 boundary temperature at `p` (Pa), in K (R7-97 Eq. 6).
///
/// # Errors
/// [`Error::OutOfRange`] unless p_B23(623.15 K) ≤ p ≤ 100 MPa.
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let t = iapws97::b23_temperature(0.165291643e8)?;
/// assert!((t - 623.15).abs() < 1e-6); // R7-97 Section 4
/// # Ok(())
/// # }
/// ```
pub fn b23_temperature(p: f64) -> Result<f64, Error> {
    let p = in_range(Quantity::Pressure, p, b23_p(T_13), P_MAX)?;
    Ok(crate::boundaries::b23_t(p))
}

/// The B2bc boundary pressure at enthalpy `h` (J/kg), in Pa (R7-97 Eq. 20), the line
/// between subregions 2b and 2c of the backward equations.
///
/// # Errors
/// [`Error::NonFinite`] for a non-finite h.
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let p = iapws97::b2bc_pressure(0.3516004323e7)?;
/// assert!((p - 100e6).abs() < 10.0); // R7-97 Section 6.1
/// # Ok(())
/// # }
/// ```
pub fn b2bc_pressure(h: f64) -> Result<f64, Error> {
    Ok(crate::boundaries::b2bc_p(finite(Quantity::Enthalpy, h)?))
}

/// The B2bc boundary enthalpy at pressure `p` (Pa), in J/kg (R7-97 Eq. 21).
///
/// # Errors
/// [`Error::OutOfRange`] unless 4 MPa ≤ p ≤ 100 MPa (where subregions 2b and 2c meet).
///
/// # Examples
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// let h = iapws97::b2bc_enthalpy(100e6)?;
/// assert!((h - 0.3516004323e7).abs() < 1e-2); // R7-97 Section 6.1
/// # Ok(())
/// # }
/// ```
pub fn b2bc_enthalpy(p: f64) -> Result<f64, Error> {
    let p = in_range(Quantity::Pressure, p, 4e6, P_MAX)?;
    Ok(crate::boundaries::b2bc_h(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where SR5-05's density is 1e-6 to 5e-6 off Eq. 28's (subregions 3c, 3e, 3h, 3r, 3t
    /// and near 3a), Newton on the isotherm's polynomial settles where the full equation
    /// passes p within 2e-13 of it: the state costs that one evaluation, and the
    /// polynomial's two or three steps.
    #[test]
    fn one_evaluation_of_eq_28_from_sr5_05() {
        for (p, t) in [
            (50e6, 700.0),
            (25.583_701_8e6, 650.0),
            (30e6, 650.0),
            (100e6, 700.0),
            (20e6, 640.0),
        ] {
            let start = backward::sr5_05::v_pt_region3(p, t);
            let liquid = start * RHOC < 1.0;
            let (pt, iterations) = region3_from_backward(p, t, liquid).expect("found");
            assert!(
                (start - pt.v).abs() > 1e-6 * pt.v,
                "{p} Pa, {t} K: a start too close"
            );
            let isotherm = region3::Isotherm::new(t);
            let ([delta], steps) = isotherm.newton(p, [1.0 / start / RHOC]).unwrap();
            assert!(steps <= 3, "{p} Pa, {t} K: {steps} steps");
            assert_eq!(iterations, steps + 1, "{p} Pa, {t} K");
            assert_eq!(pt.v, 1.0 / (delta * RHOC), "{p} Pa, {t} K");
            let residual = region3::point(1.0 / pt.v, t).p - p;
            assert!(residual.abs() <= 2e-13 * p, "{p} Pa, {t} K: {residual} Pa");
        }
    }
}
