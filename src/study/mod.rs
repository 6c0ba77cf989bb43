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
pub mod work_precision;

pub(crate) use crate::error::io_err as io;
use crate::error::Error;

/// Runs `f` on every case, in parallel on all cores unless `serial`, with a progress bar on
/// a terminal; results keep the cases' order. The cases start in their order (see
/// [`run_cases_longest_first`]).
pub fn run_cases<C: Sync, R: Send>(
    cases: &[C],
    serial: bool,
    label: &str,
    f: impl Fn(&C) -> Result<R, Error> + Sync,
) -> Vec<Result<R, Error>> {
    run_cases_longest_first(cases, serial, label, |_| 0.0, f)
}

/// [`run_cases`] with the cases started from one queue in decreasing `cost` (an estimate
/// of a case's CPU time in any unit; equal costs keep the cases' order): every core takes
/// the next case as it becomes free, so a long case starts early instead of last, and the
/// cores end together to within about one short case. (Rayon's halving of the list gave
/// one core 59 % of the distributed study's CPU time in one run.) Results keep the cases'
/// order and do not depend on the order of the runs: every case is a run of its own.
pub fn run_cases_longest_first<C: Sync, R: Send>(
    cases: &[C],
    serial: bool,
    label: &str,
    cost: impl Fn(&C) -> f64,
    f: impl Fn(&C) -> Result<R, Error> + Sync,
) -> Vec<Result<R, Error>> {
    let bar = indicatif::ProgressBar::new(cases.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} runs, {elapsed} elapsed, about {eta} left",
        )
        .expect("a valid template")
        .progress_chars("=> "),
    );
    bar.set_message(label.to_string());
    let one = |c: &C| {
        let r = f(c);
        bar.inc(1);
        r
    };
    let out = if serial {
        cases.iter().map(one).collect()
    } else {
        let costs: Vec<f64> = cases.iter().map(cost).collect();
        let mut order: Vec<usize> = (0..cases.len()).collect();
        order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
        queue(&order, |i| one(&cases[i]))
    };
    bar.finish_and_clear();
    out
}

/// [`run_cases`] that runs each distinct case once: a case whose `key` equals an earlier
/// case's (the same scenario) takes that run's result. Results keep the cases' order.
pub fn run_distinct_cases<C: Sync, K: PartialEq, R: Send + Clone>(
    cases: &[C],
    serial: bool,
    label: &str,
    key: impl Fn(&C) -> K,
    f: impl Fn(&C) -> Result<R, Error> + Sync,
) -> Vec<Result<R, Error>> {
    let keys: Vec<K> = cases.iter().map(key).collect();
    // For every case, the first case with its key (itself when it is the first).
    let first: Vec<usize> = (0..keys.len())
        .map(|i| keys[..i].iter().position(|k| *k == keys[i]).unwrap_or(i))
        .collect();
    let distinct: Vec<&C> = (0..cases.len())
        .filter(|&i| first[i] == i)
        .map(|i| &cases[i])
        .collect();
    let results = run_cases(&distinct, serial, label, |c| f(c));
    // Position of each distinct case among the distinct ones.
    let mut slot = vec![0; cases.len()];
    let mut n = 0;
    for i in 0..cases.len() {
        if first[i] == i {
            slot[i] = n;
            n += 1;
        }
    }
    first.iter().map(|&j| results[slot[j]].clone()).collect()
}

/// Runs `job(i)` for every `i` of `order` on all of rayon's threads, each taking the next
/// index of `order` when it is free; the results by index `0..order.len()`.
fn queue<R: Send>(order: &[usize], job: impl Fn(usize) -> R + Sync) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let next = AtomicUsize::new(0);
    let done: Mutex<Vec<(usize, R)>> = Mutex::new(Vec::with_capacity(order.len()));
    rayon::scope(|s| {
        for _ in 0..rayon::current_num_threads().min(order.len()) {
            s.spawn(|_| {
                let mut mine = Vec::new();
                while let Some(&i) = order.get(next.fetch_add(1, Ordering::Relaxed)) {
                    mine.push((i, job(i)));
                }
                done.lock().expect("no job panicked").extend(mine);
            });
        }
    });
    let mut done = done.into_inner().expect("no job panicked");
    done.sort_by_key(|&(i, _)| i);
    done.into_iter().map(|(_, r)| r).collect()
}

/// Relative change `|a - b| / max(|a|, |b|)`, 0 when both are 0.
pub fn relative_change(a: f64, b: f64) -> f64 {
    let m = a.abs().max(b.abs());
    if m == 0.0 {
        0.0
    } else {
        (a - b).abs() / m
    }
}

/// A Markdown table.
pub fn markdown_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut t = format!(
        "| {} |\n|{}\n",
        header.join(" | "),
        " --- |".repeat(header.len())
    );
    for r in rows {
        t.push_str(&format!("| {} |\n", r.join(" | ")));
    }
    t
}

/// A CSV document from a header and rows.
pub fn csv(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut t = header.join(",") + "\n";
    for r in rows {
        t.push_str(&(r.join(",") + "\n"));
    }
    t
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

/// Writes the CSV at `path` and its units sidecar `<stem>.units.json` (`{column: unit}`,
/// SI, an empty unit for a dimensionless or non-numeric column).
pub fn write_csv_with_units(
    path: &std::path::Path,
    columns: &[(&str, &str)],
    rows: &[Vec<String>],
) -> Result<(), Error> {
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    std::fs::write(path, csv(&header, rows)).map_err(|e| io(path, e))?;
    let units: serde_json::Map<String, serde_json::Value> = columns
        .iter()
        .map(|(c, u)| (c.to_string(), serde_json::Value::from(*u)))
        .collect();
    let sidecar = path.with_extension("units.json");
    let text = serde_json::to_string_pretty(&units).expect("plain data") + "\n";
    std::fs::write(&sidecar, text).map_err(|e| io(&sidecar, e))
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
