//! How video frames look: the `[video]` and `[output]` settings that apply, and the
//! colours of the background, lines and text.

use crate::config::{Background, SceneConfig, VideoConfig};
use crate::output::colormap::Rgb;

/// What a frame shows and how, fixed for a whole video.
#[derive(Debug, Clone, PartialEq)]
pub struct VideoStyle {
    /// `[video]` of the scene.
    pub video: VideoConfig,
    /// Discrete bands of the initial-height colormap, as in the viewer (0: continuous).
    pub color_bands: u32,
    /// Draw the particles of wear particles again in the highlight colour, as the viewer.
    pub highlight_wear_particles: bool,
}

impl VideoStyle {
    /// The style of a scene: its `[video]` section and the viewer's colour settings.
    pub fn of(config: &SceneConfig) -> Self {
        VideoStyle {
            video: config.video.clone(),
            color_bands: config.output.color_bands,
            highlight_wear_particles: config.output.highlight_wear_particles,
        }
    }

    /// The colours of the chosen background.
    pub fn theme(&self) -> Theme {
        Theme::of(self.video.background)
    }
}

/// Colours of everything but the particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Theme {
    /// Background.
    pub background: Rgb,
    /// TBL bounds, text, curves' frame.
    pub foreground: Rgb,
    /// Axes, guides and secondary text.
    pub muted: Rgb,
    /// The velocity profile.
    pub curve: Rgb,
    /// The velocity fluctuation.
    pub second_curve: Rgb,
}

impl Theme {
    /// The colours of `background`.
    pub fn of(background: Background) -> Self {
        match background {
            Background::Dark => Theme {
                background: [0x12, 0x14, 0x18],
                foreground: [0xf2, 0xf2, 0xf2],
                muted: [0x8c, 0x8e, 0x94],
                curve: [0x3f, 0xa0, 0xff],
                second_curve: [0xff, 0x8c, 0x1a],
            },
            Background::Light => Theme {
                background: [0xff, 0xff, 0xff],
                foreground: [0x10, 0x10, 0x10],
                muted: [0x70, 0x70, 0x70],
                curve: [0x1f, 0x6f, 0xd0],
                second_curve: [0xd9, 0x6a, 0x00],
            },
        }
    }
}
