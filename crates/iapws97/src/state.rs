//! The public [`State`]: a thermodynamic state of water with all its properties, and the
//! [`Region`] of IF97 it lies in.

use std::fmt;

use crate::point::Point;
use crate::saturation::{Line, Phases, Saturation};

/// A region of IAPWS-IF97 (R7-97 Figure 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Region {
    /// Region 1: compressed liquid, 273.15 K ≤ T ≤ 623.15 K, p_s(T) ≤ p ≤ 100 MPa.
    One,
    /// Region 2: vapour (and the metastable vapour of R7-97 Eq. 18).
    Two,
    /// Region 3: the near-critical region bounded by 623.15 K, B23 and 100 MPa.
    Three,
    /// Region 4: the saturation line, liquid–vapour mixtures.
    Four,
    /// Region 5: high-temperature steam, 1073.15 K < T ≤ 2273.15 K, p ≤ 50 MPa.
    Five,
}

impl Region {
    /// The region's number, 1 to 5.
    pub fn number(self) -> u8 {
        match self {
            Region::One => 1,
            Region::Two => 2,
            Region::Three => 3,
            Region::Four => 4,
            Region::Five => 5,
        }
    }
}

impl fmt::Display for Region {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.number())
    }
}

/// A state of water or steam with its properties, all in SI units.
///
/// Single-phase states (regions 1, 2, 3, 5) have every property; two-phase states
/// (region 4) have a vapour fraction and a mixture c_v, while c_p, w, α_v and κ_T are
/// undefined there and are `None`.
///
/// # Examples
///
/// ```
/// # fn main() -> Result<(), iapws97::Error> {
/// use iapws97::{Region, State};
///
/// let water = State::from_pt(0.1e6, 293.15)?;
/// assert_eq!(water.region(), Region::One);
/// assert!((water.rho() - 998.2).abs() < 0.1);
/// # Ok(())
/// # }
/// ```
//
// `Debug` and `PartialEq` are written out below (as derived, without `phases` and `line`),
// and serde skips both: starts for a later solve, not properties, they leave the state's
// equality, its printed form and its serialized form as they were.
#[derive(Clone, Copy)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct State {
    region: Region,
    p: f64,
    t: f64,
    v: f64,
    u: f64,
    h: f64,
    s: f64,
    cv: f64,
    dpdt_v: f64,
    x: Option<f64>,
    cp: Option<f64>,
    w: Option<f64>,
    alpha_v: Option<f64>,
    kappa_t: Option<f64>,
    iterations: u32,
    /// A mixture's saturated phases above 623.15 K, where they come from a density solve:
    /// the start [`State::from_pair_warm`] gives the next one. `None` for a single phase,
    /// a mixture below 623.15 K or within 1 K of T_c, and a deserialized state.
    #[cfg_attr(feature = "serde", serde(skip))]
    phases: Option<Phases>,
    /// A mixture's saturation line about its T: the first step [`State::from_pair_warm`]'s
    /// (h,s) solve takes from it. `None` for a single phase and a deserialized state.
    #[cfg_attr(feature = "serde", serde(skip))]
    line: Option<Line>,
}

impl fmt::Debug for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Destructured, so that a new field cannot be left out unnoticed.
        let State {
            region,
            p,
            t,
            v,
            u,
            h,
            s,
            cv,
            dpdt_v,
            x,
            cp,
            w,
            alpha_v,
            kappa_t,
            iterations,
            phases: _,
            line: _,
        } = self;
        f.debug_struct("State")
            .field("region", region)
            .field("p", p)
            .field("t", t)
            .field("v", v)
            .field("u", u)
            .field("h", h)
            .field("s", s)
            .field("cv", cv)
            .field("dpdt_v", dpdt_v)
            .field("x", x)
            .field("cp", cp)
            .field("w", w)
            .field("alpha_v", alpha_v)
            .field("kappa_t", kappa_t)
            .field("iterations", iterations)
            .finish()
    }
}

impl PartialEq for State {
    fn eq(&self, other: &State) -> bool {
        // Destructured, so that a new field cannot be left out unnoticed.
        let State {
            region,
            p,
            t,
            v,
            u,
            h,
            s,
            cv,
            dpdt_v,
            x,
            cp,
            w,
            alpha_v,
            kappa_t,
            iterations,
            phases: _,
            line: _,
        } = self;
        *region == other.region
            && *p == other.p
            && *t == other.t
            && *v == other.v
            && *u == other.u
            && *h == other.h
            && *s == other.s
            && *cv == other.cv
            && *dpdt_v == other.dpdt_v
            && *x == other.x
            && *cp == other.cp
            && *w == other.w
            && *alpha_v == other.alpha_v
            && *kappa_t == other.kappa_t
            && *iterations == other.iterations
    }
}

impl State {
    /// A single-phase state from one basic equation's point.
    pub(crate) fn single(region: Region, pt: &Point, iterations: u32) -> State {
        State {
            region,
            p: pt.p,
            t: pt.t,
            v: pt.v,
            u: pt.u,
            h: pt.h,
            s: pt.s,
            cv: pt.cv,
            dpdt_v: pt.dpdt_v(),
            x: None,
            cp: Some(pt.cp),
            w: Some(pt.w2.max(0.0).sqrt()),
            alpha_v: Some(pt.alpha_v),
            kappa_t: Some(pt.kappa_t),
            iterations,
            phases: None,
            line: None,
        }
    }

    /// A liquid–vapour mixture of vapour fraction `x` on the saturation line `sat`.
    pub(crate) fn mixture(sat: &Saturation, x: f64, iterations: u32) -> State {
        let (l, g) = (&sat.liquid, &sat.vapour);
        let mix = |a: f64, b: f64| a + x * (b - a);
        State {
            region: Region::Four,
            p: sat.p,
            t: sat.t,
            v: mix(l.v, g.v),
            u: mix(l.u, g.u),
            h: mix(l.h, g.h),
            s: mix(l.s, g.s),
            cv: sat.cv(x),
            dpdt_v: sat.dpdt,
            x: Some(x),
            cp: None,
            w: None,
            alpha_v: None,
            kappa_t: None,
            iterations: iterations + sat.iterations,
            phases: sat.phases(),
            line: Some(sat.line(x)),
        }
    }

    /// `self`, counting `more` iterations of a solve's that went before it.
    pub(crate) fn with_iterations_added(self, more: u32) -> State {
        State {
            iterations: self.iterations + more,
            ..self
        }
    }

    /// The saturated phases a mixture above 623.15 K keeps, if any (see `phases`).
    pub(crate) fn phases(&self) -> Option<&Phases> {
        self.phases.as_ref()
    }

    /// The saturation line a mixture keeps, if any (see `line`).
    pub(crate) fn line(&self) -> Option<&Line> {
        self.line.as_ref()
    }

    /// The IF97 region of the state.
    pub fn region(&self) -> Region {
        self.region
    }
    /// Pressure p, in Pa.
    pub fn p(&self) -> f64 {
        self.p
    }
    /// Temperature T, in K.
    pub fn t(&self) -> f64 {
        self.t
    }
    /// Specific volume v, in m³/kg.
    pub fn v(&self) -> f64 {
        self.v
    }
    /// Density ρ = 1/v, in kg/m³.
    pub fn rho(&self) -> f64 {
        1.0 / self.v
    }
    /// Specific internal energy u, in J/kg.
    pub fn u(&self) -> f64 {
        self.u
    }
    /// Specific enthalpy h, in J/kg.
    pub fn h(&self) -> f64 {
        self.h
    }
    /// Specific entropy s, in J/(kg·K).
    pub fn s(&self) -> f64 {
        self.s
    }
    /// Specific isobaric heat capacity c_p, in J/(kg·K); `None` for a two-phase state.
    pub fn cp(&self) -> Option<f64> {
        self.cp
    }
    /// Specific isochoric heat capacity c_v, in J/(kg·K). For a two-phase state it is the
    /// mixture's (∂u/∂T)_v, the phases following the saturation line: finite, and what a
    /// heat balance at fixed volume needs.
    pub fn cv(&self) -> f64 {
        self.cv
    }
    /// Speed of sound w, in m/s; `None` for a two-phase state.
    pub fn w(&self) -> Option<f64> {
        self.w
    }
    /// Vapour mass fraction x for a two-phase state (0 saturated liquid, 1 saturated
    /// vapour); `None` for a single-phase state.
    pub fn x(&self) -> Option<f64> {
        self.x
    }
    /// Isobaric cubic expansion coefficient α_v = (∂v/∂T)_p / v, in 1/K; `None` for a
    /// two-phase state.
    pub fn alpha_v(&self) -> Option<f64> {
        self.alpha_v
    }
    /// Isothermal compressibility κ_T = −(∂v/∂p)_T / v, in 1/Pa; `None` for a two-phase
    /// state.
    pub fn kappa_t(&self) -> Option<f64> {
        self.kappa_t
    }
    /// (∂p/∂T)_v, in Pa/K: α_v/κ_T for a single phase, dp_s/dT for a two-phase state.
    pub fn dpdt_v(&self) -> f64 {
        self.dpdt_v
    }
    /// Iterations the solve that produced this state took (zero for the direct (p,T)
    /// evaluation in regions 1, 2 and 5).
    pub fn iterations(&self) -> u32 {
        self.iterations
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The kept phases and line are no part of a state's equality or printed form: the
    /// 640 K mixture without them equals and prints as itself, and its printed form names
    /// the fields a derived `Debug` would, in their order.
    #[test]
    fn kept_phases_leave_equality_and_debug_unchanged() {
        let wet = State::from_tx(640.0, 0.5).unwrap();
        assert!(wet.phases.is_some() && wet.line.is_some());
        let bare = State {
            phases: None,
            line: None,
            ..wet
        };
        assert_eq!(wet, bare);
        assert_eq!(format!("{wet:?}"), format!("{bare:?}"));
        assert_eq!(format!("{wet:#?}"), format!("{bare:#?}"));
        let printed = format!("{wet:?}");
        assert!(
            printed.starts_with("State { region: Four, p: "),
            "{printed}"
        );
        assert!(
            printed.ends_with(&format!("kappa_t: None, iterations: {} }}", wet.iterations)),
            "{printed}"
        );
        assert!(
            !printed.contains("phases") && !printed.contains("line"),
            "{printed}"
        );
        // And a field that differs still tells states apart.
        assert_ne!(
            wet,
            State {
                h: wet.h + 1.0,
                ..wet
            }
        );
    }

    /// The (u,v) flash one simulation step from the 640 K mixture starts its saturation
    /// density solves from the kept phases: fewer Newton steps than from the same
    /// mixture without them, and the same state to the density solve's round-off.
    #[test]
    fn the_warm_uv_flash_at_640_k_starts_from_the_kept_phases() {
        let wet = State::from_tx(640.0, 0.5).unwrap();
        let bare = State {
            phases: None,
            ..wet
        };
        let (u, v) = (wet.u + 10.0, wet.v * (1.0 + 1e-9));
        let kept = State::from_uv_warm(u, v, &wet).unwrap();
        let cold_start = State::from_uv_warm(u, v, &bare).unwrap();
        assert!(
            kept.iterations < cold_start.iterations,
            "{} against {}",
            kept.iterations,
            cold_start.iterations
        );
        assert!(
            (kept.t - cold_start.t).abs() <= 1e-9,
            "{kept:?} {cold_start:?}"
        );
        assert!((kept.p / cold_start.p - 1.0).abs() <= 1e-12);
        assert!((kept.u / u - 1.0).abs() <= 1e-12 && (kept.v / v - 1.0).abs() <= 1e-12);
    }
}
