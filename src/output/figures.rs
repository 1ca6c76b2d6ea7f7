//! Figures as PNG and SVG (plotters), from plain data: line and scatter charts with
//! error bars, markers and an optional line of equality. Text is drawn with the DejaVu
//! Sans font embedded from `assets/` (no system font needed).

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// The embedded font (DejaVu Sans, Bitstream Vera licence: `assets/DejaVuSans-LICENSE.txt`).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");
pub(super) const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (900, 620);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mark {
    /// A line through the points.
    Line,
    /// Points with a marker.
    Points(Marker),
    /// A line through points with a marker.
    LinePoints(Marker),
}

/// Point markers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// Filled circle.
    Circle,
    /// Filled triangle.
    Triangle,
    /// Cross.
    Cross,
    /// Open square.
    Square,
}

/// One data series.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend label (empty: not in the legend).
    pub label: String,
    /// Colour index into the palette.
    pub colour: usize,
    /// Opacity in [0, 1].
    pub opacity: f64,
    /// How it is drawn.
    pub mark: Mark,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Half-height of a vertical error bar per point (same length as `points`), if any.
    pub errors: Option<Vec<f64>>,
}

/// A chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
    /// Draw the line y = x.
    pub equality_line: bool,
    /// Fixed y range (else from the data).
    pub y_range: Option<(f64, f64)>,
}

/// A colour-blind-safe palette (Okabe–Ito).
const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

pub(super) fn colour(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

pub(super) fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid TrueType font shipped with the source.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

/// The data range with 5% padding, never empty.
fn padded(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo < 1e-12 * hi.abs().max(1e-300) {
        let d = if hi == 0.0 { 1.0 } else { 0.1 * hi.abs() };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, f: &Figure) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("drawing failed: {e:?}");
    root.fill(&WHITE).map_err(err)?;
    let xs = f.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let (mut x0, mut x1) = padded(xs);
    let ys = f.series.iter().flat_map(|s| {
        s.points.iter().enumerate().flat_map(move |(k, p)| {
            let e = s.errors.as_ref().map_or(0.0, |e| e[k]);
            [p.1 - e, p.1 + e]
        })
    });
    let (mut y0, mut y1) = f.y_range.unwrap_or_else(|| padded(ys));
    if f.equality_line {
        // A square range covering both axes, so the line is the diagonal.
        let (lo, hi) = (x0.min(y0), x1.max(y1));
        (x0, x1, y0, y1) = (lo, hi, lo, hi);
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(&f.title, (FAMILY, 22))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(&f.x_label)
        .y_desc(&f.y_label)
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    if f.equality_line {
        chart
            .draw_series(LineSeries::new(
                [(x0, x0), (x1, x1)],
                ShapeStyle::from(&RGBColor(120, 120, 120)).stroke_width(1),
            ))
            .map_err(err)?
            .label("p_T = τ_m ρ_TBL/ρ0")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(120, 120, 120)));
    }
    let mut any_label = f.equality_line;
    for s in &f.series {
        let c = colour(s.colour).mix(s.opacity);
        let line = ShapeStyle::from(&c).stroke_width(2);
        let fill = ShapeStyle::from(&c).filled();
        if let Some(e) = &s.errors {
            chart
                .draw_series(s.points.iter().zip(e).map(|(&(x, y), &d)| {
                    ErrorBar::new_vertical(x, y - d, y, y + d, ShapeStyle::from(&c), 8)
                }))
                .map_err(err)?;
        }
        let marker = match s.mark {
            Mark::Line => None,
            Mark::Points(m) | Mark::LinePoints(m) => Some(m),
        };
        if matches!(s.mark, Mark::Line | Mark::LinePoints(_)) {
            let drawn = chart
                .draw_series(LineSeries::new(s.points.iter().copied(), line))
                .map_err(err)?;
            if !s.label.is_empty() && marker.is_none() {
                any_label = true;
                drawn
                    .label(&s.label)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], line));
            }
        }
        if let Some(m) = marker {
            let label = !s.label.is_empty();
            any_label |= label;
            // One concrete element type per marker (plotters' series are typed).
            macro_rules! markers {
                ($shape:ident, $size:expr, $style:expr) => {{
                    let style = $style;
                    let drawn = chart
                        .draw_series(s.points.iter().map(|&p| $shape::new(p, $size, style)))
                        .map_err(err)?;
                    if label {
                        drawn
                            .label(&s.label)
                            .legend(move |(x, y)| $shape::new((x + 10, y), $size, style));
                    }
                }};
            }
            match m {
                Marker::Circle => markers!(Circle, 5, fill),
                Marker::Triangle => markers!(TriangleMarker, 7, fill),
                Marker::Cross => markers!(Cross, 6, line),
                Marker::Square => markers!(Circle, 6, line),
            }
        }
    }
    if any_label {
        chart
            .configure_series_labels()
            .label_font((FAMILY, 15))
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(160, 160, 160))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(err)?;
    }
    root.present().map_err(err)?;
    Ok(())
}

/// Writes `<stem>.png` and `<stem>.svg`.
pub fn write_figure(stem: &Path, f: &Figure) -> anyhow::Result<()> {
    register_font();
    let png = stem.with_extension("png");
    draw(BitMapBackend::new(&png, SIZE).into_drawing_area(), f)
        .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    let svg = stem.with_extension("svg");
    draw(SVGBackend::new(&svg, SIZE).into_drawing_area(), f)
        .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    Ok(())
}
