//! Sinks of measured frames, each on its own thread behind a bounded channel, with an
//! explicit delivery policy: a live view drops frames when it is busy (the simulation
//! never waits for it), a file never drops one (the simulation waits instead).

use crate::frame::Frame;
use crate::measure::Observation;
use std::sync::mpsc::{sync_channel, Receiver, SyncSender, TrySendError};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Instant;

/// A frame and what was measured on it, shared read-only between the sinks.
#[derive(Debug, Clone)]
pub struct MeasuredFrame {
    /// The snapshot.
    pub frame: Arc<Frame>,
    /// Its measurements (sliding scenes).
    pub observation: Option<Arc<Observation>>,
}

/// What a sink does when its channel is full.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Delivery {
    /// Drop the frame and count it (live views).
    DropWhenBusy,
    /// Wait until there is room (files).
    Wait,
}

impl Delivery {
    /// Name in reports.
    pub fn as_str(self) -> &'static str {
        match self {
            Delivery::DropWhenBusy => "drop-when-busy",
            Delivery::Wait => "wait",
        }
    }
}

/// The work of a sink, run on the sink's thread.
pub trait FrameConsumer: Send + 'static {
    /// Handles one frame.
    fn consume(&mut self, frame: &MeasuredFrame) -> anyhow::Result<()>;
    /// Called once after the last frame (flush, close); nothing by default.
    fn finish(&mut self) -> anyhow::Result<()> {
        Ok(())
    }
}

/// What a sink did, at the end of the run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SinkReport {
    /// What the sink is (e.g. `rerun file runs/x/recording.rrd`).
    pub name: String,
    /// Its delivery policy.
    pub delivery: &'static str,
    /// Frames handed to it.
    pub frames_offered: u64,
    /// Frames dropped because it was busy.
    pub frames_dropped: u64,
    /// Frames it handled.
    pub frames_written: u64,
    /// Wall time its thread spent handling frames and finishing \[s\].
    pub busy_seconds: f64,
    /// Why it stopped early, if it did.
    pub error: Option<String>,
}

/// A running sink.
pub struct FrameSink {
    name: String,
    delivery: Delivery,
    sender: Option<SyncSender<MeasuredFrame>>,
    offered: u64,
    dropped: u64,
    handle: Option<JoinHandle<(u64, f64, Option<String>)>>,
}

impl FrameSink {
    /// Starts a sink thread with a channel of `capacity` frames (at least 1).
    pub fn spawn(
        name: String,
        delivery: Delivery,
        capacity: usize,
        mut consumer: impl FrameConsumer,
    ) -> std::io::Result<Self> {
        let (sender, receiver): (SyncSender<MeasuredFrame>, Receiver<MeasuredFrame>) =
            sync_channel(capacity.max(1));
        let handle = std::thread::Builder::new()
            .name("frame-sink".into())
            .spawn(move || {
                let (mut written, mut busy) = (0u64, 0.0);
                let mut error = None;
                for frame in receiver {
                    let t0 = Instant::now();
                    let result = consumer.consume(&frame);
                    busy += t0.elapsed().as_secs_f64();
                    match result {
                        Ok(()) => written += 1,
                        Err(e) => {
                            error = Some(format!("{e:#}"));
                            break;
                        }
                    }
                }
                let t0 = Instant::now();
                if let Err(e) = consumer.finish() {
                    error.get_or_insert(format!("{e:#}"));
                }
                busy += t0.elapsed().as_secs_f64();
                (written, busy, error)
            })?;
        Ok(FrameSink {
            name,
            delivery,
            sender: Some(sender),
            offered: 0,
            dropped: 0,
            handle: Some(handle),
        })
    }

    /// Hands a frame to the sink by its policy. A sink whose thread stopped (an error,
    /// reported at the end) no longer receives frames.
    pub fn offer(&mut self, frame: &MeasuredFrame) {
        let Some(sender) = &self.sender else {
            return;
        };
        self.offered += 1;
        let sent = match self.delivery {
            Delivery::Wait => sender.send(frame.clone()).map_err(|_| ()),
            Delivery::DropWhenBusy => match sender.try_send(frame.clone()) {
                Ok(()) => Ok(()),
                Err(TrySendError::Full(_)) => {
                    self.dropped += 1;
                    Ok(())
                }
                Err(TrySendError::Disconnected(_)) => Err(()),
            },
        };
        if sent.is_err() {
            self.dropped += 1;
            self.sender = None;
        }
    }

    /// Closes the channel, waits for the thread and reports.
    pub fn finish(mut self) -> SinkReport {
        self.sender = None;
        let (frames_written, busy_seconds, error) = match self.handle.take().map(|h| h.join()) {
            Some(Ok(r)) => r,
            Some(Err(_)) => (0, 0.0, Some("the sink thread panicked".to_string())),
            None => (0, 0.0, None),
        };
        SinkReport {
            name: self.name,
            delivery: self.delivery.as_str(),
            frames_offered: self.offered,
            frames_dropped: self.dropped,
            frames_written,
            busy_seconds,
            error,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use std::sync::mpsc::{channel, Sender};
    use std::time::Duration;

    fn frame(step: u64) -> MeasuredFrame {
        MeasuredFrame {
            frame: Arc::new(Frame {
                step,
                time: 0.0,
                dt: 1.0,
                law: crate::model::PairLaw::new(
                    &crate::model::Material::new(
                        0.1,
                        3.125e-5,
                        0.95,
                        crate::model::LargePairRule::Strength,
                    )
                    .unwrap(),
                ),
                lengths: DVec3::ONE,
                kinetic_energy: 0.0,
                lost_particles: 0,
                newly_lost: Vec::new(),
                averaged_steps: 1,
                sliding: None,
                particles: None,
                pairs: None,
                window: None,
            }),
            observation: None,
        }
    }

    /// Sleeps on every frame and reports the steps it saw.
    struct Slow(Sender<u64>, Duration);

    impl FrameConsumer for Slow {
        fn consume(&mut self, f: &MeasuredFrame) -> anyhow::Result<()> {
            std::thread::sleep(self.1);
            self.0.send(f.frame.step).ok();
            Ok(())
        }
    }

    /// Offers 20 frames to a one-frame sink taking `ms` per frame; returns the report,
    /// the steps it handled and how long the offers took.
    fn offer_20(delivery: Delivery, ms: u64) -> (SinkReport, Vec<u64>, Duration) {
        let (tx, rx) = channel();
        let slow = Slow(tx, Duration::from_millis(ms));
        let mut sink = FrameSink::spawn("slow".into(), delivery, 1, slow).unwrap();
        let t0 = Instant::now();
        for s in 0..20 {
            sink.offer(&frame(s));
        }
        let offering = t0.elapsed();
        let r = sink.finish();
        (r, rx.try_iter().collect(), offering)
    }

    #[test]
    fn a_busy_live_sink_drops_and_counts_without_blocking() {
        let (r, seen, offering) = offer_20(Delivery::DropWhenBusy, 50);
        assert!(offering < Duration::from_millis(40), "offer blocked");
        assert_eq!(r.frames_offered, 20);
        assert!(r.frames_dropped >= 15, "{r:?}");
        assert_eq!(r.frames_written + r.frames_dropped, 20);
        assert_eq!(seen.len() as u64, r.frames_written);
        assert_eq!(seen[0], 0, "the first frame always goes through");
    }

    #[test]
    fn a_file_sink_waits_and_never_drops() {
        let (r, seen, offering) = offer_20(Delivery::Wait, 2);
        assert_eq!((r.frames_written, r.frames_dropped), (20, 0));
        assert_eq!(seen, (0..20).collect::<Vec<_>>());
        assert!(
            offering >= Duration::from_millis(30),
            "the file sink did not wait"
        );
    }

    struct Failing;

    impl FrameConsumer for Failing {
        fn consume(&mut self, _: &MeasuredFrame) -> anyhow::Result<()> {
            anyhow::bail!("disk full")
        }
    }

    #[test]
    fn a_failing_sink_is_reported_and_does_not_stop_the_caller() {
        let mut sink = FrameSink::spawn("bad".into(), Delivery::Wait, 1, Failing).unwrap();
        for s in 0..5 {
            sink.offer(&frame(s));
        }
        let r = sink.finish();
        assert_eq!(r.error.as_deref(), Some("disk full"));
        assert_eq!(r.frames_written, 0);
    }
}
