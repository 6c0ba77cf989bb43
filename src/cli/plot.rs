//! `drillsim plot`: figures of results already written, in the studies' style (PNG and
//! SVG, `name (unit)` on the axes, the units read from the sidecars the runs write):
//! - `--run DIR`: the time series of chosen columns of `DIR/timeseries.csv`, one figure
//!   per column (`DIR/plot-<column>.png|svg`, dots in the name written as `_`; drawn by
//!   [`super::time_series`]) and, for several columns, all of them as stacked panels on one
//!   time axis with the averaging window of `summary.json` shaded (`DIR/plot-panels`);
//!   and when the run recorded the pipe's profiles (`DIR/profiles.csv`), each profile
//!   quantity against measured depth, one line per instant (`DIR/profile-<quantity>`);
//! - `--sweep FILE.csv`: chosen measures against a varied name, one line per combination
//!   of the other varied names (`sweep-<measure>.png|svg` beside the CSV), and for a sweep
//!   over two names a heatmap of each measure over them with its value in each cell
//!   (`sweep-<measure>-map.png|svg`).

use super::simulate::{PROFILES, TIMESERIES, TIMESERIES_UNITS};
use super::time_series::{stacked_chart, thin, time_series_chart, Panel};
use crate::error::{io_err, Error};
use crate::limits::read_text;
use crate::study::plot::{line_chart, Series};
use clap::Args;
use std::path::{Path, PathBuf};

/// The largest CSV read for a plot, bytes.
const MAX_CSV_BYTES: u64 = 2 << 30;

/// `(x, y)` points of one line.
type Points = Vec<(f64, f64)>;

/// Flags of `drillsim plot`.
#[derive(Args, Debug)]
pub struct PlotArgs {
    /// A run's output folder (with timeseries.csv and timeseries.units.json).
    #[arg(long, required_unless_present = "sweep", conflicts_with = "sweep")]
    pub run: Option<PathBuf>,
    /// A sweep's CSV (with its .units.json beside it).
    #[arg(long)]
    pub sweep: Option<PathBuf>,
    /// What to plot, comma-separated: timeseries columns for --run (default `bit.speed`),
    /// measures for --sweep (default `avg_rop`).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    pub columns: Vec<String>,
    /// The sweep's varied name on the horizontal axis (default: the first varied name).
    #[arg(long, value_name = "NAME")]
    pub x: Option<String>,
    /// Folder for the figures (default: the run's folder, or the sweep CSV's folder).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Axes in SI units (default: display units, rpm, m/h, kN, kN m, MPa, as
    /// docs/variables.md shows each variable).
    #[arg(long)]
    pub si: bool,
}

/// A CSV read as a header and columns of cells; [`Table::column`] reads them as numbers.
struct Table {
    header: Vec<String>,
    cells: Vec<Vec<String>>,
}

/// A cell as a number: `true` / `false` (a Boolean varied name) as 1 / 0, an empty or
/// other cell as NaN (a failed run's measures).
fn number(cell: &str) -> f64 {
    match cell {
        "true" => 1.0,
        "false" => 0.0,
        c => c.parse().unwrap_or(f64::NAN),
    }
}

impl Table {
    fn read(path: &Path) -> Result<Table, Error> {
        let text = read_text(path, MAX_CSV_BYTES)?;
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = crate::tables::cells(lines.next().ok_or_else(|| io_err(path, "is empty"))?);
        let mut cells = vec![Vec::new(); header.len()];
        for line in lines {
            // A sweep's and a map's quoted warnings and errors may hold commas: read as
            // the tables write them, each stays one cell.
            let mut row = crate::tables::cells(line).into_iter();
            for col in cells.iter_mut() {
                col.push(row.next().unwrap_or_default());
            }
        }
        Ok(Table { header, cells })
    }

    fn raw(&self, name: &str, path: &Path, flag: &str) -> Result<&[String], Error> {
        let k = self.header.iter().position(|h| h == name).ok_or_else(|| {
            let hint = crate::suggest::did_you_mean(name, self.header.iter().map(String::as_str));
            Error::Flag {
                flag: flag.to_string(),
                message: format!("{} has no column `{name}`{hint}", path.display()),
            }
        })?;
        Ok(&self.cells[k])
    }

    fn column(&self, name: &str, path: &Path, flag: &str) -> Result<Vec<f64>, Error> {
        Ok(self
            .raw(name, path, flag)?
            .iter()
            .map(|c| number(c))
            .collect())
    }
}

/// `{name: unit}` from a units sidecar (empty when there is none: the labels then say so).
fn units(path: &Path) -> Result<serde_json::Map<String, serde_json::Value>, Error> {
    if !path.exists() {
        return Ok(Default::default());
    }
    let text = read_text(path, 1 << 20)?;
    match serde_json::from_str(&text) {
        Ok(serde_json::Value::Object(m)) => Ok(m),
        _ => Err(io_err(path, "is not a JSON object of units")),
    }
}

/// The unit `name` is drawn in and the factor from its SI values (`display = factor *
/// SI`): a variable's display unit (docs/variables.md), a measure's unit's first display
/// unit (`m/s` -> `m/h`), or the sidecar's SI unit with `si` (or when the sidecar's unit is
/// not the variable's).
fn axis_unit(
    name: &str,
    units: &serde_json::Map<String, serde_json::Value>,
    si: bool,
) -> (Option<String>, f64) {
    let Some(u) = units.get(name).and_then(|u| u.as_str()) else {
        return (None, 1.0);
    };
    if si {
        return (Some(u.to_string()), 1.0);
    }
    match crate::variables::by_name(name) {
        Some(v) if v.unit == u => match v.display() {
            ("", _) => (Some(u.to_string()), 1.0),
            (d, f) => (Some(d.to_string()), f),
        },
        Some(_) => (Some(u.to_string()), 1.0),
        None => {
            let (d, f) = crate::variables::display_of_unit(u);
            (Some(d), f)
        }
    }
}

/// `(unit)` for an axis, the studies' style; `(-)` for a dimensionless quantity.
fn unit_text(unit: &Option<String>) -> String {
    match unit.as_deref() {
        Some("1") | Some("") => "(-)".to_string(),
        Some(u) => format!("({u})"),
        None => "(unit unknown)".to_string(),
    }
}

/// `name (unit)` and the factor to its values.
fn label(
    name: &str,
    units: &serde_json::Map<String, serde_json::Value>,
    si: bool,
) -> (String, f64) {
    let (u, f) = axis_unit(name, units, si);
    (format!("{name} {}", unit_text(&u)), f)
}

fn out_dir(args: &PlotArgs, default: &Path) -> Result<PathBuf, Error> {
    let dir = args.out.clone().unwrap_or_else(|| default.to_path_buf());
    std::fs::create_dir_all(&dir).map_err(|e| io_err(&dir, e))?;
    Ok(dir)
}

/// Plots a run's columns; returns the files written.
pub fn plot_run(run: &Path, args: &PlotArgs) -> Result<Vec<PathBuf>, Error> {
    let csv = run.join(TIMESERIES);
    let table = Table::read(&csv)?;
    let units = units(&run.join(TIMESERIES_UNITS))?;
    let dir = out_dir(args, run)?;
    let names = if args.columns.is_empty() {
        vec!["bit.speed".to_string()]
    } else {
        args.columns.clone()
    };
    let flag = format!("--columns {}", names.join(","));
    let time = table.column("time", &csv, "--run")?;
    let mut written = Vec::new();
    let mut panels = Vec::new();
    for name in &names {
        let (u, factor) = axis_unit(name.trim(), &units, args.si);
        let y: Vec<f64> = table
            .column(name.trim(), &csv, &flag)?
            .into_iter()
            .map(|v| v * factor)
            .collect();
        let stem = dir.join(format!("plot-{}", name.trim().replace('.', "_")));
        let points = thin(&time, &y);
        time_series_chart(&stem, name.trim(), &unit_text(&u), &points)?;
        written.push(stem.with_extension("svg"));
        panels.push(Panel {
            name: name.trim().to_string(),
            label: format!("{} {}", name.trim(), unit_text(&u)),
            points,
        });
    }
    if panels.len() > 1 {
        let stem = dir.join("plot-panels");
        stacked_chart(&stem, &panels, run_window(run)?)?;
        written.push(stem.with_extension("svg"));
    }
    let profiles = run.join(PROFILES);
    if profiles.is_file() {
        written.extend(plot_profiles(&profiles, &dir, args.si)?);
    }
    Ok(written)
}

/// The quantities of a profile drawn against measured depth.
const PROFILE_PLOTS: [&str; 4] = ["speed", "tension", "torque", "normal_load"];

/// A run's pipe profiles (`profiles.csv`): each quantity against measured depth, one line
/// per instant (`profile-<quantity>.png|svg`).
fn plot_profiles(csv: &Path, dir: &Path, si: bool) -> Result<Vec<PathBuf>, Error> {
    let table = Table::read(csv)?;
    let units = units(&csv.with_extension("units.json"))?;
    let flag = "profiles.csv";
    let time = table.column("time", csv, flag)?;
    let md = table.column("md", csv, flag)?;
    let mut written = Vec::new();
    for name in PROFILE_PLOTS {
        let (label, factor) = label(name, &units, si);
        let y = table.column(name, csv, flag)?;
        let mut series: Vec<Series> = Vec::new();
        for (i, &t) in time.iter().enumerate() {
            if i == 0 || time[i - 1] != t {
                series.push(Series {
                    label: format!("t = {} s", crate::numbers::G(t)),
                    points: Vec::new(),
                    colour: series.len(),
                    dashed: false,
                    flagged: Vec::new(),
                });
            }
            let s = series.last_mut().expect("a series");
            s.points.push((md[i], y[i] * factor));
            s.flagged.push(false);
        }
        let stem = dir.join(format!("profile-{name}"));
        line_chart(
            &stem,
            &format!("{name} along the pipe"),
            "md (m)",
            &label,
            &series,
        )
        .map_err(|e| io_err(&stem, e))?;
        written.push(stem.with_extension("svg"));
    }
    Ok(written)
}

/// The averaging window `[start, end]` of the run's `summary.json`, if it has one.
fn run_window(run: &Path) -> Result<Option<(f64, f64)>, Error> {
    let path = run.join("summary.json");
    if !path.exists() {
        return Ok(None);
    }
    let text = read_text(&path, 1 << 24)?;
    let doc: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| io_err(&path, format!("not JSON: {e}")))?;
    Ok(doc["window"]
        .as_array()
        .and_then(|w| Some((w.first()?.as_f64()?, w.get(1)?.as_f64()?))))
}

/// The heatmap of a measure `z` over two varied names `x`, `y` (display values), each
/// cell the row of that pair (NaN where none).
fn sweep_map(
    stem: &Path,
    (x_name, x): (&str, &[f64]),
    (y_name, y): (&str, &[f64]),
    (z_name, z): (&str, &[f64]),
) -> Result<(), Error> {
    use crate::stability_maps::heatmap::{heatmap, Grid, Heatmap, Scale};
    let axis = |v: &[f64]| {
        let mut a: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
        a.sort_by(f64::total_cmp);
        a.dedup();
        a
    };
    let (xs, ys) = (axis(x), axis(y));
    let mut values = vec![f64::NAN; xs.len() * ys.len()];
    for k in 0..z.len() {
        let i = xs.iter().position(|v| *v == x[k]);
        let j = ys.iter().position(|v| *v == y[k]);
        if let (Some(i), Some(j)) = (i, j) {
            values[i * ys.len() + j] = z[k];
        }
    }
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let text: Vec<String> = values
        .iter()
        .map(|v| {
            if v.is_finite() {
                format!("{v:.3}")
            } else {
                String::new()
            }
        })
        .collect();
    let title = format!("{z_name} over {x_name} and {y_name}");
    heatmap(
        stem,
        &Heatmap {
            title: &title,
            x_label: x_name,
            y_label: y_name,
            colour_label: z_name,
            grid: &Grid {
                x: xs,
                y: ys,
                values,
            },
            scale: Scale::Sequential {
                lo: lo.min(hi),
                hi: hi.max(lo),
            },
            boundary: None,
            boundary_label: "",
            marks: &[],
            mark_labels: &[],
            cell_text: &text,
        },
    )
    .map_err(|e| io_err(stem, e))
}

/// Plots a sweep's measures against a varied name; returns the files written.
pub fn plot_sweep(csv: &Path, args: &PlotArgs) -> Result<Vec<PathBuf>, Error> {
    let table = Table::read(csv)?;
    let units = units(&super::sweep::units_path(csv))?;
    let first_measure = crate::study::sweep::COLUMNS[0];
    let varied: Vec<&str> = table
        .header
        .iter()
        .map(String::as_str)
        .take_while(|h| *h != first_measure)
        .collect();
    let x_name = match &args.x {
        Some(x) => x.trim().to_string(),
        None => varied
            .first()
            .ok_or_else(|| io_err(csv, "has no varied-name columns"))?
            .to_string(),
    };
    if !varied.contains(&x_name.as_str()) {
        return Err(Error::Flag {
            flag: format!("--x {x_name}"),
            message: format!(
                "not a varied name of {}{} (varied: {})",
                csv.display(),
                crate::suggest::did_you_mean(&x_name, varied.iter().copied()),
                varied.join(", ")
            ),
        });
    }
    let (x_label, x_factor) = label(&x_name, &units, args.si);
    let x: Vec<f64> = table
        .column(&x_name, csv, "--x")?
        .into_iter()
        .map(|v| v * x_factor)
        .collect();
    let others: Vec<&str> = varied.iter().copied().filter(|v| *v != x_name).collect();
    let dir = out_dir(
        args,
        csv.parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new(".")),
    )?;
    let names = if args.columns.is_empty() {
        vec![first_measure.to_string()]
    } else {
        args.columns.clone()
    };
    let flag = format!("--columns {}", names.join(","));
    let mut written = Vec::new();
    for name in &names {
        let name = name.trim();
        let (y_label, y_factor) = label(name, &units, args.si);
        let y: Vec<f64> = table
            .column(name, csv, &flag)?
            .into_iter()
            .map(|v| v * y_factor)
            .collect();
        // One line per combination of the other varied names, in order of appearance.
        let other_cells: Vec<&[String]> = others
            .iter()
            .map(|o| table.raw(o, csv, "--sweep"))
            .collect::<Result<_, _>>()?;
        let mut groups: Vec<(Vec<&str>, Points)> = Vec::new();
        for row in 0..x.len() {
            let key: Vec<&str> = other_cells.iter().map(|c| c[row].as_str()).collect();
            if !(x[row].is_finite() && y[row].is_finite()) {
                continue;
            }
            match groups.iter_mut().find(|(k, _)| *k == key) {
                Some((_, pts)) => pts.push((x[row], y[row])),
                None => groups.push((key, vec![(x[row], y[row])])),
            }
        }
        let series: Vec<Series> = groups
            .into_iter()
            .enumerate()
            .map(|(k, (key, mut points))| {
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                let label = if others.is_empty() {
                    name.to_string()
                } else {
                    others
                        .iter()
                        .zip(&key)
                        .map(|(o, v)| format!("{o} = {v}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                Series {
                    label,
                    points,
                    colour: k,
                    dashed: false,
                    flagged: Vec::new(),
                }
            })
            .collect();
        if varied.len() == 2 {
            let other = others[0];
            let (o_label, o_factor) = label(other, &units, args.si);
            let o: Vec<f64> = table
                .column(other, csv, "--sweep")?
                .into_iter()
                .map(|v| v * o_factor)
                .collect();
            let stem = dir.join(format!("sweep-{}-map", name.replace('.', "_")));
            sweep_map(&stem, (&x_label, &x), (&o_label, &o), (&y_label, &y))?;
            written.push(stem.with_extension("svg"));
        }
        let stem = dir.join(format!("sweep-{}", name.replace('.', "_")));
        line_chart(
            &stem,
            &format!("{name} against {x_name}"),
            &x_label,
            &y_label,
            &series,
        )
        .map_err(|e| io_err(&stem, e))?;
        written.push(stem.with_extension("svg"));
    }
    Ok(written)
}

/// Runs `drillsim plot`.
pub fn run(args: &PlotArgs) -> Result<String, Error> {
    let written = match (&args.run, &args.sweep) {
        (Some(run), _) => plot_run(run, args)?,
        (None, Some(csv)) => plot_sweep(csv, args)?,
        (None, None) => unreachable!("clap requires --run or --sweep"),
    };
    Ok(written
        .iter()
        .map(|p| format!("wrote {} and .png", p.display()))
        .collect::<Vec<_>>()
        .join("\n"))
}
