//! The overlay text at the top left of the particles: sliding distance and regime, on a
//! translucent box so that it reads over any colour.

use super::layout::Layout;
use super::picture::Picture;
use super::style::Theme;
use super::text::{Align, TextPainter};
use crate::output::raster::Canvas;

/// The lines of the overlay of `picture`.
pub fn lines(picture: &Picture) -> Vec<String> {
    let mut out = Vec::new();
    if let Some(d) = picture.distance {
        out.push(format!("sliding distance {d:.2} L"));
    }
    if let Some(r) = picture.regime {
        out.push(format!("regime: {r}"));
    }
    out
}

/// Draws the overlay inside `layout.view`.
pub fn draw(
    pixmap: &mut Canvas,
    layout: &Layout,
    theme: &Theme,
    text: &TextPainter,
    picture: &Picture,
) {
    let lines = lines(picture);
    if lines.is_empty() {
        return;
    }
    let size = layout.text_size;
    let pad = 0.5 * size;
    let step = 1.35 * size;
    let width = lines
        .iter()
        .map(|l| text.width(l, size))
        .fold(0.0, f32::max);
    let (x, y) = (layout.view.x + pad, layout.view.y + pad);
    let height = step * lines.len() as f32 + 0.6 * pad;
    pixmap.fill_rect(x, y, width + 2.0 * pad, height, theme.background, 0.7);
    for (k, l) in lines.iter().enumerate() {
        let baseline = y + 0.5 * pad + step * (k as f32 + 1.0) - 0.3 * size;
        text.draw(
            pixmap,
            l,
            (x + pad, baseline),
            size,
            theme.foreground,
            Align::Left,
        );
    }
}
