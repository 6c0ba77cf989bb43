//! Sane limits on the size of a run or a sweep, checked by counting before anything runs:
//! output rows (disk or memory), internal steps (time) and sweep grid points (memory and
//! time). Past a limit the run is refused with the count and the face's way to proceed
//! ([`Allow`]); a count that does not fit an integer is always refused.

use super::Allow;
use crate::driver::communication_point_count;
use crate::error::Error;
use crate::numbers::G;
use crate::scenario::Scenario;

/// Output rows of one run (about 0.6 kB a row in timeseries.csv: about 1.2 GB; 29 floats
/// a row in the Python package's frame: about 460 MB).
pub const MAX_ROWS: u64 = 2_000_000;
/// Internal steps of one run (about 7 min at 200 ns a step).
pub const MAX_STEPS: f64 = 2e9;
/// Points of a sweep grid (or a stability map's).
pub const MAX_GRID: u64 = 10_000;
/// Points of a grid even with the limits lifted: every case is held in memory.
pub const HARD_MAX_GRID: u64 = 1_000_000;
/// Internal steps of a whole sweep (about 6 core-hours at 200 ns a step).
pub const MAX_SWEEP_STEPS: f64 = 1e11;

/// Internal steps of `scenario`: `duration / solver.step` (a float: it may not fit an
/// integer).
pub fn steps(scenario: &Scenario) -> f64 {
    (scenario.duration / scenario.params.solver.step).ceil()
}

/// Checks one run: its output rows (the row at t = 0 and one per communication point)
/// and its internal steps; returns the rows. `allow` lifts the limits, not the
/// countability.
pub fn check_run(scenario: &Scenario, allow: Allow) -> Result<u64, Error> {
    let rows = communication_point_count(scenario.duration, scenario.output_interval)
        .and_then(|n| n.checked_add(1))
        .ok_or_else(|| Error::TooLarge {
            what: "the number of output rows".into(),
            count: G(scenario.duration / scenario.output_interval).to_string(),
            limit: u64::MAX.to_string(),
            advice: "no run can write that many; raise output_interval".into(),
        })?;
    if allow.large {
        return Ok(rows);
    }
    if rows > MAX_ROWS {
        return Err(allow.too_large(
            &format!(
                "the number of output rows (duration {} s / output_interval {} s)",
                G(scenario.duration),
                G(scenario.output_interval)
            ),
            rows,
            MAX_ROWS,
        ));
    }
    let n = steps(scenario);
    if n > MAX_STEPS {
        return Err(allow.too_large(
            &format!(
                "the number of internal steps (duration {} s / solver.step {} s)",
                G(scenario.duration),
                G(scenario.params.solver.step)
            ),
            G(n),
            G(MAX_STEPS),
        ));
    }
    Ok(rows)
}

/// The number of grid points of value counts `counts`, refused past the limit (or past
/// [`HARD_MAX_GRID`] with the limits lifted) before a single case is built;
/// overflow-safe. `what` names the grid ("sweep points", "map points").
pub fn check_grid(counts: &[u64], allow: Allow, what: &str) -> Result<u64, Error> {
    let limit = if allow.large { HARD_MAX_GRID } else { MAX_GRID };
    let total = counts.iter().try_fold(1u64, |acc, &n| acc.checked_mul(n));
    let text = || {
        counts
            .iter()
            .map(u64::to_string)
            .collect::<Vec<_>>()
            .join(" x ")
    };
    let what = format!("the number of {what}");
    match total {
        Some(t) if t <= limit => Ok(t),
        Some(t) if t <= HARD_MAX_GRID => Err(allow.too_large(&what, t, limit)),
        _ => Err(allow.refused(
            &what,
            match total {
                Some(t) if counts.len() > 1 => format!("{} = {t}", text()),
                Some(t) => t.to_string(),
                None => format!("{} (more than 2^64)", text()),
            },
            HARD_MAX_GRID,
            "every case is held in memory; split the grid",
        )),
    }
}

/// Checks a sweep's total work: the sum of its runs' internal steps.
pub fn check_sweep_work<'a>(
    cases: impl Iterator<Item = &'a Scenario>,
    allow: Allow,
) -> Result<(), Error> {
    let total: f64 = cases.map(steps).sum();
    if !allow.large && total > MAX_SWEEP_STEPS {
        return Err(allow.too_large(
            "the sweep's total number of internal steps",
            G(total),
            G(MAX_SWEEP_STEPS),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_are_counted_without_overflow() {
        let (strict, lifted) = (Allow::cli(false), Allow::cli(true));
        assert_eq!(check_grid(&[8, 2], strict, "points").unwrap(), 16);
        assert!(matches!(
            check_grid(&[100, 101], strict, "points"),
            Err(Error::TooLarge { .. })
        ));
        assert_eq!(check_grid(&[100, 101], lifted, "points").unwrap(), 10_100);
        assert!(check_grid(&[u64::MAX, u64::MAX], lifted, "points").is_err());
        assert!(check_grid(&[1_000_000, 2], lifted, "points").is_err());
    }

    /// The advice is the face's own way past the limit.
    #[test]
    fn the_advice_names_the_faces_own_switch() {
        let big = Scenario {
            duration: 1e9,
            ..Scenario::default()
        };
        for (allow, how) in [
            (Allow::cli(false), "--allow-large"),
            (Allow::python(false), "allow_large=True"),
        ] {
            let text = check_run(&big, allow).unwrap_err().to_string();
            assert!(text.contains(how) && text.contains("1e9"), "{text}");
        }
        assert_eq!(check_run(&big, Allow::cli(true)).unwrap(), 100_000_000_001);
    }
}
