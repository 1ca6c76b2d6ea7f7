//! The 2D particle view: the discs viewed along −z (true radii, coloured by initial
//! height), the TBL bounds as lines across the box, a colour bar; drag to pan, scroll
//! to zoom, double-click to fit.

use super::disc_raster::{draw_discs, ViewTransform};
use super::display_frame::DisplayFrame;
use crate::output::colormap::HeightColors;
use crate::output::raster::Canvas;
use eframe::egui::{
    self, pos2, vec2, Align2, Color32, ColorImage, FontId, Rect, Sense, Stroke, TextureHandle,
    TextureOptions, Ui,
};

/// Background of the view (dark, so that the viridis colours and the white TBL lines
/// stand out).
const BACKGROUND: [u8; 3] = [0x16, 0x16, 0x1a];
/// Width of the colour bar and its labels [points].
const COLOR_BAR_WIDTH: f32 = 70.0;
/// Zoom factor per point of scrolling [-].
const ZOOM_PER_SCROLL: f64 = 0.002;

/// What the texture was drawn from (redrawn only when this changes).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Drawn {
    sequence: u64,
    size: [usize; 2],
    view: ViewTransform,
    highlight: bool,
}

/// The view's state across redraws.
pub struct ParticleCanvas {
    texture: Option<TextureHandle>,
    drawn: Option<Drawn>,
    /// Magnification relative to the whole box fitting the view [-].
    zoom: f64,
    /// World point at the view's centre [L] (None: the box centre).
    centre: Option<[f64; 2]>,
    /// Draw the particles of wear particles in red.
    pub highlight_wear: bool,
    /// Time spent drawing discs into the image, last time [s].
    pub last_raster_seconds: f64,
}

impl ParticleCanvas {
    /// A view fitting the box, wear particles highlighted or not.
    pub fn new(highlight_wear: bool) -> Self {
        ParticleCanvas {
            texture: None,
            drawn: None,
            zoom: 1.0,
            centre: None,
            highlight_wear,
            last_raster_seconds: 0.0,
        }
    }

    /// Shows the view in the space left in `ui`; `sequence` identifies the frame.
    pub fn show(&mut self, ui: &mut Ui, frame: Option<&DisplayFrame>, sequence: u64) {
        let full = ui.available_rect_before_wrap();
        let rect = Rect::from_min_max(full.min, pos2(full.max.x - COLOR_BAR_WIDTH, full.max.y));
        let response = ui.allocate_rect(full, Sense::click_and_drag());
        let painter = ui.painter_at(full);
        painter.rect_filled(
            rect,
            0.0,
            Color32::from_rgb(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2]),
        );
        let Some(f) = frame else {
            painter.text(
                rect.center(),
                Align2::CENTER_CENTER,
                "waiting for the first frame…",
                FontId::proportional(16.0),
                Color32::GRAY,
            );
            return;
        };
        let ppp = ui.ctx().pixels_per_point() as f64;
        let size = [
            (rect.width() as f64 * ppp).round().max(1.0) as usize,
            (rect.height() as f64 * ppp).round().max(1.0) as usize,
        ];
        let fit = 0.96 * (size[0] as f64 / f.length_x).min(size[1] as f64 / f.height);
        let box_centre = [0.5 * f.length_x, f.bottom + 0.5 * f.height];
        // Interaction, in pixels of the image.
        if response.double_clicked() {
            self.zoom = 1.0;
            self.centre = None;
        }
        let mut centre = self.centre.unwrap_or(box_centre);
        let scale = fit * self.zoom;
        if response.dragged() {
            let d = response.drag_delta();
            centre[0] -= d.x as f64 * ppp / scale;
            centre[1] += d.y as f64 * ppp / scale;
            self.centre = Some(centre);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y) as f64;
            let pinch = ui.input(|i| i.zoom_delta()) as f64;
            let factor = (scroll * ZOOM_PER_SCROLL).exp() * pinch;
            if factor != 1.0 {
                if let Some(p) = response.hover_pos() {
                    // Keep the world point under the pointer where it is.
                    let px = [
                        (p.x - rect.min.x) as f64 * ppp,
                        (p.y - rect.min.y) as f64 * ppp,
                    ];
                    let before = transform(centre, scale, size);
                    let w = before.to_world(px[0], px[1]);
                    self.zoom = (self.zoom * factor).clamp(0.25, 200.0);
                    let scale = fit * self.zoom;
                    centre = [
                        w[0] - (px[0] - 0.5 * size[0] as f64) / scale,
                        w[1] + (px[1] - 0.5 * size[1] as f64) / scale,
                    ];
                    self.centre = Some(centre);
                }
            }
        }
        let view = transform(centre, fit * self.zoom, size);
        let highlight = self.highlight_wear && !f.highlighted.is_empty();
        let wanted = Drawn {
            sequence,
            size,
            view,
            highlight,
        };
        if self.drawn != Some(wanted) || self.texture.is_none() {
            let t0 = std::time::Instant::now();
            let mut canvas = Canvas::new(size[0] as u32, size[1] as u32);
            canvas.fill(BACKGROUND);
            let colors: &[_] = if highlight { &f.highlighted } else { &[] };
            draw_discs(&mut canvas, &f.discs, colors, f.length_x, &view, BACKGROUND);
            let image = ColorImage::from_rgb(size, canvas.rgb());
            match &mut self.texture {
                Some(t) => t.set(image, TextureOptions::NEAREST),
                None => {
                    self.texture = Some(ui.ctx().load_texture(
                        "particles",
                        image,
                        TextureOptions::NEAREST,
                    ))
                }
            }
            self.drawn = Some(wanted);
            self.last_raster_seconds = t0.elapsed().as_secs_f64();
        }
        if let Some(t) = &self.texture {
            painter.image(
                t.id(),
                rect,
                Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
                Color32::WHITE,
            );
        }
        // World → screen points.
        let to_screen = |x: f64, y: f64| {
            let [px, py] = view.to_pixel(x, y);
            pos2(
                rect.min.x + (px / ppp) as f32,
                rect.min.y + (py / ppp) as f32,
            )
        };
        let left = to_screen(0.0, 0.0).x.max(rect.min.x);
        let right = to_screen(f.length_x, 0.0).x.min(rect.max.x);
        for (y, name) in [(f.tbl.0, "TBL lower"), (f.tbl.1, "TBL upper")] {
            if let Some(y) = y {
                let sy = to_screen(0.0, y).y;
                if (rect.min.y..=rect.max.y).contains(&sy) {
                    painter.line_segment(
                        [pos2(left, sy), pos2(right, sy)],
                        Stroke::new(1.5, Color32::WHITE),
                    );
                    painter.text(
                        pos2(left + 4.0, sy - 2.0),
                        Align2::LEFT_BOTTOM,
                        name,
                        FontId::proportional(11.0),
                        Color32::WHITE,
                    );
                }
            }
        }
        painter.text(
            rect.left_bottom() + vec2(6.0, -6.0),
            Align2::LEFT_BOTTOM,
            format!(
                "{} of {} particles · zoom {:.1}× · drag to pan, scroll to zoom, double-click to fit",
                f.particles.1, f.particles.0, self.zoom
            ),
            FontId::proportional(11.0),
            Color32::from_gray(200),
        );
        self.color_bar(&painter, full, rect, f);
    }

    fn color_bar(&self, painter: &egui::Painter, full: Rect, view: Rect, f: &DisplayFrame) {
        let (lo, hi, bands) = f.color_range;
        let colors = HeightColors { lo, hi, bands };
        let bar = Rect::from_min_max(
            pos2(view.max.x + 8.0, full.min.y + 24.0),
            pos2(view.max.x + 26.0, full.max.y - 24.0),
        );
        let n = if bands == 0 { 64 } else { bands as usize };
        for k in 0..n {
            let t0 = k as f32 / n as f32;
            let t1 = (k + 1) as f32 / n as f32;
            let y = lo + (k as f64 + 0.5) / n as f64 * (hi - lo);
            let c = colors.color(y);
            let r = Rect::from_min_max(
                pos2(bar.min.x, bar.max.y - t1 * bar.height()),
                pos2(bar.max.x, bar.max.y - t0 * bar.height()),
            );
            painter.rect_filled(r, 0.0, Color32::from_rgb(c[0], c[1], c[2]));
        }
        let text = |pos, align, s: String| {
            painter.text(
                pos,
                align,
                s,
                FontId::proportional(11.0),
                Color32::from_gray(220),
            )
        };
        text(
            pos2(bar.min.x, full.min.y + 4.0),
            Align2::LEFT_TOP,
            "y₀ [L]".into(),
        );
        text(
            pos2(bar.max.x + 3.0, bar.min.y),
            Align2::LEFT_TOP,
            format!("{hi:.3}"),
        );
        text(
            pos2(bar.max.x + 3.0, bar.max.y),
            Align2::LEFT_BOTTOM,
            format!("{lo:.3}"),
        );
    }
}

/// The transform putting world point `centre` at the image centre, `scale` px per L.
fn transform(centre: [f64; 2], scale: f64, size: [usize; 2]) -> ViewTransform {
    ViewTransform {
        origin: [
            centre[0] - 0.5 * size[0] as f64 / scale,
            centre[1] + 0.5 * size[1] as f64 / scale,
        ],
        scale,
    }
}
