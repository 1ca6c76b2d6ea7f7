//! Discs drawn into an image on the CPU, in order (painter's algorithm), with the
//! antialiased disc kernel of the videos ([`crate::output::raster`]).
//!
//! Why not one egui shape per particle: the paper's system has 35 000 particles, and
//! tessellating that many circles every redraw costs tens of milliseconds, which with
//! software OpenGL would keep the panel under 20 redraws per second. An image is drawn
//! once per new frame or view change, and a redraw only puts it on a quad.

use super::display_frame::Disc;
use crate::output::colormap::Rgb;
use crate::output::raster::{fill_disc, Canvas};

/// Where the world is in the image: pixel = (world − origin) × scale, y pointing down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewTransform {
    /// World point at the image's top-left corner \[L\].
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

/// Draws `discs` (in order: later ones cover earlier ones) of a box periodic along x
/// with length `length_x` \[L\]: a disc that crosses x = 0 or x = L_x is drawn again on
/// the other side, and the canvas outside 0 ≤ x < L_x is painted `background`. `colors`
/// overrides the discs' own colours when not empty (same order).
pub fn draw_discs(
    canvas: &mut Canvas,
    discs: &[Disc],
    colors: &[Rgb],
    length_x: f64,
    view: &ViewTransform,
    background: Rgb,
) {
    let height = canvas.height() as f64;
    for (k, d) in discs.iter().enumerate() {
        let color = colors.get(k).copied().unwrap_or(d.color);
        let (x, y, r) = (d.x as f64, d.y as f64, d.radius as f64);
        let [cx, cy] = view.to_pixel(x, y);
        let rp = r * view.scale;
        if cy + rp < 0.0 || cy - rp > height {
            continue;
        }
        let mut disc_at = |cx: f64| fill_disc(canvas, cx as f32, cy as f32, rp as f32, color);
        disc_at(cx);
        if x - r < 0.0 {
            disc_at(cx + length_x * view.scale);
        }
        if x + r > length_x {
            disc_at(cx - length_x * view.scale);
        }
    }
    // Outside 0 ≤ x < L_x: the background again (discs and images spill over).
    let (w, h) = (canvas.width() as f32, canvas.height() as f32);
    let left = view.to_pixel(0.0, 0.0)[0] as f32;
    let right = view.to_pixel(length_x, 0.0)[0] as f32;
    canvas.fill_rect(0.0, 0.0, left.clamp(0.0, w), h, background, 1.0);
    canvas.fill_rect(
        right.clamp(0.0, w),
        0.0,
        w - right.clamp(0.0, w),
        h,
        background,
        1.0,
    );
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
    fn blank() -> Canvas {
        let mut c = Canvas::new(100, 100);
        c.fill(BG);
        c
    }

    fn unit_view() -> ViewTransform {
        ViewTransform {
            origin: [0.0, 1.0],
            scale: 100.0,
        }
    }

    #[test]
    fn a_disc_covers_its_area_and_no_more() {
        let mut r = blank();
        draw_discs(
            &mut r,
            &[disc(0.5, 0.5, 0.2, RED)],
            &[],
            1.0,
            &unit_view(),
            BG,
        );
        // The covered area, from the red channel (coverage × 200): π r², r = 20 px.
        let covered: f64 = (0..100)
            .flat_map(|y| (0..100).map(move |x| (x, y)))
            .map(|(x, y)| r.pixel(x, y)[0] as f64 / RED[0] as f64)
            .sum();
        let area = std::f64::consts::PI * 400.0;
        assert!((covered - area).abs() < 0.01 * area, "{covered} vs {area}");
        assert_eq!(r.pixel(50, 50), RED);
        // The top edge, one pixel wide: pixel centres ≤ 19.5 px from the centre are
        // fully covered, those ≥ 20.5 px not at all (the column x = 50 is 0.5 px off).
        assert_eq!(r.pixel(50, 31), RED);
        assert!(r.pixel(50, 30)[0] > 190, "{:?}", r.pixel(50, 30));
        assert_eq!(r.pixel(50, 29), BG);
    }

    #[test]
    fn y_points_up_in_the_world_and_down_in_the_image() {
        let mut r = blank();
        draw_discs(
            &mut r,
            &[disc(0.5, 0.9, 0.05, RED)],
            &[],
            1.0,
            &unit_view(),
            BG,
        );
        assert_eq!(r.pixel(50, 10), RED);
        assert_eq!(r.pixel(50, 90), BG);
        let v = unit_view();
        let [px, py] = v.to_pixel(0.25, 0.75);
        assert_eq!(v.to_world(px, py), [0.25, 0.75]);
    }

    #[test]
    fn later_discs_cover_earlier_ones() {
        let mut r = blank();
        let discs = [disc(0.5, 0.5, 0.1, RED), disc(0.55, 0.5, 0.1, BLUE)];
        draw_discs(&mut r, &discs, &[], 1.0, &unit_view(), BG);
        assert_eq!(r.pixel(52, 50), BLUE);
        assert_eq!(r.pixel(42, 50), RED);
        let mut r = blank();
        draw_discs(&mut r, &discs, &[BLUE, RED], 1.0, &unit_view(), BG);
        assert_eq!(r.pixel(52, 50), RED, "override colours");
    }

    #[test]
    fn a_disc_across_the_periodic_edge_shows_on_both_sides_and_not_outside() {
        // The box is 0.8 L wide, drawn in a 100 px image: nothing right of 80 px.
        let mut r = blank();
        draw_discs(
            &mut r,
            &[disc(0.02, 0.5, 0.05, RED)],
            &[],
            0.8,
            &unit_view(),
            BG,
        );
        assert_eq!(r.pixel(2, 50), RED);
        assert_eq!(r.pixel(79, 50), RED, "image across x = L_x");
        assert_eq!(r.pixel(81, 50), BG, "outside the box");
    }
}
