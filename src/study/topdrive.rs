//! `drillsim study topdrive`: does the top drive's speed controller decide whether the
//! string stick-slips (`docs/model.md` 15)? The stick-slip severity over the rotary speed,
//! BM and DR, at the lumped string and at a distributed one, under the ideal speed source,
//! a stiff PI drive (the defaults) and the soft, impedance-matched one.

use super::distributed::ELEMENTS;
use super::plot::{line_chart, Series};
use super::{io, is_bounce, markdown_table, run_cases_longest_first, write_csv_with_units};
use crate::driver::{run_with, RunReport};
use crate::error::Error;
use crate::measures::column;
use crate::scenario::Scenario;
use crate::InputSignal;
use std::path::Path;

/// Rotary speeds, rpm: the papers' range, from deep stick-slip to its edge.
pub const RPMS: [f64; 6] = [40.0, 60.0, 80.0, 100.0, 120.0, 140.0];
/// Run length and the window the measures average over, s: the stick-slip cycle (about
/// 3 s) settled after 100 s, then 66 cycles.
pub const DURATION: f64 = 300.0;
/// Where the window starts, s.
pub const SETTLED: f64 = 100.0;

/// The drives compared.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// `topdrive.mode = speed`: the papers' ideal source.
    Ideal,
    /// `controller` with the default (stiff) gains.
    Stiff,
    /// `controller` with `topdrive.tuning = soft`.
    Soft,
}

impl Drive {
    fn name(self) -> &'static str {
        match self {
            Drive::Ideal => "ideal source",
            Drive::Stiff => "stiff PI",
            Drive::Soft => "soft PI",
        }
    }
}

/// One run.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    /// DR (true) or BM.
    pub regulator: bool,
    /// Pipe elements.
    pub elements: i32,
    /// The drive.
    pub drive: Drive,
    /// Top-drive speed, rpm.
    pub rpm: f64,
}

impl Case {
    /// The case's scenario on top of `base`.
    pub fn scenario(&self, base: &Scenario) -> Scenario {
        let mut sc = base.clone();
        let p = &mut sc.params;
        p.regulator.enabled = self.regulator;
        p.string.elements = self.elements;
        (p.topdrive.mode, p.topdrive.tuning) = match self.drive {
            Drive::Ideal => (0, 0),
            Drive::Stiff => (1, 0),
            Drive::Soft => (1, 1),
        };
        sc.topdrive_speed = InputSignal::constant(self.rpm * std::f64::consts::PI / 30.0);
        sc.duration = DURATION;
        sc.output_interval = 0.1;
        sc.window = Some((SETTLED, DURATION));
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

/// Every case: per string, per model, per drive, the speeds.
pub fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for elements in [1, ELEMENTS] {
        for regulator in [false, true] {
            for drive in [Drive::Ideal, Drive::Stiff, Drive::Soft] {
                for rpm in RPMS {
                    out.push(Case {
                        regulator,
                        elements,
                        drive,
                        rpm,
                    });
                }
            }
        }
    }
    out
}

/// Runs the study on `base` into `out`.
pub fn run(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let start = std::time::Instant::now();
    let cases = cases();
    let cost = |c: &Case| c.elements as f64;
    let reports: Vec<RunReport> = run_cases_longest_first(&cases, serial, "topdrive", cost, |c| {
        let sc = c.scenario(base);
        sc.validate()?;
        run_with(&sc, |_, _| Ok(()))
    })
    .into_iter()
    .collect::<Result<_, _>>()?;
    let wall = start.elapsed().as_secs_f64();

    let columns = [
        ("elements", "1"),
        ("model", ""),
        ("drive", ""),
        ("rpm", "rpm"),
        column("severity"),
        column("stick_fraction"),
        ("avg_rop", "m/s"),
        column("off_bottom_fraction"),
        ("bounce", ""),
    ];
    let rows: Vec<Vec<String>> = cases
        .iter()
        .zip(&reports)
        .map(|(c, r)| {
            let s = &r.summary;
            vec![
                c.elements.to_string(),
                model(c.regulator).to_string(),
                c.drive.name().to_string(),
                format!("{:.0}", c.rpm),
                format!("{:.3}", s.severity),
                format!("{:.3}", s.stick_fraction),
                format!("{:.5e}", s.avg_rop),
                format!("{:.3}", s.off_bottom_fraction),
                is_bounce(s).to_string(),
            ]
        })
        .collect();
    write_csv_with_units(&out.join("topdrive.csv"), &columns, &rows)?;
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();

    // One chart per string: severity over rpm, a colour per drive, BM solid, DR dashed.
    let mut charts = String::new();
    for elements in [1, ELEMENTS] {
        let mut series = Vec::new();
        for regulator in [false, true] {
            for (colour, drive) in [Drive::Ideal, Drive::Stiff, Drive::Soft]
                .into_iter()
                .enumerate()
            {
                let (points, flagged) = cases
                    .iter()
                    .zip(&reports)
                    .filter(|(c, _)| {
                        c.elements == elements && c.regulator == regulator && c.drive == drive
                    })
                    .map(|(c, r)| ((c.rpm, r.summary.severity), is_bounce(&r.summary)))
                    .unzip();
                series.push(Series {
                    label: format!("{}, {}", model(regulator), drive.name()),
                    points,
                    colour,
                    dashed: regulator,
                    flagged,
                });
            }
        }
        let stem = format!("severity-n{elements}");
        line_chart(
            &out.join(&stem),
            &format!("Stick-slip severity under three top drives, string.elements = {elements}"),
            "top-drive speed (rpm)",
            "severity (-)",
            &series,
        )
        .map_err(|e| io(out, std::io::Error::other(e)))?;
        charts.push_str(&format!("![severity, N = {elements}]({stem}.png)\n\n"));
    }

    // Per drive, against the stiff PI at the same point: where it sticks less, and its
    // mean severity over all points.
    let at = |drive: Drive| -> Vec<&RunReport> {
        cases
            .iter()
            .zip(&reports)
            .filter(|(c, _)| c.drive == drive)
            .map(|(_, r)| r)
            .collect()
    };
    let stiff = at(Drive::Stiff);
    let mut findings = String::new();
    for drive in [Drive::Ideal, Drive::Stiff, Drive::Soft] {
        let runs = at(drive);
        let mean = runs.iter().map(|r| r.summary.severity).sum::<f64>() / runs.len() as f64;
        let sticking = runs
            .iter()
            .filter(|r| r.summary.stick_fraction > 0.0)
            .count();
        let less = runs
            .iter()
            .zip(&stiff)
            .filter(|(r, s)| r.summary.stick_fraction < s.summary.stick_fraction)
            .count();
        let against = if drive == Drive::Stiff {
            String::new()
        } else {
            format!("; sticks less than under the stiff PI in {less}")
        };
        findings.push_str(&format!(
            "- {}: mean severity {mean:.2}; the bit sticks in {sticking} of {} points{against}.\n",
            drive.name(),
            runs.len()
        ));
    }
    let mut report = format!(
        "# The top drive against stick-slip\n\n\
         Written by `drillsim study topdrive` on this machine; every number below comes from \
         that run.\n\n\
         - Base scenario: the defaults (hookload 420 kN, `topdrive.inertia` 1000 kg m2, \
         `topdrive.torque_max` 50 kN m), the study sets the model, the string, the drive and \
         the speed.\n\
         - Drives: the ideal speed source (`topdrive.mode = speed`, the papers' model), the \
         stiff PI (`controller`, `kp` 1e4 N m s/rad, `ki` 2e4 N m/rad) and the soft PI \
         (`topdrive.tuning = soft`: `kp` the pipe's torsional impedance, `ki` cancelling the \
         motor's inertia at the string's torsional frequency; docs/model.md 15).\n\
         - {} runs of {DURATION:.0} s, measures over [{SETTLED:.0}, {DURATION:.0}] s; \
         strings of 1 and {ELEMENTS} elements. Wall time {wall:.1} s.\n\n\
         ## What the runs show\n\n{findings}\n\
         Crosses mark runs that bounce (off bottom more than 1 % of the time).\n\n{charts}",
        cases.len()
    );
    report.push_str(&markdown_table(&header, &rows));
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(format!(
        "{} runs in {wall:.1} s; wrote {}",
        cases.len(),
        out.display()
    ))
}
