//! The engine's parameters: material, contact laws, pore-pressure reading, gravity and
//! integrator, each field with its unit and default.

use serde::{Deserialize, Serialize};

use crate::DemError;

/// The normal contact law.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum NormalLaw {
    /// Paper Eq. 3: `F = Y·h·A/L_c`, with `1/L_c = ½(1/r_i + 1/r_j)`. It is not the
    /// gradient of any potential, so its work is reported as work.
    Paper,
    /// `F = Y·h·A·|S|/(L_c·ℓ₀)`: the gradient of `U = Y·h·A²/(2·L_c·ℓ₀)` (polyclip's
    /// chord is the area gradient), so that an undamped, frictionless run conserves
    /// `E_kin + U` up to the integrator's error. Equal to `Paper` when the chord is `ℓ₀`.
    Conservative {
        /// The reference chord length `ℓ₀` (m).
        reference_chord_m: f64,
    },
}

/// The tangential contact law.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum TangentialLaw {
    /// A Cundall–Strack spring on the accumulated tangential displacement ξ, stiffness
    /// `k_t = κ·Y·h·|S|/L_c`, with viscous damping, the total capped by `μ·F_n`.
    Spring,
    /// The paper's Eq. 4 read as pure sliding: `F_t = −μ·F_n·v_t/√(v_t² + v_reg²)`.
    Sliding {
        /// The regularization speed `v_reg` below which the force fades linearly (m/s).
        regularization_m_s: f64,
    },
}

/// How the excess pore pressure `p − p0` acts (DESIGN.md, Model).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PoreForce {
    /// The pressure acts on each grain's whole boundary (no net force on a grain) and on
    /// the upper block's whole face, lifting it by `(p − p0)·L·h`: the skeleton carries
    /// `σ − p`, paper Eq. 1.
    Terzaghi,
    /// Paper Eq. 5 read literally: only the parts of sides outside every other body are
    /// wetted. For convex overlaps this is exactly the whole-boundary pressure less a pull
    /// `(p − p0)·h·|S|` across each contact, applied at the chord's midpoint.
    WettedSides,
}

/// The time integrator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Integrator {
    /// The optimized velocity Verlet of Omelyan, Mryglod and Folk (Phys. Rev. E 65,
    /// 056706, 2002): kick λh, drift h/2, kick (1−2λ)h, drift h/2, kick λh, with
    /// λ = [`OMELYAN_LAMBDA`]; two force evaluations a step; stable for ω·dt < 2.55.
    Omelyan,
    /// Plain velocity Verlet: kick h/2, drift h, kick h/2; one force evaluation a step;
    /// stable for ω·dt < 2.
    VelocityVerlet,
}

/// Omelyan, Mryglod and Folk's λ for the optimized velocity Verlet (their Eq. 31).
pub const OMELYAN_LAMBDA: f64 = 0.193_183_327_503_783_6;

impl Integrator {
    /// The largest ω·dt the engine accepts: 2 for velocity Verlet, the exact limit of a
    /// linear spring, and 2.55 for Omelyan's scheme, just below its exact limit (the
    /// one-step matrix of a spring stays stable up to ω·dt ≈ 2.553; a unit test finds it).
    #[must_use]
    pub fn stability_limit(self) -> f64 {
        match self {
            Self::Omelyan => 2.55,
            Self::VelocityVerlet => 2.0,
        }
    }

    /// Force evaluations per step.
    #[must_use]
    pub fn evaluations_per_step(self) -> usize {
        match self {
            Self::Omelyan => 2,
            Self::VelocityVerlet => 1,
        }
    }
}

/// Everything the engine needs besides the state. The caller may change fields between
/// steps (the slope when tilting, the global damping after settling); a step reads them
/// once.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Time step (s). Default 1e-6 (paper Table 1).
    pub dt_s: f64,
    /// Integrator. Default [`Integrator::Omelyan`] (paper, "optimized velocity verlet").
    pub integrator: Integrator,
    /// Grain density ρ (kg/m³): a polygon of area A has mass ρ·A·h. Default 3000 (Table 1).
    pub density_kg_m3: f64,
    /// Out-of-plane thickness h (m). Default 1e-3 (DESIGN.md).
    pub thickness_m: f64,
    /// Granular Young modulus Y (Pa). Default 160e6 (Table 1).
    pub young_modulus_pa: f64,
    /// Contact friction coefficient μ. Default 0.5 (Table 1).
    pub friction: f64,
    /// Coefficient of restitution e of a normal impact, in (0, 1]; sets the damping ratio
    /// ζ = −ln e/√(π² + ln² e) of both viscous dampers. Default 0.5 (the paper leaves it
    /// open; the application chooses).
    pub restitution: f64,
    /// κ = k_t/k_n, the tangential spring's stiffness over the normal incremental
    /// stiffness Y·h·|S|/L_c. Default 0.5: between the 2/7 of Hertz–Mindlin spheres of
    /// ν = 0 ... 0.5 and 1, the common choice for polygon DEM.
    pub tangential_stiffness_ratio: f64,
    /// Normal law. Default [`NormalLaw::Paper`].
    pub normal_law: NormalLaw,
    /// Tangential law. Default [`TangentialLaw::Spring`].
    pub tangential_law: TangentialLaw,
    /// Pore-pressure reading. Default [`PoreForce::Terzaghi`].
    pub pore_force: PoreForce,
    /// Gravitational acceleration g (m/s²). Default 9.81.
    pub gravity_m_s2: f64,
    /// Slope angle δ (rad): gravity is `(g·sin δ, −g·cos δ)`. Default 0.
    pub slope_rad: f64,
    /// A global viscous damping rate c (1/s), for settling only: every free body feels
    /// `−c·m·v` and `−c·I·ω`. Default 0.
    pub global_damping_per_s: f64,
    /// The Verlet skin (m): candidate pairs are those closer than their bounding radii
    /// plus the skin, rebuilt when some body has moved by more than half of it.
    /// Default 1e-4 (a tenth of the paper's cell size).
    pub skin_m: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            dt_s: 1e-6,
            integrator: Integrator::Omelyan,
            density_kg_m3: 3000.0,
            thickness_m: 1e-3,
            young_modulus_pa: 160e6,
            friction: 0.5,
            restitution: 0.5,
            tangential_stiffness_ratio: 0.5,
            normal_law: NormalLaw::Paper,
            tangential_law: TangentialLaw::Spring,
            pore_force: PoreForce::Terzaghi,
            gravity_m_s2: 9.81,
            slope_rad: 0.0,
            global_damping_per_s: 0.0,
            skin_m: 1e-4,
        }
    }
}

impl Params {
    /// Checks every field against its allowed range.
    ///
    /// # Errors
    ///
    /// [`DemError::Param`] naming the first field out of range, its value and the range.
    pub fn validate(&self) -> Result<(), DemError> {
        let positive = "a finite number > 0";
        let checks: [(&'static str, f64, bool, &'static str); 11] = [
            ("dt_s", self.dt_s, self.dt_s > 0.0, positive),
            (
                "density_kg_m3",
                self.density_kg_m3,
                self.density_kg_m3 > 0.0,
                positive,
            ),
            (
                "thickness_m",
                self.thickness_m,
                self.thickness_m > 0.0,
                positive,
            ),
            (
                "young_modulus_pa",
                self.young_modulus_pa,
                self.young_modulus_pa > 0.0,
                positive,
            ),
            (
                "friction",
                self.friction,
                self.friction >= 0.0,
                "a finite number ≥ 0",
            ),
            (
                "restitution",
                self.restitution,
                0.0 < self.restitution && self.restitution <= 1.0,
                "0 < e ≤ 1",
            ),
            (
                "tangential_stiffness_ratio",
                self.tangential_stiffness_ratio,
                self.tangential_stiffness_ratio >= 0.0,
                "a finite number ≥ 0",
            ),
            (
                "gravity_m_s2",
                self.gravity_m_s2,
                self.gravity_m_s2 >= 0.0,
                "a finite number ≥ 0",
            ),
            (
                "slope_rad",
                self.slope_rad,
                self.slope_rad.abs() <= std::f64::consts::FRAC_PI_2,
                "|δ| ≤ π/2",
            ),
            (
                "global_damping_per_s",
                self.global_damping_per_s,
                self.global_damping_per_s >= 0.0,
                "a finite number ≥ 0",
            ),
            ("skin_m", self.skin_m, self.skin_m > 0.0, positive),
        ];
        for (field, value, ok, allowed) in checks {
            if !(value.is_finite() && ok) {
                return Err(DemError::Param {
                    field,
                    value,
                    allowed,
                });
            }
        }
        if let NormalLaw::Conservative { reference_chord_m } = self.normal_law {
            if !(reference_chord_m.is_finite() && reference_chord_m > 0.0) {
                return Err(DemError::Param {
                    field: "normal_law.reference_chord_m",
                    value: reference_chord_m,
                    allowed: positive,
                });
            }
        }
        if let TangentialLaw::Sliding { regularization_m_s } = self.tangential_law {
            if !(regularization_m_s.is_finite() && regularization_m_s > 0.0) {
                return Err(DemError::Param {
                    field: "tangential_law.regularization_m_s",
                    value: regularization_m_s,
                    allowed: positive,
                });
            }
        }
        Ok(())
    }

    /// Gravity `(g·sin δ, −g·cos δ)` (m/s²).
    #[must_use]
    pub fn gravity(&self) -> polyclip::Vec2 {
        let (sin, cos) = self.slope_rad.sin_cos();
        polyclip::Vec2::new(self.gravity_m_s2 * sin, -self.gravity_m_s2 * cos)
    }

    /// The damping ratio ζ = −ln e/√(π² + ln² e) of a linear spring-dashpot whose normal
    /// impact has restitution e (0 for e = 1).
    #[must_use]
    pub fn damping_ratio(&self) -> f64 {
        let ln_e = self.restitution.ln();
        -ln_e / (std::f64::consts::PI * std::f64::consts::PI + ln_e * ln_e).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_fields_are_named() {
        assert_eq!(Params::default().validate(), Ok(()));
        let bad = Params {
            restitution: 1.5,
            ..Params::default()
        };
        let err = bad.validate().unwrap_err();
        assert_eq!(
            err,
            DemError::Param {
                field: "restitution",
                value: 1.5,
                allowed: "0 < e ≤ 1"
            }
        );
        assert!(err.to_string().contains("restitution = 1.5"));
        let nan = Params {
            dt_s: f64::NAN,
            ..Params::default()
        };
        assert!(matches!(
            nan.validate(),
            Err(DemError::Param { field: "dt_s", .. })
        ));
    }

    #[test]
    fn damping_ratio_of_restitution() {
        // e = exp(−π) gives ζ = π/√(2π²) = 1/√2.
        let p = Params {
            restitution: (-std::f64::consts::PI).exp(),
            ..Params::default()
        };
        assert!((p.damping_ratio() - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
        assert_eq!(
            Params {
                restitution: 1.0,
                ..Params::default()
            }
            .damping_ratio(),
            0.0
        );
    }
}
