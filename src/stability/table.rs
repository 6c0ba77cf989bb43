//! Tables as CSV with a units sidecar: `<stem>.csv` holds SI values under plain column
//! names, `<stem>.units.json` maps each column to its unit (or its set of values), so a
//! reader never guesses whether a speed is in rad/s or rpm.

use crate::error::Error;
use crate::study::{csv, io};
use std::path::Path;

/// Writes `stem.csv` (header from `columns`) and `stem.units.json`.
pub fn write_table(
    stem: &Path,
    columns: &[(&str, &str)],
    rows: &[Vec<String>],
) -> Result<(), Error> {
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    let path = stem.with_extension("csv");
    std::fs::write(&path, csv(&header, rows)).map_err(|e| io(&path, e))?;
    let units: serde_json::Map<String, serde_json::Value> = columns
        .iter()
        .map(|(c, u)| (c.to_string(), serde_json::Value::from(*u)))
        .collect();
    let path = stem.with_extension("units.json");
    let text = serde_json::to_string_pretty(&units).expect("plain strings");
    std::fs::write(&path, text + "\n").map_err(|e| io(&path, e))
}

/// A number for a CSV cell: full precision, empty when not finite.
pub fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}
