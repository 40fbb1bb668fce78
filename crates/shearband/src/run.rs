//! The protocol of a run (DESIGN.md, Protocol), one step at a time: deposit the grains
//! under gravity with the upper block held above them, lower the block and ramp its
//! weight to the load, close the water, tilt gravity, shear until the block runs away or
//! the time is up; every step after the close, the engine's heat and pore volume go to
//! the water and its excess pressure comes back.

use std::fmt::Write as _;

use dem_core::{BodyKind, DemError, Params, State, StepInput, StepReport, UpperDrive, step};
use polyclip::Vec2;
use serde::{Deserialize, Serialize};

use crate::blocks::{Blocks, BlocksError};
use crate::config::{Closing, Config, ConfigErrors, Preparation};
use crate::packing::{self, PackingError};
use crate::water::{Grains, PoreWater, WaterError};

/// The phases of a run, in order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Phase {
    /// The grains fall under gravity at zero slope; the upper block is held above them.
    Deposit,
    /// The block is lowered onto the grains (its x held), its weight ramped to the load,
    /// and the band
    /// left to come to rest under it.
    Load,
    /// Gravity turns to the slope, at the configured rate.
    Tilt,
    /// At the slope, until the block runs away or the time is up.
    Shear,
}

impl Phase {
    /// The phase's name in the time series.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Deposit => "deposit",
            Self::Load => "load",
            Self::Tilt => "tilt",
            Self::Shear => "shear",
        }
    }
}

/// What can stop a run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The configuration is invalid.
    #[error("invalid configuration:\n{0}")]
    Config(#[from] ConfigErrors),
    /// The packing could not be built.
    #[error("the packing: {0}")]
    Packing(#[from] PackingError),
    /// The engine refused the setup or a step.
    #[error("step {step} (t = {t_s} s): {source}")]
    Engine {
        /// The step.
        step: u64,
        /// The time (s).
        t_s: f64,
        /// The engine's error.
        source: DemError,
    },
    /// The water could not follow.
    #[error("step {step} (t = {t_s} s): the pore water: {source}")]
    Water {
        /// The step.
        step: u64,
        /// The time (s).
        t_s: f64,
        /// The water's error.
        source: WaterError,
    },
    /// The blocks' columns could not follow.
    #[error("step {step} (t = {t_s} s): the blocks: {source}")]
    Blocks {
        /// The step.
        step: u64,
        /// The time (s).
        t_s: f64,
        /// The blocks' error.
        source: BlocksError,
    },
    /// The ledger's residual left its bound: the integration is no longer to be trusted.
    #[error(
        "step {step} (t = {t_s} s): the energy ledger's residual {residual_j:e} J exceeds \
         its bound {bound_j:e} J (1e-3 of Σ|W| = {work_j:e} J plus a floor)"
    )]
    Ledger {
        /// The step.
        step: u64,
        /// The time (s).
        t_s: f64,
        /// The residual (J).
        residual_j: f64,
        /// Its bound (J).
        bound_j: f64,
        /// Σ|W| (J).
        work_j: f64,
    },
    /// A branch asked for a change it may not make.
    #[error("a branch may not change {what}")]
    Branch {
        /// What it tried to change.
        what: String,
    },
    /// A run cannot be carried on from this one ([`Run::follow`]).
    #[error("a run cannot follow this one: {why}")]
    Follow {
        /// Why not.
        why: String,
    },
    /// A grain left the band (above the upper block's back or below the lower's).
    #[error("step {step} (t = {t_s} s): grain {grain} left the band at y = {y_m} m")]
    Escaped {
        /// The step.
        step: u64,
        /// The time (s).
        t_s: f64,
        /// The grain.
        grain: usize,
        /// Its height (m).
        y_m: f64,
    },
}

/// A phase's end, as the run logs it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// The time (s).
    pub t_s: f64,
    /// The phase that ended.
    pub phase: Phase,
    /// Why it ended.
    pub reason: String,
}

/// One row of the time series: the run's state after a step (DESIGN.md, Outputs).
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Time since the start (s).
    pub t_s: f64,
    /// The phase.
    pub phase: Phase,
    /// The slope (degrees).
    pub slope_deg: f64,
    /// Contacts per grain (a grain–grain contact counts for both grains).
    pub coordination: f64,
    /// The share of contacts at the Coulomb cap.
    pub sliding_fraction: f64,
    /// The upper block's position (m) and velocity (m/s), x along the slope, unwrapped.
    pub block_x_m: f64,
    /// See `block_x_m`.
    pub block_y_m: f64,
    /// See `block_x_m`.
    pub block_vx_m_s: f64,
    /// See `block_x_m`.
    pub block_vy_m_s: f64,
    /// The block's acceleration along the slope over the last step (m/s²).
    pub block_ax_m_s2: f64,
    /// The tangential force of the grains on the block over L·h (Pa), resisting the
    /// slide when positive.
    pub shear_stress_pa: f64,
    /// The normal force of the grains on the block over L·h (Pa): the effective stress.
    pub normal_stress_eff_pa: f64,
    /// τ/σ′, `None` when σ′ ≤ 0.
    pub friction_apparent: Option<f64>,
    /// The water's pressure (Pa), temperature (K), specific volume (m³/kg), internal
    /// energy (J/kg), quality (`None` single-phase) and IF97 region; p0, T0 and region 1
    /// while drained.
    pub p_pa: f64,
    /// See `p_pa`.
    pub t_k: f64,
    /// The grains' temperature (K).
    pub t_grain_k: f64,
    /// See `p_pa`; `None` while drained.
    pub v_m3_kg: Option<f64>,
    /// See `p_pa`; `None` while drained.
    pub u_j_kg: Option<f64>,
    /// See `p_pa`.
    pub quality: Option<f64>,
    /// See `p_pa`.
    pub region: u8,
    /// The water's mass (kg), `None` while drained.
    pub water_mass_kg: Option<f64>,
    /// The pore volume h·(pore area) (m³).
    pub pore_volume_m3: f64,
    /// The pore area over the band's area (pores plus grains).
    pub porosity: f64,
    /// The heat of the contacts since the water closed (J), and the water's share.
    pub heat_total_j: f64,
    /// See `heat_total_j`.
    pub heat_water_j: f64,
    /// Ledger terms since the start (J).
    pub e_kinetic_j: f64,
    /// See `e_kinetic_j`.
    pub e_spring_j: f64,
    /// See `e_kinetic_j`.
    pub w_gravity_j: f64,
    /// See `e_kinetic_j`.
    pub w_normal_j: f64,
    /// See `e_kinetic_j`.
    pub w_pressure_j: f64,
    /// See `e_kinetic_j`.
    pub w_load_j: f64,
    /// See `e_kinetic_j`.
    pub ledger_residual_j: f64,
    /// Water mass from the band into the blocks since the close (kg; both faces,
    /// negative when they feed it), and the heat conducted into them (J).
    pub water_drained_kg: f64,
    /// See `water_drained_kg`.
    pub heat_conducted_j: f64,
}

/// A run in progress: everything the next step reads (saved whole in a checkpoint).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Run {
    config: Config,
    params: Params,
    /// Saved as the engine's own checkpoint, whose restore checks it and rebuilds what
    /// it derives.
    #[serde(with = "engine_checkpoint")]
    state: State,
    phase: Phase,
    phase_start_s: f64,
    /// The normal load σ·L·h (N).
    load_n: f64,
    slope_rad: f64,
    water: Option<PoreWater>,
    /// The blocks' columns, from the close of the water.
    blocks: Option<Blocks>,
    /// Time and steps since the blocks' last exchange (s).
    blocks_pending_s: f64,
    /// See `blocks_pending_s`.
    blocks_pending_steps: u64,
    grains: Grains,
    heat_total_j: f64,
    heat_water_j: f64,
    /// The grains' contact force on the upper block over the last step (N).
    last_force_n: Vec2,
    block_ax_m_s2: f64,
    tilt_start_s: Option<f64>,
    runaway_s: Option<f64>,
    /// The settling of the current deposit or loading phase, from its first step.
    settling: Option<Settling>,
    finished: bool,
    events: Vec<Event>,
    warnings: Vec<String>,
    grain_area_m2: f64,
    /// The pore space's drained compressibility measured at the end of loading (1/Pa).
    beta_n_per_pa: Option<f64>,
    /// The band's undrained pressurization measured at the end of loading (Pa/K).
    lambda_static_pa_k: Option<f64>,
    /// The least-squares line p(T) over the first single-phase stretch after the tilt.
    pressurization: Pressurization,
}

/// The pressurization Λ = dp/dT measured while the band shears: a least-squares line
/// through the water's (T, p) at every step from the tilt (or the close, if later) until
/// the water first turns two-phase or the run ends, accumulated in Welford's form (no
/// cancellation however small the temperature's rise).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Pressurization {
    n: u64,
    mean_t: f64,
    mean_p: f64,
    /// Σ (T − mean T)².
    stt: f64,
    /// Σ (T − mean T)(p − mean p).
    stp: f64,
    /// The water has been two-phase: the stretch is over.
    ended: bool,
}

impl Pressurization {
    fn add(&mut self, t: f64, p: f64) {
        self.n += 1;
        let n = self.n as f64;
        let dt = t - self.mean_t;
        self.mean_t += dt / n;
        self.mean_p += (p - self.mean_p) / n;
        self.stt += dt * (t - self.mean_t);
        self.stp += dt * (p - self.mean_p);
    }

    /// The slope (Pa/K), from at least three states with a temperature that moved.
    fn slope(&self) -> Option<f64> {
        (self.n >= 3 && self.stt > 0.0).then(|| self.stp / self.stt)
    }
}

/// The loading's settling criterion, for its phases and for the copies of the band the
/// run measures on: from `start_s`, the kinetic energy per grain below
/// `loading.settle_kinetic_J_per_grain` at every step for a window of √(2d/g), the time a
/// grain takes to fall a cell size (about the loaded block's bounce period, so that a
/// turning point of a bounce, where the energy passes zero, does not count), after at
/// least `minimum_s`; given up after `loading.settle_max_s`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Settling {
    start_s: f64,
    minimum_s: f64,
    window_s: f64,
    max_s: f64,
    threshold_j: f64,
    /// Since when the kinetic energy has stayed below the threshold.
    quiet_since_s: Option<f64>,
}

/// What [`Settling::observe`] found.
enum Settled {
    No,
    Yes,
    TimedOut { kinetic_j: f64 },
}

impl Settling {
    fn new(config: &Config, start_s: f64, minimum_s: f64) -> Self {
        let loading = &config.loading;
        Self {
            start_s,
            minimum_s,
            window_s: fall_s(config),
            max_s: loading.settle_max_s,
            threshold_j: loading.settle_kinetic_j_per_grain,
            quiet_since_s: None,
        }
    }

    /// Takes in a step ending at `now` with `kinetic_j` per grain. The quiet stretch
    /// starts after `start_s`, so a window of it also lies after the start.
    fn observe(&mut self, now: f64, kinetic_j: f64) -> Settled {
        if kinetic_j >= self.threshold_j {
            self.quiet_since_s = None;
        } else if self.quiet_since_s.is_none() {
            self.quiet_since_s = Some(now);
        }
        let elapsed = now - self.start_s;
        if elapsed < self.minimum_s {
            Settled::No
        } else if self.quiet_since_s.is_some_and(|t| now - t >= self.window_s) {
            Settled::Yes
        } else if elapsed >= self.max_s {
            Settled::TimedOut { kinetic_j }
        } else {
            Settled::No
        }
    }
}

/// The time a grain takes to fall a cell size from rest, √(2d/g) (s).
fn fall_s(config: &Config) -> f64 {
    (2.0 * config.packing.cell_size_m / config.loading.gravity_m_s2).sqrt()
}

/// The kinetic energy per grain of a copy of the loaded band, its block's included.
fn copy_kinetic_per_grain(state: &State) -> f64 {
    let n = state.grain_count().max(1) as f64;
    (state.grain_kinetic_energy() + state.upper_block().kinetic_energy()) / n
}

impl Run {
    /// Validates `config`, builds the packing and the engine's state.
    ///
    /// # Errors
    ///
    /// [`RunError::Config`] with every invalid field, [`RunError::Packing`], or
    /// [`RunError::Engine`] when the engine refuses the setup (a time step above the
    /// packing's stability bound among them).
    pub fn new(config: &Config) -> Result<Self, RunError> {
        config.validate()?;
        let mut params = config.engine_params();
        let built = packing::build(&config.tessellation_config(), config.packing.shrink)?;
        let mut setup = built.setup;
        let load_n = config.loading.load_pa * setup.period_m * config.packing.thickness_m;
        setup.upper_mass_kg = load_n / config.loading.gravity_m_s2;
        let grain_area_m2: f64 = setup.grains.iter().map(polyclip::ConvexPolygon::area).sum();
        let grain_mass_kg =
            config.material.density_kg_m3 * config.packing.thickness_m * grain_area_m2;
        if config.packing.preparation == Preparation::Dense {
            params.friction = 0.0;
        }
        params.global_damping_per_s = config.loading.settle_damping_per_s;
        let state = State::new(&params, setup).map_err(|source| RunError::Engine {
            step: 0,
            t_s: 0.0,
            source,
        })?;
        let mut warnings = Vec::new();
        let stability = dem_core::a_priori_stability(&params, &state);
        if stability.warns() {
            warnings.push(format!(
                "ω·dt reaches {:.3} at grain {}, above half the limit {}",
                stability.omega_dt_max, stability.grain, stability.limit
            ));
        }
        Ok(Self {
            config: config.clone(),
            params,
            state,
            phase: Phase::Deposit,
            phase_start_s: 0.0,
            load_n,
            slope_rad: 0.0,
            water: None,
            blocks: None,
            blocks_pending_s: 0.0,
            blocks_pending_steps: 0,
            grains: Grains {
                mass_kg: grain_mass_kg,
                heat_capacity_j_kgk: config.material.grain_heat_capacity_j_kgk,
                temperature_k: config.water.t0_k,
            },
            heat_total_j: 0.0,
            heat_water_j: 0.0,
            last_force_n: Vec2::ZERO,
            block_ax_m_s2: 0.0,
            tilt_start_s: None,
            runaway_s: None,
            settling: None,
            finished: false,
            events: Vec::new(),
            warnings,
            grain_area_m2,
            beta_n_per_pa: None,
            lambda_static_pa_k: None,
            pressurization: Pressurization::default(),
        })
    }

    /// The engine's state.
    #[must_use]
    pub fn state(&self) -> &State {
        &self.state
    }

    /// The simulated time since the tilt started (s), `None` before it.
    #[must_use]
    pub fn time_since_tilt_s(&self) -> Option<f64> {
        Some(self.state.time_s() - self.tilt_start_s?)
    }

    /// The configuration as run.
    #[must_use]
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// A new run branched from this one's state with `config`, which may differ from
    /// this run's only in `[water]`, `loading.slope_deg`, `loading.tilt_rate_deg_s`,
    /// `[time]` and `[output]` (issue 5). A slope at or below the current one holds the
    /// slope where it is (the branch's configuration then records it); a steeper one is
    /// tilted to at the new rate. Once tilting, `t_max_s` and the runaway time count from
    /// the branch. The water closes now if its condition is already met; a water already
    /// closed keeps its mass and its p0 and T0.
    ///
    /// # Errors
    ///
    /// [`RunError::Config`] for an invalid configuration, [`RunError::Branch`] naming a
    /// forbidden change, [`RunError::Engine`] when the new time step is unstable.
    pub fn branch(&self, config: &Config) -> Result<Self, RunError> {
        config.validate()?;
        let mut same = config.clone();
        same.loading.slope_deg = self.config.loading.slope_deg;
        same.loading.tilt_rate_deg_s = self.config.loading.tilt_rate_deg_s;
        let mut changed = Vec::new();
        if same.packing != self.config.packing {
            changed.push("[packing]");
        }
        if same.material != self.config.material {
            changed.push("[material]");
        }
        if same.loading != self.config.loading {
            changed.push("[loading] beyond slope_deg and tilt_rate_deg_s");
        }
        if let Some(blocks) = &self.blocks {
            if !blocks.same_grid(&config.blocks) {
                changed
                    .push("the blocks' cells (depth_m, first_cell_m, growth) once they hold water");
            }
        }
        if !changed.is_empty() {
            return Err(RunError::Branch {
                what: changed.join(", "),
            });
        }
        let mut run = self.clone();
        let now = run.state.time_s();
        let current = run.slope_rad.to_degrees();
        run.config = config.clone();
        run.params.dt_s = config.time.dt_s;
        run.params.integrator = config.time.integrator;
        run.params.pore_force = config.water.pore_force;
        let stability = dem_core::contact_stability(&run.params, &run.state);
        stability
            .check(&run.params)
            .map_err(|source| RunError::Engine {
                step: run.state.steps(),
                t_s: now,
                source,
            })?;
        run.finished = false;
        run.runaway_s = None;
        run.events.push(Event {
            t_s: now,
            phase: run.phase,
            reason: format!("branched at step {}", run.state.steps()),
        });
        if run.phase >= Phase::Tilt {
            if config.loading.slope_deg <= current {
                // Held where it is: the parent's own figure when it had reached its target
                // (the angle went through radians).
                let target = self.config.loading.slope_deg;
                run.config.loading.slope_deg = if (current - target).abs() < 1e-9 {
                    target
                } else {
                    current
                };
                run.phase = Phase::Shear;
            } else {
                run.phase = Phase::Tilt;
            }
            run.tilt_start_s = Some(now);
            run.phase_start_s = now;
            let close = match config.water.close {
                Closing::BeforeTilt => true,
                Closing::AfterTilt => run.phase == Phase::Shear,
            };
            if close && run.water.is_none() {
                run.close_water()?;
            }
        }
        Ok(run)
    }

    /// This run, at the first instant of its tilt, carried on as a run of `config`: the
    /// same bits as a run of `config` from the start would have now, when the two
    /// configurations agree on [`Config::until_tilt`]. What differs is first read from
    /// here on, except the water's closing at this instant: it is closed now if `config`
    /// closes it before the tilt, and opened again otherwise (the closing sets only the
    /// water, the blocks and their counters, which stay at zero while it is open). So a
    /// study settles a band once for all the runs that differ only in the tilt's
    /// conditions, the heating or the blocks.
    ///
    /// # Errors
    ///
    /// [`RunError::Follow`] if the run is not at its tilt's first instant or the
    /// configurations differ before it, [`RunError::Config`] for an invalid `config`, or
    /// the closing's failure.
    pub fn follow(&self, config: &Config) -> Result<Self, RunError> {
        config.validate()?;
        let now = self.state.time_s();
        if self.phase != Phase::Tilt || self.tilt_start_s != Some(now) {
            return Err(RunError::Follow {
                why: format!(
                    "it is not at its tilt's first instant ({} at t = {now} s)",
                    self.phase.name()
                ),
            });
        }
        if config.until_tilt() != self.config.until_tilt() {
            return Err(RunError::Follow {
                why: "the configurations differ before the tilt".to_owned(),
            });
        }
        let mut run = self.clone();
        run.config = config.clone();
        match (config.water.close, run.water.is_some()) {
            (Closing::BeforeTilt, false) => run.close_water()?,
            (Closing::AfterTilt, true) => {
                run.water = None;
                run.blocks = None;
                run.blocks_pending_s = 0.0;
                run.blocks_pending_steps = 0;
            }
            _ => {}
        }
        Ok(run)
    }

    /// Puts `config` in place of the run's own, before its tilt, where the two agree on
    /// [`Config::until_tilt`]: the run is then what a run of `config` would be (a
    /// follower's copy of its leader's checkpoints).
    pub(crate) fn relabel(&mut self, config: &Config) {
        debug_assert!(self.phase < Phase::Tilt && config.until_tilt() == self.config.until_tilt());
        self.config = config.clone();
    }

    /// The blocks' columns, once the water has closed.
    #[must_use]
    pub fn blocks(&self) -> Option<&Blocks> {
        self.blocks.as_ref()
    }

    /// The grains' thermal state.
    #[must_use]
    pub fn grains(&self) -> &Grains {
        &self.grains
    }

    /// The current slope (degrees).
    #[must_use]
    pub fn slope_deg(&self) -> f64 {
        self.slope_rad.to_degrees()
    }

    /// The current phase.
    #[must_use]
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The pore water, once closed.
    #[must_use]
    pub fn water(&self) -> Option<&PoreWater> {
        self.water.as_ref()
    }

    /// The phases' ends so far.
    #[must_use]
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Warnings so far (a settling phase cut off by its cap, a time step near the
    /// stability limit).
    #[must_use]
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// Whether the run has ended (runaway or the time is up).
    #[must_use]
    pub fn is_finished(&self) -> bool {
        self.finished
    }

    /// The time from the start of the tilt to the runaway (s), if the block ran away.
    #[must_use]
    pub fn runaway_after_tilt_s(&self) -> Option<f64> {
        Some(self.runaway_s? - self.tilt_start_s?)
    }

    /// The pore space's drained compressibility β_n = −ΔV/(V·Δσ) (1/Pa), measured at
    /// the end of loading (`None` before, or when `loading.compressibility_step_rel` is 0).
    #[must_use]
    pub fn beta_n_per_pa(&self) -> Option<f64> {
        self.beta_n_per_pa
    }

    /// The band's undrained pressurization Λ_static = Δp/ΔT (Pa/K), measured at the end
    /// of loading on a copy of the band whose closed water was warmed by
    /// `loading.heating_step_K` and settled under the load (`None` before, when the step
    /// is 0, or when the copy did not settle).
    #[must_use]
    pub fn lambda_static_pa_k(&self) -> Option<f64> {
        self.lambda_static_pa_k
    }

    /// The slope Λ = dp/dT (Pa/K) of a least-squares line through the water's (T, p) at
    /// every step of the first single-phase stretch of the shearing (from the tilt, or the
    /// close if later, until the water first turns two-phase or the run ends); `None`
    /// unheated (the slope would be the water's adiabat, not its heating), before three
    /// such steps, or if the temperature did not move.
    #[must_use]
    pub fn lambda_measured_pa_k(&self) -> Option<f64> {
        if !self.config.water.heating {
            return None;
        }
        self.pressurization.slope()
    }

    /// Measures β_n on a copy of the loaded band: its load raised by
    /// `compressibility_step_rel` at p0 (drained), the block's x held, settled as the
    /// loading is (the same damping, threshold, window and cap); β_n is the pore volume's
    /// relative decrease over the stress step. The run itself is untouched. A copy not
    /// settled by `settle_max_s` gives no value but the reason (its volume would be a
    /// snapshot of a bounce, not a compressibility).
    fn measure_compressibility(&self) -> Result<Result<f64, String>, RunError> {
        let step_rel = self.config.loading.compressibility_step_rel;
        let loading = &self.config.loading;
        let mut state = self.state.clone();
        let params = self.params.clone();
        let input = StepInput {
            excess_pressure_pa: 0.0,
            upper: UpperDrive::Sheared {
                velocity_x_m_s: 0.0,
                normal_load_n: -(1.0 + step_rel) * self.load_n,
            },
        };
        let before = state.pore_area_m2();
        let mut settling = Settling::new(&self.config, state.time_s(), 0.0);
        loop {
            let report = step(&params, &mut state, &input).map_err(|source| RunError::Engine {
                step: self.state.steps(),
                t_s: self.state.time_s(),
                source,
            })?;
            match settling.observe(state.time_s(), copy_kinetic_per_grain(&state)) {
                Settled::No => {}
                Settled::Yes => {
                    let after = report.pore_area_m2;
                    return Ok(Ok((before - after) / (before * step_rel * loading.load_pa)));
                }
                Settled::TimedOut { kinetic_j } => {
                    return Ok(Err(format!(
                        "β_n not measured: the band under the load step had not settled \
                         after {} s (kinetic energy per grain {kinetic_j:.3e} J)",
                        loading.settle_max_s
                    )));
                }
            }
        }
    }

    /// Measures the undrained pressurization on a copy of the loaded band: its water
    /// closed at (p0, T0) and warmed by `heating_step_K` at its volume, then the band
    /// settled under the load with the water following it (undrained, adiabatic) as the
    /// loading settles (the same damping, threshold, window and cap, the block's x held);
    /// Λ_static = (p − p0)/(T − T0) of the water at rest. The grains are not warmed: they
    /// do not expand (λ_n = 0), so their temperature would not change Δp. The run itself
    /// is untouched; a copy not settled gives no value but the reason.
    fn measure_heating(&self) -> Result<Result<f64, String>, RunError> {
        let loading = &self.config.loading;
        let thickness = self.config.packing.thickness_m;
        let (p0, t0) = (self.config.water.p0_pa, self.config.water.t0_k);
        let mut state = self.state.clone();
        let params = self.params.clone();
        let volume = thickness * state.pore_area_m2();
        let water_error = |source| self.water_error(source);
        let mut water = PoreWater::close(volume, p0, t0).map_err(water_error)?;
        let heat = water.mass_kg() * water.state().cv() * loading.heating_step_k;
        water.advance(heat, volume).map_err(water_error)?;
        let mut settling = Settling::new(&self.config, state.time_s(), 0.0);
        loop {
            let input = StepInput {
                excess_pressure_pa: water.excess_pressure_pa(),
                upper: UpperDrive::Sheared {
                    velocity_x_m_s: 0.0,
                    normal_load_n: -self.load_n,
                },
            };
            let report = step(&params, &mut state, &input).map_err(|source| RunError::Engine {
                step: self.state.steps(),
                t_s: self.state.time_s(),
                source,
            })?;
            water
                .advance(0.0, thickness * report.pore_area_m2)
                .map_err(water_error)?;
            match settling.observe(state.time_s(), copy_kinetic_per_grain(&state)) {
                Settled::No => {}
                Settled::Yes => {
                    let w = water.state();
                    return Ok(Ok((w.p() - p0) / (w.t() - t0)));
                }
                Settled::TimedOut { kinetic_j } => {
                    return Ok(Err(format!(
                        "Λ_static not measured: the band with its warmed water had not \
                         settled after {} s (kinetic energy per grain {kinetic_j:.3e} J)",
                        loading.settle_max_s
                    )));
                }
            }
        }
    }

    /// The upper block's drive in the current phase.
    fn drive(&self) -> UpperDrive {
        match self.phase {
            Phase::Deposit => UpperDrive::Driven {
                velocity_m_s: Vec2::ZERO,
            },
            Phase::Load => {
                let elapsed = self.state.time_s() - self.phase_start_s;
                let ramp = self.config.loading.ramp_s;
                let fraction = if ramp > 0.0 {
                    (elapsed / ramp).min(1.0)
                } else {
                    1.0
                };
                // Its x held while it settles onto the band: a free block creeps sideways
                // on the unsheared band for a long time before it rests.
                UpperDrive::Sheared {
                    velocity_x_m_s: 0.0,
                    normal_load_n: -fraction * self.load_n,
                }
            }
            // The block's weight tilts with gravity: σ·cos δ normal, σ·sin δ along.
            Phase::Tilt | Phase::Shear => {
                let (sin, cos) = self.slope_rad.sin_cos();
                UpperDrive::Free {
                    load_n: Vec2::new(sin, -cos) * self.load_n,
                }
            }
        }
    }

    /// The kinetic energy per grain, the settling criterion (the block's included once
    /// it rests on the band).
    fn kinetic_per_grain(&self) -> f64 {
        let n = self.state.grain_count().max(1) as f64;
        let block = if self.phase == Phase::Load {
            self.state.upper_block().kinetic_energy()
        } else {
            0.0
        };
        (self.state.grain_kinetic_energy() + block) / n
    }

    fn end_phase(&mut self, reason: String) {
        self.settling = None;
        self.events.push(Event {
            t_s: self.state.time_s(),
            phase: self.phase,
            reason,
        });
        self.phase_start_s = self.state.time_s();
    }

    /// Closes the water at the current pore volume.
    fn close_water(&mut self) -> Result<(), RunError> {
        let volume = self.config.packing.thickness_m * self.state.pore_area_m2();
        let water = PoreWater::close(volume, self.config.water.p0_pa, self.config.water.t0_k)
            .map_err(|source| self.water_error(source))?;
        let blocks = Blocks::new(
            &self.config.blocks,
            self.config.water.p0_pa,
            self.config.water.t0_k,
        )
        .map_err(|source| self.blocks_error(source))?;
        self.water = Some(water);
        self.blocks = Some(blocks);
        self.blocks_pending_s = 0.0;
        self.blocks_pending_steps = 0;
        Ok(())
    }

    fn blocks_error(&self, source: BlocksError) -> RunError {
        RunError::Blocks {
            step: self.state.steps(),
            t_s: self.state.time_s(),
            source,
        }
    }

    fn water_error(&self, source: WaterError) -> RunError {
        RunError::Water {
            step: self.state.steps(),
            t_s: self.state.time_s(),
            source,
        }
    }

    /// Advances the run by one step, moving on to the next phase when the current one
    /// ends.
    ///
    /// # Errors
    ///
    /// [`RunError`] for anything that stops the run: the engine's refusal or blow-up,
    /// the water's failure, the ledger out of bounds, a grain leaving the band.
    pub fn step(&mut self) -> Result<(), RunError> {
        if self.finished {
            return Ok(());
        }
        let input = StepInput {
            excess_pressure_pa: self
                .water
                .as_ref()
                .map_or(0.0, PoreWater::excess_pressure_pa),
            upper: self.drive(),
        };
        let vx_before = self.state.upper_block().velocity.x;
        let report =
            step(&self.params, &mut self.state, &input).map_err(|source| RunError::Engine {
                step: self.state.steps(),
                t_s: self.state.time_s(),
                source,
            })?;
        self.block_ax_m_s2 = (self.state.upper_block().velocity.x - vx_before) / self.params.dt_s;
        self.couple(&report)?;
        if let (Some(water), true) = (&self.water, self.phase >= Phase::Tilt) {
            let fit = &mut self.pressurization;
            let state = water.state();
            fit.ended |= state.x().is_some();
            if !fit.ended {
                fit.add(state.t(), state.p());
            }
        }
        self.last_force_n = report.upper_contact_force_n;
        self.check()?;
        self.advance_phase()
    }

    /// The water's step: the heat split, the first law, the new pressure.
    fn couple(&mut self, report: &StepReport) -> Result<(), RunError> {
        let Some(water) = self.water.as_mut() else {
            return Ok(());
        };
        // The step's heat is the dissipative forces' work, slightly negative at times (the
        // slip heat absorbs the spring energy a changing stiffness makes): all of it is
        // split, so the books stay exact. Unheated, it is discarded.
        let heat = if self.config.water.heating {
            report.heat_j
        } else {
            0.0
        };
        let to_water = self.grains.split_heat(water, heat);
        let volume = self.config.packing.thickness_m * report.pore_area_m2;
        let result = water.advance(to_water, volume);
        if let Err(source) = result {
            return Err(self.water_error(source));
        }
        self.heat_total_j += heat;
        self.heat_water_j += to_water;
        self.exchange_with_blocks()
    }

    /// Every `blocks.every_steps` steps, the blocks' columns advance over the time since
    /// their last exchange and take from the band what crossed its faces.
    fn exchange_with_blocks(&mut self) -> Result<(), RunError> {
        let (Some(water), Some(blocks)) = (self.water.as_mut(), self.blocks.as_mut()) else {
            return Ok(());
        };
        self.blocks_pending_s += self.params.dt_s;
        self.blocks_pending_steps += 1;
        if self.blocks_pending_steps < self.config.blocks.every_steps {
            return Ok(());
        }
        let area = self.state.period_m() * self.config.packing.thickness_m;
        let unsettled_before = blocks.unsettled_exchanges();
        let result = blocks.exchange(
            &self.config.blocks,
            water,
            &mut self.grains,
            area,
            self.blocks_pending_s,
        );
        self.blocks_pending_s = 0.0;
        self.blocks_pending_steps = 0;
        let first_unsettled = unsettled_before == 0 && blocks.unsettled_exchanges() > 0;
        result.map_err(|source| self.blocks_error(source))?;
        if first_unsettled {
            self.warnings.push(format!(
                "at t = {} s the blocks' exchange ran out of Newton iterations before the \
                 band's predicted and flashed states agreed (its books are exact; its \
                 pressure is off by the last iterate's miss)",
                self.state.time_s()
            ));
        }
        Ok(())
    }

    /// The run's own checks after a step: the ledger within its bound, the grains
    /// between the blocks' backs.
    fn check(&self) -> Result<(), RunError> {
        let ledger = self.state.ledger();
        let residual = self.state.energy_residual();
        let work = ledger.work_scale_j();
        // The floor: a millionth of the load's work over a cell size, so that the first
        // steps, with almost no work done, do not trip the bound.
        let floor = 1e-6 * self.load_n * self.config.packing.cell_size_m;
        let bound = 1e-3 * work + floor;
        if residual.abs() > bound {
            return Err(RunError::Ledger {
                step: self.state.steps(),
                t_s: self.state.time_s(),
                residual_j: residual,
                bound_j: bound,
                work_j: work,
            });
        }
        let setup_height =
            self.config.packing.cell_size_m * (self.config.packing.layers + 2) as f64;
        let top = setup_height + self.state.upper_block().position.y;
        for (i, grain) in self.state.grains().iter().enumerate() {
            let y = grain.position.y;
            if !(0.0 <= y && y <= top) {
                return Err(RunError::Escaped {
                    step: self.state.steps(),
                    t_s: self.state.time_s(),
                    grain: i,
                    y_m: y,
                });
            }
        }
        Ok(())
    }

    /// Moves to the next phase when the current one has ended.
    fn advance_phase(&mut self) -> Result<(), RunError> {
        let now = self.state.time_s();
        let loading = &self.config.loading;
        match self.phase {
            Phase::Deposit | Phase::Load => {
                // A settling phase lasts at least the fall over a cell, √(2d/g) (the
                // grains start at rest, with no kinetic energy to test), and for the
                // loading the ramp.
                let kinetic = self.kinetic_per_grain();
                let fall = fall_s(&self.config);
                let minimum = if self.phase == Phase::Load {
                    fall.max(loading.ramp_s)
                } else {
                    fall
                };
                let (config, start) = (&self.config, self.phase_start_s);
                let settling = self
                    .settling
                    .get_or_insert_with(|| Settling::new(config, start, minimum));
                let settled = match settling.observe(now, kinetic) {
                    Settled::No => return Ok(()),
                    Settled::Yes => true,
                    Settled::TimedOut { .. } => false,
                };
                let reason = if settled {
                    format!(
                        "kinetic energy per grain {kinetic:.3e} J below {:.1e} J",
                        loading.settle_kinetic_j_per_grain
                    )
                } else {
                    let w = format!(
                        "{} not settled after {} s (kinetic energy per grain {kinetic:.3e} J)",
                        self.phase.name(),
                        loading.settle_max_s,
                    );
                    self.warnings.push(w.clone());
                    w
                };
                self.end_phase(reason);
                if self.phase == Phase::Deposit {
                    self.phase = Phase::Load;
                    self.params.friction = self.config.material.friction;
                } else {
                    let sample = self.sample();
                    let last = self.events.len() - 1;
                    let _ = write!(
                        self.events[last].reason,
                        "; {:.3} contacts per grain, porosity {:.4}",
                        sample.coordination, sample.porosity
                    );
                    if self.config.loading.compressibility_step_rel > 0.0 {
                        match self.measure_compressibility()? {
                            Ok(beta) => {
                                self.beta_n_per_pa = Some(beta);
                                let _ = write!(
                                    self.events[last].reason,
                                    "; drained pore compressibility β_n = {beta:.4e} 1/Pa"
                                );
                            }
                            Err(warning) => self.warnings.push(warning),
                        }
                    }
                    if self.config.loading.heating_step_k > 0.0 {
                        match self.measure_heating()? {
                            Ok(lambda) => {
                                self.lambda_static_pa_k = Some(lambda);
                                let _ = write!(
                                    self.events[last].reason,
                                    "; undrained heating Λ_static = {lambda:.4e} Pa/K"
                                );
                            }
                            Err(warning) => self.warnings.push(warning),
                        }
                    }
                    if self.config.water.close == Closing::BeforeTilt {
                        self.close_water()?;
                    }
                    self.phase = Phase::Tilt;
                    self.params.global_damping_per_s = 0.0;
                    self.tilt_start_s = Some(now);
                }
            }
            Phase::Tilt => {
                let target = self.config.slope_rad();
                let rate = self.config.tilt_rate_rad_s();
                self.slope_rad = if rate > 0.0 {
                    (self.slope_rad + rate * self.params.dt_s).min(target)
                } else {
                    target
                };
                self.params.slope_rad = self.slope_rad;
                if self.slope_rad >= target {
                    self.end_phase(format!("slope {:.3}° reached", self.slope_rad.to_degrees()));
                    if self.water.is_none() {
                        self.close_water()?;
                    }
                    self.phase = Phase::Shear;
                }
                self.check_runaway(now);
            }
            Phase::Shear => self.check_runaway(now),
        }
        Ok(())
    }

    /// Ends the run at the block's runaway or when the shearing time is up.
    fn check_runaway(&mut self, now: f64) {
        let speed = self.state.upper_block().velocity.x;
        let since = now - self.tilt_start_s.unwrap_or(now);
        if speed > self.config.time.runaway_speed_m_s {
            self.runaway_s = Some(now);
            self.end_phase(format!("runaway: block speed {speed:.3} m/s"));
            self.finished = true;
        } else if since >= self.config.time.t_max_s {
            self.end_phase(format!("time up after {since:.6} s"));
            self.finished = true;
        }
    }

    /// The time-series row for the state after the last step.
    #[must_use]
    pub fn sample(&self) -> Sample {
        let state = &self.state;
        let params = &self.params;
        let block = state.upper_block();
        let period = state.period_m();
        let area = period * self.config.packing.thickness_m;
        let force = self.last_force_n;
        let (shear, normal) = (-force.x / area, force.y / area);
        let (mut per_grain, mut contacts, mut sliding) = (0usize, 0usize, 0usize);
        for c in state.contacts() {
            contacts += 1;
            let grains = c
                .bodies
                .iter()
                .filter(|&&b| state.bodies()[b].kind == BodyKind::Grain)
                .count();
            per_grain += grains;
            if c.tangential_force_n.abs() >= params.friction * c.elastic_force_n * (1.0 - 1e-9)
                && params.friction > 0.0
            {
                sliding += 1;
            }
        }
        let n = state.grain_count().max(1) as f64;
        let pore = state.pore_area_m2();
        let ledger = state.ledger();
        let (p, t, v, u, x, region, mass) = match &self.water {
            Some(w) => {
                let s = w.state();
                (
                    s.p(),
                    s.t(),
                    Some(s.v()),
                    Some(s.u()),
                    s.x(),
                    s.region().number(),
                    Some(w.mass_kg()),
                )
            }
            None => (
                self.config.water.p0_pa,
                self.config.water.t0_k,
                None,
                None,
                None,
                1,
                None,
            ),
        };
        Sample {
            t_s: state.time_s(),
            phase: self.phase,
            slope_deg: self.slope_rad.to_degrees(),
            coordination: per_grain as f64 / n,
            sliding_fraction: if contacts > 0 {
                sliding as f64 / contacts as f64
            } else {
                0.0
            },
            block_x_m: block.unwrapped_position(period).x,
            block_y_m: block.position.y,
            block_vx_m_s: block.velocity.x,
            block_vy_m_s: block.velocity.y,
            block_ax_m_s2: self.block_ax_m_s2,
            shear_stress_pa: shear,
            normal_stress_eff_pa: normal,
            friction_apparent: (normal > 0.0).then(|| shear / normal),
            p_pa: p,
            t_k: t,
            t_grain_k: self.grains.temperature_k,
            v_m3_kg: v,
            u_j_kg: u,
            quality: x,
            region,
            water_mass_kg: mass,
            pore_volume_m3: pore * self.config.packing.thickness_m,
            porosity: pore / (pore + self.grain_area_m2),
            heat_total_j: self.heat_total_j,
            heat_water_j: self.heat_water_j,
            e_kinetic_j: state.kinetic_energy(),
            e_spring_j: ledger.spring_energy_j,
            w_gravity_j: ledger.gravity_work_j,
            w_normal_j: ledger.normal_work_j,
            w_pressure_j: ledger.pressure_work_j,
            w_load_j: ledger.load_work_j,
            ledger_residual_j: state.energy_residual(),
            water_drained_kg: self.blocks.as_ref().map_or(0.0, Blocks::drained_kg),
            heat_conducted_j: self.blocks.as_ref().map_or(0.0, Blocks::conducted_j),
        }
    }
}

/// The engine's state inside a run's checkpoint, as the engine's own checkpoint bytes.
mod engine_checkpoint {
    use dem_core::State;
    use serde::{Deserialize, Deserializer, Serialize, Serializer, de::Error};

    pub(super) fn serialize<S: Serializer>(
        state: &State,
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        state.to_checkpoint().serialize(serializer)
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(
        deserializer: D,
    ) -> Result<State, D::Error> {
        let bytes = Vec::<u8>::deserialize(deserializer)?;
        State::from_checkpoint(&bytes).map_err(D::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::Pressurization;

    #[test]
    fn the_pressurization_fit_recovers_a_line_through_tiny_rises() {
        // p = 1e5 + 4.51e5·(T − 293.15) sampled over a rise of a micro-kelvin at the
        // steps' own scale: the slope comes back to round-off of the spread, which a
        // naive Σx², (Σx)² fit would lose entirely (293² ≈ 8.6e4 against 1e-12 K²).
        let mut fit = Pressurization::default();
        for i in 0..1000 {
            let t = 293.15 + 1e-9 * f64::from(i);
            fit.add(t, 1e5 + 4.51e5 * (t - 293.15));
        }
        let slope = fit.slope().expect("a slope");
        assert!((slope / 4.51e5 - 1.0).abs() < 1e-4, "{slope}");
        // No temperature change, or too few points: no slope.
        let mut flat = Pressurization::default();
        for _ in 0..5 {
            flat.add(293.15, 1e5);
        }
        assert_eq!(flat.slope(), None);
        let mut two = Pressurization::default();
        two.add(293.15, 1e5);
        two.add(293.16, 1.1e5);
        assert_eq!(two.slope(), None);
    }
}
