//! Colour maps over hookload (or weight on bit) x top-drive speed, in the house style of the
//! study figures (PNG and SVG, sans-serif): one coloured cell per grid point, optionally
//! with its value written in it, a colour bar (or the classes' legend), the linear
//! stability boundary drawn along the cell edges where the verdict changes, and optional
//! markers (which mode leads, say). The legend sits below the chart, never over the data.

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Values on a rectangular grid: `values[ix * y.len() + iy]` at `(x[ix], y[iy])`, NaN
/// where there is none (drawn grey).
#[derive(Debug, Clone)]
pub struct Grid {
    /// Cell centres along x, increasing.
    pub x: Vec<f64>,
    /// Cell centres along y, increasing.
    pub y: Vec<f64>,
    /// The values, x-major.
    pub values: Vec<f64>,
}

impl Grid {
    fn edges(c: &[f64]) -> Vec<f64> {
        let n = c.len();
        if n == 1 {
            return vec![c[0] - 0.5, c[0] + 0.5];
        }
        let mut e = Vec::with_capacity(n + 1);
        e.push(c[0] - 0.5 * (c[1] - c[0]));
        for k in 0..n - 1 {
            e.push(0.5 * (c[k] + c[k + 1]));
        }
        e.push(c[n - 1] + 0.5 * (c[n - 1] - c[n - 2]));
        e
    }
}

/// How values map to colours.
#[derive(Debug, Clone)]
pub enum Scale {
    /// Blue below 0, white at 0, red above, saturated at `±limit`.
    Diverging {
        /// Saturation, in the values' unit.
        limit: f64,
    },
    /// Light to dark over `[lo, hi]`.
    Sequential {
        /// Lowest value.
        lo: f64,
        /// Highest value.
        hi: f64,
    },
    /// Values are class indices; one colour and legend entry per class.
    Categorical(Vec<(String, RGBColor)>),
    /// A growth rate: blue below 0, red above, saturated at `±limit`, and any positive
    /// value at least a third saturated, so that a weak instability never looks neutral.
    Growth {
        /// Saturation, in the values' unit.
        limit: f64,
    },
}

impl Scale {
    fn colour(&self, v: f64) -> RGBColor {
        if !v.is_finite() {
            return RGBColor(190, 190, 190);
        }
        let mix = |a: (f64, f64, f64), b: (f64, f64, f64), t: f64| {
            let t = t.clamp(0.0, 1.0);
            RGBColor(
                (a.0 + (b.0 - a.0) * t) as u8,
                (a.1 + (b.1 - a.1) * t) as u8,
                (a.2 + (b.2 - a.2) * t) as u8,
            )
        };
        match self {
            Scale::Diverging { limit } => {
                let t = v / limit.max(f64::MIN_POSITIVE);
                if t < 0.0 {
                    mix((255.0, 255.0, 255.0), (30.0, 70.0, 200.0), -t)
                } else {
                    mix((255.0, 255.0, 255.0), (200.0, 30.0, 30.0), t)
                }
            }
            Scale::Sequential { lo, hi } => {
                let t = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                if t < 0.5 {
                    mix((250.0, 245.0, 200.0), (230.0, 120.0, 40.0), 2.0 * t)
                } else {
                    mix((230.0, 120.0, 40.0), (90.0, 20.0, 60.0), 2.0 * t - 1.0)
                }
            }
            Scale::Categorical(classes) => classes
                .get(v as usize)
                .map_or(RGBColor(190, 190, 190), |c| c.1),
            Scale::Growth { limit } => {
                let t = v / limit.max(f64::MIN_POSITIVE);
                if t > 0.0 {
                    mix((255.0, 255.0, 255.0), (200.0, 30.0, 30.0), 0.35 + 0.65 * t)
                } else {
                    mix((255.0, 255.0, 255.0), (30.0, 70.0, 200.0), -t)
                }
            }
        }
    }
    fn range(&self) -> (f64, f64) {
        match self {
            Scale::Diverging { limit } | Scale::Growth { limit } => (-limit, *limit),
            Scale::Sequential { lo, hi } => (*lo, *hi),
            Scale::Categorical(c) => (0.0, c.len() as f64),
        }
    }
}

/// A marker at a grid point, of kind `kind` (an index into the marker labels).
#[derive(Debug, Clone, Copy)]
pub struct Mark {
    /// Position.
    pub at: (f64, f64),
    /// 0: a small circle, 1: a small cross.
    pub kind: usize,
}

/// Everything a colour map shows.
#[derive(Debug, Clone)]
pub struct Heatmap<'a> {
    /// Title.
    pub title: &'a str,
    /// X-axis label with unit.
    pub x_label: &'a str,
    /// Y-axis label with unit.
    pub y_label: &'a str,
    /// Colour-bar label with unit.
    pub colour_label: &'a str,
    /// The coloured values.
    pub grid: &'a Grid,
    /// Their colours.
    pub scale: Scale,
    /// Linear verdict (1 unstable, 0 stable, NaN none) on its own grid: the boundary is
    /// drawn along the cell edges where it changes.
    pub boundary: Option<&'a Grid>,
    /// Legend text of the boundary.
    pub boundary_label: &'a str,
    /// Markers, and the legend text of each kind.
    pub marks: &'a [Mark],
    /// Legend text per marker kind.
    pub mark_labels: &'a [&'a str],
    /// Text written in each cell, x-major as the values (empty: none).
    pub cell_text: &'a [String],
}

/// What a legend entry shows beside its text.
enum Swatch {
    Filled(RGBColor),
    Line,
    Circle,
    Cross,
}

/// Black or white, whichever reads on `c`.
fn text_colour(c: RGBColor) -> RGBColor {
    let luma = 0.299 * f64::from(c.0) + 0.587 * f64::from(c.1) + 0.114 * f64::from(c.2);
    if luma > 140.0 {
        RGBColor(0, 0, 0)
    } else {
        RGBColor(255, 255, 255)
    }
}

/// The legend in a strip of its own, entries left to right, wrapping.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(Swatch, String)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (width, _) = area.dim_in_pixel();
    let font = ("sans-serif", 14).into_font();
    let (mut x, mut y) = (70i32, 8i32);
    for (swatch, label) in entries {
        let text_width = 8 * label.len() as i32;
        if x + 30 + text_width > width as i32 && x > 70 {
            x = 70;
            y += 22;
        }
        match swatch {
            Swatch::Filled(c) => {
                area.draw(&Rectangle::new([(x, y), (x + 16, y + 14)], c.filled()))?
            }
            Swatch::Line => area.draw(&PathElement::new(
                vec![(x, y + 7), (x + 20, y + 7)],
                BLACK.stroke_width(3),
            ))?,
            Swatch::Circle => area.draw(&Circle::new((x + 8, y + 7), 3, BLACK.stroke_width(1)))?,
            Swatch::Cross => area.draw(&Cross::new((x + 8, y + 7), 3, BLACK.stroke_width(1)))?,
        }
        area.draw(&Text::new(label.as_str(), (x + 26, y), font.clone()))?;
        x += 26 + text_width + 24;
    }
    Ok(())
}

fn boundary_segments(b: &Grid) -> Vec<[(f64, f64); 2]> {
    let (ex, ey) = (Grid::edges(&b.x), Grid::edges(&b.y));
    let (nx, ny) = (b.x.len(), b.y.len());
    let at = |i: usize, j: usize| b.values[i * ny + j];
    let differ = |a: f64, c: f64| a.is_finite() && c.is_finite() && a != c;
    let mut s = Vec::new();
    for i in 0..nx {
        for j in 0..ny {
            if i + 1 < nx && differ(at(i, j), at(i + 1, j)) {
                s.push([(ex[i + 1], ey[j]), (ex[i + 1], ey[j + 1])]);
            }
            if j + 1 < ny && differ(at(i, j), at(i, j + 1)) {
                s.push([(ex[i], ey[j + 1]), (ex[i + 1], ey[j + 1])]);
            }
        }
    }
    s
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, h: &Heatmap) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(e)?;
    let categorical = matches!(h.scale, Scale::Categorical(_));
    let (chart_area, legend_area) = root.split_vertically(root.dim_in_pixel().1 - 70);
    let (main, bar) = chart_area.split_horizontally(if categorical { 1000 } else { 860 });
    let g = h.grid;
    let (ex, ey) = (Grid::edges(&g.x), Grid::edges(&g.y));
    let (x0, x1) = (ex[0], *ex.last().expect("cells"));
    let (y0, y1) = (ey[0], *ey.last().expect("cells"));
    let mut chart = ChartBuilder::on(&main)
        .caption(h.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(65)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(e)?;
    let ny = g.y.len();
    chart
        .draw_series((0..g.x.len()).flat_map(|i| {
            let (ex, ey) = (&ex, &ey);
            (0..ny).map(move |j| {
                Rectangle::new(
                    [(ex[i], ey[j]), (ex[i + 1], ey[j + 1])],
                    h.scale.colour(g.values[i * ny + j]).filled(),
                )
            })
        }))
        .map_err(e)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(h.x_label)
        .y_desc(h.y_label)
        .label_style(("sans-serif", 15))
        .draw()
        .map_err(e)?;
    // Each cell's text, centred, in black or white against its colour.
    for (k, text) in h
        .cell_text
        .iter()
        .enumerate()
        .filter(|(_, t)| !t.is_empty())
    {
        let (i, j) = (k / ny, k % ny);
        let colour = text_colour(h.scale.colour(g.values[k]));
        let style = ("sans-serif", 13).into_font().color(&colour).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Center,
            ),
        );
        chart
            .draw_series(std::iter::once(Text::new(
                text.clone(),
                (g.x[i], g.y[j]),
                style,
            )))
            .map_err(e)?;
    }
    let mut legend = Vec::new();
    if let Scale::Categorical(classes) = &h.scale {
        legend.extend(classes.iter().map(|(n, c)| (Swatch::Filled(*c), n.clone())));
    }
    if let Some(b) = h.boundary {
        let segments = boundary_segments(b);
        chart
            .draw_series(
                segments
                    .iter()
                    .map(|s| PathElement::new(s.to_vec(), BLACK.stroke_width(3))),
            )
            .map_err(e)?;
        legend.push((Swatch::Line, h.boundary_label.to_string()));
    }
    for (kind, label) in h.mark_labels.iter().enumerate() {
        let pts: Vec<(f64, f64)> = h
            .marks
            .iter()
            .filter(|m| m.kind == kind)
            .map(|m| m.at)
            .collect();
        let style = BLACK.mix(0.7).stroke_width(1);
        if kind == 0 {
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 3, style)))
                .map_err(e)?;
            legend.push((Swatch::Circle, label.to_string()));
        } else {
            chart
                .draw_series(pts.iter().map(|&p| Cross::new(p, 3, style)))
                .map_err(e)?;
            legend.push((Swatch::Cross, label.to_string()));
        }
    }
    draw_legend(&legend_area, &legend).map_err(e)?;
    if !categorical {
        let (lo, hi) = h.scale.range();
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(45)
            .margin_bottom(57)
            .margin_right(10)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..1.0, lo..hi)
            .map_err(e)?;
        let steps = 100;
        cb.draw_series((0..steps).map(|k| {
            let a = lo + (hi - lo) * k as f64 / steps as f64;
            let b = lo + (hi - lo) * (k + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, a), (1.0, b)], h.scale.colour(0.5 * (a + b)).filled())
        }))
        .map_err(e)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_desc(h.colour_label)
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)
}

/// Writes `stem.png` and `stem.svg`.
pub fn heatmap(stem: &Path, h: &Heatmap) -> Result<(), String> {
    draw(
        BitMapBackend::new(&stem.with_extension("png"), (1000, 650)).into_drawing_area(),
        h,
    )?;
    draw(
        SVGBackend::new(&stem.with_extension("svg"), (1000, 650)).into_drawing_area(),
        h,
    )
}
