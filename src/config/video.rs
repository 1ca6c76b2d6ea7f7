//! `[video]`: how `thirdbody video` and `thirdbody run --video` draw and encode the
//! particle frames (SPEC §8 conventions), and its range checks.

use super::error::Checker;
use super::ConfigError;
use serde::{Deserialize, Serialize};

/// Background of the video frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Background {
    /// Near-black, like the Rerun viewer; white lines and text.
    #[default]
    Dark,
    /// White, like a printed figure; black lines and text.
    Light,
}

/// `[video]`: size, rate, region and decorations of the video frames.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VideoConfig {
    /// Frame width \[px\]; even (H.264 yuv420p), 64 to 7680. Default 1280.
    pub width: u32,
    /// Frame height \[px\]; even, 64 to 4320. Default 720.
    pub height: u32,
    /// Frames per second of the video [1/s], 1 to 240. Default 30.
    pub fps: u32,
    /// One video frame for every `frame_stride`-th frame of the run [-]. Default 1
    /// (every frame: at the paper's `frame_time` = 1, 0.1 L of sliding per video frame).
    pub frame_stride: u64,
    /// Region shown along x, `[x0, x1]` \[L\] (periodic images fill it past the box).
    /// Default: the whole box length.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crop_x: Option<[f64; 2]>,
    /// Region shown along y, `[y0, y1]` \[L\], e.g. the band around the interface.
    /// Default: the whole initial height with a margin of 2% of it on each side.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crop_y: Option<[f64; 2]>,
    /// Slab drawn along z, `[z0, z1]` \[L\]: only the particles whose centres lie in it
    /// (the box's thickness wrapped periodically), e.g. a slice of a 3D block seen along
    /// z. Default: the whole thickness (the nearest particles hide the rest).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub slab: Option<[f64; 2]>,
    /// Draw the colour bar of the initial-height colormap. Default true.
    pub color_bar: bool,
    /// Print the sliding distance and the regime over the particles. Default true.
    pub overlay: bool,
    /// A side panel with the time-averaged velocity profile v/v0 against y/H and the
    /// TBL bounds, its y axis aligned with the particles. Default false.
    pub profile_panel: bool,
    /// Background colour: "dark" (default) or "light".
    pub background: Background,
    /// x264 constant rate factor [-], 0 (lossless) to 51; lower is better and larger.
    /// Default 18 (visually lossless for the particle frames).
    pub crf: u32,
}

impl Default for VideoConfig {
    fn default() -> Self {
        VideoConfig {
            width: 1280,
            height: 720,
            fps: 30,
            frame_stride: 1,
            crop_x: None,
            crop_y: None,
            slab: None,
            color_bar: true,
            overlay: true,
            profile_panel: false,
            background: Background::Dark,
            crf: 18,
        }
    }
}

impl VideoConfig {
    /// Checks every value against its accepted range.
    pub(crate) fn validate(&self, c: &Checker) -> Result<(), ConfigError> {
        even_pixels(c, "video.width", self.width, 7680)?;
        even_pixels(c, "video.height", self.height, 4320)?;
        integer_range(c, "video.fps", self.fps, 1, 240, "1/s")?;
        c.at_least("video.frame_stride", self.frame_stride, 1)?;
        integer_range(c, "video.crf", self.crf, 0, 51, "")?;
        for (key, crop) in [
            ("video.crop_x", self.crop_x),
            ("video.crop_y", self.crop_y),
            ("video.slab", self.slab),
        ] {
            if let Some([lo, hi]) = crop {
                if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                    return Err(ConfigError::Range {
                        file: c.file.to_string(),
                        key: key.into(),
                        value: format!("[{lo}, {hi}]"),
                        accepted: "[lo, hi] with finite lo < hi, in L".into(),
                    });
                }
            }
        }
        Ok(())
    }
}

fn integer_range(
    c: &Checker,
    key: &str,
    value: u32,
    lo: u32,
    hi: u32,
    unit: &str,
) -> Result<(), ConfigError> {
    if (lo..=hi).contains(&value) {
        return Ok(());
    }
    Err(ConfigError::Range {
        file: c.file.to_string(),
        key: key.into(),
        value: value.to_string(),
        accepted: format!("integers in [{lo}, {hi}]{}", unit_suffix(unit)),
    })
}

fn even_pixels(c: &Checker, key: &str, value: u32, hi: u32) -> Result<(), ConfigError> {
    if (64..=hi).contains(&value) && value.is_multiple_of(2) {
        return Ok(());
    }
    Err(ConfigError::Range {
        file: c.file.to_string(),
        key: key.into(),
        value: value.to_string(),
        accepted: format!("even integers in [64, {hi}] px (H.264 yuv420p)"),
    })
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

#[cfg(test)]
mod tests {
    use crate::config::SceneConfig;

    fn error(set: &str) -> String {
        SceneConfig::default_scene(&[set.to_string()])
            .expect_err(set)
            .to_string()
    }

    #[test]
    fn defaults_are_valid_and_serialised() {
        let c = SceneConfig::default_scene(&[]).unwrap();
        assert_eq!(
            (c.video.width, c.video.height, c.video.fps),
            (1280, 720, 30)
        );
        let again = SceneConfig::parse(&c.to_toml(), "<round trip>", &[]).unwrap();
        assert_eq!(again.video, c.video);
    }

    #[test]
    fn bad_values_name_the_key_and_the_range() {
        let e = error("video.width=1279");
        assert!(
            e.contains("`video.width` = 1279") && e.contains("even integers in [64, 7680] px"),
            "{e}"
        );
        let e = error("video.fps=0");
        assert!(
            e.contains("`video.fps` = 0") && e.contains("[1, 240] 1/s"),
            "{e}"
        );
        let e = error("video.crop_y=[0.6, 0.4]");
        assert!(
            e.contains("`video.crop_y` = [0.6, 0.4]") && e.contains("finite lo < hi"),
            "{e}"
        );
        let e = error("video.crf=60");
        assert!(e.contains("`video.crf` = 60"), "{e}");
        let e = error("video.background=\"grey\"");
        assert!(e.contains("grey") && e.contains("dark"), "{e}");
        let e = error("video.frame_stride=0");
        assert!(e.contains("`video.frame_stride` = 0"), "{e}");
    }

    #[test]
    fn crops_and_flags_are_accepted() {
        let c = SceneConfig::default_scene(&[
            "video.crop_y=[0.1, 0.3]".into(),
            "video.profile_panel=true".into(),
            "video.background=\"light\"".into(),
        ])
        .unwrap();
        assert_eq!(c.video.crop_y, Some([0.1, 0.3]));
        assert!(c.video.profile_panel);
    }
}
