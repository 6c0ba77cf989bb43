//! `drillsim study footage`: paper 001's field measure (its Figs. 3-4), simulated. Per
//! "field" (a rock, an applied weight and a rotary speed) a bit run of the BM, of the DR
//! with the base scenario's tool and of the DR with the tuned tool
//! (`docs/tuned-regulator.json`'s two settings), each from the same initial wear flats to
//! the same dull length (`docs/model.md` 14), gives its footage and its average ROP; the
//! chart places each field at (ROP change %, footage change %) of a DR against the BM.
//!
//! The wear is accelerated (a bit life of minutes, not days): the flats change slowly
//! against the dynamics either way, so footage scales as `1 / k_w`; the report shows how
//! much the changes move when the wear is three times slower.

use super::quadrant::{quadrant_chart, Group};
use super::{io, is_bounce, markdown_table, run_cases_longest_first, write_csv_with_units};
use crate::driver::{run_with, RunReport, StoppedBy};
use crate::error::Error;
use crate::measures::column;
use crate::scenario::Scenario;
use crate::InputSignal;
use std::path::Path;

/// The study's wear coefficient, m^3/J: about 300 times a field bit's (a PDC bit's flats
/// growing by 2 mm over 100 h of drilling is `k_w ~ 1e-16`), so that a bit run takes
/// minutes of simulated time: 50-200 stick-slip cycles of the BM.
pub const WEAR_COEFFICIENT: f64 = 3e-14;
/// The dull length that ends every bit run, m: twice the default flats (0.6 mm).
pub const DULL_WEARFLAT: f64 = 1.2e-3;
/// Every run's cap on simulated time, s (a run that does not wear its flats to the dull
/// length by then is reported with its footage so far, a lower bound).
pub const CAP: f64 = 2000.0;
/// Hookloads of the fields, N: applied weights of about 173 and 153 kN, above the default
/// tool's preload (150 kN; below it the DR is the BM, its tool shut on its stop).
pub const HOOKLOADS: [f64; 2] = [380e3, 400e3];
/// Rotary speeds of the fields, rpm.
pub const RPMS: [f64; 2] = [60.0, 120.0];

/// The fields' rocks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rock {
    /// The defaults' soft rock (epsilon = sigma = 150 MPa, mu 0.75), abrasiveness 1.
    Soft,
    /// The papers' hard rock (200 MPa, mu 1.0), taken 1.5 times as abrasive.
    Hard,
    /// Soft and hard layers of 2 b each, repeating (paper 001's interbedded study).
    Interbedded,
}

impl Rock {
    fn name(self) -> &'static str {
        match self {
            Rock::Soft => "soft",
            Rock::Hard => "hard",
            Rock::Interbedded => "interbedded",
        }
    }
    const HARD_ABRASIVENESS: f64 = 1.5;

    fn apply(self, sc: &mut Scenario) {
        let (e, s, m) = super::interbedded::HARD;
        match self {
            Rock::Soft => {}
            Rock::Hard => {
                sc.params.rock.epsilon = e;
                sc.params.rock.sigma = s;
                sc.params.rock.mu = m;
                sc.params.rock.abrasiveness = Rock::HARD_ABRASIVENESS;
            }
            Rock::Interbedded => {
                let h = 2.0 * sc.params.bit.height;
                let (se, ss, sm) = super::interbedded::SOFT;
                sc.params.formation = format!(
                    r#"{{"top": 0.0, "repeat": true, "layers": [{{"thickness": {h}, "epsilon": {se}, "sigma": {ss}, "mu": {sm}, "abrasiveness": 1}}, {{"thickness": {h}, "epsilon": {e}, "sigma": {s}, "mu": {m}, "abrasiveness": {}}}]}}"#,
                    Rock::HARD_ABRASIVENESS
                );
            }
        }
    }
}

/// The tools compared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tool {
    /// The benchmark model: no regulator.
    Bm,
    /// The DR with the base scenario's tool.
    Dr,
    /// The DR with `docs/tuned-regulator.json`'s preload and damper.
    DrTuned,
}

impl Tool {
    fn name(self) -> &'static str {
        match self {
            Tool::Bm => "BM",
            Tool::Dr => "DR",
            Tool::DrTuned => "DR tuned",
        }
    }
}

/// One field: a rock, a hookload and a rotary speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// The rock.
    pub rock: Rock,
    /// Hookload, N.
    pub hookload: f64,
    /// Top-drive speed, rpm.
    pub rpm: f64,
}

/// One bit run of the study.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// Its field.
    pub field: Field,
    /// The tool.
    pub tool: Tool,
    /// The wear coefficient, m^3/J.
    pub wear_coefficient: f64,
}

impl Case {
    /// The case's scenario, on top of `base`.
    pub fn scenario(&self, base: &Scenario) -> Scenario {
        let mut sc = base.clone();
        let p = &mut sc.params;
        p.regulator.enabled = self.tool != Tool::Bm;
        if self.tool == Tool::DrTuned {
            p.regulator.f_pre = 100e3;
            p.regulator.d = 5e5;
        }
        p.bit.wear_coefficient = self.wear_coefficient;
        self.field.rock.apply(&mut sc);
        sc.set_hookload(InputSignal::constant(self.field.hookload));
        sc.topdrive_speed = InputSignal::constant(self.field.rpm * std::f64::consts::PI / 30.0);
        // The wear scales time: the cap with it.
        sc.duration = CAP * WEAR_COEFFICIENT / self.wear_coefficient;
        sc.output_interval = 0.1;
        sc.window = None;
        sc.stop = crate::scenario::StopRules {
            wearflat: Some(DULL_WEARFLAT),
            ..Default::default()
        };
        sc
    }

    /// Runs the case's bit run.
    pub fn run(&self, base: &Scenario) -> Result<RunReport, Error> {
        let sc = self.scenario(base);
        sc.validate()?;
        run_with(&sc, |_, _| Ok(()))
    }
}

/// The fields of the study: every rock, hookload and speed.
pub fn fields() -> Vec<Field> {
    let mut out = Vec::new();
    for rock in [Rock::Soft, Rock::Hard, Rock::Interbedded] {
        for hookload in HOOKLOADS {
            for rpm in RPMS {
                out.push(Field {
                    rock,
                    hookload,
                    rpm,
                });
            }
        }
    }
    out
}

/// A field's label on the chart: the rock's initial and the field's number in it.
fn label(fields: &[Field], i: usize) -> String {
    let f = fields[i];
    let k = fields[..i].iter().filter(|g| g.rock == f.rock).count() + 1;
    format!("{}{k}", f.rock.name()[..1].to_uppercase())
}

/// The relative change of `a` over `b`, %.
fn change(a: f64, b: f64) -> f64 {
    100.0 * (a / b - 1.0)
}

/// The bit runs of `fields` with every tool at `wear_coefficient`, in the cases' order
/// (field by field: BM, DR, DR tuned).
pub fn run_fields(
    base: &Scenario,
    fields: &[Field],
    wear_coefficient: f64,
    serial: bool,
) -> Result<Vec<(Case, RunReport)>, Error> {
    let cases: Vec<Case> = fields
        .iter()
        .flat_map(|&field| {
            [Tool::Bm, Tool::Dr, Tool::DrTuned].map(|tool| Case {
                field,
                tool,
                wear_coefficient,
            })
        })
        .collect();
    // A DR of the base tool bounces and rarely reaches the dull length: the longest.
    let cost = |c: &Case| if c.tool == Tool::Dr { 10.0 } else { 1.0 };
    let reports = run_cases_longest_first(&cases, serial, "footage", cost, |c| c.run(base))
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    Ok(cases.into_iter().zip(reports).collect())
}

fn bit_run(r: &RunReport) -> &crate::driver::BitRun {
    r.bit_run.as_ref().expect("every case has a stop rule")
}

/// Runs the study on `base` into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let fields = fields();
    let runs = run_fields(base, &fields, WEAR_COEFFICIENT, serial)?;
    // The convergence check: two fields again with the wear three times slower.
    let slow_fields = [fields[1], fields[6]];
    let slow = run_fields(base, &slow_fields, WEAR_COEFFICIENT / 3.0, serial)?;
    let wall = start.elapsed().as_secs_f64();

    let columns = [
        ("field", ""),
        ("rock", ""),
        ("hookload", "N"),
        ("applied_weight", "N"),
        ("rpm", "rpm"),
        ("model", ""),
        ("footage", "m"),
        ("time", "s"),
        ("avg_rop", "m/s"),
        ("wearflat_final", "m"),
        ("stopped_by", ""),
        ("bit_energy_per_metre", "J/m"),
        column("stick_fraction"),
        column("off_bottom_fraction"),
        ("impact_rate", "1/s"),
        column("severity"),
        ("bounce", ""),
    ];
    let applied = |c: &Case| {
        let sim = c.scenario(base).build().expect("validated");
        sim.model().weight_upper + sim.model().weight_lower - c.field.hookload
    };
    let stopped = |b: &crate::driver::BitRun| match b.stopped_by {
        StoppedBy::Wearflat => "wearflat",
        _ => "cap",
    };
    let rows: Vec<Vec<String>> = runs
        .iter()
        .enumerate()
        .map(|(i, (c, r))| {
            let (b, s) = (bit_run(r), &r.summary);
            vec![
                label(&fields, i / 3),
                c.field.rock.name().to_string(),
                format!("{:.0}", c.field.hookload),
                format!("{:.0}", applied(c)),
                format!("{:.0}", c.field.rpm),
                c.tool.name().to_string(),
                format!("{:.4}", b.footage),
                format!("{:.1}", b.time),
                format!("{:.5e}", b.avg_rop),
                format!("{:.4e}", b.wearflat_final),
                stopped(b).to_string(),
                format!("{:.4e}", b.bit_energy_per_metre.unwrap_or(f64::NAN)),
                format!("{:.3}", s.stick_fraction),
                format!("{:.3}", s.off_bottom_fraction),
                format!("{:.2}", s.impact_rate),
                format!("{:.3}", s.severity),
                is_bounce(s).to_string(),
            ]
        })
        .collect();
    write_csv_with_units(&out.join("footage.csv"), &columns, &rows)?;
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();

    // Per field: each DR against the BM.
    let changes = |set: &[(Case, RunReport)], k: usize, tool: usize| {
        let (bm, dr) = (bit_run(&set[3 * k].1), bit_run(&set[3 * k + tool].1));
        (
            change(dr.avg_rop, bm.avg_rop),
            change(dr.footage, bm.footage),
            dr.stopped_by != StoppedBy::Wearflat || bm.stopped_by != StoppedBy::Wearflat,
        )
    };
    let mut groups = [Tool::Dr, Tool::DrTuned].map(|t| Group {
        label: format!("{} against the BM", t.name()),
        points: Vec::new(),
    });
    let mut field_rows = Vec::new();
    let mut key = Vec::new();
    for (k, f) in fields.iter().enumerate() {
        let name = label(&fields, k);
        let (dr, tuned) = (changes(&runs, k, 1), changes(&runs, k, 2));
        groups[0].points.push((dr.0, dr.1, name.clone(), dr.2));
        groups[1]
            .points
            .push((tuned.0, tuned.1, name.clone(), tuned.2));
        let w0 = applied(&runs[3 * k].0);
        key.push(format!(
            "{name}: {}, W_0 {:.0} kN, {:.0} rpm",
            f.rock.name(),
            w0 * 1e-3,
            f.rpm
        ));
        let pct = |x: (f64, f64, bool), which: usize| {
            let v = if which == 0 { x.0 } else { x.1 };
            format!(
                "{v:+.1}{}",
                if x.2 && which == 1 { " (capped)" } else { "" }
            )
        };
        field_rows.push(vec![
            name,
            f.rock.name().to_string(),
            format!("{:.0}", w0 * 1e-3),
            format!("{:.0}", f.rpm),
            pct(dr, 0),
            pct(dr, 1),
            pct(tuned, 0),
            pct(tuned, 1),
        ]);
    }
    quadrant_chart(
        &out.join("footage"),
        "Bit runs to a dull wear flat: each DR against the BM, per field",
        ("ROP change (%)", "footage change (%)"),
        &groups,
        &key,
    )
    .map_err(|e| io(out, e))?;
    // The tuned tool alone: on the first chart the base tool's capped footage sets the scale.
    quadrant_chart(
        &out.join("footage_tuned"),
        "Bit runs to a dull wear flat: the tuned DR against the BM, per field",
        ("ROP change (%)", "footage change (%)"),
        &groups[1..],
        &key,
    )
    .map_err(|e| io(out, e))?;
    let field_table = markdown_table(
        &[
            "field",
            "rock",
            "W_0 (kN)",
            "rpm",
            "DR: ROP (%)",
            "DR: footage (%)",
            "DR tuned: ROP (%)",
            "DR tuned: footage (%)",
        ],
        &field_rows,
    );
    let quadrant = |g: &Group| {
        let first = g.points.iter().filter(|p| p.0 > 0.0 && p.1 > 0.0).count();
        format!(
            "{} of {} fields in the first quadrant (ROP and footage both up)",
            first,
            g.points.len()
        )
    };
    let mut slow_rows = Vec::new();
    for (j, f) in slow_fields.iter().enumerate() {
        let k = fields
            .iter()
            .position(|g| g == f)
            .expect("a field of the study");
        for (tool, name) in [(1, "DR"), (2, "DR tuned")] {
            let (fast, slowc) = (changes(&runs, k, tool), changes(&slow, j, tool));
            slow_rows.push(vec![
                label(&fields, k),
                name.to_string(),
                format!("{:+.1} / {:+.1}", fast.0, slowc.0),
                format!("{:+.1} / {:+.1}", fast.1, slowc.1),
            ]);
        }
        // Footage times k_w: constant when the wear is slow against the dynamics.
        let (bf, bs) = (bit_run(&runs[3 * k].1), bit_run(&slow[3 * j].1));
        slow_rows.push(vec![
            label(&fields, k),
            "BM".to_string(),
            String::from("-"),
            format!(
                "footage x k_w changes {:+.1} %",
                change(bs.footage / 3.0, bf.footage)
            ),
        ]);
    }
    let slow_table = markdown_table(
        &[
            "field",
            "model",
            "ROP change (%), k_w / (k_w / 3)",
            "footage change (%), k_w / (k_w / 3)",
        ],
        &slow_rows,
    );
    let report = format!(
        "# Footage study: bit runs to a dull wear flat (paper 001, Figs. 3-4)\n\n\
         Paper 001: *Performance Analysis of a Downhole Regulator on Rate-Of-Penetration and Drilling Efficiency: An Autonomous Load Management at Bit*.\n\n\
         Written by `drillsim study footage` on this machine; every number below comes from that run.\n\n\
         - Base scenario: {}; the study sets the model, the tool, the rock, the hookload, the speed, the wear and the stopping rule itself.\n\
         - {} fields: soft rock (the defaults, abrasiveness 1), hard rock (200 MPa, mu 1.0, abrasiveness {}) and interbedded soft and hard layers of 2 b each; hookloads {:?} kN; {:?} rpm. Per field three bit runs: the BM, the DR with the base tool, the DR tuned (`regulator.F_pre` 100 kN, `regulator.D` 5e5 N s/m).\n\
         - Every run starts on the stationary state with wear flats of `bit.wearflat` and ends when they reach {} mm (`stop.wearflat`), or at its cap of {} s (then its footage is a lower bound: `capped`, hollow on the chart). `bit.wear_coefficient` = {:e} m^3/J, about 300 times a field bit's, so that a bit life takes minutes.\n\
         - ROP change and footage change of a DR are its bit run's average ROP and footage over the BM's in the same field, as paper 001 compares sections with and without the tool in one field.\n\
         - {} runs ({} cores), wall time {wall:.1} s.\n\n\
         ## Where the fields fall\n\n\
         - DR, base tool: {}.\n\
         - DR tuned: {}.\n\n\
         ![footage against ROP](footage.png)\n\n\
         ![the tuned tool alone](footage_tuned.png)\n\n\
         {field_table}\n\
         ## With the wear three times slower\n\n\
         Two fields again at `bit.wear_coefficient` / 3 (each run three times longer, cap included). The changes are the study's own error from accelerating the wear:\n\n\
         {slow_table}\n\
         ## Runs (`footage.csv`)\n\n{}",
        super::base_description(base),
        fields.len(),
        Rock::HARD_ABRASIVENESS,
        HOOKLOADS.map(|h| h * 1e-3),
        RPMS,
        DULL_WEARFLAT * 1e3,
        CAP,
        WEAR_COEFFICIENT,
        runs.len() + slow.len(),
        rayon::current_num_threads(),
        quadrant(&groups[0]),
        quadrant(&groups[1]),
        markdown_table(&header, &rows),
    );
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
