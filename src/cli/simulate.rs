//! `drillsim simulate`: one scenario (a file, the built-in default, or either with flags
//! on top), run through the library's driver, written as `timeseries.csv` (formatted
//! and written on a second thread as the run goes: `csv_writer`),
//! `timeseries.units.json` and `summary.json`, all three replaced only when the run
//! succeeded.

pub use super::csv_writer::Column;
use super::csv_writer::{Row, RowWriter, Sink};
use super::input_file::{self, InputInterpolation};
use super::output::{self, Staged};
use super::summary::summary_json;
use crate::driver::{run_with, RunReport};
use crate::error::{io_err, Error};
use crate::model::pipe::check_chain_step;
use crate::scenario::Scenario;
use crate::sim::Simulation;
use crate::variables::{self, Access, InputId, Variable};
use clap::Args;
use serde_json::Value;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Flags of `drillsim simulate`.
#[derive(Args, Debug, Default, Clone)]
pub struct SimulateArgs {
    /// Scenario JSON file (at most 16 MiB); every field optional (default: the built-in
    /// scenario, 60 s of the DR model at 420 kN and 80 rpm).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Sets a parameter, or an input to a constant, by its FMI name: `name=value`, the
    /// value as in a scenario file (`420e3`, `false`, a formation's JSON). Repeatable;
    /// applied in order after the scenario file.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Simulated duration, s (replaces the scenario's). `--stop-time` is fmpy's and
    /// fmusim's name for it.
    #[arg(
        long,
        visible_alias = "stop-time",
        value_name = "SECONDS",
        allow_negative_numbers = true
    )]
    pub duration: Option<f64>,
    /// fmpy's and fmusim's start time: 0 only (a run starts on its stationary state at
    /// t = 0; use a scenario's window to measure later).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub start_time: Option<f64>,
    /// `--start-value NAME VALUE`: fmpy's and fmusim's spelling of `--set NAME=VALUE`.
    /// Repeatable; applied after the `--set`s.
    #[arg(long, num_args = 2, value_names = ["NAME", "VALUE"], action = clap::ArgAction::Append)]
    pub start_value: Vec<String>,
    /// Also writes timeseries.csv to this file, or to standard output for `-` (the
    /// summary then goes to standard error): fmpy's and fmusim's `--output-file`.
    #[arg(long, value_name = "CSV")]
    pub output_file: Option<PathBuf>,
    /// Interval between output rows, s (replaces the scenario's).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub output_interval: Option<f64>,
    /// Inputs from a CSV file: a `time` column (s) and any of the input columns
    /// `hookload` (N), `topdrive.speed` (rad/s), `topdrive.torque` (N m), as fmpy and
    /// fmusim take; they replace the scenario's.
    #[arg(long, value_name = "CSV")]
    pub input_file: Option<PathBuf>,
    /// How --input-file's rows are read between their times: `sampled` (fmpy's: linear
    /// between rows, sampled at each output point and held over the step), `linear` (as
    /// a scenario's tables) or `hold` (each row's value until the next row).
    #[arg(long, value_enum, default_value_t = InputInterpolation::Sampled)]
    pub input_interpolation: InputInterpolation,
    /// The columns of timeseries.csv after `time`, comma-separated FMI names (default:
    /// the inputs, then every output). `--output-variables` is fmpy's name for it.
    #[arg(
        long,
        visible_alias = "output-variables",
        value_delimiter = ',',
        value_name = "NAMES"
    )]
    pub outputs: Vec<String>,
    /// Lifts the limits on output rows (2e6) and internal steps (2e9).
    #[arg(long)]
    pub allow_large: bool,
    /// Prints the run's progress to stderr every few seconds (simulated time, drilled
    /// length, wear flat): for long bit runs.
    #[arg(long)]
    pub progress: bool,
    /// The time series' file: `csv` (timeseries.csv) or `arrow` (timeseries.arrow, an
    /// Arrow IPC file of the same columns as numbers, for large runs: pyarrow, polars,
    /// `pandas.read_feather`).
    #[arg(long, value_enum, default_value_t = SeriesFormat::Csv)]
    pub format: SeriesFormat,
}

/// The time series' file format (`--format`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SeriesFormat {
    /// `timeseries.csv`: text, shortest round-trip digits.
    #[default]
    Csv,
    /// `timeseries.arrow`: an Arrow IPC file (Feather version 2) of `Float64` columns.
    Arrow,
}

impl SeriesFormat {
    /// The file's name in the output folder.
    pub fn file_name(self) -> &'static str {
        match self {
            SeriesFormat::Csv => TIMESERIES,
            SeriesFormat::Arrow => TIMESERIES_ARROW,
        }
    }
}

/// The last flag that set the scenario field `field` (`parameters.` and the name for a
/// parameter); `--duration` answers for the fields checked against the duration.
fn flag_for(args: &SimulateArgs, field: &str) -> Option<String> {
    let named = args.set.iter().rev().find(|spec| {
        let name = spec
            .split_once('=')
            .map_or(spec.as_str(), |(n, _)| n)
            .trim();
        field == name
            || ["parameters.", "inputs."].iter().any(|prefix| {
                field.strip_prefix(prefix).is_some_and(|f| {
                    f == name
                        || f.starts_with(&format!("{name}["))
                        || f.starts_with(&format!("{name}."))
                })
            })
    });
    if let Some(spec) = named {
        return Some(format!("--set {spec}"));
    }
    let interval = args
        .output_interval
        .map(|h| format!("--output-interval {h}"));
    let duration = args.duration.map(|d| format!("--duration {d}"));
    match field {
        "duration" => duration,
        "output_interval" => interval.or(duration),
        "window" => duration,
        _ => None,
    }
}

fn flag_err(flag: &str, e: Error) -> Error {
    match e {
        Error::Scenario { message, .. } => Error::Flag {
            flag: flag.to_string(),
            message,
        },
        other => other,
    }
}

/// Parses the value of `--set name=value`: JSON (number, Boolean, object), else text.
pub fn set_value(text: &str) -> Value {
    // Strict: a formation with a repeated key stays text, which the formation's own
    // parser then refuses naming the key.
    crate::json::parse(text.trim()).unwrap_or_else(|_| Value::String(text.to_string()))
}

/// `--set name=value` as the trimmed name and its JSON value ([`set_value`]); a spec
/// without `=` is refused naming the flag. Every command that takes `--set` reads it here.
pub fn parse_set(spec: &str) -> Result<(&str, Value), Error> {
    let (name, value) = spec.split_once('=').ok_or_else(|| Error::Flag {
        flag: format!("--set {spec}"),
        message: "must be name=value".into(),
    })?;
    Ok((name.trim(), set_value(value)))
}

/// The scenario of the flags: the file or the default, then `--set`, `--duration`,
/// `--output-interval`, checked together (so that the flags' order does not matter, e.g.
/// for `string.elements` against `solver.step`), then the limits, then `--input-file`. An
/// error names the flag that set the failing field, and the field (a scenario file's own
/// mistakes name its field).
pub fn scenario_of(args: &SimulateArgs) -> Result<Scenario, Error> {
    let mut sc = match &args.scenario {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::default(),
    };
    for spec in &args.set {
        let (name, value) = parse_set(spec)?;
        sc.set(name, &value)
            .map_err(|e| flag_err(&format!("--set {spec}"), e))?;
    }
    if let Some(d) = args.duration {
        sc.duration = d;
    }
    if let Some(h) = args.output_interval {
        sc.output_interval = h;
    }
    sc.validate().map_err(|e| match e {
        Error::Scenario { field, message } => match flag_for(args, &field) {
            Some(flag) => Error::Flag {
                flag,
                message: format!("`{field}` {message}"),
            },
            None => Error::Scenario { field, message },
        },
        other => other,
    })?;
    // The chain's scheme and step limit, a simulation's check, here so that it names the flag.
    check_chain_step(&sc.params).map_err(|e| match e {
        Error::InvalidParameter {
            name,
            value,
            reason,
        } => {
            let field = format!("parameters.{name}");
            let flag = flag_for(args, &field).or_else(|| flag_for(args, "parameters.solver.step"));
            match flag {
                Some(flag) => Error::Flag {
                    flag,
                    message: format!("`{field}` {value}: {reason}"),
                },
                None => Error::InvalidParameter {
                    name,
                    value,
                    reason,
                },
            }
        }
        other => other,
    })?;
    crate::limits::check_run(&sc, crate::limits::Allow::cli(args.allow_large))?;
    if let Some(path) = &args.input_file {
        input_file::apply(path, args.input_interpolation, &mut sc)?;
        sc.validate()
            .map_err(|e| flag_err(&format!("--input-file {}", path.display()), e))?;
    }
    Ok(sc)
}

fn column(v: &'static Variable) -> Option<Column> {
    match v.access {
        Access::Input(id, _) => Some(Column::Input(id, v)),
        Access::RealOut(_) | Access::IntOut(_) | Access::BoolOut(_) => Some(Column::Output(v)),
        _ => None,
    }
}

/// The columns `names` (every input and output when empty); unknown names and names that
/// are parameters are refused with the closest input or output name.
pub fn columns(names: &[String]) -> Result<Vec<Column>, Error> {
    if names.is_empty() {
        return Ok(variables::VARIABLES.iter().filter_map(column).collect());
    }
    let mut out: Vec<Column> = Vec::new();
    for name in names.iter().map(|n| n.trim()) {
        let flag = || format!("--outputs {}", names.join(","));
        let v = variables::by_name(name).and_then(column).ok_or_else(|| {
            let candidates = variables::VARIABLES
                .iter()
                .filter(|v| column(v).is_some())
                .map(|v| v.name);
            let what = if variables::by_name(name).is_some() {
                "is a parameter, not an input or output"
            } else {
                "is not an input or output"
            };
            Error::Flag {
                flag: flag(),
                message: format!(
                    "`{name}` {what}{}",
                    crate::suggest::did_you_mean(name, candidates)
                ),
            }
        })?;
        if out.iter().any(|c| c.variable().name == name) {
            return Err(Error::Flag {
                flag: flag(),
                message: format!("`{name}` is named twice"),
            });
        }
        out.push(v);
    }
    Ok(out)
}

/// The SI unit of a variable as written in the units sidecar (`1` for none).
pub fn unit_of(v: &Variable) -> &'static str {
    if v.unit.is_empty() {
        "1"
    } else {
        v.unit
    }
}

/// The file names written into the output folder.
pub const TIMESERIES: &str = "timeseries.csv";
/// The time series as an Arrow IPC file (`--format arrow`).
pub const TIMESERIES_ARROW: &str = "timeseries.arrow";
/// The units sidecar of [`TIMESERIES`]: `{column: SI unit}`.
pub const TIMESERIES_UNITS: &str = "timeseries.units.json";
/// The summary.
pub const SUMMARY: &str = "summary.json";
/// The pipe's profiles along the hole, when the scenario asks for them (`profiles`), with
/// its units sidecar `profiles.units.json`.
pub const PROFILES: &str = "profiles.csv";

/// Runs `scenario` and writes `timeseries.csv` (the chosen columns), its units sidecar and
/// `summary.json` into `out`; the previous files are replaced only on success.
pub fn run_to_dir(scenario: &Scenario, out: &Path, columns: &[Column]) -> Result<RunReport, Error> {
    run_to_dir_with(scenario, out, columns, false, SeriesFormat::Csv)
}

/// How often `--progress` prints, s of wall time.
const PROGRESS_SECONDS: f64 = 5.0;

/// [`run_to_dir`], printing the run's progress to stderr when `progress` is set.
pub fn run_to_dir_with(
    scenario: &Scenario,
    out: &Path,
    columns: &[Column],
    progress: bool,
    format: SeriesFormat,
) -> Result<RunReport, Error> {
    std::fs::create_dir_all(out).map_err(|e| io_err(out, e))?;
    // All three are opened (and their targets checked) before the run starts.
    let mut series = Staged::create(&out.join(format.file_name()))?;
    let mut units = Staged::create(&out.join(TIMESERIES_UNITS))?;
    let mut summary = Staged::create(&out.join(SUMMARY))?;
    let sink = match format {
        SeriesFormat::Csv => {
            let header = std::iter::once("time")
                .chain(columns.iter().map(|c| c.variable().name))
                .collect::<Vec<_>>()
                .join(",");
            writeln!(series.writer(), "{header}").map_err(|e| io_err(out, e))?;
            Sink::Csv
        }
        SeriesFormat::Arrow => Sink::Arrow(super::arrow_writer::schema(columns, |c| {
            unit_of(c.variable())
        })),
    };
    // The rows are formatted and written on a second thread (csv_writer).
    let mut rows = RowWriter::start(series, columns, sink)?;
    let started = std::time::Instant::now();
    let mut next_print = PROGRESS_SECONDS;
    let mut start_depth = None;
    let report = run_with(scenario, |t, sim| {
        let depth0 = *start_depth.get_or_insert(sim.outputs().bit_depth);
        if progress && started.elapsed().as_secs_f64() >= next_print {
            next_print += PROGRESS_SECONDS;
            eprintln!(
                "t = {:.0} of {:.0} s ({:.1} %), drilled {:.2} m, wear flat {:.3} mm, {:.0} s wall",
                t,
                scenario.duration,
                100.0 * t / scenario.duration,
                sim.outputs().bit_depth - depth0,
                sim.state().wearflat * 1e3,
                started.elapsed().as_secs_f64()
            );
        }
        rows.push(row_of(t, sim))
    })?;
    let series = rows.finish()?;
    let unit_map: serde_json::Map<String, Value> =
        std::iter::once(("time".to_string(), "s".into()))
            .chain(
                columns
                    .iter()
                    .map(|c| (c.variable().name.to_string(), unit_of(c.variable()).into())),
            )
            .collect();
    write_json(&mut units, &unit_map)?;
    write_json(&mut summary, &summary_json(&report))?;
    let mut staged = vec![series, units, summary];
    let profiles = out.join(PROFILES);
    if !report.profiles.is_empty() {
        staged.extend(profile_files(&profiles, &report)?);
    }
    output::commit(staged)?;
    // A folder's files describe one run: an earlier run's profiles and the other format's
    // time series go, once the run's own files are in (a failed run leaves the previous
    // ones intact).
    let mut stale = vec![out.join(TIMESERIES), out.join(TIMESERIES_ARROW)];
    stale.retain(|p| p.file_name().is_some_and(|n| n != format.file_name()));
    if report.profiles.is_empty() {
        stale.extend([profiles.clone(), profiles.with_extension("units.json")]);
    }
    for old in stale {
        if old.is_file() {
            std::fs::remove_file(&old).map_err(|e| io_err(&old, e))?;
        }
    }
    Ok(report)
}

/// `profiles.csv` and its units sidecar, staged.
fn profile_files(path: &Path, report: &RunReport) -> Result<[Staged; 2], Error> {
    let mut csv = Staged::create(path)?;
    let mut units = Staged::create(&path.with_extension("units.json"))?;
    let header: Vec<&str> = crate::sim::PROFILE_COLUMNS.iter().map(|c| c.0).collect();
    let rows: Vec<Vec<String>> = crate::sim::profile_rows(&report.profiles)
        .iter()
        .map(|r| r.iter().map(|x| x.to_string()).collect())
        .collect();
    let text = crate::tables::csv(&header, &rows);
    csv.writer()
        .write_all(text.as_bytes())
        .map_err(|e| csv.err(e))?;
    let unit_map: serde_json::Map<String, Value> = crate::sim::PROFILE_COLUMNS
        .iter()
        .map(|(c, u)| (c.to_string(), Value::from(*u)))
        .collect();
    write_json(&mut units, &unit_map)?;
    Ok([csv, units])
}

/// Writes `value` into a staged file as pretty JSON with a final newline.
fn write_json(file: &mut Staged, value: &impl serde::Serialize) -> Result<(), Error> {
    let text = serde_json::to_string_pretty(value).expect("plain data") + "\n";
    file.writer()
        .write_all(text.as_bytes())
        .map_err(|e| file.err(e))
}

/// The numbers of the row at time `t`: the inputs as the model saw them, the outputs.
#[inline]
fn row_of(t: f64, sim: &Simulation) -> Row {
    Row {
        time: t,
        inputs: InputId::ALL.map(|id| sim.input(id).at(t)),
        outputs: *sim.outputs(),
    }
}

/// Runs `drillsim simulate`: the report's text for the terminal.
pub fn run(args: &SimulateArgs) -> Result<String, Error> {
    if let Some(t) = args.start_time.filter(|&t| t != 0.0) {
        return Err(Error::Flag {
            flag: format!("--start-time {t}"),
            message: "a run starts at t = 0 on its stationary state; measure later with a scenario's window".into(),
        });
    }
    // fmpy's start values are --set's, after them.
    let mut args = args.clone();
    for pair in args.start_value.chunks(2) {
        args.set.push(format!("{}={}", pair[0], pair[1]));
    }
    let args = &args;
    let sc = scenario_of(args)?;
    let cols = columns(&args.outputs)?;
    if args.output_file.is_some() && args.format != SeriesFormat::Csv {
        return Err(Error::Flag {
            flag: "--output-file".into(),
            message: "copies timeseries.csv: it needs --format csv".into(),
        });
    }
    let report = run_to_dir_with(&sc, &args.out, &cols, args.progress, args.format)?;
    let mut text = format!(
        "{}\nwrote {}, {} and {}",
        super::summary::display(&report),
        args.out.join(args.format.file_name()).display(),
        args.out.join(TIMESERIES_UNITS).display(),
        args.out.join(SUMMARY).display()
    );
    if !report.profiles.is_empty() {
        let n = report.profiles.len();
        let what = if n == 1 { "profile" } else { "profiles" };
        text += &format!(", and {} ({n} {what})", args.out.join(PROFILES).display());
    }
    let Some(file) = &args.output_file else {
        return Ok(text);
    };
    let written = args.out.join(TIMESERIES);
    if file.as_os_str() == "-" {
        // The CSV on standard output, the summary on standard error.
        let csv = std::fs::read_to_string(&written).map_err(|e| io_err(&written, e))?;
        super::print(&csv)?;
        eprintln!("{text}");
        return Ok(String::new());
    }
    std::fs::copy(&written, file).map_err(|e| io_err(file, e))?;
    Ok(format!("{text}\nwrote {}", file.display()))
}
