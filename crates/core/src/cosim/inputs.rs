//! The inputs of a co-simulation slave, keyed by [`InputId`], each with its interpolation:
//! the line `value + slope (t - from)` (an [`InputSignal::Linear`]).
//!
//! - Setting an input starts a new line at the current time with the given value; its
//!   slope becomes 0 unless a derivative was (or is, later) set for that input at the same
//!   communication point.
//! - Setting a derivative (order 1) sets the slope of the line from the current time on,
//!   keeping the input's current value.
//! - Derivatives belong to the communication step they were set for (the FMI standards
//!   set inputs and their derivatives "with respect to the beginning of a communication
//!   time step"): after each step the marks are cleared, so the next set without a
//!   derivative makes the input constant. An input not set at all keeps its line.

use crate::inputs::InputSignal;
use crate::variables::{Access, InputId, VARIABLES};
use serde::{Deserialize, Serialize};

/// One input's line and whether its derivative was set at the current communication point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputSlot {
    /// Value at `from`.
    pub value: f64,
    /// Slope, per second.
    pub slope: f64,
    /// Simulation time the line starts, s.
    pub from: f64,
    /// A derivative was set since the last step.
    pub derivative_set: bool,
}

impl InputSlot {
    fn start(value: f64) -> Self {
        InputSlot {
            value,
            slope: 0.0,
            from: 0.0,
            derivative_set: false,
        }
    }

    /// The signal for the core.
    pub fn signal(&self) -> InputSignal {
        InputSignal::Linear {
            value: self.value,
            slope: self.slope,
            from: self.from,
        }
    }

    /// A new value from `now` on (the slope stays only if a derivative was set now).
    pub fn set_value(&mut self, now: f64, x: f64) {
        self.value = x;
        self.from = now;
        if !self.derivative_set {
            self.slope = 0.0;
        }
    }

    /// A new slope from `now` on, keeping the current value.
    pub fn set_slope(&mut self, now: f64, slope: f64) {
        self.value = self.signal().at(now);
        self.from = now;
        self.slope = slope;
        self.derivative_set = true;
    }
}

/// The inputs, indexed by [`InputId`].
pub type Inputs = [InputSlot; crate::variables::INPUTS];

/// Every input at its start value from the variable table.
pub fn start_inputs() -> Inputs {
    let mut slots = [InputSlot::start(0.0); crate::variables::INPUTS];
    for v in VARIABLES {
        if let Access::Input(id, start) = v.access {
            slots[id as usize] = InputSlot::start(start);
        }
    }
    slots
}

/// Checks that every input's line stays in its range over the step from simulated time
/// `t0` to `t1` (only a line with a slope, from a derivative, can leave it): a step that
/// would drive an input out of range is refused before it starts.
#[inline]
pub fn check_lines(inputs: &Inputs, t0: f64, t1: f64) -> super::SlaveResult {
    for (k, slot) in inputs.iter().enumerate() {
        if slot.slope != 0.0 {
            let id = InputId::ALL[k];
            crate::limits::inputs::check_line(id, (slot.value, slot.slope, slot.from), t0, t1)
                .map_err(super::error::bad)?;
        }
    }
    Ok(())
}

/// The slot of input `id`.
pub fn slot(inputs: &Inputs, id: InputId) -> &InputSlot {
    &inputs[id as usize]
}
