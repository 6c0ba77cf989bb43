//! `drillsim study regimes`: simulated regime maps over hookload x top-drive speed for BM
//! and DR beside the linear stability boundary (`docs/model.md` 10 and 13): the regime, the
//! stick and off-bottom fractions, the settled average ROP and efficiency, the DR/BM
//! ratios, the same ratios at the nominal load over the tool's settings, and a second map
//! started from rest (a large disturbance) that finds limit cycles coexisting with a
//! linearly stable state.

pub mod classify;
pub mod figures;
pub mod tools;

use crate::measures::column;
use figures::MapFindings;

pub use classify::{classify, Regime, BOUNCE, FRACTION, OFF_BOTTOM, SEVERITY};
pub use tools::{preload_damper_grid, tool_settings};

use super::settle::{settle, Settled};
use super::{io, markdown_table, run_cases};
use crate::error::Error;
use crate::scenario::Scenario;
use crate::stability::map::{MapPoint, MapSpec};
use crate::stability::Discretization;
use crate::stability_maps::heatmap::Grid;
use crate::stability_maps::stability_map;
use crate::stability_maps::table::{cell, write_table};
use crate::InputSignal;
use std::path::Path;

pub(crate) const RPM: f64 = std::f64::consts::PI / 30.0;

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// A small disturbance of the stationary state: the run starts on the stationary
    /// state of a speed [`DISTURBANCE`] higher, and the top drive slows to the speed in
    /// 1 s. (Exactly on the stationary state only round-off would disturb it, and a slow
    /// torsional growth of 0.05 1/s would take ten minutes to show.)
    Stationary,
    /// From rest: the bit on bottom, not turning, the top drive ramped to speed in 2 s.
    FromRest,
}

/// Relative size of the small disturbance of [`Start::Stationary`], -.
pub const DISTURBANCE: f64 = 0.01;

/// Settling of every run: transient dropped, first window, longest window, s.
pub const SETTLE: (f64, f64, f64) = (20.0, 40.0, 80.0);

/// One run of the maps.
#[derive(Debug, Clone)]
pub struct Case {
    /// DR (true) or BM.
    pub regulator: bool,
    /// Hookload, N.
    pub hookload: f64,
    /// Top-drive speed, rad/s.
    pub speed: f64,
    /// Initial state.
    pub start: Start,
    /// Tool settings `(FMI name, value)` changed from the base.
    pub settings: Vec<(&'static str, f64)>,
}

impl Case {
    /// The case's scenario on top of `base`.
    pub fn scenario(&self, base: &Scenario) -> Result<Scenario, Error> {
        let mut sc = base.clone();
        sc.params.regulator.enabled = self.regulator;
        sc.set_hookload(InputSignal::constant(self.hookload));
        sc.topdrive_speed = match self.start {
            Start::Stationary => InputSignal::Table(vec![
                (0.0, self.speed * (1.0 + DISTURBANCE)),
                (1.0, self.speed),
            ]),
            Start::FromRest => InputSignal::Table(vec![(0.0, 0.0), (2.0, self.speed)]),
        };
        for (name, value) in &self.settings {
            sc.set(name, &serde_json::Value::from(*value))?;
        }
        Ok(sc)
    }
    fn settle(&self, base: &Scenario) -> Result<Settled, Error> {
        let (transient, window, longest) = SETTLE;
        settle(
            &self.scenario(base)?,
            transient,
            window,
            longest,
            f64::INFINITY,
        )
    }
}

/// The grid of the maps.
#[derive(Debug, Clone)]
pub struct RegimeSpec {
    /// Hookloads, N.
    pub hookloads: Vec<f64>,
    /// Top-drive speeds, rad/s.
    pub speeds: Vec<f64>,
    /// Refinement of the linear map's grid over the simulated one (its boundary is drawn
    /// on the finer grid).
    pub linear_refinement: usize,
}

impl Default for RegimeSpec {
    /// 340-460 kN in 15 kN steps x 40-200 rpm in 20 rpm steps: 324 map runs, a few
    /// minutes on 2 free cores.
    fn default() -> Self {
        RegimeSpec {
            hookloads: (0..9).map(|k| 340e3 + 15e3 * k as f64).collect(),
            speeds: (0..9).map(|k| (40.0 + 20.0 * k as f64) * RPM).collect(),
            linear_refinement: 4,
        }
    }
}

fn linspace_refined(v: &[f64], r: usize) -> Vec<f64> {
    let n = (v.len() - 1) * r + 1;
    (0..n)
        .map(|k| v[0] + (v[v.len() - 1] - v[0]) * k as f64 / (n - 1) as f64)
        .collect()
}

fn quantiles(v: &[f64]) -> String {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return "none".into();
    }
    s.sort_by(f64::total_cmp);
    let q = |f: f64| s[((s.len() - 1) as f64 * f).round() as usize];
    format!("min {:.3}, median {:.3}, max {:.3}", q(0.0), q(0.5), q(1.0))
}

/// Runs the maps on `base` into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool, spec: &RegimeSpec) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let clock = std::time::Instant::now();
    let (nh, nw) = (spec.hookloads.len(), spec.speeds.len());
    let mut cases = Vec::new();
    for regulator in [false, true] {
        for start in [Start::Stationary, Start::FromRest] {
            for &hookload in &spec.hookloads {
                for &speed in &spec.speeds {
                    cases.push(Case {
                        regulator,
                        hookload,
                        speed,
                        start,
                        settings: Vec::new(),
                    });
                }
            }
        }
    }
    let results = run_cases(&cases, serial, "regime maps", |c| c.settle(base));
    let map_wall = clock.elapsed().as_secs_f64();
    // Index of (model, start, ih, iw) in `cases`.
    let at = |reg: bool, start: Start, i: usize, j: usize| {
        let block = usize::from(reg) * 2 + usize::from(start == Start::FromRest);
        block * nh * nw + i * nw + j
    };

    // The linear maps on a finer grid; the simulated points are every r-th of it.
    let r = spec.linear_refinement.max(1);
    let lin_spec = MapSpec {
        hookloads: linspace_refined(&spec.hookloads, r),
        speeds: linspace_refined(&spec.speeds, r),
        discretization: Discretization::default(),
    };
    let clock_lin = std::time::Instant::now();
    let mut linear: Vec<Vec<MapPoint>> = Vec::new();
    for reg in [false, true] {
        let mut p = base.params.clone();
        p.regulator.enabled = reg;
        linear.push(stability_map(&p, &lin_spec, serial, "linear map")?);
    }
    let lin_wall = clock_lin.elapsed().as_secs_f64();
    let lin_nw = lin_spec.speeds.len();
    let linear_at =
        |reg: bool, i: usize, j: usize| &linear[usize::from(reg)][(i * r) * lin_nw + j * r];
    let boundary: Vec<Grid> = linear
        .iter()
        .map(|pts| Grid {
            x: lin_spec.hookloads.iter().map(|h| h * 1e-3).collect(),
            y: lin_spec.speeds.iter().map(|w| w / RPM).collect(),
            values: pts
                .iter()
                .map(|p| p.stable().map_or(f64::NAN, |s| f64::from(u8::from(!s))))
                .collect(),
        })
        .collect();

    let nominal = (
        crate::variables::DEFAULT_HOOKLOAD,
        crate::variables::DEFAULT_TOPDRIVE_SPEED,
    );
    let tools = tools::run_tools(base, out, serial, nominal)?;

    // Table of the maps.
    let columns: &[(&str, &str)] = &[
        ("model", "BM or DR"),
        (
            "start",
            "near the stationary state (1 % disturbance) or from rest",
        ),
        ("hookload", "N"),
        ("applied_weight", "N"),
        ("topdrive_speed", "rad/s"),
        (
            "regime",
            "steady, oscillating, stick-slip, bit bounce, doc-limited",
        ),
        column("stick_fraction"),
        column("off_bottom_fraction"),
        column("doc_limited_fraction"),
        column("severity"),
        ("avg_rop", "m/s"),
        column("efficiency"),
        column("cutting_force_ratio"),
        ("mse", "Pa"),
        ("linear_verdict", "stable, unstable, not drilling"),
        ("linear_mode", "torsional or axial"),
        ("linear_abscissa", "1/s"),
        ("window", "s"),
        ("converged", "true or false"),
        ("error", "text"),
    ];
    let summary = |k: usize| results[k].as_ref().ok().map(|s| &s.summary);
    let mut rows = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        let (i, j) = ((k / nw) % nh, k % nw);
        let lin = linear_at(c.regulator, i, j);
        let mut row = vec![
            if c.regulator { "DR" } else { "BM" }.to_string(),
            if c.start == Start::Stationary {
                "near stationary"
            } else {
                "from rest"
            }
            .to_string(),
            cell(c.hookload),
            cell(lin.applied_weight),
            cell(c.speed),
        ];
        match &results[k] {
            Ok(s) => {
                let m = &s.summary;
                row.extend([
                    classify(m).label().to_string(),
                    cell(m.stick_fraction),
                    cell(m.off_bottom_fraction),
                    cell(m.doc_limited_fraction),
                    cell(m.severity),
                    cell(m.avg_rop),
                    cell(m.efficiency),
                    cell(m.cutting_force_ratio),
                    m.mse.map_or(String::new(), cell),
                ]);
            }
            Err(_) => row.extend(std::iter::repeat_n(String::new(), 9)),
        }
        row.extend([
            lin.verdict().to_string(),
            lin.mode().map_or("", |m| m.label()).to_string(),
            cell(lin.abscissa()),
            results[k]
                .as_ref()
                .map_or(String::new(), |s| cell(s.window)),
            results[k]
                .as_ref()
                .map_or(String::new(), |s| s.converged.to_string()),
            results[k].as_ref().err().map_or(String::new(), |e| {
                format!("\"{}\"", e.to_string().replace('"', "'"))
            }),
        ]);
        rows.push(row);
    }
    write_table(&out.join("regimes"), columns, &rows)?;

    let findings = figures::map_figures(
        out,
        &spec.hookloads,
        &spec.speeds,
        &|reg, start, i, j| summary(at(reg, start, i, j)),
        &linear_at,
        &boundary,
    )?;
    let wall = clock.elapsed().as_secs_f64();
    let failed = results.iter().filter(|r| r.is_err()).count();
    let hx: Vec<f64> = spec.hookloads.iter().map(|h| h * 1e-3).collect();
    let wy: Vec<f64> = spec.speeds.iter().map(|w| w / RPM).collect();
    let tool_wall = tools.wall;
    let bm = tools.bm;
    let pair_text = &tools.pair_text;
    let MapFindings {
        coexist,
        disagree,
        rop_ratio,
        eff_ratio,
    } = findings;
    let mut counts = String::new();
    for reg in [false, true] {
        for start in [Start::Stationary, Start::FromRest] {
            let n: Vec<String> = Regime::ALL
                .iter()
                .map(|r| {
                    let c = (0..nh * nw)
                        .filter(|&q| {
                            summary(at(reg, start, q / nw, q % nw)).map(classify) == Some(*r)
                        })
                        .count();
                    format!("{} {c}", r.label())
                })
                .collect();
            counts.push_str(&format!(
                "- {} {}: {}\n",
                if reg { "DR" } else { "BM" },
                if start == Start::Stationary {
                    "near the stationary state"
                } else {
                    "from rest"
                },
                n.join(", ")
            ));
        }
    }
    let list = |v: &[String]| {
        if v.is_empty() {
            "- none\n".to_string()
        } else {
            v.iter().map(|s| format!("- {s}\n")).collect()
        }
    };
    let unconverged = results
        .iter()
        .filter(|r| r.as_ref().is_ok_and(|s| !s.converged))
        .count();
    let report = format!(
        "# Regime maps: where the regulator helps\n\n\
         Written by `drillsim study regimes`; every number below comes from that run.\n\n\
         - Base scenario: {}; the study sets the model, the hookload, the top-drive speed, the start and the tool settings itself.\n\
         - Grid: {nh} hookloads from {:.0} to {:.0} kN (applied weights W_0 from {:.0} to {:.0} kN) x {nw} speeds from {:.0} to {:.0} rpm, BM and DR, each started near the stationary state (a {:.0} % speed step) and from rest: {} runs; {} tool-setting runs at {:.0} kN, {:.0} rpm. {failed} runs failed.\n\
         - Wall time {wall:.0} s on {} cores: maps {map_wall:.0} s, linear maps ({}x finer grid) {lin_wall:.1} s, tool settings {tool_wall:.0} s.\n\
         - Settling: each run drops {:.0} s, then averages over a window doubling from {:.0} s up to {:.0} s until ROP, efficiency and cutting force ratio change by less than 1 %; {unconverged} map runs did not converge within that (limit cycles with long periods, reported with their last window).\n\
         - Regimes: jammed if stuck while the pipe's torque exceeds what the bit can resist at rest more than {FRACTION} of the time, else off bottom if off bottom more than {OFF_BOTTOM} of the time, else bit bounce if off bottom more than {BOUNCE} of it, else stick-slip if stuck more than {FRACTION} of it, else doc-limited if at the depth-of-cut limit more than {FRACTION} of it, else oscillating if the severity exceeds {SEVERITY}, else steady.\n\n\
         ## Regime counts\n\n{counts}\n\
         ## DR/BM ratios over the map (started near the stationary state)\n\n\
         - average ROP: {}\n- efficiency: {}\n\n\
         ## Coexisting regimes (the start decides)\n\n{}\n\
         ## Linear boundary against the simulation (started near the stationary state)\n\n{}\n\
         ## Tool settings at the nominal load (DR/BM; BM {:.2} m/h, efficiency {:.3})\n\n\
         Preload x damper, the other settings as in the base:\n\n{pair_text}\n\
         One setting at a time, the others as in the base:\n\n{}\n\
         ## Figures\n\n\
         ![BM regime](regime_bm.png)\n\n![DR regime](regime_dr.png)\n\n![BM from rest](regime_bm_from_rest.png)\n\n![DR from rest](regime_dr_from_rest.png)\n\n\
         ![ROP ratio](ratio_rop.png)\n\n![efficiency ratio](ratio_efficiency.png)\n\n\
         ![BM stick](stick_bm.png)\n\n![DR stick](stick_dr.png)\n\n![BM off bottom](off_bottom_bm.png)\n\n![DR off bottom](off_bottom_dr.png)\n\n\
         ![BM ROP](rop_bm.png)\n\n![DR ROP](rop_dr.png)\n\n![BM efficiency](efficiency_bm.png)\n\n![DR efficiency](efficiency_dr.png)\n\n\
         ![preload x damper, ROP](tool_ratio_rop.png)\n\n![preload x damper, efficiency](tool_ratio_efficiency.png)\n\n\
         ![preload](tool_f_pre.png)\n\n![damper](tool_d.png)\n\n![spring](tool_k.png)\n\n![lead](tool_lead.png)\n\n\
         Tables: `regimes.csv`, `tool_settings.csv`, units in the `.units.json` beside each.\n",
        super::base_description(base),
        hx[0], hx[nh - 1],
        (base.string_weight() - spec.hookloads[nh - 1]) * 1e-3,
        (base.string_weight() - spec.hookloads[0]) * 1e-3,
        wy[0], wy[nw - 1], 100.0 * DISTURBANCE, cases.len(), tools.runs, nominal.0 * 1e-3, nominal.1 / RPM,
        rayon::current_num_threads(), r, SETTLE.0, SETTLE.1, SETTLE.2,
        quantiles(&rop_ratio.values), quantiles(&eff_ratio.values),
        list(&coexist), list(&disagree), bm.avg_rop * 3600.0, bm.efficiency,
        markdown_table(&["setting", "value (display unit)", "ROP ratio", "efficiency ratio", "DR regime"], &tools.table),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
