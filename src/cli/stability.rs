//! `drillsim stability`: the linear stability map (`docs/model.md` 13) of the BM and the DR
//! over hookload x top-drive speed: spectral abscissa, frequency of the rightmost pair,
//! verdict and leading mode per point, as a CSV (SI values, units in `<stem>.units.json`),
//! one colour map per model with the stability boundary, and a short generated report.

use crate::error::Error;
use crate::scenario::Scenario;
use crate::stability::map::{crossing_speed, MapPoint, MapSpec};
use crate::stability::{Discretization, Mode};
use crate::stability_maps::heatmap::{heatmap, Grid, Heatmap, Mark, Scale};
use crate::stability_maps::stability_map_until;
use crate::stability_maps::table::{cell, write_table};
use crate::study::io;
use clap::Args;
use std::path::{Path, PathBuf};

/// Flags of `drillsim stability`.
#[derive(Args, Debug)]
pub struct StabilityArgs {
    /// Base scenario JSON file (default: the built-in defaults); the map sets the model,
    /// the hookload and the speed itself.
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/stability")]
    pub out: PathBuf,
    /// Hookloads `start:stop:count`, N or with a unit (kN, lbf, klbf, tf).
    #[arg(long, default_value = "300e3:470e3:35", allow_hyphen_values = true)]
    pub hookload: String,
    /// Weights on bit `start:stop:count`, N or with a unit, in place of `--hookload`:
    /// each the hookload of the string's buoyed weight less it.
    #[arg(long, conflicts_with = "hookload", allow_hyphen_values = true)]
    pub wob: Option<String>,
    /// Top-drive speeds `start:stop:count`, rpm (`--rpm` as `drillsim map` spells it).
    #[arg(long, visible_alias = "rpm", default_value = "20:200:37")]
    pub speed_rpm: String,
    /// Least number of Chebyshev intervals of the generator's discretization (2 to 600).
    #[arg(long, default_value_t = 24)]
    pub intervals: usize,
    /// One point at a time (default: all cores).
    #[arg(long)]
    pub serial: bool,
    /// Lifts the limits on map points (1e4; 1e6 with this flag) and on the map's estimated
    /// CPU time (10 min; a core-day with this flag).
    #[arg(long)]
    pub allow_large: bool,
}

/// Forces, N per unit: the pound-force is 0.45359237 kg x 9.80665 m/s2, the tonne-force
/// 1000 kg x 9.80665 m/s2.
pub const FORCE: &[(&str, f64)] = &[
    ("N", 1.0),
    ("kN", 1e3),
    ("lbf", 4.4482216152605),
    ("klbf", 4448.2216152605),
    ("tf", 9806.65),
];

fn flag(flag: &str, value: &str, message: impl Into<String>) -> Error {
    Error::Flag {
        flag: format!("--{flag} {value}"),
        message: message.into(),
    }
}

/// `start:stop:count` with an optional unit from `units` after a space, in SI.
pub fn range_in(name: &str, spec: &str, units: &[(&str, f64)]) -> Result<Vec<f64>, Error> {
    let (numbers, factor) = match spec.trim().split_once(char::is_whitespace) {
        None => (spec.trim(), 1.0),
        Some((numbers, unit)) => {
            let unit = unit.trim();
            let f = units.iter().find(|u| u.0 == unit).ok_or_else(|| {
                let names: Vec<&str> = units.iter().map(|u| u.0).collect();
                flag(
                    name,
                    spec,
                    format!("`{unit}` is not a unit here (units: {})", names.join(", ")),
                )
            })?;
            (numbers, f.1)
        }
    };
    let values = parse_range(name, numbers).map_err(|e| match e {
        Error::Flag { message, .. } => flag(name, spec, message),
        other => other,
    })?;
    Ok(values.into_iter().map(|x| x * factor).collect())
}

/// A speed axis: rpm, the only unit its flags take.
pub const RPM_UNIT: &[(&str, f64)] = &[("rpm", 1.0)];

/// A map's hookloads, ascending: from `--hookload start:stop:count`, or from `--wob` (each
/// the string's buoyed weight less a weight on bit, refused outside `[0, W_s]`); either in
/// N or with a unit of [`FORCE`] (`"10:60:11 klbf"`).
pub fn hookloads_of(base: &Scenario, hookload: &str, wob: Option<&str>) -> Result<Vec<f64>, Error> {
    let Some(wob) = wob else {
        return range_in("hookload", hookload, FORCE);
    };
    let ws = base.string_weight();
    let weights = range_in("wob", wob, FORCE)?;
    if let Some(&w) = weights.iter().find(|&&w| !(0.0..=ws).contains(&w)) {
        return Err(Error::Flag {
            flag: format!("--wob {wob}"),
            message: format!(
                "{} N lies outside [0, {}] N, the string's buoyed weight",
                crate::numbers::G(w),
                crate::numbers::G(ws)
            ),
        });
    }
    // Ascending hookloads: the weights from the heaviest down.
    Ok(weights.iter().rev().map(|w| ws - w).collect())
}

/// Parses `start:stop:count` (both ends included, count >= 2) for the flag `flag`.
pub fn parse_range(flag: &str, spec: &str) -> Result<Vec<f64>, Error> {
    let err = |m: &str| Error::Flag {
        flag: format!("--{flag} {spec}"),
        message: m.to_string(),
    };
    let parts: Vec<&str> = spec.split(':').collect();
    if parts.len() != 3 {
        return Err(err("must be start:stop:count"));
    }
    let num = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| err("start and stop must be finite numbers"))
    };
    let (a, b) = (num(parts[0])?, num(parts[1])?);
    let n: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| err("the count must be a whole number"))?;
    if !(2..=10_000).contains(&n) || b <= a {
        return Err(err("needs start < stop and a count from 2 to 10000"));
    }
    Ok((0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect())
}

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The CSV columns and their SI units (the sidecar).
pub const COLUMNS: &[(&str, &str)] = &[
    ("model", "BM or DR"),
    ("hookload", "N"),
    ("applied_weight", "N"),
    ("topdrive_speed", "rad/s"),
    ("rop", "m/s (stationary)"),
    ("contraction", "m (stationary)"),
    (
        "configuration",
        "BM, DR free, DR on open stop, DR on closed stop, not drilling",
    ),
    ("abscissa", "1/s (real part of the rightmost root)"),
    ("frequency", "Hz (of the rightmost root)"),
    ("verdict", "stable, unstable, not drilling"),
    ("mode", "torsional or axial (of the rightmost root)"),
    ("torsional_rate", "1/s"),
    ("torsional_frequency", "Hz"),
    ("axial_rate", "1/s"),
    ("axial_frequency", "Hz"),
];

/// Writes `stem.csv` and `stem.units.json` for the points of both models.
pub fn write_csv(stem: &Path, maps: &[(&str, &[MapPoint])]) -> Result<(), Error> {
    write_table(stem, COLUMNS, &rows(maps))
}

/// The CSV rows (the columns of [`COLUMNS`]) of the points of each model, as the command
/// line writes them and the Python package reads them.
pub fn rows(maps: &[(&str, &[MapPoint])]) -> Vec<Vec<String>> {
    let f = cell;
    let mut rows = Vec::new();
    for (model, points) in maps {
        for p in *points {
            let (tr, tf) = p
                .torsional
                .map_or((f64::NAN, f64::NAN), |r| (r.growth_rate(), r.frequency()));
            let (ar, af) = p
                .axial
                .map_or((f64::NAN, f64::NAN), |r| (r.growth_rate(), r.frequency()));
            rows.push(vec![
                model.to_string(),
                f(p.hookload),
                f(p.applied_weight),
                f(p.speed),
                f(p.rop),
                f(p.contraction),
                p.configuration
                    .map_or("not drilling", |c| c.label())
                    .to_string(),
                f(p.abscissa()),
                f(p.frequency()),
                p.verdict().to_string(),
                p.mode().map_or("", |m| m.label()).to_string(),
                f(tr),
                f(tf),
                f(ar),
                f(af),
            ]);
        }
    }
    rows
}

/// The verdict grid (1 unstable, 0 stable, NaN not drilling) in display units (kN, rpm).
pub fn verdict_grid(hookloads: &[f64], speeds: &[f64], points: &[MapPoint]) -> Grid {
    Grid {
        x: hookloads.iter().map(|h| h * 1e-3).collect(),
        y: speeds.iter().map(|w| w / RPM).collect(),
        values: points
            .iter()
            .map(|p| p.stable().map_or(f64::NAN, |s| if s { 0.0 } else { 1.0 }))
            .collect(),
    }
}

fn figure(out: &Path, model: &str, spec: &MapSpec, points: &[MapPoint]) -> Result<(), Error> {
    let verdict = verdict_grid(&spec.hookloads, &spec.speeds, points);
    let values: Vec<f64> = points.iter().map(|p| p.abscissa()).collect();
    let mut sorted: Vec<f64> = values
        .iter()
        .filter(|v| v.is_finite())
        .map(|v| v.abs())
        .collect();
    sorted.sort_by(f64::total_cmp);
    let limit = sorted
        .get(sorted.len() * 95 / 100)
        .copied()
        .unwrap_or(1.0)
        .max(1e-3);
    let grid = Grid {
        values,
        ..verdict.clone()
    };
    let marks: Vec<Mark> = points
        .iter()
        .filter_map(|p| {
            p.mode().map(|m| Mark {
                at: (p.hookload * 1e-3, p.speed / RPM),
                kind: usize::from(m == Mode::Axial),
            })
        })
        .collect();
    let title =
        format!("{model}: spectral abscissa of the stationary state (red unstable, blue stable)");
    let stem = out.join(format!("stability_{}", model.to_lowercase()));
    heatmap(
        &stem,
        &Heatmap {
            title: &title,
            x_label: "hookload H_0 (kN)",
            y_label: "top-drive speed (rpm)",
            colour_label: "Re lambda, rightmost root (1/s); any red cell is unstable",
            grid: &grid,
            scale: Scale::Growth { limit },
            boundary: Some(&verdict),
            boundary_label: "linear stability boundary",
            marks: &marks,
            mark_labels: &["torsional mode leads", "axial mode leads"],
            cell_text: &[],
        },
    )
    .map_err(|e| io(&stem, e))
}

fn summary(model: &str, points: &[MapPoint]) -> String {
    let count = |f: &dyn Fn(&MapPoint) -> bool| points.iter().filter(|p| f(p)).count();
    let unstable = count(&|p| p.stable() == Some(false));
    let torsional = count(&|p| p.torsional.is_some_and(|r| r.growth_rate() > 0.0));
    let axial = count(&|p| p.axial.is_some_and(|r| r.growth_rate() > 0.0));
    let free = count(&|p| p.configuration == Some(crate::stability::Configuration::RegulatorFree));
    let none = count(&|p| p.stable().is_none());
    format!(
        "- {model}: {unstable} of {} points unstable (torsional mode unstable at {torsional}, an axial mode at {axial}); {none} not drilling{}.",
        points.len(),
        if model == "DR" { format!("; the tool is off its stops at {free}") } else { String::new() }
    )
}

/// One model's stability map: its name ("BM" or "DR"), its parameters and its points.
pub type ModelMap = (&'static str, crate::model::Params, Vec<MapPoint>);

/// The maps of the BM and the DR (the base parameters with the regulator locked, then
/// unlocked) over `spec`'s grid, once the map passed the library's limits
/// ([`crate::limits::check_map`]).
pub fn both_models(
    base: &crate::model::Params,
    spec: &MapSpec,
    allow: crate::limits::Allow,
    serial: bool,
) -> Result<Vec<ModelMap>, Error> {
    both_models_until(base, spec, allow, serial, &crate::interrupt::NEVER)
}

/// [`both_models`] that stops with [`Error::Interrupted`] soon after `stop` is requested.
pub fn both_models_until(
    base: &crate::model::Params,
    spec: &MapSpec,
    allow: crate::limits::Allow,
    serial: bool,
    stop: &crate::interrupt::Stop,
) -> Result<Vec<ModelMap>, Error> {
    crate::limits::check_map(base, spec, allow)?;
    let mut maps = Vec::new();
    for (model, enabled) in [("BM", false), ("DR", true)] {
        let mut p = base.clone();
        p.regulator.enabled = enabled;
        let points = stability_map_until(&p, spec, serial, &format!("stability {model}"), stop)?;
        maps.push((model, p, points));
    }
    Ok(maps)
}

/// Runs `drillsim stability`.
pub fn run(args: StabilityArgs) -> Result<String, Error> {
    let base = args
        .scenario
        .as_ref()
        .map_or(Ok(Scenario::default()), |p| Scenario::from_file(p))?;
    let hookloads = hookloads_of(&base, &args.hookload, args.wob.as_deref())?;
    let spec = MapSpec {
        hookloads,
        speeds: range_in("speed-rpm", &args.speed_rpm, RPM_UNIT)?
            .into_iter()
            .map(|w| w * RPM)
            .collect(),
        discretization: Discretization {
            intervals: args.intervals,
            ..Discretization::default()
        },
    };
    let allow = crate::limits::Allow::cli(args.allow_large);
    let start = std::time::Instant::now();
    let maps = both_models(&base.params, &spec, allow, args.serial)?;
    let out = &args.out;
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let wall = start.elapsed().as_secs_f64();
    let refs: Vec<(&str, &[MapPoint])> = maps.iter().map(|(m, _, p)| (*m, p.as_slice())).collect();
    write_csv(&out.join("stability"), &refs)?;
    for (model, _, points) in &maps {
        figure(out, model, &spec, points)?;
    }
    // Where the verdict changes along speed at the nominal hookload (nearest grid row).
    let nominal = crate::variables::DEFAULT_HOOKLOAD;
    let mut crossings = String::new();
    for (model, p, _) in &maps {
        let (lo, hi) = (spec.speeds[0], *spec.speeds.last().expect("two speeds"));
        let c = crossing_speed(p, nominal, lo, hi, spec.discretization)?;
        crossings.push_str(&format!(
            "- {model} at {:.0} kN: {}\n",
            nominal * 1e-3,
            c.map_or(
                "no change of verdict over the speed range".to_string(),
                |w| format!("the verdict changes at {:.1} rpm", w / RPM)
            )
        ));
    }
    let report = format!(
        "# Linear stability map\n\n\
         Written by `drillsim stability`; every number comes from that run.\n\n\
         - Base scenario: {}; the map sets the model, the hookload and the speed.\n\
         - Grid: {} hookloads from {:.0} to {:.0} kN x {} speeds from {:.0} to {:.0} rpm, BM and DR; {} points in {wall:.1} s on {} cores.\n\
         - Method: the stationary state linearized with the regenerative delay, rightmost roots by a Chebyshev discretization of the generator (at least {} intervals, more where the highest natural frequency needs them), polished by Newton's method; the mode named by continuation to the uncoupled axial and torsional systems.\n\
         {}\n{}\n{crossings}\n\
         ## Figures\n\n![BM](stability_bm.png)\n\n![DR](stability_dr.png)\n\n\
         Columns of `stability.csv` and their units: `stability.units.json`.\n",
        crate::study::base_description(&base),
        spec.hookloads.len(),
        spec.hookloads[0] * 1e-3,
        spec.hookloads.last().expect("two") * 1e-3,
        spec.speeds.len(),
        spec.speeds[0] / RPM,
        spec.speeds.last().expect("two") / RPM,
        2 * spec.hookloads.len() * spec.speeds.len(),
        rayon::current_num_threads(),
        spec.discretization.intervals,
        summary("BM", &maps[0].2),
        summary("DR", &maps[1].2),
    );
    let path = out.join("report.md");
    std::fs::write(&path, &report).map_err(|e| io(&path, e))?;
    Ok(format!(
        "stability map written to {}\n{}",
        out.display(),
        report
            .lines()
            .filter(|l| l.starts_with("- "))
            .collect::<Vec<_>>()
            .join("\n")
    ))
}
