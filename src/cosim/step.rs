//! The communication step: from the current communication point by a step size, with the
//! internal step of the model, the last internal step shortened to land on the
//! communication point. The events of the step go back to the caller.

use super::error::{bad, SlaveError, SlaveResult};
use super::{Mode, Slave};
use crate::outputs::EventLog;

/// What a communication step did.
#[derive(Debug, Clone, Copy)]
pub struct Stepped<'a> {
    /// External time reached, s.
    pub time: f64,
    /// The events of the step (stick, slip, lift-off, touch-down, layer entry, solver cap).
    pub events: &'a EventLog,
}

impl Slave {
    /// The events of the last step (also after a failed one).
    pub fn events(&self) -> Option<&EventLog> {
        self.sim.as_ref().map(|s| s.events())
    }

    /// One communication step from external time `t` (the slave's time) by `h`. A
    /// failing internal step moves the slave to [`Mode::Error`].
    pub fn do_step(&mut self, t: f64, h: f64) -> SlaveResult<Stepped<'_>> {
        self.expect_mode(&[Mode::Stepping])?;
        let start = self.start_time;
        let Some(sim) = &mut self.sim else {
            return Err(bad("no simulation"));
        };
        sim.clear_events();
        let now = start + sim.time();
        if !t.is_finite() || !h.is_finite() || h < 0.0 {
            return Err(bad(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, the step size not negative"
            )));
        }
        if (t - now).abs() > 1e-9 * t.abs().max(1.0) {
            return Err(bad(format!(
                "currentCommunicationPoint = {t} s is not the FMU's time {now} s"
            )));
        }
        let target = (t + h - start).max(sim.time());
        match sim.advance_to(target) {
            Ok(()) => {
                for slot in &mut self.inputs {
                    slot.derivative_set = false;
                }
                let sim = self.sim.as_ref().expect("checked above");
                Ok(Stepped {
                    time: start + sim.time(),
                    events: sim.events(),
                })
            }
            Err(source) => {
                self.mode = Mode::Error;
                Err(SlaveError::StepFailed {
                    from: t,
                    step: h,
                    reached: self.time(),
                    source,
                })
            }
        }
    }
}
