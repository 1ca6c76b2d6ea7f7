//! The frame being drawn: opaque RGB pixels, row by row from the top (ffmpeg's
//! `rgb24`, PNG's RGB8), with the few antialiased primitives a video frame needs:
//! blending by coverage, rectangles with fractional edges, and straight strokes.

use crate::output::colormap::Rgb;
use std::path::Path;

/// An opaque RGB image.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Canvas {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Canvas {
    /// A black `width` × `height` canvas.
    pub fn new(width: u32, height: u32) -> Self {
        Canvas {
            width,
            height,
            rgb: vec![0; 3 * width as usize * height as usize],
        }
    }

    /// Width \[px\].
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height \[px\].
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The pixels, 3 bytes each, row by row from the top.
    pub fn rgb(&self) -> &[u8] {
        &self.rgb
    }

    /// The colour of pixel (x, y).
    pub fn pixel(&self, x: u32, y: u32) -> Rgb {
        let k = 3 * (y as usize * self.width as usize + x as usize);
        [self.rgb[k], self.rgb[k + 1], self.rgb[k + 2]]
    }

    /// Paints every pixel `color`.
    pub fn fill(&mut self, color: Rgb) {
        for px in self.rgb.chunks_exact_mut(3) {
            px.copy_from_slice(&color);
        }
    }

    /// Blends `color` over pixel (x, y) with `coverage` in [0, 1]; pixels outside the
    /// canvas are ignored.
    #[inline]
    pub fn blend(&mut self, x: i32, y: i32, color: Rgb, coverage: f32) {
        if x < 0 || y < 0 || x >= self.width as i32 || y >= self.height as i32 || coverage <= 0.0 {
            return;
        }
        let k = 3 * (y as usize * self.width as usize + x as usize);
        let px = &mut self.rgb[k..k + 3];
        if coverage >= 1.0 {
            px.copy_from_slice(&color);
            return;
        }
        for (old, new) in px.iter_mut().zip(color) {
            let o = *old as f32;
            // + 0.5 and truncation: rounding without a libm call.
            *old = (o + coverage * (new as f32 - o) + 0.5) as u8;
        }
    }

    /// Fills the rectangle (x, y, w, h) \[px\] with `color` at `alpha`; pixels the
    /// rectangle covers in part are blended by the part covered.
    pub fn fill_rect(&mut self, x: f32, y: f32, w: f32, h: f32, color: Rgb, alpha: f32) {
        if !(w > 0.0 && h > 0.0) {
            return;
        }
        let (x1, y1) = (x + w, y + h);
        let cols = (x.floor().max(0.0) as i32)..(x1.ceil().min(self.width as f32) as i32);
        let rows = (y.floor().max(0.0) as i32)..(y1.ceil().min(self.height as f32) as i32);
        let overlap =
            |p: i32, lo: f32, hi: f32| (hi.min(p as f32 + 1.0) - lo.max(p as f32)).max(0.0);
        for py in rows {
            let cy = overlap(py, y, y1);
            for px in cols.clone() {
                self.blend(px, py, color, alpha * cy * overlap(px, x, x1));
            }
        }
    }

    /// Strokes the segment from `a` to `b` \[px\], `width` wide, with round ends: each
    /// pixel is covered by `clamp(width/2 + 1/2 − d, 0, 1)`, d its centre's distance to
    /// the segment.
    pub fn stroke(&mut self, a: (f32, f32), b: (f32, f32), width: f32, color: Rgb, alpha: f32) {
        let reach = 0.5 * width + 0.5;
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len2 = dx * dx + dy * dy;
        let x0 = (a.0.min(b.0) - reach).floor() as i32;
        let x1 = (a.0.max(b.0) + reach).ceil() as i32;
        let y0 = (a.1.min(b.1) - reach).floor() as i32;
        let y1 = (a.1.max(b.1) + reach).ceil() as i32;
        if !(x0 < self.width as i32 && y0 < self.height as i32 && x1 >= 0 && y1 >= 0) {
            return;
        }
        for py in y0.max(0)..=y1.min(self.height as i32 - 1) {
            for px in x0.max(0)..=x1.min(self.width as i32 - 1) {
                let (cx, cy) = (px as f32 + 0.5 - a.0, py as f32 + 0.5 - a.1);
                let t = if len2 > 0.0 {
                    ((cx * dx + cy * dy) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                let (ex, ey) = (cx - t * dx, cy - t * dy);
                let coverage = (reach - (ex * ex + ey * ey).sqrt()).min(1.0);
                if coverage > 0.0 {
                    self.blend(px, py, color, alpha * coverage);
                }
            }
        }
    }

    /// Writes the canvas as an 8-bit RGB PNG file.
    pub fn save_png(&self, path: &Path) -> anyhow::Result<()> {
        let file = std::fs::File::create(path)
            .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", path.display()))?;
        let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        writer
            .write_image_data(&self.rgb)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blending_mixes_by_coverage_and_ignores_outside() {
        let mut c = Canvas::new(4, 2);
        c.blend(1, 1, [200, 100, 0], 0.5);
        c.blend(9, 9, [200, 100, 0], 1.0);
        c.blend(-1, 0, [200, 100, 0], 1.0);
        assert_eq!(c.pixel(1, 1), [100, 50, 0]);
        assert_eq!(c.pixel(0, 0), [0, 0, 0]);
        assert_eq!(c.rgb().len(), 24);
        assert_eq!(&c.rgb()[15..18], &[100, 50, 0]);
    }

    #[test]
    fn rectangles_cover_their_area_with_soft_edges() {
        let mut c = Canvas::new(10, 10);
        c.fill_rect(2.5, 2.0, 4.0, 3.0, [200, 200, 200], 1.0);
        assert_eq!(c.pixel(3, 3), [200, 200, 200]);
        assert_eq!(c.pixel(2, 3), [100, 100, 100]);
        assert_eq!(c.pixel(6, 3), [100, 100, 100]);
        assert_eq!(c.pixel(3, 5), [0, 0, 0]);
        let ink: f64 = c.rgb().iter().map(|&v| v as f64 / 200.0).sum::<f64>() / 3.0;
        assert!((ink - 12.0).abs() < 0.05, "{ink}");
    }

    #[test]
    fn strokes_are_as_wide_as_asked() {
        let mut c = Canvas::new(40, 40);
        c.stroke((5.0, 20.0), (35.0, 20.0), 2.0, [255, 255, 255], 1.0);
        assert_eq!(c.pixel(20, 19), [255, 255, 255]);
        assert_eq!(c.pixel(20, 20), [255, 255, 255]);
        assert_eq!(c.pixel(20, 17), [0, 0, 0]);
        // Diagonal: the ink is length × width, within the ends' rounding.
        let mut d = Canvas::new(40, 40);
        d.stroke((5.0, 5.0), (35.0, 35.0), 2.0, [255, 255, 255], 1.0);
        let ink: f64 = d.rgb().iter().map(|&v| v as f64 / 255.0).sum::<f64>() / 3.0;
        let want = 2.0 * 30.0 * 2f64.sqrt() + std::f64::consts::PI;
        assert!((ink - want).abs() < 0.05 * want, "{ink} vs {want}");
    }

    #[test]
    fn png_files_hold_the_pixels() {
        let dir = tempfile::tempdir().unwrap();
        let mut c = Canvas::new(3, 2);
        c.fill([1, 2, 3]);
        let path = dir.path().join("c.png");
        c.save_png(&path).unwrap();
        let decoder = png::Decoder::new(std::fs::File::open(&path).unwrap());
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (3, 2));
        assert_eq!(&buf[..6], &[1, 2, 3, 1, 2, 3]);
    }
}
