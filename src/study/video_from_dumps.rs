//! Supplementary videos: `thirdbody video RUN_DIR` renders a finished run from its
//! particle dumps (`dumps/*.xyz`) and tables; `thirdbody run --video FILE.mp4` renders
//! while running, through a file sink on its own thread (it never drops a frame).

use super::options::VideoOptions;
use super::RunTables;
use crate::config::SceneConfig;
use crate::output::video::{
    thread_cpu_seconds, FrameRenderer, Picture, VideoStats, VideoStyle, VideoTarget, VideoWriter,
};
use crate::output::{read_xyz, XyzFrame};
use crate::runner::video_report;
use crate::runner::Progress;
use anyhow::Context;
use indicatif::ProgressBar;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Dumps read ahead of the renderer by `thirdbody video`.
const READ_AHEAD: usize = 2;

/// The particle dumps of a run folder, in step order.
fn list_dumps(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let dumps = dir.join("dumps");
    let mut files: Vec<PathBuf> = match std::fs::read_dir(&dumps) {
        Ok(entries) => entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|e| e == "xyz"))
            .collect(),
        Err(_) => Vec::new(),
    };
    // Zero-padded step numbers: name order is step order.
    files.sort();
    if files.is_empty() {
        anyhow::bail!(
            "{} has no particle dumps ({}/*.xyz): run with `--set output.dump_time=T` \
             (or output.dump_steps) to write them, or render while running with \
             `thirdbody run --video FILE.mp4`",
            dir.display(),
            dumps.display()
        );
    }
    Ok(files)
}

fn read_dump(path: &Path) -> anyhow::Result<XyzFrame> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    read_xyz(&text).with_context(|| format!("{}", path.display()))
}

/// The run's `config.toml` with the overrides; it must be a sliding scene.
fn read_run_config(dir: &Path, set: &[String]) -> anyhow::Result<SceneConfig> {
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
    let config = SceneConfig::parse(&text, &config_path.display().to_string(), set)?;
    if config.sliding.is_none() {
        anyhow::bail!("{}: not a sliding scene", config_path.display());
    }
    Ok(config)
}

/// A video rendered from a run's dumps: what was written and how long it took.
#[derive(Debug, Clone)]
pub struct RenderedVideo {
    /// Frames, times and the file or folder written.
    pub stats: VideoStats,
    /// The same as JSON (path, frames, seconds per stage, frames per second).
    pub json: serde_json::Value,
    /// One line for the terminal: the path, frames and rates.
    pub line: String,
}

impl std::fmt::Display for RenderedVideo {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.line)
    }
}

/// `thirdbody video RUN_DIR`: one video frame per `frame_stride`-th dump.
/// Says through `progress` when frames go to PNG files rather than an MP4, and ticks a
/// bar per frame.
pub fn video_from_dumps(
    options: &VideoOptions,
    progress: &dyn Progress,
) -> anyhow::Result<RenderedVideo> {
    let dir = &options.run_dir;
    let config = read_run_config(dir, &options.set)?;
    let stride = usize::try_from(config.video.frame_stride).unwrap_or(usize::MAX);
    let dumps: Vec<PathBuf> = list_dumps(dir)?.into_iter().step_by(stride).collect();
    let tables = RunTables::read(dir, config.video.profile_panel)?;
    let out = options.out.clone().unwrap_or_else(|| dir.join("video.mp4"));
    let target = VideoTarget::from_path(&out)?;
    let style = VideoStyle::of(&config);
    let v = style.video.clone();
    let (writer, note) = VideoWriter::open(&target, v.width, v.height, v.fps, v.crf)?;
    if let Some(n) = note {
        progress.warning(&n);
    }
    let bar = progress.bar(dumps.len() as u64, "frames");
    let mut frames = Frames {
        tables: &tables,
        style: &style,
        renderer: None,
        writer,
        stats: VideoStats::default(),
        bar: &bar,
    };
    frames.render_all(&dumps)?;
    bar.finish_and_clear();
    let mut stats = frames.stats;
    let t = Instant::now();
    stats.summary = Some(frames.writer.finish()?);
    stats.encode_seconds += t.elapsed().as_secs_f64();
    let (json, line) = video_report(&stats);
    Ok(RenderedVideo { stats, json, line })
}

/// The renderer, the writer and their times, frame after frame.
struct Frames<'a> {
    tables: &'a RunTables,
    style: &'a VideoStyle,
    /// Built from the first frame's picture.
    renderer: Option<FrameRenderer>,
    writer: VideoWriter,
    stats: VideoStats,
    bar: &'a ProgressBar,
}

impl Frames<'_> {
    /// Renders and writes every dump, read ahead on a thread of their own.
    fn render_all(&mut self, dumps: &[PathBuf]) -> anyhow::Result<()> {
        std::thread::scope(|scope| -> anyhow::Result<()> {
            // Parsing a dump takes about as long as drawing it: read ahead on a thread.
            let (tx, rx) = std::sync::mpsc::sync_channel(READ_AHEAD);
            scope.spawn(move || {
                for path in dumps {
                    let frame = read_dump(path);
                    let failed = frame.is_err();
                    if tx.send(frame).is_err() || failed {
                        break;
                    }
                }
            });
            for frame in rx {
                self.render(&frame?)?;
            }
            Ok(())
        })
    }

    /// Renders one dump with its step's table rows and writes it.
    fn render(&mut self, f: &XyzFrame) -> anyhow::Result<()> {
        let row = self.tables.series_at(f.step);
        let picture = Picture {
            particles: &f.particles,
            wear_particles: &f.wear_particles,
            box_length: f.lengths.x,
            box_thickness: f.lengths.z,
            bottom: f.origin.y,
            height: f.lengths.y,
            distance: row.and_then(|r| r.distance),
            regime: row.and_then(|r| r.regime.as_deref()),
            tbl: row.map_or([None, None], |r| r.tbl),
            velocity_profile: self.tables.profile_at(f.step),
            velocity_fluctuation: self.tables.fluctuation_at(f.step),
        };
        let t0 = Instant::now();
        let c0 = thread_cpu_seconds();
        if self.renderer.is_none() {
            self.renderer = Some(FrameRenderer::new(self.style.clone(), &picture)?);
        }
        let Some(r) = self.renderer.as_mut() else {
            return Ok(());
        };
        let pixmap = r.render(&picture);
        let t1 = Instant::now();
        let stats = &mut self.stats;
        stats.render_cpu_seconds += thread_cpu_seconds().zip(c0).map_or(0.0, |(c1, c0)| c1 - c0);
        self.writer.write(pixmap)?;
        stats.frames += 1;
        stats.render_seconds += (t1 - t0).as_secs_f64();
        stats.encode_seconds += t1.elapsed().as_secs_f64();
        self.bar.inc(1);
        Ok(())
    }
}
