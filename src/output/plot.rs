//! PNG charts of the calibration results: lines and markers on x–y axes, with a box of
//! notes (measured values next to their targets). Text uses the embedded DejaVu Sans
//! (assets/), so no system font is needed.

use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};
use std::path::Path;

/// The font embedded for chart text (DejaVu Sans, Bitstream Vera licence:
/// assets/DejaVuSans-LICENSE.txt).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
const FONT_NAME: &str = "sans-serif";

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A solid line.
    Line,
    /// A dashed line (fits, targets).
    Dashed,
    /// Filled circles.
    Markers,
}

/// One series of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Colour (r, g, b).
    pub colour: (u8, u8, u8),
    /// Points (x, y).
    pub points: Vec<(f64, f64)>,
    /// Drawing style.
    pub style: Style,
}

/// A chart: axes, series and notes.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// Title above the plot.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// Lines of text in a box at the top left of the plot area.
    pub notes: Vec<String>,
    /// Axis ranges; from the data (with a margin) when None.
    pub x_range: Option<(f64, f64)>,
    /// y-axis range.
    pub y_range: Option<(f64, f64)>,
}

fn data_range(series: &[Series], pick: impl Fn(&(f64, f64)) -> f64) -> (f64, f64) {
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.points.iter().map(&pick))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = 0.05 * (hi - lo).max(1e-12);
    (lo - pad, hi + pad)
}

/// Draws `chart` into a PNG of `size` pixels at `path`.
pub fn draw_chart(path: &Path, chart: &Chart, size: (u32, u32)) -> anyhow::Result<()> {
    // Registering twice is harmless; the first call makes the font known.
    register_font(FONT_NAME, FontStyle::Normal, FONT)
        .map_err(|_| anyhow::anyhow!("the embedded chart font is not a valid font"))?;
    let root = BitMapBackend::new(path, size).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| anyhow::anyhow!("drawing {}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (x0, x1) = chart
        .x_range
        .unwrap_or_else(|| data_range(&chart.series, |p| p.0));
    let (y0, y1) = chart
        .y_range
        .unwrap_or_else(|| data_range(&chart.series, |p| p.1));
    let mut plot = ChartBuilder::on(&root)
        .caption(&chart.title, (FONT_NAME, 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| err(&e))?;
    plot.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FONT_NAME, 15))
        .axis_desc_style((FONT_NAME, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| err(&e))?;
    for s in &chart.series {
        let colour = RGBColor(s.colour.0, s.colour.1, s.colour.2);
        let style = ShapeStyle::from(colour).stroke_width(2);
        let points = s
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite());
        let drawn = match s.style {
            Style::Line => plot.draw_series(LineSeries::new(points, style)),
            Style::Dashed => plot.draw_series(DashedLineSeries::new(points, 8, 6, style)),
            Style::Markers => plot.draw_series(
                points.map(move |p| Circle::new(p, 6, ShapeStyle::from(colour).filled())),
            ),
        }
        .map_err(|e| err(&e))?;
        if !s.label.is_empty() {
            drawn.label(s.label.as_str()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 22, y)], colour.stroke_width(3))
            });
        }
    }
    plot.configure_series_labels()
        .position(SeriesLabelPosition::LowerRight)
        .label_font((FONT_NAME, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(&e))?;
    if !chart.notes.is_empty() {
        let area = plot.plotting_area();
        let (px, py) = area.get_pixel_range();
        let line = 20;
        let width = 11
            * chart
                .notes
                .iter()
                .map(|n| n.chars().count())
                .max()
                .unwrap_or(0) as i32;
        let height = line * chart.notes.len() as i32 + 10;
        let (left, top) = (px.start + 12, py.start + 12);
        root.draw(&Rectangle::new(
            [(left, top), (left + width, top + height)],
            ShapeStyle::from(WHITE.mix(0.9)).filled(),
        ))
        .map_err(|e| err(&e))?;
        root.draw(&Rectangle::new(
            [(left, top), (left + width, top + height)],
            BLACK.stroke_width(1),
        ))
        .map_err(|e| err(&e))?;
        for (k, note) in chart.notes.iter().enumerate() {
            root.draw(&Text::new(
                note.clone(),
                (left + 8, top + 6 + line * k as i32),
                (FONT_NAME, 15).into_font().color(&BLACK),
            ))
            .map_err(|e| err(&e))?;
        }
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
