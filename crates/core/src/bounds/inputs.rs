//! The inputs' declared ranges (the variable table's `hookload` and `topdrive.speed`
//! rows), applied to every value an input takes, whichever face sets it: a scenario's
//! constant or table, `--set`, an input file, a stability map's axes, an FMU's input and
//! the line its derivative draws over a communication step.
//!
//! A table is linear between its rows and held outside them, so it stays in range when
//! every row does; a line `value + slope (t - from)` stays in range over an interval when
//! both its ends do.

use crate::error::Error;
use crate::inputs::InputSignal;
use crate::numbers::G;
use crate::variables::{self, Access, InputId, Variable};

/// The table row of input `id`.
pub fn variable(id: InputId) -> &'static Variable {
    variables::VARIABLES
        .iter()
        .find(|v| matches!(v.access, Access::Input(i, _) if i == id))
        .expect("every input has a row")
}

/// Why `x` is not a value of input `id` (None if it is): the value and the rule, with the
/// unit, e.g. "-1e9: must lie in [0, 1e8] N".
pub fn out_of_range(id: InputId, x: f64) -> Option<String> {
    if variables::input_range_contains(id, x) {
        return None;
    }
    let v = variable(id);
    Some(format!("{}: {} {}", G(x), v.range.rule(), v.unit))
}

/// Checks every value `signal` takes from time `from` on (a table: every row; a line:
/// its value at `from`, and a sloped line is refused, for it leaves any range in time).
/// The error names the input, `field` its path (`inputs.hookload`), with the row.
pub fn check_signal(id: InputId, signal: &InputSignal, field: &str) -> Result<(), Error> {
    let err = |field: String, message: String| Error::Scenario { field, message };
    match signal {
        InputSignal::Linear { value, slope, .. } => {
            if let Some(why) = out_of_range(id, *value) {
                return Err(err(field.to_string(), why));
            }
            if *slope != 0.0 {
                return Err(err(
                    field.to_string(),
                    format!("a slope of {} leaves the range in time", G(*slope)),
                ));
            }
        }
        InputSignal::Table(rows) => {
            for (i, &(_, x)) in rows.iter().enumerate() {
                if let Some(why) = out_of_range(id, x) {
                    return Err(err(format!("{field}[{i}][1]"), why));
                }
            }
        }
    }
    Ok(())
}

/// Checks that the line `value + slope (t - from)` of input `id` stays in range from
/// time `t0` to `t1` (an FMU's input with its derivative, over a communication step):
/// the reason, with the time it leaves the range, if it does not.
pub fn check_line(
    id: InputId,
    (value, slope, from): (f64, f64, f64),
    t0: f64,
    t1: f64,
) -> Result<(), String> {
    for t in [t0, t1] {
        let x = value + slope * (t - from);
        if let Some(why) = out_of_range(id, x) {
            let v = variable(id);
            return Err(format!(
                "`{}` = {} + {} (t - {}) is {why} at t = {} s: its derivative takes it out of range within the step",
                v.name,
                G(value),
                G(slope),
                G(from),
                G(t)
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At the bounds of each range, just outside, and for non-finite values.
    #[test]
    fn values_tables_and_lines_are_checked_against_the_rows_ranges() {
        let id = InputId::Hookload;
        assert!(check_signal(id, &InputSignal::constant(0.0), "h").is_ok());
        assert!(check_signal(id, &InputSignal::constant(1e8), "h").is_ok());
        for bad in [-1e9, 1e12, 1e8f64.next_up(), -0.1, f64::NAN] {
            let e = check_signal(id, &InputSignal::constant(bad), "inputs.hookload");
            assert!(
                matches!(&e, Err(Error::Scenario { field, .. }) if field == "inputs.hookload"),
                "{e:?}"
            );
        }
        let table = InputSignal::Table(vec![(0.0, 1.0), (1.0, 2.0), (2.0, 1000.0)]);
        match check_signal(InputId::TopdriveSpeed, &table, "inputs.topdrive.speed") {
            Err(Error::Scenario { field, message }) => {
                assert_eq!(field, "inputs.topdrive.speed[2][1]");
                assert!(
                    message.contains("1000: must lie in [-100, 100] rad/s"),
                    "{message}"
                );
            }
            other => panic!("{other:?}"),
        }
        // A line inside at both ends of a step is inside throughout; one end out is out.
        assert!(check_line(id, (1e3, -1e3, 0.0), 0.0, 1.0).is_ok());
        let e = check_line(id, (1e3, -1e3, 0.0), 0.0, 1.5).unwrap_err();
        assert!(
            e.contains("-500: must lie in [0, 1e8] N at t = 1.5 s"),
            "{e}"
        );
    }
}
