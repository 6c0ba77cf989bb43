//! The registry of FMU states: each state made by `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate` is a boxed [`Snapshot`] of the slave, registered with the
//! instance that made it. A pointer that is not in the registry is rejected (a hash-set
//! lookup), and `fmi2FreeInstance` frees the states the importer forgot. The snapshot
//! and its serialized form are in [`crate::cosim::snapshot`].

#![allow(unsafe_code)]

use super::instance::Instance;
pub use crate::cosim::snapshot::{Snapshot as FmuState, TAG, VERSION};

impl Instance {
    /// Registers a new state and returns its pointer.
    pub(crate) fn register_state(&mut self, s: FmuState) -> *mut FmuState {
        let p = Box::into_raw(Box::new(s));
        self.states.insert(p);
        p
    }

    /// Whether `p` is a state of this instance that was not freed yet.
    pub(crate) fn is_registered(&self, p: *mut FmuState) -> bool {
        !p.is_null() && self.states.contains(&p)
    }

    /// Frees a registered state; false if it is not one of ours.
    pub(crate) fn free_state(&mut self, p: *mut FmuState) -> bool {
        if self.states.remove(&p) {
            // SAFETY: registered, so from Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(p) });
            true
        } else {
            false
        }
    }

    /// Frees every state still registered (at `fmi2FreeInstance`).
    pub(crate) fn free_all_states(&mut self) {
        for p in std::mem::take(&mut self.states) {
            // SAFETY: as in free_state.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}
