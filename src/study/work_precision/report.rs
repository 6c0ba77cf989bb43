//! The work-precision report: `performance.md` with its tables, a CSV and one figure per
//! measure (log10 error against log10 CPU time, PNG and SVG) in `performance/`, written
//! by `drillsim study work-precision --out docs` at the time of the run.

use super::{
    observed_order, run_all, values, CaseData, Regime, CASES, CLOCK, CYCLE_WAIT, DR_STICK_SLIP_RPM,
    FLOOR_STEP, MEASURES, MIN_SLIP, REFERENCE_STEP, STEADY_DAMPING, STEADY_RPM, STEPS,
};
use crate::error::Error;
use crate::scenario::Scenario;
use crate::study::plot::{line_chart, Series};
use crate::study::{csv, io, markdown_table, relative_change};
use std::fmt::Write;
use std::path::Path;

/// The accuracy the recommendation asks of average ROP, efficiency and stick fraction
/// (relative, relative, absolute): the 1 %.
pub const TOLERANCE: f64 = 0.01;

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next().map(str::to_string))
        .unwrap_or_else(|| "unknown".into())
}

fn slug(name: &str) -> String {
    name.replace(' ', "_")
}

fn sci(x: f64) -> String {
    format!("{x:.2e}")
}

/// One row per run: the reference first (its error column says so), then coarse to fine.
fn rows(data: &[CaseData]) -> Vec<Vec<String>> {
    let mut rows = Vec::new();
    for d in data {
        let errors: Vec<Option<[f64; 4]>> = std::iter::once(None)
            .chain(d.errors().into_iter().map(Some))
            .collect();
        for (p, e) in std::iter::once(&d.reference).chain(&d.points).zip(errors) {
            let v = values(&p.summary);
            let mut row = vec![
                d.case.label(),
                format!("{:e}", p.step),
                p.steps.to_string(),
                format!("{:.3}", p.cpu_seconds),
                format!("{:.0}", 1e9 * p.cpu_seconds / p.steps as f64),
                format!("{:.4}", p.window.0),
                format!("{:.4}", p.window.1),
                if p.whole_cycles {
                    p.cycles.to_string()
                } else {
                    "-".into()
                },
            ];
            for k in 0..4 {
                row.push(format!("{:.6}", v[k]));
                row.push(e.map_or("reference".into(), |e| sci(e[k])));
            }
            rows.push(row);
        }
    }
    rows
}

fn header() -> Vec<String> {
    let mut h: Vec<String> = [
        "case",
        "step_s",
        "steps",
        "cpu_s",
        "cpu_ns_per_step",
        "window_start_s",
        "window_end_s",
        "cycles",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for (name, unit, relative) in MEASURES {
        h.push(format!("{}_{}", slug(name), unit.replace('/', "_per_")));
        h.push(format!(
            "{}_error_{}",
            slug(name),
            if relative { "rel" } else { "abs" }
        ));
    }
    h
}

fn figures(data: &[CaseData], dir: &Path) -> Result<(), Error> {
    for (k, (name, _, relative)) in MEASURES.iter().enumerate() {
        let series: Vec<Series> = data
            .iter()
            .map(|d| Series {
                label: d.case.label(),
                points: d
                    .points
                    .iter()
                    .zip(d.errors())
                    .filter(|(p, e)| e[k] > 0.0 && p.cpu_seconds > 0.0)
                    .map(|(p, e)| (p.cpu_seconds.log10(), e[k].log10()))
                    .collect(),
                colour: d.case.regime as usize,
                dashed: d.case.regulator,
                flagged: Vec::new(),
            })
            .collect();
        line_chart(
            &dir.join(format!("wp_{}", slug(name))),
            &format!("Work-precision: {name}"),
            "log10 CPU time of the run (s)",
            &format!(
                "log10 {} error of {name} (-)",
                if *relative { "relative" } else { "absolute" }
            ),
            &series,
        )
        .map_err(|e| io(dir, e))?;
    }
    Ok(())
}

fn join_sci(v: [f64; 4]) -> String {
    format!(
        "ROP {}, efficiency {}, stick fraction {} (absolute), severity {}",
        sci(v[0]),
        sci(v[1]),
        sci(v[2]),
        sci(v[3])
    )
}

/// Whether the four measures of `a` and `b` agree to round-off (a part in 1e9).
fn same(a: &crate::measures::Summary, b: &crate::measures::Summary) -> bool {
    values(a)
        .iter()
        .zip(values(b))
        .all(|(x, y)| relative_change(*x, y) < 1e-9)
}

fn findings(data: &[CaseData]) -> String {
    let mut t = String::new();
    let finest = STEPS[STEPS.len() - 1];
    for d in data {
        let e = d.errors();
        let r = &d.reference;
        let _ = write!(
            t,
            "- **{}**: at {finest:e} s the errors are {}. ",
            d.case.label(),
            join_sci(e[e.len() - 1])
        );
        if d.case.regime == Regime::Steady {
            let orders: Vec<String> = d
                .points
                .windows(2)
                .zip(e.windows(2))
                .map(|(p, e)| {
                    observed_order(p[0].step, e[0][0], p[1].step, e[1][0])
                        .map_or("-".into(), |o| format!("{o:.2}"))
                })
                .collect();
            let _ = write!(
                t,
                "Observed order of the ROP error between neighbouring steps, coarse to fine: {}. ",
                orders.join(", ")
            );
            let twin = data
                .iter()
                .find(|o| o.case.regime == Regime::Steady && o.case.regulator != d.case.regulator);
            if d.case.regulator
                && twin.is_some_and(|o| {
                    same(&o.reference.summary, &r.summary)
                        && o.points
                            .iter()
                            .zip(&d.points)
                            .all(|(a, b)| same(&a.summary, &b.summary))
                })
            {
                t.push_str("Every run equals the BM's to a part in 1e9 (round-off): at this load the regulator stays on its stop, so the DR is the BM here. ");
            }
        } else {
            let change: [f64; 4] = std::array::from_fn(|k| {
                let (a, b) = (values(&r.first_half)[k], values(&r.summary)[k]);
                if MEASURES[k].2 {
                    relative_change(a, b)
                } else {
                    (a - b).abs()
                }
            });
            let _ = write!(
                t,
                "Scatter floor (the largest error at steps of {FLOOR_STEP:e} s and finer): {}. The reference's own window change (first half against the whole window): {}. ",
                join_sci(d.floor()),
                join_sci(change)
            );
        }
        let within = d
            .largest_step_within(TOLERANCE)
            .map_or("none of the steps".into(), |h| format!("{h:e} s"));
        let _ = writeln!(
            t,
            "Largest step whose ROP, efficiency and stick fraction (and every finer step's) stay within {:.0} % or the scatter floor: **{within}**.",
            100.0 * TOLERANCE
        );
    }
    t
}

/// The runs whose window is not in whole cycles although their case's is (the bit did
/// not stick within [`CYCLE_WAIT`] of an end), named; empty when there are none.
fn fallback(data: &[CaseData]) -> String {
    let runs: Vec<String> = data
        .iter()
        .filter(|d| d.case.whole_cycles())
        .flat_map(|d| {
            std::iter::once(&d.reference)
                .chain(&d.points)
                .filter(|p| !p.whole_cycles)
                .map(move |p| format!("{} at {:e} s", d.case.label(), p.step))
        })
        .collect();
    if runs.is_empty() {
        return String::new();
    }
    format!(
        " No cycle started within {CYCLE_WAIT} s of an end in {}: that end is where the wait gave up, {CYCLE_WAIT} s past its time.",
        runs.join(", ")
    )
}

fn recommendation(data: &[CaseData]) -> String {
    let steps: Vec<Option<f64>> = data
        .iter()
        .map(|d| d.largest_step_within(TOLERANCE))
        .collect();
    let mut t = match steps.iter().copied().collect::<Option<Vec<f64>>>() {
        Some(v) => {
            let h = v.iter().copied().fold(f64::INFINITY, f64::min);
            let default = crate::model::Params::default().solver.step;
            let against_default = if h == default {
                "the default `solver.step`".to_string()
            } else {
                format!(
                    "{:.3}x the default `solver.step`, {default:e} s",
                    h / default
                )
            };
            let mut t = format!(
                "Over all cases, every step up to **{h:e} s** keeps average ROP, efficiency and stick fraction within {:.0} % of the reference, or within the scatter that no step removes (the smallest of the per-case steps above; {against_default}). ",
                100.0 * TOLERANCE,
            );
            if let Some(k) = STEPS.iter().position(|&s| s == h).filter(|&k| k > 0) {
                let limiting: Vec<String> = data
                    .iter()
                    .zip(&steps)
                    .filter(|(_, s)| **s == Some(h))
                    .map(|(d, _)| format!("{} ({})", d.case.label(), join_sci(d.errors()[k - 1])))
                    .collect();
                let _ = write!(
                    t,
                    "At the next coarser step, {:e} s, the limiting case errs by: {}. ",
                    STEPS[k - 1],
                    limiting.join("; ")
                );
            }
            t
        }
        None => format!(
            "Not every case reaches {:.0} % at any studied step (see the per-case lines). ",
            100.0 * TOLERANCE
        ),
    };
    let severity: Vec<String> = data
        .iter()
        .map(|d| {
            let e = d.errors();
            format!(
                "{} {} (at {:e} s: {})",
                d.case.label(),
                sci(e[e.len() - 1][3]),
                STEPS[STEPS.len() - 2],
                sci(e[e.len() - 2][3])
            )
        })
        .collect();
    let unconverged: Vec<String> = data
        .iter()
        .filter(|d| {
            let e = d.errors();
            let n = e.len();
            e[n - 1][3] > 1e-3 && e[n - 1][3] >= e[n - 2][3]
        })
        .map(|d| d.case.label())
        .collect();
    let _ = write!(
        t,
        "The default `solver.step` is {:e} s; the section \"Default step\" below says why.\n\n\
         Severity (the bit-speed extremes over the window) is a maximum, not an average, so it is left out of the criterion. Its relative error at {:e} s (and at the next coarser step): {}. {}",
        crate::model::Params::default().solver.step,
        STEPS[STEPS.len() - 1],
        severity.join(", "),
        if unconverged.is_empty() {
            "It is converged to better than 1e-3 in every case.".to_string()
        } else {
            format!(
                "Severity is **not converged** at the finest step (relative error above 1e-3 there, and no smaller than at the next coarser step) in: {}.",
                unconverged.join(", ")
            )
        }
    );
    t
}

/// Runs the study on `base` and writes `out/performance.md`, `out/performance/`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    let dir = out.join("performance");
    std::fs::create_dir_all(&dir).map_err(|e| io(&dir, e))?;
    let (load_before, start) = (load_average(), std::time::Instant::now());
    let data = run_all(base, serial)?;
    let (load_after, wall) = (load_average(), start.elapsed().as_secs_f64());
    let header = header();
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let rows = rows(&data);
    std::fs::write(dir.join("work_precision.csv"), csv(&header, &rows)).map_err(|e| io(&dir, e))?;
    figures(&data, &dir)?;
    let images: String = MEASURES
        .iter()
        .map(|(name, _, _)| format!("![{name}](performance/wp_{}.png)\n\n", slug(name)))
        .collect();
    let runs = CASES.len() * (STEPS.len() + 1);
    let report = format!(
        "# Performance: work-precision of the internal step\n\n\
         Written by `drillsim study work-precision --out docs`; every number below comes from that run.\n\n\
         ## Set-up\n\n\
         - Base scenario: {base}. Each case sets the model, the speed and the window itself.\n\
         - **BM stick-slip (80 rpm)**: the defaults (420 kN, 80 rpm). **DR stick-slip ({dr} rpm)**: the DR at {dr} rpm. Both start on the stationary state, drop 90 s while the cycle grows, and average over about the next 120 s in whole stick-slip cycles: the window opens at the first start of a cycle after 90 s (a stick of the bit after a slip of at least {min_slip} s: the re-sticks a few milliseconds apart as a DR's bit comes to rest are not new cycles) and closes at the first after 210 s, each to the step (the table's `window_start_s` and `window_end_s`, and `cycles` the whole cycles between). A window of a fixed length cuts the cycle at a phase that moves with the step; that part cycle, not the step, then set the finest steps' errors (before whole cycles, the BM's scatter floor in ROP was 5.9e-3).{fallback}\n\
         - **DR default (80 rpm)**: the default scenario's DR (420 kN, 80 rpm) over the same whole-cycle window. It oscillates without sticking over the default 60 s, but by 90 s the cycle has grown into stick-slip: stick fraction {default_stick:.3} over the window in the reference.\n\
         - **BM steady**, **DR steady**: `string.D_ta` = {damp}, the top drive ramped from 80 to {rpm} rpm over the first second; the string settles on the stationary state. That state is the same at every step (the discrete stationary state is the continuous one), so the window is [0, 40] s and holds the transient after the speed change: its integration error is what the step costs here.\n\
         - Steps {steps} s; the reference runs at {reference:e} s. Errors are relative (`|a - b| / max(|a|, |b|)`) for average ROP, efficiency and severity, absolute for the stick fraction.\n\
         - Clock: {CLOCK}. {runs} runs on {threads} threads, wall time {wall:.0} s. The machine is shared with other work (1-minute load average {load_before} before, {load_after} after, on {threads} cores), so absolute times scatter by tens of percent; the ratios between steps are the robust part.\n\n\
         ## Findings\n\n{findings}\n\
         ## Which default step the data supports\n\n{recommendation}\n\n\
         ## Figures\n\nBM solid, DR dashed; stick-slip red, steady blue, the default DR green. Points with an error of exactly 0 are left out of the log axes.\n\n{images}\
         ## Table (`performance/work_precision.csv`)\n\nAverage ROP in m/h, the other measures dimensionless; CPU time in s, and per internal step in ns.\n\n{table}",
        base = crate::study::base_description(base),
        fallback = fallback(&data),
        min_slip = MIN_SLIP,
        dr = DR_STICK_SLIP_RPM,
        default_stick = data
            .iter()
            .find(|d| d.case.regime == Regime::DefaultScenario)
            .map_or(f64::NAN, |d| d.reference.summary.stick_fraction),
        damp = STEADY_DAMPING,
        rpm = STEADY_RPM,
        steps = STEPS.map(|h| format!("{h:e}")).join(", "),
        reference = REFERENCE_STEP,
        threads = if serial { 1 } else { rayon::current_num_threads() },
        findings = findings(&data),
        recommendation = recommendation(&data),
        table = markdown_table(&header, &rows),
    );
    let path = out.join("performance.md");
    let kept = kept_sections(&path);
    std::fs::write(&path, format!("{report}{kept}")).map_err(|e| io(&path, e))?;
    Ok(report)
}

/// The line after which `performance.md` holds sections written by hand (the step's cost,
/// the default step, the rig cycle): a rerun of the study rewrites everything above it
/// and keeps everything from it on.
pub const KEPT_MARKER: &str =
    "<!-- The sections below are not generated: `drillsim study work-precision` keeps them. -->";

/// The marker and what follows it in the existing `path`, with one blank line before it
/// (empty when the file or the marker is missing).
fn kept_sections(path: &Path) -> String {
    std::fs::read_to_string(path)
        .ok()
        .and_then(|old| old.find(KEPT_MARKER).map(|at| format!("\n{}", &old[at..])))
        .unwrap_or_default()
}
