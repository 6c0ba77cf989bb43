//! The time-series figure of `drillsim plot --run`, in the studies' style: one line of
//! `y(t)`, thinned to what a figure can show without losing a spike, with tick labels that
//! stay apart and a flat series drawn about its middle.

use crate::error::{io_err, Error};
use crate::study::plot::PALETTE;
use plotters::prelude::*;
use std::path::Path;

/// Points drawn per line at most: longer series keep each bucket's minimum and maximum,
/// so a stick-slip spike survives the thinning.
const MAX_POINTS: usize = 20_000;

/// At most [`MAX_POINTS`] points of `(t, y)`: each bucket's minimum and maximum in time
/// order, NaN rows dropped.
pub fn thin(t: &[f64], y: &[f64]) -> Vec<(f64, f64)> {
    let points: Vec<(f64, f64)> = t
        .iter()
        .zip(y)
        .filter(|(a, b)| a.is_finite() && b.is_finite())
        .map(|(a, b)| (*a, *b))
        .collect();
    if points.len() <= MAX_POINTS {
        return points;
    }
    let bucket = points.len().div_ceil(MAX_POINTS / 2);
    let mut out = Vec::with_capacity(MAX_POINTS + 2);
    for chunk in points.chunks(bucket) {
        let lo = chunk
            .iter()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("non-empty");
        let hi = chunk
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("non-empty");
        let (first, second) = if lo.0 <= hi.0 { (lo, hi) } else { (hi, lo) };
        out.push(*first);
        out.push(*second);
    }
    out
}

fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    crate::study::plot::axis_range(values, 0.05)
}

/// A tick label that tells apart the ticks of an axis spanning `span` (about ten ticks):
/// fixed decimals for ordinary spans, exponent notation for tiny or huge ones.
fn tick(v: f64, span: f64) -> String {
    if !(span.is_finite() && (1e-2..1e6).contains(&span)) {
        format!("{v:.2e}")
    } else {
        let decimals = (2.0 - span.log10()).ceil().clamp(0.0, 4.0) as usize;
        format!("{v:.decimals$}")
    }
}

/// The offset to subtract from a series that varies by less than 1e-4 of its size (a
/// stationary run's speed varies by 1e-7 rad/s around 8.4): 0 otherwise.
fn offset(points: &[(f64, f64)]) -> f64 {
    let (lo, hi) = points
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let mid = 0.5 * (lo + hi);
    if mid.is_finite() && hi - lo < 1e-4 * mid.abs() {
        mid
    } else {
        0.0
    }
}

fn draw_series<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    y_label: &str,
    points: &[(f64, f64)],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (x0, x1) = span(points.iter().map(|p| p.0));
    let (y0, y1) = span(points.iter().map(|p| p.1));
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    let (x_span, y_span) = (x1 - x0, y1 - y0);
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_label)
        .x_label_formatter(&|v| tick(*v, x_span))
        .y_label_formatter(&|v| tick(*v, y_span))
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    chart
        .draw_series(LineSeries::new(
            points.iter().copied(),
            PALETTE[1].stroke_width(1),
        ))
        .map_err(e)?;
    root.present().map_err(e)
}

/// Writes `stem.png` and `stem.svg` with `y(t)` of the quantity `name` in `unit`: a series
/// too flat for its size is drawn as its difference from its middle, which the axis says.
pub fn time_series_chart(
    stem: &Path,
    name: &str,
    unit: &str,
    points: &[(f64, f64)],
) -> Result<(), Error> {
    let off = offset(points);
    let shifted: Vec<(f64, f64)>;
    let (y_label, points) = if off != 0.0 {
        shifted = points.iter().map(|&(t, y)| (t, y - off)).collect();
        (format!("{name} - {off} {unit}"), &shifted[..])
    } else {
        (format!("{name} {unit}"), points)
    };
    let (title, y_label) = (name, y_label.as_str());
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    draw_series(
        BitMapBackend::new(&png, (1200, 500)).into_drawing_area(),
        title,
        y_label,
        points,
    )
    .map_err(|e| io_err(&png, e))?;
    draw_series(
        SVGBackend::new(&svg, (1200, 500)).into_drawing_area(),
        title,
        y_label,
        points,
    )
    .map_err(|e| io_err(&svg, e))
}

/// One panel of [`stacked_chart`]: its title (the column), y-axis label with unit, points.
pub struct Panel {
    /// The column's name.
    pub name: String,
    /// Its axis label, `name (unit)`.
    pub label: String,
    /// `(t, y)`.
    pub points: Vec<(f64, f64)>,
}

/// The averaging window's shade: light grey behind the data.
const WINDOW_SHADE: RGBColor = RGBColor(225, 225, 225);

fn draw_stacked<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    panels: &[Panel],
    window: Option<(f64, f64)>,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (x0, x1) = span(panels.iter().flat_map(|p| p.points.iter().map(|q| q.0)));
    let x_span = x1 - x0;
    let title_height = 30;
    let (head, body) = root.split_vertically(title_height);
    let caption = match window {
        Some((a, b)) => format!("the averaging window {a} .. {b} s shaded"),
        None => String::new(),
    };
    head.draw(&Text::new(caption, (90, 8), ("sans-serif", 15).into_font()))
        .map_err(e)?;
    let areas = body.split_evenly((panels.len(), 1));
    for (k, (area, panel)) in areas.iter().zip(panels).enumerate() {
        let last = k + 1 == panels.len();
        let (y0, y1) = span(panel.points.iter().map(|p| p.1));
        let y_span = y1 - y0;
        let mut chart = ChartBuilder::on(area)
            .margin_left(12)
            .margin_right(12)
            .margin_top(6)
            .x_label_area_size(if last { 45 } else { 8 })
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        if let Some((a, b)) = window {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a.max(x0), y0), (b.min(x1), y1)],
                    WINDOW_SHADE.filled(),
                )))
                .map_err(e)?;
        }
        let y_ticks = |v: &f64| tick(*v, y_span);
        let x_ticks = |v: &f64| {
            if last {
                tick(*v, x_span)
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .y_desc(panel.label.as_str())
            .x_desc(if last { "time (s)" } else { "" })
            .y_label_formatter(&y_ticks)
            .x_label_formatter(&x_ticks)
            .y_labels(5)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(
                panel.points.iter().copied(),
                PALETTE[(k + 1) % PALETTE.len()].stroke_width(1),
            ))
            .map_err(e)?;
    }
    root.present().map_err(e)
}

/// Writes `stem.png` and `stem.svg`: the panels stacked on one time axis, each with its
/// own y axis, and the averaging window shaded behind all of them.
pub fn stacked_chart(
    stem: &Path,
    panels: &[Panel],
    window: Option<(f64, f64)>,
) -> Result<(), Error> {
    let height = 60 + 220 * panels.len() as u32;
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    draw_stacked(
        BitMapBackend::new(&png, (1200, height)).into_drawing_area(),
        panels,
        window,
    )
    .map_err(|e| io_err(&png, e))?;
    draw_stacked(
        SVGBackend::new(&svg, (1200, height)).into_drawing_area(),
        panels,
        window,
    )
    .map_err(|e| io_err(&svg, e))
}
