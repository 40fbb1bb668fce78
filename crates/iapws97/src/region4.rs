//! Region 4, the saturation line: p_s(T) (R7-97 Eq. 30), T_s(p) (Eq. 31), dp_s/dT and
//! d²p_s/dT².

use crate::coef::R4;

/// R7-97 Eq. 29 at `t`: A β² + B β + C = 0 with A, B, C quadratic in ϑ = T + n₉/(T − n₁₀)
/// (Eq. 29b), solved for β = p_s^(1/4) (Eq. 30), with what its derivatives in T take.
struct Eq29 {
    /// T − n₁₀.
    shift: f64,
    a: f64,
    beta: f64,
    /// dA/dϑ, dB/dϑ.
    da: f64,
    db: f64,
    /// β², ∂F/∂β = 2Aβ + B, dβ/dϑ = −∂F/∂ϑ / ∂F/∂β and dϑ/dT = 1 − n₉/(T − n₁₀)², with
    /// F(β, ϑ) = Aβ² + Bβ + C (Eq. 29 differentiated implicitly).
    beta2: f64,
    f_beta: f64,
    beta_theta: f64,
    theta_t: f64,
}

#[inline(always)]
fn eq29(t: f64) -> Eq29 {
    let n = &R4;
    let shift = t - n[9];
    let theta = t + n[8] / shift;
    let a = theta * theta + n[0] * theta + n[1];
    let b = n[2] * theta * theta + n[3] * theta + n[4];
    let c = n[5] * theta * theta + n[6] * theta + n[7];
    let beta = 2.0 * c / (-b + (b * b - 4.0 * a * c).sqrt());
    let (da, db, dc) = (
        2.0 * theta + n[0],
        2.0 * n[2] * theta + n[3],
        2.0 * n[5] * theta + n[6],
    );
    let beta2 = beta * beta;
    let f_beta = 2.0 * a * beta + b;
    Eq29 {
        shift,
        a,
        beta,
        da,
        db,
        beta2,
        f_beta,
        beta_theta: -(da * beta2 + db * beta + dc) / f_beta,
        theta_t: 1.0 - n[8] / (shift * shift),
    }
}

/// The saturation pressure at `t` (K), in Pa, with its slope dp_s/dT in Pa/K
/// (R7-97 Eqs. 29a and 30; the slope from the implicit Eq. 29 differentiated).
#[inline]
pub(crate) fn p_sat_and_slope(t: f64) -> (f64, f64) {
    let Eq29 {
        beta,
        beta2,
        beta_theta,
        theta_t,
        ..
    } = eq29(t);
    let p = beta2 * beta2;
    let dp_dt = 4.0 * beta2 * beta * beta_theta * theta_t;
    (p * 1e6, dp_dt * 1e6)
}

/// d²p_s/dT² at `t` (K), in Pa/K²: Eq. 29 differentiated twice, for the warm mixtures'
/// second-order steps. With F(β, ϑ) = Aβ² + Bβ + C = 0, β′ = −F_ϑ/F_β and
/// β″ = −(F_ϑϑ + 2F_ϑβ·β′ + F_ββ·β′²)/F_β in ϑ; then dβ/dT = β′ϑ_T,
/// d²β/dT² = β″ϑ_T² + β′ϑ_TT with ϑ_T = 1 − n₉/(T − n₁₀)², ϑ_TT = 2n₉/(T − n₁₀)³, and
/// p = β⁴ gives d²p/dT² = 12β²(dβ/dT)² + 4β³·d²β/dT².
pub(crate) fn p_sat_curvature(t: f64) -> f64 {
    let n = &R4;
    let Eq29 {
        shift,
        a,
        beta,
        da,
        db,
        beta2,
        f_beta,
        beta_theta: d1,
        theta_t,
    } = eq29(t);
    let f_theta_theta = 2.0 * beta2 + 2.0 * n[2] * beta + 2.0 * n[5];
    let f_theta_beta = 2.0 * da * beta + db;
    let d2 = -(f_theta_theta + 2.0 * f_theta_beta * d1 + 2.0 * a * d1 * d1) / f_beta;
    let theta_tt = 2.0 * n[8] / (shift * shift * shift);
    let (beta_t, beta_tt) = (d1 * theta_t, d2 * theta_t * theta_t + d1 * theta_tt);
    (12.0 * beta2 * beta_t * beta_t + 4.0 * beta2 * beta * beta_tt) * 1e6
}

/// The saturation pressure at `t` (K), in Pa (R7-97 Eq. 30).
#[inline]
pub(crate) fn p_sat(t: f64) -> f64 {
    p_sat_and_slope(t).0
}

/// The saturation temperature at `p` (Pa), in K (R7-97 Eq. 31).
#[inline]
pub(crate) fn t_sat(p: f64) -> f64 {
    let n = &R4;
    let beta = (p / 1e6).sqrt().sqrt();
    let e = beta * beta + n[2] * beta + n[5];
    let f = n[0] * beta * beta + n[3] * beta + n[6];
    let g = n[1] * beta * beta + n[4] * beta + n[7];
    let d = 2.0 * g / (-f - (f * f - 4.0 * e * g).sqrt());
    let sum = n[9] + d;
    (sum - (sum * sum - 4.0 * (n[8] + n[9] * d)).sqrt()) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [`p_sat_curvature`] against Eq. 30's second derivative to 12 digits (mpmath at 40
    /// digits).
    #[test]
    fn the_curvature_of_eq_30() {
        for (t, d2) in [(373.15, 106.927585736), (640.0, 2721.63228964)] {
            let got = p_sat_curvature(t);
            assert!((got / d2 - 1.0).abs() <= 1e-11, "{t} K: {got} against {d2}");
        }
    }
}
