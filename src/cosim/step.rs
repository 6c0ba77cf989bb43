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
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            return Err(bad(format!(
                "currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, the step size positive (not negative, not zero)"
            )));
        }
        // The importer's time and ours may differ by the rounding of their sums: a part in
        // 1e9 of the simulated time, plus a few units in the last place of the time itself
        // (which dominate for a large start time, such as epoch seconds).
        let tolerance = 1e-9 * (now - start).abs().max(1.0) + 4.0 * ulp(t.abs().max(now.abs()));
        if (t - now).abs() > tolerance {
            return Err(bad(format!(
                "currentCommunicationPoint = {t} s is not the FMU's time {now} s"
            )));
        }
        let end = t + h;
        if end == t {
            return Err(bad(format!(
                "communicationStepSize = {h} s does not advance the time t = {t} s (below its resolution; use a smaller startTime)"
            )));
        }
        if let Some(stop) = self.stop_time {
            // Rounding of the importer's sum t + h is tolerated, no more.
            if end - stop > 4.0 * ulp(stop.abs()) + 1e-12 * (stop - start).abs().max(1.0) {
                return Err(bad(format!(
                    "a step to t = {end} s passes stopTime = {stop} s"
                )));
            }
        }
        let target = (end - start).max(sim.time());
        let step = sim.params().solver.step;
        if target <= sim.time() || target + step == target {
            return Err(bad(format!(
                "the step to t = {end} s cannot advance the simulated time {} s (too large for solver.step = {step} s)",
                sim.time()
            )));
        }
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

/// The distance from `x >= 0` to the next larger double.
fn ulp(x: f64) -> f64 {
    let next = f64::from_bits(x.to_bits() + 1);
    next - x
}
