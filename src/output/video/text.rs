//! Text on video frames: glyphs of the embedded DejaVu Sans (assets/, Bitstream Vera
//! licence) rasterised with antialiasing by `ab_glyph` and blended onto the pixmap.

use crate::output::colormap::Rgb;
use crate::output::raster::Canvas;
use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};

/// The embedded font.
const FONT: &[u8] = include_bytes!("../../../assets/DejaVuSans.ttf");

/// Where a text's anchor point is along its line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Align {
    /// The text starts at the anchor.
    Left,
    /// The text is centred on the anchor.
    Centre,
    /// The text ends at the anchor.
    Right,
}

/// Draws text in one font.
pub struct TextPainter {
    font: FontRef<'static>,
}

impl Default for TextPainter {
    fn default() -> Self {
        Self::new()
    }
}

impl TextPainter {
    /// The painter of the embedded font.
    pub fn new() -> Self {
        // The font is compiled in; a test parses it.
        let font = FontRef::try_from_slice(FONT).expect("the embedded DejaVu Sans parses");
        TextPainter { font }
    }

    /// Advance width of `text` at `size` [px].
    pub fn width(&self, text: &str, size: f32) -> f32 {
        let font = self.font.as_scaled(PxScale::from(size));
        let mut width = 0.0;
        let mut last = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(prev) = last {
                width += font.kern(prev, id);
            }
            width += font.h_advance(id);
            last = Some(id);
        }
        width
    }

    /// Height of capital letters at `size` [px] (for vertical centring).
    pub fn cap_height(&self, size: f32) -> f32 {
        0.73 * size
    }

    /// Draws `text` anchored at `(x, baseline)` [px]: its baseline on that row, its
    /// start, middle or end (`align`) at x.
    pub fn draw(
        &self,
        canvas: &mut Canvas,
        text: &str,
        (x, baseline): (f32, f32),
        size: f32,
        color: Rgb,
        align: Align,
    ) {
        let scale = PxScale::from(size);
        let font = self.font.as_scaled(scale);
        let mut caret = match align {
            Align::Left => x,
            Align::Centre => x - 0.5 * self.width(text, size),
            Align::Right => x - self.width(text, size),
        };
        let mut last = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(prev) = last {
                caret += font.kern(prev, id);
            }
            let glyph = id.with_scale_and_position(scale, point(caret, baseline));
            caret += font.h_advance(id);
            last = Some(id);
            let Some(outline) = self.font.outline_glyph(glyph) else {
                continue;
            };
            let bounds = outline.px_bounds();
            let (x0, y0) = (bounds.min.x as i32, bounds.min.y as i32);
            outline.draw(|gx, gy, coverage| {
                canvas.blend(x0 + gx as i32, y0 + gy as i32, color, coverage);
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_font_draws_visible_text() {
        let p = TextPainter::new();
        assert!(p.width("distance", 20.0) > p.width("d", 20.0));
        let mut pixmap = Canvas::new(120, 40);
        p.draw(
            &mut pixmap,
            "Hello",
            (60.0, 30.0),
            24.0,
            [255, 255, 255],
            Align::Centre,
        );
        let lit = pixmap.rgb().chunks_exact(3).filter(|c| c[0] > 128).count();
        assert!(lit > 50, "{lit} lit pixels");
        // Centred: as much ink left of the middle as right of it, within a glyph.
        let ink_x: Vec<usize> = pixmap
            .rgb()
            .chunks_exact(3)
            .enumerate()
            .filter(|(_, c)| c[0] > 128)
            .map(|(i, _)| i % 120)
            .collect();
        let (lo, hi) = (*ink_x.iter().min().unwrap(), *ink_x.iter().max().unwrap());
        assert!(
            (lo as i32 + hi as i32 - 120).abs() < 6,
            "ink from {lo} to {hi}"
        );
    }
}
