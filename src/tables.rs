//! The tables the studies and maps write: CSV documents with their units sidecar, and
//! Markdown tables for reports.

use crate::error::{io_err as io, Error};

/// A Markdown table.
pub fn markdown_table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut t = format!(
        "| {} |\n|{}\n",
        header.join(" | "),
        " --- |".repeat(header.len())
    );
    for r in rows {
        t.push_str(&format!("| {} |\n", r.join(" | ")));
    }
    t
}

/// A CSV document from a header and rows.
pub fn csv(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut t = header.join(",") + "\n";
    for r in rows {
        t.push_str(&(r.join(",") + "\n"));
    }
    t
}

/// A text field of a CSV row: in quotes, its own quotes doubled (RFC 4180), so a message
/// with commas or quotes reads back whole. The one rule of every table with a text column
/// (the sweep's and the map's warnings and errors); an empty text is `""`.
pub fn quoted(text: &str) -> String {
    format!("\"{}\"", text.replace('"', "\"\""))
}

/// Writes the CSV at `path` and its units sidecar `<stem>.units.json` (`{column: unit}`,
/// SI, an empty unit for a dimensionless or non-numeric column).
pub fn write_csv_with_units(
    path: &std::path::Path,
    columns: &[(&str, &str)],
    rows: &[Vec<String>],
) -> Result<(), Error> {
    let header: Vec<&str> = columns.iter().map(|c| c.0).collect();
    std::fs::write(path, csv(&header, rows)).map_err(|e| io(path, e))?;
    let units: serde_json::Map<String, serde_json::Value> = columns
        .iter()
        .map(|(c, u)| (c.to_string(), serde_json::Value::from(*u)))
        .collect();
    let sidecar = path.with_extension("units.json");
    let text = serde_json::to_string_pretty(&units).expect("plain data") + "\n";
    std::fs::write(&sidecar, text).map_err(|e| io(&sidecar, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_text_field_keeps_its_commas_and_quotes() {
        // RFC 4180, 2.5-2.7: a field in double quotes, a double quote inside it doubled.
        assert_eq!(quoted(r#"`x` is "y", not z"#), r#""`x` is ""y"", not z""#);
        assert_eq!(quoted(""), r#""""#);
    }
}
