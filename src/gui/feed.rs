//! The panel as a consumer of frames: a frame sink (drop-when-busy) whose thread
//! prepares each frame for drawing and keeps the time series. The window takes the
//! latest prepared frame when it redraws; a frame replaced before it was drawn is
//! dropped for display, never queued.

use super::display_frame::{DisplayBuilder, DisplayFrame};
use crate::analysis::Regime;
use crate::config::SceneConfig;
use crate::output::{Delivery, FrameConsumer, FrameSink, MeasuredFrame, ViewSettings};
use crate::runner::Waker;
use std::sync::{Arc, Mutex};

/// Frames waiting for the panel's sink thread: one (a busy panel drops the rest).
const PANEL_CHANNEL_FRAMES: usize = 1;

/// The scalars of one frame, for the time series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesPoint {
    /// Step.
    pub step: u64,
    /// Sliding distance \[L\].
    pub distance: f64,
    /// h_TBL/H [-].
    pub h_tbl_over_h: f64,
    /// Its moving average [-].
    pub h_tbl_avg: f64,
    /// ρ_TBL/ρ0 (None when the fit failed) [-].
    pub rho_tbl: Option<f64>,
    /// p_T on the top body \[E\].
    pub p_t_top: f64,
    /// p_T on the bottom body \[E\].
    pub p_t_bottom: f64,
    /// p_N measured on the top body \[E\].
    pub p_n: f64,
    /// Regime label.
    pub regime: Regime,
}

/// What the sink thread hands to the window.
#[derive(Default)]
pub struct FeedState {
    /// The latest prepared frame.
    pub latest: Option<Arc<DisplayFrame>>,
    /// Frames prepared so far (the window compares it with the last it drew).
    pub sequence: u64,
    /// One point per measured frame of the current scene.
    pub history: Vec<SeriesPoint>,
    /// Scenes fed so far (a reset starts a new one and clears the history).
    pub scenes: u64,
    /// `sequence` when the current scene started (its frames are numbered after it).
    pub scene_start: u64,
}

/// The shared state between the panel's sink threads and the window.
#[derive(Clone, Default)]
pub struct PanelFeed {
    state: Arc<Mutex<FeedState>>,
}

impl PanelFeed {
    /// A sink for a new scene (the first one, or after a reset): clears the history.
    pub fn sink(&self, config: &SceneConfig, wake: Waker) -> std::io::Result<FrameSink> {
        if let Ok(mut s) = self.state.lock() {
            s.history.clear();
            s.latest = None;
            s.scenes += 1;
            s.scene_start = s.sequence;
        }
        let consumer = PanelConsumer {
            state: self.state.clone(),
            builder: DisplayBuilder::new(ViewSettings::from(&config.output)),
            wake,
        };
        FrameSink::spawn(
            "panel".into(),
            Delivery::DropWhenBusy,
            PANEL_CHANNEL_FRAMES,
            consumer,
        )
    }

    /// Runs `f` on the state (the window's side).
    pub fn with<R>(&self, f: impl FnOnce(&mut FeedState) -> R) -> Option<R> {
        self.state.lock().ok().map(|mut s| f(&mut s))
    }
}

struct PanelConsumer {
    state: Arc<Mutex<FeedState>>,
    builder: DisplayBuilder,
    wake: Waker,
}

impl FrameConsumer for PanelConsumer {
    fn consume(&mut self, m: &MeasuredFrame) -> anyhow::Result<()> {
        let display = self.builder.build(m).map(Arc::new);
        let point = m.observation.as_deref().map(|o| SeriesPoint {
            step: o.raw.step,
            distance: o.raw.distance,
            h_tbl_over_h: o.tbl.thickness,
            h_tbl_avg: o.h_tbl_avg,
            rho_tbl: o.rho_tbl,
            p_t_top: o.raw.p_t_top,
            p_t_bottom: o.raw.p_t_bottom,
            p_n: o.raw.p_n,
            regime: o.regime,
        });
        if let Ok(mut s) = self.state.lock() {
            if let Some(p) = point {
                s.history.push(p);
            }
            if display.is_some() {
                s.latest = display;
                s.sequence += 1;
            }
        }
        (self.wake)();
        Ok(())
    }
}
