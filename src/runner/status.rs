//! `status.json`: how a run ended, written by `run`, by a panel's scene and by a run
//! stopped by a failed output, and read back by `sweep` and `report`, all through this
//! one type.
//!
//! Fields are in alphabetical order, as the file has always listed them. A field that
//! only one kind of run has is left out of the others' files (`None`); a field written
//! as `null` when it has no value is an `Option<Option<_>>` (`Some(None)` is `null`).

use serde::{Deserialize, Serialize};
use std::path::Path;

/// File name of the status in a run folder.
pub const STATUS_FILE: &str = "status.json";

/// Time spent in each stage of the step \[s\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StageSeconds {
    /// Force computation.
    pub forces: f64,
    /// Integration.
    pub integration: f64,
    /// Neighbour-list builds.
    pub neighbours: f64,
}

/// The content of `status.json`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RunStatus {
    /// Parameter changes made in the panel (panel scenes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub changes: Option<usize>,
    /// Size of the last checkpoint written by this process \[bytes\] (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checkpoint_bytes: Option<u64>,
    /// Time spent encoding and writing checkpoints \[s\] (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checkpoint_seconds: Option<f64>,
    /// Step of the checkpoint on disk (a failed output).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checkpoint_step: Option<Option<u64>>,
    /// Checkpoints written by this process (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub checkpoints: Option<u64>,
    /// Particle dumps written by this process (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dumps: Option<u64>,
    /// When the status was written (`YYYYMMDD-HHMMSS`, UTC).
    pub finished: String,
    /// Time spent capturing frames \[s\] (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frame_capture_seconds: Option<f64>,
    /// Frames written.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frames: Option<u64>,
    /// Step of the last frame whose rows were all written (a failed output).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub last_frame_step: Option<Option<u64>>,
    /// Time spent measuring frames \[s\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub measurement_seconds: Option<f64>,
    /// Why the run stopped (a blow-up, a failed output); `null` when it did not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub message: Option<Option<String>>,
    /// Particle-steps per second while stepping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub particle_steps_per_second: Option<f64>,
    /// The step a resumed run started from; `null` for a new run (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resumed_from_step: Option<Option<u64>>,
    /// Run length from step 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run_steps: Option<u64>,
    /// Time per stage of the step (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage_seconds: Option<StageSeconds>,
    /// "completed", "interrupted", "blew-up", "output-failed", "reset", "ended in the
    /// panel".
    pub status: String,
    /// The step reached.
    pub step: u64,
    /// Time spent stepping, pauses left out \[s\] (panel scenes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stepping_seconds: Option<f64>,
    /// Steps done by this process.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
    /// Stop rows written by this process (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_rows: Option<u64>,
    /// Simulated time reached [L/√(E/ρ)].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time: Option<f64>,
    /// What the `--video` sink rendered; `null` without one (`run`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub video: Option<Option<serde_json::Value>>,
    /// Frames the view sinks dropped, in all.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view_frames_dropped: Option<u64>,
    /// What each view sink did ([`crate::output::SinkReport`] as JSON).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub views: Option<serde_json::Value>,
    /// Wall time of this process's stepping loop \[s\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall_seconds: Option<f64>,
    /// Time spent writing files and handing frames to the view sinks \[s\].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub write_seconds: Option<f64>,
}

impl RunStatus {
    /// A status with only its required fields, written now.
    pub fn new(status: &str, step: u64) -> Self {
        RunStatus {
            status: status.into(),
            step,
            finished: crate::output::timestamp(),
            ..Default::default()
        }
    }

    /// The view sinks' reports and the frames they dropped.
    pub fn set_views(&mut self, sinks: &[crate::output::SinkReport]) {
        self.views = serde_json::to_value(sinks).ok();
        self.view_frames_dropped = Some(sinks.iter().map(|s| s.frames_dropped).sum());
    }

    /// The file's text.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a status is plain data")
    }

    /// The status of the run in `dir`: None when it has none or it cannot be read (a
    /// run still going, or one killed before it wrote it).
    pub fn read(dir: &Path) -> Option<Self> {
        let text = std::fs::read_to_string(dir.join(STATUS_FILE)).ok()?;
        serde_json::from_str(&text).ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn written_and_read_back_with_nulls_kept_and_absent_fields_left_out() {
        let mut s = RunStatus::new("completed", 30);
        s.message = Some(None);
        s.steps = Some(30);
        let text = s.to_json();
        assert!(text.contains("\"message\": null"), "{text}");
        assert!(!text.contains("changes"), "{text}");
        let back: RunStatus = serde_json::from_str(&text).unwrap();
        assert_eq!(
            (back.status.as_str(), back.step, back.steps),
            ("completed", 30, Some(30))
        );
        let keys: Vec<String> =
            serde_json::from_str::<serde_json::Map<String, serde_json::Value>>(&text)
                .unwrap()
                .keys()
                .cloned()
                .collect();
        let text_order: Vec<usize> = keys
            .iter()
            .map(|k| text.find(&format!("\"{k}\"")).unwrap())
            .collect();
        assert!(
            text_order.windows(2).all(|w| w[0] < w[1]),
            "alphabetical, as before: {text}"
        );
    }
}
