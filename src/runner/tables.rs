//! The tables a recorded run writes from its measured frames besides `series.csv`:
//! `profiles.csv`, `wear_particles.csv` and `events.csv`. Each is one [`Table`]: the
//! recorder hands it every measured frame, and a checkpoint holds its length
//! ([`Table::encode_state`]), so a resumed run cuts it back and appends to it.

use super::LineSender;
use crate::codec::Writer;
use crate::frame::Frame;
use crate::measure::Observation;
use crate::output::{profile_rows, SeriesWriter};

/// File name of the profiles table.
pub const PROFILES_FILE: &str = "profiles.csv";
/// File name of the wear-particle table.
pub const WEAR_FILE: &str = "wear_particles.csv";
/// File name of the events table.
pub const EVENTS_FILE: &str = "events.csv";

/// Columns of `wear_particles.csv`: one row per wear particle and frame, largest first
/// (`rank` 0); `angular_velocity_z` [√(E/ρ)/L] is empty for a frame without a wear
/// window; `detached` is 1 for a cluster that touches neither body; `span` [L] is its
/// size in the plane (2√2 R_g).
pub const WEAR_COLUMNS: [&str; 8] = [
    "step",
    "distance",
    "rank",
    "particles",
    "equivalent_diameter",
    "angular_velocity_z",
    "detached",
    "span",
];
/// Columns of `events.csv`: the particles lost and the regime changes.
pub const EVENT_COLUMNS: [&str; 6] = ["step", "time", "distance", "event", "from", "to"];

/// A table written from measured frames.
pub trait Table {
    /// Writes the rows `frame` (measured as `observation`, None for a frame that is not
    /// measured) gives this table; messages of note go to `lines`.
    fn record(
        &mut self,
        frame: &Frame,
        observation: Option<&Observation>,
        lines: &LineSender,
    ) -> anyhow::Result<()>;

    /// The file's writer.
    fn writer(&self) -> &SeriesWriter;

    /// The table's part of a checkpoint: its columns and its length in bytes.
    fn encode_state(&self, w: &mut Writer) {
        w.usize(self.writer().columns());
        w.u64(self.writer().len());
    }
}

/// A table's slot in a checkpoint: whether the run has it, then its state.
pub fn encode_table(w: &mut Writer, table: Option<&dyn Table>) {
    w.bool(table.is_some());
    if let Some(t) = table {
        t.encode_state(w);
    }
}

/// `profiles.csv`: the velocity and density profiles of each measured frame.
pub struct ProfilesTable(pub SeriesWriter);

impl Table for ProfilesTable {
    fn record(&mut self, _: &Frame, o: Option<&Observation>, _: &LineSender) -> anyhow::Result<()> {
        if let Some(o) = o {
            self.0.write_many(&profile_rows(o))?;
        }
        Ok(())
    }

    fn writer(&self) -> &SeriesWriter {
        &self.0
    }
}

/// `wear_particles.csv`: the frame's wear particles, largest first.
pub struct WearTable(pub SeriesWriter);

impl Table for WearTable {
    fn record(&mut self, _: &Frame, o: Option<&Observation>, _: &LineSender) -> anyhow::Result<()> {
        let Some(o) = o else {
            return Ok(());
        };
        let rows: Vec<Vec<String>> = o
            .raw
            .wear_particle_list
            .iter()
            .enumerate()
            .map(|(k, p)| {
                vec![
                    o.raw.step.to_string(),
                    format!("{:.9e}", o.raw.distance),
                    k.to_string(),
                    p.particles.to_string(),
                    format!("{:.6e}", p.equivalent_diameter),
                    p.angular_velocity
                        .map(|w| format!("{:.6e}", w.z))
                        .unwrap_or_default(),
                    u8::from(p.detached).to_string(),
                    format!("{:.6e}", p.span),
                ]
            })
            .collect();
        self.0.write_many(&rows)?;
        Ok(())
    }

    fn writer(&self) -> &SeriesWriter {
        &self.0
    }
}

/// `events.csv`: the particles that left the system since the last frame, with a
/// warning each (shown even when quiet), and a change
/// of regime at the frame, with a line.
pub struct EventsTable(pub SeriesWriter);

impl Table for EventsTable {
    fn record(
        &mut self,
        frame: &Frame,
        o: Option<&Observation>,
        lines: &LineSender,
    ) -> anyhow::Result<()> {
        for l in &frame.newly_lost {
            let distance = frame.sliding.map_or(0.0, |s| s.distance);
            self.0.write(&[
                l.step.to_string(),
                format!("{:.9e}", l.time),
                format!("{distance:.9e}"),
                "lost particle".into(),
                format!("id {}", l.id),
                format!(
                    "frozen at y = {:.6e} L; v = ({:.3e} {:.3e} {:.3e})",
                    l.position.y, l.velocity.x, l.velocity.y, l.velocity.z
                ),
            ])?;
            let warning = format!(
                "warning: particle {} left the system through a rigid layer at step {} (y = {:.4} L, v_y = {:.3e} √(E/ρ)); frozen there and counted in `lost_particles`",
                l.id, l.step, l.position.y, l.velocity.y
            );
            lines.warning(warning);
        }
        if let Some(o) = o {
            self.record_regime(o, lines)?;
        }
        Ok(())
    }

    fn writer(&self) -> &SeriesWriter {
        &self.0
    }
}

impl EventsTable {
    /// A change of regime at this frame: a row and a line.
    fn record_regime(&mut self, o: &Observation, lines: &LineSender) -> anyhow::Result<()> {
        let Some((from, to)) = o.regime_change else {
            return Ok(());
        };
        self.0.write(&[
            o.raw.step.to_string(),
            format!("{:.9e}", o.raw.time),
            format!("{:.9e}", o.raw.distance),
            "regime".into(),
            from.as_str().into(),
            to.as_str().into(),
        ])?;
        lines.note(format!(
            "regime: {} → {} at step {} (distance {:.3} L)",
            from.as_str(),
            to.as_str(),
            o.raw.step,
            o.raw.distance
        ));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SceneConfig;
    use crate::frame::FrameContent;
    use crate::runner::{recorder_lines, LineKind};
    use crate::scene::{build_scene, GeneratePackings};
    use crate::sim::LostParticle;
    use glam::DVec3;

    /// A particle lost since the last frame is a row of `events.csv` and a warning on
    /// the recorder's lines, with its id, step and height.
    #[test]
    fn a_lost_particle_is_a_row_and_a_warning() {
        let small = [
            "sliding.length=0.1".to_string(),
            "sliding.height=0.1".to_string(),
        ];
        let config = SceneConfig::default_scene(&small).unwrap();
        let mut scene = build_scene(&config, &mut GeneratePackings, &mut |_| {}).unwrap();
        let mut frame = Frame::capture(&mut scene.sim, &scene.kind, FrameContent::default());
        frame.newly_lost.push(LostParticle {
            id: 7,
            step: 40,
            time: 0.02,
            position: DVec3::new(0.05, 0.25, 0.0),
            velocity: DVec3::new(0.0, 0.5, 0.0),
        });
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(EVENTS_FILE);
        let mut table = EventsTable(SeriesWriter::create(&path, &EVENT_COLUMNS).unwrap());
        let (sender, lines) = recorder_lines();
        table.record(&frame, None, &sender).unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let rows: Vec<&str> = text.lines().collect();
        assert_eq!(rows.len(), 2, "{text}");
        assert!(rows[1].starts_with("40,2.000000000e-2,"), "{}", rows[1]);
        assert!(rows[1].contains(",lost particle,id 7,frozen at y = 2.500000e-1 L"));
        let said = lines.take();
        assert_eq!(said.len(), 1, "{said:?}");
        let (kind, line) = &said[0];
        assert_eq!(*kind, LineKind::Warning);
        assert!(
            line.starts_with("warning: particle 7 left the system through a rigid layer at step 40 (y = 0.2500 L"),
            "{line}"
        );
    }
}
