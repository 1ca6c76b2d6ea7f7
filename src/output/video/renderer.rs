//! The frame renderer: particles as antialiased discs of their true radius, viewed
//! along z (nearest drawn last), coloured by initial height with the viewer's colormap
//! and groups; the TBL bounds over them; then the colour bar, the profile panel and the
//! overlay text, on an RGB canvas (`canvas.rs`); the discs have their own kernel
//! (`disc.rs`), 3.5e4 of them per frame of the paper's system.

use super::layout::{Layout, Region};
use super::picture::Picture;
use super::style::{Theme, VideoStyle};
use super::text::TextPainter;
use super::{color_bar, overlay, profile_panel};
use crate::output::colormap::{HeightColors, Rgb};
use crate::output::raster::fill_disc;
use crate::output::raster::Canvas;
use crate::output::{ParticleView, ViewSettings, WEAR_COLOR, WEAR_RADIUS_SCALE};

/// Margin around the initial height in the default region, relative to it [-].
const HEIGHT_MARGIN: f64 = 0.02;

/// Renders the frames of one video (the colours and the region are fixed by the first
/// picture).
pub struct FrameRenderer {
    style: VideoStyle,
    theme: Theme,
    layout: Layout,
    /// Colour of each particle by id: the viewer's groups and shades.
    colors: Vec<Rgb>,
    height_colors: HeightColors,
    text: TextPainter,
    pixmap: Canvas,
    /// Particle ids in drawing order (scratch).
    order: Vec<u32>,
}

impl FrameRenderer {
    /// A renderer for pictures like `first`, in `style`.
    pub fn new(style: VideoStyle, first: &Picture) -> anyhow::Result<Self> {
        let v = &style.video;
        let view = ParticleView::new(
            first.particles,
            &ViewSettings {
                max_points: usize::MAX,
                color_bands: style.color_bands,
                highlight_wear_particles: style.highlight_wear_particles,
            },
        );
        let mut colors = vec![[0; 3]; first.particles.radius.len()];
        for g in &view.groups {
            for (&id, &c) in g.ids.iter().zip(&g.colors) {
                colors[id as usize] = c;
            }
        }
        let margin = HEIGHT_MARGIN * first.height;
        let region = Region {
            x: v.crop_x.unwrap_or([0.0, first.box_length]),
            y: v.crop_y
                .unwrap_or([first.bottom - margin, first.bottom + first.height + margin]),
        };
        let layout = Layout::new(v.width, v.height, region, v.color_bar, v.profile_panel);
        let pixmap = Canvas::new(v.width, v.height);
        Ok(FrameRenderer {
            theme: style.theme(),
            height_colors: ParticleView::height_colors(first.particles, style.color_bands),
            style,
            layout,
            colors,
            text: TextPainter::new(),
            pixmap,
            order: Vec::new(),
        })
    }

    /// Where things are on the frame.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The colour particle `id` is drawn in (before antialiasing at its edge).
    pub fn color_of(&self, id: usize, initial_height: f64) -> Rgb {
        self.colors
            .get(id)
            .copied()
            .unwrap_or_else(|| self.height_colors.color(initial_height))
    }

    /// Draws `picture` and returns the frame.
    pub fn render(&mut self, picture: &Picture) -> &Canvas {
        let bg = self.theme.background;
        self.pixmap.fill(bg);
        self.draw_particles(picture);
        self.draw_tbl_bounds(picture);
        self.clip_to_view();
        let v = &self.style.video;
        if v.color_bar {
            color_bar::draw(
                &mut self.pixmap,
                &self.layout,
                &self.theme,
                &self.text,
                &self.height_colors,
            );
        }
        if v.profile_panel {
            profile_panel::draw(
                &mut self.pixmap,
                &self.layout,
                &self.theme,
                &self.text,
                picture,
            );
        }
        if v.overlay {
            overlay::draw(
                &mut self.pixmap,
                &self.layout,
                &self.theme,
                &self.text,
                picture,
            );
        }
        &self.pixmap
    }

    /// Discs, far (small z) to near, with their periodic images along x where the region
    /// reaches past the box; then the wear-particle highlights.
    fn draw_particles(&mut self, picture: &Picture) {
        let p = picture.particles;
        let in_slab = slab_filter(self.style.video.slab, picture.box_thickness);
        self.order.clear();
        self.order
            .extend((0..p.radius.len() as u32).filter(|&k| in_slab(p.position[k as usize].z)));
        self.order.sort_unstable_by(|&a, &b| {
            p.position[a as usize]
                .z
                .total_cmp(&p.position[b as usize].z)
        });
        let order = std::mem::take(&mut self.order);
        for &id in &order {
            let k = id as usize;
            let c = self.color_of(k, p.initial_height[k]);
            self.disc(picture, k, p.radius[k], c);
        }
        self.order = order;
        if self.style.highlight_wear_particles {
            for &id in picture.wear_particles {
                let k = id as usize;
                if k < p.radius.len() && in_slab(p.position[k].z) {
                    self.disc(
                        picture,
                        k,
                        p.radius[k] * WEAR_RADIUS_SCALE as f64,
                        WEAR_COLOR,
                    );
                }
            }
        }
    }

    /// Particle `k` at radius `r` [L], and its periodic images that are in view.
    fn disc(&mut self, picture: &Picture, k: usize, r: f64, color: Rgb) {
        let pos = picture.particles.position[k];
        let region = self.layout.region;
        if pos.y + r < region.y[0] || pos.y - r > region.y[1] {
            return;
        }
        let r_px = (r * self.layout.scale) as f32;
        for image in [-1.0, 0.0, 1.0] {
            let x = pos.x + image * picture.box_length;
            if x + r < region.x[0] || x - r > region.x[1] {
                continue;
            }
            let (px, py) = self.layout.to_pixel(x, pos.y);
            fill_disc(&mut self.pixmap, px, py, r_px, color);
        }
    }

    /// The TBL bounds as horizontal lines across the view (SPEC §8).
    fn draw_tbl_bounds(&mut self, picture: &Picture) {
        let view = self.layout.view;
        let width = (2.0 * self.layout.text_size / 18.0).max(1.0);
        for bound in picture.tbl.iter().flatten() {
            let y = picture.bottom + bound * picture.height;
            let (_, py) = self.layout.to_pixel(0.0, y);
            horizontal_line(
                &mut self.pixmap,
                view.x,
                view.right(),
                py,
                width,
                self.theme.foreground,
                0.9,
            );
        }
    }

    /// Repaints the background outside the view (the periodic images and discs at the
    /// edges of a crop spill over it).
    fn clip_to_view(&mut self) {
        let v = self.layout.view;
        let (w, h) = (self.layout.width as f32, self.layout.height as f32);
        let bg = self.theme.background;
        let pm = &mut self.pixmap;
        pm.fill_rect(0.0, 0.0, w, v.y, bg, 1.0);
        pm.fill_rect(0.0, v.bottom(), w, h - v.bottom(), bg, 1.0);
        pm.fill_rect(0.0, v.y, v.x, v.h, bg, 1.0);
        pm.fill_rect(v.right(), v.y, w - v.right(), v.h, bg, 1.0);
    }
}

/// A horizontal line from `x0` to `x1` centred on row `y` [px], `width` thick.
pub(super) fn horizontal_line(
    canvas: &mut Canvas,
    x0: f32,
    x1: f32,
    y: f32,
    width: f32,
    color: Rgb,
    alpha: f32,
) {
    canvas.fill_rect(x0, y - 0.5 * width, x1 - x0, width, color, alpha);
}

/// Whether a particle centre at z [L] is drawn: inside `slab` = [z0, z1], with z wrapped
/// into the periodic thickness [0, B) first (the slab's own ends are not wrapped), or
/// always without a slab.
fn slab_filter(slab: Option<[f64; 2]>, thickness: f64) -> impl Fn(f64) -> bool {
    move |z| match slab {
        None => true,
        Some([lo, hi]) => {
            let w = if thickness > 0.0 {
                z.rem_euclid(thickness)
            } else {
                z
            };
            (lo..=hi).contains(&w)
        }
    }
}

#[cfg(test)]
mod slab_tests {
    use super::slab_filter;

    #[test]
    fn a_slab_keeps_the_centres_inside_it_after_wrapping() {
        let all = slab_filter(None, 0.3);
        assert!(all(-5.0) && all(0.1));
        let front = slab_filter(Some([0.2, 0.3]), 0.3);
        assert!(front(0.25));
        assert!(!front(0.1));
        assert!(front(-0.05), "−0.05 wraps to 0.25");
        assert!(!front(0.31), "0.31 wraps to 0.01");
    }
}
