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

/// The cells of one CSV row as [`quoted`] and [`csv`] write them: split at the commas
/// outside quotes, a quoted cell's quotes removed and its doubled quotes undone, the
/// other cells trimmed. A message with commas in a text column stays one cell.
pub fn cells(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cell = String::new();
    let (mut in_quotes, mut was_quoted) = (false, false);
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' if in_quotes && chars.peek() == Some(&'"') => {
                cell.push('"');
                chars.next();
            }
            '"' => {
                in_quotes = !in_quotes;
                was_quoted = true;
            }
            ',' if !in_quotes => {
                out.push(finish(&mut cell, was_quoted));
                was_quoted = false;
            }
            c => cell.push(c),
        }
    }
    out.push(finish(&mut cell, was_quoted));
    out
}

/// A cell of [`cells`]: as it was between its quotes, else trimmed.
fn finish(cell: &mut String, quoted: bool) -> String {
    let text = std::mem::take(cell);
    if quoted {
        text
    } else {
        text.trim().to_string()
    }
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

    #[test]
    fn a_row_reads_back_into_the_cells_it_was_written_from() {
        let texts = [r#"`x` is "y", not z"#, "", "a, b; c", r#""""#];
        let mut row = vec!["1.5".to_string(), "BM".to_string()];
        row.extend(texts.iter().map(|t| quoted(t)));
        row.push(String::new());
        let line = row.join(",");
        let mut expected = vec!["1.5".to_string(), "BM".to_string()];
        expected.extend(texts.iter().map(|t| t.to_string()));
        expected.push(String::new());
        assert_eq!(cells(&line), expected, "{line}");
        assert_eq!(cells(" 2 , x "), ["2", "x"]);
    }
}
