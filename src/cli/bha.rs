//! `drillsim bha`: the parameters a scenario's `bha` section derives, as a table or as the
//! `parameters` object that a scenario, fmpy's `start_values` or an FMU importer takes
//! (the FMUs take the model's parameters, not dimensions).

use crate::error::Error;
use crate::scenario::Scenario;
use std::path::PathBuf;

/// Flags of `drillsim bha`.
#[derive(clap::Args, Debug)]
pub struct BhaArgs {
    /// The scenario file with a `bha` section.
    #[arg(long)]
    pub scenario: PathBuf,
    /// `table` (name, SI value and unit, display value) or `json` (`{"parameters": ...}`).
    #[arg(long, value_enum, default_value_t = BhaFormat::Table)]
    pub format: BhaFormat,
}

/// How `drillsim bha` prints.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum BhaFormat {
    /// Aligned columns.
    Table,
    /// A scenario's `parameters` object.
    Json,
}

/// `{"parameters": {...}}` of what the scenario's `bha` derived: a scenario of its own,
/// or fmpy's `start_values`. An Integer parameter (`bit.blades`) is an integer: fmpy's
/// start values and an FMU's fmi2SetInteger take no 5.0.
pub fn derived_json(sc: &Scenario) -> serde_json::Value {
    serde_json::json!({ "parameters": derived_parameters(&sc.bha) })
}

/// The derived parameters as a JSON object, an Integer parameter as an integer.
pub fn derived_parameters(derived: &[crate::model::bha::Derived]) -> serde_json::Value {
    let integer = |name: &str| {
        crate::variables::by_name(name).map(|v| v.var_type())
            == Some(crate::variables::VarType::Integer)
    };
    let map: serde_json::Map<String, serde_json::Value> = derived
        .iter()
        .map(|&(k, v)| {
            let value = if integer(k) {
                (v as i64).into()
            } else {
                v.into()
            };
            (k.to_string(), value)
        })
        .collect();
    serde_json::Value::Object(map)
}

/// The derived parameters of the scenario at `args.scenario`.
pub fn run(args: &BhaArgs) -> Result<String, Error> {
    let sc = Scenario::from_file(&args.scenario)?;
    if sc.bha.is_empty() {
        return Err(Error::Scenario {
            field: "bha".into(),
            message: format!("{} has no bha section", args.scenario.display()),
        });
    }
    Ok(match args.format {
        BhaFormat::Json => serde_json::to_string_pretty(&derived_json(&sc)).expect("plain data"),
        BhaFormat::Table => {
            let mut out = String::new();
            for (name, value) in &sc.bha {
                let var = crate::variables::by_name(name).expect("a derived name is a variable");
                let (unit, factor) = var.display();
                let shown = if unit.is_empty() {
                    String::new()
                } else {
                    format!("  ({} {unit})", crate::numbers::G(value * factor))
                };
                let si = crate::numbers::G(*value).to_string();
                out.push_str(&format!("{name:<24}{si:>22} {}{shown}\n", var.unit));
            }
            let w = sc.string_weight();
            let si = crate::numbers::G(w).to_string();
            out.push_str(&format!(
                "{:<24}{si:>22} N  ({:.1} kN)",
                "string weight W_s",
                w * 1e-3
            ));
            out
        }
    })
}
