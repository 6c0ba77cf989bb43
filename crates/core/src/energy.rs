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
    /// Dissipated by the cutters (their cutting force, and their bearing while they do not
    /// cut), J.
    pub cutting: f64,
    /// Dissipated by the bit's contact with the rock beyond the cutters (the wear flats'
    /// and the body's contact and friction), J.
    pub wearflat: f64,
    /// Dissipated by the regulator's inelastic stops, J.
    pub stops: f64,
    /// Dissipated by stabilizer friction, J.
    pub stabilizers: f64,
    /// Dissipated by the wall's friction along the pipe (`docs/model.md` 17), J.
    #[serde(default)]
    pub wall: f64,
    /// Energy the wall's friction gave back (the negative parts of its work, node by node
    /// and step by step; inside `wall`), J: O(h), where a node's slip reverses in a step.
    #[serde(default)]
    pub wall_returned: f64,
    /// Energy the cutters' forces gave back to the bit (the negative parts of their work,
    /// step by step; inside `cutting`), J: zero, up to round-off, for the passive cutting law.
    #[serde(default)]
    pub cutting_returned: f64,
    /// Energy the wear flats' and the body's forces gave back to the bit (as
    /// `cutting_returned`; inside `wearflat`), J: not zero, but O(h), the midpoint scheme's
    /// touch-downs (a contact that stops a rising bit at a step's end acts over the step's
    /// mean displacement, still upward: 2.9e-6 of the input through 30 s of bounce at the
    /// 2e-4 s default).
    #[serde(default)]
    pub contact_returned: f64,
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
        self.damping + self.cutting + self.wearflat + self.stops + self.stabilizers + self.wall
    }

    /// `input - dissipated - (stored - stored_initial)`: zero for an exact balance, J.
    pub fn residual(&self) -> f64 {
        self.input() - self.dissipated() - (self.stored - self.stored_initial)
    }
}
