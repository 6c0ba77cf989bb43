//! `drillsim map`: the user's regime map over weight on bit (or hookload) x top-drive
//! speed, for BM and DR (or the scenario as given) on the user's own string: each point
//! settled ([`super::settle`]), classified ([`super::regimes::classify`]), with its
//! severity, ROP, MSE, warnings and the DR/BM ratios, beside the linear verdict; a table,
//! labelled heatmaps with the linear boundary over them, and a report.

pub mod figures;

use super::regimes::{classify, Case, Start};
use super::settle::{settle_whole_cycles_until, Settled};
use super::{io, run_cases};
use crate::error::Error;
use crate::measures::column;
use crate::scenario::Scenario;
use crate::stability::map::{MapPoint, MapSpec};
use crate::stability::Discretization;
use crate::stability_maps::stability_map_until;
use crate::stability_maps::table::{cell, write_table};
use crate::tables::quoted;
use std::path::Path;

/// Which string a map runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// The regulator locked.
    Bm,
    /// The regulator free.
    Dr,
    /// The base scenario's `regulator.enabled`.
    AsGiven,
}

impl Model {
    /// Its label in tables and file names.
    pub fn label(self) -> &'static str {
        match self {
            Model::Bm => "BM",
            Model::Dr => "DR",
            Model::AsGiven => "scenario",
        }
    }
    fn regulator(self, base: &Scenario) -> bool {
        match self {
            Model::Bm => false,
            Model::Dr => true,
            Model::AsGiven => base.params.regulator.enabled,
        }
    }
}

/// The map's first axis.
#[derive(Debug, Clone, PartialEq)]
pub enum Load {
    /// Applied weights `W_0`, N, ascending (the hookload follows from the string's weight).
    Wob(Vec<f64>),
    /// Hookloads, N, ascending.
    Hookload(Vec<f64>),
}

/// How each point settles, in periods of the string's torsional pendulum
/// `2 pi sqrt(I_a / C_p)` (the stick-slip cycle's time scale): the transient dropped, the
/// first window and the longest (the window doubles until ROP, efficiency and cutting
/// force ratio change by < 1 %). At the defaults' 2.79 s: 56, 39 and 78 s. A stick-slip
/// cycle grown from the start's 1 % disturbance at the defaults' 0.12 1/s is full after
/// about 40 s; a longer string's grows more slowly (the 12.25 in BHA of docs/question:
/// about 200 s at 222 kN and 100 rpm, which is flagged unsettled).
pub const SETTLE_PERIODS: (f64, f64, f64) = (20.0, 14.0, 28.0);

/// The torsional pendulum's period `2 pi sqrt(I_a / C_p)` of `base`, s.
pub fn torsional_period(base: &Scenario) -> f64 {
    let s = &base.params.string;
    2.0 * std::f64::consts::PI * (s.i_a / s.c_p).sqrt()
}

/// [`SETTLE_PERIODS`] in seconds for `base`.
pub fn settle_for(base: &Scenario) -> (f64, f64, f64) {
    let t = torsional_period(base);
    let (a, b, c) = SETTLE_PERIODS;
    (a * t, b * t, c * t)
}

/// What to map.
#[derive(Debug, Clone)]
pub struct Request {
    /// The first axis.
    pub load: Load,
    /// Top-drive speeds, rad/s, ascending.
    pub speeds: Vec<f64>,
    /// The strings (BM and DR by default).
    pub models: Vec<Model>,
    /// Settling `(transient, window, longest window)`, s.
    pub settle: (f64, f64, f64),
    /// Whether to draw the linear stability boundary (and write its verdicts).
    pub linear: bool,
}

/// One settled point.
#[derive(Debug)]
pub struct Point {
    /// The string.
    pub model: Model,
    /// Hookload, N.
    pub hookload: f64,
    /// The applied weight `W_0 = W_s - H_0`, N.
    pub applied_weight: f64,
    /// Top-drive speed, rad/s.
    pub speed: f64,
    /// The settled run, or why it failed.
    pub run: Result<Settled, Error>,
    /// The linear verdict at the point (when asked for).
    pub linear: Option<MapPoint>,
}

/// The map's points: model-major, then load (ascending weight on bit or hookload), then
/// speed.
pub struct Map {
    /// The spec it ran.
    pub spec: Request,
    /// Every point.
    pub points: Vec<Point>,
    /// The string's buoyed weight, N.
    pub string_weight: f64,
    /// Wall time, s.
    pub wall: f64,
    /// Cores it ran on.
    pub cores: usize,
}

impl Map {
    /// Point `(model m, load i, speed j)`.
    pub fn at(&self, m: usize, i: usize, j: usize) -> &Point {
        let (ni, nj) = (self.loads().len(), self.spec.speeds.len());
        &self.points[m * ni * nj + i * nj + j]
    }
    /// The first axis' values, N.
    pub fn loads(&self) -> &[f64] {
        match &self.spec.load {
            Load::Wob(v) | Load::Hookload(v) => v,
        }
    }
}

/// The upper end of an input's declared range.
fn input_max(name: &str) -> f64 {
    crate::variables::by_name(name)
        .and_then(|v| v.declared_bounds().1)
        .unwrap_or(f64::INFINITY)
}

fn invalid(field: &str, message: String) -> Error {
    Error::Scenario {
        field: field.into(),
        message,
    }
}

/// Finite and strictly ascending, at least one value.
fn axis(field: &str, v: &[f64]) -> Result<(), Error> {
    if v.is_empty() {
        return Err(invalid(field, "needs at least one value".into()));
    }
    if let Some(x) = v.iter().find(|x| !x.is_finite()) {
        return Err(invalid(field, format!("{x} is not a finite number")));
    }
    if v.windows(2).any(|p| p[1] <= p[0]) {
        return Err(invalid(field, "must be strictly ascending".into()));
    }
    Ok(())
}

impl Request {
    /// The gate every face passes before a point runs (the command line and Python): the
    /// axes (finite, ascending; weights within `[0, W_s]`; speeds positive), the models,
    /// the settling, the grid's size, one point's run, and the linear map's limits.
    /// Errors name the field: `wob`, `hookload`, `rpm`, `models`, `settle`.
    pub fn check(&self, base: &Scenario, allow: crate::limits::Allow) -> Result<(), Error> {
        let ws = base.string_weight();
        match &self.load {
            Load::Wob(w) => {
                axis("wob", w)?;
                if let Some(x) = w.iter().find(|&&x| !(0.0..=ws).contains(&x)) {
                    return Err(invalid(
                        "wob",
                        format!(
                            "{} N lies outside [0, {}] N, the string's buoyed weight",
                            crate::numbers::G(*x),
                            crate::numbers::G(ws)
                        ),
                    ));
                }
            }
            Load::Hookload(h) => {
                axis("hookload", h)?;
                let max = input_max("hookload");
                if let Some(x) = h.iter().find(|&&x| !(0.0..=max).contains(&x)) {
                    return Err(invalid(
                        "hookload",
                        format!(
                            "{} N lies outside [0, {}] N, the input's range",
                            crate::numbers::G(*x),
                            crate::numbers::G(max)
                        ),
                    ));
                }
            }
        }
        axis("rpm", &self.speeds)?;
        let max = input_max("topdrive.speed");
        if let Some(w) = self.speeds.iter().find(|&&w| w > max) {
            return Err(invalid(
                "rpm",
                format!(
                    "{} rpm exceeds the top drive's range, {} rpm",
                    crate::numbers::G(w * 30.0 / std::f64::consts::PI),
                    crate::numbers::G(max * 30.0 / std::f64::consts::PI)
                ),
            ));
        }
        // Below 1 rpm a bit barely turns: a regime map there has no cycles to settle.
        if self.speeds[0] < std::f64::consts::PI / 30.0 {
            return Err(invalid(
                "rpm",
                "the speeds must be at least 1 rpm: below it the bit barely turns and no cycle settles".into(),
            ));
        }
        if self.models.is_empty() {
            return Err(invalid(
                "models",
                "needs at least one of bm, dr, scenario".into(),
            ));
        }
        if self
            .models
            .iter()
            .enumerate()
            .any(|(k, m)| self.models[..k].contains(m))
        {
            return Err(invalid("models", "names a model twice".into()));
        }
        let (t, w, l) = self.settle;
        // A window shorter than a hundred steps averages next to nothing.
        let shortest = 100.0 * base.params.solver.step;
        if !(t >= 0.0 && t.is_finite() && w >= shortest && l >= w && l.is_finite()) {
            return Err(invalid(
                "settle",
                format!(
                    "must be (transient, window, longest) in s, finite, with 0 <= transient and {} s (100 steps) <= window <= longest",
                    crate::numbers::G(shortest)
                ),
            ));
        }
        let n_load = match &self.load {
            Load::Wob(v) | Load::Hookload(v) => v.len() as u64,
        };
        crate::limits::check_grid(
            &[self.models.len() as u64, n_load, self.speeds.len() as u64],
            allow,
            "map points",
        )?;
        // One point runs at most the transient, twice the longest window, and the waits
        // for sticks: its steps are a run's.
        let mut point = base.clone();
        point.duration = t + 2.0 * l + 4.0 * torsional_period(base);
        point.output_interval = point.duration;
        point.window = None;
        crate::limits::check_run(&point, allow)?;
        crate::model::pipe::check_chain_step(&base.params)?;
        if self.linear {
            let hookloads = match &self.load {
                Load::Wob(w) => w.iter().rev().map(|x| ws - x).collect(),
                Load::Hookload(h) => h.clone(),
            };
            let spec = MapSpec {
                hookloads,
                speeds: self.speeds.clone(),
                discretization: Discretization::default(),
            };
            crate::limits::check_map(&base.params, &spec, allow)?;
        }
        Ok(())
    }

    fn hookload(&self, ws: f64, i: usize) -> f64 {
        match &self.load {
            Load::Wob(w) => ws - w[i],
            Load::Hookload(h) => h[i],
        }
    }
}

/// Runs the map on `base`; ends with [`Error::Interrupted`] soon after `stop` is
/// requested (polled before each point and by the linear map).
pub fn run_map(
    base: &Scenario,
    spec: &Request,
    serial: bool,
    stop: &crate::interrupt::Stop,
) -> Result<Map, Error> {
    let clock = std::time::Instant::now();
    let ws = base.string_weight();
    let n_load = match &spec.load {
        Load::Wob(v) | Load::Hookload(v) => v.len(),
    };
    let mut cases = Vec::new();
    for &model in &spec.models {
        for i in 0..n_load {
            for &speed in &spec.speeds {
                cases.push((
                    model,
                    Case {
                        regulator: model.regulator(base),
                        hookload: spec.hookload(ws, i),
                        speed,
                        start: Start::Stationary,
                        settings: Vec::new(),
                    },
                ));
            }
        }
    }
    let (transient, window, longest) = spec.settle;
    let period = torsional_period(base);
    let runs = run_cases(&cases, serial, "regime map", |(_, c)| {
        stop.check()?;
        settle_whole_cycles_until(&c.scenario(base)?, transient, window, longest, period, stop)
    });
    stop.check()?;
    // A map of nothing but failures is the first failure, not a table of blanks.
    if !runs.is_empty() && runs.iter().all(|r| r.is_err()) {
        let first = runs.into_iter().next().expect("a run");
        return Err(first.err().expect("a failed run"));
    }
    let mut linear: Vec<Option<MapPoint>> = (0..cases.len()).map(|_| None).collect();
    // The linearization does not take a survey's well (`docs/model.md` 17): no verdict.
    if spec.linear && !crate::model::well::deviated_survey(&base.params) {
        let hookloads: Vec<f64> = (0..n_load).map(|i| spec.hookload(ws, i)).collect();
        // The stability map takes ascending hookloads: a WOB axis runs the other way.
        let ascending = hookloads.windows(2).all(|p| p[0] <= p[1]);
        let mut sorted = hookloads.clone();
        sorted.sort_by(f64::total_cmp);
        let lin = MapSpec {
            hookloads: sorted.clone(),
            speeds: spec.speeds.clone(),
            discretization: Discretization::default(),
        };
        let nj = spec.speeds.len();
        for (m, model) in spec.models.iter().enumerate() {
            let mut p = base.params.clone();
            p.regulator.enabled = model.regulator(base);
            let points = stability_map_until(&p, &lin, serial, "linear map", stop)?;
            for i in 0..n_load {
                let k = if ascending { i } else { n_load - 1 - i };
                for j in 0..nj {
                    linear[m * n_load * nj + i * nj + j] = Some(points[k * nj + j].clone());
                }
            }
        }
    }
    let points = cases
        .into_iter()
        .zip(runs)
        .zip(linear)
        .map(|(((model, c), run), linear)| Point {
            model,
            hookload: c.hookload,
            applied_weight: ws - c.hookload,
            speed: c.speed,
            run,
            linear,
        })
        .collect();
    Ok(Map {
        spec: spec.clone(),
        points,
        string_weight: ws,
        wall: clock.elapsed().as_secs_f64(),
        cores: if serial {
            1
        } else {
            rayon::current_num_threads()
        },
    })
}

/// The table's columns and units.
pub const COLUMNS: &[(&str, &str)] = &[
    ("model", "BM, DR or scenario"),
    ("hookload", "N"),
    ("applied_weight", "N"),
    ("topdrive_speed", "rad/s"),
    (
        "regime",
        "steady, oscillating, stick-slip, bit bounce, doc-limited, off bottom, jammed",
    ),
    column("severity"),
    column("stick_fraction"),
    column("off_bottom_fraction"),
    column("jammed_fraction"),
    ("avg_rop", "m/s"),
    ("mse", "Pa"),
    column("efficiency"),
    ("rop_ratio", "1 (DR/BM at the same point)"),
    ("mse_ratio", "1 (DR/BM at the same point)"),
    ("linear_verdict", "stable, unstable, not drilling"),
    ("linear_abscissa", "1/s"),
    ("window", "s"),
    ("settled", "true or false"),
    ("warnings", "text"),
];

/// DR/BM of `f` at `(i, j)`, when the map has both.
pub fn ratio(map: &Map, i: usize, j: usize, f: fn(&Settled) -> Option<f64>) -> Option<f64> {
    let m = |want: Model| map.spec.models.iter().position(|&x| x == want);
    let (b, d) = (m(Model::Bm)?, m(Model::Dr)?);
    let value = |k: usize| map.at(k, i, j).run.as_ref().ok().and_then(f);
    let (vb, vd) = (value(b)?, value(d)?);
    (vb != 0.0).then_some(vd / vb)
}

fn rop(s: &Settled) -> Option<f64> {
    Some(s.summary.avg_rop)
}
fn mse(s: &Settled) -> Option<f64> {
    s.summary.mse
}

/// The table's rows.
pub fn rows(map: &Map) -> Vec<Vec<String>> {
    let (ni, nj) = (map.loads().len(), map.spec.speeds.len());
    let opt = |x: Option<f64>| x.map_or(String::new(), cell);
    let mut rows = Vec::new();
    for m in 0..map.spec.models.len() {
        for i in 0..ni {
            for j in 0..nj {
                let p = map.at(m, i, j);
                let mut row = vec![
                    p.model.label().to_string(),
                    cell(p.hookload),
                    cell(p.applied_weight),
                    cell(p.speed),
                ];
                match &p.run {
                    Ok(s) => {
                        let v = &s.summary;
                        row.extend([
                            classify(v).label().to_string(),
                            cell(v.severity),
                            cell(v.stick_fraction),
                            cell(v.off_bottom_fraction),
                            cell(v.jammed_fraction),
                            cell(v.avg_rop),
                            opt(v.mse),
                            cell(v.efficiency),
                        ]);
                    }
                    Err(_) => row.extend(std::iter::repeat_n(String::new(), 8)),
                }
                row.extend([opt(ratio(map, i, j, rop)), opt(ratio(map, i, j, mse))]);
                match &p.linear {
                    Some(l) => row.extend([l.verdict().to_string(), cell(l.abscissa())]),
                    None => row.extend([String::new(), String::new()]),
                }
                match &p.run {
                    Ok(s) => row.extend([
                        cell(s.window),
                        s.converged.to_string(),
                        quoted(&s.warnings.join("; ")),
                    ]),
                    Err(e) => row.extend([String::new(), String::new(), quoted(&e.to_string())]),
                }
                rows.push(row);
            }
        }
    }
    rows
}

/// Runs the map and writes `map.csv` (with `map.units.json`), the figures and
/// `report.md` into `out`; returns the report.
pub fn run(base: &Scenario, spec: &Request, out: &Path, serial: bool) -> Result<String, Error> {
    std::fs::create_dir_all(out).map_err(|e| io(out, e))?;
    let map = run_map(base, spec, serial, &crate::interrupt::NEVER)?;
    write(&map, base, out)
}

/// Writes `map`'s table, figures and report into `out` (which exists); returns the report.
pub fn write(map: &Map, base: &Scenario, out: &Path) -> Result<String, Error> {
    let map = map;
    write_table(&out.join("map"), COLUMNS, &rows(map))?;
    let figures = figures::draw(map, out)?;
    let report = figures::report(map, base, &figures);
    std::fs::write(out.join("report.md"), &report).map_err(|e| io(out, e))?;
    Ok(report)
}
