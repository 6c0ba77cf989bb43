//! `drillsim study interbedded`: paper 001 Figs. 11-15. Alternating soft and hard layers
//! of equal thickness `H = 1..10 b`, hookload 420 and 440 kN, 80 rpm, BM against DR:
//! average ROP, efficiency, cutting and contact force ratios over whole layer pairs, the
//! time split between the layers, the bit-velocity time series for `H = b`, 440 kN (DR,
//! paper 001 Fig. 11), and ROP and WOB against time in thin layers (`H = b`) for both
//! models (paper 000 Fig. 2). Runs flagged as bit bounce are marked, not ranked.

use super::plot::{layered_time_series, line_chart, Series};
use super::settle::{settle, Settled};
use super::{
    count_above, io, is_bounce, markdown_table, run_cases_longest_first, write_csv_with_units,
};
use crate::error::Error;
use crate::measures::column;
use crate::measures::Summary;
use crate::scenario::Scenario;
use std::path::Path;

/// Hookloads of the study, N.
pub const HOOKLOADS: [f64; 2] = [420e3, 440e3];
/// Soft and hard rock `(epsilon, sigma, mu)`, paper 001 Table 1.
pub const SOFT: (f64, f64, f64) = (150e6, 150e6, 0.75);
/// Hard rock.
pub const HARD: (f64, f64, f64) = (200e6, 200e6, 1.0);

/// One run of the study.
#[derive(Debug, Clone)]
pub struct Case {
    /// DR (true) or BM.
    pub regulator: bool,
    /// Hookload, N.
    pub hookload: f64,
    /// Layer thickness over bit height, `H / b`.
    pub ratio: u32,
}

/// The `formation` JSON of soft and hard layers of thickness `h`, from the initial tip on.
pub fn formation(h: f64) -> String {
    let layer = |(e, s, m): (f64, f64, f64)| {
        format!(r#"{{"thickness": {h}, "epsilon": {e}, "sigma": {s}, "mu": {m}}}"#)
    };
    format!(
        r#"{{"top": 0.0, "repeat": true, "layers": [{}, {}]}}"#,
        layer(SOFT),
        layer(HARD)
    )
}

impl Case {
    /// The case's scenario on top of `base` (soft `rock.*` above the top, as the first layer).
    pub fn scenario(&self, base: &Scenario) -> Scenario {
        let mut sc = base.clone();
        sc.params.regulator.enabled = self.regulator;
        sc.params.rock.epsilon = SOFT.0;
        sc.params.rock.sigma = SOFT.1;
        sc.params.rock.mu = SOFT.2;
        sc.params.formation = formation(self.ratio as f64 * sc.params.bit.height);
        sc.set_hookload(crate::InputSignal::constant(self.hookload));
        sc
    }
}

fn model(reg: bool) -> &'static str {
    if reg {
        "DR"
    } else {
        "BM"
    }
}

/// Paper 001 eq. 21 over the layers of `layers`: the thickness-weighted harmonic mean of the
/// layers' ROPs, `sum H_k / sum (H_k / V_k)`, with `H_k` the depth drilled in layer `k`
/// over the window (over whole layer pairs that is each layer's thickness times the pairs,
/// up to the one step that straddles a boundary), m/s. Taken over the same whole pairs as
/// the pair average, it equals it: drilled depth over time.
pub fn eq21_harmonic(layers: &[(i32, Summary)]) -> f64 {
    let (depth, time) = layers
        .iter()
        .filter(|(_, s)| s.drilled_depth > 0.0 && s.avg_rop > 0.0)
        .fold((0.0, 0.0), |(d, t), (_, s)| {
            (d + s.drilled_depth, t + s.drilled_depth / s.avg_rop)
        });
    if time > 0.0 {
        depth / time
    } else {
        f64::NAN
    }
}

/// The measures of layer `k` (0 soft, 1 hard) of a settled run, if it drilled there.
fn layer(r: &Settled, k: i32) -> Option<&Summary> {
    r.layers.iter().find(|(l, _)| *l == k).map(|(_, s)| s)
}

/// Runs the study on `base` into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let mut cases = Vec::new();
    for regulator in [false, true] {
        for hookload in HOOKLOADS {
            for ratio in 1..=10 {
                cases.push(Case {
                    regulator,
                    hookload,
                    ratio,
                });
            }
        }
    }
    // Whole layer pairs only: 2, 4, then 8 pairs until doubling changes the averages < 1 %.
    // Thick layers first: a layer pair takes a time in proportion to its thickness.
    let pair_time = |c: &Case| f64::from(c.ratio);
    let results: Vec<Settled> =
        run_cases_longest_first(&cases, serial, "interbedded", pair_time, |c| {
            settle(&c.scenario(base), 5.0, 2.0, 8.0, 40_000.0)
        })
        .into_iter()
        .collect::<Result<_, _>>()?;
    let wall = start.elapsed().as_secs_f64();
    let of_layer =
        |r: &Settled, k: i32, f: &dyn Fn(&Summary) -> f64| layer(r, k).map_or(f64::NAN, f);
    let time_share = |r: &Settled, k: i32| of_layer(r, k, &|s| s.duration) / r.summary.duration;
    let columns = [
        ("model", ""),
        ("hookload", "N"),
        ("H_over_b", "1"),
        ("avg_rop", "m/s"),
        ("avg_rop_soft", "m/s"),
        ("avg_rop_hard", "m/s"),
        ("eq21_harmonic", "m/s"),
        ("time_fraction_soft", "1"),
        ("time_fraction_hard", "1"),
        column("efficiency"),
        column("cutting_force_ratio"),
        column("contact_force_ratio"),
        ("mse", "Pa"),
        column("stick_fraction"),
        column("off_bottom_fraction"),
        column("doc_limited_fraction"),
        ("doc_limited_fraction_soft", "1"),
        ("doc_limited_fraction_hard", "1"),
        ("bounce", ""),
        ("layer_pairs", "1"),
        ("window_change", "1"),
        ("converged", ""),
    ];
    let rows: Vec<Vec<String>> = cases
        .iter()
        .zip(&results)
        .map(|(c, r)| {
            let s = &r.summary;
            vec![
                model(c.regulator).to_string(),
                format!("{:.0}", c.hookload),
                c.ratio.to_string(),
                format!("{:.5e}", s.avg_rop),
                format!("{:.5e}", of_layer(r, 0, &|s| s.avg_rop)),
                format!("{:.5e}", of_layer(r, 1, &|s| s.avg_rop)),
                format!("{:.5e}", eq21_harmonic(&r.layers)),
                format!("{:.4}", time_share(r, 0)),
                format!("{:.4}", time_share(r, 1)),
                format!("{:.4}", s.efficiency),
                format!("{:.4}", s.cutting_force_ratio),
                format!("{:.4}", s.contact_force_ratio),
                format!("{:.4e}", s.mse.unwrap_or(f64::NAN)),
                format!("{:.3}", s.stick_fraction),
                format!("{:.3}", s.off_bottom_fraction),
                format!("{:.4}", s.doc_limited_fraction),
                format!("{:.4}", of_layer(r, 0, &|s| s.doc_limited_fraction)),
                format!("{:.4}", of_layer(r, 1, &|s| s.doc_limited_fraction)),
                is_bounce(s).to_string(),
                format!("{:.0}", r.window),
                format!("{:.2e}", r.change),
                r.converged.to_string(),
            ]
        })
        .collect();
    write_csv_with_units(&out.join("interbedded.csv"), &columns, &rows)?;

    let pick = |reg: bool, h: f64, f: &dyn Fn(&Settled) -> f64| -> (Vec<(f64, f64)>, Vec<bool>) {
        cases
            .iter()
            .zip(&results)
            .filter(|(c, _)| c.regulator == reg && c.hookload == h)
            .map(|(c, r)| ((c.ratio as f64, f(r)), is_bounce(&r.summary)))
            .unzip()
    };
    let rop = |r: &Settled| r.summary.avg_rop * 3600.0;
    let eff = |r: &Settled| r.summary.efficiency;
    let cut = |r: &Settled| r.summary.cutting_force_ratio;
    let con = |r: &Settled| r.summary.contact_force_ratio;
    let soft = |r: &Settled| time_share(r, 0);
    // (file stem, the measure of a settled run, axis label)
    type Measure<'a> = (&'a str, &'a dyn Fn(&Settled) -> f64, &'a str);
    let measures: [Measure; 5] = [
        ("interbedded_rop", &rop, "average ROP (m/h)"),
        ("interbedded_efficiency", &eff, "drilling efficiency (-)"),
        ("interbedded_cutting_ratio", &cut, "cutting force ratio (-)"),
        ("interbedded_contact_ratio", &con, "contact force ratio (-)"),
        (
            "interbedded_soft_time",
            &soft,
            "time fraction in soft layers (-)",
        ),
    ];
    let mut trends = String::new();
    for (name, f, label) in measures {
        let mut series = Vec::new();
        for (k, h) in HOOKLOADS.iter().enumerate() {
            for reg in [false, true] {
                let (points, flagged) = pick(reg, *h, f);
                series.push(Series {
                    label: format!("{} {:.0} kN", model(reg), h * 1e-3),
                    points,
                    colour: k,
                    dashed: reg,
                    flagged,
                });
            }
            let col = |reg: bool| pick(reg, *h, f).0.iter().map(|p| p.1).collect::<Vec<_>>();
            trends.push_str(&format!(
                "- {label}, {:.0} kN: DR above BM at {}.\n",
                h * 1e-3,
                count_above(&col(true), &col(false), "layer thicknesses")
            ));
        }
        line_chart(
            &out.join(name),
            &format!("Interbedded, 80 rpm: {label} (x: bit bounce)"),
            "layer thickness H / b",
            label,
            &series,
        )
        .map_err(|e| io(out, e))?;
    }
    let count = |reg: bool, f: &dyn Fn(&Settled) -> bool| {
        cases
            .iter()
            .zip(&results)
            .filter(|(c, r)| c.regulator == reg && f(r))
            .count()
    };
    for reg in [false, true] {
        trends.push_str(&format!(
            "- {} sticks (stick fraction > 0) in {} of 20 runs, bounces (off bottom more than {} % of the time) in {}, reaches the depth-of-cut limit in {}.\n",
            model(reg),
            count(reg, &|r| r.summary.stick_fraction > 0.0),
            100.0 * super::BOUNCE_OFF_BOTTOM,
            count(reg, &|r| is_bounce(&r.summary)),
            count(reg, &|r| r.summary.doc_limited_fraction > 0.0),
        ));
    }
    let soft_less = |reg: bool| count(reg, &|r| time_share(r, 0) < 0.5);
    trends.push_str(&format!(
        "- Less time in the soft than in the hard layers (paper 001 Fig. 11): BM in {} of 20 runs, DR in {} of 20.\n",
        soft_less(false),
        soft_less(true)
    ));

    // Paper 001 Fig. 11: bit velocity through the layers, H = b, 440 kN, DR.
    let trace = |regulator: bool, hookload: f64, seconds: f64| -> Result<_, Error> {
        let sc = Case {
            regulator,
            hookload,
            ratio: 1,
        }
        .scenario(base);
        let (mut t, mut v, mut w, mut layer) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut sim = sc.build()?;
        for k in 1..=(seconds * 100.0).round() as usize {
            sim.advance_to(k as f64 * 0.01)?;
            t.push(sim.time());
            v.push(sim.outputs().bit_rop * 3600.0);
            w.push(sim.outputs().wob * 1e-3);
            layer.push(sim.outputs().layer);
        }
        Ok((t, v, w, layer))
    };
    let (t, v, _, layer) = trace(true, 440e3, 240.0)?;
    layered_time_series(
        &out.join("interbedded_bit_velocity"),
        "DR, H = b, 440 kN, 80 rpm: bit axial velocity (soft green, hard red)",
        &[("bit velocity (m/h)", &v)],
        &t,
        &layer,
    )
    .map_err(|e| io(out, e))?;
    // Paper 000 Fig. 2: ROP and WOB against time in thin layers (H = b), both models.
    for reg in [false, true] {
        let (t, v, w, layer) = trace(reg, 420e3, 120.0)?;
        layered_time_series(
            &out.join(format!(
                "interbedded_thin_layers_{}",
                model(reg).to_lowercase()
            )),
            &format!(
                "{}, H = b, 420 kN, 80 rpm: ROP and WOB in thin layers (soft green, hard red)",
                model(reg)
            ),
            &[("bit velocity (m/h)", &v), ("weight on bit (kN)", &w)],
            &t,
            &layer,
        )
        .map_err(|e| io(out, e))?;
    }

    let unconverged = results.iter().filter(|r| !r.converged).count();
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    let profile = match base.params.bit.profile {
        0 => "flat",
        1 => "cone",
        2 => "parabola",
        _ => "table",
    };
    let report = format!(
        "# Interbedded-formation study (paper 001, Figs. 11-15; paper 000, Fig. 2)\n\n\
         Papers: *Performance Analysis of a Downhole Regulator on Rate-Of-Penetration and Drilling Efficiency: An Autonomous Load Management at Bit* (paper 001) and *Non-smooth dynamics modeling of drill-string systems in heterogeneous formations* (paper 000).\n\n\
         Written by `drillsim study interbedded` on this machine; every number below comes from that run.\n\n\
         - Base scenario: {}; the study sets the model, the inclination, the formation and the hookload itself.\n\
         - Bit profile: {profile} (height b = {} m).\n\
         - {} runs ({} cores), wall time {wall:.1} s.\n\
         - Soft layers {:?} and hard layers {:?} (epsilon Pa, sigma Pa, mu), of equal thickness H = 1..10 b, from the initial bit tip down; the bit starts on the stationary state in soft rock.\n\
         - Averages over whole soft-hard layer pairs only (the first partial pair dropped, after a 5 s transient): 2 pairs, then 4, then 8 until doubling changes average ROP, efficiency and cutting force ratio by less than 1 %: {} of {} runs converged{}. The per-layer columns (`*_soft`, `*_hard`, `time_fraction_*`) come from the same whole pairs.\n\
         - `eq21_harmonic` is paper 001 eq. 21, the harmonic mean of the per-layer ROPs weighted by the depth drilled in each layer; `avg_rop` is drilled depth over time across the whole pairs (the two agree to round-off).\n\
         - `bounce` flags runs off bottom more than {} % of the time: their efficiency and MSE describe bit bounce, not better drilling; the figures mark them with a cross.\n\
         - Values in SI units; `interbedded.units.json` gives each column's unit.\n\n\
         ## Trends\n\n{trends}\n\
         ## Figures\n\n![bit velocity](interbedded_bit_velocity.png)\n\n\
         ![BM in thin layers](interbedded_thin_layers_bm.png)\n\n![DR in thin layers](interbedded_thin_layers_dr.png)\n\n\
         ![average ROP](interbedded_rop.png)\n\n![efficiency](interbedded_efficiency.png)\n\n\
         ![cutting force ratio](interbedded_cutting_ratio.png)\n\n![contact force ratio](interbedded_contact_ratio.png)\n\n\
         ![time in soft layers](interbedded_soft_time.png)\n\n\
         ## Table (`interbedded.csv`)\n\n{}",
        super::base_description(base),
        base.params.bit.height,
        cases.len(),
        rayon::current_num_threads(),
        SOFT,
        HARD,
        results.len() - unconverged,
        results.len(),
        if unconverged > 0 { " (the others are reported with their last window change)" } else { "" },
        100.0 * super::BOUNCE_OFF_BOTTOM,
        markdown_table(&header, &rows),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
