//! The registry of the FMU states one instance made (of either FMI version): boxed
//! snapshots known by their pointers, so that a pointer the instance did not make is
//! refused and the states the importer forgot are freed with the instance.

#![allow(unsafe_code)]

use crate::cosim::snapshot::Snapshot as FmuState;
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
