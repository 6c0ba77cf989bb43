//! Sane limits on the size of what the command line runs, checked by counting before
//! anything runs: output rows (disk), internal steps (time) and sweep grid points
//! (memory and time). Past a limit the command is refused with the count and the way to
//! proceed (`--allow-large`); a count that does not fit an integer is always refused.

use crate::driver::communication_point_count;
use crate::error::Error;
use crate::scenario::Scenario;

/// Output rows of one run (about 0.6 kB a row in timeseries.csv: about 1.2 GB).
pub const MAX_ROWS: u64 = 2_000_000;
/// Internal steps of one run (about 7 min at 200 ns a step).
pub const MAX_STEPS: f64 = 2e9;
/// Points of a sweep grid.
pub const MAX_GRID: u64 = 10_000;
/// Points of a sweep grid even with `--allow-large`: every case is held in memory.
pub const HARD_MAX_GRID: u64 = 1_000_000;
/// Internal steps of a whole sweep (about 6 core-hours at 200 ns a step).
pub const MAX_SWEEP_STEPS: f64 = 1e11;

const ADVICE: &str = "pass --allow-large to run it anyway";

fn too_large(what: &str, count: impl ToString, limit: impl ToString) -> Error {
    Error::TooLarge {
        what: what.to_string(),
        count: count.to_string(),
        limit: limit.to_string(),
        advice: ADVICE.to_string(),
    }
}

/// Internal steps of `scenario`: `duration / solver.step` (a float: it may not fit an
/// integer).
pub fn steps(scenario: &Scenario) -> f64 {
    (scenario.duration / scenario.params.solver.step).ceil()
}

/// Checks one run: its output rows (the row at t = 0 and one per communication point)
/// and its internal steps. `allow_large` lifts the limits, not the countability.
pub fn check_run(scenario: &Scenario, allow_large: bool) -> Result<(), Error> {
    let points = communication_point_count(scenario.duration, scenario.output_interval)
        .and_then(|n| n.checked_add(1))
        .ok_or_else(|| Error::TooLarge {
            what: "the number of output rows".into(),
            count: format!("{:e}", scenario.duration / scenario.output_interval),
            limit: u64::MAX.to_string(),
            advice: "no run can write that many; raise output_interval".into(),
        })?;
    if allow_large {
        return Ok(());
    }
    if points > MAX_ROWS {
        return Err(too_large(
            &format!(
                "the number of output rows (duration {} s / output_interval {} s)",
                scenario.duration, scenario.output_interval
            ),
            points,
            MAX_ROWS,
        ));
    }
    let n = steps(scenario);
    if n > MAX_STEPS {
        return Err(too_large(
            &format!(
                "the number of internal steps (duration {} s / solver.step {} s)",
                scenario.duration, scenario.params.solver.step
            ),
            format!("{n:e}"),
            format!("{MAX_STEPS:e}"),
        ));
    }
    Ok(())
}

/// The number of grid points of value counts `counts`, refused past the limit (or past
/// [`HARD_MAX_GRID`] with `allow_large`) before a single case is built; overflow-safe.
pub fn check_grid(counts: &[u64], allow_large: bool) -> Result<u64, Error> {
    let limit = if allow_large { HARD_MAX_GRID } else { MAX_GRID };
    let total = counts.iter().try_fold(1u64, |acc, &n| acc.checked_mul(n));
    let text = || {
        counts
            .iter()
            .map(u64::to_string)
            .collect::<Vec<_>>()
            .join(" x ")
    };
    match total {
        Some(t) if t <= limit => Ok(t),
        Some(t) if t <= HARD_MAX_GRID => Err(too_large("the number of sweep points", t, limit)),
        _ => Err(Error::TooLarge {
            what: "the number of sweep points".into(),
            count: match total {
                Some(t) if counts.len() > 1 => format!("{} = {t}", text()),
                Some(t) => t.to_string(),
                None => format!("{} (more than 2^64)", text()),
            },
            limit: HARD_MAX_GRID.to_string(),
            advice:
                "every case is held in memory, so not even --allow-large runs it; split the sweep"
                    .into(),
        }),
    }
}

/// Checks a sweep's total work: the sum of its runs' internal steps.
pub fn check_sweep_work<'a>(
    cases: impl Iterator<Item = &'a Scenario>,
    allow_large: bool,
) -> Result<(), Error> {
    let total: f64 = cases.map(steps).sum();
    if !allow_large && total > MAX_SWEEP_STEPS {
        return Err(too_large(
            "the sweep's total number of internal steps",
            format!("{total:e}"),
            format!("{MAX_SWEEP_STEPS:e}"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_are_counted_without_overflow() {
        assert_eq!(check_grid(&[8, 2], false).unwrap(), 16);
        assert!(matches!(
            check_grid(&[100, 101], false),
            Err(Error::TooLarge { .. })
        ));
        assert_eq!(check_grid(&[100, 101], true).unwrap(), 10_100);
        assert!(check_grid(&[u64::MAX, u64::MAX], true).is_err());
        assert!(check_grid(&[1_000_000, 2], true).is_err());
    }
}
