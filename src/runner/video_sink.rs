//! The `--video` sink of a run: frames rendered while the run goes, on a file sink's
//! own thread (it never drops a frame), and the report of what it rendered.

use super::Progress;
use crate::config::SceneConfig;
use crate::output::video::{VideoConsumer, VideoStats, VideoStyle, VideoTarget};
use crate::output::{Delivery, FrameSink};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Frames queued between the run's recorder and the video sink. A file sink waits when
/// full, so this only smooths the rendering's pace.
const SINK_FRAMES: usize = 4;

/// The video sink of a run and its statistics.
pub struct VideoSink {
    /// The sink, to hand to the recorder.
    pub sink: FrameSink,
    /// What it rendered, read after the run.
    pub stats: Arc<Mutex<VideoStats>>,
}

/// Starts the `--video` sink of a run (None without `--video`). Refuses scenes whose
/// frames carry no particles (only sliding scenes' do).
pub fn start_video_sink(
    path: Option<&Path>,
    config: &SceneConfig,
    progress: &dyn Progress,
) -> anyhow::Result<Option<VideoSink>> {
    let Some(path) = path else {
        return Ok(None);
    };
    if config.sliding.is_none() {
        anyhow::bail!(
            "--video {}: only sliding scenes ([sliding]) carry particles in their frames",
            path.display()
        );
    }
    let target = VideoTarget::from_path(path)?;
    let (consumer, stats, note) = VideoConsumer::open(VideoStyle::of(config), &target)?;
    if let Some(n) = note {
        progress.warning(&n);
    }
    let v = &config.video;
    progress.note(&format!(
        "video: {}×{} at {} fps, every {} frame(s) → {}",
        v.width,
        v.height,
        v.fps,
        v.frame_stride,
        path.display()
    ));
    let sink = FrameSink::spawn(
        format!("video {}", path.display()),
        Delivery::Wait,
        SINK_FRAMES,
        consumer,
    )?;
    Ok(Some(VideoSink { sink, stats }))
}

/// The statistics of a finished video as JSON (for `status.json`), and the line to
/// print about it.
pub fn video_report(stats: &VideoStats) -> (serde_json::Value, String) {
    let per_frame = |s: f64| 1e3 * s / stats.frames.max(1) as f64;
    let rate = stats.frames as f64 / stats.render_seconds.max(1e-9);
    let json = serde_json::json!({
        "path": stats.summary.as_ref().map(|s| s.path.display().to_string()),
        "encoded_mp4": stats.summary.as_ref().map(|s| s.encoded),
        "frames": stats.frames,
        "render_seconds": stats.render_seconds,
        "render_cpu_seconds": stats.render_cpu_seconds,
        "encode_seconds": stats.encode_seconds,
        "frames_per_second_rendered": rate,
    });
    let what = match &stats.summary {
        Some(s) if s.encoded => format!("{}", s.path.display()),
        Some(s) => format!("PNG frames in {}", s.path.display()),
        None => "(not finished)".into(),
    };
    let line = format!(
        "video: {} frames → {what}; drawing {:.1} ms/frame ({rate:.1} frames/s; {:.1} ms of CPU), encoding {:.1} ms/frame",
        stats.frames,
        per_frame(stats.render_seconds),
        per_frame(stats.render_cpu_seconds),
        per_frame(stats.encode_seconds)
    );
    (json, line)
}
