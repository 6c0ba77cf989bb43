//! What a run reports: `summary.json` (the measures over the window, the energy ledger,
//! per-layer measures and the SI unit of every key) and the summary printed in display
//! units.

use crate::driver::RunReport;
use serde_json::json;

/// The unit of a summary key, if it has one (the measures' table, `crate::measures`).
pub fn summary_unit(key: &str) -> Option<&'static str> {
    crate::measures::measure(key).map(|m| m.unit)
}

/// `{key: SI unit}` of the measures `table`.
fn units_of(table: &[crate::measures::Measure]) -> serde_json::Value {
    let units: serde_json::Map<String, serde_json::Value> = table
        .iter()
        .map(|m| (m.name.to_string(), json!(m.unit)))
        .collect();
    serde_json::Value::Object(units)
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
            "wearflat": e.wearflat, "stops": e.stops, "stabilizers": e.stabilizers, "wall": e.wall, "wall_returned": e.wall_returned,
            "cutting_returned": e.cutting_returned, "contact_returned": e.contact_returned,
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
    if let Some(b) = &r.bit_run {
        m.insert(
            "bit_run".into(),
            serde_json::to_value(b).expect("plain data"),
        );
    }
    if !r.bha.0.is_empty() {
        // What the dimensions gave, in the parameters' own SI units (docs/variables.md).
        let derived: serde_json::Map<String, serde_json::Value> = r
            .bha
            .0
            .iter()
            .map(|(k, v)| (k.to_string(), json!(v)))
            .collect();
        m.insert(
            "bha".into(),
            json!({"parameters": derived, "string_weight": r.bha.1}),
        );
    }
    m.insert("wall_seconds".into(), json!(r.wall_seconds));
    m.insert(
        "regime".into(),
        json!(crate::study::regimes::classify::classify(&r.summary).label()),
    );
    m.insert("warnings".into(), json!(r.warnings));
    m.insert("units".into(), units_of(crate::measures::MEASURES));
    if let Some(bit_run) = m.get_mut("bit_run").and_then(|b| b.as_object_mut()) {
        bit_run.insert("units".into(), units_of(crate::measures::BIT_RUN_MEASURES));
    }
    v
}

/// The summary in display units (m/h, kN, kN m, rpm), one line a measure.
pub fn display(r: &RunReport) -> String {
    let mut text = display_one(r);
    text.push_str(&format!(
        "\nregime               {}",
        crate::study::regimes::classify::classify(&r.summary).label()
    ));
    for w in &r.warnings {
        text.push_str(&format!("\nwarning: {w}"));
    }
    if let Some(lines) = display_bit_run(r) {
        text.push('\n');
        text.push_str(&lines);
    }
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

/// The bit run's lines of the display, if the run was one.
pub fn display_bit_run(r: &RunReport) -> Option<String> {
    let b = r.bit_run.as_ref()?;
    let per_metre = |x: Option<f64>| {
        x.map_or("n/a (nothing drilled)".into(), |x| {
            format!("{:.3} MJ/m", x * 1e-6)
        })
    };
    Some(format!(
        "bit run              {:.2} m in {:.2} h ({:.3} m/h), stopped by {}\n\
         wear flat            {:.3} mm -> {:.3} mm\n\
         energy per metre     bit {}, top drive {}",
        b.footage,
        b.time / 3600.0,
        b.avg_rop * 3600.0,
        match b.stopped_by {
            crate::driver::StoppedBy::Duration => "the duration",
            crate::driver::StoppedBy::Wearflat => "stop.wearflat",
            crate::driver::StoppedBy::Drilled => "stop.drilled",
            crate::driver::StoppedBy::RopFloor => "stop.rop_floor",
        },
        b.wearflat_initial * 1e3,
        b.wearflat_final * 1e3,
        per_metre(b.bit_energy_per_metre),
        per_metre(b.topdrive_energy_per_metre),
    ))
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
         doc-limited fraction {:.4} ({:.2} landings/s, {:.1} N s each)\n\
         jammed fraction      {:.4}\n\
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
        s.impact_rate,
        s.mean_impact_impulse,
        s.jammed_fraction,
        s.severity,
        e.input() * 1e-6,
        e.residual(),
        rel,
        r.wall_seconds,
    )
}
