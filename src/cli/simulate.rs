//! `drillsim simulate`: runs one scenario, writes `timeseries.csv` (time and every output)
//! and `summary.json`, and returns the summary for printing.

use crate::driver::{run_with, RunReport};
use crate::error::{io_err, Error};
use crate::scenario::Scenario;
use crate::variables;
use serde_json::json;
use std::io::Write;
use std::path::Path;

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
        s.severity,
        e.input() * 1e-6,
        e.residual(),
        rel,
        r.wall_seconds,
    )
}
