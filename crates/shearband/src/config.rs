//! The run configuration: a TOML file in seven sections whose defaults are the paper's
//! Table 1, `section.key=value` overrides, and validation reporting every error at once.
//!
//! The schema, its units in the key names (`fixtures/shearband/paper-table1.toml` holds
//! every key with its default and the reason for each default the paper leaves open):
//!
//! ```toml
//! [packing]   # layers, columns, cell_size_m, jitter, seed, shrink, thickness_m, preparation
//! [material]  # density_kg_m3, young_modulus_Pa, friction, restitution,
//!             # tangential_stiffness_ratio, grain_heat_capacity_J_kgK,
//!             # normal_law, conservative_reference_chord_m,
//!             # tangential_law, sliding_regularization_m_s
//! [water]     # p0_Pa, T0_K, heating, pore_force, close
//! [loading]   # load_Pa, slope_deg, tilt_rate_deg_s, gravity_m_s2, ramp_s,
//!             # settle_kinetic_J_per_grain, settle_max_s, settle_damping_per_s,
//!             # compressibility_step_rel, heating_step_K
//! [time]      # dt_s, integrator, t_max_s, runaway_speed_m_s
//! [output]    # sample_every_steps, frame_every_steps, checkpoint_every_steps,
//!             # checkpoint_every_deg
//! [blocks]    # permeability_m2, porosity, compressibility_per_Pa, conductivity_W_mK,
//!             # heat_capacity_J_m3K, advection, depth_m, first_cell_m, growth,
//!             # every_steps
//! ```
//!
//! A file may omit any section or key (the default is the Table 1 value); an unknown
//! section or key is an error naming it. Angles are in degrees here, the one place they
//! are: [`Config::slope_rad`] and [`Config::tilt_rate_rad_s`] convert them for the rest.
//!
//! # Examples
//!
//! ```
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use shearband::config::Config;
//!
//! let mut config = Config::from_toml_str("[packing]\nlayers = 6\n")?;
//! config.set("water.heating=false")?;
//! config.validate()?;
//! assert_eq!((config.packing.layers, config.water.heating), (6, false));
//! assert_eq!(config.loading.load_pa, 4e6); // Table 1, kept
//! # Ok(())
//! # }
//! ```

use std::fmt;

use serde::{Deserialize, Serialize};

/// Everything a run reads, section by section.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Config {
    /// `[packing]`: the band's grains.
    pub packing: PackingConfig,
    /// `[material]`: the grains' material and contact laws.
    pub material: MaterialConfig,
    /// `[water]`: the pore water.
    pub water: WaterConfig,
    /// `[loading]`: the block's load, gravity, the slope and the settling phases.
    pub loading: LoadingConfig,
    /// `[time]`: the time step, integrator and the end of the run.
    pub time: TimeConfig,
    /// `[output]`: how often the run samples, draws frames and checkpoints.
    pub output: OutputConfig,
    /// `[blocks]`: the soil blocks beside the band, drained and conducting
    /// ([`crate::blocks`]); by default impermeable and adiabatic (the paper).
    pub blocks: BlocksConfig,
}

/// How the band is deposited and loaded (DESIGN.md, Protocol, phases 1 and 2).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Preparation {
    /// As the paper: the grains fall and are loaded with the contact friction μ on.
    #[default]
    Paper,
    /// A dense packing: the deposit runs with μ = 0, so the grains slide into a denser
    /// packing; μ is restored before the loading (the issue's protocol).
    Dense,
}

/// When the pore water is closed (made undrained) in the protocol.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Closing {
    /// At the end of the loading, before gravity is tilted (the paper).
    #[default]
    BeforeTilt,
    /// Drained while tilting, closed when the slope is reached (the branch point of
    /// `time.t_max_s`). With a sudden tilt (`loading.tilt_rate_deg_s = 0`) this is the
    /// same instant as [`Closing::BeforeTilt`].
    AfterTilt,
}

/// The normal contact law, by name (`dem_core::NormalLaw` without its parameter, which
/// is `material.conservative_reference_chord_m`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NormalLawKind {
    /// Paper Eq. 3 ([`dem_core::NormalLaw::Paper`]).
    #[default]
    Paper,
    /// The potential-derived variant ([`dem_core::NormalLaw::Conservative`]).
    Conservative,
}

/// The tangential contact law, by name (`dem_core::TangentialLaw` without its
/// parameter, which is `material.sliding_regularization_m_s`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TangentialLawKind {
    /// The Cundall–Strack spring capped by Coulomb ([`dem_core::TangentialLaw::Spring`]).
    #[default]
    Spring,
    /// Paper Eq. 4 as pure, regularized sliding ([`dem_core::TangentialLaw::Sliding`]).
    Sliding,
}

/// The TOML spelling of [`dem_core::PoreForce`]: `"terzaghi" | "wetted-sides"`.
#[derive(Serialize, Deserialize)]
#[serde(remote = "dem_core::PoreForce", rename_all = "kebab-case")]
enum PoreForceDef {
    Terzaghi,
    WettedSides,
}

/// The TOML spelling of [`dem_core::Integrator`]: `"omelyan" | "velocity-verlet"`.
#[derive(Serialize, Deserialize)]
#[serde(remote = "dem_core::Integrator", rename_all = "kebab-case")]
enum IntegratorDef {
    Omelyan,
    VelocityVerlet,
}

/// `[packing]`: the Voronoi grains of the band (DESIGN.md, Units and geometry).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PackingConfig {
    /// Layers of grains across the band, at least 2; each block's rough face adds one row
    /// of cells more. Default 10 (the paper's 10x30).
    pub layers: usize,
    /// Grains along one period in x, at least 3. Default 30 (the paper's 10x30).
    pub columns: usize,
    /// The cell size d, the lattice spacing (m). Default 1e-3 (Table 1's 1 mm).
    pub cell_size_m: f64,
    /// How far the Voronoi seeds stray from their square-lattice sites, as a fraction of
    /// d ([`voronoi::TessellationConfig::jitter`]), in `[0, 1)`. Default 0.5.
    pub jitter: f64,
    /// The seed of the tessellation's random stream. Default 1.
    pub seed: u64,
    /// Each grain is its cell scaled by this factor about its centroid, in `(0, 1)`, so
    /// that the water has room. Default 0.9 (DESIGN.md).
    pub shrink: f64,
    /// The out-of-plane thickness h (m): a polygon of area A has volume A·h.
    /// Default 1e-3 (DESIGN.md).
    pub thickness_m: f64,
    /// How the band is deposited and loaded: `"paper" | "dense"`. Default `"paper"`.
    pub preparation: Preparation,
}

impl Default for PackingConfig {
    fn default() -> Self {
        Self {
            layers: 10,
            columns: 30,
            cell_size_m: 1e-3,
            jitter: 0.5,
            seed: 1,
            shrink: 0.9,
            thickness_m: 1e-3,
            preparation: Preparation::Paper,
        }
    }
}

/// `[material]`: the grains and their contacts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MaterialConfig {
    /// Grain density ρ (kg/m³). Default 3000 (Table 1).
    pub density_kg_m3: f64,
    /// The granular Young modulus Y of paper Eq. 3 (Pa); TOML key `young_modulus_Pa`.
    /// Default 160e6 (Table 1).
    #[serde(rename = "young_modulus_Pa")]
    pub young_modulus_pa: f64,
    /// The contact friction coefficient μ, at least 0. Default 0.5 (Table 1).
    pub friction: f64,
    /// The coefficient of restitution e of a normal impact, in `(0, 1]`; sets the
    /// contacts' viscous damping. Default 0.5 (the engine's).
    pub restitution: f64,
    /// κ = k_t/k_n of the tangential spring, at least 0. Default 0.5 (the engine's).
    pub tangential_stiffness_ratio: f64,
    /// The grains' specific heat capacity c_s (J/(kg·K)); TOML key
    /// `grain_heat_capacity_J_kgK`. Default 800 (silicate rock near 20 °C).
    #[serde(rename = "grain_heat_capacity_J_kgK")]
    pub grain_heat_capacity_j_kgk: f64,
    /// The normal contact law: `"paper" | "conservative"`. Default `"paper"` (Eq. 3).
    pub normal_law: NormalLawKind,
    /// The reference chord ℓ₀ of the conservative normal law (m), read only when
    /// `normal_law = "conservative"`; not scaled with `packing.cell_size_m`.
    /// Default 6e-4 (the mean side of 1 mm cells).
    pub conservative_reference_chord_m: f64,
    /// The tangential contact law: `"spring" | "sliding"`. Default `"spring"`.
    pub tangential_law: TangentialLawKind,
    /// The regularization speed of the sliding law (m/s), read only when
    /// `tangential_law = "sliding"`. Default 1e-3.
    pub sliding_regularization_m_s: f64,
}

impl Default for MaterialConfig {
    fn default() -> Self {
        Self {
            density_kg_m3: 3000.0,
            young_modulus_pa: 160e6,
            friction: 0.5,
            restitution: 0.5,
            tangential_stiffness_ratio: 0.5,
            grain_heat_capacity_j_kgk: 800.0,
            normal_law: NormalLawKind::Paper,
            conservative_reference_chord_m: 6e-4,
            tangential_law: TangentialLawKind::Spring,
            sliding_regularization_m_s: 1e-3,
        }
    }
}

/// `[water]`: the pore water's initial state and how it acts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WaterConfig {
    /// The initial (ambient, drained) pore pressure p0 (Pa), in IF97's `(0, 100 MPa]` and
    /// liquid at `t0_k`; TOML key `p0_Pa`. Default 1e5 (Table 1).
    #[serde(rename = "p0_Pa")]
    pub p0_pa: f64,
    /// The initial temperature T0 of water and grains (K), in IF97's
    /// `[273.15 K, 1073.15 K]`; TOML key `T0_K`. Default 293.15 (Table 1's 20 °C).
    #[serde(rename = "T0_K")]
    pub t0_k: f64,
    /// Whether the dissipated heat goes into the water and grains; `false` gives the
    /// control runs without heating. Default true.
    pub heating: bool,
    /// How the excess pore pressure acts: `"terzaghi" | "wetted-sides"` (DESIGN.md,
    /// Model). Default `"terzaghi"`.
    #[serde(with = "PoreForceDef")]
    pub pore_force: dem_core::PoreForce,
    /// When the water is closed: `"before-tilt" | "after-tilt"`. Default `"before-tilt"`.
    pub close: Closing,
}

impl Default for WaterConfig {
    fn default() -> Self {
        Self {
            p0_pa: 1e5,
            t0_k: 293.15,
            heating: true,
            pore_force: dem_core::PoreForce::Terzaghi,
            close: Closing::BeforeTilt,
        }
    }
}

/// `[loading]`: the block's load, gravity and slope, and the settling phases.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LoadingConfig {
    /// The normal stress σ of the upper block at zero slope (Pa), greater than 0: its
    /// mass is `σ·L·h/g`; TOML key `load_Pa`. Default 4e6 (Table 1).
    #[serde(rename = "load_Pa")]
    pub load_pa: f64,
    /// The slope angle δ (degrees), in `[0, 90)`. Default 30 (Table 1).
    pub slope_deg: f64,
    /// The rate at which gravity is tilted to δ (degrees/s), at least 0; 0 is the paper's
    /// sudden tilt. Default 0.
    pub tilt_rate_deg_s: f64,
    /// The gravitational acceleration g (m/s²), greater than 0. Default 9.81.
    pub gravity_m_s2: f64,
    /// The time over which the block's weight is ramped up to the load (s), at least 0.
    /// Default 0.01.
    pub ramp_s: f64,
    /// A settling phase (the deposit, and the equilibration under load) ends when the
    /// kinetic energy per grain falls below this (J), greater than 0; TOML key
    /// `settle_kinetic_J_per_grain`. Default 1e-12.
    #[serde(rename = "settle_kinetic_J_per_grain")]
    pub settle_kinetic_j_per_grain: f64,
    /// The cap on each settling phase (s), greater than 0: a phase not settled by then
    /// ends anyway, with a warning in the run's log. Default 0.5.
    pub settle_max_s: f64,
    /// The global viscous damping rate during the deposit and the loading (1/s), at
    /// least 0: a numerical device to reach rest, off from the tilt on. Default 400.
    pub settle_damping_per_s: f64,
    /// The drained load step, relative to the load, by which a run measures the pore
    /// space's compressibility β_n at the end of loading (on a copy of the band, before
    /// the tilt), in `[0, 0.5]`; 0 skips the measurement. Default 0.01.
    pub compressibility_step_rel: f64,
    /// The undrained heating Λ_static (issue 8): at the end of loading a copy of the
    /// band, its water closed, has its water warmed by this much (K) at its volume and
    /// settles under the load; Λ_static = Δp/ΔT. In `[0, 10]`, 0 skips it; TOML key
    /// `heating_step_K`. Default 1.0.
    #[serde(rename = "heating_step_K")]
    pub heating_step_k: f64,
}

impl Default for LoadingConfig {
    fn default() -> Self {
        Self {
            load_pa: 4e6,
            slope_deg: 30.0,
            tilt_rate_deg_s: 0.0,
            gravity_m_s2: 9.81,
            ramp_s: 0.01,
            settle_kinetic_j_per_grain: 1e-12,
            settle_max_s: 0.5,
            settle_damping_per_s: 400.0,
            compressibility_step_rel: 0.01,
            heating_step_k: 1.0,
        }
    }
}

/// `[time]`: the time step, the integrator and when a run ends.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TimeConfig {
    /// The time step (s), greater than 0 and within the integrator's stability bound
    /// for the packing (checked by the run, which has the packing). Default 1e-6
    /// (Table 1).
    pub dt_s: f64,
    /// The integrator: `"omelyan" | "velocity-verlet"`. Default `"omelyan"` (the
    /// paper's optimized velocity Verlet).
    #[serde(with = "IntegratorDef")]
    pub integrator: dem_core::Integrator,
    /// The shearing time after the tilt starts or the branch point (s), greater than 0.
    /// Default 1.0.
    pub t_max_s: f64,
    /// The run ends early once the block is faster than this (m/s), greater than 0.
    /// Default 1.0.
    pub runaway_speed_m_s: f64,
}

impl Default for TimeConfig {
    fn default() -> Self {
        Self {
            dt_s: 1e-6,
            integrator: dem_core::Integrator::Omelyan,
            t_max_s: 1.0,
            runaway_speed_m_s: 1.0,
        }
    }
}

/// `[output]`: how often the run writes what.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutputConfig {
    /// A `timeseries.csv` row every this many steps, at least 1. Default 100.
    pub sample_every_steps: u64,
    /// A packing frame (VTK) every this many steps; 0 writes none. Default 0.
    pub frame_every_steps: u64,
    /// A checkpoint every this many steps; 0 writes none. Default 100000.
    pub checkpoint_every_steps: u64,
    /// While tilting, a checkpoint every this many degrees of slope, at least 0; 0
    /// writes none. Default 1.0.
    pub checkpoint_every_deg: f64,
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            sample_every_steps: 100,
            frame_every_steps: 0,
            checkpoint_every_steps: 100_000,
            checkpoint_every_deg: 1.0,
        }
    }
}

/// `[blocks]`: the two soil blocks beside the band as columns normal to it, which take
/// water (Darcy) and heat (Fourier) from the band across its faces ([`crate::blocks`]).
/// The defaults, permeability and conductivity 0, are the paper's undrained, adiabatic
/// band.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BlocksConfig {
    /// The blocks' permeability k (m²), at least 0; 0 keeps the water in the band.
    /// Default 0.
    pub permeability_m2: f64,
    /// The blocks' porosity φ_b, in `(0, 1)`. Default 0.1.
    pub porosity: f64,
    /// The drained compressibility of the blocks' pore space β_b (1/Pa), at least 0: the
    /// storage is φ_b·(β_f + β_b) with the water's β_f = κ_T; TOML key
    /// `compressibility_per_Pa`. Default 2.8e-8, the band's own β_n (the same soil).
    #[serde(rename = "compressibility_per_Pa")]
    pub compressibility_per_pa: f64,
    /// The thermal conductivity of the blocks' grains λ_s (W/(m·K)), at least 0; the
    /// saturated block conducts λ_s^(1−φ_b)·λ_w^φ_b with the water's λ_w from iapws97;
    /// 0 keeps the heat in the band. TOML key `conductivity_W_mK`. Default 0.
    #[serde(rename = "conductivity_W_mK")]
    pub conductivity_w_mk: f64,
    /// The saturated blocks' heat capacity per volume ρc (J/(m³·K)), greater than 0; TOML
    /// key `heat_capacity_J_m3K`. Default 2.7e6 (Rice 2006's ρc).
    #[serde(rename = "heat_capacity_J_m3K")]
    pub heat_capacity_j_m3k: f64,
    /// Whether the Darcy flux carries heat between the blocks' cells (across the band's
    /// faces the water always takes its enthalpy). Default false.
    pub advection: bool,
    /// Each column's depth from the band's face to where it is held at (p0, T0) (m),
    /// greater than 0. Default 0.2.
    pub depth_m: f64,
    /// The width of the cell next to the band (m), greater than 0 and at most
    /// `depth_m`. Default 5e-6.
    pub first_cell_m: f64,
    /// Each cell is this many times wider than the one before it, in `[1, 2]`. Default
    /// 1.15.
    pub growth: f64,
    /// The columns advance (backward Euler) every this many steps of the grains, at
    /// least 1. Default 10.
    pub every_steps: u64,
}

impl Default for BlocksConfig {
    fn default() -> Self {
        Self {
            permeability_m2: 0.0,
            porosity: 0.1,
            compressibility_per_pa: 2.8e-8,
            conductivity_w_mk: 0.0,
            heat_capacity_j_m3k: 2.7e6,
            advection: false,
            depth_m: 0.2,
            first_cell_m: 5e-6,
            growth: 1.15,
            every_steps: 10,
        }
    }
}

/// One thing wrong with a config or an override.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// A field's value is outside its allowed range (non-finite numbers included).
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The field, as `section.key`.
        field: String,
        /// Its value, as written by `Display`.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// `water.p0_Pa` and `water.T0_K` are each in IF97's range but together not liquid
    /// water, which the undrained band needs at its closing.
    #[error("water.p0_Pa = {p0_pa} and water.T0_K = {t0_k} are not liquid water: {reason}")]
    NotLiquid {
        /// The initial pressure (Pa).
        p0_pa: f64,
        /// The initial temperature (K).
        t0_k: f64,
        /// Which state they are instead and what would make them liquid.
        reason: String,
    },
    /// A section or key that the schema does not have.
    #[error("unknown key `{key}` (known there: {known})")]
    UnknownKey {
        /// The key, as `section.key` (or `section` alone).
        key: String,
        /// The keys that do exist where it was looked for.
        known: String,
    },
    /// The TOML text does not parse, or a value has the wrong type.
    #[error("{message}")]
    Parse {
        /// What the TOML parser or serde said, with the line and column where known.
        message: String,
    },
    /// A `section.key=value` override that cannot be applied.
    #[error("bad assignment `{assignment}`: {reason}")]
    BadAssignment {
        /// The assignment as given.
        assignment: String,
        /// Why it cannot be applied.
        reason: String,
    },
    /// The config does not serialize to TOML (an integer above TOML's `i64`).
    #[error("the config does not serialize to toml: {message}")]
    Serialize {
        /// What the serializer said.
        message: String,
    },
}

/// Every error found, in the order of the schema: [`Config::validate`] and
/// [`Config::from_toml_str`] report them all at once. `Display` puts one per line.
#[derive(Clone, Debug, PartialEq)]
pub struct ConfigErrors(pub Vec<ConfigError>);

impl fmt::Display for ConfigErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, error) in self.0.iter().enumerate() {
            if k > 0 {
                writeln!(f)?;
            }
            write!(f, "{error}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ConfigErrors {}

impl From<ConfigError> for ConfigErrors {
    fn from(error: ConfigError) -> Self {
        Self(vec![error])
    }
}

/// The lowest temperature of IF97's (p, T) range (K).
const IF97_T_MIN_K: f64 = 273.15;
/// The highest temperature of IF97's regions 1–3 (K); region 5 above it is steam.
const IF97_T_MAX_K: f64 = 1073.15;
/// The highest pressure of IF97 at these temperatures (Pa).
const IF97_P_MAX_PA: f64 = 100e6;

impl Config {
    /// Parses a TOML config; omitted sections and keys take their defaults (Table 1).
    ///
    /// # Examples
    ///
    /// ```
    /// # fn main() -> Result<(), shearband::config::ConfigErrors> {
    /// use shearband::config::{Config, ConfigError};
    ///
    /// let config = Config::from_toml_str("[loading]\nslope_deg = 25\n")?;
    /// assert_eq!(config.loading.slope_deg, 25.0);
    /// let typo = Config::from_toml_str("[packing]\nlayer = 6\n").unwrap_err();
    /// assert!(matches!(&typo.0[0], ConfigError::UnknownKey { key, .. } if key == "packing.layer"));
    /// # Ok(())
    /// # }
    /// ```
    ///
    /// # Errors
    ///
    /// [`ConfigError::Parse`] for TOML that does not parse or a value of the wrong type,
    /// and one [`ConfigError::UnknownKey`] for each unknown section or key, all at once.
    /// The values' ranges are [`Config::validate`]'s business.
    pub fn from_toml_str(text: &str) -> Result<Self, ConfigErrors> {
        let mut table: toml::Table = text.parse().map_err(|e| parse_error(&e, text))?;
        let schema = Self::default().to_table().map_err(ConfigErrors::from)?;
        let unknown = remove_unknown(&mut table, &schema);
        if unknown.is_empty() {
            // From the text, so that a type error says where it is.
            return toml::from_str(text).map_err(|e| parse_error(&e, text).into());
        }
        // Also report the type errors among the known keys.
        let mut errors = unknown;
        if let Err(e) = table.try_into::<Self>() {
            errors.push(parse_error(&e, text));
        }
        Err(ConfigErrors(errors))
    }

    /// The config as a TOML document, every key present, which
    /// [`Config::from_toml_str`] reads back to an equal config.
    ///
    /// # Examples
    ///
    /// ```
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// use shearband::config::Config;
    ///
    /// let text = Config::default().to_toml_string()?;
    /// assert!(text.contains("young_modulus_Pa = 160000000.0"));
    /// assert_eq!(Config::from_toml_str(&text)?, Config::default());
    /// # Ok(())
    /// # }
    /// ```
    ///
    /// # Errors
    ///
    /// [`ConfigError::Serialize`] if an integer field (the seed) is above `i64::MAX`,
    /// which TOML cannot write.
    pub fn to_toml_string(&self) -> Result<String, ConfigError> {
        toml::to_string(self).map_err(|e| ConfigError::Serialize {
            message: e.to_string(),
        })
    }

    /// Applies one `section.key=value` override, the value read as a TOML value of the
    /// field's type (`packing.layers=6`, `water.heating=false`, `material.friction=nan`).
    /// The names of the string-valued choices may be left unquoted
    /// (`water.pore_force=wetted-sides`), as a shell passes them. On an error the config
    /// is left as it was; ranges are checked by [`Config::validate`] afterwards.
    ///
    /// # Examples
    ///
    /// ```
    /// # fn main() -> Result<(), shearband::config::ConfigError> {
    /// use shearband::config::Config;
    ///
    /// let mut config = Config::default();
    /// config.set("packing.layers=6")?;
    /// config.set("water.pore_force=wetted-sides")?;
    /// assert_eq!(config.packing.layers, 6);
    /// assert!(config.set("packing.layers=six").is_err());
    /// assert_eq!(config.packing.layers, 6);
    /// # Ok(())
    /// # }
    /// ```
    ///
    /// # Errors
    ///
    /// [`ConfigError::UnknownKey`] for a section or key the schema does not have;
    /// [`ConfigError::BadAssignment`] for an assignment without `=` or without a
    /// section, or a value that is not TOML or not of the field's type;
    /// [`ConfigError::Serialize`] if the current config does not serialize.
    pub fn set(&mut self, assignment: &str) -> Result<(), ConfigError> {
        let bad = |reason: String| ConfigError::BadAssignment {
            assignment: assignment.to_owned(),
            reason,
        };
        let Some((path, text)) = assignment.split_once('=') else {
            return Err(bad(
                "expected `section.key=value`, like `packing.layers=6`".to_owned()
            ));
        };
        let (path, text) = (path.trim(), text.trim());
        let mut table = self.to_table()?;
        let Some((section, key)) = path.split_once('.') else {
            let owners: Vec<&str> = table
                .iter()
                .filter(|(_, v)| v.as_table().is_some_and(|t| t.contains_key(path)))
                .map(|(name, _)| name.as_str())
                .collect();
            return Err(bad(match owners.first() {
                Some(owner) => format!("a key needs its section: `{owner}.{path}={text}`"),
                None => format!(
                    "expected `section.key=value`, and `{path}` is no key of any section ({})",
                    keys_of(&table)
                ),
            }));
        };
        let sections = keys_of(&table);
        let Some(fields) = table.get_mut(section).and_then(toml::Value::as_table_mut) else {
            return Err(ConfigError::UnknownKey {
                key: section.to_owned(),
                known: sections,
            });
        };
        let known = keys_of(fields);
        let Some(slot) = fields.get_mut(key) else {
            return Err(ConfigError::UnknownKey {
                key: path.to_owned(),
                known,
            });
        };
        *slot = match text.parse::<toml::Value>() {
            Ok(value) => value,
            // A shell strips the quotes of `water.close="after-tilt"`: take a bare word
            // as the string it means where the field is a string.
            Err(_) if slot.is_str() && !text.is_empty() && !text.contains(['"', '\'']) => {
                toml::Value::String(text.to_owned())
            }
            Err(_) => {
                return Err(bad(format!(
                    "`{text}` is not a toml value; {path} takes {} (now {slot})",
                    type_name(slot)
                )));
            }
        };
        let config: Self = table
            .try_into()
            .map_err(|e: toml::de::Error| bad(format!("{path}: {}", e.message().trim_end())))?;
        *self = config;
        Ok(())
    }

    /// Checks every field against its allowed range and reports every violation at once,
    /// in the order of the schema: non-finite numbers anywhere, `time.dt_s ≤ 0`,
    /// `material.friction < 0`, `loading.slope_deg` outside `[0, 90)`, `packing.layers
    /// < 2`, `packing.columns < 3`, `packing.shrink` outside `(0, 1)`, `packing.jitter`
    /// outside `[0, 1)`, `water.T0_K` and `water.p0_Pa` outside IF97's range, a
    /// `(p0, T0)` that is not liquid water, and the other fields' ranges as their docs
    /// state.
    ///
    /// The time step's a-priori stability bound depends on the packing, which this does
    /// not build: the run checks it (`dem_core::a_priori_stability` on the state built
    /// from [`Config::tessellation_config`] and [`Config::engine_params`]) before the
    /// first step, and the engine rechecks it at every neighbour-list rebuild.
    ///
    /// # Examples
    ///
    /// ```
    /// # fn main() -> Result<(), Box<dyn std::error::Error>> {
    /// use shearband::config::Config;
    ///
    /// let mut config = Config::default();
    /// config.validate()?;
    /// config.set("time.dt_s=0")?;
    /// config.set("packing.layers=1")?;
    /// let errors = config.validate().unwrap_err();
    /// assert_eq!(errors.0.len(), 2);
    /// assert!(errors.to_string().contains("time.dt_s = 0"));
    /// # Ok(())
    /// # }
    /// ```
    ///
    /// # Errors
    ///
    /// [`ConfigErrors`] holding one [`ConfigError::OutOfRange`] for each field out of
    /// range, and [`ConfigError::NotLiquid`] for a `(p0, T0)` that is not liquid water.
    pub fn validate(&self) -> Result<(), ConfigErrors> {
        let mut c = Checks::default();
        let positive = "a finite number > 0";
        let non_negative = "a finite number ≥ 0";

        let p = &self.packing;
        c.count("packing.layers", p.layers, p.layers >= 2, "≥ 2");
        c.count("packing.columns", p.columns, p.columns >= 3, "≥ 3");
        let d = p.cell_size_m;
        c.real(
            "packing.cell_size_m",
            d,
            voronoi::MIN_CELL_SIZE_M <= d && d <= voronoi::MAX_CELL_SIZE_M,
            "1e-100 m ≤ d ≤ 1e100 m",
        );
        c.real(
            "packing.jitter",
            p.jitter,
            0.0 <= p.jitter && p.jitter < 1.0,
            "0 ≤ jitter < 1",
        );
        c.real(
            "packing.shrink",
            p.shrink,
            0.0 < p.shrink && p.shrink < 1.0,
            "0 < shrink < 1",
        );
        c.real(
            "packing.thickness_m",
            p.thickness_m,
            p.thickness_m > 0.0,
            positive,
        );

        let m = &self.material;
        c.real(
            "material.density_kg_m3",
            m.density_kg_m3,
            m.density_kg_m3 > 0.0,
            positive,
        );
        c.real(
            "material.young_modulus_Pa",
            m.young_modulus_pa,
            m.young_modulus_pa > 0.0,
            positive,
        );
        c.real(
            "material.friction",
            m.friction,
            m.friction >= 0.0,
            non_negative,
        );
        c.real(
            "material.restitution",
            m.restitution,
            0.0 < m.restitution && m.restitution <= 1.0,
            "0 < e ≤ 1",
        );
        c.real(
            "material.tangential_stiffness_ratio",
            m.tangential_stiffness_ratio,
            m.tangential_stiffness_ratio >= 0.0,
            non_negative,
        );
        c.real(
            "material.grain_heat_capacity_J_kgK",
            m.grain_heat_capacity_j_kgk,
            m.grain_heat_capacity_j_kgk > 0.0,
            positive,
        );
        c.real(
            "material.conservative_reference_chord_m",
            m.conservative_reference_chord_m,
            m.conservative_reference_chord_m > 0.0,
            positive,
        );
        c.real(
            "material.sliding_regularization_m_s",
            m.sliding_regularization_m_s,
            m.sliding_regularization_m_s > 0.0,
            positive,
        );

        let w = &self.water;
        let p0_ok = c.real(
            "water.p0_Pa",
            w.p0_pa,
            0.0 < w.p0_pa && w.p0_pa <= IF97_P_MAX_PA,
            "IF97's 0 < p0 ≤ 100e6 Pa",
        );
        let t0_ok = c.real(
            "water.T0_K",
            w.t0_k,
            IF97_T_MIN_K <= w.t0_k && w.t0_k <= IF97_T_MAX_K,
            "IF97's 273.15 K ≤ T0 ≤ 1073.15 K",
        );
        if p0_ok && t0_ok {
            if let Some(reason) = not_liquid(w.p0_pa, w.t0_k) {
                c.errors.push(ConfigError::NotLiquid {
                    p0_pa: w.p0_pa,
                    t0_k: w.t0_k,
                    reason,
                });
            }
        }

        let l = &self.loading;
        c.real("loading.load_Pa", l.load_pa, l.load_pa > 0.0, positive);
        c.real(
            "loading.slope_deg",
            l.slope_deg,
            0.0 <= l.slope_deg && l.slope_deg < 90.0,
            "0 ≤ slope_deg < 90",
        );
        c.real(
            "loading.tilt_rate_deg_s",
            l.tilt_rate_deg_s,
            l.tilt_rate_deg_s >= 0.0,
            non_negative,
        );
        c.real(
            "loading.gravity_m_s2",
            l.gravity_m_s2,
            l.gravity_m_s2 > 0.0,
            positive,
        );
        c.real("loading.ramp_s", l.ramp_s, l.ramp_s >= 0.0, non_negative);
        c.real(
            "loading.settle_kinetic_J_per_grain",
            l.settle_kinetic_j_per_grain,
            l.settle_kinetic_j_per_grain > 0.0,
            positive,
        );
        c.real(
            "loading.settle_max_s",
            l.settle_max_s,
            l.settle_max_s > 0.0,
            positive,
        );
        c.real(
            "loading.settle_damping_per_s",
            l.settle_damping_per_s,
            l.settle_damping_per_s >= 0.0,
            non_negative,
        );
        c.real(
            "loading.compressibility_step_rel",
            l.compressibility_step_rel,
            0.0 <= l.compressibility_step_rel && l.compressibility_step_rel <= 0.5,
            "0 ≤ compressibility_step_rel ≤ 0.5",
        );
        c.real(
            "loading.heating_step_K",
            l.heating_step_k,
            0.0 <= l.heating_step_k && l.heating_step_k <= 10.0,
            "0 ≤ heating_step_K ≤ 10",
        );

        let t = &self.time;
        c.real("time.dt_s", t.dt_s, t.dt_s > 0.0, positive);
        c.real("time.t_max_s", t.t_max_s, t.t_max_s > 0.0, positive);
        c.real(
            "time.runaway_speed_m_s",
            t.runaway_speed_m_s,
            t.runaway_speed_m_s > 0.0,
            positive,
        );

        let o = &self.output;
        c.count(
            "output.sample_every_steps",
            o.sample_every_steps,
            o.sample_every_steps >= 1,
            "≥ 1",
        );
        c.real(
            "output.checkpoint_every_deg",
            o.checkpoint_every_deg,
            o.checkpoint_every_deg >= 0.0,
            non_negative,
        );

        let b = &self.blocks;
        c.real(
            "blocks.permeability_m2",
            b.permeability_m2,
            b.permeability_m2 >= 0.0,
            non_negative,
        );
        c.real(
            "blocks.porosity",
            b.porosity,
            0.0 < b.porosity && b.porosity < 1.0,
            "0 < porosity < 1",
        );
        c.real(
            "blocks.compressibility_per_Pa",
            b.compressibility_per_pa,
            b.compressibility_per_pa >= 0.0,
            non_negative,
        );
        c.real(
            "blocks.conductivity_W_mK",
            b.conductivity_w_mk,
            b.conductivity_w_mk >= 0.0,
            non_negative,
        );
        c.real(
            "blocks.heat_capacity_J_m3K",
            b.heat_capacity_j_m3k,
            b.heat_capacity_j_m3k > 0.0,
            positive,
        );
        let depth_ok = c.real("blocks.depth_m", b.depth_m, b.depth_m > 0.0, positive);
        let first_ok = c.real(
            "blocks.first_cell_m",
            b.first_cell_m,
            b.first_cell_m > 0.0 && (!depth_ok || b.first_cell_m <= b.depth_m),
            "a finite number > 0 and ≤ blocks.depth_m",
        );
        let growth_ok = c.real(
            "blocks.growth",
            b.growth,
            1.0 <= b.growth && b.growth <= 2.0,
            "1 ≤ growth ≤ 2",
        );
        let too_many = depth_ok
            && first_ok
            && growth_ok
            && crate::blocks::cell_widths(b.depth_m, b.first_cell_m, b.growth).is_none();
        if too_many {
            c.push(
                "blocks.first_cell_m",
                b.first_cell_m,
                &format!(
                    "a first cell that, growing by blocks.growth = {}, fills blocks.depth_m = {} m in at most {} cells",
                    b.growth,
                    b.depth_m,
                    crate::blocks::MAX_CELLS
                ),
            );
        }
        c.count(
            "blocks.every_steps",
            b.every_steps,
            b.every_steps >= 1,
            "≥ 1",
        );

        if c.errors.is_empty() {
            Ok(())
        } else {
            Err(ConfigErrors(c.errors))
        }
    }

    /// The engine's parameters at the start of the run: slope 0, no global damping, the
    /// engine's default Verlet skin, gravity from `[loading]`, the rest from `[material]`,
    /// `[water]`, `[packing]` and `[time]`. The run changes the slope (and, for the
    /// dense preparation, the friction) between phases.
    ///
    /// # Examples
    ///
    /// ```
    /// use shearband::config::Config;
    ///
    /// let params = Config::default().engine_params();
    /// assert_eq!(params, dem_core::Params::default()); // Table 1 is the engine's default
    /// ```
    #[must_use]
    pub fn engine_params(&self) -> dem_core::Params {
        let m = &self.material;
        dem_core::Params {
            dt_s: self.time.dt_s,
            integrator: self.time.integrator,
            density_kg_m3: m.density_kg_m3,
            thickness_m: self.packing.thickness_m,
            young_modulus_pa: m.young_modulus_pa,
            friction: m.friction,
            restitution: m.restitution,
            tangential_stiffness_ratio: m.tangential_stiffness_ratio,
            normal_law: match m.normal_law {
                NormalLawKind::Paper => dem_core::NormalLaw::Paper,
                NormalLawKind::Conservative => dem_core::NormalLaw::Conservative {
                    reference_chord_m: m.conservative_reference_chord_m,
                },
            },
            tangential_law: match m.tangential_law {
                TangentialLawKind::Spring => dem_core::TangentialLaw::Spring,
                TangentialLawKind::Sliding => dem_core::TangentialLaw::Sliding {
                    regularization_m_s: m.sliding_regularization_m_s,
                },
            },
            pore_force: self.water.pore_force,
            gravity_m_s2: self.loading.gravity_m_s2,
            slope_rad: 0.0,
            global_damping_per_s: 0.0,
            ..dem_core::Params::default()
        }
    }

    /// The tessellation of the band and its two rough faces: `layers + 2` rows (the
    /// lowest and the highest row are fused to the blocks) of `columns` square-lattice
    /// cells, jittered and seeded from `[packing]`, without Lloyd iterations.
    ///
    /// # Examples
    ///
    /// ```
    /// use shearband::config::Config;
    ///
    /// let tessellation = Config::default().tessellation_config();
    /// assert_eq!((tessellation.strip.rows, tessellation.strip.columns), (12, 30));
    /// ```
    #[must_use]
    pub fn tessellation_config(&self) -> voronoi::TessellationConfig {
        let p = &self.packing;
        voronoi::TessellationConfig {
            strip: voronoi::Strip {
                rows: p.layers.saturating_add(2),
                columns: p.columns,
                cell_size_m: p.cell_size_m,
                lattice: voronoi::Lattice::Square,
            },
            jitter: p.jitter,
            seed: p.seed,
            lloyd_iterations: 0,
        }
    }

    /// The slope δ (rad), from `loading.slope_deg`.
    #[must_use]
    pub fn slope_rad(&self) -> f64 {
        self.loading.slope_deg.to_radians()
    }

    /// The tilt rate (rad/s), from `loading.tilt_rate_deg_s`; 0 is a sudden tilt.
    #[must_use]
    pub fn tilt_rate_rad_s(&self) -> f64 {
        self.loading.tilt_rate_deg_s.to_radians()
    }

    /// The configuration as far as a run reads it before its tilt starts: `self` with
    /// the fields first read from the tilt on set to their defaults. Those are
    /// `water.heating` (the heat goes to a closed water only), `water.close` (the water
    /// closes at the tilt's start or later), `[blocks]` (read when the water closes),
    /// the slope and the tilt rate, `time.t_max_s` and `time.runaway_speed_m_s` (the
    /// end of the tilt or shearing) and `output.checkpoint_every_deg` (checkpoints by
    /// slope, while tilting). Runs whose configurations agree here are the same, bit for
    /// bit, until their tilts start, so one can be carried on from the other's state
    /// there ([`crate::run::Run::follow`]).
    #[must_use]
    pub fn until_tilt(&self) -> Self {
        let (defaults, mut config) = (Self::default(), self.clone());
        config.water.heating = defaults.water.heating;
        config.water.close = defaults.water.close;
        config.blocks = defaults.blocks;
        config.loading.slope_deg = defaults.loading.slope_deg;
        config.loading.tilt_rate_deg_s = defaults.loading.tilt_rate_deg_s;
        config.time.t_max_s = defaults.time.t_max_s;
        config.time.runaway_speed_m_s = defaults.time.runaway_speed_m_s;
        config.output.checkpoint_every_deg = defaults.output.checkpoint_every_deg;
        config
    }

    /// The config as a table of sections.
    fn to_table(&self) -> Result<toml::Table, ConfigError> {
        toml::Table::try_from(self).map_err(|e| ConfigError::Serialize {
            message: e.to_string(),
        })
    }
}

/// The violations found so far.
#[derive(Default)]
struct Checks {
    errors: Vec<ConfigError>,
}

impl Checks {
    /// Records `field` unless it is finite and `in_range`; returns whether it is.
    fn real(&mut self, field: &str, value: f64, in_range: bool, allowed: &str) -> bool {
        let ok = value.is_finite() && in_range;
        if !ok {
            self.push(field, value, allowed);
        }
        ok
    }

    /// Records the integer `field` unless `in_range`.
    fn count(&mut self, field: &str, value: impl fmt::Display, in_range: bool, allowed: &str) {
        if !in_range {
            self.push(field, value, allowed);
        }
    }

    fn push(&mut self, field: &str, value: impl fmt::Display, allowed: &str) {
        self.errors.push(ConfigError::OutOfRange {
            field: field.to_owned(),
            value: value.to_string(),
            allowed: allowed.to_owned(),
        });
    }
}

/// Why `(p, t)`, each within IF97's range, is not liquid water (region 1), or `None`
/// when it is.
fn not_liquid(p: f64, t: f64) -> Option<String> {
    let region = match iapws97::State::from_pt(p, t) {
        Ok(state) => state.region(),
        Err(e) => return Some(format!("iapws97 refuses them: {e}")),
    };
    let name = match region {
        iapws97::Region::One => return None,
        iapws97::Region::Two => "vapour",
        iapws97::Region::Three => "a near-critical fluid",
        iapws97::Region::Four => "a liquid-vapour mixture",
        iapws97::Region::Five => "steam",
    };
    let remedy = match iapws97::saturation_pressure(t) {
        Ok(p_sat) if t <= 623.15 => {
            format!("p0 must be at least the saturation pressure {p_sat:.1} Pa at T0")
        }
        _ => "IF97's liquid region 1 needs T0 ≤ 623.15 K".to_owned(),
    };
    Some(format!(
        "they are {name} (IF97 region {}); {remedy}",
        region.number()
    ))
}

/// Moves the sections and keys of `table` that `schema` does not have out of it, and
/// returns an [`ConfigError::UnknownKey`] for each.
fn remove_unknown(table: &mut toml::Table, schema: &toml::Table) -> Vec<ConfigError> {
    let mut errors = Vec::new();
    let sections: Vec<String> = table.keys().cloned().collect();
    for section in sections {
        let Some(fields) = schema.get(&section).and_then(toml::Value::as_table) else {
            table.remove(&section);
            errors.push(ConfigError::UnknownKey {
                key: section,
                known: keys_of(schema),
            });
            continue;
        };
        // A section that is not a table is a type error, which deserializing reports.
        let Some(given) = table.get_mut(&section).and_then(toml::Value::as_table_mut) else {
            continue;
        };
        let keys: Vec<String> = given.keys().cloned().collect();
        for key in keys {
            if !fields.contains_key(&key) {
                given.remove(&key);
                errors.push(ConfigError::UnknownKey {
                    key: format!("{section}.{key}"),
                    known: keys_of(fields),
                });
            }
        }
    }
    errors
}

/// The keys of `table`, comma-separated.
fn keys_of(table: &toml::Table) -> String {
    table
        .keys()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .join(", ")
}

/// What kind of TOML value `value` is, for an error message.
fn type_name(value: &toml::Value) -> &'static str {
    match value {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a float",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a datetime",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

/// A TOML error on one line, with the line and column of `text` where it has a span.
fn parse_error(error: &toml::de::Error, text: &str) -> ConfigError {
    let message = error.message().trim_end().replace('\n', "; ");
    let before = error.span().and_then(|span| text.get(..span.start));
    let message = match before {
        Some(before) => {
            let line = before.matches('\n').count() + 1;
            let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
            format!("toml, line {line}, column {column}: {message}")
        }
        _ => format!("toml: {message}"),
    };
    ConfigError::Parse { message }
}
