//! Antialiased filled discs, the particles' kernel. A frame of the paper's system has
//! 3.5e4 discs of a few pixels; a general path filler (tiny-skia's `fill_path`:
//! Bézier circle, edge list, supersampling) spent ≈ 30 µs on each, 1 s per frame, on
//! this machine. Here each pixel of the disc's bounding box gets the coverage
//! `clamp(r + ½ − d, 0, 1)`, d the distance of the pixel centre to the disc centre
//! (exact inside and outside, a linear ramp one pixel wide across the edge), which
//! costs well under a microsecond per disc.

use super::canvas::Canvas;
use crate::output::colormap::Rgb;

/// Fills the disc of centre (cx, cy) and radius `r` \[px\] with `color`, blended by
/// coverage over the opaque pixmap. Discs smaller than a pixel are one pixel whose
/// coverage is their area.
pub fn fill_disc(canvas: &mut Canvas, cx: f32, cy: f32, r: f32, color: Rgb) {
    let (w, h) = (canvas.width() as i32, canvas.height() as i32);
    if !(r > 0.0 && cx.is_finite() && cy.is_finite()) {
        return;
    }
    let mut put = |x: i32, y: i32, coverage: f32| canvas.blend(x, y, color, coverage);
    if r < 0.5 {
        let (x, y) = (cx.floor() as i32, cy.floor() as i32);
        if (0..w).contains(&x) && (0..h).contains(&y) {
            put(x, y, std::f32::consts::PI * r * r);
        }
        return;
    }
    // Coverage is positive within `reach` of the centre and 1 within `inner`.
    let reach = r + 0.5;
    let inner = r - 0.5;
    let y0 = ((cy - reach).floor() as i32).max(0);
    let y1 = ((cy + reach).ceil() as i32).min(h - 1);
    for y in y0..=y1 {
        let dy = y as f32 + 0.5 - cy;
        let outer_sq = reach * reach - dy * dy;
        if outer_sq <= 0.0 {
            continue;
        }
        let half = outer_sq.sqrt();
        let xa = ((cx - half - 0.5).floor() as i32).max(0);
        let xb = ((cx + half - 0.5).ceil() as i32).min(w - 1);
        // Pixels whose centres are within `inner` of the centre are fully covered.
        let inner_sq = inner * inner - dy * dy;
        let (fa, fb) = if inner > 0.0 && inner_sq > 0.0 {
            let ih = inner_sq.sqrt();
            (
                (cx - ih - 0.5).ceil() as i32,
                (cx + ih - 0.5).floor() as i32,
            )
        } else {
            (i32::MAX, i32::MIN)
        };
        for x in xa..=xb {
            if x >= fa && x <= fb {
                put(x, y, 1.0);
                continue;
            }
            let dx = x as f32 + 0.5 - cx;
            let coverage = reach - (dx * dx + dy * dy).sqrt();
            if coverage > 0.0 {
                put(x, y, coverage.min(1.0));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn black(w: u32, h: u32) -> Canvas {
        Canvas::new(w, h)
    }

    fn pixel(c: &Canvas, x: u32, y: u32) -> Rgb {
        c.pixel(x, y)
    }

    #[test]
    fn inside_full_outside_untouched_and_the_area_is_right() {
        let mut p = black(64, 64);
        let r = 10.0;
        fill_disc(&mut p, 32.0, 32.0, r, [200, 0, 0]);
        assert_eq!(pixel(&p, 32, 32), [200, 0, 0]);
        assert_eq!(pixel(&p, 32, 24), [200, 0, 0]);
        assert_eq!(pixel(&p, 32, 20), [0, 0, 0]);
        assert_eq!(pixel(&p, 24, 24), [0, 0, 0]);
        // Total coverage = the disc's area, to a fraction of a pixel per edge pixel.
        let ink: f64 = p.rgb().chunks_exact(3).map(|c| c[0] as f64 / 200.0).sum();
        let area = std::f64::consts::PI * (r as f64).powi(2);
        assert!((ink - area).abs() < 0.01 * area, "{ink} vs {area}");
    }

    #[test]
    fn tiny_and_clipped_discs() {
        let mut p = black(8, 8);
        fill_disc(&mut p, 3.5, 3.5, 0.25, [255, 255, 255]);
        let v = pixel(&p, 3, 3)[0];
        assert!(
            (v as f32 - 255.0 * std::f32::consts::PI / 16.0).abs() <= 1.0,
            "{v}"
        );
        // Half outside the pixmap: no panic, the inside part drawn.
        fill_disc(&mut p, 0.0, 7.5, 3.0, [255, 0, 0]);
        assert_eq!(pixel(&p, 0, 7), [255, 0, 0]);
        fill_disc(&mut p, -50.0, f32::NAN, 3.0, [255, 0, 0]);
    }
}
