//! The command line: `simulate` runs a scenario; more subcommands (sweeps, studies, FMU
//! packaging, plots) live beside it, one file each, with the pieces they share (safe
//! output files, input files, the summary); the limits they check are the library's
//! ([`crate::limits`]).

pub mod arrow_writer;
pub mod bha;
pub mod csv_writer;
pub mod fmu;
pub mod input_file;
pub mod map;
pub mod output;
pub mod plot;
pub mod simulate;
pub mod stability;
pub mod summary;
pub mod sweep;
pub mod time_series;

use clap::{Parser, Subcommand};

/// The naming scheme, in the help of every subcommand that writes results.
const NAMING: &str = "Names and units: the columns of timeseries.csv are the FMI variable \
names (`time`, the inputs `hookload`, `topdrive.speed` and `topdrive.torque`, then the \
outputs such as \
`bit.rop`), in SI units, listed per column in timeseries.units.json. summary.json and the \
sweep CSV name the measures in snake_case (`avg_rop`, `mean_wob`, ...), in SI units, listed \
in summary.json's `units` object and the sweep's .units.json. (numpy: \
genfromtxt(..., names=True, deletechars='') keeps the dots; pandas.read_csv keeps them.)";

/// Drill-string dynamics: benchmark and downhole-regulator models.
#[derive(Parser, Debug)]
#[command(name = "drillsim", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Run a scenario (the built-in default without --scenario) and write
    /// timeseries.csv, timeseries.units.json and summary.json.
    #[command(after_help = NAMING)]
    Simulate(simulate::SimulateArgs),
    /// Package DrillString.fmu, or refresh the committed generated files.
    Fmu(fmu::FmuArgs),
    /// Run a grid of scenarios in parallel; one summary row per run in a CSV.
    #[command(after_help = NAMING)]
    Sweep(sweep::SweepArgs),
    /// Rerun one of paper 001's studies: table, figures and report.
    Study(sweep::StudyArgs),
    /// Plot a run's time series (chosen columns, units on the axes) or a sweep's measure
    /// against a varied name, as PNG and SVG.
    Plot(plot::PlotArgs),
    /// Linear stability map of BM and DR over hookload x speed: CSV, figures, report.
    Stability(stability::StabilityArgs),
    /// Print every variable (unit, default, range, description) as a Markdown table, CSV
    /// or JSON.
    Variables(VariablesArgs),
    /// Regime map over weight on bit x top-drive speed for a scenario (a BHA of its
    /// own): BM and DR settled and classified, severity, ROP, MSE, DR/BM ratios, the
    /// linear boundary; a table, labelled heatmaps and a report.
    Map(map::MapArgs),
    /// Print the parameters a scenario's `bha` section derives from the dimensions (for
    /// an FMU's start values, or to read them).
    Bha(bha::BhaArgs),
}

/// Flags of `drillsim variables`.
#[derive(clap::Args, Debug)]
pub struct VariablesArgs {
    /// `markdown` (the table of docs/variables.md), `csv` or `json`.
    #[arg(long, value_enum, default_value_t = TableFormat::Markdown)]
    pub format: TableFormat,
}

/// How `drillsim variables` prints the table.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum TableFormat {
    /// The Markdown table.
    Markdown,
    /// Comma-separated, a header row.
    Csv,
    /// An array of objects.
    Json,
}

/// Writes `text` to standard output: a closed pipe or a full disk is an error, not the
/// panic of `println!`.
pub fn print(text: &str) -> Result<(), crate::Error> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| crate::error::io_err(std::path::Path::new("standard output"), e))
}

/// Writes an error to standard error; if that fails too there is nobody left to tell.
pub fn complain(e: &dyn std::fmt::Display) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr().lock(), "error: {e}");
}

fn report(result: Result<String, crate::Error>) -> i32 {
    // Nothing to print (the output went to standard output already): no empty line.
    match result.and_then(|text| {
        if text.is_empty() {
            Ok(())
        } else {
            print(&format!("{text}\n"))
        }
    }) {
        Ok(()) => 0,
        Err(e) => {
            complain(&e);
            2
        }
    }
}

/// Runs the command line; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    output::clean_up_on_signals();
    match cli.command {
        Command::Fmu(args) => fmu::run(args),
        Command::Sweep(args) => report(sweep::run_sweep(args)),
        Command::Study(args) => report(sweep::run_study(args)),
        Command::Simulate(args) => report(simulate::run(&args)),
        Command::Plot(args) => report(plot::run(&args)),
        Command::Stability(args) => report(stability::run(args)),
        Command::Bha(args) => report(bha::run(&args)),
        Command::Map(args) => report(map::run(&args)),
        Command::Variables(args) => match print(&match args.format {
            TableFormat::Markdown => crate::variables::docs::markdown(),
            TableFormat::Csv => crate::variables::docs::csv(),
            TableFormat::Json => crate::variables::docs::json(),
        }) {
            Ok(()) => 0,
            Err(e) => {
                complain(&e);
                2
            }
        },
    }
}
