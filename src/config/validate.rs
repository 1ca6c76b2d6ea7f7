//! Validation of a parsed scene: the order of the sections' checks, and the checks of
//! the scene as a whole (its version, which geometry part it declares).
//!
//! Each section's checks live in their own file (`validate_material.rs`,
//! `validate_particles.rs`, …). The first failing check is reported, so the order
//! below is part of the messages.

use super::error::Checker;
use super::validate_reach::Reach;
use super::{ConfigError, SceneConfig, SCENE_VERSION};

impl SceneConfig {
    /// Checks every value against its accepted range and the parts against each other.
    pub fn validate(&self, file: &str) -> Result<(), ConfigError> {
        let c = Checker { file };
        self.validate_version(&c)?;
        self.validate_material(&c)?;
        self.validate_particles(&c)?;
        self.validate_integration(&c)?;
        self.validate_packing(&c)?;
        self.validate_run(&c)?;
        self.validate_output(&c)?;
        self.video.validate(&c)?;
        self.limits.validate(&c)?;
        self.validate_measurements(&c)?;
        self.validate_parts(&c)?;
        let reach = Reach::new(self, &c)?;
        if let Some(s) = &self.sliding {
            self.validate_sliding(&c, s, &reach)?;
        }
        if let Some(j) = &self.junction {
            self.validate_junction(&c, j, &reach)?;
        }
        if let Some(st) = &self.strain {
            Self::validate_strain(&c, st)?;
        }
        if let Some(b) = &self.bulk {
            Self::validate_bulk(&c, b, &reach)?;
        }
        if !self.particle.is_empty() || self.domain.is_some() {
            self.validate_box(&c, &reach)?;
        }
        Ok(())
    }

    /// Checks `version`.
    fn validate_version(&self, c: &Checker) -> Result<(), ConfigError> {
        if self.version == SCENE_VERSION {
            return Ok(());
        }
        Err(ConfigError::Range {
            file: c.file.to_string(),
            key: "version".into(),
            value: self.version.to_string(),
            accepted: format!("{SCENE_VERSION}"),
        })
    }

    /// Checks that exactly one geometry part is declared, and that `[strain]` has its
    /// `[bulk]`.
    fn validate_parts(&self, c: &Checker) -> Result<(), ConfigError> {
        let parts = [
            self.sliding.is_some(),
            self.junction.is_some(),
            self.bulk.is_some(),
            self.domain.is_some() || !self.particle.is_empty(),
        ];
        match parts.iter().filter(|&&g| g).count() {
            1 => {}
            0 => {
                return Err(c.conflict(
                    "declare one geometry part: [sliding], [junction], [bulk], or [box] with [[particle]]",
                ))
            }
            _ => {
                return Err(c.conflict(
                    "declare only one geometry part: [sliding], [junction], [bulk], or [box] with [[particle]]",
                ))
            }
        }
        if self.strain.is_some() && self.bulk.is_none() {
            return Err(c.conflict("[strain] loads a periodic [bulk] packing: declare [bulk]"));
        }
        Ok(())
    }
}
