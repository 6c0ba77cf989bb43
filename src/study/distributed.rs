//! Does the regulator's effect survive the pipe's higher modes? The deviated and
//! interbedded studies (`docs/model.md` 10) and a small regime map, each at the lumped
//! string (`string.elements` = 1) and at a converged distributed one (20 elements), side by
//! side, and the stick-slip period and amplitude against the lumped estimate
//! (`drillsim study distributed`). Coarser than the full studies (fewer hookloads, shorter
//! windows) so that both strings run in a few minutes.

use super::cycle::{cycle, Cycle};
use super::interbedded::formation;
use super::settle::{settle, Settled};
use super::{csv, io, markdown_table, run_cases, run_cases_longest_first};
use crate::error::Error;
use crate::model::pipe::ChainModel;
use crate::scenario::Scenario;
use crate::InputSignal;
use std::fmt::Write;
use std::path::Path;

/// The converged string: its first three torsional and axial frequencies within 0.8 % of
/// the continuous pipe's, its stick-slip root within 0.5 % of 50 elements'.
pub const ELEMENTS: i32 = 20;

/// What a case varies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Family {
    /// Deviated well at this inclination, degrees (paper 001 Figs. 9-10).
    Deviated(f64),
    /// Interbedded soft/hard layers of thickness `H / b` (paper 001 Figs. 11-15).
    Interbedded(u32),
    /// Vertical, homogeneous soft rock at this top-drive speed, rpm (the regime map).
    Regime(f64),
}

/// One run.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// What it varies.
    pub family: Family,
    /// DR (true) or BM.
    pub regulator: bool,
    /// Hookload, N.
    pub hookload: f64,
    /// Pipe elements.
    pub elements: i32,
}

impl Case {
    /// The case's scenario on top of `base`.
    pub fn scenario(&self, base: &Scenario) -> Scenario {
        let mut sc = base.clone();
        let p = &mut sc.params;
        p.regulator.enabled = self.regulator;
        p.string.elements = self.elements;
        match self.family {
            Family::Deviated(deg) => p.well.inclination = deg.to_radians(),
            Family::Interbedded(ratio) => {
                let (e, s, m) = super::interbedded::SOFT;
                (p.rock.epsilon, p.rock.sigma, p.rock.mu) = (e, s, m);
                p.formation = formation(ratio as f64 * p.bit.height);
            }
            Family::Regime(rpm) => {
                sc.topdrive_speed = InputSignal::constant(rpm * std::f64::consts::PI / 30.0)
            }
        }
        sc.set_hookload(InputSignal::constant(self.hookload));
        sc
    }
}

fn model(regulator: bool) -> &'static str {
    if regulator {
        "DR"
    } else {
        "BM"
    }
}

fn label(f: Family) -> String {
    match f {
        Family::Deviated(d) => format!("deviated {d:.0} deg"),
        Family::Interbedded(r) => format!("interbedded H/b = {r}"),
        Family::Regime(rpm) => format!("regime {rpm:.0} rpm"),
    }
}

fn regime(s: &crate::measures::Summary) -> &'static str {
    if super::is_bounce(s) {
        "bounce"
    } else if s.stick_fraction > 0.0 {
        "stick-slip"
    } else if s.severity > 0.1 {
        "oscillating"
    } else {
        "smooth"
    }
}

/// Runs the study on `base` into `out`: `report.md` and `distributed.csv`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let mut families = Vec::new();
    for deg in [45.0, 0.0] {
        for h in [380e3, 410e3, 440e3] {
            families.push((Family::Deviated(deg), h));
        }
    }
    for ratio in [1, 2, 3] {
        families.push((Family::Interbedded(ratio), 440e3));
    }
    for rpm in [50.0, 80.0, 120.0] {
        for h in [400e3, 440e3] {
            families.push((Family::Regime(rpm), h));
        }
    }
    let mut cases = Vec::new();
    for elements in [1, ELEMENTS] {
        for regulator in [false, true] {
            for &(family, hookload) in &families {
                cases.push(Case {
                    family,
                    regulator,
                    hookload,
                    elements,
                });
            }
        }
    }
    // Interbedded runs first, thick layers first: whole layer pairs take a time in
    // proportion to the layers' thickness, the longest runs of the study.
    let layer_time = |c: &Case| match c.family {
        Family::Interbedded(ratio) => f64::from(ratio),
        _ => 0.0,
    };
    let results: Vec<Settled> =
        run_cases_longest_first(&cases, serial, "distributed", layer_time, |c| {
            match c.family {
                // Whole soft/hard layer pairs: 2, doubled once to 4, within 1500 s.
                Family::Interbedded(_) => settle(&c.scenario(base), 5.0, 2.0, 4.0, 1500.0),
                _ => settle(&c.scenario(base), 20.0, 30.0, 60.0, f64::INFINITY),
            }
        })
        .into_iter()
        .collect::<Result<_, _>>()?;
    // Stick-slip cycles: BM, vertical, 420 kN at 50 and 80 rpm.
    let cycle_cases: Vec<(f64, i32)> = [50.0, 80.0]
        .into_iter()
        .flat_map(|rpm| [(rpm, 1), (rpm, ELEMENTS)])
        .collect();
    let cycles: Vec<Cycle> = run_cases(&cycle_cases, serial, "stick-slip cycles", |&(rpm, n)| {
        let c = Case {
            family: Family::Regime(rpm),
            regulator: false,
            hookload: 420e3,
            elements: n,
        };
        cycle(&c.scenario(base), 20.0, 60.0)
    })
    .into_iter()
    .collect::<Result<_, _>>()?;
    let wall = start.elapsed().as_secs_f64();

    let header = [
        "family",
        "model",
        "hookload",
        "elements",
        "avg_rop",
        "efficiency",
        "cutting_force_ratio",
        "stick_fraction",
        "off_bottom_fraction",
        "severity",
        "regime",
        "converged",
    ];
    let rows: Vec<Vec<String>> = cases
        .iter()
        .zip(&results)
        .map(|(c, r)| {
            let s = &r.summary;
            vec![
                label(c.family),
                model(c.regulator).into(),
                format!("{:.0}", c.hookload),
                c.elements.to_string(),
                format!("{:.5e}", s.avg_rop),
                format!("{:.4}", s.efficiency),
                format!("{:.4}", s.cutting_force_ratio),
                format!("{:.3}", s.stick_fraction),
                format!("{:.3}", s.off_bottom_fraction),
                format!("{:.3}", s.severity),
                regime(s).into(),
                r.converged.to_string(),
            ]
        })
        .collect();
    let path = out.join("distributed.csv");
    std::fs::write(&path, csv(&header, &rows)).map_err(|e| io(&path, e))?;

    // Side by side: per family and hookload, BM and DR at both strings, the DR/BM ratios.
    let find = |family: Family, h: f64, reg: bool, n: i32| {
        let i = cases
            .iter()
            .position(|c| {
                c.family == family && c.hookload == h && c.regulator == reg && c.elements == n
            })
            .expect("every combination ran");
        &results[i].summary
    };
    let pct = |a: f64, b: f64| format!("{:+.1} %", 100.0 * (a / b - 1.0));
    let mut side = Vec::new();
    let (mut survives, mut total) = (0, 0);
    for &(family, h) in &families {
        let mut row = vec![label(family), format!("{:.0}", h / 1e3)];
        let mut gains = Vec::new();
        for n in [1, ELEMENTS] {
            let (bm, dr) = (find(family, h, false, n), find(family, h, true, n));
            row.push(format!(
                "{:.1} / {:.1}",
                bm.avg_rop * 3600.0,
                dr.avg_rop * 3600.0
            ));
            row.push(pct(dr.avg_rop, bm.avg_rop));
            row.push(pct(dr.efficiency, bm.efficiency));
            row.push(format!("{} / {}", regime(bm), regime(dr)));
            let effect = dr.avg_rop / bm.avg_rop - 1.0;
            gains.push(if effect > 0.01 {
                1
            } else if effect < -0.01 {
                -1
            } else {
                0
            });
        }
        if gains[0] != 0 || gains[1] != 0 {
            total += 1;
            if gains[0] == gains[1] {
                survives += 1;
            }
        }
        side.push(row);
    }
    let n = ELEMENTS;
    let side_header = [
        "case".to_string(),
        "hookload kN".into(),
        "N = 1: ROP BM / DR, m/h".into(),
        "N = 1: DR/BM ROP".into(),
        "N = 1: DR/BM efficiency".into(),
        "N = 1: regime BM / DR".into(),
        format!("N = {n}: ROP BM / DR, m/h"),
        format!("N = {n}: DR/BM ROP"),
        format!("N = {n}: DR/BM efficiency"),
        format!("N = {n}: regime BM / DR"),
    ];
    let side_header: Vec<&str> = side_header.iter().map(String::as_str).collect();

    let p = &base.params;
    let lumped_w = (p.string.c_p / (p.string.i_a + p.string.i_b)).sqrt();
    let mut chain_params = p.clone();
    chain_params.string.elements = ELEMENTS;
    let chain = ChainModel::new(&chain_params)?.expect("ELEMENTS >= 2");
    let chain_w = {
        let (k, m) = chain.torsional_matrices(chain.collar_inertia + p.string.i_b);
        let scale = m.map(|x| 1.0 / x.sqrt());
        let a = nalgebra::DMatrix::from_fn(k.nrows(), k.ncols(), |i, j| {
            scale[i] * k[(i, j)] * scale[j]
        });
        nalgebra::SymmetricEigen::new(a)
            .eigenvalues
            .iter()
            .fold(f64::INFINITY, |a, &b| a.min(b))
            .sqrt()
    };
    let two_pi = 2.0 * std::f64::consts::PI;
    let mut cycle_rows = Vec::new();
    for (&(rpm, n), c) in cycle_cases.iter().zip(&cycles) {
        let natural = two_pi / if n == 1 { lumped_w } else { chain_w };
        cycle_rows.push(vec![
            format!("{rpm:.0}"),
            n.to_string(),
            format!("{:.3}", c.period),
            format!("{:.3}", c.stick_period),
            format!("{natural:.3}"),
            format!("{:.2}", c.period / natural),
            format!("{:.3}", c.severity),
        ]);
    }

    let mut r = String::new();
    let _ = writeln!(
        r,
        "# The distributed string: does the regulator's effect survive?\n"
    );
    let _ = writeln!(
        r,
        "Written by `drillsim study distributed` on this machine; every number below comes from that run.\n"
    );
    let _ = writeln!(
        r,
        "- The deviated (paper 001 Figs. 9-10) and interbedded (Figs. 11-15) studies and a small regime map, \
         BM and DR, at the lumped string (`string.elements` = 1) and at {ELEMENTS} pipe elements (converged: \
         first three natural frequencies within 0.8 % of the continuous pipe's, stick-slip root within 0.5 % \
         of 50 elements'; `docs/model.md` 12-13). Coarser than the full studies: 3 hookloads, 3 layer \
         thicknesses, 3 speeds x 2 hookloads."
    );
    let _ = writeln!(
        r,
        "- {} runs (plus {} stick-slip cycles), wall time {wall:.1} s. Each run drops a 20 s transient and averages over \
         30 s, doubled once to 60 s unless the average ROP, efficiency and cutting force ratio change by less than \
         1 % (interbedded: 5 s, then 2 whole soft/hard layer pairs, doubled once to 4, within 1500 s); \
         `distributed.csv` says which converged.",
        cases.len(),
        cycle_cases.len()
    );
    let converged = results.iter().filter(|r| r.converged).count();
    let _ = writeln!(
        r,
        "- {converged} of {} runs converged to 1 % (stick-slip and bounce are chaotic at these short windows: \
         read differences of a few percent as noise).",
        results.len()
    );
    let _ = writeln!(
        r,
        "- The regulator's effect on ROP (DR more than 1 % above or below BM, or within 1 %) is the same \
         at both strings in {survives} of the {total} cases where either string shows one.\n"
    );
    let _ = writeln!(r, "## Side by side\n");
    r.push_str(&markdown_table(&side_header, &side));
    let _ = writeln!(
        r,
        "\n## Stick-slip period and amplitude (BM, vertical, 420 kN)\n"
    );
    let _ = writeln!(
        r,
        "The lumped estimate of the period is the torsional pendulum's `2 pi / sqrt(C_p / (I_a + I_b))` \
         = {:.3} s; the distributed one the chain's first torsional mode (top drive clamped, collars and \
         bit free), {:.3} s. A full stick-slip cycle runs longer than either (the stick phase adds to \
         the slip); the time between sticks is shorter than the bit speed's period where the bit \
         sticks more than once per cycle.\n",
        two_pi / lumped_w,
        two_pi / chain_w
    );
    r.push_str(&markdown_table(
        &[
            "top drive, rpm",
            "elements",
            "bit speed period, s",
            "time between sticks, s",
            "natural period, s",
            "ratio",
            "severity",
        ],
        &cycle_rows,
    ));
    let path = out.join("report.md");
    std::fs::write(&path, &r).map_err(|e| io(&path, e))?;
    Ok(r)
}
