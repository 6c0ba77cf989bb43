//! `drillsim sweep` and `drillsim study`: the command-line glue of [`crate::study`].

use crate::scenario::Scenario;
use crate::study::{deviated, interbedded, regimes, sweep, work_precision};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// Flags of `drillsim sweep`.
#[derive(Args, Debug)]
pub struct SweepArgs {
    /// Base scenario JSON file (default: the built-in default scenario).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// A varied name: `name=start:stop:count` or `name=v1,v2,...`; repeat for a grid
    /// (each name once).
    #[arg(long, required = true)]
    pub vary: Vec<String>,
    /// The CSV to write, one summary row per run.
    #[arg(long, default_value = "out/sweep.csv")]
    pub out: PathBuf,
    /// One run at a time (default: all cores).
    #[arg(long)]
    pub serial: bool,
    /// Runs at a time, `-j N` (default: all cores; 1 is `--serial`).
    #[arg(short = 'j', long, value_name = "N", conflicts_with = "serial")]
    pub jobs: Option<usize>,
    /// Lifts the limits on grid points (1e4, 1e6 with this flag: every case is held in
    /// memory), output points and steps per run, and steps per sweep (1e11).
    #[arg(long)]
    pub allow_large: bool,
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
    /// Error of the measures against CPU time over `solver.step` (docs/performance.md).
    WorkPrecision,
    /// The deviated, interbedded and regime studies at 1 and 20 pipe elements (docs/model.md 12).
    Distributed,
    /// Bit runs to a dull wear flat: ROP and footage of the DR against the BM per field
    /// (paper 001 Figs. 3-4; docs/model.md 14).
    Footage,
    /// Stick-slip severity over rpm under the ideal, a stiff and a soft top drive, BM and
    /// DR, at 1 and 20 pipe elements (docs/model.md 15).
    Topdrive,
    /// A surveyed well with friction along the pipe (default: docs/well/well.json):
    /// torque and drag off bottom, drilling over weight x rpm against the vertical twin,
    /// the start-up off bottom (docs/model.md 17).
    Well,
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
    /// `regimes` only: hookloads `start:stop:count`, N or with a unit (kN, klbf, ...;
    /// default 340e3:460e3:9).
    #[arg(long, allow_hyphen_values = true)]
    pub hookload: Option<String>,
    /// `regimes` only: weights on bit `start:stop:count`, N or with a unit, in place of
    /// `--hookload` (the grid of `drillsim map`).
    #[arg(long, conflicts_with = "hookload", allow_hyphen_values = true)]
    pub wob: Option<String>,
    /// `regimes` only: top-drive speeds `start:stop:count`, rpm (default 40:200:9; `--rpm`
    /// as `drillsim map` spells it).
    #[arg(long, visible_alias = "rpm", allow_hyphen_values = true)]
    pub speed_rpm: Option<String>,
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

/// How many values `spec` (`name=start:stop:count` or `name=v1,v2,...`) lists, counted
/// from the text before anything is built (`None`: a malformed count, which
/// [`sweep::Vary::parse`] then words).
fn value_count(spec: &str) -> Option<u64> {
    let (_, rest) = spec.split_once('=')?;
    let parts: Vec<&str> = rest.split(':').collect();
    match parts.len() {
        3 => parts[2].trim().parse().ok(),
        1 => Some(rest.split(',').count() as u64),
        _ => None,
    }
}

fn flag_err(flag: &str, e: crate::Error) -> crate::Error {
    match e {
        crate::Error::Scenario { message, .. } => crate::Error::Flag {
            flag: flag.to_string(),
            message,
        },
        other => other,
    }
}

/// The varied names of `specs`, checked before anything runs: known names (with the
/// closest one suggested), each named once, and a grid within the limits.
pub fn parse_varies(
    specs: &[String],
    allow: crate::limits::Allow,
) -> Result<Vec<sweep::Vary>, crate::Error> {
    let mut names: Vec<&str> = Vec::new();
    let mut counts = Vec::new();
    for spec in specs {
        let flag = || format!("--vary {spec}");
        let name = spec
            .split_once('=')
            .map_or(spec.as_str(), |(n, _)| n)
            .trim();
        if !crate::scenario::is_settable(name) {
            let hint = crate::suggest::did_you_mean(
                name,
                crate::variables::VARIABLES
                    .iter()
                    .map(|v| v.name)
                    .chain([crate::scenario::WOB]),
            );
            return Err(crate::Error::Flag {
                flag: flag(),
                message: format!("unknown name `{name}`{hint}"),
            });
        }
        if names.contains(&name) {
            return Err(crate::Error::Flag {
                flag: flag(),
                message: format!("`{name}` is varied twice: give all its values in one --vary"),
            });
        }
        names.push(name);
        counts.push(value_count(spec).unwrap_or(1));
    }
    crate::limits::check_grid(&counts, allow, "sweep points")?;
    specs
        .iter()
        .map(|s| sweep::Vary::parse(s).map_err(|e| flag_err(&format!("--vary {s}"), e)))
        .collect()
}

/// The cases of a sweep of `specs` over `base`, admitted by the library's limits
/// ([`crate::limits`]): the grid counted from the specs' text before a value is built,
/// each run's rows and steps, the sweep's total steps. What every face runs a sweep
/// through (the command line's `sweep`, the Python package's `sweep`).
pub fn admit_sweep(
    base: &Scenario,
    specs: &[String],
    allow: crate::limits::Allow,
) -> Result<(Vec<sweep::Vary>, Vec<sweep::Case>), crate::Error> {
    let varies = parse_varies(specs, allow)?;
    let cases = sweep::expand(base, &varies)?;
    for c in &cases {
        crate::limits::check_run(&c.scenario, allow)?;
    }
    crate::limits::check_sweep_work(cases.iter().map(|c| &c.scenario), allow)?;
    Ok((varies, cases))
}

/// The units sidecar of a sweep CSV: `sweep.csv` -> `sweep.units.json`.
pub fn units_path(csv: &std::path::Path) -> PathBuf {
    csv.with_extension("units.json")
}

/// Runs `drillsim sweep`.
pub fn run_sweep(args: SweepArgs) -> Result<String, crate::Error> {
    use super::output::{commit, Staged};
    use crate::error::io_err;
    let allow = crate::limits::Allow::cli(args.allow_large);
    let (varies, cases) = admit_sweep(&base(&args.scenario)?, &args.vary, allow)?;
    // The output is checked, and its temporary file opened, before the first run.
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    }
    let mut csv = Staged::create(&args.out)?;
    let mut units = Staged::create(&units_path(&args.out))?;
    let results = match args.jobs {
        Some(0) => {
            return Err(crate::Error::Flag {
                flag: "-j 0".into(),
                message: "needs at least one run at a time".into(),
            })
        }
        Some(1) => sweep::run(&cases, true),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| crate::Error::Flag {
                flag: format!("-j {n}"),
                message: e.to_string(),
            })?
            .install(|| sweep::run(&cases, false)),
        None => sweep::run(&cases, args.serial),
    };
    sweep::write_csv(csv.writer(), &cases, &results).map_err(|e| csv.err(e))?;
    let unit_map: serde_json::Map<String, serde_json::Value> = varies
        .iter()
        .filter_map(|v| crate::variables::by_name(&v.name))
        .map(|v| (v.name.to_string(), super::simulate::unit_of(v).into()))
        .chain(
            varies
                .iter()
                .filter(|v| v.name == crate::scenario::WOB)
                .map(|v| (v.name.clone(), "N".into())),
        )
        .chain(
            sweep::COLUMNS
                .iter()
                .filter_map(|c| super::summary::summary_unit(c).map(|u| (c.to_string(), u.into()))),
        )
        .collect();
    let text = serde_json::to_string_pretty(&unit_map).expect("plain data") + "\n";
    std::io::Write::write_all(units.writer(), text.as_bytes()).map_err(|e| units.err(e))?;
    commit(vec![csv, units])?;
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
    let grid = [
        ("--hookload", &args.hookload),
        ("--wob", &args.wob),
        ("--speed-rpm", &args.speed_rpm),
    ];
    if !matches!(args.name, StudyName::Regimes) {
        if let Some((flag, _)) = grid.iter().find(|(_, v)| v.is_some()) {
            return Err(crate::Error::Flag {
                flag: flag.to_string(),
                message: "only `study regimes` takes a grid; the other studies fix their own"
                    .into(),
            });
        }
    }
    let mut regimes = crate::study::regimes::RegimeSpec::default();
    if args.hookload.is_some() || args.wob.is_some() {
        let default = "340e3:460e3:9".to_string();
        let h = args.hookload.as_ref().unwrap_or(&default);
        regimes.hookloads = super::stability::hookloads_of(&sc, h, args.wob.as_deref())?;
    }
    if let Some(s) = &args.speed_rpm {
        regimes.speeds = super::stability::range_in("speed-rpm", s, super::stability::RPM_UNIT)?
            .into_iter()
            .map(|w| w * std::f64::consts::PI / 30.0)
            .collect();
    }
    let counts = [regimes.hookloads.len() as u64, regimes.speeds.len() as u64];
    crate::limits::check_grid(
        &counts,
        crate::limits::Allow::cli(false),
        "regime map points",
    )?;
    if let Some(profile) = args.profile {
        sc.params.bit.profile = profile as i32;
    }
    let (dir, name) = match args.name {
        StudyName::Deviated => ("out/study-deviated", "deviated"),
        StudyName::Interbedded => ("out/study-interbedded", "interbedded"),
        StudyName::Regimes => ("out/study-regimes", "regimes"),
        StudyName::WorkPrecision => ("out/study-work-precision", "work-precision"),
        StudyName::Distributed => ("out/study-distributed", "distributed"),
        StudyName::Footage => ("out/study-footage", "footage"),
        StudyName::Topdrive => ("out/study-topdrive", "topdrive"),
        StudyName::Well => ("out/study-well", "well"),
    };
    let out = args.out.unwrap_or_else(|| PathBuf::from(dir));
    let report = match args.name {
        StudyName::Deviated => deviated::run(&sc, &out, args.serial)?,
        StudyName::Interbedded => interbedded::run(&sc, &out, args.serial)?,
        StudyName::Regimes => regimes::run(&sc, &out, args.serial, &regimes)?,
        StudyName::WorkPrecision => work_precision::report::run(&sc, &out, args.serial)?,
        StudyName::Distributed => crate::study::distributed::run(&sc, &out, args.serial)?,
        StudyName::Footage => crate::study::footage::run(&sc, &out, args.serial)?,
        StudyName::Topdrive => crate::study::topdrive::run(&sc, &out, args.serial)?,
        StudyName::Well => {
            // Its own well unless a scenario is given.
            let well = match &args.scenario {
                Some(_) => sc,
                None => crate::study::well::default_scenario()?,
            };
            crate::study::well::run(&well, &out, args.serial)?
        }
    };
    let first = report
        .lines()
        .filter(|l| l.starts_with("- "))
        .take(8)
        .collect::<Vec<_>>()
        .join("\n");
    let file = match args.name {
        StudyName::WorkPrecision => "performance.md",
        _ => "report.md",
    };
    Ok(format!(
        "{name} study written to {}/{file}\n{first}",
        out.display()
    ))
}
