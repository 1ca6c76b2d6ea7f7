//! Videos of short runs checked with `ffprobe` (installed with ffmpeg by `.ci/run`):
//! `run --video` while running, the PNG fallback without ffmpeg, and bad `[video]`
//! values.

mod common;

use common::{ffprobe, thirdbody, TINY};
use std::path::Path;

/// Rows of `series.csv`: the frames the run recorded.
fn recorded_frames(dir: &Path) -> u64 {
    let text = std::fs::read_to_string(dir.join("series.csv")).unwrap();
    text.lines().count() as u64 - 1
}

/// `thirdbody run` on the tiny scene with `extra` arguments; panics with its stderr
/// on failure.
fn run(dir: &Path, steps: u32, extra: &[&str]) -> String {
    let out = thirdbody()
        .arg("run")
        .args(TINY)
        .args(["--steps", &steps.to_string(), "-q", "--headless", "--out"])
        .arg(dir)
        .args(extra)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{stderr}");
    stderr
}

#[test]
fn a_short_run_renders_an_h264_mp4_of_every_frame() {
    let tmp = tempfile::tempdir().unwrap();
    let (dir, mp4) = (tmp.path().join("run"), tmp.path().join("run.mp4"));
    let mp4_arg = mp4.to_str().unwrap();
    run(
        &dir,
        300,
        &[
            "--video",
            mp4_arg,
            "--set",
            "video.width=320",
            "--set",
            "video.height=240",
            "--set",
            "video.fps=10",
            "--set",
            "video.profile_panel=true",
        ],
    );
    // A frame at the start and every 50 steps: 7 frames, 0.7 s at 10 fps.
    let frames = recorded_frames(&dir);
    assert_eq!(frames, 7);
    let p = ffprobe(&mp4);
    assert_eq!(
        (p.codec.as_str(), p.pix_fmt.as_str()),
        ("h264", "yuv420p"),
        "{p:?}"
    );
    assert_eq!((p.width, p.height), (320, 240), "{p:?}");
    assert_eq!(p.frames, frames, "{p:?}");
    // MP4 timestamps count in the stream's time base: the duration is frames / fps,
    // up to half a frame of container rounding.
    assert!(
        (p.duration - frames as f64 / 10.0).abs() <= 0.5 / 10.0,
        "{p:?}"
    );
    let status: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("status.json")).unwrap()).unwrap();
    assert_eq!(status["video"]["frames"], frames);
    assert_eq!(status["video"]["encoded_mp4"], true);
}

#[test]
fn frame_stride_keeps_every_kth_frame() {
    let tmp = tempfile::tempdir().unwrap();
    let (dir, mp4) = (tmp.path().join("run"), tmp.path().join("strided.mp4"));
    run(
        &dir,
        300,
        &[
            "--video",
            mp4.to_str().unwrap(),
            "--set",
            "video.frame_stride=3",
            "--set",
            "video.width=160",
            "--set",
            "video.height=120",
        ],
    );
    // Frames 0, 3, 6 of the 7.
    let p = ffprobe(&mp4);
    assert_eq!(p.frames, 3, "{p:?}");
    assert!((p.duration - 3.0 / 30.0).abs() <= 0.5 / 30.0, "{p:?}");
}

#[test]
fn without_ffmpeg_the_frames_are_kept_as_png() {
    let tmp = tempfile::tempdir().unwrap();
    let (dir, mp4) = (tmp.path().join("run"), tmp.path().join("nothing.mp4"));
    let out = thirdbody()
        .env("PATH", tmp.path())
        .arg("run")
        .args(TINY)
        .args(["--steps", "100", "-q", "--headless", "--out"])
        .arg(&dir)
        .args([
            "--video",
            mp4.to_str().unwrap(),
            "--set",
            "video.width=160",
            "--set",
            "video.height=120",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(
        stderr.contains("no `ffmpeg` on PATH") && stderr.contains("nothing_frames"),
        "{stderr}"
    );
    assert!(!mp4.exists());
    let pngs = std::fs::read_dir(tmp.path().join("nothing_frames"))
        .unwrap()
        .count();
    assert_eq!(pngs as u64, recorded_frames(&dir));
}

#[test]
fn bad_video_settings_are_refused_before_the_run() {
    let tmp = tempfile::tempdir().unwrap();
    let mp4 = tmp.path().join("x.mp4");
    let mp4 = mp4.to_str().unwrap();
    for (video, args, expect) in [
        (
            mp4,
            vec!["--set", "video.width=641"],
            vec!["`video.width` = 641"],
        ),
        (
            mp4,
            vec!["--set", "video.fps=1000"],
            vec!["`video.fps` = 1000"],
        ),
        ("clip.avi", vec![], vec!["clip.avi", ".mp4"]),
    ] {
        let out = thirdbody()
            .arg("run")
            .args(TINY)
            .args([
                "--steps",
                "10",
                "-q",
                "--headless",
                "--video",
                video,
                "--out",
            ])
            .arg(tmp.path().join("bad"))
            .args(&args)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && expect.iter().all(|e| stderr.contains(e)),
            "{stderr}"
        );
    }
}
