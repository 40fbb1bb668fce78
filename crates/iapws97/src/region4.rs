//! Region 4, the saturation line: p_s(T) (R7-97 Eq. 30), T_s(p) (Eq. 31), dp_s/dT and
//! the higher derivatives the warm mixtures' predictors take.

use crate::coef::R4;

/// The saturation pressure at `t` (K), in Pa, with its slope dp_s/dT in Pa/K
/// (R7-97 Eqs. 29a and 30; the slope from the implicit Eq. 29 differentiated).
#[inline]
pub(crate) fn p_sat_and_slope(t: f64) -> (f64, f64) {
    let n = &R4;
    let shift = t - n[9];
    let theta = t + n[8] / shift;
    let a = theta * theta + n[0] * theta + n[1];
    let b = n[2] * theta * theta + n[3] * theta + n[4];
    let c = n[5] * theta * theta + n[6] * theta + n[7];
    let beta = 2.0 * c / (-b + (b * b - 4.0 * a * c).sqrt());
    let beta2 = beta * beta;
    let p = beta2 * beta2;
    // Eq. 29 reads A β² + B β + C = 0 with A, B, C quadratic in ϑ; its implicit derivative
    // gives dβ/dϑ, and dϑ/dT = 1 − n₉/(T − n₁₀)².
    let da = 2.0 * theta + n[0];
    let db = 2.0 * n[2] * theta + n[3];
    let dc = 2.0 * n[5] * theta + n[6];
    let dbeta_dtheta = -(da * beta2 + db * beta + dc) / (2.0 * a * beta + b);
    let dtheta_dt = 1.0 - n[8] / (shift * shift);
    let dp_dt = 4.0 * beta2 * beta * dbeta_dtheta * dtheta_dt;
    (p * 1e6, dp_dt * 1e6)
}

/// The step of [`p_sat_curvature`]'s differences, K. The central differences are off by
/// (δ²/6)·d⁴p_s/dT⁴ for d²p_s/dT² and (δ²/12)·d⁵p_s/dT⁵ for d³p_s/dT³. Eq. 30's
/// derivatives (to 40 digits, by mpmath) have d⁴p_s/dT⁴ = 3.3e-4·d²p_s/dT² per K² at
/// 373.15 K and 5.8e-3 at 640 K, d⁵p_s/dT⁵ = 5e-5·d³p_s/dT³ and 0.091, so 0.01 K leaves
/// at most 1e-7 of the one and 8e-7 of the other up to 640 K (1e-5 at 646 K); the
/// round-off, a few ulp of dp_s/dT over δ and δ², is below 1e-8 of each.
const CURVATURE_STEP_K: f64 = 0.01;

/// (d²p_s/dT², d³p_s/dT³) at `t` (K), in Pa/K² and Pa/K³, from `dpdt` = dp_s/dT at `t`:
/// central differences of the exact slope [`p_sat_and_slope`] over ±[`CURVATURE_STEP_K`],
/// good to 1e-7 and 1e-6 up to 640 K (see there). Only a predictor's step is taken from them, never a result.
pub(crate) fn p_sat_curvature(t: f64, dpdt: f64) -> (f64, f64) {
    let d = CURVATURE_STEP_K;
    let (above, below) = (p_sat_and_slope(t + d).1, p_sat_and_slope(t - d).1);
    (
        (above - below) / (2.0 * d),
        (above - 2.0 * dpdt + below) / (d * d),
    )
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

    /// [`p_sat_curvature`] against Eq. 30's derivatives to 12 digits (mpmath at 40 digits):
    /// within the 1e-7 and 1e-6 its step leaves.
    #[test]
    fn the_curvature_of_eq_30() {
        for (t, d2, d3) in [
            (373.15, 106.927585736, 2.42870924921),
            (640.0, 2721.63228964, 77.5480956931),
        ] {
            let (got2, got3) = p_sat_curvature(t, p_sat_and_slope(t).1);
            assert!(
                (got2 / d2 - 1.0).abs() <= 1e-7,
                "{t} K: {got2} against {d2}"
            );
            assert!(
                (got3 / d3 - 1.0).abs() <= 1e-6,
                "{t} K: {got3} against {d3}"
            );
        }
    }
}
