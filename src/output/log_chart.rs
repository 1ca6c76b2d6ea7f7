//! A log–log scatter chart as PNG: markers with vertical error bars, a text label per
//! point, and dashed guide lines (cost against error in `thirdbody tradeoff`). Uses the
//! palette and the embedded font of [`super::figures`].

use super::figures::{colour, register_font, FAMILY};
use super::Marker;
use plotters::prelude::*;
use std::path::Path;

/// One series of a log–log chart.
#[derive(Debug, Clone, PartialEq)]
pub struct LogSeries {
    /// Legend label.
    pub label: String,
    /// Colour index into the palette.
    pub colour: usize,
    /// Marker.
    pub marker: Marker,
    /// (x, y) points, both > 0 (others are not drawn).
    pub points: Vec<(f64, f64)>,
    /// Half-height of each point's error bar (same length as `points`), if any.
    pub errors: Option<Vec<f64>>,
    /// Text drawn beside each point (same length as `points`), if any.
    pub point_labels: Option<Vec<String>>,
}

/// A log–log chart.
#[derive(Debug, Clone, PartialEq)]
pub struct LogChart {
    /// Title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// The series.
    pub series: Vec<LogSeries>,
    /// Dashed horizontal guides (y, legend label).
    pub horizontal_guides: Vec<(f64, String)>,
    /// Dashed vertical guides (x, legend label).
    pub vertical_guides: Vec<(f64, String)>,
    /// Axis ranges (each bound > 0).
    pub x_range: (f64, f64),
    /// y-axis range.
    pub y_range: (f64, f64),
}

/// Draws `chart` into a PNG of `size` pixels at `path`. Points and bars are clamped
/// to the axis ranges, so a value beyond them sits on the frame.
pub fn draw_log_chart(path: &Path, chart: &LogChart, size: (u32, u32)) -> anyhow::Result<()> {
    register_font();
    let root = BitMapBackend::new(path, size).into_drawing_area();
    let err = |e: &dyn std::fmt::Display| anyhow::anyhow!("drawing {}: {e}", path.display());
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let ((x0, x1), (y0, y1)) = (chart.x_range, chart.y_range);
    let mut plot = ChartBuilder::on(&root)
        .caption(&chart.title, (FAMILY, 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(|e| err(&e))?;
    plot.configure_mesh()
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(|e| err(&e))?;
    let grey = RGBColor(110, 110, 110);
    let guides = chart
        .horizontal_guides
        .iter()
        .map(|(y, l)| ([(x0, *y), (x1, *y)], l))
        .chain(
            chart
                .vertical_guides
                .iter()
                .map(|(x, l)| ([(*x, y0), (*x, y1)], l)),
        );
    for (line, label) in guides {
        plot.draw_series(DashedLineSeries::new(line, 8, 6, grey.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(label.as_str())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], grey.stroke_width(2)));
    }
    let clamp = |(x, y): (f64, f64)| (x.clamp(x0, x1), y.clamp(y0, y1));
    for s in &chart.series {
        let c = colour(s.colour);
        let keep = |p: &(f64, f64)| p.0 > 0.0 && p.1 > 0.0 && p.0.is_finite() && p.1.is_finite();
        if let Some(e) = &s.errors {
            let bars = s
                .points
                .iter()
                .zip(e)
                .filter(|(p, d)| keep(p) && d.is_finite());
            plot.draw_series(bars.map(|(&(x, y), &d)| {
                let (x, y) = clamp((x, y));
                let (lo, hi) = ((y - d).clamp(y0, y1), (y + d).clamp(y0, y1));
                ErrorBar::new_vertical(x, lo, y, hi, c.mix(0.6).stroke_width(1), 6)
            }))
            .map_err(|e| err(&e))?;
        }
        let points: Vec<(f64, f64)> = s.points.iter().copied().filter(keep).map(clamp).collect();
        let fill = ShapeStyle::from(&c).filled();
        let line = c.stroke_width(2);
        let label = s.label.as_str();
        // One concrete element type per marker (plotters' series are typed).
        macro_rules! marked {
            ($shape:ident, $size:expr, $style:expr) => {{
                let style = $style;
                plot.draw_series(points.iter().map(|&p| $shape::new(p, $size, style)))
                    .map_err(|e| err(&e))?
                    .label(label)
                    .legend(move |(x, y)| $shape::new((x + 10, y), $size, style));
            }};
        }
        match s.marker {
            Marker::Circle => marked!(Circle, 5, fill),
            Marker::Triangle => marked!(TriangleMarker, 7, fill),
            Marker::Cross => marked!(Cross, 6, line),
            Marker::Square => marked!(Circle, 6, line),
        }
        if let Some(texts) = &s.point_labels {
            let font = (FAMILY, 13).into_font().color(&RGBColor(60, 60, 60));
            let labelled = s.points.iter().zip(texts).filter(|(p, _)| keep(p));
            plot.draw_series(labelled.map(|(&p, t)| Text::new(t.clone(), clamp(p), font.clone())))
                .map_err(|e| err(&e))?;
        }
    }
    plot.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FAMILY, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
