//! `drillsim simulate`: runs one scenario, writes `timeseries.csv` (time and every output)
//! and `summary.json`, and returns the summary for printing.

use crate::energy::EnergyLedger;
use crate::error::Error;
use crate::measures::Summary;
use crate::scenario::Scenario;
use crate::sim::Simulation;
use crate::variables;
use serde_json::json;
use std::io::Write;
use std::path::Path;

/// The result of one run.
#[derive(Debug, Clone)]
pub struct RunReport {
    /// Measures over the scenario's window.
    pub summary: Summary,
    /// The energy ledger at the end.
    pub energy: EnergyLedger,
    /// The averaging window, s.
    pub window: (f64, f64),
    /// Measures per layer of the formation's description that the bit drilled in the
    /// window: `(layer index, measures)`, -1 above the formation's top.
    pub layers: Vec<(i32, Summary)>,
    /// Measures over the whole repetitions of a repeating formation: `(count, measures)`.
    pub whole_periods: Option<(u32, Summary)>,
    /// Wall time of the simulation, s.
    pub wall_seconds: f64,
}

fn io_err(path: &Path, e: std::io::Error) -> Error {
    Error::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// The communication points an FMI importer such as fmpy uses: `next = k * interval`,
/// reached as `t + (next - t)`, so that the command line and the FMU take identical steps.
pub fn communication_points(duration: f64, interval: f64) -> impl Iterator<Item = f64> {
    let n = (duration / interval - 1e-9).ceil() as u64;
    let mut t = 0.0;
    (1..=n).map(move |k| {
        let next = ((k as f64) * interval).min(duration);
        t += next - t;
        t
    })
}

/// Runs `scenario`, calling `row(time, sim)` at t = 0 and at every output point.
pub fn run_with(
    scenario: &Scenario,
    mut row: impl FnMut(f64, &Simulation) -> Result<(), Error>,
) -> Result<RunReport, Error> {
    let start = std::time::Instant::now();
    let mut sim = scenario.build()?;
    row(0.0, &sim)?;
    for t in communication_points(scenario.duration, scenario.output_interval) {
        sim.advance_to(t)?;
        row(t, &sim)?;
    }
    let a = scenario.params.bit.radius;
    let w = sim.window().expect("the scenario sets a window");
    let layers = w.layer_summaries(a);
    let whole_periods = (w.periods > 0).then(|| (w.periods, w.whole_periods.summary(a)));
    Ok(RunReport {
        summary: sim.summary(),
        energy: *sim.energy(),
        window: scenario.window.unwrap_or((0.0, scenario.duration)),
        layers,
        whole_periods,
        wall_seconds: start.elapsed().as_secs_f64(),
    })
}

/// Runs `scenario` and writes `out/timeseries.csv` and `out/summary.json`.
pub fn run_to_dir(scenario: &Scenario, out: &Path) -> Result<RunReport, Error> {
    std::fs::create_dir_all(out).map_err(|e| io_err(out, e))?;
    let csv_path = out.join("timeseries.csv");
    let file = std::fs::File::create(&csv_path).map_err(|e| io_err(&csv_path, e))?;
    let mut csv = std::io::BufWriter::new(file);
    let header: Vec<&str> = std::iter::once("time")
        .chain(variables::outputs().map(|v| v.name))
        .collect();
    writeln!(csv, "{}", header.join(",")).map_err(|e| io_err(&csv_path, e))?;
    let report = run_with(scenario, |t, sim| {
        let o = sim.outputs();
        let mut line = format!("{t}");
        for v in variables::outputs() {
            line.push(',');
            line.push_str(&format!("{}", variables::output_value(v, o)));
        }
        writeln!(csv, "{line}").map_err(|e| io_err(&csv_path, e))
    })?;
    csv.flush().map_err(|e| io_err(&csv_path, e))?;
    let summary_path = out.join("summary.json");
    let text =
        serde_json::to_string_pretty(&summary_json(&report)).expect("a summary is plain data");
    std::fs::write(&summary_path, text + "\n").map_err(|e| io_err(&summary_path, e))?;
    Ok(report)
}

/// The `summary.json` document.
pub fn summary_json(r: &RunReport) -> serde_json::Value {
    let mut v = serde_json::to_value(r.summary).expect("a summary is plain data");
    let e = &r.energy;
    let m = v.as_object_mut().expect("a summary is an object");
    m.insert("window".into(), json!([r.window.0, r.window.1]));
    m.insert("energy_input".into(), json!(e.input()));
    m.insert("energy_dissipated".into(), json!(e.dissipated()));
    m.insert(
        "energy_stored_change".into(),
        json!(e.stored - e.stored_initial),
    );
    m.insert("energy_residual".into(), json!(e.residual()));
    m.insert(
        "energy".into(),
        json!({
            "topdrive": e.topdrive, "gravity": e.gravity, "damping": e.damping, "cutting": e.cutting,
            "wearflat": e.wearflat, "stops": e.stops, "stabilizers": e.stabilizers,
            "stored_initial": e.stored_initial, "stored_final": e.stored,
        }),
    );
    let layers: Vec<serde_json::Value> = r
        .layers
        .iter()
        .map(|(k, s)| {
            let mut v = serde_json::to_value(s).expect("plain data");
            v.as_object_mut()
                .expect("an object")
                .insert("layer".into(), json!(k));
            v
        })
        .collect();
    m.insert("layers".into(), json!(layers));
    if let Some((n, s)) = &r.whole_periods {
        let mut v = serde_json::to_value(s).expect("plain data");
        v.as_object_mut()
            .expect("an object")
            .insert("periods".into(), json!(n));
        m.insert("whole_periods".into(), v);
    }
    m.insert("wall_seconds".into(), json!(r.wall_seconds));
    v
}

/// The summary in display units (m/h, kN, kN m, rpm), one line a measure.
pub fn display(r: &RunReport) -> String {
    let mut text = display_one(r);
    if r.layers.len() > 1 || r.whole_periods.is_some() {
        for (k, s) in &r.layers {
            text.push_str(&format!(
                "\nlayer {k:>3}            ROP {:.3} m/h, efficiency {:.4}, cutting force ratio {:.4}, {:.1} s",
                s.avg_rop * 3600.0,
                s.efficiency,
                s.cutting_force_ratio,
                s.duration
            ));
        }
        if let Some((n, s)) = &r.whole_periods {
            text.push_str(&format!(
                "\n{n} whole repetitions   ROP {:.3} m/h, efficiency {:.4}, cutting force ratio {:.4}",
                s.avg_rop * 3600.0,
                s.efficiency,
                s.cutting_force_ratio
            ));
        }
    }
    text
}

fn display_one(r: &RunReport) -> String {
    let s = &r.summary;
    let e = &r.energy;
    let mse = s.mse.map_or("n/a (nothing drilled)".to_string(), |m| {
        format!("{:.1} MPa", m * 1e-6)
    });
    let rel = if e.input() != 0.0 {
        e.residual() / e.input().abs()
    } else {
        0.0
    };
    format!(
        "window               {:.2} .. {:.2} s\n\
         average ROP          {:.3} m/h\n\
         drilled depth        {:.4} m\n\
         efficiency           {:.4}\n\
         cutting force ratio  {:.4}\n\
         MSE                  {mse}\n\
         applied weight W_0   {:.1} kN\n\
         mean WOB             {:.1} kN\n\
         mean TOB             {:.3} kN m\n\
         bit speed            {:.1} .. {:.1} rpm (top drive {:.1} rpm)\n\
         stick fraction       {:.4}\n\
         off-bottom fraction  {:.4}\n\
         doc-limited fraction {:.4}\n\
         stick-slip severity  {:.3}\n\
         energy input         {:.4} MJ (residual {:.3e} J, {:.1e} of input)\n\
         wall time            {:.3} s",
        r.window.0,
        r.window.1,
        s.avg_rop * 3600.0,
        s.drilled_depth,
        s.efficiency,
        s.cutting_force_ratio,
        s.applied_weight * 1e-3,
        s.mean_wob * 1e-3,
        s.mean_tob * 1e-3,
        s.min_bit_speed * 60.0 / (2.0 * std::f64::consts::PI),
        s.max_bit_speed * 60.0 / (2.0 * std::f64::consts::PI),
        s.mean_topdrive_speed * 60.0 / (2.0 * std::f64::consts::PI),
        s.stick_fraction,
        s.off_bottom_fraction,
        s.doc_limited_fraction,
        s.severity,
        e.input() * 1e-6,
        e.residual(),
        rel,
        r.wall_seconds,
    )
}
