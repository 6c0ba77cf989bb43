//! The one place where the bindings reach into the drillsim crate: the run driver, the
//! summary document, the sweep grid and its CSV rows, and the variable table. When the
//! driver or the table moves, retarget it here and nowhere else.

use drillsim_cli::cli::summary::summary_json;
use drillsim::driver::run_until;
use drillsim::interrupt::Stop;
use drillsim::limits::{self, Allow};
use drillsim::scenario::Scenario;
use drillsim_cli::study::sweep;
use drillsim::variables::{self, Causality, InputId, VarType};
use drillsim::Error;
use serde_json::Value;

/// The text of a scenario file, read through the library's gate: a regular file of at
/// most a scenario's size (`/dev/zero` or a FIFO is refused at once).
pub fn read_scenario(path: &str) -> Result<String, Error> {
    limits::read_text(std::path::Path::new(path), limits::MAX_SCENARIO_BYTES)
}

/// What a scenario document's `bha` section derives: `drillsim bha --format json`'s text.
pub fn bha(scenario_json: &str) -> Result<String, Error> {
    let sc = drillsim::scenario::Scenario::parse(scenario_json)?;
    Ok(drillsim_cli::cli::bha::derived_json(&sc).to_string())
}

/// The regime map of a scenario document (`drillsim map`): `loads` are weights on bit
/// (`wob`) or hookloads, N; `speeds` rad/s; `models` of `bm`, `dr`, `scenario`; `settle`
/// `(transient, window, longest)` s or the default; `out` a folder for the command line's
/// files (table, figures, report). Returns `map.csv`'s text and its units sidecar (JSON).
#[allow(clippy::too_many_arguments)]
pub fn regime_map(
    scenario_json: &str,
    loads: Vec<f64>,
    wob: bool,
    speeds: Vec<f64>,
    models: Vec<String>,
    settle: Option<(f64, f64, f64)>,
    linear: bool,
    out: Option<String>,
    allow_large: bool,
    stop: &Stop,
) -> Result<(String, String), Error> {
    use drillsim_cli::study::map::{rows, run_map, settle_for, Load, Model, Request, COLUMNS};
    let scenario = Scenario::parse(scenario_json)?;
    let models = models
        .iter()
        .map(|m| match m.as_str() {
            "bm" | "BM" => Ok(Model::Bm),
            "dr" | "DR" => Ok(Model::Dr),
            "scenario" => Ok(Model::AsGiven),
            other => Err(Error::Scenario {
                field: "models".into(),
                message: format!("`{other}` is not bm, dr or scenario"),
            }),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let req = Request {
        load: if wob { Load::Wob(loads) } else { Load::Hookload(loads) },
        speeds,
        models,
        settle: settle.unwrap_or_else(|| settle_for(&scenario)),
        linear,
    };
    req.check(&scenario, Allow::python(allow_large))?;
    let header: Vec<&str> = COLUMNS.iter().map(|c| c.0).collect();
    // The folder first: a map that cannot be written is refused before it runs.
    let dir = out.as_deref().map(std::path::Path::new);
    if let Some(dir) = dir {
        std::fs::create_dir_all(dir).map_err(|e| drillsim::error::io_err(dir, e))?;
    }
    let map = run_map(&scenario, &req, false, stop)?;
    if let Some(dir) = dir {
        drillsim_cli::study::map::write(&map, &scenario, dir)?;
    }
    let units: serde_json::Map<String, Value> = COLUMNS
        .iter()
        .map(|(c, u)| (c.to_string(), Value::from(*u)))
        .collect();
    Ok((drillsim_cli::study::csv(&header, &rows(&map)), Value::Object(units).to_string()))
}

/// The linear stability map of the BM and the DR over `hookloads` (N) x `speeds`
/// (rad/s) for a scenario document: the command line's `stability.csv` text and its
/// units sidecar (JSON), from the same rows. The map passes the library's limits first.
pub fn stability(
    scenario_json: &str,
    hookloads: Vec<f64>,
    speeds: Vec<f64>,
    intervals: usize,
    allow_large: bool,
    stop: &Stop,
) -> Result<(String, String), Error> {
    use drillsim_cli::cli::stability::{both_models_until, rows, COLUMNS};
    use drillsim::stability::{Discretization, MapPoint, MapSpec};
    let scenario = Scenario::parse(scenario_json)?;
    let spec = MapSpec {
        hookloads,
        speeds,
        discretization: Discretization {
            intervals,
            ..Discretization::default()
        },
    };
    let maps = both_models_until(&scenario.params, &spec, Allow::python(allow_large), false, stop)?;
    let refs: Vec<(&str, &[MapPoint])> = maps.iter().map(|(m, _, p)| (*m, p.as_slice())).collect();
    let header: Vec<&str> = COLUMNS.iter().map(|c| c.0).collect();
    let units: serde_json::Map<String, Value> = COLUMNS
        .iter()
        .map(|(c, u)| (c.to_string(), Value::from(*u)))
        .collect();
    Ok((
        drillsim_cli::study::csv(&header, &rows(&refs)),
        Value::Object(units).to_string(),
    ))
}

/// One variable of the table: name, causality, type, SI unit, description.
pub struct VariableInfo {
    /// Dotted FMI name.
    pub name: &'static str,
    /// "parameter", "input" or "output".
    pub causality: &'static str,
    /// "Real", "Integer", "Boolean" or "String".
    pub var_type: &'static str,
    /// SI unit ("" for none).
    pub unit: &'static str,
    /// Display unit ("" when it is the SI unit) and its factor, `display = factor * SI`.
    pub display: (&'static str, f64),
    /// One line.
    pub description: &'static str,
}

/// Every variable of the table, in table order.
pub fn variable_table() -> Vec<VariableInfo> {
    variables::VARIABLES
        .iter()
        .map(|v| VariableInfo {
            name: v.name,
            causality: match v.causality() {
                Causality::Parameter => "parameter",
                Causality::Input => "input",
                Causality::Output => "output",
            },
            var_type: match v.var_type() {
                VarType::Real => "Real",
                VarType::Integer => "Integer",
                VarType::Boolean => "Boolean",
                VarType::String => "String",
            },
            unit: v.unit,
            display: v.display(),
            description: v.description,
        })
        .collect()
}

/// A time series: column names and the rows, row-major.
pub struct Series {
    /// `time`, the two inputs, then every output in table order.
    pub columns: Vec<String>,
    /// `rows * columns.len()` values.
    pub values: Vec<f64>,
}

/// Runs a scenario document; returns the time series (when asked for), the
/// `summary.json` document of the command line and the pipe's profiles (the scenario's
/// `profiles`; rows of `drillsim::sim::PROFILE_COLUMNS`, flat). The run passes the library's limits
/// first (rows and steps, counted before anything is allocated; `allow_large` lifts
/// them), and ends with [`Error::Interrupted`] soon after `stop` is requested.
pub fn simulate(
    scenario_json: &str,
    keep_series: bool,
    allow_large: bool,
    stop: &Stop,
) -> Result<(Option<Series>, String, Vec<f64>), Error> {
    let scenario = Scenario::parse(scenario_json)?;
    let rows = limits::check_run(&scenario, Allow::python(allow_large))?;
    let outputs: Vec<_> = variables::outputs().collect();
    let mut columns = vec!["time".to_string()];
    columns.extend(variables::VARIABLES.iter().filter_map(|v| match v.access {
        variables::Access::Input(..) => Some(v.name.to_string()),
        _ => None,
    }));
    columns.extend(outputs.iter().map(|v| v.name.to_string()));
    // Reserved as counted, within the limit; past it (allow_large) grown row by row,
    // where running out of memory is an error, not the interpreter's abort.
    let width = columns.len();
    let mut values: Vec<f64> = Vec::new();
    let out_of_memory = |rows: u64| Error::TooLarge {
        what: "the memory of the time series".into(),
        count: format!("{rows} rows of {width} values"),
        limit: "what this machine could allocate".into(),
        advice: "raise output_interval, or use summary() without the series".into(),
    };
    if keep_series {
        let first = rows.min(limits::run::MAX_ROWS) as usize * width;
        values.try_reserve_exact(first).map_err(|_| out_of_memory(rows))?;
    }
    let report = run_until(&scenario, stop, |t, sim| {
        if keep_series {
            values.try_reserve(width).map_err(|_| out_of_memory(rows))?;
            values.push(t);
            values.extend(InputId::ALL.map(|id| sim.input(id).at(t)));
            let o = sim.outputs();
            values.extend(outputs.iter().map(|v| variables::output_value(v, o)));
        }
        Ok(())
    })?;
    let summary = serde_json::to_string(&summary_json(&report)).expect("a summary is plain data");
    let profiles = drillsim::sim::profile_rows(&report.profiles).concat();
    Ok((keep_series.then_some(Series { columns, values }), summary, profiles))
}

/// The cases of a sweep, admitted by the library's limits as the command line's are
/// (the grid counted from the specs before a value is built, each run and the total).
fn admitted(base_json: &str, specs: &[String], allow_large: bool) -> Result<Vec<sweep::Case>, Error> {
    let base = Scenario::parse(base_json)?;
    let (_, cases) =
        drillsim_cli::cli::sweep::admit_sweep(&base, specs, Allow::python(allow_large))?;
    Ok(cases)
}

/// The grid of a sweep, as the command line expands it: one point per run, each a list
/// of `(name, value)` as JSON text, the last name varying fastest.
pub fn sweep_points(base_json: &str, specs: &[String], allow_large: bool) -> Result<Vec<String>, Error> {
    Ok(admitted(base_json, specs, allow_large)?
        .iter()
        .map(|c| serde_json::to_string(&c.point).expect("plain data"))
        .collect())
}

fn case(base_json: &str, point_json: &str, allow_large: bool) -> Result<sweep::Case, Error> {
    let mut scenario = Scenario::parse(base_json)?;
    let point: Vec<(String, Value)> =
        serde_json::from_str(point_json).map_err(|e| Error::Scenario {
            field: "(sweep point)".into(),
            message: e.to_string(),
        })?;
    for (name, value) in &point {
        scenario.set(name, value)?;
    }
    scenario.validate()?;
    limits::check_run(&scenario, Allow::python(allow_large))?;
    Ok(sweep::Case { point, scenario })
}

/// The command line's sweep CSV (header and one row per run) for the whole grid, run on
/// all cores unless `serial`.
pub fn sweep_csv(
    base_json: &str,
    specs: &[String],
    serial: bool,
    allow_large: bool,
    stop: &Stop,
) -> Result<String, Error> {
    let cases = admitted(base_json, specs, allow_large)?;
    let results = sweep::run_until(&cases, serial, stop);
    // An interrupted sweep is an interruption, not a table of failed runs.
    if stop.requested() {
        return Err(Error::Interrupted);
    }
    let mut out = Vec::new();
    sweep::write_csv(&mut out, &cases, &results).expect("writing to memory");
    Ok(String::from_utf8(out).expect("the CSV is UTF-8"))
}

/// The command line's sweep CSV for one point of the grid (header and its row): the unit
/// of work a Dask task runs. A failed run is a row with its error, as in the CLI.
pub fn sweep_case_csv(
    base_json: &str,
    point_json: &str,
    allow_large: bool,
    stop: &Stop,
) -> Result<String, Error> {
    let c = case(base_json, point_json, allow_large)?;
    let results = sweep::run_until(std::slice::from_ref(&c), true, stop);
    if stop.requested() {
        return Err(Error::Interrupted);
    }
    let mut out = Vec::new();
    sweep::write_csv(&mut out, std::slice::from_ref(&c), &results).expect("writing to memory");
    Ok(String::from_utf8(out).expect("the CSV is UTF-8"))
}
