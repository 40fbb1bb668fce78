//! The explicit integrator's stability: ω_max = max over grains of √(Σ contact
//! stiffnesses / m), checked a priori from the grains' sides and again from the actual
//! contacts at every neighbour-list rebuild.

use crate::state::{BodyKind, State};
use crate::{DemError, Integrator, Params};

/// The stability of a time step over the grains.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// ω·dt of each grain, in grain order.
    pub omega_dt: Vec<f64>,
    /// The largest ω·dt.
    pub omega_dt_max: f64,
    /// The grain where it is reached.
    pub grain: usize,
    /// The integrator's limit on ω·dt.
    pub limit: f64,
}

impl Stability {
    /// Whether ω·dt is above half the limit somewhere: the run is allowed but close to
    /// the edge, and worth a warning.
    #[must_use]
    pub fn warns(&self) -> bool {
        self.omega_dt_max > 0.5 * self.limit
    }

    /// The `q`-quantile (0 ≤ q ≤ 1) of the grains' ω·dt, for reporting the distribution.
    #[must_use]
    pub fn quantile(&self, q: f64) -> f64 {
        let mut sorted = self.omega_dt.clone();
        sorted.sort_by(f64::total_cmp);
        if sorted.is_empty() {
            return 0.0;
        }
        let k = (q.clamp(0.0, 1.0) * (sorted.len() - 1) as f64).round() as usize;
        sorted[k]
    }

    /// `Ok` when ω·dt is within the limit everywhere.
    ///
    /// # Errors
    ///
    /// [`DemError::Unstable`], stating the limit and the largest stable time step.
    pub fn check(&self, params: &Params) -> Result<(), DemError> {
        if self.omega_dt_max <= self.limit {
            return Ok(());
        }
        let omega = self.omega_dt_max / params.dt_s;
        Err(DemError::Unstable {
            dt_s: params.dt_s,
            omega_dt: self.omega_dt_max,
            grain: self.grain,
            omega_per_s: omega,
            integrator: match params.integrator {
                Integrator::Omelyan => "Omelyan optimized velocity Verlet",
                Integrator::VelocityVerlet => "velocity Verlet",
            },
            limit: self.limit,
            dt_max_s: self.limit / omega,
        })
    }

    fn from_omega(params: &Params, omega: impl Iterator<Item = f64>) -> Self {
        let omega_dt: Vec<f64> = omega.map(|w| w * params.dt_s).collect();
        let (grain, omega_dt_max) =
            omega_dt
                .iter()
                .copied()
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (i, w)| if w > best.1 { (i, w) } else { best },
                );
        Self {
            omega_dt,
            omega_dt_max,
            grain,
            limit: params.integrator.stability_limit(),
        }
    }
}

/// The a-priori bound: every side of a grain taken as the chord of a contact with the
/// smallest shape of the setup (so the largest `1/L_c`), with the normal and tangential
/// stiffnesses `(1 + κ)·Y·h·ℓ/L_c` (for the conservative law, as at a chord of ℓ₀ if
/// that is longer). In a tessellation every side faces a neighbour, and a chord cannot be
/// longer than the side, so the actual ω stays below this while overlaps stay small.
#[must_use]
pub fn a_priori_stability(params: &Params, state: &State) -> Stability {
    let r_min = state
        .shapes
        .iter()
        .map(|s| s.radius_m)
        .fold(f64::INFINITY, f64::min);
    let yh = params.young_modulus_pa * params.thickness_m;
    let scale = match params.normal_law {
        crate::NormalLaw::Paper => None,
        crate::NormalLaw::Conservative { reference_chord_m } => Some(reference_chord_m),
    };
    let omega = state.shapes.iter().take(state.grain_count()).map(|shape| {
        let body = &state.bodies[shape.body as usize];
        let inv_lc = 0.5 * (1.0 / shape.radius_m + 1.0 / r_min);
        let vertices = shape.local.vertices();
        let stiffness: f64 = (0..vertices.len())
            .map(|k| {
                let side = (vertices[(k + 1) % vertices.len()] - vertices[k]).length();
                let ratio = scale.map_or(1.0, |l0| (side / l0).max(1.0));
                yh * side * inv_lc * ratio
            })
            .sum();
        ((1.0 + params.tangential_stiffness_ratio) * stiffness * body.inv_mass).sqrt()
    });
    Stability::from_omega(params, omega)
}

/// The stability of the current contacts (the stiffnesses of the last evaluation).
#[must_use]
pub fn contact_stability(params: &Params, state: &State) -> Stability {
    let omega = state
        .bodies
        .iter()
        .zip(&state.forces)
        .filter(|(b, _)| b.kind == BodyKind::Grain)
        .map(|(b, f)| (f.stiffness * b.inv_mass).sqrt());
    Stability::from_omega(params, omega)
}

#[cfg(test)]
mod tests {
    use crate::OMELYAN_LAMBDA;

    /// The one-step matrix of a unit spring (ω = 1) under the integrator's stages, and
    /// whether it is stable: |trace| < 2 (its determinant is 1).
    fn stable(stages: &[(f64, f64)], h: f64) -> bool {
        // Each stage is (kick fraction, drift fraction): kick then drift.
        let mut m = [[1.0, 0.0], [0.0, 1.0]]; // (x, v) ← m·(x, v)
        for &(kick, drift) in stages {
            let k = [[1.0, 0.0], [-kick * h, 1.0]];
            let d = [[1.0, drift * h], [0.0, 1.0]];
            for op in [k, d] {
                m = [
                    [
                        op[0][0] * m[0][0] + op[0][1] * m[1][0],
                        op[0][0] * m[0][1] + op[0][1] * m[1][1],
                    ],
                    [
                        op[1][0] * m[0][0] + op[1][1] * m[1][0],
                        op[1][0] * m[0][1] + op[1][1] * m[1][1],
                    ],
                ];
            }
        }
        (m[0][0] + m[1][1]).abs() < 2.0
    }

    /// The largest stable ω·dt, by bisection on a bracket of `(stable, unstable)`.
    fn limit(stages: &[(f64, f64)], mut lo: f64, mut hi: f64) -> f64 {
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if stable(stages, mid) {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    }

    #[test]
    fn the_limits_are_those_of_the_schemes() {
        let l = OMELYAN_LAMBDA;
        let omelyan = [(l, 0.5), (1.0 - 2.0 * l, 0.5), (l, 0.0)];
        let verlet = [(0.5, 1.0), (0.5, 0.0)];
        // Velocity Verlet: exactly 2.
        assert!((limit(&verlet, 1.0, 2.2) - 2.0).abs() < 1e-9);
        // Omelyan: the limit the engine uses is just inside the scheme's own.
        let exact = limit(&omelyan, 2.0, 2.7);
        assert!(2.55 < exact && exact < 2.56, "Omelyan's limit is {exact}");
    }
}
