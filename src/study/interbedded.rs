//! `drillsim study interbedded`: paper 001 Figs. 11-15. Alternating soft and hard layers
//! of equal thickness `H = 1..10 b`, hookload 420 and 440 kN, 80 rpm, BM against DR:
//! average ROP, efficiency, cutting and contact force ratios over whole layer pairs, and
//! the bit-velocity time series for `H = b`, 440 kN (DR).

use super::plot::{layered_time_series, line_chart, Series};
use super::settle::{settle, Settled};
use super::{count_above, csv, io, markdown_table, run_cases};
use crate::error::Error;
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
        sc.hookload = crate::InputSignal::constant(self.hookload);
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
    let results: Vec<Settled> = run_cases(&cases, serial, "interbedded", |c| {
        settle(&c.scenario(base), 5.0, 2.0, 8.0, 40_000.0)
    })
    .into_iter()
    .collect::<Result<_, _>>()?;
    let wall = start.elapsed().as_secs_f64();
    let layer_rop = |r: &Settled, k: i32| {
        r.layers
            .iter()
            .find(|(l, _)| *l == k)
            .map_or(f64::NAN, |(_, s)| s.avg_rop)
    };
    let header = [
        "model",
        "hookload_kN",
        "H_over_b",
        "avg_rop_m_per_h",
        "rop_soft_m_per_h",
        "rop_hard_m_per_h",
        "eq21_harmonic_m_per_h",
        "efficiency",
        "cutting_force_ratio",
        "contact_force_ratio",
        "stick_fraction",
        "off_bottom_fraction",
        "layer_pairs",
        "window_change",
        "converged",
    ];
    let rows: Vec<Vec<String>> = cases
        .iter()
        .zip(&results)
        .map(|(c, r)| {
            let s = &r.summary;
            let (soft, hard) = (layer_rop(r, 0), layer_rop(r, 1));
            vec![
                model(c.regulator).to_string(),
                format!("{:.0}", c.hookload * 1e-3),
                c.ratio.to_string(),
                format!("{:.3}", s.avg_rop * 3600.0),
                format!("{:.3}", soft * 3600.0),
                format!("{:.3}", hard * 3600.0),
                format!("{:.3}", 2.0 * soft * hard / (soft + hard) * 3600.0),
                format!("{:.4}", s.efficiency),
                format!("{:.4}", s.cutting_force_ratio),
                format!("{:.4}", s.contact_force_ratio),
                format!("{:.3}", s.stick_fraction),
                format!("{:.3}", s.off_bottom_fraction),
                format!("{:.0}", r.window),
                format!("{:.2e}", r.change),
                r.converged.to_string(),
            ]
        })
        .collect();
    std::fs::write(out.join("interbedded.csv"), csv(&header, &rows)).map_err(|e| io(out, e))?;

    let pick = |reg: bool, h: f64, f: &dyn Fn(&Settled) -> f64| -> Vec<(f64, f64)> {
        cases
            .iter()
            .zip(&results)
            .filter(|(c, _)| c.regulator == reg && c.hookload == h)
            .map(|(c, r)| (c.ratio as f64, f(r)))
            .collect()
    };
    let rop = |r: &Settled| r.summary.avg_rop * 3600.0;
    let eff = |r: &Settled| r.summary.efficiency;
    let cut = |r: &Settled| r.summary.cutting_force_ratio;
    let con = |r: &Settled| r.summary.contact_force_ratio;
    let measures: [(&str, &dyn Fn(&Settled) -> f64, &str); 4] = [
        ("interbedded_rop", &rop, "average ROP (m/h)"),
        ("interbedded_efficiency", &eff, "drilling efficiency (-)"),
        ("interbedded_cutting_ratio", &cut, "cutting force ratio (-)"),
        ("interbedded_contact_ratio", &con, "contact force ratio (-)"),
    ];
    let mut trends = String::new();
    for (name, f, label) in measures {
        let mut series = Vec::new();
        for (k, h) in HOOKLOADS.iter().enumerate() {
            for reg in [false, true] {
                series.push(Series {
                    label: format!("{} {:.0} kN", model(reg), h * 1e-3),
                    points: pick(reg, *h, f),
                    colour: k,
                    dashed: reg,
                });
            }
            let col = |reg: bool| pick(reg, *h, f).iter().map(|p| p.1).collect::<Vec<_>>();
            trends.push_str(&format!(
                "- {label}, {:.0} kN: DR above BM at {}.\n",
                h * 1e-3,
                count_above(&col(true), &col(false), "layer thicknesses")
            ));
        }
        line_chart(
            &out.join(name),
            &format!("Interbedded, 80 rpm: {label}"),
            "layer thickness H / b",
            label,
            &series,
        )
        .map_err(|e| io(out, e))?;
    }
    let stick_bm = cases
        .iter()
        .zip(&results)
        .filter(|(c, r)| !c.regulator && r.summary.stick_fraction > 0.0)
        .count();
    trends.push_str(&format!(
        "- BM sticks (stick fraction > 0) in {stick_bm} of 20 runs.\n"
    ));

    // Fig. 11: bit velocity through the layers, H = b, 440 kN, DR.
    let fig = Case {
        regulator: true,
        hookload: 440e3,
        ratio: 1,
    }
    .scenario(base);
    let (mut t, mut v, mut layer) = (Vec::new(), Vec::new(), Vec::new());
    let mut sim = fig.build()?;
    for k in 1..=24_000 {
        sim.advance_to(k as f64 * 0.01)?;
        t.push(sim.time());
        v.push(sim.outputs().bit_rop * 3600.0);
        layer.push(sim.outputs().layer);
    }
    layered_time_series(
        &out.join("interbedded_bit_velocity"),
        "DR, H = b, 440 kN, 80 rpm: bit axial velocity (soft green, hard red)",
        "bit velocity (m/h)",
        &t,
        &v,
        &layer,
    )
    .map_err(|e| io(out, e))?;

    let unconverged = results.iter().filter(|r| !r.converged).count();
    let report = format!(
        "# Interbedded-formation study (paper 001, Figs. 11-15)\n\n\
         Written by `drillsim study interbedded` on this machine; every number below comes from that run.\n\n\
         - Base scenario: {}; the study sets the model, the inclination, the formation and the hookload itself.\n\
         - {} runs ({} cores), wall time {wall:.1} s.\n\
         - Soft layers {:?} and hard layers {:?} (epsilon Pa, sigma Pa, mu), of equal thickness H = 1..10 b (b = {} m), from the initial bit tip down; the bit starts on the stationary state in soft rock.\n\
         - Averages over whole soft-hard layer pairs only (the first partial pair dropped, after a 5 s transient): 2 pairs, then 4, then 8 until doubling changes average ROP, efficiency and cutting force ratio by less than 1 %: {} of {} runs converged{}.\n\
         - `eq21_harmonic` is paper 001 eq. 21 from the per-layer ROPs; `avg_rop` is drilled depth over time across the whole pairs.\n\n\
         ## Trends\n\n{trends}\n\
         ## Figures\n\n![bit velocity](interbedded_bit_velocity.png)\n\n![average ROP](interbedded_rop.png)\n\n![efficiency](interbedded_efficiency.png)\n\n\
         ![cutting force ratio](interbedded_cutting_ratio.png)\n\n![contact force ratio](interbedded_contact_ratio.png)\n\n\
         ## Table (`interbedded.csv`)\n\n{}",
        super::base_description(base),
        cases.len(),
        rayon::current_num_threads(),
        SOFT,
        HARD,
        base.params.bit.height,
        results.len() - unconverged,
        results.len(),
        if unconverged > 0 { " (the others are reported with their last window change)" } else { "" },
        markdown_table(&header, &rows),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
