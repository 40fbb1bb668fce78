//! A single-phase state computed from one basic equation, with the derivatives the solvers need.

use crate::constants::R;

/// A single-phase state and its first derivatives, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Point {
    /// Pressure, Pa.
    pub(crate) p: f64,
    /// Temperature, K.
    pub(crate) t: f64,
    /// Specific volume, m³/kg.
    pub(crate) v: f64,
    /// Specific internal energy, J/kg.
    pub(crate) u: f64,
    /// Specific enthalpy, J/kg.
    pub(crate) h: f64,
    /// Specific entropy, J/(kg·K).
    pub(crate) s: f64,
    /// Isobaric heat capacity, J/(kg·K).
    pub(crate) cp: f64,
    /// Isochoric heat capacity, J/(kg·K).
    pub(crate) cv: f64,
    /// Speed of sound squared, m²/s² (negative only for unstable states).
    pub(crate) w2: f64,
    /// Isobaric expansion coefficient, 1/K.
    pub(crate) alpha_v: f64,
    /// Isothermal compressibility, 1/Pa.
    pub(crate) kappa_t: f64,
}

/// The dimensionless Gibbs free energy γ(π, τ) and its derivatives (R7-97 Table 3).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Gibbs {
    pub(crate) g: f64,
    pub(crate) gp: f64,
    pub(crate) gpp: f64,
    pub(crate) gt: f64,
    pub(crate) gtt: f64,
    pub(crate) gpt: f64,
}

/// The dimensionless Helmholtz free energy φ(δ, τ) and its derivatives (R7-97 Table 31).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Helmholtz {
    pub(crate) f: f64,
    pub(crate) fd: f64,
    pub(crate) fdd: f64,
    pub(crate) ft: f64,
    pub(crate) ftt: f64,
    pub(crate) fdt: f64,
}

/// Sums Σ nᵢ aᴵ bᴶ over a term table, with the weights the derivatives need.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Sums {
    /// Σ n aᴵ bᴶ.
    pub(crate) s: f64,
    /// Σ I n aᴵ bᴶ (a times the a-derivative).
    pub(crate) si: f64,
    /// Σ I(I−1) n aᴵ bᴶ.
    pub(crate) sii: f64,
    /// Σ J n aᴵ bᴶ.
    pub(crate) sj: f64,
    /// Σ J(J−1) n aᴵ bᴶ.
    pub(crate) sjj: f64,
    /// Σ I J n aᴵ bᴶ.
    pub(crate) sij: f64,
}

/// The powers x^lo, x^(lo+1), …, x^(lo+N−1).
///
/// Every power of an equation is taken from one such table, so each state costs about one
/// multiplication per exponent instead of one `powi` per term. The table is filled by four
/// interleaved chains (each entry is the one four places back times x⁴), so that the
/// multiplications overlap in the pipeline instead of waiting on each other: one chain of
/// 59 dependent multiplications would take longer than all the rest of a region-1 state.
#[inline]
pub(crate) fn powers<const N: usize>(x: f64, lo: i32) -> [f64; N] {
    let mut out = [0.0; N];
    let x2 = x * x;
    let x4 = x2 * x2;
    let first = x.powi(lo);
    let seeds = [first, first * x, first * x2, first * x2 * x];
    for (slot, seed) in out.iter_mut().zip(seeds) {
        *slot = seed;
    }
    for k in 4..N {
        out[k] = out[k - 4] * x4;
    }
    out
}

/// A term table prepared at compile time: each term's positions in the power tables and
/// its coefficient premultiplied by the weights the derivatives need,
/// (n, nI, nI(I−1), nJ, nJ(J−1), nIJ), so that a term costs one multiplication for its
/// powers and six multiply-adds.
#[derive(Debug)]
pub(crate) struct Terms<const N: usize> {
    idx: [(usize, usize); N],
    weights: [[f64; 6]; N],
}

impl<const N: usize> Terms<N> {
    /// Prepares `table` = (I, J, n) for power tables starting at exponents `a_lo`, `b_lo`.
    pub(crate) const fn new(table: &[(i32, i32, f64); N], a_lo: i32, b_lo: i32) -> Terms<N> {
        let mut idx = [(0, 0); N];
        let mut weights = [[0.0; 6]; N];
        let mut k = 0;
        while k < N {
            let (i, j, n) = table[k];
            let (fi, fj) = (i as f64, j as f64);
            idx[k] = ((i - a_lo) as usize, (j - b_lo) as usize);
            weights[k] = [
                n,
                n * fi,
                n * fi * (fi - 1.0),
                n * fj,
                n * fj * (fj - 1.0),
                n * fi * fj,
            ];
            k += 1;
        }
        Terms { idx, weights }
    }

    /// The [`Sums`] of the table over the power tables `a_pow` and `b_pow`.
    #[inline]
    pub(crate) fn sums(&self, a_pow: &[f64], b_pow: &[f64]) -> Sums {
        let mut acc = [0.0; 6];
        for (&(i, j), w) in self.idx.iter().zip(&self.weights) {
            let x = a_pow[i] * b_pow[j];
            for (slot, weight) in acc.iter_mut().zip(w) {
                *slot += weight * x;
            }
        }
        Sums::from(acc)
    }

    /// [`Terms::sums`] of `self` over `a_pow`, `b_pow` and of `other` over `c_pow`,
    /// `d_pow`, taken side by side: the same bits as two calls of [`Terms::sums`].
    ///
    /// Each sum adds its terms in table order, a chain of 34 to 43 dependent additions
    /// that is the critical path of a state; two states' chains one after the other keep
    /// the core waiting on each addition. Taken in chunks of [`CHUNK`] terms, one of each
    /// table in turn, each table's terms in the same order as before, the two chains run
    /// at once: at 373.15 K a saturation (region 1 and region 2 at p_s, `State::from_tx`)
    /// takes 195 ns in place of 220, and peer-bench's warm two-phase (u,v) row
    /// (`uv/wet 373.15 K x=0.5`) 415 ns in place of 470, at 640 K (region 3's two phases,
    /// `region3::points_beside`) 500 ns in place of 565.
    //
    // Out of line: inlined into a caller, LLVM's vectorizer pairs the accumulators to suit
    // the caller's arithmetic and shuffles them on every term.
    #[inline(never)]
    pub(crate) fn sums_beside<const M: usize>(
        &self,
        a_pow: &[f64],
        b_pow: &[f64],
        other: &Terms<M>,
        c_pow: &[f64],
        d_pow: &[f64],
    ) -> (Sums, Sums) {
        let (mut acc, mut other_acc) = ([0.0; 6], [0.0; 6]);
        let mut start = 0;
        while start < N.max(M) {
            self.accumulate(start, start + CHUNK, a_pow, b_pow, &mut acc);
            other.accumulate(start, start + CHUNK, c_pow, d_pow, &mut other_acc);
            start += CHUNK;
        }
        (Sums::from(acc), Sums::from(other_acc))
    }

    /// One of the six [`Sums`] (`weight`, in the order of their fields) over the power
    /// tables `a_pow` and `c_pow`, both with `b_pow`, the two side by side: the bits of
    /// that field of [`Terms::sums`] over each, the same additions in the same order.
    #[inline]
    pub(crate) fn weighted_sums_beside(
        &self,
        weight: usize,
        a_pow: &[f64],
        c_pow: &[f64],
        b_pow: &[f64],
    ) -> (f64, f64) {
        let (mut a, mut c) = (0.0, 0.0);
        for (&(i, j), w) in self.idx.iter().zip(&self.weights) {
            let (w, b) = (w[weight], b_pow[j]);
            a += w * (a_pow[i] * b);
            c += w * (c_pow[i] * b);
        }
        (a, c)
    }

    /// Adds the terms `lo..hi` of the table (as far as it goes) to `acc`, in order, as
    /// [`Terms::sums`] adds them.
    #[inline(always)]
    fn accumulate(&self, lo: usize, hi: usize, a_pow: &[f64], b_pow: &[f64], acc: &mut [f64; 6]) {
        let (lo, hi) = (lo.min(N), hi.min(N));
        for (&(i, j), w) in self.idx[lo..hi].iter().zip(&self.weights[lo..hi]) {
            let x = a_pow[i] * b_pow[j];
            for (slot, weight) in acc.iter_mut().zip(w) {
                *slot += weight * x;
            }
        }
    }
}

/// Terms a chunk of [`Terms::sums_beside`] takes from each table. Two chunks, about 550
/// instructions, fit in the out-of-order window of a current core; with the two tables
/// of a saturation below 623.15 K (34 and 43 terms), the warm two-phase (u,v) solve
/// takes 410–420 ns with chunks of 17 to 22 terms, 420–430 ns with 12, 14 or 26, 440 ns
/// with 8 (the loop's overhead).
const CHUNK: usize = 17;

impl From<[f64; 6]> for Sums {
    fn from(acc: [f64; 6]) -> Sums {
        Sums {
            s: acc[0],
            si: acc[1],
            sii: acc[2],
            sj: acc[3],
            sjj: acc[4],
            sij: acc[5],
        }
    }
}

impl Point {
    /// The properties from a Gibbs equation (R7-97 Tables 3, 12 and 39), at p in Pa, T in K.
    pub(crate) fn from_gibbs(p: f64, t: f64, pi: f64, tau: f64, g: Gibbs) -> Point {
        let rt = R * t;
        let tau2_gtt = tau * tau * g.gtt;
        let q = g.gp - tau * g.gpt;
        Point {
            p,
            t,
            v: pi * g.gp * rt / p,
            u: rt * (tau * g.gt - pi * g.gp),
            h: rt * tau * g.gt,
            s: R * (tau * g.gt - g.g),
            cp: -R * tau2_gtt,
            cv: R * (-tau2_gtt + q * q / g.gpp),
            w2: rt * g.gp * g.gp / (q * q / tau2_gtt - g.gpp),
            alpha_v: (1.0 - tau * g.gpt / g.gp) / t,
            kappa_t: -pi * g.gpp / (p * g.gp),
        }
    }

    /// The properties from the Helmholtz equation of region 3 (R7-97 Table 31), at ρ in
    /// kg/m³, T in K.
    pub(crate) fn from_helmholtz(rho: f64, t: f64, delta: f64, tau: f64, f: Helmholtz) -> Point {
        let rt = R * t;
        let d_fd = delta * f.fd;
        // A = δ(∂p/∂δ)/(ρRT) and B = T(∂p/∂T)_ρ/(ρRT): the isotherm's slope and the
        // isochore's slope, which every derived property below is built from.
        let a = 2.0 * d_fd + delta * delta * f.fdd;
        let b = d_fd - delta * tau * f.fdt;
        let tau2_ftt = tau * tau * f.ftt;
        let kappa_t = 1.0 / (rho * rt * a);
        Point {
            p: rho * rt * d_fd,
            t,
            v: 1.0 / rho,
            u: rt * tau * f.ft,
            h: rt * (tau * f.ft + d_fd),
            s: R * (tau * f.ft - f.f),
            cp: R * (-tau2_ftt + b * b / a),
            cv: -R * tau2_ftt,
            w2: rt * (a - b * b / tau2_ftt),
            alpha_v: b / (t * a),
            kappa_t,
        }
    }

    /// (∂v/∂T)_p.
    #[inline]
    pub(crate) fn dv_dt(&self) -> f64 {
        self.alpha_v * self.v
    }

    /// (∂v/∂p)_T.
    #[inline]
    pub(crate) fn dv_dp(&self) -> f64 {
        -self.kappa_t * self.v
    }

    /// (∂u/∂T)_p = c_p − p·α_v·v.
    #[inline]
    pub(crate) fn du_dt(&self) -> f64 {
        self.cp - self.p * self.alpha_v * self.v
    }

    /// (∂u/∂p)_T = v·(p·κ_T − T·α_v).
    #[inline]
    pub(crate) fn du_dp(&self) -> f64 {
        self.v * (self.p * self.kappa_t - self.t * self.alpha_v)
    }

    /// (∂p/∂T)_v = α_v/κ_T.
    #[inline]
    pub(crate) fn dpdt_v(&self) -> f64 {
        self.alpha_v / self.kappa_t
    }
}
