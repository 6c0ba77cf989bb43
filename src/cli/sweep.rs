//! `drillsim sweep` and `drillsim study`: the command-line glue of [`crate::study`].

use crate::scenario::Scenario;
use crate::study::{deviated, interbedded, regimes, sweep};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// Flags of `drillsim sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Base scenario JSON file (default: the built-in default scenario).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// A varied name: `name=start:stop:count` or `name=v1,v2,...`; repeat for a grid.
    #[arg(long, required = true)]
    pub vary: Vec<String>,
    /// The CSV to write, one summary row per run.
    #[arg(long, default_value = "out/sweep.csv")]
    pub out: PathBuf,
    /// One run at a time (default: all cores).
    #[arg(long)]
    pub serial: bool,
}

/// The studies.
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum StudyName {
    /// Paper 001 Figs. 9-10.
    Deviated,
    /// Paper 001 Figs. 11-15.
    Interbedded,
    /// Regime maps over hookload x speed, BM and DR, beside the linear boundary.
    Regimes,
}

/// Flags of `drillsim study`.
#[derive(Args, Debug)]
pub struct StudyArgs {
    /// Which study.
    pub name: StudyName,
    /// Base scenario JSON file (default: the built-in defaults).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Output folder (default: out/study-NAME).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// One run at a time (default: all cores).
    #[arg(long)]
    pub serial: bool,
    /// Bit profile for the runs (default: the base scenario's `bit.profile`).
    #[arg(long)]
    pub profile: Option<StudyProfile>,
}

/// The bit profiles `--profile` offers (`bit.profile` 0, 1, 2).
#[derive(ValueEnum, Clone, Copy, Debug)]
pub enum StudyProfile {
    /// Flat: the whole blade crosses a layer boundary at once.
    Flat,
    /// Cone `f = rho`.
    Cone,
    /// Parabola `f = rho^2`.
    Parabola,
}

fn base(path: &Option<PathBuf>) -> Result<Scenario, crate::Error> {
    path.as_ref()
        .map_or(Ok(Scenario::default()), |p| Scenario::from_file(p))
}

/// Runs `drillsim sweep`.
pub fn run_sweep(args: SweepArgs) -> Result<String, crate::Error> {
    let varies = args
        .vary
        .iter()
        .map(|s| sweep::Vary::parse(s))
        .collect::<Result<Vec<_>, _>>()?;
    let cases = sweep::expand(&base(&args.scenario)?, &varies)?;
    let results = sweep::run(&cases, args.serial);
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| crate::study::io(dir, e))?;
    }
    let mut file = std::fs::File::create(&args.out).map_err(|e| crate::study::io(&args.out, e))?;
    sweep::write_csv(&mut file, &cases, &results).map_err(|e| crate::study::io(&args.out, e))?;
    let failed = results.iter().filter(|r| r.is_err()).count();
    Ok(format!(
        "{} runs ({failed} failed) written to {}",
        cases.len(),
        args.out.display()
    ))
}

/// Runs `drillsim study`.
pub fn run_study(args: StudyArgs) -> Result<String, crate::Error> {
    let mut sc = base(&args.scenario)?;
    if let Some(profile) = args.profile {
        sc.params.bit.profile = profile as i32;
    }
    let (dir, name) = match args.name {
        StudyName::Deviated => ("out/study-deviated", "deviated"),
        StudyName::Interbedded => ("out/study-interbedded", "interbedded"),
        StudyName::Regimes => ("out/study-regimes", "regimes"),
    };
    let out = args.out.unwrap_or_else(|| PathBuf::from(dir));
    let report = match args.name {
        StudyName::Deviated => deviated::run(&sc, &out, args.serial)?,
        StudyName::Interbedded => interbedded::run(&sc, &out, args.serial)?,
        StudyName::Regimes => regimes::run(&sc, &out, args.serial, &Default::default())?,
    };
    let first = report
        .lines()
        .filter(|l| l.starts_with("- "))
        .take(8)
        .collect::<Vec<_>>()
        .join("\n");
    Ok(format!(
        "{name} study written to {}/report.md\n{first}",
        out.display()
    ))
}
