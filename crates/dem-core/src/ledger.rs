//! The energy ledger: the work of every force since the setup, by kind, the spring
//! energy and the heat, and the residual that measures the integrator's energy error.

use serde::{Deserialize, Serialize};

/// Work, stored energy and heat since the setup (J). Every work is counted by one rule:
/// the force of an evaluation (or a kick, for forces constant within a step) times
/// half the displacement of each adjacent drift, in unwrapped coordinates.
///
/// The identities that hold exactly (to rounding), evaluation by evaluation:
/// `tangential_work_j = −(spring_energy_j − spring_energy_start_j + slip_heat_j +
/// tangential_damping_heat_j)` and `normal_damping_work_j = −normal_damping_heat_j`.
/// What does not hold exactly is the balance `ΔE_kin = ΣW`: its residual
/// ([`crate::State::energy_residual`]) is the integrator's error, O(dt²).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Ledger {
    /// The kinetic energy at the setup.
    pub kinetic_start_j: f64,
    /// The spring energy at the setup.
    pub spring_energy_start_j: f64,
    /// Work of gravity on the grains.
    pub gravity_work_j: f64,
    /// Work of the elastic normal forces (paper Eq. 3: not a potential's, so work).
    pub normal_work_j: f64,
    /// Work of the normal viscous dampers (≤ 0).
    pub normal_damping_work_j: f64,
    /// Work of the tangential forces (springs, their dampers, or sliding friction).
    pub tangential_work_j: f64,
    /// Work of the pore pressure (the lift on the upper block, and the pulls across
    /// contacts under the wetted-sides reading).
    pub pressure_work_j: f64,
    /// Work of the caller's load on the upper block.
    pub load_work_j: f64,
    /// Work of whatever prescribes velocities: the upper block's drive (including the
    /// kinetic energy a prescribed velocity change gives it) and velocities the caller
    /// sets ([`crate::State::set_grain_velocity`]).
    pub drive_work_j: f64,
    /// Work of the global (settling) damping (≤ 0).
    pub global_damping_work_j: f64,
    /// The tangential springs' energy now, Σ ½·k_t·ξ².
    pub spring_energy_j: f64,
    /// Heat of Coulomb slip (and of springs released when contacts open).
    pub slip_heat_j: f64,
    /// Heat of the normal dampers.
    pub normal_damping_heat_j: f64,
    /// Heat of the tangential dampers.
    pub tangential_damping_heat_j: f64,
}

impl Ledger {
    /// The sum of all works (J).
    #[must_use]
    pub fn total_work_j(&self) -> f64 {
        self.gravity_work_j
            + self.normal_work_j
            + self.normal_damping_work_j
            + self.tangential_work_j
            + self.pressure_work_j
            + self.load_work_j
            + self.drive_work_j
            + self.global_damping_work_j
    }

    /// The sum of the absolute works, the scale of the residual (J).
    #[must_use]
    pub fn work_scale_j(&self) -> f64 {
        [
            self.gravity_work_j,
            self.normal_work_j,
            self.normal_damping_work_j,
            self.tangential_work_j,
            self.pressure_work_j,
            self.load_work_j,
            self.drive_work_j,
            self.global_damping_work_j,
        ]
        .iter()
        .map(|w| w.abs())
        .sum()
    }

    /// The heat of all dissipative contact forces, the water's heat source (J). The
    /// global damping, a numerical device for settling, is not included.
    #[must_use]
    pub fn heat_j(&self) -> f64 {
        self.slip_heat_j + self.normal_damping_heat_j + self.tangential_damping_heat_j
    }
}
