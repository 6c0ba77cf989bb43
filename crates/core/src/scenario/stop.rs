//! A scenario's stopping rules (`"stop"`): a bit run ends when the wear flats reach a
//! length, when the drilled length reaches a footage, or when the ROP over a trailing
//! window falls below a floor (`docs/model.md` 14). The run's `duration` stays its cap; a
//! rule that can never trigger is refused, naming it.
//!
//! ```json
//! {"duration": 36000, "stop": {"wearflat": 3e-3, "drilled": 500, "rop_floor": 1.4e-3,
//!  "rop_window": 60}}
//! ```

use super::{err, number, object, Scenario};
use crate::error::Error;
use crate::numbers::G;
use serde_json::Value;

/// The fields of `stop`.
const FIELDS: [&str; 4] = ["wearflat", "drilled", "rop_floor", "rop_window"];

/// The trailing window of the ROP floor when none is given, s.
pub const DEFAULT_ROP_WINDOW: f64 = 60.0;

/// When a bit run ends before its duration. Every rule is optional.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StopRules {
    /// The wear flats' length that ends the run, m.
    pub wearflat: Option<f64>,
    /// The drilled length (footage) that ends the run, m.
    pub drilled: Option<f64>,
    /// The ROP floor, m/s: the run ends when the ROP over the trailing `rop_window` falls
    /// below it (checked at output points once a whole window has passed).
    pub rop_floor: Option<f64>,
    /// The ROP floor's trailing window, s. Default [`DEFAULT_ROP_WINDOW`].
    pub rop_window: Option<f64>,
}

impl StopRules {
    /// True when no rule is set.
    pub fn is_empty(&self) -> bool {
        self.wearflat.is_none() && self.drilled.is_none() && self.rop_floor.is_none()
    }

    /// The ROP floor's window, s.
    pub fn rop_window(&self) -> f64 {
        self.rop_window.unwrap_or(DEFAULT_ROP_WINDOW)
    }

    /// Parses the `stop` object.
    pub(super) fn parse(value: &Value) -> Result<StopRules, Error> {
        let mut rules = StopRules::default();
        for (key, v) in object("stop", value)? {
            let field = format!("stop.{key}");
            let x = Some(number(&field, v)?);
            match key.as_str() {
                "wearflat" => rules.wearflat = x,
                "drilled" => rules.drilled = x,
                "rop_floor" => rules.rop_floor = x,
                "rop_window" => rules.rop_window = x,
                _ => {
                    let hint = crate::suggest::did_you_mean(key, FIELDS.iter().copied());
                    return Err(err(
                        field,
                        format!("unknown rule{hint} (expected wearflat, drilled, rop_floor or rop_window)"),
                    ));
                }
            }
        }
        Ok(rules)
    }

    /// Refuses a rule that is out of range or can never trigger in `sc`.
    pub(super) fn validate(&self, sc: &Scenario) -> Result<(), Error> {
        let bit = &sc.params.bit;
        if let Some(l) = self.wearflat {
            if !(l > bit.wearflat) {
                return Err(err(
                    "stop.wearflat",
                    format!(
                        "{} m must exceed bit.wearflat ({} m): the flats only grow",
                        G(l),
                        G(bit.wearflat)
                    ),
                ));
            }
            if bit.wear_coefficient == 0.0 {
                return Err(err(
                    "stop.wearflat",
                    "can never trigger: bit.wear_coefficient is 0, so the flats keep bit.wearflat",
                ));
            }
        }
        if let Some(x) = self.drilled {
            if !(x > 0.0) {
                return Err(err("stop.drilled", format!("{} m must be positive", G(x))));
            }
        }
        if let Some(x) = self.rop_floor {
            if !(x > 0.0) {
                return Err(err(
                    "stop.rop_floor",
                    format!(
                        "{} m/s must be positive (a floor of 0 never triggers)",
                        G(x)
                    ),
                ));
            }
        }
        if let Some(w) = self.rop_window {
            if self.rop_floor.is_none() {
                return Err(err(
                    "stop.rop_window",
                    "has no effect without stop.rop_floor",
                ));
            }
            if !(w > 0.0) {
                return Err(err(
                    "stop.rop_window",
                    format!("{} s must be positive", G(w)),
                ));
            }
        }
        if self.rop_floor.is_some() {
            let w = self.rop_window();
            if w < sc.output_interval || w >= sc.duration {
                return Err(err(
                    "stop.rop_window",
                    format!(
                        "{} s can never complete: it must lie between output_interval ({} s) \
                         and duration ({} s)",
                        G(w),
                        G(sc.output_interval),
                        G(sc.duration)
                    ),
                ));
            }
        }
        Ok(())
    }
}
