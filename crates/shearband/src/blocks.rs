//! The soil blocks beside the band, drained and conducting: Darcy flow and Fourier heat
//! conduction between the band's pore water and the two blocks (the paper's own named
//! limitation, "we have not considered the diffusion due to Darcy's law"; the macroscopic
//! models of Vardoulakis 2002 and Rice 2006 have both).
//!
//! **The model.** Each block is a column normal to the band, from the band's face to a
//! depth `D` where it is held at the ambient (p0, T0), cut into cells graded finely near
//! the band. The column's first node is the band itself: its p and T are the pore
//! water's, as the grains and the (u, v) flash make them. In the column, per unit area
//! of face,
//!
//! - mass: `ρ_r·φ_b·[(β_f + β_b)·∂p/∂t − α_f·∂T/∂t] = ∂/∂y((ρk/η)·∂p/∂y)` (Darcy's
//!   `q = −(k/η)·∂p/∂y`; the grains do not expand, so a warming cell expels water by
//!   the water's own expansivity α_f, the thermal pressurization of the blocks);
//! - energy: `ρc·∂T/∂t = ∂/∂y(λ·∂T/∂y)`, plus, with `advection`, the enthalpy the Darcy
//!   flux carries between cells, `c_w·(T − T0)` per kilogram, upwind.
//!
//! The storage coefficients ρ_r, β_f = κ_T, α_f and c_w = c_p are the water's at (p0, T0)
//! (the blocks stay near the ambient state: a linear medium), so a cell's content is a
//! function of its (p, T): mass `ρ_r·φ_b·[(β_f + β_b)(p − p0) − α_f(T − T0)]·Δy` and
//! energy `ρc·(T − T0)·Δy + h_r·(mass)` with `h_r = h(p0, T0)`. The mobility ρk/η and the
//! conductivity `λ_s^(1−φ_b)·λ_w^φ_b` (a geometric mean, Woodside and Messmer 1961) use
//! the water's ρ, η (IAPWS R12-08) and λ_w (R15-11) at each cell's temperature (at the
//! larger of p and p0), from the last step.
//!
//! **Across the band's faces** the water leaves with its enthalpy — the band's IF97
//! `h = u + p·v` when it flows out, the first cell's `h_r + c_w(T − T0)` when it flows
//! in (the direction of the last step) — and heat is conducted out of the band, drawn
//! from the water and the grains in the shares by which they take the frictional heat.
//! The band loses to both blocks (the same column twice: the blocks are alike and start
//! alike) exactly what their first cells gain, so the mass and energy of band plus blocks
//! plus what left through the far ends are conserved to round-off.
//!
//! **Time stepping.** Backward Euler every `every_steps` steps of the grains, on the
//! whole coupled system: both columns' p and T and the band's node. The band's node is
//! implicit too, through the water's response to the mass and heat it loses (a 2×2
//! Jacobian at fixed pore volume, from two flashes), because the band's water alone is
//! stiff: at k = 1e-14 m² an explicit exchange would overshoot its pressure at every step.
//! Newton iterates on that node (the cells are linear) until the state the system
//! predicts for the band is the one the flash gives for what crossed its faces: a single
//! linearization would miss the curvature of the water's isochore by ½·(∂Λ/∂T)·ΔT² an
//! exchange. The linear system, banded with 2×2 blocks, is factorized by faer's sparse LU
//! (its symbolic factorization once per run).

use faer::prelude::{Reborrow, Solve};
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};
use iapws97::State;
use serde::{Deserialize, Serialize};

use crate::config::BlocksConfig;
use crate::water::{Grains, PoreWater, WaterError};

/// The most cells a column may have.
pub const MAX_CELLS: usize = 10_000;

/// The most Newton iterations of the band's node in one exchange.
const MAX_NEWTON: u32 = 8;

/// What can go wrong with the blocks.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BlocksError {
    /// The blocks' water is not liquid at a cell (it boiled, or left IF97's range).
    #[error(
        "the blocks' water at cell {cell} ({depth_m:.3e} m from the band) is not liquid at \
         p = {p_pa:.6e} Pa, T = {t_k:.6} K: {reason}"
    )]
    NotLiquid {
        /// The cell, counted from the band.
        cell: usize,
        /// Its centre's distance from the band's face (m).
        depth_m: f64,
        /// Its pressure (Pa).
        p_pa: f64,
        /// Its temperature (K).
        t_k: f64,
        /// What the steam tables said.
        reason: String,
    },
    /// The band's water has no state to linearize at, or cannot take the exchange.
    #[error("the band's water: {0}")]
    Water(#[from] WaterError),
    /// The linear system is singular or not finite.
    #[error("the blocks' linear system: {reason}")]
    Solve {
        /// What went wrong.
        reason: String,
    },
}

/// The widths of a column's cells: `first`, then each `growth` times the one before, the
/// last cut so that they sum to `depth` (and merged into the one before when that would
/// leave it less than half as wide); `None` past [`MAX_CELLS`].
#[must_use]
pub fn cell_widths(depth_m: f64, first_m: f64, growth: f64) -> Option<Vec<f64>> {
    let mut widths = Vec::new();
    let mut covered = 0.0;
    let mut width = first_m.min(depth_m);
    while covered + width < depth_m * (1.0 - 1e-12) {
        if widths.len() == MAX_CELLS {
            return None;
        }
        widths.push(width);
        covered += width;
        width *= growth;
    }
    let rest = depth_m - covered;
    match widths.last_mut() {
        Some(last) if rest < 0.5 * *last => *last += rest,
        _ => widths.push(rest),
    }
    (widths.len() <= MAX_CELLS).then_some(widths)
}

/// What one exchange moved, both faces together.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Exchange {
    /// Water mass from the band into the blocks (kg; negative when they feed it).
    pub mass_kg: f64,
    /// Energy out of the band with that water, its enthalpy (J).
    pub enthalpy_j: f64,
    /// Heat conducted out of the band (J).
    pub heat_j: f64,
}

/// The two blocks' columns: their cells' state and what has crossed their boundaries.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Blocks {
    /// The cells' widths from the band outward (m).
    widths: Vec<f64>,
    /// The cells' pressure (Pa) and temperature (K).
    p: Vec<f64>,
    /// See `p`.
    t: Vec<f64>,
    /// The mass flux through each face at the last step (kg/(m²·s)), from the band's
    /// face (0) to the far end (`widths.len()`): the upwind direction of the next.
    flux: Vec<f64>,
    /// The ambient water (p0, T0), where the storage is linearized.
    ambient: State,
    /// Water mass from the band into the blocks since the close, both faces (kg).
    drained_kg: f64,
    /// Heat conducted out of the band (J).
    conducted_j: f64,
    /// Mass and energy that left through the far ends (kg, J).
    far_mass_kg: f64,
    /// See `far_mass_kg`.
    far_energy_j: f64,
    /// Exchanges whose Newton iterations ran out before the band's predicted and flashed
    /// states agreed (their books are exact all the same).
    unsettled: u64,
    /// The factorization's pattern, rebuilt after a restore.
    #[serde(skip)]
    pattern: Option<Pattern>,
}

/// The linear system's sparsity, fixed for a column.
#[derive(Clone, Debug)]
struct Pattern {
    symbolic: SymbolicSparseColMat<usize>,
    argsort: faer::sparse::Argsort<usize>,
    lu: SymbolicLu<usize>,
}

/// The band's response at fixed pore volume: its water's (dp, dT) per kilogram that
/// leaves with enthalpy `h_face`, and per joule of heat conducted out of the band.
#[derive(Clone, Copy, Debug, Default)]
struct Response {
    dp_dm: f64,
    dt_dm: f64,
    dp_dq: f64,
    dt_dq: f64,
}

impl Blocks {
    /// Columns at the ambient state of `water` (p0 and the state it was closed at),
    /// graded as `config` says.
    ///
    /// # Errors
    ///
    /// [`BlocksError::NotLiquid`] when the ambient state is not liquid.
    pub fn new(config: &BlocksConfig, p0_pa: f64, t0_k: f64) -> Result<Self, BlocksError> {
        let widths =
            cell_widths(config.depth_m, config.first_cell_m, config.growth).ok_or_else(|| {
                BlocksError::Solve {
                    reason: format!("the column would have more than {MAX_CELLS} cells"),
                }
            })?;
        let ambient = liquid(0, 0.0, p0_pa, t0_k)?;
        let n = widths.len();
        Ok(Self {
            widths,
            p: vec![p0_pa; n],
            t: vec![t0_k; n],
            flux: vec![0.0; n + 1],
            ambient,
            drained_kg: 0.0,
            conducted_j: 0.0,
            far_mass_kg: 0.0,
            far_energy_j: 0.0,
            unsettled: 0,
            pattern: None,
        })
    }

    /// Whether `config` grades a column as this one is (the cells cannot change once
    /// they hold water).
    #[must_use]
    pub fn same_grid(&self, config: &BlocksConfig) -> bool {
        cell_widths(config.depth_m, config.first_cell_m, config.growth)
            .is_some_and(|w| w == self.widths)
    }

    /// The cells' widths from the band outward (m).
    #[must_use]
    pub fn widths_m(&self) -> &[f64] {
        &self.widths
    }

    /// The cells' pressures (Pa), from the band outward.
    #[must_use]
    pub fn pressures_pa(&self) -> &[f64] {
        &self.p
    }

    /// The cells' temperatures (K), from the band outward.
    #[must_use]
    pub fn temperatures_k(&self) -> &[f64] {
        &self.t
    }

    /// Water mass from the band into the blocks since the close (kg, both faces).
    #[must_use]
    pub fn drained_kg(&self) -> f64 {
        self.drained_kg
    }

    /// Heat conducted out of the band since the close (J, both faces).
    #[must_use]
    pub fn conducted_j(&self) -> f64 {
        self.conducted_j
    }

    /// The water mass the two columns hold beyond the ambient state, for a face area
    /// `area_m2` each (kg), from their cells' (p, T).
    #[must_use]
    pub fn stored_mass_kg(&self, config: &BlocksConfig, area_m2: f64) -> f64 {
        let (storage, expansion) = self.storage(config);
        let (p0, t0) = (self.ambient.p(), self.ambient.t());
        let per_area: f64 = (0..self.widths.len())
            .map(|i| self.widths[i] * (storage * (self.p[i] - p0) - expansion * (self.t[i] - t0)))
            .sum();
        2.0 * area_m2 * per_area
    }

    /// The energy the two columns hold beyond the ambient state (J), the enthalpy h_r of
    /// their extra water included.
    #[must_use]
    pub fn stored_energy_j(&self, config: &BlocksConfig, area_m2: f64) -> f64 {
        let t0 = self.ambient.t();
        let heat: f64 = (0..self.widths.len())
            .map(|i| self.widths[i] * config.heat_capacity_j_m3k * (self.t[i] - t0))
            .sum();
        2.0 * area_m2 * heat + self.ambient.h() * self.stored_mass_kg(config, area_m2)
    }

    /// The exchanges whose Newton iterations on the band ran out before converging.
    #[must_use]
    pub fn unsettled_exchanges(&self) -> u64 {
        self.unsettled
    }

    /// Mass (kg) and energy (J) that left through the columns' far ends.
    #[must_use]
    pub fn far_end(&self) -> (f64, f64) {
        (self.far_mass_kg, self.far_energy_j)
    }

    /// Mass storage per pascal, ρ_r·φ_b·(β_f + β_b), and per kelvin, ρ_r·φ_b·α_f
    /// (kg/(m³·Pa), kg/(m³·K)).
    fn storage(&self, config: &BlocksConfig) -> (f64, f64) {
        let a = &self.ambient;
        let (kappa, alpha) = (a.kappa_t().unwrap_or(0.0), a.alpha_v().unwrap_or(0.0));
        let rho_phi = a.rho() * config.porosity;
        (
            rho_phi * (kappa + config.compressibility_per_pa),
            rho_phi * alpha,
        )
    }

    /// Advances both columns by `tau_s` with the band's water and grains, through faces
    /// of `area_m2` each (L·h), and applies to the band what crossed its faces.
    ///
    /// # Errors
    ///
    /// [`BlocksError`] when a cell's water is not liquid, the band's water cannot be
    /// linearized or take the exchange, or the system is singular; the blocks, the
    /// water and the grains are then left as they were.
    pub fn exchange(
        &mut self,
        config: &BlocksConfig,
        water: &mut PoreWater,
        grains: &mut Grains,
        area_m2: f64,
        tau_s: f64,
    ) -> Result<Exchange, BlocksError> {
        if config.permeability_m2 == 0.0 && config.conductivity_w_mk == 0.0 {
            self.take_nothing(water);
            return Ok(Exchange::default());
        }
        self.solve_exchange(config, water, grains, area_m2, tau_s)
    }

    /// The exchange with blocks that can take nothing, impermeable and adiabatic (the
    /// paper's): every face's conductance is zero, so [`Blocks::solve_exchange`] would
    /// move nothing and leave the band's water, the grains and the cells as they are, its
    /// increments all zeros. All it would change is each face's flux record, a zero with
    /// the sign of the pressure difference across the face (0 · Δp): written here, so that
    /// the blocks are the same bits without the cells' states, the system and its
    /// factorization (about 2 % of a run's time with the paper's blocks).
    fn take_nothing(&mut self, water: &PoreWater) {
        let dp = drops(water.state().p(), &self.p, self.ambient.p());
        self.flux = dp.iter().map(|&dp| 0.0 * dp).collect();
    }

    /// [`Blocks::exchange`] through the columns' linear system.
    fn solve_exchange(
        &mut self,
        config: &BlocksConfig,
        water: &mut PoreWater,
        grains: &mut Grains,
        area_m2: f64,
        tau_s: f64,
    ) -> Result<Exchange, BlocksError> {
        let n = self.widths.len();
        let (p0, t0) = (self.ambient.p(), self.ambient.t());
        let (storage, expansion) = self.storage(config);
        let c_w = self.ambient.cp().unwrap_or(0.0);
        let h_r = self.ambient.h();
        let phi = config.porosity;

        // The cells' mobility ρk/η and conductivity, from their state at the last step.
        let mut mobility = vec![0.0; n];
        let mut conductivity = vec![0.0; n];
        let mut centre = 0.0;
        for i in 0..n {
            centre += 0.5 * self.widths[i];
            let state = liquid(i, centre, self.p[i].max(p0), self.t[i])?;
            let not_liquid = |what: &str| BlocksError::NotLiquid {
                cell: i,
                depth_m: centre,
                p_pa: self.p[i],
                t_k: self.t[i],
                reason: format!("no {what}"),
            };
            if config.permeability_m2 > 0.0 {
                let eta = state.viscosity().ok_or_else(|| not_liquid("viscosity"))?;
                mobility[i] = state.rho() * config.permeability_m2 / eta;
            }
            if config.conductivity_w_mk > 0.0 {
                let lambda_w = state
                    .thermal_conductivity()
                    .ok_or_else(|| not_liquid("thermal conductivity"))?;
                conductivity[i] = config.conductivity_w_mk.powf(1.0 - phi) * lambda_w.powf(phi);
            }
            centre += 0.5 * self.widths[i];
        }
        // Conductances of the faces, band face (0) to far end (n): half-cells in series.
        let conductance = |coef: &[f64], face: usize| -> f64 {
            let half = |i: usize| 0.5 * self.widths[i] / coef[i];
            let resistance = match face {
                0 => half(0),
                f if f == n => half(n - 1),
                f => half(f - 1) + half(f),
            };
            if resistance.is_finite() {
                1.0 / resistance
            } else {
                0.0
            }
        };
        let g: Vec<f64> = (0..=n).map(|f| conductance(&mobility, f)).collect();
        let k: Vec<f64> = (0..=n).map(|f| conductance(&conductivity, f)).collect();

        // The enthalpy beyond h_r each face's water carries (J/kg), upwind by the last
        // step's flux: across the band's face always, between cells with advection.
        let band = *water.state();
        let h_face = if self.flux[0] >= 0.0 {
            band.h()
        } else {
            h_r + c_w * (self.t[0] - t0)
        };
        let excess: Vec<f64> = (0..=n)
            .map(|f| match f {
                0 => h_face - h_r,
                _ if !config.advection => 0.0,
                f => {
                    let upwind = if self.flux[f] >= 0.0 {
                        self.t[f - 1]
                    } else if f < n {
                        self.t[f]
                    } else {
                        t0
                    };
                    c_w * (upwind - t0)
                }
            })
            .collect();

        let share = water.heat_share(grains.mass_kg, grains.heat_capacity_j_kgk);
        let both = 2.0 * area_m2 * tau_s;
        let size = 2 * (n + 1);
        // The differences across each face before the step.
        let dp = drops(band.p(), &self.p, p0);
        let dt = drops(band.t(), &self.t, t0);
        let pattern = match &self.pattern {
            Some(p) => p.clone(),
            None => {
                let built = Pattern::new(n)?;
                self.pattern = Some(built.clone());
                built
            }
        };

        // The system, in the increments (δp, δT) of node 0 (the band) and of nodes 1..=n
        // (the cells) over the step, each row scaled by its largest coefficient: then a
        // row holds to round-off of its own terms, however unlike the rows' scales are,
        // and what leaves one node enters the next to round-off of the exchange. The
        // band's rows hold its response linearized at `response`, plus `offset`.
        let (gm, kq) = (both * g[0], both * k[0]);
        let solve = |response: &Response, offset: (f64, f64)| -> Result<Vec<f64>, BlocksError> {
            let mut values = Vec::with_capacity(12 * (n + 1));
            let mut rhs = faer::Mat::<f64>::zeros(size, 1);
            let mut push = |row: usize, coefficients: &[f64], right: f64| {
                let scale = coefficients.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
                let scale = if scale > 0.0 { 1.0 / scale } else { 1.0 };
                values.extend(coefficients.iter().map(|c| c * scale));
                rhs[(row, 0)] = right * scale;
            };
            // The band's rows: its (p, T) move by its response to the mass
            // both·g₀·(p₀ − p₁) and the heat both·k₀·(T₀ − T₁) that leave it.
            for (row, per_kg, per_j, extra) in [
                (0, response.dp_dm, response.dp_dq, offset.0),
                (1, response.dt_dm, response.dt_dq, offset.1),
            ] {
                let diagonal = |col: usize| f64::from(u8::from(row == col));
                // Columns p0, T0, p1, T1.
                push(
                    row,
                    &[
                        diagonal(0) - per_kg * gm,
                        diagonal(1) - per_j * kq,
                        per_kg * gm,
                        per_j * kq,
                    ],
                    per_kg * gm * dp[0] + per_j * kq * dt[0] + extra,
                );
            }
            for i in 0..n {
                let node = i + 1;
                let (dy, last) = (self.widths[i], i + 1 == n);
                let (gi, go) = (tau_s * g[i], tau_s * g[i + 1]);
                let (ki, ko) = (tau_s * k[i], tau_s * k[i + 1]);
                let (ei, eo) = (excess[i], excess[i + 1]);
                let span = if last { 4 } else { 6 };
                // Mass: storage·Δy·δp − expansion·Δy·δT = τ(F_in − F_out), over columns
                // p₋, T₋, p, T, p₊, T₊ (the last two absent at the far end, held there).
                let mass = [-gi, 0.0, storage * dy + gi + go, -expansion * dy, -go, 0.0];
                push(2 * node, &mass[..span], gi * dp[i] - go * dp[i + 1]);
                // Energy: ρc·Δy·δT = τ(H_in − H_out), H = conduction + F·excess.
                let heat = config.heat_capacity_j_m3k * dy;
                let energy = [
                    -ei * gi,
                    -ki,
                    ei * gi + eo * go,
                    heat + ki + ko,
                    -eo * go,
                    -ko,
                ];
                push(
                    2 * node + 1,
                    &energy[..span],
                    ki * dt[i] - ko * dt[i + 1] + ei * gi * dp[i] - eo * go * dp[i + 1],
                );
            }
            let failed = |reason: String| BlocksError::Solve { reason };
            let matrix =
                SparseColMat::new_from_argsort(pattern.symbolic.clone(), &pattern.argsort, &values)
                    .map_err(|e| failed(format!("{e:?}")))?;
            let lu = Lu::try_new_with_symbolic(pattern.lu.clone(), matrix.rb())
                .map_err(|e| failed(format!("{e:?}")))?;
            lu.solve_in_place(rhs.as_mut());
            let x: Vec<f64> = (0..size).map(|j| rhs[(j, 0)]).collect();
            if x.iter().all(|v| v.is_finite()) {
                Ok(x)
            } else {
                Err(failed("the solution is not finite".to_owned()))
            }
        };
        // The fluxes through the faces over the step, from a solution: the same that the
        // rows of the nodes on either side hold.
        let delta = |x: &[f64], j: usize, which: usize| if j <= n { x[2 * j + which] } else { 0.0 };
        let flux = |x: &[f64], f: usize| g[f] * (dp[f] + (delta(x, f, 0) - delta(x, f + 1, 0)));
        let conduction =
            |x: &[f64], f: usize| k[f] * (dt[f] + (delta(x, f, 1) - delta(x, f + 1, 1)));
        let crossing = |x: &[f64]| {
            let (flux0, heat0) = (flux(x, 0), conduction(x, 0));
            Exchange {
                mass_kg: both * flux0,
                enthalpy_j: both * flux0 * h_face,
                heat_j: both * heat0,
            }
        };
        let apply = |exchange: &Exchange, water: &mut PoreWater| {
            let to_water = share * exchange.heat_j;
            water.exchange(-exchange.mass_kg, -(exchange.enthalpy_j + to_water))
        };

        // Newton on the band's node: linearized at the state the last iterate leaves it
        // in, until the state the linear system predicts is the one the flash finds (the
        // cells are linear: only the band's water is not). Nothing can cross when both
        // faces are shut: the response is then not needed (and not asked of the steam
        // tables).
        let shut = g[0] == 0.0 && k[0] == 0.0;
        let mut trial = water.clone();
        let mut response = if shut {
            Response::default()
        } else {
            respond(water, h_face, share)?
        };
        let mut offset = (0.0, 0.0);
        let mut x = solve(&response, offset)?;
        let mut exchange = crossing(&x);
        for iteration in 1.. {
            trial.clone_from(water);
            apply(&exchange, &mut trial)?;
            let state = trial.state();
            let (miss_p, miss_t) = (state.p() - (band.p() + x[0]), state.t() - (band.t() + x[1]));
            let settled = miss_p.abs() <= 1e-10 * state.p() + 1e-6 * x[0].abs()
                && miss_t.abs() <= 1e-12 * state.t() + 1e-6 * x[1].abs();
            if shut || settled {
                break;
            }
            if iteration == MAX_NEWTON {
                self.unsettled += 1;
                break;
            }
            // Linearized at the trial state: p′ = P(Δₖ) + J(Δ − Δₖ).
            response = respond(&trial, h_face, share)?;
            let leaving = (exchange.mass_kg, exchange.heat_j);
            offset = (
                state.p() - band.p() - (response.dp_dm * leaving.0 + response.dp_dq * leaving.1),
                state.t() - band.t() - (response.dt_dm * leaving.0 + response.dt_dq * leaving.1),
            );
            x = solve(&response, offset)?;
            exchange = crossing(&x);
        }
        *water = trial;
        let to_water = share * exchange.heat_j;
        grains.temperature_k -=
            (exchange.heat_j - to_water) / (grains.mass_kg * grains.heat_capacity_j_kgk);

        let far = flux(&x, n);
        self.far_mass_kg += both * far;
        self.far_energy_j += both * (conduction(&x, n) + far * (h_r + excess[n]));
        for f in 0..=n {
            self.flux[f] = flux(&x, f);
        }
        for i in 0..n {
            self.p[i] += delta(&x, i + 1, 0);
            self.t[i] += delta(&x, i + 1, 1);
        }
        self.drained_kg += exchange.mass_kg;
        self.conducted_j += exchange.heat_j;
        Ok(exchange)
    }
}

impl Pattern {
    /// The pattern of a column of `n` cells: node j's rows reach nodes j−1, j, j+1, both
    /// unknowns each, in the order `exchange` writes the values.
    fn new(n: usize) -> Result<Self, BlocksError> {
        let size = 2 * (n + 1);
        let mut pairs = Vec::with_capacity(12 * (n + 1));
        for row in 0..2 {
            for col in 0..4 {
                pairs.push(Pair::new(row, col));
            }
        }
        for node in 1..=n {
            let last = node == n;
            for row in [2 * node, 2 * node + 1] {
                let span = if last { 4 } else { 6 };
                for col in 2 * node - 2..2 * node - 2 + span {
                    pairs.push(Pair::new(row, col));
                }
            }
        }
        let solve = |e: String| BlocksError::Solve { reason: e };
        let (symbolic, argsort) = SymbolicSparseColMat::try_new_from_indices(size, size, &pairs)
            .map_err(|e| solve(format!("{e:?}")))?;
        let lu = SymbolicLu::try_new(symbolic.rb()).map_err(|e| solve(format!("{e:?}")))?;
        Ok(Self {
            symbolic,
            argsort,
            lu,
        })
    }
}

/// The band's water's (dp, dT) per kilogram leaving with enthalpy `h_face` and per joule
/// of heat conducted out of the band (of which the water gives `share`), at fixed pore
/// volume: one-sided differences of the flash.
fn respond(water: &PoreWater, h_face: f64, share: f64) -> Result<Response, BlocksError> {
    let state = water.state();
    let (m, u_total, volume) = (
        water.mass_kg(),
        water.internal_energy_j(),
        water.volume_m3(),
    );
    let flash = |mass: f64, energy: f64| -> Result<State, BlocksError> {
        let (u, v) = (energy / mass, volume / mass);
        State::from_uv_warm(u, v, state).map_err(|source| {
            BlocksError::Water(WaterError::Flash {
                u_j_kg: u,
                v_m3_kg: v,
                source,
            })
        })
    };
    // A millionth of the mass; the heat of a millikelvin.
    let dm = 1e-6 * m;
    let dq = 1e-3 * m * state.cv();
    let less = flash(m - dm, u_total - h_face * dm)?;
    let cooler = flash(m, u_total - share * dq)?;
    Ok(Response {
        dp_dm: (less.p() - state.p()) / dm,
        dt_dm: (less.t() - state.t()) / dm,
        dp_dq: (cooler.p() - state.p()) / dq,
        dt_dq: (cooler.t() - state.t()) / dq,
    })
}

/// The liquid water at (p, t) of cell `cell` (its centre `depth` from the band).
/// The difference across each face, band's face (0) to far end (`cells.len()`), of a
/// quantity that is `band` in the band, `cells` in the cells and `far` beyond the last.
fn drops(band: f64, cells: &[f64], far: f64) -> Vec<f64> {
    let n = cells.len();
    let node = |j: usize| match j {
        0 => band,
        j if j <= n => cells[j - 1],
        _ => far,
    };
    (0..=n).map(|f| node(f) - node(f + 1)).collect()
}

fn liquid(cell: usize, depth_m: f64, p_pa: f64, t_k: f64) -> Result<State, BlocksError> {
    let refuse = |reason: String| BlocksError::NotLiquid {
        cell,
        depth_m,
        p_pa,
        t_k,
        reason,
    };
    let state = State::from_pt(p_pa, t_k).map_err(|e| refuse(e.to_string()))?;
    if state.region() == iapws97::Region::One {
        Ok(state)
    } else {
        Err(refuse(format!("IF97 region {}", state.region().number())))
    }
}

#[cfg(test)]
mod tests {
    use super::{Blocks, Grains};
    use crate::config::BlocksConfig;
    use crate::water::PoreWater;

    /// Blocks that can take nothing skip the columns' system: against the system solved
    /// (`solve_exchange`, the path every other blocks' exchange takes), every bit of the
    /// blocks (their serialized form, which spells a zero's sign), the water and the
    /// grains is the same, with the band's water cavitated (its pressure below the cells',
    /// so that the first face's flux is −0), pressurized, and at the cells' pressure.
    #[test]
    fn blocks_that_take_nothing_are_the_solved_exchanges_bits() {
        let (p0, t0) = (1e5, 293.15);
        let config = BlocksConfig::default();
        assert!(config.permeability_m2 == 0.0 && config.conductivity_w_mk == 0.0);
        for (heat_j, volume_m3) in [(1e-3, 1.3e-6), (5e-2, 1e-6), (0.0, 1e-6)] {
            let mut water = PoreWater::close(1e-6, p0, t0).expect("water");
            if heat_j > 0.0 || volume_m3 != 1e-6 {
                water
                    .advance(heat_j, volume_m3)
                    .expect("the band's water moves");
            }
            let grains = Grains {
                mass_kg: 1e-3,
                heat_capacity_j_kgk: 800.0,
                temperature_k: 300.0,
            };
            let blocks = Blocks::new(&config, p0, t0).expect("blocks");
            let (mut skipped, mut solved) = (
                (blocks.clone(), water.clone(), grains),
                (blocks, water, grains),
            );
            for _ in 0..3 {
                let (b, w, g) = &mut skipped;
                b.exchange(&config, w, g, 1e-5, 1e-5).expect("skipped");
                let (b, w, g) = &mut solved;
                b.solve_exchange(&config, w, g, 1e-5, 1e-5).expect("solved");
            }
            let json = |b: &Blocks, w: &PoreWater| {
                (
                    serde_json::to_string(b).unwrap(),
                    serde_json::to_string(w).unwrap(),
                )
            };
            let state = solved.1.state();
            let context = format!("water at {} Pa, {} K", state.p(), state.t());
            assert_eq!(
                json(&skipped.0, &skipped.1),
                json(&solved.0, &solved.1),
                "{context}"
            );
            assert_eq!(
                skipped.2.temperature_k.to_bits(),
                solved.2.temperature_k.to_bits(),
                "{context}"
            );
        }
    }
}
