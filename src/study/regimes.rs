//! `drillsim study regimes`: simulated regime maps over hookload x top-drive speed for BM
//! and DR beside the linear stability boundary (`MODEL.md` 10 and 13): the regime, the
//! stick and off-bottom fractions, the settled average ROP and efficiency, the DR/BM
//! ratios, the same ratios at the nominal load over the tool's settings, and a second map
//! started from rest (a large disturbance) that finds limit cycles coexisting with a
//! linearly stable state.

use super::plot::{line_chart, Series};
use super::settle::{settle, Settled};
use super::{io, markdown_table, run_cases};
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;
use crate::stability::heatmap::{heatmap, Grid, Heatmap, Mark, Scale};
use crate::stability::map::{stability_map, MapPoint, MapSpec};
use crate::stability::table::{cell, write_table};
use crate::stability::Discretization;
use crate::InputSignal;
use plotters::style::RGBColor;
use std::path::Path;

const RPM: f64 = std::f64::consts::PI / 30.0;

/// A time fraction above this counts (stick, lift-off, depth-of-cut limit), -.
pub const FRACTION: f64 = 1e-3;
/// A stick-slip severity above this, without stick or lift-off, is a limit cycle, -.
pub const SEVERITY: f64 = 0.02;

/// What a settled run does.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Regime {
    /// The stationary state (or an oscillation below [`SEVERITY`]).
    Steady,
    /// A limit cycle in full contact, no stick, no lift-off (the axial regenerative cycle).
    Oscillating,
    /// Torsional stick-slip: the bit stops.
    StickSlip,
    /// Bit bounce: the bit leaves the rock.
    BitBounce,
    /// The bit body rides on the rock at the depth-of-cut limit (`MODEL.md` 11).
    DocLimited,
}

impl Regime {
    /// All regimes in the order of [`Regime::index`].
    pub const ALL: [Regime; 5] = [
        Regime::Steady,
        Regime::Oscillating,
        Regime::StickSlip,
        Regime::BitBounce,
        Regime::DocLimited,
    ];
    /// Name for tables and legends.
    pub fn label(&self) -> &'static str {
        match self {
            Regime::Steady => "steady",
            Regime::Oscillating => "oscillating",
            Regime::StickSlip => "stick-slip",
            Regime::BitBounce => "bit bounce",
            Regime::DocLimited => "doc-limited",
        }
    }
    /// Position in [`Regime::ALL`].
    pub fn index(&self) -> usize {
        Regime::ALL.iter().position(|r| r == self).expect("listed")
    }
    fn colour(&self) -> RGBColor {
        match self {
            Regime::Steady => RGBColor(120, 190, 120),
            Regime::Oscillating => RGBColor(240, 200, 80),
            Regime::StickSlip => RGBColor(210, 60, 50),
            Regime::BitBounce => RGBColor(90, 80, 200),
            Regime::DocLimited => RGBColor(60, 60, 60),
        }
    }
}

/// The classifier: the first rule that holds names the regime, else steady. The
/// depth-of-cut limit's class is one more row, `(Regime::DocLimited, |s|
/// s.doc_limited_fraction > FRACTION)`, once the summary reports that fraction.
const RULES: &[(Regime, fn(&Summary) -> bool)] = &[
    (Regime::BitBounce, |s| s.off_bottom_fraction > FRACTION),
    (Regime::StickSlip, |s| s.stick_fraction > FRACTION),
    (Regime::Oscillating, |s| s.severity > SEVERITY),
];

/// The regime of a settled window.
pub fn classify(s: &Summary) -> Regime {
    RULES
        .iter()
        .find(|(_, holds)| holds(s))
        .map_or(Regime::Steady, |r| r.0)
}

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// On the stationary state of its inputs (a linearly unstable one leaves by round-off
    /// and the discretization's own small disturbance).
    Stationary,
    /// From rest: the bit on bottom, not turning, the top drive ramped to speed in 2 s.
    FromRest,
}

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
        sc.hookload = InputSignal::constant(self.hookload);
        sc.topdrive_speed = match self.start {
            Start::Stationary => InputSignal::constant(self.speed),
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

/// The tool settings swept at the nominal load: FMI name, display label, display unit
/// factor, and values (SI). The ranges bracket `MODEL.md` 9's defaults; see the report.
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

    // The tool's settings at the nominal load and speed.
    let nominal = (
        crate::variables::DEFAULT_HOOKLOAD,
        crate::variables::DEFAULT_TOPDRIVE_SPEED,
    );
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
    let tool_results = run_cases(&tool_cases, serial, "tool settings", |c| c.settle(base));
    let tool_wall = clock_tool.elapsed().as_secs_f64();

    // Table of the maps.
    let columns: &[(&str, &str)] = &[
        ("model", "BM or DR"),
        ("start", "stationary or from rest"),
        ("hookload", "N"),
        ("applied_weight", "N"),
        ("topdrive_speed", "rad/s"),
        (
            "regime",
            "steady, oscillating, stick-slip, bit bounce, doc-limited",
        ),
        ("stick_fraction", "-"),
        ("off_bottom_fraction", "-"),
        ("severity", "-"),
        ("avg_rop", "m/s"),
        ("efficiency", "-"),
        ("cutting_force_ratio", "-"),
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
                "stationary"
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
                    cell(m.severity),
                    cell(m.avg_rop),
                    cell(m.efficiency),
                    cell(m.cutting_force_ratio),
                    m.mse.map_or(String::new(), cell),
                ]);
            }
            Err(_) => row.extend(std::iter::repeat_n(String::new(), 8)),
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

    // Figures.
    let hx: Vec<f64> = spec.hookloads.iter().map(|h| h * 1e-3).collect();
    let wy: Vec<f64> = spec.speeds.iter().map(|w| w / RPM).collect();
    let grid_of = |f: &dyn Fn(usize, usize) -> f64| Grid {
        x: hx.clone(),
        y: wy.clone(),
        values: (0..nh)
            .flat_map(|i| (0..nw).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect(),
    };
    let value = |reg: bool, start: Start, i: usize, j: usize, f: &dyn Fn(&Summary) -> f64| {
        summary(at(reg, start, i, j)).map_or(f64::NAN, f)
    };
    let classes: Vec<(String, RGBColor)> = Regime::ALL
        .iter()
        .map(|r| (r.label().to_string(), r.colour()))
        .collect();
    let fig = |stem: &str,
               title: &str,
               label: &str,
               grid: &Grid,
               scale: Scale,
               reg: bool,
               marks: &[Mark],
               mark_labels: &[&str]| {
        let path = out.join(stem);
        heatmap(
            &path,
            &Heatmap {
                title,
                x_label: "hookload H_0 (kN)",
                y_label: "top-drive speed (rpm)",
                colour_label: label,
                grid,
                scale,
                boundary: Some(&boundary[usize::from(reg)]),
                boundary_label: if reg {
                    "linear stability boundary (DR)"
                } else {
                    "linear stability boundary (BM)"
                },
                marks,
                mark_labels,
            },
        )
        .map_err(|e| io(&path, e))
    };
    let mut coexist: Vec<String> = Vec::new();
    let mut disagree: Vec<String> = Vec::new();
    for reg in [false, true] {
        let m = if reg { "DR" } else { "BM" };
        let lower = m.to_lowercase();
        let mut marks = Vec::new();
        for i in 0..nh {
            for j in 0..nw {
                let a = summary(at(reg, Start::Stationary, i, j)).map(classify);
                let b = summary(at(reg, Start::FromRest, i, j)).map(classify);
                if let (Some(a), Some(b)) = (a, b) {
                    if a != b {
                        marks.push(Mark {
                            at: (hx[i], wy[j]),
                            kind: 0,
                        });
                        coexist.push(format!("{m} {:.0} kN {:.0} rpm: {} from the stationary state, {} from rest (linear: {})",
                            hx[i], wy[j], a.label(), b.label(), linear_at(reg, i, j).verdict()));
                    }
                    let lin = linear_at(reg, i, j).stable();
                    if lin == Some(true) && a != Regime::Steady {
                        disagree.push(format!("{m} {:.0} kN {:.0} rpm: linearly stable, yet {} from the stationary state", hx[i], wy[j], a.label()));
                    } else if lin == Some(false) && a == Regime::Steady {
                        disagree.push(format!("{m} {:.0} kN {:.0} rpm: linearly unstable (abscissa {:.3} 1/s), yet steady", hx[i], wy[j], linear_at(reg, i, j).abscissa()));
                    }
                }
            }
        }
        for (start, tag) in [
            (Start::Stationary, "stationary start"),
            (Start::FromRest, "started from rest"),
        ] {
            let g = grid_of(&|i, j| value(reg, start, i, j, &|s| classify(s).index() as f64));
            let stem = if start == Start::Stationary {
                format!("regime_{lower}")
            } else {
                format!("regime_{lower}_from_rest")
            };
            let (mk, ml): (&[Mark], &[&str]) = if start == Start::FromRest {
                (&marks, &["regime differs from the stationary start"])
            } else {
                (&[], &[])
            };
            fig(
                &stem,
                &format!("{m}: simulated regime, {tag}"),
                "regime",
                &g,
                Scale::Categorical(classes.clone()),
                reg,
                mk,
                ml,
            )?;
        }
        let seq = |lo: f64, hi: f64| Scale::Sequential { lo, hi };
        let st = Start::Stationary;
        fig(
            &format!("stick_{lower}"),
            &format!("{m}: stick time fraction"),
            "stick fraction (-)",
            &grid_of(&|i, j| value(reg, st, i, j, &|s| s.stick_fraction)),
            seq(0.0, 1.0),
            reg,
            &[],
            &[],
        )?;
        fig(
            &format!("off_bottom_{lower}"),
            &format!("{m}: off-bottom time fraction"),
            "off-bottom fraction (-)",
            &grid_of(&|i, j| value(reg, st, i, j, &|s| s.off_bottom_fraction)),
            seq(0.0, 1.0),
            reg,
            &[],
            &[],
        )?;
        let rop_hi = results
            .iter()
            .filter_map(|r| r.as_ref().ok())
            .map(|s| s.summary.avg_rop * 3600.0)
            .fold(0.0, f64::max);
        fig(
            &format!("rop_{lower}"),
            &format!("{m}: settled average ROP"),
            "average ROP (m/h)",
            &grid_of(&|i, j| value(reg, st, i, j, &|s| s.avg_rop * 3600.0)),
            seq(0.0, rop_hi),
            reg,
            &[],
            &[],
        )?;
        fig(
            &format!("efficiency_{lower}"),
            &format!("{m}: drilling efficiency"),
            "efficiency (-)",
            &grid_of(&|i, j| value(reg, st, i, j, &|s| s.efficiency)),
            seq(0.0, 1.0),
            reg,
            &[],
            &[],
        )?;
    }
    let ratio = |i: usize, j: usize, f: &dyn Fn(&Summary) -> f64| {
        let (a, b) = (
            value(true, Start::Stationary, i, j, f),
            value(false, Start::Stationary, i, j, f),
        );
        if b > 0.0 {
            a / b
        } else {
            f64::NAN
        }
    };
    let rop_ratio = grid_of(&|i, j| ratio(i, j, &|s| s.avg_rop));
    let eff_ratio = grid_of(&|i, j| ratio(i, j, &|s| s.efficiency));
    let pct = |g: &Grid| Grid {
        values: g.values.iter().map(|v| 100.0 * (v - 1.0)).collect(),
        ..g.clone()
    };
    for (stem, title, g) in [
        ("ratio_rop", "DR/BM: settled average ROP", &rop_ratio),
        ("ratio_efficiency", "DR/BM: drilling efficiency", &eff_ratio),
    ] {
        let p = pct(g);
        let limit = p
            .values
            .iter()
            .filter(|v| v.is_finite())
            .fold(1.0f64, |a, v| a.max(v.abs()));
        fig(
            stem,
            &format!("{title} (red: the DR gains)"),
            "DR/BM - 1 (%)",
            &p,
            Scale::Diverging { limit },
            true,
            &[],
            &[],
        )?;
    }

    // Tool settings.
    let bm = tool_results[0].as_ref().map_err(Clone::clone)?.summary;
    let mut tool_rows = Vec::new();
    let mut tool_table = Vec::new();
    let mut k = 1;
    for (name, label, scale, values) in &settings {
        let (mut rop, mut eff) = (Vec::new(), Vec::new());
        for &v in values {
            if let Ok(s) = &tool_results[k] {
                let (a, b) = (
                    s.summary.avg_rop / bm.avg_rop,
                    s.summary.efficiency / bm.efficiency,
                );
                rop.push((v * scale, a));
                eff.push((v * scale, b));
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
                },
                Series {
                    label: "efficiency".into(),
                    points: eff,
                    colour: 1,
                    dashed: true,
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
            ("rop_ratio", "-"),
            ("dr_efficiency", "-"),
            ("bm_efficiency", "-"),
            ("efficiency_ratio", "-"),
            ("dr_regime", "regime"),
            ("dr_stick_fraction", "-"),
            ("dr_off_bottom_fraction", "-"),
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
            marks: &marks, mark_labels: &["DR bounces", "DR sticks or oscillates"],
        }).map_err(|e| io(&path, e))?;
    }

    let wall = clock.elapsed().as_secs_f64();
    let failed = results
        .iter()
        .chain(&tool_results)
        .filter(|r| r.is_err())
        .count();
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
                    "from the stationary state"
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
         - Grid: {nh} hookloads from {:.0} to {:.0} kN x {nw} speeds from {:.0} to {:.0} rpm, BM and DR, each started on the stationary state and from rest: {} runs; {} tool-setting runs at {:.0} kN, {:.0} rpm. {failed} runs failed.\n\
         - Wall time {wall:.0} s on {} cores: maps {map_wall:.0} s, linear maps ({}x finer grid) {lin_wall:.1} s, tool settings {tool_wall:.0} s.\n\
         - Settling: each run drops {:.0} s, then averages over a window doubling from {:.0} s up to {:.0} s until ROP, efficiency and cutting force ratio change by less than 1 %; {unconverged} map runs did not converge within that (limit cycles with long periods, reported with their last window).\n\
         - Regimes: bit bounce if off bottom more than {FRACTION} of the time, else stick-slip if stuck more than that, else oscillating if the severity exceeds {SEVERITY}, else steady.\n\n\
         ## Regime counts\n\n{counts}\n\
         ## DR/BM ratios over the map (stationary start)\n\n\
         - average ROP: {}\n- efficiency: {}\n\n\
         ## Coexisting regimes (the start decides)\n\n{}\n\
         ## Linear boundary against the simulation (stationary start)\n\n{}\n\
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
        hx[0], hx[nh - 1], wy[0], wy[nw - 1], cases.len(), tool_cases.len(), nominal.0 * 1e-3, nominal.1 / RPM,
        rayon::current_num_threads(), r, SETTLE.0, SETTLE.1, SETTLE.2,
        quantiles(&rop_ratio.values), quantiles(&eff_ratio.values),
        list(&coexist), list(&disagree), bm.avg_rop * 3600.0, bm.efficiency,
        markdown_table(&["setting", "value (display unit)", "ROP ratio", "efficiency ratio", "DR regime"], &tool_table),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
