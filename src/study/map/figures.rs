//! The user map's figures and report: per string the regime in colour with ROP and
//! severity written in each cell and flagged points marked, the DR/BM ratios of ROP and
//! MSE with their values, the linear growth rate on a scale where any instability shows,
//! the linear boundary over each; and the report, which reads the map out in words.

use super::{ratio, Load, Map, Model};
use crate::error::Error;
use crate::scenario::Scenario;
use crate::stability_maps::heatmap::{heatmap, Grid, Heatmap, Mark, Scale};
use crate::study::regimes::{classify, Regime};
use crate::study::settle::Settled;
use std::path::Path;

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The figures written, as `(file stem, caption)`.
pub type Figures = Vec<(String, String)>;

fn x_label(map: &Map) -> &'static str {
    match map.spec.load {
        Load::Wob(_) => "weight on bit W_0 (kN)",
        Load::Hookload(_) => "hookload H_0 (kN)",
    }
}

/// A grid over the map's axes (load in kN, speed in rpm) of `f(i, j)`.
fn grid(map: &Map, f: &dyn Fn(usize, usize) -> f64) -> Grid {
    let (ni, nj) = (map.loads().len(), map.spec.speeds.len());
    Grid {
        x: map.loads().iter().map(|x| x * 1e-3).collect(),
        y: map.spec.speeds.iter().map(|w| w / RPM).collect(),
        values: (0..ni)
            .flat_map(|i| (0..nj).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect(),
    }
}

fn cells(map: &Map, f: &dyn Fn(usize, usize) -> String) -> Vec<String> {
    let (ni, nj) = (map.loads().len(), map.spec.speeds.len());
    (0..ni)
        .flat_map(|i| (0..nj).map(move |j| (i, j)))
        .map(|(i, j)| f(i, j))
        .collect()
}

/// The linear verdict grid of string `m` (1 unstable, 0 stable, NaN none).
fn verdicts(map: &Map, m: usize) -> Option<Grid> {
    map.spec.linear.then(|| {
        grid(map, &|i, j| {
            map.at(m, i, j)
                .linear
                .as_ref()
                .and_then(|l| l.stable())
                .map_or(f64::NAN, |s| f64::from(u8::from(!s)))
        })
    })
}

/// A heatmap over the map's axes with `grid` in `scale` and `text` in its cells, without
/// a boundary or marks (the callers add theirs).
fn panel<'a>(
    map: &Map,
    title: &'a str,
    colour_label: &'a str,
    grid: &'a Grid,
    scale: Scale,
    text: &'a [String],
) -> Heatmap<'a> {
    Heatmap {
        title,
        x_label: x_label(map),
        y_label: "top-drive speed (rpm)",
        colour_label,
        grid,
        scale,
        boundary: None,
        boundary_label: "",
        marks: &[],
        mark_labels: &[],
        cell_text: text,
    }
}

/// Whether a settled point is flagged: not settled, or with a warning.
fn flagged(s: &Settled) -> bool {
    !s.converged || !s.warnings.is_empty()
}

/// Draws every figure into `out`.
pub fn draw(map: &Map, out: &Path) -> Result<Figures, Error> {
    let fail = |e: String| crate::study::io(out, format!("drawing a figure: {e}"));
    let mut figures = Vec::new();
    let (ni, nj) = (map.loads().len(), map.spec.speeds.len());
    let xs: Vec<f64> = map.loads().iter().map(|x| x * 1e-3).collect();
    let ys: Vec<f64> = map.spec.speeds.iter().map(|w| w / RPM).collect();
    let step = |v: &[f64]| if v.len() > 1 { v[1] - v[0] } else { 1.0 };
    let (dx, dy) = (step(&xs), step(&ys));
    let classes: Vec<_> = Regime::ALL
        .iter()
        .map(|r| (r.label().to_string(), r.colour()))
        .collect();
    for (m, model) in map.spec.models.iter().enumerate() {
        let boundary = verdicts(map, m);
        let run = |i: usize, j: usize| map.at(m, i, j).run.as_ref().ok();
        let regimes = grid(map, &|i, j| {
            run(i, j).map_or(f64::NAN, |s| classify(&s.summary).index() as f64)
        });
        let text = cells(map, &|i, j| {
            run(i, j).map_or("failed".into(), |s| {
                format!(
                    "{:.1} / {:.2}",
                    s.summary.avg_rop * 3600.0,
                    s.summary.severity
                )
            })
        });
        // Flags in the cell's upper left corner, clear of its text.
        let mut marks = Vec::new();
        for i in 0..ni {
            for j in 0..nj {
                if let Some(s) = run(i, j).filter(|s| flagged(s)) {
                    marks.push(Mark {
                        at: (xs[i] - 0.38 * dx, ys[j] + 0.3 * dy),
                        kind: usize::from(!s.converged),
                    });
                }
            }
        }
        let stem = format!("regime_{}", model.label().to_lowercase());
        let title = format!(
            "{}: regime; in each cell average ROP (m/h) / stick-slip severity",
            model.label()
        );
        let h = Heatmap {
            boundary: boundary.as_ref(),
            boundary_label: "linear stability boundary",
            marks: &marks,
            mark_labels: &["a warning (map.csv)", "not settled"],
            ..panel(
                map,
                &title,
                "",
                &regimes,
                Scale::Categorical(classes.clone()),
                &text,
            )
        };
        heatmap(&out.join(&stem), &h).map_err(fail)?;
        figures.push((stem, title));
        if let Some(b) = &boundary {
            let rates = grid(map, &|i, j| {
                map.at(m, i, j)
                    .linear
                    .as_ref()
                    .map_or(f64::NAN, |l| l.abscissa())
            });
            let limit = rates
                .values
                .iter()
                .filter(|v| v.is_finite())
                .fold(0.0f64, |a, v| a.max(v.abs()));
            let text = cells(map, &|i, j| {
                map.at(m, i, j)
                    .linear
                    .as_ref()
                    .map_or(String::new(), |l| match l.stable() {
                        Some(_) => format!("{:.3}", l.abscissa()),
                        None => "no drilling".into(),
                    })
            });
            let stem = format!("linear_{}", model.label().to_lowercase());
            let title = format!(
                "{}: growth rate of the stationary state's rightmost root (1/s)",
                model.label()
            );
            let label = "growth rate (1/s); any red cell is unstable";
            let h = Heatmap {
                boundary: Some(b),
                boundary_label: "linear stability boundary",
                ..panel(map, &title, label, &rates, Scale::Growth { limit }, &text)
            };
            heatmap(&out.join(&stem), &h).map_err(fail)?;
            figures.push((stem, title));
        }
    }
    let both = map.spec.models.contains(&Model::Bm) && map.spec.models.contains(&Model::Dr);
    if both {
        let dr = map
            .spec
            .models
            .iter()
            .position(|&m| m == Model::Dr)
            .expect("DR");
        let boundary = verdicts(map, dr);
        for (stem, what, f) in [
            (
                "ratio_rop",
                "average ROP",
                (|s: &Settled| Some(s.summary.avg_rop)) as fn(&Settled) -> Option<f64>,
            ),
            ("ratio_mse", "MSE", |s: &Settled| s.summary.mse),
        ] {
            let r = grid(map, &|i, j| {
                ratio(map, i, j, f).map_or(f64::NAN, |x| x - 1.0)
            });
            let limit = r
                .values
                .iter()
                .filter(|v| v.is_finite())
                .fold(0.05f64, |a, v| a.max(v.abs()));
            let text = cells(map, &|i, j| {
                ratio(map, i, j, f).map_or(String::new(), |x| format!("{x:.2}"))
            });
            let title = format!("DR/BM {what}; in each cell the ratio");
            let h = Heatmap {
                boundary: boundary.as_ref(),
                boundary_label: "linear stability boundary (DR)",
                ..panel(
                    map,
                    &title,
                    "DR/BM - 1",
                    &r,
                    Scale::Diverging { limit },
                    &text,
                )
            };
            heatmap(&out.join(stem), &h).map_err(fail)?;
            figures.push((stem.to_string(), title));
        }
    }
    Ok(figures)
}

/// `lo-hi unit` of the values `v` (display units), or `none`.
fn span(v: &[f64], unit: &str) -> String {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() {
        return "none".into();
    }
    if lo == hi {
        format!("{lo:.0} {unit}")
    } else {
        format!("{lo:.0}-{hi:.0} {unit}")
    }
}

/// The report: the grid, the rule, per string where each regime lies, the ratios, and the
/// flagged points.
pub fn report(map: &Map, base: &Scenario, figures: &Figures) -> String {
    let (ni, nj) = (map.loads().len(), map.spec.speeds.len());
    let load_kn: Vec<f64> = map.loads().iter().map(|x| x * 1e-3).collect();
    let rpm: Vec<f64> = map.spec.speeds.iter().map(|w| w / RPM).collect();
    let (axis, unit) = match map.spec.load {
        Load::Wob(_) => ("weight on bit", "kN"),
        Load::Hookload(_) => ("hookload", "kN"),
    };
    let (t, w, longest) = map.spec.settle;
    let mut text = format!(
        "# Regime map\n\n\
         Written by `drillsim map`; every number below comes from that run.\n\n\
         - Base scenario: {}; string weight W_s {:.1} kN.\n\
         - Grid: {ni} values of the {axis}, {}, x {nj} speeds, {}, for {}: {} runs in {:.0} s on {} cores.\n\
         - Each point starts on its stationary state with the top drive 1 % fast, slowing to the speed in 1 s; it drops {t:.0} s of transient, then averages over a window that doubles from {w:.0} s up to {longest:.0} s (by default 20, 14 and 28 periods of the string's torsional pendulum, {:.2} s), each window opening and closing at a stick of the bit when it sticks (whole stick-slip cycles), until ROP, efficiency and cutting force ratio change by less than 1 % (\"settled\"). A point that does not settle, or whose run warns (`map.csv`'s `warnings`), is marked.\n\
         - Regimes: jammed, off bottom, bit bounce, stick-slip, doc-limited, oscillating, steady: the first that holds (docs/model.md 10).\n\n",
        crate::study::base_description(base),
        map.string_weight * 1e-3,
        span(&load_kn, unit),
        span(&rpm, "rpm"),
        map.spec.models.iter().map(|m| m.label()).collect::<Vec<_>>().join(" and "),
        map.points.len(),
        map.wall,
        map.cores,
        super::torsional_period(base),
    );
    for (m, model) in map.spec.models.iter().enumerate() {
        text.push_str(&format!("## {}\n\n", model.label()));
        for r in Regime::ALL {
            let at: Vec<(usize, usize)> = (0..ni)
                .flat_map(|i| (0..nj).map(move |j| (i, j)))
                .filter(|&(i, j)| {
                    map.at(m, i, j)
                        .run
                        .as_ref()
                        .is_ok_and(|s| classify(&s.summary) == r)
                })
                .collect();
            if at.is_empty() {
                continue;
            }
            let loads: Vec<f64> = at.iter().map(|&(i, _)| load_kn[i]).collect();
            let speeds: Vec<f64> = at.iter().map(|&(_, j)| rpm[j]).collect();
            let rops: Vec<f64> = at
                .iter()
                .filter_map(|&(i, j)| map.at(m, i, j).run.as_ref().ok())
                .map(|s| s.summary.avg_rop * 3600.0)
                .collect();
            text.push_str(&format!(
                "- {}: {} of {} points, {axis} {}, speeds {}; ROP {}.\n",
                r.label(),
                at.len(),
                ni * nj,
                span(&loads, unit),
                span(&speeds, "rpm"),
                span(&rops, "m/h"),
            ));
            // A steady bit that does not drill rests on its flats: say so, a driller reads
            // "steady" as drilling smoothly.
            let resting: Vec<(usize, usize)> = at
                .iter()
                .copied()
                .filter(|&(i, j)| {
                    r == Regime::Steady
                        && map
                            .at(m, i, j)
                            .run
                            .as_ref()
                            .is_ok_and(|s| s.summary.avg_rop.abs() < 1e-9)
                })
                .collect();
            if !resting.is_empty() {
                let loads: Vec<f64> = resting.iter().map(|&(i, _)| load_kn[i]).collect();
                text.push_str(&format!(
                    "  - of these, {} do not drill (ROP 0: the flats carry the whole weight), {axis} {}.\n",
                    resting.len(),
                    span(&loads, unit),
                ));
            }
        }
        let flagged: Vec<String> = (0..ni)
            .flat_map(|i| (0..nj).map(move |j| (i, j)))
            .filter_map(|(i, j)| {
                let p = map.at(m, i, j);
                let why = match &p.run {
                    Err(e) => e.to_string(),
                    Ok(s) if flagged(s) => {
                        let mut why = s.warnings.clone();
                        if !s.converged {
                            why.insert(
                                0,
                                format!(
                                    "not settled within {:.0} s (last change {:.1} %)",
                                    s.window,
                                    100.0 * s.change
                                ),
                            );
                        }
                        why.join("; ")
                    }
                    Ok(_) => return None,
                };
                Some(format!(
                    "{:.0} {unit}, {:.0} rpm: {why}",
                    load_kn[i], rpm[j]
                ))
            })
            .collect();
        if !flagged.is_empty() {
            text.push_str(&format!("\nFlagged ({}):\n\n", flagged.len()));
            for f in flagged {
                text.push_str(&format!("- {f}\n"));
            }
        }
        if map.spec.linear {
            let unstable = (0..ni * nj)
                .filter(|&q| {
                    map.at(m, q / nj, q % nj)
                        .linear
                        .as_ref()
                        .and_then(|l| l.stable())
                        == Some(false)
                })
                .count();
            text.push_str(&format!(
                "\nLinear analysis: the stationary state is unstable at {unstable} of {} points.\n",
                ni * nj
            ));
        }
        text.push('\n');
    }
    let ratios: Vec<f64> = (0..ni * nj)
        .filter_map(|q| ratio(map, q / nj, q % nj, |s| Some(s.summary.avg_rop)))
        .collect();
    if !ratios.is_empty() {
        let better = ratios.iter().filter(|&&r| r > 1.05).count();
        let worse = ratios.iter().filter(|&&r| r < 0.95).count();
        let lo = ratios.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ratios.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        text.push_str(&format!(
            "## Does the regulator help?\n\nDR/BM average ROP from {lo:.2} to {hi:.2}: of the {} points where both drill, the DR drills more than 5 % faster at {better} and more than 5 % slower at {worse}.\n\n",
            ratios.len()
        ));
    }
    text.push_str("## Figures\n\n");
    for (stem, caption) in figures {
        text.push_str(&format!("![{caption}]({stem}.png)\n\n"));
    }
    text.push_str("Table: `map.csv`, units in `map.units.json`.\n");
    text
}
