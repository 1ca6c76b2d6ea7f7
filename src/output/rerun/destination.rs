//! Where a recording goes (a spawned viewer, a viewer at a URL, a file, standard
//! output), and starting one sink thread per destination.

use super::blueprint::{self, Eye};
use super::logger::RerunLogger;
use super::paths::APPLICATION_ID;
use crate::output::frame_sink::{Delivery, FrameSink};
use crate::output::particle_view::ViewSettings;
use glam::DVec3;
use rerun::{RecordingStream, RecordingStreamBuilder};
use std::path::PathBuf;

/// Frames a live sink may hold before it drops (the viewer is busy).
const LIVE_CHANNEL_FRAMES: usize = 2;
/// Frames a file sink may hold before the recorder waits.
const FILE_CHANNEL_FRAMES: usize = 4;

/// A destination of the recording.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Destination {
    /// Spawn the `rerun` viewer (from PATH) and stream to it.
    Spawn,
    /// Stream to a viewer or server at this URL (`rerun+http://…/proxy`).
    Connect(String),
    /// Write an `.rrd` file.
    File(PathBuf),
    /// Write the `.rrd` stream to standard output.
    Stdout,
}

impl Destination {
    /// Live destinations drop frames when busy; files never do.
    pub fn delivery(&self) -> Delivery {
        match self {
            Destination::Spawn | Destination::Connect(_) => Delivery::DropWhenBusy,
            Destination::File(_) | Destination::Stdout => Delivery::Wait,
        }
    }

    /// A short description, for messages and reports.
    pub fn describe(&self) -> String {
        match self {
            Destination::Spawn => "rerun viewer (spawned)".into(),
            Destination::Connect(url) => format!("rerun viewer at {url}"),
            Destination::File(p) => format!("rerun file {}", p.display()),
            Destination::Stdout => "rerun stream on standard output".into(),
        }
    }

    fn open(&self, builder: RecordingStreamBuilder) -> anyhow::Result<RecordingStream> {
        Ok(match self {
            Destination::Spawn => builder.spawn()?,
            Destination::Connect(url) => builder.connect_grpc_opts(url.clone())?,
            Destination::File(p) => builder.save(p)?,
            Destination::Stdout => builder.stdout()?,
        })
    }
}

/// What every sink of a run shares.
#[derive(Debug, Clone)]
pub struct RecordingOptions {
    /// One recording id for every destination of the run (a viewer merges them).
    pub recording_id: String,
    /// Name shown in the viewer.
    pub recording_name: String,
    /// Send the blueprint (`--no-blueprint` turns it off).
    pub blueprint: bool,
    /// How particles are drawn.
    pub view: ViewSettings,
}

/// Opens the stream of `destination` and starts its sink thread. `cell` (lengths and
/// lower corner \[L\], from [`crate::frame::cell`]) sizes the blueprint's eye.
pub fn start(
    destination: &Destination,
    options: &RecordingOptions,
    cell: (DVec3, DVec3),
) -> anyhow::Result<FrameSink> {
    let builder = RecordingStreamBuilder::new(APPLICATION_ID)
        .recording_id(options.recording_id.clone())
        .recording_name(options.recording_name.clone())
        .send_properties(true);
    let rec = destination
        .open(builder)
        .map_err(|e| anyhow::anyhow!("{}: {e:#}", destination.describe()))?;
    if options.blueprint {
        let (lengths, origin) = cell;
        let eye = Eye {
            lengths: lengths.as_vec3().to_array(),
            bottom: origin.y as f32,
        };
        blueprint::send(&rec, eye)?;
    }
    let delivery = destination.delivery();
    let capacity = match delivery {
        Delivery::DropWhenBusy => LIVE_CHANNEL_FRAMES,
        Delivery::Wait => FILE_CHANNEL_FRAMES,
    };
    let logger = RerunLogger::new(rec, options.view, delivery == Delivery::Wait);
    Ok(FrameSink::spawn(
        destination.describe(),
        delivery,
        capacity,
        logger,
    )?)
}
