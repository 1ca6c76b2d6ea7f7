//! Where things go on a video frame: the particle view (the shown region of the x–y
//! plane at one scale, aspect kept), the colour bar beside it and the optional profile
//! panel, all sized relative to the frame height.

/// A rectangle in pixels: x to the right, y down.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PixelRect {
    /// Left edge \[px\].
    pub x: f32,
    /// Top edge \[px\].
    pub y: f32,
    /// Width \[px\].
    pub w: f32,
    /// Height \[px\].
    pub h: f32,
}

impl PixelRect {
    /// Right edge \[px\].
    pub fn right(&self) -> f32 {
        self.x + self.w
    }

    /// Bottom edge \[px\].
    pub fn bottom(&self) -> f32 {
        self.y + self.h
    }
}

/// The region of the x–y plane shown \[L\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// [x0, x1] \[L\].
    pub x: [f64; 2],
    /// [y0, y1] \[L\].
    pub y: [f64; 2],
}

impl Region {
    /// Width \[L\].
    pub fn width(&self) -> f64 {
        self.x[1] - self.x[0]
    }

    /// Height \[L\].
    pub fn height(&self) -> f64 {
        self.y[1] - self.y[0]
    }
}

/// The parts of a frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// Frame width \[px\].
    pub width: u32,
    /// Frame height \[px\].
    pub height: u32,
    /// The region shown.
    pub region: Region,
    /// Where the region is drawn.
    pub view: PixelRect,
    /// Scale [px/L].
    pub scale: f64,
    /// The colour bar's strip, if drawn.
    pub color_bar: Option<PixelRect>,
    /// The profile panel's plot area, if drawn (same rows as `view`).
    pub panel: Option<PixelRect>,
    /// Size of the text \[px\].
    pub text_size: f32,
}

/// The frame height the sizes below are given for [px].
const REFERENCE_HEIGHT: f32 = 720.0;

impl Layout {
    /// Lays out a `width` × `height` frame showing `region`.
    pub fn new(width: u32, height: u32, region: Region, color_bar: bool, panel: bool) -> Self {
        let (fw, fh) = (width as f32, height as f32);
        let u = fh / REFERENCE_HEIGHT;
        let margin = 16.0 * u;
        // Room for the titles of the bar and the panel above them, and for the x-axis
        // ticks and label of the panel below it.
        let top_margin = if color_bar || panel { 40.0 * u } else { margin };
        let bottom_margin = if panel { 56.0 * u } else { margin };
        let bar_strip = 18.0 * u;
        // Strip, gap before it and tick labels after it.
        let bar_room = if color_bar {
            14.0 * u + bar_strip + 64.0 * u
        } else {
            0.0
        };
        // Tick labels left of the plot, the plot, a margin.
        let panel_label = 44.0 * u;
        let panel_plot = if panel {
            (0.22 * fw).max(80.0 * u)
        } else {
            0.0
        };
        let panel_room = if panel { panel_label + panel_plot } else { 0.0 };
        let avail_w = (fw - 2.0 * margin - bar_room - panel_room).max(1.0);
        let avail_h = (fh - top_margin - bottom_margin).max(1.0);
        let scale = (avail_w as f64 / region.width()).min(avail_h as f64 / region.height());
        let (vw, vh) = (
            (region.width() * scale) as f32,
            (region.height() * scale) as f32,
        );
        let left = 0.5 * (fw - (vw + bar_room + panel_room));
        let top = top_margin + 0.5 * (avail_h - vh);
        let view = PixelRect {
            x: left,
            y: top,
            w: vw,
            h: vh,
        };
        let color_bar = color_bar.then(|| PixelRect {
            x: view.right() + 14.0 * u,
            y: top,
            w: bar_strip,
            h: vh,
        });
        let panel = panel.then(|| PixelRect {
            x: view.right() + bar_room + panel_label,
            y: top,
            w: panel_plot - margin,
            h: vh,
        });
        Layout {
            width,
            height,
            region,
            view,
            scale,
            color_bar,
            panel,
            text_size: 18.0 * u,
        }
    }

    /// Pixel position of the point (x, y) \[L\] (y up in the world, down in the frame).
    pub fn to_pixel(&self, x: f64, y: f64) -> (f32, f32) {
        (
            self.view.x + ((x - self.region.x[0]) * self.scale) as f32,
            self.view.y + ((self.region.y[1] - y) * self.scale) as f32,
        )
    }

    /// The world height \[L\] of pixel row `py` \[px\].
    pub fn world_y(&self, py: f32) -> f64 {
        self.region.y[1] - (py - self.view.y) as f64 / self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SQUARE: Region = Region {
        x: [0.0, 1.0],
        y: [0.0, 1.0],
    };

    #[test]
    fn the_view_keeps_the_aspect_and_fits_the_frame() {
        for (bar, panel) in [(false, false), (true, false), (true, true)] {
            let l = Layout::new(1280, 720, SQUARE, bar, panel);
            assert!((l.view.w - l.view.h).abs() < 1.0, "{l:?}");
            let right = l
                .panel
                .or(l.color_bar)
                .map_or(l.view.right(), |r| r.right());
            assert!(
                l.view.x >= 0.0 && right <= 1280.0 && l.view.bottom() <= 720.0,
                "{l:?}"
            );
            let (x, y) = l.to_pixel(0.0, 1.0);
            assert_eq!((x, y), (l.view.x, l.view.y));
            let (x, y) = l.to_pixel(1.0, 0.0);
            assert!((x - l.view.right()).abs() < 1e-3 && (y - l.view.bottom()).abs() < 1e-3);
            assert!((l.world_y(l.view.bottom()) - 0.0).abs() < 1e-6);
        }
    }

    #[test]
    fn a_wide_crop_is_limited_by_the_width() {
        let crop = Region {
            x: [0.0, 1.0],
            y: [0.4, 0.6],
        };
        let l = Layout::new(1280, 720, crop, true, false);
        assert!(l.view.w > 1000.0 && l.view.h < 300.0, "{l:?}");
        assert!((l.view.w / l.view.h - 5.0).abs() < 0.01);
    }
}
