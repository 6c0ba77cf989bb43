//! Stopping a long run from outside it: a [`Stop`] that the run polls (between output
//! rows, every [`crate::sim::POLL_STEPS`] internal steps and between the cases of a sweep
//! or a map) and that another thread requests. The Python package requests it when the
//! interpreter sees Ctrl-C, so that a notebook's run ends with a `KeyboardInterrupt`
//! instead of running on.

use crate::error::Error;
use std::sync::atomic::{AtomicBool, Ordering};

/// A request to stop, shared between the run and whoever may ask it to stop.
#[derive(Debug, Default)]
pub struct Stop(AtomicBool);

/// A stop never requested: for runs that nobody interrupts.
pub static NEVER: Stop = Stop::new();

impl Stop {
    /// Not requested yet.
    pub const fn new() -> Stop {
        Stop(AtomicBool::new(false))
    }

    /// Asks the run to stop at its next poll.
    pub fn request(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether a stop was requested.
    pub fn requested(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// [`Error::Interrupted`] once a stop was requested: the run's poll.
    #[inline]
    pub fn check(&self) -> Result<(), Error> {
        if self.requested() {
            Err(Error::Interrupted)
        } else {
            Ok(())
        }
    }
}
