//! thirdbody: a coarse-grained discrete element simulator of adhesive wear and
//! third-body layer formation, after Pham-Ba & Molinari (Tribology Letters 2023).
//!
//! The core (`codec`, `model`, `sim`, `scene`, `analysis`, `config`, `measure`,
//! `checkpoint`, `control`) knows nothing of files, viewers or the command line. The
//! library's outer layers, `runner` (runs) and `study` (studies built on runs), own
//! run folders and threads through `output`; `app` (the binary's command line) and
//! `gui` (the panel) sit on top.
//!
//! # Modules
//!
//! * [`config`]: scene files: the TOML schema, `--set key=value` overrides, and
//!   validation whose errors name the file, the key, the value and the accepted range;
//!   the embedded default scene ([`config::SceneConfig::default_scene`]).
//! * [`model`]: the material (σ_m, γ or d*, restitution) and the pair force law it
//!   gives, in the paper's reduced units (E = ρ = L = 1).
//! * [`codec`]: the byte codec of checkpoints and packings, and their checksum.
//! * [`sim`]: the engine: particles, neighbour list, forces, rigid bodies and the
//!   velocity-Verlet step ([`sim::Simulation`]).
//! * [`scene`]: packings relaxed to zero stress, the sliding system, the calibration
//!   scenes, and [`scene::build_scene`], which assembles a scene from its configuration.
//! * [`frame`]: read-only snapshots of a running simulation ([`frame::Frame`]), the only
//!   thing measurements, outputs and views see of it.
//! * [`window_capture`]: the positions a frame's window displacements start from.
//! * [`measure`]: measurements from frames: the sliding system's profiles, third-body
//!   layer, wear particles and stresses, and the calibration tests' outcomes.
//! * [`analysis`]: pure numerics on frames: binning, bounds of the layer,
//!   Savitzky–Golay smoothing, Gaussian fits, clusters, regimes.
//! * [`checkpoint`]: a run's state as versioned, checksummed bytes, to resume it.
//! * [`control`]: the messages that change a running scene between two steps.
//! * [`output`]: what is written from frames: run folders, time series, profiles,
//!   particle dumps, figures, and the views (Rerun, video).
//! * [`runner`]: runs as a library: a scene built or restored from a checkpoint,
//!   stepped by the one run loop ([`runner::Runner`]) with its outputs as observers on
//!   triggers, and `status.json` ([`runner::RunStatus`]); [`runner::run`] is `thirdbody
//!   run`, [`runner::Session`] the panel's scene, [`runner::PackingCache`] keeps
//!   packings on disk.
//! * [`study`]: the calibration tests, the speed-for-accuracy trade, sweeps, their
//!   reports and re-analysis, `bench` and videos from dumps, each a function of typed
//!   options that reports through a [`runner::Progress`] and returns a typed result.
//! * [`app`]: the `thirdbody` command line: it parses, fills the library's options and
//!   prints.
//! * `gui` (feature `gui`): the egui panel on a running scene.
//!
//! # Example
//!
//! Build the default scene in a small box (0.1 L × 0.1 L instead of 0.4 L × 0.4 L),
//! slide it for 100 steps and read the tangential stress p_T on the top body:
//!
//! ```
//! use thirdbody::config::SceneConfig;
//! use thirdbody::frame::{Frame, FrameContent};
//! use thirdbody::scene::{build_scene, GeneratePackings};
//!
//! let small = ["sliding.length=0.1".to_string(), "sliding.height=0.1".to_string()];
//! let config = SceneConfig::default_scene(&small)?;
//! // Packings generated in memory; `runner::PackingCache` would keep them on disk.
//! let mut scene = build_scene(&config, &mut GeneratePackings, &mut |_progress| {})?;
//! scene.sim.run(100)?;
//! // The body forces are averaged over the steps since the last frame.
//! let frame = Frame::capture(&mut scene.sim, &scene.kind, FrameContent::default());
//! let sliding = frame.sliding.expect("the default scene is a sliding system");
//! println!("p_T = {:.3e} E after {} steps", sliding.p_t_top, frame.step);
//! assert!(sliding.p_t_top.is_finite());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![warn(missing_docs)]

pub mod analysis;
pub mod app;
pub mod checkpoint;
pub mod codec;
pub mod config;
pub mod control;
pub mod frame;
#[cfg(feature = "gui")]
pub mod gui;
pub mod measure;
pub mod model;
pub mod output;
pub mod runner;
pub mod scene;
pub mod sim;
pub mod study;
pub mod window_capture;
