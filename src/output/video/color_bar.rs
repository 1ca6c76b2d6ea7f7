//! The colour bar: the initial-height colormap (the viewer's, bands included) as a
//! vertical strip beside the particles, bottom to top, with its range labelled in L.

use super::layout::Layout;
use super::style::Theme;
use super::text::{Align, TextPainter};
use crate::output::colormap::HeightColors;
use crate::output::raster::Canvas;

/// Draws the bar in `layout.color_bar` (nothing when the layout has none).
pub fn draw(
    pixmap: &mut Canvas,
    layout: &Layout,
    theme: &Theme,
    text: &TextPainter,
    colors: &HeightColors,
) {
    let Some(bar) = layout.color_bar else {
        return;
    };
    let (top, bottom) = (bar.y.round() as i32, bar.bottom().round() as i32);
    let rows = (bottom - top).max(1);
    for row in top..bottom {
        let t = 1.0 - ((row - top) as f64 + 0.5) / rows as f64;
        let c = colors.color(colors.lo + t * (colors.hi - colors.lo));
        pixmap.fill_rect(bar.x, row as f32, bar.w, 1.0, c, 1.0);
    }
    let size = 0.8 * layout.text_size;
    let tick = 0.3 * layout.text_size;
    let label_x = bar.right() + tick + 0.25 * size;
    for t in [0.0, 0.5, 1.0] {
        let y = bar.bottom() - t as f32 * bar.h;
        pixmap.fill_rect(bar.right(), y - 0.5, tick, 1.0, theme.muted, 1.0);
        let value = colors.lo + t * (colors.hi - colors.lo);
        let baseline = y + 0.5 * text.cap_height(size);
        text.draw(
            pixmap,
            &format!("{value:.2}"),
            (label_x, baseline),
            size,
            theme.foreground,
            Align::Left,
        );
    }
    text.draw(
        pixmap,
        "initial y [L]",
        (bar.x, bar.y - 0.5 * size),
        size,
        theme.foreground,
        Align::Left,
    );
}
