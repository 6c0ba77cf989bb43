//! `drillsim study well`: a surveyed well with friction along the pipe (`docs/model.md` 17),
//! by default `docs/well/well.json` (the question's 12 1/4 in assembly on 3,000 m of 5 in
//! pipe, a build of 0.1 deg/m from 500 m to 60 deg at 1,100 m and a tangent), against its
//! vertical twin (the same string, no survey):
//! - off bottom: the surface torque rotating at 60 rpm, and the hookloads picking up and
//!   slacking off without rotation ([`pick_up_and_slack_off`]);
//! - drilling over applied weight x rpm, BM and DR: surface torque and hookload, the
//!   weight that reaches the bit, ROP, where the bit and where pipe nodes stick;
//! - the start-up of a string at rest off bottom under a top-drive speed step
//!   (`well/startup.rs`): when its bottom turns, the surface torque's peak, over `N`.

mod startup;

use super::plot::{line_chart, Series};
use super::{io, markdown_table, run_cases, write_csv_with_units};
use crate::error::Error;
use crate::measures::column;
use crate::scenario::Scenario;
use crate::sim::Simulation;
use crate::InputSignal;
use std::path::Path;

/// The study's default scenario, the documented well.
pub const WELL: &str = include_str!("../../docs/well/well.json");
/// Applied weights of the drilling grid, N.
pub const WEIGHTS: [f64; 4] = [100e3, 150e3, 200e3, 250e3];
/// Top-drive speeds of the drilling grid, rpm.
pub const RPMS: [f64; 4] = [40.0, 60.0, 90.0, 120.0];

/// The documented well's scenario.
pub fn default_scenario() -> Result<Scenario, Error> {
    Scenario::parse(WELL)
}

/// The same string in a vertical hole: no survey.
pub fn vertical_twin(sc: &Scenario) -> Scenario {
    let mut v = sc.clone();
    v.params.well.survey = String::new();
    v
}

/// The hookloads at which a string that does not turn starts to move: the hookload ramps
/// up at `rate` (N/s) from `from` until the bit lifts (its axial velocity below
/// -1e-4 m/s: the pick-up), holds 1 s, and ramps down at `rate` until the lifted bit goes
/// down 2 mm from the highest it came (the slack-off). `(pick-up, slack-off)`, N; `None`
/// if the string does not rise by three times `from`, the slack-off `None` if it does not
/// come down before the hookload reaches 0.
pub fn pick_up_and_slack_off(
    params: &crate::Params,
    from: f64,
    rate: f64,
) -> Result<Option<(f64, Option<f64>)>, Error> {
    let mut sim = Simulation::new(
        params.clone(),
        InputSignal::constant(from),
        InputSignal::constant(0.0),
    )?;
    sim.set_hookload_line(from, rate, 0.0)?;
    let tick = |sim: &mut Simulation| sim.advance_to(sim.time() + 0.01);
    let pick_up = loop {
        tick(&mut sim)?;
        let h = sim
            .input(crate::variables::InputId::Hookload)
            .at(sim.time());
        if sim.outputs().bit_rop < -1e-4 {
            break h;
        }
        if h > 3.0 * from {
            return Ok(None);
        }
    };
    let held = sim.time() + 1.0;
    sim.set_hookload_line(pick_up, 0.0, sim.time())?;
    while sim.time() < held - 1e-9 {
        tick(&mut sim)?;
    }
    sim.set_hookload_line(pick_up, -rate, sim.time())?;
    let mut highest = sim.outputs().bit_depth;
    loop {
        tick(&mut sim)?;
        let h = sim
            .input(crate::variables::InputId::Hookload)
            .at(sim.time());
        let depth = sim.outputs().bit_depth;
        highest = highest.min(depth);
        if depth > highest + 2e-3 {
            return Ok(Some((pick_up, Some(h))));
        }
        if h <= 0.0 {
            return Ok(Some((pick_up, None)));
        }
    }
}

/// Means over a drilling run's window beyond the summary's.
#[derive(Debug, Clone, Copy, Default)]
struct Means {
    surface_torque: f64,
    hookload: f64,
    wall_torque: f64,
    stuck_nodes: f64,
    /// Share of the window with any pipe node stuck.
    nodes_stuck_share: f64,
}

/// One drilling run: its summary and [`Means`].
#[derive(Debug, Clone)]
struct Drilled {
    summary: crate::measures::Summary,
    means: Means,
}

fn drill(sc: &Scenario) -> Result<Drilled, Error> {
    let (w0, w1) = sc.window.unwrap_or((0.0, sc.duration));
    let (mut sums, mut count) = (Means::default(), 0.0);
    let report = crate::driver::run_with(sc, |t, sim| {
        if t > w0 && t <= w1 {
            let o = sim.outputs();
            sums.surface_torque += o.surface_torque;
            sums.hookload += o.pipe.tension;
            sums.wall_torque += o.pipe.wall_torque;
            sums.stuck_nodes += o.pipe.stuck_nodes as f64;
            sums.nodes_stuck_share += f64::from(u8::from(o.pipe.stuck_nodes > 0));
            count += 1.0;
        }
        Ok(())
    })?;
    let mean = |x: f64| x / count;
    Ok(Drilled {
        summary: report.summary,
        means: Means {
            surface_torque: mean(sums.surface_torque),
            hookload: mean(sums.hookload),
            wall_torque: mean(sums.wall_torque),
            stuck_nodes: mean(sums.stuck_nodes),
            nodes_stuck_share: mean(sums.nodes_stuck_share),
        },
    })
}

/// One point of the drilling grid.
#[derive(Debug, Clone, Copy)]
struct Case {
    deviated: bool,
    regulator: bool,
    weight: f64,
    rpm: f64,
}

impl Case {
    fn scenario(&self, well: &Scenario) -> Scenario {
        let mut sc = if self.deviated {
            well.clone()
        } else {
            vertical_twin(well)
        };
        sc.params.regulator.enabled = self.regulator;
        sc.applied_weight = Some(InputSignal::constant(self.weight));
        sc.topdrive_speed = InputSignal::constant(self.rpm * std::f64::consts::PI / 30.0);
        sc
    }
    fn label(&self) -> String {
        format!(
            "{} {}",
            if self.regulator { "DR" } else { "BM" },
            if self.deviated {
                "deviated"
            } else {
                "vertical"
            }
        )
    }
}

/// The surface torque rotating off bottom at `rpm` (lifted 5 kN above the string's
/// weight), and its hookload: means over 20-30 s.
fn off_bottom(sc: &Scenario, rpm: f64) -> Result<(f64, f64), Error> {
    let mut p = sc.params.clone();
    p.regulator.enabled = false;
    let hookload = sc.string_weight() + 5e3;
    let speed = InputSignal::constant(rpm * std::f64::consts::PI / 30.0);
    let mut sim = Simulation::new(p, InputSignal::constant(hookload), speed)?;
    sim.advance_to(20.0)?;
    let (mut torque, mut tension, mut n) = (0.0, 0.0, 0.0);
    while sim.time() < 30.0 - 1e-9 {
        sim.advance_to(sim.time() + 0.01)?;
        torque += sim.outputs().surface_torque;
        tension += sim.outputs().pipe.tension;
        n += 1.0;
    }
    Ok((torque / n, tension / n))
}

/// Runs the study on `base` (the documented well unless a scenario is given) into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let mut report =
        String::from("# A surveyed well: torque, drag and sticking along the pipe\n\n");
    report += &format!(
        "Generated by `drillsim study well` (docs/model.md 17) on {}: {} pipe elements, \
         mu_static {}, mu_kinetic {}, the bit at md {:.0} m at {:.1} deg. Each case beside \
         its vertical twin (the same string, no survey).\n\n",
        super::base_description(base),
        base.params.string.elements,
        base.params.well.mu_static,
        base.params.well.mu_kinetic,
        crate::model::well::bit_md(&base.params),
        crate::model::well::bit_inclination(&base.params).to_degrees()
    );
    report += &off_bottom_section(base, out, serial)?;
    report += &drilling_section(base, out, serial)?;
    report += &startup::section(base, out, serial)?;
    report += &format!("\nWall time {:.0} s.\n", start.elapsed().as_secs_f64());
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}

fn off_bottom_section(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    let wells = [
        ("deviated", base.clone()),
        ("vertical", vertical_twin(base)),
    ];
    let measured = run_cases(&wells, serial, "off bottom", |(_, sc)| {
        let weight = sc.string_weight();
        let (torque, tension) = off_bottom(sc, 60.0)?;
        // The static hookloads: one coefficient (the string's breakaway is then its sliding
        // load) and no dashpot to the ground (the string stretches as the hookload ramps).
        let mut p = sc.params.clone();
        p.regulator.enabled = false;
        p.well.mu_static = p.well.mu_kinetic;
        p.string.d_a = 0.0;
        p.solver.step = 1e-3;
        let moved = pick_up_and_slack_off(&p, 0.9 * weight, 5e3)?;
        Ok::<_, Error>((weight, torque, tension, moved))
    });
    let mut rows = Vec::new();
    let mut text = String::from("## Off bottom\n\n");
    let mut read = Vec::new();
    for ((name, _), m) in wells.iter().zip(measured) {
        let (weight, torque, tension, moved) = m?;
        let (up, down) = moved.map_or((f64::NAN, None), |(u, d)| (u, d));
        let down = down.unwrap_or(f64::NAN);
        read.push((weight, torque, up, down));
        rows.push(vec![
            name.to_string(),
            format!("{:.1}", weight * 1e-3),
            format!("{:.2}", torque * 1e-3),
            format!("{:.1}", tension * 1e-3),
            format!("{:.1}", up * 1e-3),
            format!("{:.1}", down * 1e-3),
        ]);
    }
    let header = [
        "well",
        "string weight W_s (kN)",
        "torque rotating at 60 rpm (kN m)",
        "its surface tension (kN)",
        "pick-up (kN)",
        "slack-off (kN)",
    ];
    text += &markdown_table(&header, &rows);
    let ((wd, td, ud, dd), (wv, tv, uv, dv)) = (read[0], read[1]);
    let pct = |x: f64, w: f64| 100.0 * (x / w - 1.0);
    text += &format!(
        "\nRotating off bottom at 60 rpm, lifted 5 kN, the deviated string takes {:.1} kN m at \
         the surface, {:.0} times the vertical twin's {:.2} kN m (there only the dampers'). \
         Without rotation (the hookload ramped at 5 kN/s, one coefficient `mu_kinetic`, no \
         axial dashpot) it picks up at {:+.0} % and slacks off at {:+.0} % of its weight \
         along the hole: the drag, which the weight indicator shows and the bit does not \
         get. The hole's inclination alone takes {:.0} % of the vertical weight. In the \
         vertical hole both loads are the weight; the ramp reads them {:+.2} % and {:+.2} % \
         off it, the measurement's own error.\n\n",
        td * 1e-3,
        td / tv,
        tv * 1e-3,
        pct(ud, wd),
        pct(dd, wd),
        -pct(wd, wv),
        pct(uv, wv),
        pct(dv, wv)
    );
    let cols: Vec<(&str, &str)> = header.iter().map(|h| (*h, "")).collect();
    write_csv_with_units(&out.join("off_bottom.csv"), &cols, &rows)?;
    Ok(text)
}

fn drilling_section(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    let mut cases = Vec::new();
    for deviated in [true, false] {
        for regulator in [false, true] {
            for weight in WEIGHTS {
                for rpm in RPMS {
                    cases.push(Case {
                        deviated,
                        regulator,
                        weight,
                        rpm,
                    });
                }
            }
        }
    }
    let runs: Vec<Drilled> = run_cases(&cases, serial, "well", |c| drill(&c.scenario(base)))
        .into_iter()
        .collect::<Result<_, _>>()?;
    let columns = [
        ("well", ""),
        ("model", ""),
        ("applied_weight", "N"),
        ("rpm", "rpm"),
        ("surface_torque", "N.m"),
        ("surface_tension", "N"),
        ("wall_torque", "N.m"),
        ("mean_wob", "N"),
        ("avg_rop", "m/s"),
        ("bit_stick_fraction", "1"),
        column("severity"),
        ("nodes_stuck_share", "1"),
        ("mean_stuck_nodes", "1"),
    ];
    let row = |c: &Case, r: &Drilled| {
        let (s, m) = (&r.summary, &r.means);
        vec![
            if c.deviated { "deviated" } else { "vertical" }.to_string(),
            if c.regulator { "DR" } else { "BM" }.to_string(),
            format!("{:.0}", c.weight),
            format!("{:.0}", c.rpm),
            format!("{:.0}", m.surface_torque),
            format!("{:.0}", m.hookload),
            format!("{:.0}", m.wall_torque),
            format!("{:.0}", s.mean_wob),
            format!("{:.4e}", s.avg_rop),
            format!("{:.3}", s.stick_fraction),
            format!("{:.3}", s.severity),
            format!("{:.3}", m.nodes_stuck_share),
            format!("{:.2}", m.stuck_nodes),
        ]
    };
    let rows: Vec<Vec<String>> = cases.iter().zip(&runs).map(|(c, r)| row(c, r)).collect();
    write_csv_with_units(&out.join("well.csv"), &columns, &rows)?;
    let find = |deviated: bool, regulator: bool, weight: f64, rpm: f64| {
        let i = cases
            .iter()
            .position(|c| {
                (c.deviated, c.regulator, c.weight, c.rpm) == (deviated, regulator, weight, rpm)
            })
            .expect("a case of the grid");
        &runs[i]
    };
    // Figures: surface torque and the weight at the bit against rpm, per applied weight.
    for (stem, what, f) in [
        (
            "torque",
            "mean surface torque (kN.m)",
            &(|r: &Drilled| r.means.surface_torque * 1e-3) as &dyn Fn(&Drilled) -> f64,
        ),
        ("wob", "mean weight on bit (kN)", &|r: &Drilled| {
            r.summary.mean_wob * 1e-3
        }),
        ("rop", "average ROP (m/h)", &|r: &Drilled| {
            r.summary.avg_rop * 3600.0
        }),
    ] {
        for regulator in [false, true] {
            let mut series = Vec::new();
            for (k, &weight) in WEIGHTS.iter().enumerate() {
                for deviated in [true, false] {
                    let c = Case {
                        deviated,
                        regulator,
                        weight,
                        rpm: 0.0,
                    };
                    series.push(Series {
                        label: format!("{} W0 {:.0} kN", c.label(), weight * 1e-3),
                        points: RPMS
                            .iter()
                            .map(|&rpm| (rpm, f(find(deviated, regulator, weight, rpm))))
                            .collect(),
                        colour: k,
                        dashed: !deviated,
                        flagged: vec![false; RPMS.len()],
                    });
                }
            }
            let model = if regulator { "DR" } else { "BM" };
            let path = out.join(format!("{stem}-{model}"));
            line_chart(
                &path,
                &format!("{model}: {what}, deviated (solid) and vertical (dashed)"),
                "top-drive speed (rpm)",
                what,
                &series,
            )
            .map_err(|e| io(&path, e))?;
        }
    }
    let mut text = String::from(
        "## Drilling\n\nEach case runs 90 s from its stationary state and averages over 30-90 s \
         (`well.csv`; figures `torque-*`, `wob-*`, `rop-*`, deviated solid, vertical dashed). \
         The applied weight `W_0` is the string's weight along the hole less the hookload: \
         what the driller's weight indicator reads.\n\n",
    );
    let header = [
        "W0 (kN)",
        "rpm",
        "model",
        "torque dev/vert (kN m)",
        "WOB dev/vert (kN)",
        "ROP dev/vert (m/h)",
        "bit sticks dev/vert",
        "nodes stuck (share of time, mean)",
    ];
    let mut table = Vec::new();
    for &weight in &WEIGHTS {
        for &rpm in &RPMS {
            for regulator in [false, true] {
                let (d, v) = (
                    find(true, regulator, weight, rpm),
                    find(false, regulator, weight, rpm),
                );
                table.push(vec![
                    format!("{:.0}", weight * 1e-3),
                    format!("{rpm:.0}"),
                    if regulator { "DR" } else { "BM" }.to_string(),
                    format!(
                        "{:.1} / {:.1}",
                        d.means.surface_torque * 1e-3,
                        v.means.surface_torque * 1e-3
                    ),
                    format!(
                        "{:.0} / {:.0}",
                        d.summary.mean_wob * 1e-3,
                        v.summary.mean_wob * 1e-3
                    ),
                    format!(
                        "{:.1} / {:.1}",
                        d.summary.avg_rop * 3600.0,
                        v.summary.avg_rop * 3600.0
                    ),
                    format!(
                        "{:.2} / {:.2}",
                        d.summary.stick_fraction, v.summary.stick_fraction
                    ),
                    format!(
                        "{:.2}, {:.1}",
                        d.means.nodes_stuck_share, d.means.stuck_nodes
                    ),
                ]);
            }
        }
    }
    text += &markdown_table(&header, &table);
    text += &findings(&cases, &runs, &find);
    Ok(text)
}

/// The drilling grid's findings, counted from the runs.
fn findings<'a>(
    cases: &[Case],
    runs: &'a [Drilled],
    find: &dyn Fn(bool, bool, f64, f64) -> &'a Drilled,
) -> String {
    let n = cases.len() / 2;
    let count = |deviated: bool, f: &dyn Fn(&Case, &Drilled) -> bool| {
        cases
            .iter()
            .zip(runs)
            .filter(|(c, r)| c.deviated == deviated && f(c, r))
            .count()
    };
    let sticks = |_: &Case, r: &Drilled| r.summary.stick_fraction > 0.0;
    let nodes = |_: &Case, r: &Drilled| r.means.nodes_stuck_share > 0.0;
    let (mut torque_ratio, mut wob_share, mut dr_rop) = (Vec::new(), Vec::new(), Vec::new());
    for &w in &WEIGHTS {
        for &rpm in &RPMS {
            for regulator in [false, true] {
                let (d, v) = (
                    find(true, regulator, w, rpm),
                    find(false, regulator, w, rpm),
                );
                torque_ratio.push(d.means.surface_torque / v.means.surface_torque);
                wob_share.push(d.summary.mean_wob / v.summary.mean_wob);
            }
            for deviated in [true, false] {
                let (dr, bm) = (find(deviated, true, w, rpm), find(deviated, false, w, rpm));
                dr_rop.push((deviated, dr.summary.avg_rop / bm.summary.avg_rop));
            }
        }
    }
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (t0, t1) = range(&torque_ratio);
    let (w0, w1) = range(&wob_share);
    let better = |deviated: bool| {
        dr_rop
            .iter()
            .filter(|(d, r)| *d == deviated && *r > 1.01)
            .count()
    };
    let walls: Vec<f64> = cases
        .iter()
        .zip(runs)
        .filter(|(c, _)| c.deviated)
        .map(|(_, r)| r.means.wall_torque)
        .collect();
    let (m0, m1) = range(&walls);
    let mut text = String::from("\nWhat changes against the vertical answer:\n\n");
    text += &format!(
        "- The surface torque is {t0:.2} to {t1:.2} times the vertical twin's: the wall's \
         friction along the pipe adds {:.1} to {:.1} kN m to the bit's (less than off \
         bottom: the weight on the bit takes tension, and contact, out of the build), the \
         stabilizers the rest.\n",
        m0 * 1e-3,
        m1 * 1e-3
    );
    text += &format!(
        "- The same applied weight puts {:.0} to {:.0} % of the vertical twin's mean weight on \
         the bit: the drag along the hole takes the rest.\n",
        100.0 * w0,
        100.0 * w1
    );
    text += &format!(
        "- The bit sticks in {} of {n} BM and DR cases (vertical: {}); pipe nodes stick to the \
         wall at some time in {} of them.\n",
        count(true, &sticks),
        count(false, &sticks),
        count(true, &nodes)
    );
    text += &format!(
        "- The DR drills more than 1 % faster than the BM in {} of {} points (vertical: {}).\n",
        better(true),
        WEIGHTS.len() * RPMS.len(),
        better(false)
    );
    text
}
