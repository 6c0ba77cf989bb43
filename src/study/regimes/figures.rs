//! The regime maps' figures: per model the regime (started near the stationary state and
//! from rest, the points where the start decides marked), stick and off-bottom fractions,
//! average ROP and efficiency, and the DR/BM ratio maps; each with the linear boundary.
//! Also lists where the start decides and where the linear verdict and the simulation
//! disagree.

use super::{classify, Regime, Start, RPM};
use crate::error::Error;
use crate::measures::Summary;
use crate::stability::map::MapPoint;
use crate::stability_maps::heatmap::{heatmap, Grid, Heatmap, Mark, Scale};
use crate::study::io;
use plotters::style::RGBColor;
use std::path::Path;

/// What the maps' figures leave for the report.
pub struct MapFindings {
    /// Points where the start decides the regime.
    pub coexist: Vec<String>,
    /// Points where the linear verdict and the simulated regime disagree.
    pub disagree: Vec<String>,
    /// DR/BM of the average ROP over the grid.
    pub rop_ratio: Grid,
    /// DR/BM of the efficiency over the grid.
    pub eff_ratio: Grid,
}

/// Draws every map figure into `out`. `summary(reg, start, i, j)` is the settled window
/// of the run at hookload `i`, speed `j`; `linear_at(reg, i, j)` the linear verdict there;
/// `boundary` the verdict grids (BM, DR) whose edges are drawn.
pub fn map_figures<'a>(
    out: &Path,
    hookloads: &[f64],
    speeds: &[f64],
    summary: &dyn Fn(bool, Start, usize, usize) -> Option<&'a Summary>,
    linear_at: &dyn Fn(bool, usize, usize) -> &'a MapPoint,
    boundary: &[Grid],
) -> Result<MapFindings, Error> {
    let (nh, nw) = (hookloads.len(), speeds.len());
    let hx: Vec<f64> = hookloads.iter().map(|h| h * 1e-3).collect();
    let wy: Vec<f64> = speeds.iter().map(|w| w / RPM).collect();
    let grid_of = |f: &dyn Fn(usize, usize) -> f64| Grid {
        x: hx.clone(),
        y: wy.clone(),
        values: (0..nh)
            .flat_map(|i| (0..nw).map(move |j| (i, j)))
            .map(|(i, j)| f(i, j))
            .collect(),
    };
    let value = |reg: bool, start: Start, i: usize, j: usize, f: &dyn Fn(&Summary) -> f64| {
        summary(reg, start, i, j).map_or(f64::NAN, f)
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
                cell_text: &[],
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
        for (i, &h) in hx.iter().enumerate() {
            for (j, &w) in wy.iter().enumerate() {
                let a = summary(reg, Start::Stationary, i, j).map(classify);
                let b = summary(reg, Start::FromRest, i, j).map(classify);
                if let (Some(a), Some(b)) = (a, b) {
                    if a != b {
                        marks.push(Mark {
                            at: (h, w),
                            kind: 0,
                        });
                        coexist.push(format!("{m} {:.0} kN {:.0} rpm: {} near the stationary state, {} from rest (linear: {})",
                            h, w, a.label(), b.label(), linear_at(reg, i, j).verdict()));
                    }
                    let lin = linear_at(reg, i, j).stable();
                    if lin == Some(true) && a != Regime::Steady {
                        disagree.push(format!("{m} {:.0} kN {:.0} rpm: linearly stable, yet {} near the stationary state", h, w, a.label()));
                    } else if lin == Some(false) && a == Regime::Steady {
                        disagree.push(format!("{m} {:.0} kN {:.0} rpm: linearly unstable (abscissa {:.3} 1/s), yet steady", h, w, linear_at(reg, i, j).abscissa()));
                    }
                }
            }
        }
        for (start, tag) in [
            (Start::Stationary, "started near the stationary state"),
            (Start::FromRest, "started from rest"),
        ] {
            let g = grid_of(&|i, j| value(reg, start, i, j, &|s| classify(s).index() as f64));
            let stem = if start == Start::Stationary {
                format!("regime_{lower}")
            } else {
                format!("regime_{lower}_from_rest")
            };
            let (mk, ml): (&[Mark], &[&str]) = if start == Start::FromRest {
                (
                    &marks,
                    &["regime differs from the run started near the stationary state"],
                )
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
        let rop_hi = (0..nh * nw)
            .flat_map(|q| [false, true].map(|r| summary(r, Start::Stationary, q / nw, q % nw)))
            .flatten()
            .map(|s| s.avg_rop * 3600.0)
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

    Ok(MapFindings {
        coexist,
        disagree,
        rop_ratio,
        eff_ratio,
    })
}
