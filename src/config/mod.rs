//! Scene files: TOML schema (serde, unknown keys refused), `--set key=value` overrides,
//! and validation with errors naming the file, the key, the value and the accepted range.
//!
//! This module parses text; reading files is the caller's business.

mod calibration;
mod error;
mod limits;
mod measurements;
mod overrides;
mod scene;
mod sections;
mod sweep;
mod validate;
mod validate_box;
mod validate_bulk;
mod validate_calibration;
mod validate_gap;
mod validate_material;
mod validate_measurements;
mod validate_numerics;
mod validate_particles;
mod validate_reach;
mod validate_run;
mod validate_sliding;
mod video;

pub use calibration::*;
pub use error::{number, ConfigError};
pub use limits::{LimitsConfig, PARTICLE_INDEX_LIMIT};
pub use measurements::{MeasurementsConfig, WearRule};
pub use overrides::apply_override;
pub use scene::*;
pub use sections::*;
pub use sweep::{Axis, Member, MemberSpec, SweepFile, SWEEP_VERSION};
pub use video::{Background, VideoConfig};

/// The embedded default scene (`configs/default.toml`).
pub const DEFAULT_SCENE: &str = include_str!("../../configs/default.toml");

/// The embedded default scene of `thirdbody calibrate tension`.
pub const TENSION_SCENE: &str = include_str!("../../configs/calibration/tension.toml");

/// The embedded default scene of `thirdbody calibrate shear`.
pub const SHEAR_SCENE: &str = include_str!("../../configs/calibration/shear.toml");

/// The embedded default scene of `thirdbody calibrate junction`.
pub const JUNCTION_SCENE: &str = include_str!("../../configs/calibration/junction.toml");

impl SceneConfig {
    /// Parses a scene from TOML text, applies `key=value` overrides in order, and
    /// validates it. `file` names the source in error messages.
    pub fn parse(text: &str, file: &str, overrides: &[String]) -> Result<Self, ConfigError> {
        let parse_err = |e: toml::de::Error| ConfigError::Parse {
            file: file.to_string(),
            message: e.to_string().trim_end().to_string(),
        };
        let config: SceneConfig = if overrides.is_empty() {
            toml::from_str(text).map_err(parse_err)?
        } else {
            let mut value: toml::Table = toml::from_str(text).map_err(parse_err)?;
            for o in overrides {
                apply_override(&mut value, o, file)?;
            }
            // Round-trip through text so errors carry the key and line.
            let text = toml::to_string(&value).map_err(|e| ConfigError::Parse {
                file: file.to_string(),
                message: e.to_string(),
            })?;
            toml::from_str(&text).map_err(|e| ConfigError::Parse {
                file: format!("{file} (after --set overrides)"),
                message: e.to_string().trim_end().to_string(),
            })?
        };
        config.validate(file)?;
        Ok(config)
    }

    /// The embedded default scene with overrides.
    pub fn default_scene(overrides: &[String]) -> Result<Self, ConfigError> {
        Self::parse(DEFAULT_SCENE, "<embedded default scene>", overrides)
    }

    /// The effective configuration as TOML (every field, defaults included).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_else(|e| format!("# could not serialise: {e}\n"))
    }
}

#[cfg(test)]
mod parse_props;
#[cfg(test)]
mod sweep_props;
