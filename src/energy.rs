//! The energy ledger: every joule that enters the drill string, where it is dissipated,
//! and what is stored. Each term is the work the time step itself applies (force times
//! the step's displacement), so the balance closes to round-off plus the midpoint rule's
//! tiny, bounded mismatch on the springs' potential.

use serde::{Deserialize, Serialize};

/// Cumulative energies since initialization, J.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct EnergyLedger {
    /// Work of the top drive on the pipe, J.
    pub topdrive: f64,
    /// Work of gravity less hookload, J.
    pub gravity: f64,
    /// Dissipated by the axial, torsional and regulator dampers, J.
    pub damping: f64,
    /// Dissipated by cutting (`W_c` and `T_c`), J.
    pub cutting: f64,
    /// Dissipated by wear-flat contact and friction (`W_f` and `T_f`), J.
    pub wearflat: f64,
    /// Dissipated by the regulator's inelastic stops, J.
    pub stops: f64,
    /// Dissipated by stabilizer friction, J.
    pub stabilizers: f64,
    /// Stored (kinetic and elastic) energy at initialization, J.
    pub stored_initial: f64,
    /// Stored energy now, J.
    pub stored: f64,
}

impl EnergyLedger {
    /// Total input (top drive plus gravity less hookload), J.
    pub fn input(&self) -> f64 {
        self.topdrive + self.gravity
    }

    /// Total dissipated, J.
    pub fn dissipated(&self) -> f64 {
        self.damping + self.cutting + self.wearflat + self.stops + self.stabilizers
    }

    /// `input - dissipated - (stored - stored_initial)`: zero for an exact balance, J.
    pub fn residual(&self) -> f64 {
        self.input() - self.dissipated() - (self.stored - self.stored_initial)
    }
}
