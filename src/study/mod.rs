//! Reruns of the papers' studies (`docs/model.md` 10) and the sweep machinery they share:
//! many independent runs on all cores, averages from a settled state only, tables,
//! figures and a report written by the code at the time of the run.

pub mod cycle;
pub mod deviated;
pub mod distributed;
pub mod footage;
pub mod interbedded;
pub mod map;
pub mod plot;
pub mod quadrant;
pub mod regimes;
pub mod settle;
pub mod sweep;
pub mod topdrive;
pub mod well;
pub mod work_precision;

pub(crate) use crate::error::io_err as io;
pub use crate::parallel::{run_cases, run_cases_longest_first, run_distinct_cases};
pub use crate::tables::{csv, markdown_table, write_csv_with_units};

/// Relative change `|a - b| / max(|a|, |b|)`, 0 when both are 0.
pub fn relative_change(a: f64, b: f64) -> f64 {
    let m = a.abs().max(b.abs());
    if m == 0.0 {
        0.0
    } else {
        (a - b).abs() / m
    }
}

/// How often `a[i] > b[i]`, as "k of n units (mean difference x %)": the mean relative
/// difference keeps a tie won by a hair from reading as a trend.
pub fn count_above(a: &[f64], b: &[f64], unit: &str) -> String {
    let k = a.iter().zip(b).filter(|(x, y)| x > y).count();
    let diffs: Vec<f64> = a
        .iter()
        .zip(b)
        .filter(|(_, y)| **y != 0.0)
        .map(|(x, y)| x / y - 1.0)
        .collect();
    let mean = diffs.iter().sum::<f64>() / diffs.len().max(1) as f64;
    format!(
        "{k} of {} {unit} (mean difference {:+.1} %)",
        a.len(),
        100.0 * mean
    )
}

/// Whether `v` rises with its index, as "k of n steps up".
pub fn count_rising(v: &[f64]) -> String {
    let k = v.windows(2).filter(|w| w[1] > w[0]).count();
    format!("{k} of {} steps up", v.len().saturating_sub(1))
}

/// Off-bottom time fraction above which a run is reported as bit bounce, -: the
/// classifier's ([`regimes::classify::BOUNCE`]).
pub const BOUNCE_OFF_BOTTOM: f64 = regimes::classify::BOUNCE;

/// Whether a run's measures are those of bit bounce (the classifier's rule: off bottom
/// more than [`BOUNCE_OFF_BOTTOM`] of the time, and not jammed): its efficiency and MSE
/// describe bouncing, not better drilling.
pub fn is_bounce(s: &crate::measures::Summary) -> bool {
    regimes::classify::classify(s) == regimes::classify::Regime::BitBounce
}

/// The parameters of `base` that differ from the defaults, as "`name` = value" items (the
/// studies' reports say what they ran on).
pub fn base_description(base: &crate::scenario::Scenario) -> String {
    use crate::variables::{Access, VARIABLES};
    let default = crate::model::Params::default();
    let p = &base.params;
    let changed: Vec<String> = VARIABLES
        .iter()
        .filter_map(|v| {
            let (a, b) = match v.access {
                Access::RealParam(get, _) => (get(p).to_string(), get(&default).to_string()),
                Access::IntParam(get, _) => (get(p).to_string(), get(&default).to_string()),
                Access::BoolParam(get, _) => (get(p).to_string(), get(&default).to_string()),
                Access::StringParam(get, _) => (get(p).to_string(), get(&default).to_string()),
                _ => return None,
            };
            (a != b).then(|| format!("`{}` = {a}", v.name))
        })
        .collect();
    if changed.is_empty() {
        "the defaults".to_string()
    } else {
        format!("the defaults except {}", changed.join(", "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn longest_first_runs_every_case_once_and_keeps_the_cases_order() {
        let cases: Vec<u32> = (0..200).collect();
        let started = Mutex::new(Vec::new());
        // Costs that reverse the order, with ties: the runs start out of order.
        let out = run_cases_longest_first(
            &cases,
            false,
            "test",
            |&c| f64::from(c / 3),
            |&c| {
                started.lock().unwrap().push(c);
                Ok(3 * c + 1)
            },
        );
        let out: Vec<u32> = out.into_iter().map(Result::unwrap).collect();
        assert_eq!(out, cases.iter().map(|c| 3 * c + 1).collect::<Vec<_>>());
        let mut started = started.into_inner().unwrap();
        // The first run to start is one of the first the cores took: among the dearest.
        let cores = rayon::current_num_threads() as u32;
        assert!(
            started[0] + 3 * cores >= 200,
            "a cheap case started first: {}",
            started[0]
        );
        started.sort();
        assert_eq!(started, cases);
        let serial =
            run_cases_longest_first(&cases, true, "test", |&c| f64::from(c), |&c| Ok(3 * c + 1));
        assert_eq!(
            serial.into_iter().map(Result::unwrap).collect::<Vec<_>>(),
            out
        );
    }

    #[test]
    fn distinct_cases_run_once_and_every_case_gets_its_result() {
        let cases: Vec<u32> = (0..60).collect();
        let runs = Mutex::new(Vec::new());
        // Cases with the same remainder mod 7 are the same run.
        let out = run_distinct_cases(
            &cases,
            false,
            "test",
            |&c| c % 7,
            |&c| {
                runs.lock().unwrap().push(c);
                Ok(10 * (c % 7))
            },
        );
        let out: Vec<u32> = out.into_iter().map(Result::unwrap).collect();
        assert_eq!(out, cases.iter().map(|c| 10 * (c % 7)).collect::<Vec<_>>());
        let mut runs = runs.into_inner().unwrap();
        runs.sort();
        assert_eq!(runs, (0..7).collect::<Vec<_>>());
    }
}
