//! `run --video`: a frame consumer on its own sink thread (a file sink: it never drops a
//! frame) that renders every `frame_stride`-th measured frame and encodes it.

use super::picture::Picture;
use super::renderer::FrameRenderer;
use super::style::VideoStyle;
use super::writer::{VideoSummary, VideoTarget, VideoWriter};
use crate::output::thread_cpu_seconds;
use crate::output::{FrameConsumer, MeasuredFrame};
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// What the video sink did, read after the run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct VideoStats {
    /// Video frames rendered and written.
    pub frames: u64,
    /// Wall time drawing frames \[s\].
    pub render_seconds: f64,
    /// CPU time of the drawing thread spent drawing frames \[s\] (0 where the platform
    /// does not tell): the cost without the waits for a core.
    pub render_cpu_seconds: f64,
    /// Wall time handing frames to the encoder (or writing PNGs) and finishing \[s\].
    pub encode_seconds: f64,
    /// The finished file, once finished.
    pub summary: Option<VideoSummary>,
}

/// Renders measured frames into a video.
pub struct VideoConsumer {
    style: VideoStyle,
    renderer: Option<FrameRenderer>,
    writer: Option<VideoWriter>,
    offered: u64,
    stats: Arc<Mutex<VideoStats>>,
}

impl VideoConsumer {
    /// Opens `target`; returns the consumer, the handle to its statistics and, when
    /// falling back to PNG frames, the warning to show.
    pub fn open(
        style: VideoStyle,
        target: &VideoTarget,
    ) -> anyhow::Result<(Self, Arc<Mutex<VideoStats>>, Option<String>)> {
        let v = &style.video;
        let (writer, note) = VideoWriter::open(target, v.width, v.height, v.fps, v.crf)?;
        let stats = Arc::new(Mutex::new(VideoStats::default()));
        Ok((
            VideoConsumer {
                style,
                renderer: None,
                writer: Some(writer),
                offered: 0,
                stats: stats.clone(),
            },
            stats,
            note,
        ))
    }

    fn update(&self, f: impl FnOnce(&mut VideoStats)) {
        if let Ok(mut s) = self.stats.lock() {
            f(&mut s);
        }
    }
}

impl FrameConsumer for VideoConsumer {
    fn consume(&mut self, frame: &MeasuredFrame) -> anyhow::Result<()> {
        let k = self.offered;
        self.offered += 1;
        if !k.is_multiple_of(self.style.video.frame_stride) {
            return Ok(());
        }
        let Some(picture) = Picture::of_frame(frame) else {
            anyhow::bail!(
                "frame at step {} has no particles to draw",
                frame.frame.step
            );
        };
        let t0 = Instant::now();
        let c0 = thread_cpu_seconds();
        if self.renderer.is_none() {
            self.renderer = Some(FrameRenderer::new(self.style.clone(), &picture)?);
        }
        let (Some(renderer), Some(writer)) = (self.renderer.as_mut(), self.writer.as_mut()) else {
            return Ok(());
        };
        let pixmap = renderer.render(&picture);
        let t1 = Instant::now();
        let cpu = thread_cpu_seconds().zip(c0).map_or(0.0, |(c1, c0)| c1 - c0);
        writer.write(pixmap)?;
        let t2 = Instant::now();
        self.update(|s| {
            s.frames += 1;
            s.render_seconds += (t1 - t0).as_secs_f64();
            s.render_cpu_seconds += cpu;
            s.encode_seconds += (t2 - t1).as_secs_f64();
        });
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        let Some(writer) = self.writer.take() else {
            return Ok(());
        };
        let t0 = Instant::now();
        let summary = writer.finish()?;
        let dt = t0.elapsed().as_secs_f64();
        self.update(|s| {
            s.encode_seconds += dt;
            s.summary = Some(summary);
        });
        Ok(())
    }
}
