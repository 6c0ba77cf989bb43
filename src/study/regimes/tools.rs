//! The tool's settings at the nominal load and speed: DR/BM ratios of the settled average
//! ROP and efficiency, one setting at a time (preload, damper, spring rate, lead) and over
//! preload x damper together, as line charts, a colour map and a table.

use super::{classify, Case, Regime, Start, RPM};
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;
use crate::stability_maps::heatmap::{heatmap, Grid, Heatmap, Mark, Scale};
use crate::stability_maps::table::{cell, write_table};
use crate::study::plot::{line_chart, Series};
use crate::study::{io, run_distinct_cases};
use std::path::Path;

/// The tool settings swept at the nominal load: FMI name, display label, display unit
/// factor, and values (SI). The ranges bracket `docs/model.md` 9's defaults; see the report.
pub fn tool_settings() -> Vec<(&'static str, &'static str, f64, Vec<f64>)> {
    let geometric = |a: f64, b: f64, n: usize| -> Vec<f64> {
        (0..n)
            .map(|k| a * (b / a).powf(k as f64 / (n - 1) as f64))
            .collect()
    };
    vec![
        (
            "regulator.F_pre",
            "preload F_pre (kN)",
            1e-3,
            (0..7).map(|k| 50e3 + 25e3 * k as f64).collect(),
        ),
        (
            "regulator.D",
            "damper D_b (kN s/m)",
            1e-3,
            geometric(1e4, 1e6, 7),
        ),
        (
            "regulator.K",
            "spring rate K_b (kN/m)",
            1e-3,
            geometric(2.5e5, 4e6, 7),
        ),
        (
            "regulator.lead",
            "spline lead h_b (m/turn)",
            1.0,
            geometric(0.25, 4.0, 7),
        ),
    ]
}

/// The preload x damper grid of the tool-settings map: 50-200 kN x 1e4-2e6 N s/m.
pub fn preload_damper_grid() -> (Vec<f64>, Vec<f64>) {
    (
        (0..7).map(|k| 50e3 + 25e3 * k as f64).collect(),
        (0..7).map(|k| 1e4 * 200f64.powf(k as f64 / 6.0)).collect(),
    )
}

/// What the tool-settings runs give the report.
pub struct ToolOutcome {
    /// The BM at the nominal load and speed.
    pub bm: Summary,
    /// Best and worst DR/BM over preload x damper, as Markdown items.
    pub pair_text: String,
    /// One row per one-at-a-time setting: name, value, ROP ratio, efficiency ratio, regime.
    pub table: Vec<Vec<String>>,
    /// Runs made.
    pub runs: usize,
    /// Wall time, s.
    pub wall: f64,
}

/// Runs the tool settings at `nominal` (hookload N, speed rad/s) on `base`; writes the
/// figures and `tool_settings.csv` into `out`.
pub fn run_tools(
    base: &Scenario,
    out: &Path,
    serial: bool,
    nominal: (f64, f64),
) -> Result<ToolOutcome, Error> {
    let clock_tool = std::time::Instant::now();
    let settings = tool_settings();
    let mut tool_cases = vec![Case {
        regulator: false,
        hookload: nominal.0,
        speed: nominal.1,
        start: Start::Stationary,
        settings: Vec::new(),
    }];
    for (name, _, _, values) in &settings {
        for &v in values {
            tool_cases.push(Case {
                regulator: true,
                settings: vec![(name, v)],
                ..tool_cases[0].clone()
            });
        }
    }
    let (preloads, dampers) = preload_damper_grid();
    let pair_start = tool_cases.len();
    for &f in &preloads {
        for &d in &dampers {
            tool_cases.push(Case {
                regulator: true,
                settings: vec![("regulator.F_pre", f), ("regulator.D", d)],
                ..tool_cases[0].clone()
            });
        }
    }
    // The default preload, spring rate and lead are each the base DR, as is the preload x
    // damper pair at the default preload and the damper's first value: run once.
    let tool_results = run_distinct_cases(
        &tool_cases,
        serial,
        "tool settings",
        |c| c.scenario(base),
        |c| c.settle(base),
    );
    let tool_wall = clock_tool.elapsed().as_secs_f64();
    let bm = tool_results[0].as_ref().map_err(Clone::clone)?.summary;
    let mut tool_rows = Vec::new();
    let mut tool_table = Vec::new();
    let mut k = 1;
    for (name, label, scale, values) in &settings {
        let (mut rop, mut eff, mut bounce) = (Vec::new(), Vec::new(), Vec::new());
        for &v in values {
            if let Ok(s) = &tool_results[k] {
                let (a, b) = (
                    s.summary.avg_rop / bm.avg_rop,
                    s.summary.efficiency / bm.efficiency,
                );
                rop.push((v * scale, a));
                eff.push((v * scale, b));
                bounce.push(classify(&s.summary) == Regime::BitBounce);
                tool_rows.push(vec![
                    name.to_string(),
                    cell(v),
                    cell(s.summary.avg_rop),
                    cell(bm.avg_rop),
                    cell(a),
                    cell(s.summary.efficiency),
                    cell(bm.efficiency),
                    cell(b),
                    classify(&s.summary).label().to_string(),
                    cell(s.summary.stick_fraction),
                    cell(s.summary.off_bottom_fraction),
                ]);
                tool_table.push(vec![
                    name.to_string(),
                    format!("{:.4}", v * scale),
                    format!("{a:.3}"),
                    format!("{b:.3}"),
                    classify(&s.summary).label().to_string(),
                ]);
            }
            k += 1;
        }
        if rop.is_empty() {
            continue;
        }
        let stem = out.join(format!(
            "tool_{}",
            name.trim_start_matches("regulator.").to_lowercase()
        ));
        line_chart(
            &stem,
            &format!(
                "DR/BM at {:.0} kN, {:.0} rpm over the {label}",
                nominal.0 * 1e-3,
                nominal.1 / RPM
            ),
            label,
            "DR/BM ratio (-)",
            &[
                Series {
                    label: "average ROP".into(),
                    points: rop,
                    colour: 0,
                    dashed: false,
                    flagged: bounce.clone(),
                },
                Series {
                    label: "efficiency".into(),
                    points: eff,
                    colour: 1,
                    dashed: true,
                    flagged: bounce,
                },
            ],
        )
        .map_err(|e| io(&stem, e))?;
    }
    write_table(
        &out.join("tool_settings"),
        &[
            ("setting", "FMI name"),
            ("value", "SI (N, N s/m, N/m, m)"),
            ("dr_rop", "m/s"),
            ("bm_rop", "m/s"),
            ("rop_ratio", "1"),
            ("dr_efficiency", "1"),
            ("bm_efficiency", "1"),
            ("efficiency_ratio", "1"),
            ("dr_regime", "regime"),
            ("dr_stick_fraction", "1"),
            ("dr_off_bottom_fraction", "1"),
        ],
        &tool_rows,
    )?;

    // The preload x damper maps of the DR/BM ratios.
    let pair_ratio = |f: &dyn Fn(&Summary) -> f64| Grid {
        x: preloads.iter().map(|p| p * 1e-3).collect(),
        y: dampers.iter().map(|d| d.log10()).collect(),
        values: (0..preloads.len() * dampers.len())
            .map(|q| {
                tool_results[pair_start + q]
                    .as_ref()
                    .map_or(f64::NAN, |s| 100.0 * (f(&s.summary) / f(&bm) - 1.0))
            })
            .collect(),
    };
    let mut pair_text = String::new();
    for (stem, title, g) in [
        ("tool_ratio_rop", "average ROP", pair_ratio(&|s| s.avg_rop)),
        (
            "tool_ratio_efficiency",
            "efficiency",
            pair_ratio(&|s| s.efficiency),
        ),
    ] {
        let limit = g
            .values
            .iter()
            .filter(|v| v.is_finite())
            .fold(1.0f64, |a, v| a.max(v.abs()));
        let best = g
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .max_by(|a, b| a.1.total_cmp(b.1));
        let worst = g
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .min_by(|a, b| a.1.total_cmp(b.1));
        let nd = dampers.len();
        let name = |q: usize| {
            format!(
                "F_pre {:.0} kN, D_b {:.2e} N s/m",
                preloads[q / nd] * 1e-3,
                dampers[q % nd]
            )
        };
        if let (Some(b), Some(w)) = (best, worst) {
            pair_text.push_str(&format!(
                "- {title}: DR/BM - 1 from {:+.1} % ({}) to {:+.1} % ({})\n",
                w.1,
                name(w.0),
                b.1,
                name(b.0)
            ));
        }
        let marks: Vec<Mark> = (0..preloads.len() * nd)
            .filter_map(|q| {
                tool_results[pair_start + q]
                    .as_ref()
                    .ok()
                    .map(|s| (q, classify(&s.summary)))
            })
            .filter(|(_, r)| *r != Regime::Steady)
            .map(|(q, r)| Mark {
                at: (preloads[q / nd] * 1e-3, dampers[q % nd].log10()),
                kind: usize::from(r != Regime::BitBounce),
            })
            .collect();
        let path = out.join(stem);
        heatmap(&path, &Heatmap {
            title: &format!("DR/BM {title} at {:.0} kN, {:.0} rpm over preload and damper (red: the DR gains)", nominal.0 * 1e-3, nominal.1 / RPM),
            x_label: "preload F_pre (kN)", y_label: "log10 of the damper D_b (N s/m)", colour_label: "DR/BM - 1 (%)",
            grid: &g, scale: Scale::Diverging { limit }, boundary: None, boundary_label: "",
            marks: &marks, mark_labels: &["DR bounces", "DR sticks or oscillates"], cell_text: &[],
        }).map_err(|e| io(&path, e))?;
    }

    Ok(ToolOutcome {
        bm,
        pair_text,
        table: tool_table,
        runs: tool_cases.len(),
        wall: tool_wall,
    })
}
