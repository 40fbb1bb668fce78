//! The engine's error type.

/// What can go wrong building or stepping a DEM state.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DemError {
    /// A parameter is out of its allowed range.
    #[error("{field} = {value} is out of range: allowed is {allowed}")]
    Param {
        /// The field's name.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// A body of the setup is unusable.
    #[error("{body}: {reason}")]
    BadBody {
        /// Which body ("grain 12", "upper face polygon 3").
        body: String,
        /// Why.
        reason: String,
    },
    /// The time step is above the integrator's stability limit for the stiffest grain.
    #[error(
        "time step {dt_s} s is unstable: ω·dt = {omega_dt:.3} at grain {grain} (ω = {omega_per_s:.4e} 1/s) \
         exceeds the {integrator} limit {limit}; use dt ≤ {dt_max_s:.3e} s"
    )]
    Unstable {
        /// The time step (s).
        dt_s: f64,
        /// The largest ω·dt.
        omega_dt: f64,
        /// The grain where it is reached.
        grain: usize,
        /// Its ω (1/s).
        omega_per_s: f64,
        /// The integrator's name.
        integrator: &'static str,
        /// The integrator's limit on ω·dt.
        limit: f64,
        /// The largest stable time step for this ω (s).
        dt_max_s: f64,
    },
    /// A body's state became non-finite: the run blew up.
    #[error("the state of body {body} became non-finite at step {step}")]
    NonFinite {
        /// The body.
        body: usize,
        /// The step.
        step: u64,
    },
    /// A checkpoint could not be read.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
}
