//! The communication step: from the current communication point by a step size, with the
//! internal step of the model, the last internal step shortened to land on the
//! communication point. The events of the step go back to the caller.
//!
//! With early return (FMI 3.0 `earlyReturnAllowed`), the step stops at the end of the
//! first internal step in which the bit sticks, slips, lifts off, touches down, reaches or
//! leaves the depth-of-cut limit, or enters a layer; the event is also located inside that
//! internal step, by linear interpolation to the zero crossing of its indicator: the bit
//! speed for stick and slip (a stick: its deceleration in the step before), the depth of
//! cut between the midpoints for lift-off and touch-down, the depth of cut less
//! `bit.doc_limit` for the limit (through the bit body: the step's end or start), the bit
//! tip's depth less the depth of the layer boundary it crossed for a layer entry
//! (tests/event_location.rs measures each against a finer run).

use super::error::{bad, SlaveError, SlaveResult};
use super::{Mode, Slave};
use crate::model::Formation;
use crate::numbers::G;
use crate::outputs::{EventKind, EventLog, Outputs};
use crate::sim::{Simulation, Target};

/// What a communication step did.
#[derive(Debug, Clone, Copy)]
pub struct Stepped<'a> {
    /// External time reached, s (before the requested end if the step returned early).
    pub time: f64,
    /// The events of the step (stick, slip, lift-off, touch-down, depth-of-cut limit
    /// reached or left, layer entry, solver cap).
    pub events: &'a EventLog,
    /// The step returned early, at the event [`Stepped::located`].
    pub early_return: bool,
    /// With an early return: the event and its time located inside the internal step (a
    /// lift-off, touch-down, limit or layer entry: or in the half step before it, where its
    /// indicator, evaluated at the steps' midpoints, crossed).
    pub located: Option<(EventKind, f64)>,
}

/// Whether an event stops a step that may return early.
pub fn stops_early(kind: EventKind) -> bool {
    match kind {
        EventKind::Stick
        | EventKind::Slip
        | EventKind::LiftOff
        | EventKind::TouchDown
        | EventKind::DocLimitReached
        | EventKind::DocLimitLeft
        | EventKind::LayerEntry => true,
        EventKind::SolverCap => false,
    }
}

/// The time in `[t0, t1]` where the line through `(t0, a)` and `(t1, b)` crosses zero
/// (`t1` if it does not).
fn crossing(t0: f64, a: f64, t1: f64, b: f64) -> f64 {
    if a != b && a * b <= 0.0 {
        (t0 + (t1 - t0) * a / (a - b)).clamp(t0, t1)
    } else {
        t1
    }
}

/// The time where the line through `(t0, a)` and `(t1, b)` crosses zero, clamped to
/// `[lo, t1]` (`t1` if the line is flat): for an indicator that may have crossed before
/// `t0`, as far back as `lo`.
fn line_crossing(lo: f64, t0: f64, a: f64, t1: f64, b: f64) -> f64 {
    let t = t0 + (t1 - t0) * a / (a - b);
    if a != b && t.is_finite() {
        t.clamp(lo, t1)
    } else {
        t1
    }
}

/// What locating an event needs besides the outputs.
struct Model<'a> {
    formation: &'a Formation,
    doc_limit: f64,
    /// The internal step before `t0`, s (0 at the start).
    previous_step: f64,
}

/// Locates event `kind` inside the internal step from `(t0, before)` to `(t1, after)`;
/// `earlier` is the time and bit speed one internal step before `t0`, if known.
///
/// A sticking bit's speed is set to exactly zero at the step's end, so the line through
/// the step's ends would always place a stick there; the bit's deceleration before the
/// step, extrapolated to zero speed, locates it inside the step instead.
///
/// The contact, the depth-of-cut limit and the layer are decided at each step's
/// midpoint, so these events lie between the midpoint of the step before and this step's:
/// the depth of cut (a midpoint value) is interpolated between the two midpoints (to 0 for
/// lift-off and touch-down, to the limit for the limit); the tip's depth (an end-of-step
/// value) between the step's ends, extrapolated back to the midpoint before where the tip
/// crossed in the second half of the step before. The tip at the step's end lies in the
/// layer entered (moving down it is past the midpoint, moving up short of it), whose
/// boundary on the side it came from is the one crossed.
///
/// The limit is reached through the bit body, whose velocity-level law closes the gap over
/// the step: at the step's end, by construction. A limit left while the midpoint before was
/// short of it had been held by the body, which put the bit on the limit at the step's
/// start: the last time known on it, where the leaving is located (interpolating the two
/// midpoints, both short of the limit, would say nothing).
fn locate(
    kind: EventKind,
    earlier: Option<(f64, f64)>,
    t0: f64,
    before: &Outputs,
    t1: f64,
    after: &Outputs,
    model: &Model,
) -> f64 {
    match kind {
        EventKind::Stick => match earlier {
            Some((te, ve)) if te < t0 && before.bit_speed > 0.0 && before.bit_speed < ve => {
                let slope = (before.bit_speed - ve) / (t0 - te);
                (t0 - before.bit_speed / slope).clamp(t0, t1)
            }
            _ => crossing(t0, before.bit_speed, t1, after.bit_speed),
        },
        EventKind::Slip => crossing(t0, before.bit_speed, t1, after.bit_speed),
        EventKind::LiftOff | EventKind::TouchDown => {
            let (m0, m1) = (t0 - 0.5 * model.previous_step, 0.5 * (t0 + t1));
            line_crossing(m0, m0, before.depth_of_cut, m1, after.depth_of_cut)
        }
        // The body reaches the limit on the rock it rides on (its ramp's envelope), which
        // the cutters' depth of cut does not show where the ramp lifts the bit ahead of a
        // ledge: its velocity-level law closes the gap over the step, at the step's end.
        EventKind::DocLimitReached => t1,
        EventKind::DocLimitLeft if before.depth_of_cut < model.doc_limit => t0,
        EventKind::DocLimitLeft => {
            let (m0, m1) = (t0 - 0.5 * model.previous_step, 0.5 * (t0 + t1));
            let (a, b) = (before.depth_of_cut, after.depth_of_cut);
            line_crossing(m0, m0, a - model.doc_limit, m1, b - model.doc_limit)
        }
        EventKind::LayerEntry => {
            let (d0, d1) = (before.bit_depth, after.bit_depth);
            match model.formation.entered_through(d1, d1 > d0) {
                Some(boundary) => {
                    let lo = t0 - 0.5 * model.previous_step;
                    line_crossing(lo, t0, d0 - boundary, t1, d1 - boundary)
                }
                None => t1,
            }
        }
        EventKind::SolverCap => t1,
    }
}

impl Slave {
    /// The events of the last step (also after a failed one).
    pub fn events(&self) -> Option<&EventLog> {
        self.sim.as_ref().map(|s| s.events())
    }

    /// One communication step from external time `t` (the slave's time) by `h`. A
    /// failing internal step moves the slave to [`Mode::Error`].
    pub fn do_step(&mut self, t: f64, h: f64) -> SlaveResult<Stepped<'_>> {
        self.step_until(t, h, false)
    }

    /// [`Slave::do_step`] that may return early, at the first stopping event
    /// ([`stops_early`]).
    pub fn step_until(&mut self, t: f64, h: f64, early: bool) -> SlaveResult<Stepped<'_>> {
        if self.mode != Mode::Stepping {
            self.expect_mode(&[Mode::Stepping])?;
        }
        let start = self.start_time;
        let Some(sim) = &mut self.sim else {
            return Err(bad("no simulation"));
        };
        sim.clear_events();
        let now = start + sim.time();
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(bad(format!(
                "currentCommunicationPoint = {} and communicationStepSize = {} must be finite, the step size positive (not negative, not zero)", G(t), G(h)
            )));
        }
        // The importer's time and ours may differ by the rounding of their sums: a part in
        // 1e9 of the simulated time, plus a few units in the last place of the time itself
        // (which dominate for a large start time, such as epoch seconds).
        // (An importer that keeps the time as the FMU does passes it exactly: no tolerance.)
        let tolerance = 1e-9 * (now - start).abs().max(1.0) + 4.0 * ulp(t.abs().max(now.abs()));
        if t != now && (t - now).abs() > tolerance {
            return Err(bad(format!(
                "currentCommunicationPoint = {} s is not the FMU's time {} s",
                G(t),
                G(now)
            )));
        }
        let end = t + h;
        if end == t {
            return Err(bad(format!(
                "communicationStepSize = {} s does not advance the time t = {} s (below its resolution; use a smaller startTime)", G(h), G(t)
            )));
        }
        if let Some(stop) = self.stop_time {
            // Rounding of the importer's sum t + h is tolerated, no more.
            if end - stop > 4.0 * ulp(stop.abs()) + 1e-12 * (stop - start).abs().max(1.0) {
                return Err(bad(format!(
                    "a step to t = {} s passes stopTime = {} s",
                    G(end),
                    G(stop)
                )));
            }
        }
        // The step ends at the FMU's time plus `h` (the importer's `t` is that time, up to
        // the rounding of its own sums, accepted above), on the grid of whole internal
        // steps if it lies within a few units in the last place of the external time of
        // one (docs/cosimulation.md 4): `t += h`, `k h` and integer-nanosecond importers
        // then take the same internal steps, and one long step the same as many short ones.
        // An importer whose own sums drift from the FMU's time by more than half the
        // tolerance (`t += h` at epoch seconds, where each sum rounds the same way) is
        // followed instead, to its `t + h`, before its drift would be refused.
        let step = sim.params().solver.step;
        let (wanted, slack) = if (t - now).abs() <= 0.5 * tolerance {
            (sim.time() + h, 4.0 * ulp(end.abs().max(now.abs())))
        } else {
            (end - start, 0.0)
        };
        let target = match sim.target(wanted, slack) {
            Ok(target) => target,
            Err(_) => {
                return Err(bad(format!(
                    "the step to t = {end} s cannot advance the simulated time {} s",
                    sim.time()
                )))
            }
        };
        let to = sim.target_time(target);
        if to + step == to {
            return Err(bad(format!(
                "the step to t = {} s cannot advance the simulated time {} s (too large for solver.step = {} s)",
                G(end),
                G(sim.time()),
                G(step)
            )));
        }
        super::inputs::check_lines(&self.inputs, sim.time(), to)?;
        // Without early return, the internal steps are `advance_to_target`'s own (which
        // `advance_to_event` takes too): no per-step bookkeeping.
        let result = if early {
            advance_to_event(sim, target, true)
        } else {
            sim.advance_to_target(target).map(|()| None)
        };
        match result {
            Ok(located) => {
                let located = located.map(|(kind, at)| (kind, start + at));
                for slot in &mut self.inputs {
                    slot.derivative_set = false;
                }
                let sim = self.sim.as_ref().expect("checked above");
                let early_return = located.is_some() && !sim.reached(target);
                Ok(Stepped {
                    // A whole step ends on the grid point taken for the importer's end: the
                    // time reached is that end, as the importer formed it (the grid point may
                    // differ from it by the few units in the last place the grid allows).
                    time: if early_return {
                        start + sim.time()
                    } else {
                        end
                    },
                    events: sim.events(),
                    early_return,
                    located,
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

/// Advances `sim` to `target` in internal steps as [`Simulation::advance_to_target`] takes
/// them (so that results are the same), one at a time; with `early`, stops after the first
/// internal step with a stopping event ([`stops_early`]) and returns it with its time
/// located inside that step (simulated time, s).
pub fn advance_to_event(
    sim: &mut Simulation,
    target: Target,
    early: bool,
) -> Result<Option<(EventKind, f64)>, crate::Error> {
    let mut earlier: Option<(f64, f64)> = None;
    while !sim.reached(target) {
        // Only an early-return step needs the outputs before the internal step.
        let (t0, before) = (
            sim.time(),
            if early {
                *sim.outputs()
            } else {
                Outputs::default()
            },
        );
        let previous_step = sim.state().last_step;
        let seen = sim.events().events().len();
        sim.step_toward(target)?;
        if early {
            let new = &sim.events().events()[seen..];
            if let Some(e) = new.iter().find(|e| stops_early(e.kind)) {
                let t1 = sim.time();
                let model = Model {
                    formation: sim.formation(),
                    doc_limit: sim.params().bit.doc_limit,
                    previous_step,
                };
                let at = locate(e.kind, earlier, t0, &before, t1, sim.outputs(), &model);
                return Ok(Some((e.kind, at)));
            }
            earlier = Some((t0, before.bit_speed));
        }
    }
    Ok(None)
}

/// The distance from `x >= 0` to the next larger double.
fn ulp(x: f64) -> f64 {
    let next = f64::from_bits(x.to_bits() + 1);
    next - x
}
