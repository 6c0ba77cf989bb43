//! The start-up of a string at rest off bottom in the surveyed well (`docs/model.md` 17):
//! the top drive steps to 60 rpm; every pipe node sticks at first (static friction), the
//! torque wave breaks them free one by one, and the bottom turns only once the string's
//! static friction is overcome. The delay, the surface torque's peak and its steady value,
//! at several `N`.

use super::super::plot::{line_chart, Series};
use super::super::{io, markdown_table, run_cases, write_csv_with_units};
use crate::error::Error;
use crate::scenario::Scenario;
use crate::sim::Simulation;
use crate::InputSignal;
use std::path::Path;

/// Element counts of the start-up.
pub const ELEMENTS: [i32; 4] = [10, 20, 40, 80];
/// The top drive's speed after the step, rpm, reached over 0.1 s.
const RPM: f64 = 60.0;
/// The run's length, s.
const DURATION: f64 = 20.0;

/// One start-up: the time the collars first turn at 1 % of the top drive's speed, the
/// surface torque's peak, its mean over the last 2 s, and the series `(t, torque, collars'
/// speed)` every 10 ms.
struct Startup {
    delay: Option<f64>,
    peak: f64,
    steady: f64,
    series: Vec<(f64, f64, f64)>,
}

fn start_up(base: &Scenario, elements: i32) -> Result<Startup, Error> {
    let mut sc = base.clone();
    sc.params.string.elements = elements;
    sc.params.regulator.enabled = false;
    sc.params.solver.step = 5e-4;
    let omega = RPM * std::f64::consts::PI / 30.0;
    // Lifted 5 kN off the rock: the bit turns freely once the string lets it.
    let hookload = InputSignal::constant(sc.string_weight() + 5e3);
    let speed = InputSignal::Table(vec![(0.0, 0.0), (0.1, omega)]);
    let mut sim = Simulation::new(sc.params, hookload, speed)?;
    let mut s = Startup {
        delay: None,
        peak: 0.0,
        steady: 0.0,
        series: Vec::new(),
    };
    let (mut steady, mut n) = (0.0, 0.0);
    let mut k = 0;
    while sim.time() < DURATION - 1e-9 {
        k += 1;
        sim.advance_to(0.01 * k as f64)?;
        let o = sim.outputs();
        s.peak = s.peak.max(o.surface_torque);
        if s.delay.is_none() && o.pipe.speed_bottom > 0.01 * omega {
            s.delay = Some(sim.time());
        }
        if sim.time() > DURATION - 2.0 {
            steady += o.surface_torque;
            n += 1.0;
        }
        s.series
            .push((sim.time(), o.surface_torque, o.pipe.speed_bottom));
    }
    s.steady = steady / n;
    Ok(s)
}

/// The section of the study's report, with `startup.csv` and the figure `startup`.
pub fn section(base: &Scenario, out: &Path, serial: bool) -> Result<String, Error> {
    let runs: Vec<Startup> = run_cases(&ELEMENTS, serial, "start-up", |&n| start_up(base, n))
        .into_iter()
        .collect::<Result<_, _>>()?;
    let pipe = crate::model::pipe::PipeProperties::new(&base.params);
    let transit = pipe.length / pipe.torsional_wave_speed();
    let header = [
        "elements",
        "bottom turns after (s)",
        "peak surface torque (kN m)",
        "steady (kN m)",
    ];
    let rows: Vec<Vec<String>> = ELEMENTS
        .iter()
        .zip(&runs)
        .map(|(n, r)| {
            vec![
                n.to_string(),
                r.delay.map_or("never".into(), |d| format!("{d:.2}")),
                format!("{:.2}", r.peak * 1e-3),
                format!("{:.2}", r.steady * 1e-3),
            ]
        })
        .collect();
    let cols: Vec<(&str, &str)> = header.iter().map(|h| (*h, "")).collect();
    write_csv_with_units(&out.join("startup.csv"), &cols, &rows)?;
    let series: Vec<Series> = ELEMENTS
        .iter()
        .zip(&runs)
        .enumerate()
        .map(|(k, (n, r))| Series {
            label: format!("{n} elements"),
            points: r.series.iter().map(|&(t, m, _)| (t, m * 1e-3)).collect(),
            colour: k,
            dashed: false,
            flagged: vec![false; r.series.len()],
        })
        .collect();
    let path = out.join("startup");
    line_chart(
        &path,
        "start-up off bottom: surface torque",
        "time (s)",
        "surface.torque (kN.m)",
        &series,
    )
    .map_err(|e| io(&path, e))?;
    let mut text = format!(
        "\n## Start-up off bottom\n\nThe string at rest off bottom (lifted 5 kN), the top \
         drive steps to {RPM:.0} rpm over 0.1 s (`startup.csv`, figure `startup`). Every pipe \
         node sticks at first; the torque wave must overcome each node's static friction \
         before the next turns. The torsional wave alone would reach the collars after \
         L / c_t = {transit:.2} s.\n\n"
    );
    text += &markdown_table(&header, &rows);
    Ok(text)
}
