//! The egui panel (feature `gui`): a window on a running scene. It is one more
//! consumer of frames (a drop-when-busy sink, like a live viewer) and one producer of
//! control messages ([`crate::control::Control`]); the simulation runs in
//! [`crate::runner::Session`], exactly as `run` would run it. The panel knows the
//! runner only: the application hands it its options and any other view sinks.

mod app;
pub mod disc_raster;
pub mod display_frame;
pub mod feed;
mod lost_message;
pub mod parameter_form;
mod particle_canvas;
mod plots;
pub mod redraw_stats;

use crate::config::SceneConfig;
use crate::output::{FrameSink, RunDir};
use crate::runner::{Session, SessionOptions, SinkFactory, Waker};
use eframe::egui;
use feed::PanelFeed;
use glam::DVec3;
use redraw_stats::RedrawStats;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};

/// Delay of the repaint a new frame or a status refresh asks for: short enough to be
/// immediate to the eye, non-zero so that egui paints once per wake, not twice.
const WAKE_DELAY: std::time::Duration = std::time::Duration::from_millis(5);

/// How the panel's window behaves.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PanelOptions {
    /// Redraw continuously instead of on new data (to measure the redraw rate).
    pub continuous_redraw: bool,
    /// Close the panel when the run length is reached (scripts, measurements).
    pub exit_at_end: bool,
}

/// Makes the view sinks besides the panel of each scene the session builds (Rerun's,
/// when the command line asks for them) from the configuration, the run folder and the
/// cell (lengths and origin \[L\]).
pub type OtherViews =
    Box<dyn FnMut(&SceneConfig, &RunDir, (DVec3, DVec3)) -> anyhow::Result<Vec<FrameSink>> + Send>;

/// Opens the panel on the scene of `options` and returns when its window is closed
/// (the session is then ended like a finished run: summary and status written).
pub fn run_panel(
    options: SessionOptions,
    panel: PanelOptions,
    other_views: OtherViews,
) -> anyhow::Result<()> {
    let context: Arc<OnceLock<egui::Context>> = Arc::new(OnceLock::new());
    let ctx = context.clone();
    let wake: Waker = Arc::new(move || {
        if let Some(c) = ctx.get() {
            // A zero-delay request makes egui paint twice (to let layouts settle);
            // a delayed one paints once, which halves the panel's cost while the
            // simulation runs (each redraw is ~60 ms of CPU with software OpenGL).
            c.request_repaint_after(WAKE_DELAY);
        }
    });
    let feed = PanelFeed::default();
    let highlight = options.config.output.highlight_wear_particles;
    let title = format!("thirdbody — {}", options.config.name);
    let sinks = sink_factory(feed.clone(), wake.clone(), other_views);
    let wake_for_interrupt = wake.clone();
    let session = Session::start(options, sinks, wake)?;
    // SIGINT/SIGTERM: the panel asks for a checkpoint and closes, as a closed window
    // does, so the outputs are complete and the run resumes with `run --resume`.
    let interrupted = crate::runner::interrupt_flag();
    let window_open = Arc::new(AtomicBool::new(true));
    wake_on_interrupt(interrupted.clone(), window_open.clone(), wake_for_interrupt);
    let stats = Arc::new(Mutex::new(RedrawStats::default()));
    let mut native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title(title)
            .with_inner_size([1440.0, 860.0]),
        ..Default::default()
    };
    // Redraw as fast as asked when measuring; otherwise the display's rate caps it.
    native.glow_options.vsync = !panel.continuous_redraw;
    // No dithering: the panel has no gradients to smooth, and the per-pixel noise is
    // one more cost of every redraw with software OpenGL.
    native.dithering = false;
    let (continuous, exit_at_end) = (panel.continuous_redraw, panel.exit_at_end);
    let app_stats = stats.clone();
    let session_ref = &session;
    let shown = eframe::run_native(
        "thirdbody",
        native,
        Box::new(move |cc| {
            let _ = context.set(cc.egui_ctx.clone());
            Ok(Box::new(app::PanelApp::new(
                session_ref,
                feed,
                app_stats,
                highlight,
                continuous,
                exit_at_end,
                interrupted,
            )))
        }),
    );
    window_open.store(false, Ordering::SeqCst);
    let report = session.finish();
    if let Ok(s) = stats.lock() {
        eprintln!("{}", s.summary());
    }
    shown.map_err(|e| {
        anyhow::anyhow!(
            "cannot open the panel's window: {e} (it needs an X11 display, e.g. `xvfb-run`, and OpenGL, e.g. Mesa)"
        )
    })?;
    let report = report?;
    eprintln!(
        "simulation: {} steps, {} frames, {:.3e} particle-steps/s while stepping; outputs in {}",
        report.steps,
        report.frames,
        report.particle_steps_per_second,
        report
            .run_dirs
            .iter()
            .map(|d| d.display().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    );
    Ok(())
}

/// Wakes the window when `interrupted` is set (a paused panel is otherwise redrawn only
/// on input), polling every 50 ms while `open`.
fn wake_on_interrupt(interrupted: Arc<AtomicBool>, open: Arc<AtomicBool>, wake: Waker) {
    std::thread::spawn(move || {
        while open.load(Ordering::SeqCst) {
            if interrupted.load(Ordering::SeqCst) {
                wake();
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
    });
}

/// The sinks of every scene the session builds: the panel, then the others.
fn sink_factory(feed: PanelFeed, wake: Waker, mut others: OtherViews) -> SinkFactory {
    Box::new(move |config, dir, first| {
        let mut sinks = vec![feed.sink(config, wake.clone())?];
        let bottom = first.sliding.as_ref().map_or(0.0, |s| s.bottom);
        let cell = (first.lengths, DVec3::new(0.0, bottom, 0.0));
        sinks.extend(others(config, dir, cell)?);
        Ok(sinks)
    })
}
