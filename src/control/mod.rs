//! Control of a running scene: the messages a panel sends (parameter changes, pause,
//! step, reset, checkpoint, export), their validation by the scene file's own rules,
//! and their application between two steps. No files, no window: the run loop of a
//! panel's scene is [`crate::runner::LiveRun`], its thread and channels
//! [`crate::runner::Session`].

mod change;
mod export;
mod message;
mod parameters;
mod reason;
mod retune;

pub use change::Change;
pub use export::scene_file_text;
pub use message::{Control, Event, Mode};
pub use parameters::{CohesionKey, LiveParameters};
pub use reason::{reason_of, PANEL_SOURCE};
pub use retune::{retune, Retuned};

use crate::config::SceneConfig;

/// An accepted change, for the record of a run (`controls.csv`) and the comments of an
/// exported scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct ChangeRecord {
    /// Step boundary at which it took effect (it applies from step `step + 1` on).
    pub step: u64,
    /// Simulated time then [L/√(E/ρ)].
    pub time: f64,
    /// Sliding distance then \[L\] (sliding scenes).
    pub distance: Option<f64>,
    /// The scene-file key.
    pub key: &'static str,
    /// Value before, as in the scene file (empty when the key was not set).
    pub old: String,
    /// Value after.
    pub new: String,
}

/// The value of a dotted key of a configuration, as TOML text (empty when unset).
pub fn config_value(config: &SceneConfig, key: &str) -> String {
    let Ok(mut value) = toml::Value::try_from(config) else {
        return String::new();
    };
    for part in key.split('.') {
        match value.get(part) {
            Some(v) => value = v.clone(),
            None => return String::new(),
        }
    }
    value.to_string()
}
