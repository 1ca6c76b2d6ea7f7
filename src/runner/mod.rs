//! Runs as a library: a scene built (packings from the cache) or restored from a
//! checkpoint, stepped by one run loop ([`Runner`]) whose outputs are observers on
//! triggers (frames to the recorder's tables, dumps, checkpoints, the progress bar),
//! and ended with a typed [`RunStatus`]. `run` ([`run()`]), `run --resume`, the panel's
//! scene ([`Session`]), `tradeoff` and the junction test all step through [`Runner`].
//!
//! This layer owns run folders, threads and signals; it knows nothing of the command
//! line (the application fills [`RunOptions`]) or of the viewers (it takes their sinks
//! from a [`ViewFactory`]).

mod bar_position;
mod cached_build;
mod checkpoint_file;
mod checkpoints;
mod dumps;
mod export;
mod interrupt;
mod interval;
mod link;
mod live_run;
mod memory;
mod options;
mod packing_cache;
mod pool;
mod prepare_new;
mod prepare_resume;
mod prepared;
mod progress;
mod recorded_frames;
mod recorder;
mod recorder_lines;
mod recorder_state;
mod recording;
mod restore;
mod run;
mod run_loop;
mod run_metadata;
mod scene_check;
mod scene_loading;
mod session;
mod session_driver;
mod session_types;
mod status;
mod tables;
mod video_sink;

pub use cached_build::{build_cached, build_with_spinner};
pub use checkpoint_file::{read_checkpoint, write_checkpoint, CHECKPOINT_FILE};
pub use export::{export_particles, Exported};
pub use interrupt::interrupt_flag;
pub use interval::Every;
pub use live_run::{Advance, LiveRun};
pub use memory::{available_memory, check_scene_size};
pub use options::{CheckOptions, ExportOptions, RunOptions, SceneChoice};
pub use packing_cache::PackingCache;
pub use pool::{in_pool, particle_steps_per_second, set_threads};
pub use progress::{Collected, LineKind, Progress, Silent};
pub use recorder_lines::{recorder_lines, LineReceiver, LineSender};
pub use restore::{check_time_step, restore_checkpoint, RestoredCheckpoint};
pub use run::{run, RunOutcome, ViewFactory};
pub use run_loop::{
    next_multiple, AdvanceError, Flow, FrameDue, FrameObserver, Observer, Reached, Runner, Trigger,
};
pub use run_metadata::run_metadata;
pub use scene_check::{check_scenes, SceneCheck};
pub use scene_loading::load_scene;
pub use session::Session;
pub use session_types::{SessionOptions, SessionReport, SinkFactory, Status, Waker};
pub use status::{RunStatus, StageSeconds, STATUS_FILE};
pub use video_sink::{start_video_sink, video_report, VideoSink};
