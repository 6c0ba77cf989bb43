//! The command line: `simulate` runs a scenario; more subcommands (sweeps, studies, FMU
//! packaging, plots) live beside it, one file each, with the pieces they share (safe
//! output files, run-size limits, input files, the summary).

pub mod csv_writer;
pub mod fmu;
pub mod input_file;
pub mod limits;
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
names (`time`, the inputs `hookload` and `topdrive.speed`, then the outputs such as \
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
    /// Print every variable (unit, default, range, description) as a Markdown table.
    Variables,
}

fn report(result: Result<String, crate::Error>) -> i32 {
    match result {
        Ok(text) => {
            println!("{text}");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            2
        }
    }
}

/// Runs the command line; returns the process exit code.
pub fn main() -> i32 {
    let cli = Cli::parse();
    match cli.command {
        Command::Fmu(args) => fmu::run(args),
        Command::Sweep(args) => report(sweep::run_sweep(args)),
        Command::Study(args) => report(sweep::run_study(args)),
        Command::Simulate(args) => report(simulate::run(&args)),
        Command::Plot(args) => report(plot::run(&args)),
        Command::Stability(args) => report(stability::run(args)),
        Command::Variables => {
            print!("{}", crate::variables::docs::markdown());
            0
        }
    }
}
