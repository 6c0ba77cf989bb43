//! The command line: `simulate` runs a scenario; more subcommands (sweeps, studies, FMU
//! packaging) live beside it, one file each.

pub mod fmu;
pub mod simulate;
pub mod sweep;

use crate::scenario::Scenario;
use clap::{Parser, Subcommand};
use std::path::PathBuf;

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
    /// timeseries.csv and summary.json.
    Simulate {
        /// Scenario JSON file; every field optional.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Output folder.
        #[arg(long, default_value = "out")]
        out: PathBuf,
    },
    /// Package DrillString.fmu, or refresh the committed generated files.
    Fmu(fmu::FmuArgs),
    /// Run a grid of scenarios in parallel; one summary row per run in a CSV.
    Sweep(sweep::SweepArgs),
    /// Rerun one of paper 001's studies: table, figures and report.
    Study(sweep::StudyArgs),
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
        Command::Variables => {
            print!("{}", crate::variables::docs::markdown());
            0
        }
        Command::Simulate { scenario, out } => {
            let sc = match &scenario {
                Some(path) => Scenario::from_file(path),
                None => Ok(Scenario::default()),
            };
            let result = sc.and_then(|sc| simulate::run_to_dir(&sc, &out));
            match result {
                Ok(report) => {
                    println!("{}", simulate::display(&report));
                    println!(
                        "wrote {} and {}",
                        out.join("timeseries.csv").display(),
                        out.join("summary.json").display()
                    );
                    0
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    2
                }
            }
        }
    }
}
