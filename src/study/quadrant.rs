//! A quadrant chart in the style of paper 001's Figs. 3-4: one marker per field at (ROP
//! change %, footage change %), the axes through zero, each marker labelled with its
//! field, and the legend and the fields' key in a panel beside the data (never over it).

use super::plot::{axis_range, meshed_chart, PALETTE};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One group of markers (a tool against the reference).
#[derive(Debug, Clone)]
pub struct Group {
    /// Legend text.
    pub label: String,
    /// `(x, y, field label, capped)`: a capped point (the run ended on its time cap, so its
    /// footage is a lower bound) is drawn hollow.
    pub points: Vec<(f64, f64, String, bool)>,
}

fn draw<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    (x_label, y_label): (&str, &str),
    groups: &[Group],
    key: &[String],
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(e)?;
    let (plot, side) = root.split_horizontally(root.dim_in_pixel().0 * 7 / 10);
    let all = || groups.iter().flat_map(|g| g.points.iter());
    // The origin always in view: the quadrants are the message.
    let (x0, x1) = axis_range(all().map(|p| p.0).chain([0.0]), 0.1);
    let (y0, y1) = axis_range(all().map(|p| p.1).chain([0.0]), 0.1);
    let mut chart = meshed_chart(&plot, None, ((x0, x1), (y0, y1)), (x_label, y_label))?;
    let axis = BLACK.stroke_width(1);
    chart
        .draw_series([
            PathElement::new(vec![(x0, 0.0), (x1, 0.0)], axis),
            PathElement::new(vec![(0.0, y0), (0.0, y1)], axis),
        ])
        .map_err(e)?;
    for (k, g) in groups.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        for (x, y, label, capped) in &g.points {
            let style = if *capped {
                colour.stroke_width(2)
            } else {
                colour.filled()
            };
            // The label beside its marker, offset in pixels.
            let font = ("sans-serif", 13).into_font().color(&colour);
            let marker = EmptyElement::at((*x, *y))
                + Circle::new((0, 0), 6, style)
                + Text::new(label.clone(), (8, -16), font);
            chart.draw_series([marker]).map_err(e)?;
        }
    }
    // The legend and the key beside the chart.
    let font = ("sans-serif", 15).into_font();
    let mut y = 30;
    for (k, g) in groups.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        side.draw(&Circle::new((18, y), 6, colour.filled()))
            .map_err(e)?;
        side.draw(&Text::new(g.label.clone(), (32, y - 8), font.clone()))
            .map_err(e)?;
        y += 26;
    }
    side.draw(&Circle::new((18, y), 6, BLACK.stroke_width(2)))
        .map_err(e)?;
    side.draw(&Text::new(
        "hollow: run hit its time cap",
        (32, y - 8),
        font.clone(),
    ))
    .map_err(e)?;
    y += 40;
    for line in key {
        side.draw(&Text::new(
            line.clone(),
            (10, y),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(e)?;
        y += 20;
    }
    root.present().map_err(e)
}

/// Writes `stem.png` and `stem.svg` with the quadrant chart; `key` is the text beside it
/// (what each field label means).
pub fn quadrant_chart(
    stem: &Path,
    title: &str,
    labels: (&str, &str),
    groups: &[Group],
    key: &[String],
) -> Result<(), String> {
    let size = (1200, 700);
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    draw(
        BitMapBackend::new(&png, size).into_drawing_area(),
        title,
        labels,
        groups,
        key,
    )?;
    draw(
        SVGBackend::new(&svg, size).into_drawing_area(),
        title,
        labels,
        groups,
        key,
    )
}
