//! The FMU states of an instance: each state made by `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate` is a boxed [`Snapshot`] of the slave, registered with the
//! instance that made it (`super::registry`). A pointer that is not in the registry is
//! rejected (a hash-set lookup), and `fmi2FreeInstance` frees the states the importer
//! forgot. The snapshot and its serialized form are in [`crate::cosim::snapshot`].

#![allow(unsafe_code)]

use super::instance::Instance;
pub use crate::cosim::snapshot::{Snapshot as FmuState, TAG, VERSION};

impl Instance {
    /// Registers a new state and returns its pointer.
    pub(crate) fn register_state(&mut self, s: FmuState) -> *mut FmuState {
        self.states.register(s)
    }

    /// Whether `p` is a state of this instance that was not freed yet.
    pub(crate) fn is_registered(&self, p: *mut FmuState) -> bool {
        self.states.contains(p)
    }

    /// Frees a registered state; false if it is not one of ours.
    pub(crate) fn free_state(&mut self, p: *mut FmuState) -> bool {
        self.states.free(p)
    }

    /// Frees every state still registered (at `fmi2FreeInstance`).
    pub(crate) fn free_all_states(&mut self) {
        self.states.free_all();
    }
}
