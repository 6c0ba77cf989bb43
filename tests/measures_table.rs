//! The one table of measures (`crates/core/src/measures/table.rs`): every key `summary.json` reports
//! has its row, `summary.json`'s units are the table's, display units convert from their
//! SI unit, and the studies' tables spell each measure's unit as the table does, with one
//! spelling (`1`) of a dimensionless number.

mod cli_support;
use cli_support::summary_of;
use drillsim::measures::{measure, BIT_RUN_MEASURES, MEASURES};
use drillsim::variables::UNITS;

/// Keys of `summary.json` that are documents, not measures.
const NOT_MEASURES: &[&str] = &[
    "layers",
    "whole_periods",
    "bit_run",
    "bha",
    "regime",
    "warnings",
    "units",
];

#[test]
fn every_summary_key_is_a_measure_and_its_units_are_the_tables() {
    // A bit run (its stop rule makes one), so that `bit_run` is there too.
    let summary = summary_of(
        "measures-table",
        r#"{"duration": 1, "output_interval": 0.5, "stop": {"drilled": 100},
            "parameters": {"bit.wear_coefficient": 1e-15}}"#,
    );
    let obj = summary.as_object().unwrap();
    for key in obj.keys().filter(|k| !NOT_MEASURES.contains(&k.as_str())) {
        assert!(
            measure(key).is_some(),
            "summary key {key} has no row in the table"
        );
    }
    let units = obj["units"].as_object().unwrap();
    assert_eq!(units.len(), MEASURES.len());
    for m in MEASURES {
        assert_eq!(units[m.name], m.unit, "{}", m.name);
    }
    if let Some(run) = obj.get("bit_run").and_then(|b| b.as_object()) {
        for key in run
            .keys()
            .filter(|k| *k != "units" && *k != "stopped_by" && *k != "avg_rop")
        {
            assert!(
                BIT_RUN_MEASURES.iter().any(|m| m.name == key),
                "bit_run key {key}"
            );
        }
    }
}

#[test]
fn display_units_convert_from_their_si_unit_and_dimensionless_is_1() {
    for m in MEASURES.iter().chain(BIT_RUN_MEASURES) {
        assert!(
            !m.unit.is_empty() && m.unit != "-",
            "{}: spell a dimensionless unit 1",
            m.name
        );
        assert!(!m.description.is_empty(), "{}", m.name);
        if !m.display_unit.is_empty() {
            let known = UNITS
                .iter()
                .any(|u| u.name == m.unit && u.display.iter().any(|(d, _)| *d == m.display_unit));
            assert!(
                known,
                "{}: {} is no display unit of {}",
                m.name, m.display_unit, m.unit
            );
        }
    }
}

/// Every `("name", "unit")` pair in the studies' sources.
fn study_columns() -> Vec<(String, String, String, String)> {
    let mut found = Vec::new();
    let mut stack = vec![std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/study"
    ))];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let file = path.display().to_string();
            // column("name") and ("name", "unit") literals.
            for part in text.split("column(\"").skip(1) {
                let name = part.split('"').next().unwrap().to_string();
                found.push((file.clone(), name, String::new(), "column".into()));
            }
            for part in text.split("(\"").skip(1) {
                let mut it = part.splitn(3, '"');
                let name = it.next().unwrap_or("");
                let rest = it.next().unwrap_or("");
                if let Some(unit) = rest.strip_prefix(", \"") {
                    let unit = unit.split('"').next().unwrap_or("").to_string();
                    if unit.len() <= 8 {
                        found.push((file.clone(), name.to_string(), unit, "literal".into()));
                    }
                }
            }
        }
    }
    found
}

#[test]
fn the_studies_spell_each_measures_unit_as_the_table_does() {
    let columns = study_columns();
    assert!(columns.iter().filter(|c| c.3 == "column").count() >= 30);
    for (file, name, unit, kind) in &columns {
        if kind == "column" {
            assert!(
                measure(name).is_some(),
                "{file}: column(\"{name}\") is not a measure"
            );
            continue;
        }
        if let Some(m) = measure(name) {
            assert_eq!(
                unit, m.unit,
                "{file}: {name} spelled {unit:?}, the table says {:?}",
                m.unit
            );
        }
        assert!(unit != "-", "{file}: {name}: spell a dimensionless unit 1");
    }
}
