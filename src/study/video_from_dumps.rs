//! Supplementary videos: `thirdbody video RUN_DIR` renders a finished run from its
//! particle dumps (`dumps/*.xyz`) and tables; `thirdbody run --video FILE.mp4` renders
//! while running, through a file sink on its own thread (it never drops a frame).

use super::cli::VideoArgs;
use crate::config::SceneConfig;
use crate::output::video::{
    thread_cpu_seconds, FrameRenderer, Picture, VideoStats, VideoStyle, VideoTarget, VideoWriter,
};
use crate::output::{read_xyz, XyzFrame};
use crate::runner::video_report;
use crate::study::RunTables;
use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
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

/// `thirdbody video RUN_DIR`: one video frame per `frame_stride`-th dump.
pub fn video(args: &VideoArgs) -> anyhow::Result<()> {
    let dir = &args.run_dir;
    let config_path = dir.join("config.toml");
    let text = std::fs::read_to_string(&config_path)
        .with_context(|| format!("cannot read {}", config_path.display()))?;
    let config = SceneConfig::parse(&text, &config_path.display().to_string(), &args.set)?;
    if config.sliding.is_none() {
        anyhow::bail!("{}: not a sliding scene", config_path.display());
    }
    let stride = usize::try_from(config.video.frame_stride).unwrap_or(usize::MAX);
    let dumps: Vec<PathBuf> = list_dumps(dir)?.into_iter().step_by(stride).collect();
    let tables = RunTables::read(dir, config.video.profile_panel)?;
    let out = args.out.clone().unwrap_or_else(|| dir.join("video.mp4"));
    let target = VideoTarget::from_path(&out)?;
    let style = VideoStyle::of(&config);
    let v = style.video.clone();
    let (mut writer, note) = VideoWriter::open(&target, v.width, v.height, v.fps, v.crf)?;
    if let Some(n) = note {
        eprintln!("{n}");
    }
    let bar = if args.quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(dumps.len() as u64)
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:30}] {pos}/{len} frames · {per_sec} · ETA {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    let mut stats = VideoStats::default();
    std::thread::scope(|scope| -> anyhow::Result<()> {
        // Parsing a dump takes about as long as drawing it: read ahead on a thread.
        let (tx, rx) = std::sync::mpsc::sync_channel(READ_AHEAD);
        let files = &dumps;
        scope.spawn(move || {
            for path in files {
                let frame = read_dump(path);
                let failed = frame.is_err();
                if tx.send(frame).is_err() || failed {
                    break;
                }
            }
        });
        let mut renderer: Option<FrameRenderer> = None;
        for frame in rx {
            let f = frame?;
            let row = tables.series_at(f.step);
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
                velocity_profile: tables.profile_at(f.step),
                velocity_fluctuation: tables.fluctuation_at(f.step),
            };
            let t0 = Instant::now();
            let c0 = thread_cpu_seconds();
            if renderer.is_none() {
                renderer = Some(FrameRenderer::new(style.clone(), &picture)?);
            }
            let Some(r) = renderer.as_mut() else {
                continue;
            };
            let pixmap = r.render(&picture);
            let t1 = Instant::now();
            stats.render_cpu_seconds +=
                thread_cpu_seconds().zip(c0).map_or(0.0, |(c1, c0)| c1 - c0);
            writer.write(pixmap)?;
            stats.frames += 1;
            stats.render_seconds += (t1 - t0).as_secs_f64();
            stats.encode_seconds += t1.elapsed().as_secs_f64();
            bar.inc(1);
        }
        Ok(())
    })?;
    bar.finish_and_clear();
    let t = Instant::now();
    stats.summary = Some(writer.finish()?);
    stats.encode_seconds += t.elapsed().as_secs_f64();
    let (_, line) = video_report(&stats);
    if !args.quiet {
        eprintln!("{line}");
    }
    Ok(())
}
