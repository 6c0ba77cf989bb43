//! `simulate --input-file`: input signals from a CSV file as fmpy and fmusim take it, a
//! `time` column (s) and one column per input (`hookload` in N, `topdrive.speed` in
//! rad/s, `topdrive.torque` in N m), one header row, rows in non-decreasing time (a repeated time is a jump).
//!
//! Between rows the values are read as `--input-interpolation` says:
//! - `sampled` (the default, what fmpy's `simulate_fmu` does with a Co-Simulation FMU):
//!   the rows interpolated linearly at each communication point and held over the
//!   communication step, so the command line and an fmpy run of the FMU see the same
//!   inputs;
//! - `linear`: piecewise linear through the rows, as a scenario file's tables;
//! - `hold`: each row's value holds until the next row's time (zero-order hold).
//!
//! Before the first row the first value holds, after the last row the last.

use crate::driver::communication_points;
use crate::error::Error;
use crate::inputs::InputSignal;
use crate::limits::{read_text, MAX_INPUT_FILE_BYTES};
use crate::scenario::Scenario;
use crate::variables::{self, Access, InputId};
use clap::ValueEnum;
use std::path::Path;

/// How the rows of an input file are read between their times.
#[derive(ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum InputInterpolation {
    /// Linear between rows, sampled at each communication point and held over the step
    /// (fmpy's behaviour for a Co-Simulation FMU).
    #[default]
    Sampled,
    /// Piecewise linear between rows (as a scenario file's input tables).
    Linear,
    /// Each row's value until the next row's time (zero-order hold).
    Hold,
}

fn flag(path: &Path, message: impl Into<String>) -> Error {
    Error::Flag {
        flag: format!("--input-file {}", path.display()),
        message: message.into(),
    }
}

/// One input column: the input and its `(time, value)` rows.
pub type InputColumn = (InputId, Vec<(f64, f64)>);

/// The input columns of the CSV text `text`, in column order.
pub fn parse(path: &Path, text: &str) -> Result<Vec<InputColumn>, Error> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let (_, header) = lines.next().ok_or_else(|| {
        flag(
            path,
            "is empty: it needs a header row such as `time,topdrive.speed`",
        )
    })?;
    let names: Vec<&str> = header
        .split(',')
        .map(|c| c.trim().trim_matches('"'))
        .collect();
    let time_col = names
        .iter()
        .position(|&n| n == "time")
        .ok_or_else(|| flag(path, format!("has no `time` column (header: `{header}`)")))?;
    let mut columns: Vec<(usize, InputId)> = Vec::new();
    for (k, &name) in names.iter().enumerate() {
        if k == time_col {
            continue;
        }
        let id = match variables::by_name(name).map(|v| v.access) {
            Some(Access::Input(id, _)) => id,
            Some(_) => {
                return Err(flag(
                    path,
                    format!(
                        "column `{name}` is not an input (the inputs are {})",
                        variables::input_list()
                    ),
                ))
            }
            None => {
                let hint = crate::suggest::did_you_mean(name, variables::input_names());
                return Err(flag(
                    path,
                    format!(
                        "unknown column `{name}`{hint} (the inputs are {})",
                        variables::input_list()
                    ),
                ));
            }
        };
        if columns.iter().any(|&(_, other)| other == id) {
            return Err(flag(path, format!("column `{name}` appears twice")));
        }
        columns.push((k, id));
    }
    if columns.is_empty() {
        return Err(flag(
            path,
            format!("has no input column ({})", variables::input_list()),
        ));
    }
    let mut tables: Vec<Vec<(f64, f64)>> = vec![Vec::new(); columns.len()];
    let mut last_time = f64::NEG_INFINITY;
    for (line_index, line) in lines {
        let line_no = line_index + 1;
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(flag(
                path,
                format!(
                    "line {line_no} has {} cells, the header {}",
                    cells.len(),
                    names.len()
                ),
            ));
        }
        let number = |k: usize| -> Result<f64, Error> {
            cells[k]
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    flag(
                        path,
                        format!(
                            "line {line_no}, column `{}`: `{}` is not a finite number",
                            names[k], cells[k]
                        ),
                    )
                })
        };
        let t = number(time_col)?;
        if t < last_time {
            return Err(flag(path, format!("line {line_no}: time {} comes before the previous row's {}: times must not decrease", crate::numbers::G(t), crate::numbers::G(last_time))));
        }
        last_time = t;
        for (table, &(k, id)) in tables.iter_mut().zip(&columns) {
            let x = number(k)?;
            if let Some(why) = crate::limits::inputs::out_of_range(id, x) {
                return Err(flag(
                    path,
                    format!("line {line_no}, column `{}`: {why}", names[k]),
                ));
            }
            table.push((t, x));
        }
    }
    if tables[0].is_empty() {
        return Err(flag(path, "has a header but no rows"));
    }
    Ok(columns.into_iter().map(|(_, id)| id).zip(tables).collect())
}

/// The signal of one input column, read as `mode` says, for the communication points of
/// `scenario` (duration and output interval already final).
pub fn signal(
    points: Vec<(f64, f64)>,
    mode: InputInterpolation,
    scenario: &Scenario,
) -> InputSignal {
    match mode {
        InputInterpolation::Linear => InputSignal::Table(points),
        InputInterpolation::Hold => InputSignal::held(&points),
        InputInterpolation::Sampled => {
            let linear = InputSignal::Table(points);
            let samples: Vec<(f64, f64)> = std::iter::once(0.0)
                .chain(communication_points(
                    scenario.duration,
                    scenario.output_interval,
                ))
                .map(|t| (t, linear.at(t)))
                .collect();
            InputSignal::held(&samples)
        }
    }
}

/// Reads `path` and replaces the inputs of `scenario` that it has columns for.
pub fn apply(path: &Path, mode: InputInterpolation, scenario: &mut Scenario) -> Result<(), Error> {
    let text = read_text(path, MAX_INPUT_FILE_BYTES)?;
    for (id, points) in parse(path, &text)? {
        let s = signal(points, mode, scenario);
        match id {
            InputId::Hookload => scenario.set_hookload(s),
            InputId::TopdriveSpeed => scenario.topdrive_speed = s,
            InputId::TopdriveTorque => scenario.topdrive_torque = s,
        }
    }
    Ok(())
}
