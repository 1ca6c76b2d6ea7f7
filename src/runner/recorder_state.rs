//! The recorder's state (all of it goes into a checkpoint) and what it does with a
//! frame: measure it, write its row of `series.csv` (with the stop rows) and hand the
//! measured frame to the other tables ([`super::tables`]).

use super::recording::Recording;
use super::tables::{
    encode_table, EventsTable, ProfilesTable, Table, WearTable, EVENTS_FILE, EVENT_COLUMNS,
    PROFILES_FILE, WEAR_COLUMNS, WEAR_FILE,
};
use super::LineSender;
use crate::codec::{DecodeError, Reader, Writer};
use crate::config::SceneConfig;
use crate::frame::Frame;
use crate::measure::{
    Analyzer, AnalyzerSettings, Observation, RawMeasurement, SummaryPoint, WearSettings,
};
use crate::output::{series_columns, series_row, RunDir, SeriesWriter, PROFILE_COLUMNS};
use anyhow::Context;
use std::path::PathBuf;

/// The recorder's own state, all of it in the checkpoint but `last_wear`.
pub(super) struct State {
    series: SeriesWriter,
    profiles: Option<ProfilesTable>,
    wear: Option<WearTable>,
    events: Option<EventsTable>,
    analyzer: Option<Analyzer>,
    pub(super) observations: Vec<SummaryPoint>,
    pub(super) frames: u64,
    /// The run loop's state at the last checkpoint (opaque here).
    pub(super) run_state: Vec<u8>,
    /// The step and wear-particle members of the last measured frame, for a dump taken
    /// at the same step. Not in the checkpoint: a run loop sends a step's dump right
    /// after its frame, and a resumed run dumps no step it had reached.
    pub(super) last_wear: Option<(u64, Vec<u32>)>,
    /// The length of `series.csv` before its stop row, once one is written (the last
    /// row of a run): a checkpoint records this length, so a resumed run removes the
    /// stop row ([`crate::output::series`]).
    series_before_stop: Option<u64>,
    /// Stop rows written by this process.
    pub(super) stops: u64,
}

impl State {
    /// The state of a new run: creates the tables (`first` fixes their columns).
    pub(super) fn create(
        config: &SceneConfig,
        dir: &RunDir,
        first: &Frame,
    ) -> anyhow::Result<Self> {
        let measured =
            first.sliding.is_some() && first.particles.is_some() && first.pairs.is_some();
        let table = |name: &str, columns: &[&str]| -> anyhow::Result<SeriesWriter> {
            let path = dir.file(name);
            SeriesWriter::create(&path, columns)
                .with_context(|| format!("cannot create {}", path.display()))
        };
        Ok(State {
            series: table("series.csv", &series_columns(first, measured))?,
            profiles: (measured && config.measurements.profiles)
                .then(|| table(PROFILES_FILE, &PROFILE_COLUMNS).map(ProfilesTable))
                .transpose()?,
            wear: measured
                .then(|| table(WEAR_FILE, &WEAR_COLUMNS).map(WearTable))
                .transpose()?,
            events: measured
                .then(|| table(EVENTS_FILE, &EVENT_COLUMNS).map(EventsTable))
                .transpose()?,
            analyzer: measured.then(|| Analyzer::new(AnalyzerSettings::from(&config.measurements))),
            observations: Vec::new(),
            frames: 0,
            run_state: Vec::new(),
            last_wear: None,
            series_before_stop: None,
            stops: 0,
        })
    }
}

fn get_writer(r: &mut Reader, path: PathBuf) -> anyhow::Result<Option<SeriesWriter>> {
    if !r.bool("output file flag")? {
        return Ok(None);
    }
    let columns = r.usize("output columns")?;
    let len = r.u64("output length")?;
    let w = SeriesWriter::resume(&path, columns, len)
        .with_context(|| format!("cannot resume {}", path.display()))?;
    Ok(Some(w))
}

impl State {
    pub(super) fn encode(&self) -> Vec<u8> {
        let mut w = Writer::new();
        w.u64(self.frames);
        w.seq(&self.observations, |w, o| o.encode(w));
        w.bool(true);
        w.usize(self.series.columns());
        w.u64(self.series_before_stop.unwrap_or(self.series.len()));
        encode_table(&mut w, self.profiles.as_ref().map(|t| t as &dyn Table));
        encode_table(&mut w, self.wear.as_ref().map(|t| t as &dyn Table));
        encode_table(&mut w, self.events.as_ref().map(|t| t as &dyn Table));
        w.bool(self.analyzer.is_some());
        if let Some(a) = &self.analyzer {
            a.encode_state(&mut w);
        }
        w.bytes_field(&self.run_state);
        w.bytes
    }

    pub(super) fn decode(
        bytes: &[u8],
        config: &SceneConfig,
        dir: &RunDir,
    ) -> anyhow::Result<State> {
        let mut r = Reader::new(bytes);
        let frames = r.u64("frames")?;
        let observations = r.seq("observations", 8, SummaryPoint::decode)?;
        let series =
            get_writer(&mut r, dir.file("series.csv"))?.ok_or_else(|| DecodeError::Invalid {
                what: "recorder state",
                detail: "no series.csv".into(),
            })?;
        let profiles = get_writer(&mut r, dir.file(PROFILES_FILE))?.map(ProfilesTable);
        let wear = get_writer(&mut r, dir.file(WEAR_FILE))?.map(WearTable);
        let events = get_writer(&mut r, dir.file(EVENTS_FILE))?.map(EventsTable);
        let analyzer = if r.bool("analyzer flag")? {
            let mut a = Analyzer::new(AnalyzerSettings::from(&config.measurements));
            a.decode_state(&mut r)?;
            Some(a)
        } else {
            None
        };
        // Checkpoints written before the run loop had a state end here.
        let run_state = if r.remaining() > 0 {
            r.bytes_field("run state")?.to_vec()
        } else {
            Vec::new()
        };
        r.finish("recorder state")?;
        Ok(State {
            series,
            profiles,
            wear,
            events,
            analyzer,
            observations,
            frames,
            run_state,
            last_wear: None,
            series_before_stop: None,
            stops: 0,
        })
    }
}

impl State {
    /// Measures one frame and writes its rows; returns the observation (sliding scenes).
    pub(super) fn record(
        &mut self,
        frame: &Frame,
        m: &crate::config::MeasurementsConfig,
        lines: &LineSender,
        out: &mut Recording,
    ) -> anyhow::Result<Option<Observation>> {
        // A frame after a stop row (a panel's scene stepped on after single steps or
        // its run length): the stop row stays, marked, and a checkpoint from here on
        // keeps it.
        self.series_before_stop = None;
        let t0 = std::time::Instant::now();
        let observation = self.analyzer.as_mut().and_then(|a| {
            RawMeasurement::from_frame(frame, m.bins, &WearSettings::from(m)).map(|raw| a.push(raw))
        });
        let t1 = std::time::Instant::now();
        out.measure_seconds += (t1 - t0).as_secs_f64();
        self.series
            .write(&series_row(frame, observation.as_ref(), false))?;
        // The tables in a fixed order; each knows which rows a frame gives it.
        let tables: [Option<&mut dyn Table>; 3] = [
            self.events.as_mut().map(|t| t as &mut dyn Table),
            self.wear.as_mut().map(|t| t as &mut dyn Table),
            self.profiles.as_mut().map(|t| t as &mut dyn Table),
        ];
        for t in tables.into_iter().flatten() {
            t.record(frame, observation.as_ref(), lines)?;
        }
        if let Some(o) = &observation {
            self.observations.push(SummaryPoint::from(o));
            self.last_wear = Some((o.raw.step, o.raw.wear_particle_members.clone()));
        }
        out.write_seconds += t1.elapsed().as_secs_f64();
        self.frames += 1;
        Ok(observation)
    }
}

impl State {
    /// Measures the frame of a stop between two frames ([`Frame::capture_stop`]) and
    /// writes its stop row of `series.csv` only: the analyzer is left as it was, and
    /// neither the summary's observations nor the frame count take it in.
    pub(super) fn record_stop(
        &mut self,
        frame: &Frame,
        m: &crate::config::MeasurementsConfig,
        out: &mut Recording,
    ) -> anyhow::Result<Option<Observation>> {
        let t0 = std::time::Instant::now();
        let observation = self.analyzer.as_ref().and_then(|a| {
            RawMeasurement::from_frame(frame, m.bins, &WearSettings::from(m)).map(|raw| a.peek(raw))
        });
        let t1 = std::time::Instant::now();
        out.measure_seconds += (t1 - t0).as_secs_f64();
        let before = self.series.len();
        self.series
            .write(&series_row(frame, observation.as_ref(), true))?;
        // `last_wear` is left alone: a dump at this step flags the detached clusters,
        // as an uninterrupted run's dump of a step between frames does.
        self.series_before_stop = Some(before);
        self.stops += 1;
        out.write_seconds += t1.elapsed().as_secs_f64();
        Ok(observation)
    }
}
