//! The registry of FMU states: each state made by `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate` is a boxed [`Snapshot`] of the slave, registered with the
//! instance that made it. A pointer that is not in the registry is rejected (a hash-set
//! lookup), and `fmi2FreeInstance` frees the states the importer forgot. The snapshot
//! and its serialized form are in [`crate::cosim::snapshot`].

#![allow(unsafe_code)]

use super::instance::Instance;
pub use crate::cosim::snapshot::{Snapshot as FmuState, TAG, VERSION};
use std::collections::HashSet;

/// The FMU states made by one instance (of either FMI version).
#[derive(Default)]
pub(crate) struct Registry(HashSet<*mut FmuState>);

impl Registry {
    /// Registers a new state and returns its pointer.
    pub(crate) fn register(&mut self, s: FmuState) -> *mut FmuState {
        let p = Box::into_raw(Box::new(s));
        self.0.insert(p);
        p
    }

    /// Whether `p` is a state of this instance that was not freed yet.
    pub(crate) fn contains(&self, p: *mut FmuState) -> bool {
        !p.is_null() && self.0.contains(&p)
    }

    /// Frees a registered state; false if it is not one of ours.
    pub(crate) fn free(&mut self, p: *mut FmuState) -> bool {
        if self.0.remove(&p) {
            // SAFETY: registered, so from Box::into_raw and not yet freed.
            drop(unsafe { Box::from_raw(p) });
            true
        } else {
            false
        }
    }

    /// Frees every state still registered (when the instance is freed).
    pub(crate) fn free_all(&mut self) {
        for p in std::mem::take(&mut self.0) {
            // SAFETY: as in free.
            drop(unsafe { Box::from_raw(p) });
        }
    }
}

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
