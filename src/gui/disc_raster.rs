//! Discs drawn into an RGBA image on the CPU, in order (painter's algorithm).
//!
//! Why not one egui shape per particle: the paper's system has 35 000 particles, and
//! tessellating that many circles every redraw costs tens of milliseconds, which with
//! software OpenGL would keep the panel under 20 redraws per second. An image is drawn
//! once per new frame or view change, and a redraw only puts it on a quad.

use super::display_frame::Disc;
use crate::output::colormap::{darken, Rgb};

/// Brightness of a disc's one-pixel rim relative to its fill, so that touching
/// particles stay apart [-].
const RIM_SHADE: f64 = 0.7;

/// Smallest radius in pixels that gets a rim [px].
const RIM_MIN_RADIUS: f32 = 2.5;

/// Where the world is in the image: pixel = (world − origin) × scale, y pointing down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewTransform {
    /// World point at the image's top-left corner [L].
    pub origin: [f64; 2],
    /// Pixels per unit length [px/L].
    pub scale: f64,
}

impl ViewTransform {
    /// Pixel coordinates of a world point.
    pub fn to_pixel(&self, x: f64, y: f64) -> [f64; 2] {
        [
            (x - self.origin[0]) * self.scale,
            (self.origin[1] - y) * self.scale,
        ]
    }

    /// World point of a pixel position.
    pub fn to_world(&self, px: f64, py: f64) -> [f64; 2] {
        [
            self.origin[0] + px / self.scale,
            self.origin[1] - py / self.scale,
        ]
    }
}

/// An RGBA image, rows from the top.
#[derive(Debug, Clone, PartialEq)]
pub struct Raster {
    /// Width [px].
    pub width: usize,
    /// Height [px].
    pub height: usize,
    /// RGBA bytes, row-major.
    pub rgba: Vec<u8>,
}

impl Raster {
    /// An image filled with `background`.
    pub fn new(width: usize, height: usize, background: Rgb) -> Self {
        let mut rgba = Vec::with_capacity(4 * width * height);
        for _ in 0..width * height {
            rgba.extend_from_slice(&[background[0], background[1], background[2], 255]);
        }
        Raster {
            width,
            height,
            rgba,
        }
    }

    /// The colour at pixel (x, y).
    pub fn pixel(&self, x: usize, y: usize) -> Rgb {
        let k = 4 * (y * self.width + x);
        [self.rgba[k], self.rgba[k + 1], self.rgba[k + 2]]
    }

    /// Fills a disc of centre (cx, cy) and radius r [px] (pixel centres inside it),
    /// with a darker rim one pixel wide when the disc is large enough; pixels outside
    /// the columns [clip_x.0, clip_x.1) are left alone.
    pub fn disc(&mut self, cx: f64, cy: f64, r: f64, color: Rgb, clip_x: (f64, f64)) {
        let rim = darken(color, RIM_SHADE);
        let with_rim = r >= RIM_MIN_RADIUS as f64;
        let inner2 = if with_rim { (r - 1.0) * (r - 1.0) } else { f64::INFINITY };
        let r2 = r * r;
        let x0 = (cx - r).max(clip_x.0.max(0.0)).floor() as i64;
        let x1 = (cx + r).min(clip_x.1.min(self.width as f64)).ceil() as i64;
        let y0 = (cy - r).max(0.0).floor() as i64;
        let y1 = (cy + r).min(self.height as f64).ceil() as i64;
        for py in y0.max(0)..y1.min(self.height as i64) {
            let dy = py as f64 + 0.5 - cy;
            let row = py as usize * self.width;
            for px in x0.max(0)..x1.min(self.width as i64) {
                let fx = px as f64 + 0.5;
                if fx < clip_x.0 || fx >= clip_x.1 {
                    continue;
                }
                let dx = fx - cx;
                let d2 = dx * dx + dy * dy;
                if d2 <= r2 {
                    let c = if d2 > inner2 { rim } else { color };
                    let k = 4 * (row + px as usize);
                    self.rgba[k..k + 3].copy_from_slice(&c);
                }
            }
        }
    }
}

/// Draws `discs` (in order: later ones cover earlier ones) of a box periodic along x
/// with length `length_x` [L]: a disc that crosses x = 0 or x = L_x is drawn again on
/// the other side, and nothing is drawn outside 0 ≤ x < L_x. `colors` overrides the
/// discs' own colours when not empty (same order).
pub fn draw_discs(
    raster: &mut Raster,
    discs: &[Disc],
    colors: &[Rgb],
    length_x: f64,
    view: &ViewTransform,
) {
    let clip = (view.to_pixel(0.0, 0.0)[0], view.to_pixel(length_x, 0.0)[0]);
    for (k, d) in discs.iter().enumerate() {
        let color = colors.get(k).copied().unwrap_or(d.color);
        let (x, y, r) = (d.x as f64, d.y as f64, d.radius as f64);
        let [cx, cy] = view.to_pixel(x, y);
        let rp = r * view.scale;
        if cy + rp < 0.0 || cy - rp > raster.height as f64 {
            continue;
        }
        raster.disc(cx, cy, rp, color, clip);
        if x - r < 0.0 {
            raster.disc(cx + length_x * view.scale, cy, rp, color, clip);
        }
        if x + r > length_x {
            raster.disc(cx - length_x * view.scale, cy, rp, color, clip);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BG: Rgb = [0, 0, 0];
    const RED: Rgb = [200, 0, 0];
    const BLUE: Rgb = [0, 0, 200];

    fn disc(x: f32, y: f32, radius: f32, color: Rgb) -> Disc {
        Disc {
            x,
            y,
            radius,
            color,
        }
    }

    /// 100 px per L, the world's (0, 1) at the top-left: the unit box fills 100×100 px.
    fn unit_view() -> ViewTransform {
        ViewTransform {
            origin: [0.0, 1.0],
            scale: 100.0,
        }
    }

    #[test]
    fn a_disc_covers_its_area_and_no_more() {
        let mut r = Raster::new(100, 100, BG);
        draw_discs(&mut r, &[disc(0.5, 0.5, 0.2, RED)], &[], 1.0, &unit_view());
        let filled = (0..100)
            .flat_map(|y| (0..100).map(move |x| (x, y)))
            .filter(|&(x, y)| r.pixel(x, y) != BG)
            .count() as f64;
        // π r² with r = 20 px; a pixel-centre count is within a few rim lengths.
        let area = std::f64::consts::PI * 400.0;
        assert!((filled - area).abs() < 0.02 * area, "{filled} vs {area}");
        assert_eq!(r.pixel(50, 50), RED);
        // The top edge: pixel centres 19.5 px above the centre are inside, 20.5 are not.
        assert_eq!(r.pixel(50, 30), darken(RED, RIM_SHADE), "rim at the top edge");
        assert_eq!(r.pixel(50, 29), BG);
    }

    #[test]
    fn y_points_up_in_the_world_and_down_in_the_image() {
        let mut r = Raster::new(100, 100, BG);
        draw_discs(&mut r, &[disc(0.5, 0.9, 0.05, RED)], &[], 1.0, &unit_view());
        assert_eq!(r.pixel(50, 10), RED);
        assert_eq!(r.pixel(50, 90), BG);
        let v = unit_view();
        let [px, py] = v.to_pixel(0.25, 0.75);
        assert_eq!(v.to_world(px, py), [0.25, 0.75]);
    }

    #[test]
    fn later_discs_cover_earlier_ones() {
        let mut r = Raster::new(100, 100, BG);
        let discs = [disc(0.5, 0.5, 0.1, RED), disc(0.55, 0.5, 0.1, BLUE)];
        draw_discs(&mut r, &discs, &[], 1.0, &unit_view());
        assert_eq!(r.pixel(52, 50), BLUE);
        assert_eq!(r.pixel(42, 50), RED);
        let mut r = Raster::new(100, 100, BG);
        draw_discs(&mut r, &discs, &[BLUE, RED], 1.0, &unit_view());
        assert_eq!(r.pixel(52, 50), RED, "override colours");
    }

    #[test]
    fn a_disc_across_the_periodic_edge_shows_on_both_sides_and_not_outside() {
        // The box is 0.8 L wide, drawn in a 100 px image: nothing right of 80 px.
        let mut r = Raster::new(100, 100, BG);
        draw_discs(&mut r, &[disc(0.02, 0.5, 0.05, RED)], &[], 0.8, &unit_view());
        assert_eq!(r.pixel(2, 50), RED);
        assert_eq!(r.pixel(79, 50), RED, "image across x = L_x");
        assert_eq!(r.pixel(81, 50), BG, "outside the box");
    }
}
