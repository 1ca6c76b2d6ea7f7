//! Logs measured frames to a Rerun recording stream: static data (styles, radii,
//! colours, the fixed layer) once with the first frame, then per frame the moving
//! particles, the TBL, the profiles and the time series.

use super::paths::*;
use super::plot2d::ProfilePlot;
use crate::frame::{Frame, SlidingState};
use crate::measure::Observation;
use crate::output::colormap::Rgb;
use crate::output::frame_sink::{FrameConsumer, MeasuredFrame};
use crate::output::particle_view::{ParticleView, ViewSettings, WEAR_COLOR};
use rerun::{
    Boxes3D, Clear, Color, FillMode, LineStrips3D, Points3D, Radius, RecordingStream,
    RecordingStreamResult, Scalars, SeriesLines, TextLog, TextLogLevel, ViewCoordinates,
};
use std::time::Duration;

/// Colour of the TBL bound lines.
pub const TBL_LINE_COLOR: Rgb = [255, 255, 255];
/// Colour of the TBL band, translucent (RGBA, unmultiplied alpha).
pub const TBL_BAND_COLOR: [u8; 4] = [255, 255, 255, 36];

/// The velocity profile view: v/v0 (time-averaged) with the TBL thresholds as guides.
pub const VELOCITY_PLOT: ProfilePlot = ProfilePlot {
    path: VELOCITY_PROFILE,
    x_range: (-0.1, 1.1),
    x_ticks: &[0.0, 0.5, 1.0],
    guides: &[0.1, 0.9],
    x_label: "v/v0",
    curves: &[
        ("average", "v/v0 (time-averaged)", [0x31, 0xa3, 0xff]),
        (
            "fluctuation",
            "rms fluctuation/v0 (frame)",
            [0xff, 0x8c, 0x1a],
        ),
    ],
};

/// The density profile view: ρ/ρ0 raw, Savitzky–Golay filtered and the fitted Gaussian.
pub const DENSITY_PLOT: ProfilePlot = ProfilePlot {
    path: DENSITY_PROFILE,
    x_range: (0.0, 1.2),
    x_ticks: &[0.0, 0.5, 1.0],
    guides: &[1.0],
    x_label: "ρ/ρ0",
    curves: &[
        ("raw", "raw", [0x8c, 0x8c, 0x8c]),
        ("filtered", "filtered (SG 3, 7)", [0x31, 0xa3, 0xff]),
        ("fit", "Gaussian fit", [0xff, 0x8c, 0x1a]),
    ],
};

/// Time series: entity, legend name, colour.
const SERIES: [(&str, &str, Rgb); 10] = [
    ("series/h_tbl/raw", "h_TBL/H", [0x8c, 0x8c, 0x8c]),
    (
        "series/h_tbl/average",
        "h_TBL/H (moving average)",
        [0x31, 0xa3, 0xff],
    ),
    (RHO_TBL, "ρ_TBL/ρ0", [0xff, 0x8c, 0x1a]),
    (
        "series/p_t/top",
        "p_T on the top body [E]",
        [0x31, 0xa3, 0xff],
    ),
    (
        "series/p_t/bottom",
        "p_T on the bottom body [E]",
        [0x8c, 0x8c, 0x8c],
    ),
    (
        "series/p_n/measured",
        "p_N measured [E]",
        [0x35, 0xb7, 0x79],
    ),
    ("series/p_n/imposed", "p_N imposed [E]", [0x8c, 0x8c, 0x8c]),
    (KINETIC_ENERGY, "kinetic energy [E·L³]", [0xfd, 0xe7, 0x25]),
    (WEAR_COUNT, "wear particles", [0xe6, 0x2e, 0x2e]),
    (
        "series/largest_wear_particle",
        "largest (particles)",
        [0x8c, 0x8c, 0x8c],
    ),
];

/// How long a live view may take to receive the end of the run [s].
const LIVE_FLUSH_TIMEOUT: Duration = Duration::from_secs(10);

/// How long a file recording may take to flush a frame [s]. The SDK's file sink stops
/// writing on an I/O error (a full disk) and a flush without a timeout then never
/// returns, which held the recorder and the run with it.
const FILE_FLUSH_TIMEOUT: Duration = Duration::from_secs(30);

/// A [`FrameConsumer`] that logs to one recording stream.
pub struct RerunLogger {
    rec: RecordingStream,
    settings: ViewSettings,
    view: Option<ParticleView>,
    started: bool,
    /// Flush every frame to the sink (files: a killed run keeps every frame logged).
    flush_each_frame: bool,
    last_regime: Option<crate::analysis::Regime>,
}

fn color(c: Rgb) -> Color {
    Color::from(c)
}

/// An RGBA colour with unmultiplied alpha.
pub fn translucent([r, g, b, a]: [u8; 4]) -> Color {
    Color::from_unmultiplied_rgba(r, g, b, a)
}

impl RerunLogger {
    /// A logger for `rec`; `flush_each_frame` for file sinks.
    pub fn new(rec: RecordingStream, settings: ViewSettings, flush_each_frame: bool) -> Self {
        RerunLogger {
            rec,
            settings,
            view: None,
            started: false,
            flush_each_frame,
            last_regime: None,
        }
    }

    /// Static data, from the first frame.
    fn log_static(&mut self, frame: &Frame) -> RecordingStreamResult<()> {
        let rec = &self.rec;
        rec.log_static(WORLD, &ViewCoordinates::RIGHT_HAND_Y_UP())?;
        for (path, name, c) in SERIES {
            rec.log_static(
                path,
                &SeriesLines::new()
                    .with_names([name])
                    .with_colors([color(c)])
                    .with_widths([1.5f32]),
            )?;
        }
        let Some(p) = &frame.particles else {
            return Ok(());
        };
        for plot in [VELOCITY_PLOT, DENSITY_PLOT] {
            plot.log_axes(rec)?;
            plot.log_curve_styles(rec)?;
        }
        let view = ParticleView::new(p, &self.settings);
        for g in &view.groups {
            let colors: Vec<Color> = g.colors.iter().map(|&c| color(c)).collect();
            let style = if g.kind.is_fixed() {
                Points3D::new(ParticleView::positions(g, p))
            } else {
                Points3D::update_fields()
            };
            rec.log_static(
                particle_group(g.kind.name()),
                &style.with_radii(g.radii.clone()).with_colors(colors),
            )?;
        }
        if self.settings.highlight_wear_particles {
            rec.log_static(
                WEAR_PARTICLES,
                &Points3D::update_fields().with_colors([color(WEAR_COLOR)]),
            )?;
        }
        self.view = Some(view);
        Ok(())
    }

    fn log_frame(&mut self, m: &MeasuredFrame) -> RecordingStreamResult<()> {
        let f = &*m.frame;
        if !self.started {
            self.log_static(f)?;
            self.started = true;
        }
        let rec = &self.rec;
        rec.set_time_sequence(STEP, f.step as i64);
        rec.set_duration_secs(SIM_TIME, f.time);
        if let Some(s) = &f.sliding {
            rec.set_duration_secs(DISTANCE, s.distance);
        }
        rec.log(KINETIC_ENERGY, &Scalars::single(f.kinetic_energy))?;
        if let Some(s) = &f.sliding {
            self.log_loads(s)?;
        }
        self.log_particles(f, m.observation.as_deref())?;
        if let (Some(o), Some(s)) = (m.observation.as_deref(), &f.sliding) {
            self.log_observation(f, s, o)?;
        }
        Ok(())
    }

    fn log_loads(&self, s: &SlidingState) -> RecordingStreamResult<()> {
        let rec = &self.rec;
        rec.log("series/p_t/top", &Scalars::single(s.p_t_top))?;
        rec.log("series/p_t/bottom", &Scalars::single(s.p_t_bottom))?;
        rec.log("series/p_n/measured", &Scalars::single(s.p_n))?;
        match s.imposed_pressure {
            Some(p) => rec.log("series/p_n/imposed", &Scalars::single(p)),
            None => Ok(()), // gap control: p_N is measured only
        }
    }

    fn log_particles(&self, f: &Frame, o: Option<&Observation>) -> RecordingStreamResult<()> {
        let (Some(view), Some(p)) = (&self.view, &f.particles) else {
            return Ok(());
        };
        let rec = &self.rec;
        for g in view.groups.iter().filter(|g| !g.kind.is_fixed()) {
            rec.log(
                particle_group(g.kind.name()),
                &Points3D::update_fields().with_positions(ParticleView::positions(g, p)),
            )?;
        }
        if self.settings.highlight_wear_particles {
            let members = o.map_or(&[][..], |o| &o.raw.wear_particle_members[..]);
            let (positions, radii) = view.highlight(members, p);
            rec.log(
                WEAR_PARTICLES,
                &Points3D::update_fields()
                    .with_positions(positions)
                    .with_radii(radii),
            )?;
        }
        let l = f.lengths.as_vec3();
        let bottom = f.sliding.map_or(0.0, |s| s.bottom as f32);
        rec.log(
            DOMAIN,
            &Boxes3D::from_mins_and_sizes([(0.0, bottom, 0.0)], [(l.x, l.y, l.z)])
                .with_colors([color([110, 110, 110])])
                .with_radii([Radius::new_ui_points(0.75)]),
        )
    }

    fn log_observation(
        &mut self,
        f: &Frame,
        s: &SlidingState,
        o: &Observation,
    ) -> RecordingStreamResult<()> {
        let rec = &self.rec;
        rec.log("series/h_tbl/raw", &Scalars::single(o.tbl.thickness))?;
        rec.log("series/h_tbl/average", &Scalars::single(o.h_tbl_avg))?;
        if let Some(r) = o.rho_tbl {
            rec.log(RHO_TBL, &Scalars::single(r))?;
        }
        rec.log(WEAR_COUNT, &Scalars::single(o.raw.wear_particles as f64))?;
        rec.log(
            "series/largest_wear_particle",
            &Scalars::single(o.raw.largest_wear_particles as f64),
        )?;
        self.log_tbl_world(f, s, o)?;
        let bins = o.velocity_profile.len();
        VELOCITY_PLOT.log_curve(rec, "average", o.velocity_profile.iter().copied(), bins)?;
        let fluctuation = o.raw.velocity_fluctuation.iter().copied();
        VELOCITY_PLOT.log_curve(rec, "fluctuation", fluctuation, bins)?;
        VELOCITY_PLOT.log_tbl(rec, o.tbl.lower, o.tbl.upper)?;
        let n = o.raw.density.len();
        DENSITY_PLOT.log_curve(rec, "raw", o.raw.density.iter().map(|&v| Some(v)), n)?;
        DENSITY_PLOT.log_curve(
            rec,
            "filtered",
            o.density_smoothed.iter().map(|&v| Some(v)),
            n,
        )?;
        DENSITY_PLOT.log_curve(rec, "fit", o.density_fit.iter().copied(), n)?;
        DENSITY_PLOT.log_tbl(rec, o.tbl.lower, o.tbl.upper)?;
        let change = match self.last_regime {
            None => Some(format!("regime at start: {}", o.regime.as_str())),
            Some(r) if r != o.regime => Some(format!(
                "regime: {} → {} (distance {:.3} L)",
                r.as_str(),
                o.regime.as_str(),
                s.distance
            )),
            Some(_) => None,
        };
        self.last_regime = Some(o.regime);
        if let Some(text) = change {
            self.rec
                .log(REGIME, &TextLog::new(text).with_level(TextLogLevel::INFO))?;
        }
        Ok(())
    }

    /// TBL bounds as lines in front of the particles, and the band as a translucent box
    /// in front of them.
    fn log_tbl_world(
        &self,
        f: &Frame,
        s: &SlidingState,
        o: &Observation,
    ) -> RecordingStreamResult<()> {
        let rec = &self.rec;
        let (lx, lz) = (f.lengths.x as f32, f.lengths.z as f32);
        let y = |frac: f64| (s.bottom + frac * s.height) as f32;
        let front = lz + 0.5 * s.diameter as f32;
        let lines: Vec<Vec<[f32; 3]>> = [o.tbl.lower, o.tbl.upper]
            .into_iter()
            .flatten()
            .map(|b| vec![[0.0, y(b), front], [lx, y(b), front]])
            .collect();
        rec.log(
            TBL_BOUNDS,
            &LineStrips3D::new(lines)
                .with_colors([color(TBL_LINE_COLOR)])
                .with_radii([Radius::new_ui_points(1.5)]),
        )?;
        match (o.tbl.lower, o.tbl.upper) {
            (Some(lo), Some(hi)) if hi > lo => rec.log(
                TBL_BAND,
                &Boxes3D::from_mins_and_sizes(
                    [(0.0, y(lo), front - 0.1 * s.diameter as f32)],
                    [(lx, y(hi) - y(lo), 0.05 * s.diameter as f32)],
                )
                .with_fill_mode(FillMode::Solid)
                .with_colors([translucent(TBL_BAND_COLOR)]),
            ),
            _ => rec.log(TBL_BAND, &Clear::flat()),
        }
    }
}

impl RerunLogger {
    /// Flushes a file recording, or fails after [`FILE_FLUSH_TIMEOUT`].
    fn flush_file(&self) -> anyhow::Result<()> {
        self.rec
            .flush_with_timeout(FILE_FLUSH_TIMEOUT)
            .map_err(|e| {
                anyhow::anyhow!(
                    "the recording was not flushed within {} s ({e}); is its disk full?",
                    FILE_FLUSH_TIMEOUT.as_secs()
                )
            })
    }
}

impl FrameConsumer for RerunLogger {
    fn consume(&mut self, frame: &MeasuredFrame) -> anyhow::Result<()> {
        self.log_frame(frame)?;
        if self.flush_each_frame {
            self.flush_file()?;
        }
        Ok(())
    }

    fn finish(&mut self) -> anyhow::Result<()> {
        if self.flush_each_frame {
            self.flush_file()?;
        } else {
            // A live viewer that went away must not hold the run's end.
            self.rec.flush_with_timeout(LIVE_FLUSH_TIMEOUT)?;
        }
        Ok(())
    }
}
