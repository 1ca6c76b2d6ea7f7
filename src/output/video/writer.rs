//! Where rendered frames go: an H.264 MP4 through `ffmpeg`, or a PNG sequence (asked
//! for with a folder path, or the fallback when no usable ffmpeg is found: the run goes
//! on, the frames are kept, and the message says how to encode them later).

use super::ffmpeg::{find_ffmpeg, FfmpegEncoder, INSTALL_HINT};
use crate::output::raster::Canvas;
use std::path::{Path, PathBuf};

/// What the user asked for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum VideoTarget {
    /// An `.mp4` file.
    Mp4(PathBuf),
    /// A folder of `frame_NNNNNN.png`.
    PngSequence(PathBuf),
}

impl VideoTarget {
    /// `FILE.mp4` is a video; a path without extension (or an existing folder) is a
    /// folder of PNG frames; anything else is refused.
    pub fn from_path(path: &Path) -> anyhow::Result<Self> {
        let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase());
        match ext.as_deref() {
            Some("mp4") => Ok(VideoTarget::Mp4(path.to_path_buf())),
            _ if path.is_dir() => Ok(VideoTarget::PngSequence(path.to_path_buf())),
            None => Ok(VideoTarget::PngSequence(path.to_path_buf())),
            Some(e) => anyhow::bail!(
                "{}: unsupported video file type `.{e}`: accepted a `.mp4` file (H.264) or a folder for PNG frames",
                path.display()
            ),
        }
    }
}

/// File name of PNG frame `k`.
pub fn png_frame_name(k: u64) -> String {
    format!("frame_{k:06}.png")
}

enum Sink {
    Ffmpeg(FfmpegEncoder),
    Png(PathBuf),
}

/// An open video output.
pub struct VideoWriter {
    sink: Sink,
    path: PathBuf,
    frames: u64,
    fps: u32,
}

/// What was written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VideoSummary {
    /// The MP4 file or the PNG folder.
    pub path: PathBuf,
    /// Frames written.
    pub frames: u64,
    /// True for an MP4, false for PNG frames.
    pub encoded: bool,
}

impl VideoWriter {
    /// Opens `target` for `width` × `height` frames at `fps` frames/s (x264 `crf`).
    /// Returns the writer and, for the PNG fallback, a warning to show the user.
    pub fn open(
        target: &VideoTarget,
        width: u32,
        height: u32,
        fps: u32,
        crf: u32,
    ) -> anyhow::Result<(Self, Option<String>)> {
        let (sink, path, note) = match target {
            VideoTarget::Mp4(out) => match find_ffmpeg() {
                Ok(exe) => {
                    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
                        create_dir(dir)?;
                    }
                    let enc = FfmpegEncoder::spawn(&exe, out, width, height, fps, crf)?;
                    (Sink::Ffmpeg(enc), out.clone(), None)
                }
                Err(why) => {
                    let dir = fallback_dir(out);
                    create_dir(&dir)?;
                    let note = format!(
                        "warning: {why}: cannot encode {}; writing PNG frames to {} instead.\n  \
                         install ffmpeg ({INSTALL_HINT}), then encode them with:\n  \
                         ffmpeg -framerate {fps} -i {}/frame_%06d.png -c:v libx264 -crf {crf} -pix_fmt yuv420p -movflags +faststart {}",
                        out.display(),
                        dir.display(),
                        dir.display(),
                        out.display()
                    );
                    (Sink::Png(dir.clone()), dir, Some(note))
                }
            },
            VideoTarget::PngSequence(dir) => {
                create_dir(dir)?;
                (Sink::Png(dir.clone()), dir.clone(), None)
            }
        };
        Ok((
            VideoWriter {
                sink,
                path,
                frames: 0,
                fps,
            },
            note,
        ))
    }

    /// Appends a frame.
    pub fn write(&mut self, frame: &Canvas) -> anyhow::Result<()> {
        match &mut self.sink {
            Sink::Ffmpeg(enc) => enc.write(frame.rgb())?,
            Sink::Png(dir) => {
                let file = dir.join(png_frame_name(self.frames));
                frame.save_png(&file)?;
            }
        }
        self.frames += 1;
        Ok(())
    }

    /// Frames written so far.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Frames per second of the video.
    pub fn fps(&self) -> u32 {
        self.fps
    }

    /// Finishes the file (waits for the encoder).
    pub fn finish(self) -> anyhow::Result<VideoSummary> {
        let encoded = matches!(self.sink, Sink::Ffmpeg(_));
        if let Sink::Ffmpeg(enc) = self.sink {
            if self.frames == 0 {
                drop(enc);
                let _ = std::fs::remove_file(&self.path);
                anyhow::bail!("{}: no frames to encode", self.path.display());
            }
            enc.finish()
                .map_err(|e| anyhow::anyhow!("{}: {e:#}", self.path.display()))?;
        }
        Ok(VideoSummary {
            path: self.path,
            frames: self.frames,
            encoded,
        })
    }
}

/// The folder of the PNG fallback of `out.mp4`: `out_frames/` beside it.
pub fn fallback_dir(out: &Path) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "video".into());
    out.with_file_name(format!("{stem}_frames"))
}

fn create_dir(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", dir.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_by_extension() {
        assert_eq!(
            VideoTarget::from_path(Path::new("a/b.MP4")).unwrap(),
            VideoTarget::Mp4("a/b.MP4".into())
        );
        assert_eq!(
            VideoTarget::from_path(Path::new("frames")).unwrap(),
            VideoTarget::PngSequence("frames".into())
        );
        let e = VideoTarget::from_path(Path::new("x.avi"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("x.avi") && e.contains(".mp4"), "{e}");
        assert_eq!(
            fallback_dir(Path::new("out/v.mp4")),
            PathBuf::from("out/v_frames")
        );
    }

    #[test]
    fn png_sequences_number_their_frames() {
        let dir = tempfile::tempdir().unwrap();
        let target = VideoTarget::PngSequence(dir.path().join("f"));
        let (mut w, note) = VideoWriter::open(&target, 64, 64, 30, 18).unwrap();
        assert!(note.is_none());
        let frame = Canvas::new(64, 64);
        w.write(&frame).unwrap();
        w.write(&frame).unwrap();
        let s = w.finish().unwrap();
        assert_eq!((s.frames, s.encoded), (2, false));
        assert!(dir.path().join("f").join(png_frame_name(1)).is_file());
    }
}
