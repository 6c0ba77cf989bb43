//! Figures in the papers' style, written as PNG and SVG: line charts (BM solid, DR dashed,
//! one colour per group, a cross over the points of runs flagged as bit bounce) and time
//! series over shaded layers (soft green, hard red), one panel per quantity.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// `(x, y)` points.
    pub points: Vec<(f64, f64)>,
    /// Colour index into [`PALETTE`].
    pub colour: usize,
    /// Dashed (DR) or solid (BM).
    pub dashed: bool,
    /// Points to mark with a cross (bit bounce), by index into `points`; may be empty.
    pub flagged: Vec<bool>,
}

/// Line colours: red and blue first, as in paper 001's Figs. 12-15.
pub const PALETTE: [RGBColor; 4] = [
    RGBColor(200, 30, 30),
    RGBColor(30, 70, 200),
    RGBColor(20, 140, 60),
    RGBColor(120, 60, 160),
];

/// The largest magnitude an axis spans: values beyond are clipped, so that its range,
/// padded, stays well inside the doubles (plotters' search for tick marks never ends on a
/// huge width: a column of +-1e308 spun forever).
const AXIS_LIMIT: f64 = 1e300;

/// The range of an axis over `values`, widened by `pad_share` of its width on each side
/// (by half the value, at least 1, when all values are equal; (0, 1) for none), clipped
/// to +-[`AXIS_LIMIT`].
pub fn axis_range(values: impl Iterator<Item = f64>, pad_share: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if lo > hi {
        return (0.0, 1.0);
    }
    let (lo, hi) = (
        lo.clamp(-AXIS_LIMIT, AXIS_LIMIT),
        hi.clamp(-AXIS_LIMIT, AXIS_LIMIT),
    );
    let pad = if hi > lo {
        pad_share * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    axis_range(values, 0.06)
}

/// A chart on `area` over `x` and `y` with the papers' margins, its grid and its axis
/// labels drawn (and its caption, if any): what every figure's data is drawn on.
pub fn meshed_chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    caption: Option<&str>,
    (x, y): ((f64, f64), (f64, f64)),
    (x_label, y_label): (&str, &str),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let mut builder = ChartBuilder::on(area);
    if let Some(c) = caption {
        builder.caption(c, ("sans-serif", 22));
    }
    let mut chart = builder
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    Ok(chart)
}

fn draw_lines<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let (x0, x1) = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.0)));
    let (y0, y1) = range(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)));
    let mut chart = meshed_chart(&root, Some(title), ((x0, x1), (y0, y1)), (x_label, y_label))?;
    for s in series {
        let colour = PALETTE[s.colour % PALETTE.len()];
        let style = colour.stroke_width(2);
        let anno = if s.dashed {
            chart
                .draw_series(DashedLineSeries::new(s.points.iter().copied(), 8, 5, style))
                .map_err(e)?
        } else {
            chart
                .draw_series(LineSeries::new(s.points.iter().copied(), style))
                .map_err(e)?
        };
        let dashed = s.dashed;
        anno.label(s.label.as_str()).legend(move |(x, y)| {
            let end = if dashed { x + 10 } else { x + 22 };
            PathElement::new(vec![(x, y), (end, y)], colour.stroke_width(2))
        });
        chart
            .draw_series(s.points.iter().map(|&p| Circle::new(p, 3, colour.filled())))
            .map_err(e)?;
        chart
            .draw_series(
                s.points
                    .iter()
                    .zip(&s.flagged)
                    .filter(|(_, &f)| f)
                    .map(|(&p, _)| Cross::new(p, 8, BLACK.stroke_width(2))),
            )
            .map_err(e)?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(e)?;
    root.present().map_err(e)
}

/// Writes `stem.png` and `stem.svg` with the line chart.
pub fn line_chart(
    stem: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), String> {
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    draw_lines(
        BitMapBackend::new(&png, (900, 600)).into_drawing_area(),
        title,
        x_label,
        y_label,
        series,
    )?;
    draw_lines(
        SVGBackend::new(&svg, (900, 600)).into_drawing_area(),
        title,
        x_label,
        y_label,
        series,
    )
}

fn draw_layers<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    panels: &[(&str, &[f64])],
    t: &[f64],
    layer: &[i32],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
    let areas = root.split_evenly((panels.len().max(1), 1));
    for (area, &(y_label, y)) in areas.into_iter().zip(panels) {
        draw_layer_panel(area, y_label, t, y, layer)?;
    }
    root.present().map_err(e)
}

fn draw_layer_panel<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    y_label: &str,
    t: &[f64],
    y: &[f64],
    layer: &[i32],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (x0, x1) = (
        t.first().copied().unwrap_or(0.0),
        t.last().copied().unwrap_or(1.0),
    );
    let (y0, y1) = range(y.iter().copied());
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    // Soft layers (even index, and the rock above the top) green, hard (odd) red.
    let mut spans = Vec::new();
    let mut start = 0;
    for k in 1..=t.len() {
        if k == t.len() || layer[k] != layer[start] {
            spans.push((t[start], t[k.min(t.len() - 1)], layer[start]));
            start = k;
        }
    }
    chart
        .draw_series(spans.iter().map(|&(a, b, l)| {
            let c = if l.rem_euclid(2) == 1 {
                RGBColor(220, 60, 60)
            } else {
                RGBColor(60, 170, 80)
            };
            Rectangle::new([(a, y0), (b, y1)], c.mix(0.22).filled())
        }))
        .map_err(e)?;
    chart
        .draw_series(
            spans
                .iter()
                .skip(1)
                .map(|&(a, _, _)| PathElement::new(vec![(a, y0), (a, y1)], BLACK.stroke_width(1))),
        )
        .map_err(e)?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(y_label)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    chart
        .draw_series(LineSeries::new(
            t.iter().copied().zip(y.iter().copied()),
            BLACK.stroke_width(1),
        ))
        .map_err(e)?;
    Ok(())
}

/// Writes `stem.png` and `stem.svg`: one panel per `(y label, y(t))` over the layers drilled
/// (soft green, hard red, a black line where the bit tip enters the next layer).
pub fn layered_time_series(
    stem: &Path,
    title: &str,
    panels: &[(&str, &[f64])],
    t: &[f64],
    layer: &[i32],
) -> Result<(), String> {
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let size = (1200, 120 + 380 * panels.len() as u32);
    draw_layers(
        BitMapBackend::new(&png, size).into_drawing_area(),
        title,
        panels,
        t,
        layer,
    )?;
    draw_layers(
        SVGBackend::new(&svg, size).into_drawing_area(),
        title,
        panels,
        t,
        layer,
    )
}
