//! thirdbody: a coarse-grained discrete element simulator of adhesive wear and
//! third-body layer formation, after Pham-Ba & Molinari (Tribology Letters 2023).
//!
//! The core (`codec`, `model`, `sim`, `scene`, `analysis`, `config`, `measure`,
//! `checkpoint`, `control`) knows nothing of files, viewers or the command line; the
//! `app`, `output` and `gui` layers do.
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
