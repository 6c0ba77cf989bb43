//! Many independent runs on all cores: a queue the cores take cases from (the longest
//! first when their costs are known), a progress bar on a terminal, results in the cases'
//! order. The studies, sweeps, regime maps and stability maps all run through it.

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
