//! Tables as CSV with a units sidecar: `<stem>.csv` holds SI values under plain column
//! names, `<stem>.units.json` maps each column to its unit (or its set of values), so a
//! reader never guesses whether a speed is in rad/s or rpm. The writing itself is the
//! studies' [`crate::tables::write_csv_with_units`].

use crate::error::Error;
use std::path::Path;

/// Writes `stem.csv` (header from `columns`) and `stem.units.json`.
pub fn write_table(
    stem: &Path,
    columns: &[(&str, &str)],
    rows: &[Vec<String>],
) -> Result<(), Error> {
    crate::tables::write_csv_with_units(&stem.with_extension("csv"), columns, rows)
}

/// A number for a CSV cell: full precision, empty when not finite.
pub fn cell(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        String::new()
    }
}
