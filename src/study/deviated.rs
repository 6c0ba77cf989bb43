//! `drillsim study deviated`: paper 001 Figs. 9-10. BM against DR at inclinations 45 and
//! 0 degrees, hookload 370 to 440 kN, 80 rpm: settled average ROP and drilling efficiency
//! against the applied weight `W_0 = W_s - H_0`. Runs flagged as bit bounce are marked,
//! not ranked.

use super::plot::{line_chart, Series};
use super::settle::{settle, Settled};
use super::{
    count_above, count_rising, io, is_bounce, markdown_table, run_cases_longest_first,
    write_csv_with_units,
};
use crate::error::Error;
use crate::measures::column;
use crate::scenario::Scenario;
use std::path::Path;

/// Hookloads of the study, N.
pub const HOOKLOADS: [f64; 8] = [370e3, 380e3, 390e3, 400e3, 410e3, 420e3, 430e3, 440e3];
/// Inclinations of the study, degrees.
pub const INCLINATIONS: [f64; 2] = [45.0, 0.0];

/// One run of the study.
#[derive(Debug, Clone)]
pub struct Case {
    /// DR (true) or BM.
    pub regulator: bool,
    /// Inclination, degrees.
    pub inclination: f64,
    /// Hookload, N.
    pub hookload: f64,
}

impl Case {
    /// The case's scenario, on top of `base`.
    pub fn scenario(&self, base: &Scenario) -> Scenario {
        let mut sc = base.clone();
        sc.params.regulator.enabled = self.regulator;
        sc.params.well.inclination = self.inclination.to_radians();
        sc.set_hookload(crate::InputSignal::constant(self.hookload));
        sc
    }
}

/// Runs the study on `base` (the defaults unless a scenario file is given) into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let mut cases = Vec::new();
    for regulator in [false, true] {
        for inclination in INCLINATIONS {
            for hookload in HOOKLOADS {
                cases.push(Case {
                    regulator,
                    inclination,
                    hookload,
                });
            }
        }
    }
    // Inclined runs first: the stabilizers' friction takes the prox solve, a step several
    // times dearer (200 s at 370 kN: 0.59 s DR, 0.23 s BM at 45 deg, 0.08 s vertical).
    let step_cost = |c: &Case| match (c.inclination > 0.0, c.regulator) {
        (true, true) => 7.0,
        (true, false) => 3.0,
        (false, _) => 1.0,
    };
    let results: Vec<Settled> =
        run_cases_longest_first(&cases, serial, "deviated", step_cost, |c| {
            settle(&c.scenario(base), 30.0, 60.0, 960.0, f64::INFINITY)
        })
        .into_iter()
        .collect::<Result<_, _>>()?;
    let wall = start.elapsed().as_secs_f64();
    let applied = |c: &Case| {
        let sim = c.scenario(base).build().expect("validated");
        sim.model().weight_upper + sim.model().weight_lower - c.hookload
    };
    let columns = [
        ("model", ""),
        ("inclination", "rad"),
        ("hookload", "N"),
        ("applied_weight", "N"),
        ("avg_rop", "m/s"),
        column("efficiency"),
        column("cutting_force_ratio"),
        ("mse", "Pa"),
        column("stick_fraction"),
        column("off_bottom_fraction"),
        column("doc_limited_fraction"),
        column("severity"),
        ("bounce", ""),
        ("window", "s"),
        ("window_change", "1"),
        ("converged", ""),
    ];
    let rows: Vec<Vec<String>> = cases
        .iter()
        .zip(&results)
        .map(|(c, r)| {
            let s = &r.summary;
            vec![
                if c.regulator { "DR" } else { "BM" }.to_string(),
                format!("{:.6}", c.inclination.to_radians()),
                format!("{:.0}", c.hookload),
                format!("{:.0}", applied(c)),
                format!("{:.5e}", s.avg_rop),
                format!("{:.4}", s.efficiency),
                format!("{:.4}", s.cutting_force_ratio),
                format!("{:.4e}", s.mse.unwrap_or(f64::NAN)),
                format!("{:.3}", s.stick_fraction),
                format!("{:.3}", s.off_bottom_fraction),
                format!("{:.4}", s.doc_limited_fraction),
                format!("{:.3}", s.severity),
                is_bounce(s).to_string(),
                format!("{:.0}", r.window),
                format!("{:.2e}", r.change),
                format!("{}", r.converged),
            ]
        })
        .collect();
    write_csv_with_units(&out.join("deviated.csv"), &columns, &rows)?;
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();

    let pick_flagged =
        |reg: bool, inc: f64, f: &dyn Fn(&Settled) -> f64| -> (Vec<(f64, f64)>, Vec<bool>) {
            cases
                .iter()
                .zip(&results)
                .filter(|(c, _)| c.regulator == reg && c.inclination == inc)
                .map(|(c, r)| ((applied(c) * 1e-3, f(r)), is_bounce(&r.summary)))
                .unzip()
        };
    let pick = |reg: bool, inc: f64, f: &dyn Fn(&Settled) -> f64| pick_flagged(reg, inc, f).0;
    let rop = |r: &Settled| r.summary.avg_rop * 3600.0;
    let eff = |r: &Settled| r.summary.efficiency;
    for (name, f, label) in [
        (
            "deviated_rop",
            &rop as &dyn Fn(&Settled) -> f64,
            "average ROP (m/h)",
        ),
        ("deviated_efficiency", &eff, "drilling efficiency (-)"),
    ] {
        let mut series = Vec::new();
        for (k, inc) in INCLINATIONS.iter().enumerate() {
            for reg in [false, true] {
                let (points, flagged) = pick_flagged(reg, *inc, f);
                series.push(Series {
                    label: format!("{} {inc} deg", if reg { "DR" } else { "BM" }),
                    points,
                    colour: k,
                    dashed: reg,
                    flagged,
                });
            }
        }
        line_chart(
            &out.join(name),
            &format!("Deviated well, 80 rpm: {label} (x: bit bounce)"),
            "applied weight W_0 (kN)",
            label,
            &series,
        )
        .map_err(|e| io(out, e))?;
    }

    let mut trends = String::new();
    for inc in INCLINATIONS {
        let col = |reg: bool, f: &dyn Fn(&Settled) -> f64| {
            pick(reg, inc, f).iter().map(|p| p.1).collect::<Vec<_>>()
        };
        let stick: Vec<f64> = col(false, &|r: &Settled| r.summary.stick_fraction);
        let bounces = |reg: bool| {
            col(reg, &|r: &Settled| is_bounce(&r.summary) as u8 as f64)
                .iter()
                .filter(|&&b| b > 0.0)
                .count()
        };
        trends.push_str(&format!(
            "- {inc} deg: DR above BM in average ROP at {}, in efficiency at {}; ROP rising with W_0: BM {}, DR {}; BM sticks (stick fraction > 0) at {} hookloads; bit bounce (off bottom more than {} % of the time) at {} hookloads for BM, {} for DR.\n",
            count_above(&col(true, &rop), &col(false, &rop), "hookloads"),
            count_above(&col(true, &eff), &col(false, &eff), "hookloads"),
            count_rising(&col(false, &rop).iter().rev().copied().collect::<Vec<_>>()),
            count_rising(&col(true, &rop).iter().rev().copied().collect::<Vec<_>>()),
            stick.iter().filter(|&&s| s > 0.0).count(),
            100.0 * super::BOUNCE_OFF_BOTTOM,
            bounces(false),
            bounces(true),
        ));
    }
    let unconverged = results.iter().filter(|r| !r.converged).count();
    let report = format!(
        "# Deviated-well study (paper 001, Figs. 9-10)\n\n\
         Paper 001: *Performance Analysis of a Downhole Regulator on Rate-Of-Penetration and Drilling Efficiency: An Autonomous Load Management at Bit*.\n\n\
         Written by `drillsim study deviated` on this machine; every number below comes from that run.\n\n\
         - Base scenario: {}; the study sets the model, the inclination, the formation and the hookload itself.\n\
         - {} runs ({} cores), wall time {wall:.1} s.\n\
         - Each run starts on the stationary state, drops a {:.0} s transient, then averages over a window that doubles from 60 s (up to 960 s) until doubling it changes average ROP, efficiency and cutting force ratio by less than 1 %: {} of {} runs converged{}.\n\
         - `bounce` flags runs off bottom more than {} % of the time: their efficiency and MSE describe bit bounce, not better drilling; the figures mark them with a cross.\n\
         - Values in SI units; `deviated.units.json` gives each column's unit.\n\n\
         ## Trends\n\n{trends}\n\
         ## Figures\n\n![average ROP](deviated_rop.png)\n\n![efficiency](deviated_efficiency.png)\n\n\
         ## Table (`deviated.csv`)\n\n{}",
        super::base_description(base),
        cases.len(),
        rayon::current_num_threads(),
        30.0,
        results.len() - unconverged,
        results.len(),
        if unconverged > 0 { " (the others are reported with their last window change)" } else { "" },
        100.0 * super::BOUNCE_OFF_BOTTOM,
        markdown_table(&header, &rows),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
