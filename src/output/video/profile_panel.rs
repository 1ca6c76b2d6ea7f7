//! The side panel: the time-averaged velocity profile v/v0 and the frame's rms velocity
//! fluctuation over v0 against y/H (SPEC §8), its rows aligned with the particles (a
//! height in the panel is the same height in the view), with the TBL bounds as
//! horizontal lines.

use super::layout::{Layout, PixelRect};
use super::picture::Picture;
use super::renderer::horizontal_line;
use super::style::Theme;
use super::text::{Align, TextPainter};
use crate::output::raster::Canvas;

/// The v/v0 range of the panel's x axis [-].
const V_RANGE: [f64; 2] = [-0.1, 1.1];

fn x_of(panel: &PixelRect, v: f64) -> f32 {
    panel.x + ((v - V_RANGE[0]) / (V_RANGE[1] - V_RANGE[0])) as f32 * panel.w
}

/// Draws the panel in `layout.panel` (nothing when the layout has none).
pub fn draw(
    pixmap: &mut Canvas,
    layout: &Layout,
    theme: &Theme,
    text: &TextPainter,
    picture: &Picture,
) {
    let Some(panel) = layout.panel else {
        return;
    };
    let size = 0.8 * layout.text_size;
    let row_of = |y_over_h: f64| {
        layout
            .to_pixel(0.0, picture.bottom + y_over_h * picture.height)
            .1
    };
    let inside = |y: f32| y >= panel.y - 0.5 && y <= panel.bottom() + 0.5;
    // Frame, guides at v = 0 and v = v0, ticks.
    let m = theme.muted;
    pixmap.fill_rect(panel.x - 0.5, panel.y - 0.5, panel.w + 1.0, 1.0, m, 1.0);
    pixmap.fill_rect(
        panel.x - 0.5,
        panel.bottom() - 0.5,
        panel.w + 1.0,
        1.0,
        m,
        1.0,
    );
    pixmap.fill_rect(panel.x - 0.5, panel.y - 0.5, 1.0, panel.h + 1.0, m, 1.0);
    pixmap.fill_rect(
        panel.right() - 0.5,
        panel.y - 0.5,
        1.0,
        panel.h + 1.0,
        m,
        1.0,
    );
    let tick = 0.3 * layout.text_size;
    for v in [0.0, 0.5, 1.0] {
        let x = x_of(&panel, v);
        if v != 0.5 {
            pixmap.fill_rect(x - 0.5, panel.y, 1.0, panel.h, m, 0.5);
        }
        pixmap.fill_rect(x - 0.5, panel.bottom(), 1.0, tick, m, 1.0);
        let label = if v == 0.5 {
            "0.5".to_string()
        } else {
            format!("{v:.0}")
        };
        let baseline = panel.bottom() + tick + 1.2 * size;
        text.draw(
            pixmap,
            &label,
            (x, baseline),
            size,
            theme.foreground,
            Align::Centre,
        );
    }
    text.draw(
        pixmap,
        "v/v0",
        (panel.x + 0.5 * panel.w, panel.bottom() + tick + 2.6 * size),
        size,
        theme.foreground,
        Align::Centre,
    );
    for yh in [0.0, 0.25, 0.5, 0.75, 1.0] {
        let y = row_of(yh);
        if !inside(y) {
            continue;
        }
        pixmap.fill_rect(panel.x - tick, y - 0.5, tick, 1.0, m, 1.0);
        let baseline = y + 0.5 * text.cap_height(size);
        text.draw(
            pixmap,
            &format!("{yh}"),
            (panel.x - tick - 0.3 * size, baseline),
            size,
            theme.foreground,
            Align::Right,
        );
    }
    text.draw(
        pixmap,
        "y/H",
        (panel.x - tick, panel.y - 0.5 * size),
        size,
        theme.foreground,
        Align::Right,
    );
    // The legend above the panel, each line in its curve's colour.
    for (k, (label, colour)) in [
        ("v/v0 (time-averaged)", theme.curve),
        ("rms fluctuation/v0 (frame)", theme.second_curve),
    ]
    .into_iter()
    .enumerate()
    {
        text.draw(
            pixmap,
            label,
            (
                panel.x + 0.5 * panel.w,
                panel.y - (1.7 - 1.2 * k as f32) * size,
            ),
            size,
            colour,
            Align::Centre,
        );
    }
    // TBL bounds, then the profile over them.
    for bound in picture.tbl.iter().flatten() {
        let y = row_of(*bound);
        if inside(y) {
            horizontal_line(
                pixmap,
                panel.x,
                panel.right(),
                y,
                1.5,
                theme.foreground,
                0.9,
            );
        }
    }
    let width = 2.0 * layout.text_size / 18.0;
    for (profile, colour) in [
        (picture.velocity_fluctuation, theme.second_curve),
        (picture.velocity_profile, theme.curve),
    ] {
        let n = profile.len();
        let mut last: Option<(f32, f32)> = None;
        for (k, v) in profile.iter().enumerate() {
            let y = row_of((k as f64 + 0.5) / n as f64);
            match v {
                Some(v) if inside(y) => {
                    let point = (x_of(&panel, v.clamp(V_RANGE[0], V_RANGE[1])), y);
                    if let Some(from) = last {
                        pixmap.stroke(from, point, width, colour, 1.0);
                    }
                    last = Some(point);
                }
                _ => last = None,
            }
        }
    }
}
