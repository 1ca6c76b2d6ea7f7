//! A measured frame prepared for drawing, off the window's thread: the discs in
//! drawing order with their colours, the TBL bounds, the profiles as plot points.

use crate::analysis::Regime;
use crate::output::colormap::Rgb;
use crate::output::{MeasuredFrame, ParticleView, WEAR_COLOR};

/// One particle as drawn: centre and radius in the x–y plane \[L\], colour.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre x \[L\] (in the periodic box [0, L_x)).
    pub x: f32,
    /// Centre y \[L\].
    pub y: f32,
    /// Radius \[L\] (true to size).
    pub radius: f32,
    /// Fill colour.
    pub color: Rgb,
}

/// What the panel draws of one frame.
#[derive(Debug, Clone, PartialEq)]
pub struct DisplayFrame {
    /// Step.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Sliding distance \[L\].
    pub distance: f64,
    /// Box length along x (periodic) \[L\].
    pub length_x: f64,
    /// Bottom of the system \[L\].
    pub bottom: f64,
    /// Current height H \[L\].
    pub height: f64,
    /// Discs sorted by z, farthest from the viewer first (the view looks along −z).
    pub discs: Vec<Disc>,
    /// The same particles' colours when wear particles are highlighted (red), in the
    /// same order; empty when the frame has no wear particles.
    pub highlighted: Vec<Rgb>,
    /// Particles in the frame and drawn (the view's decimation).
    pub particles: (usize, usize),
    /// Range of initial heights the colours span \[L\], and the colour bands (0 =
    /// continuous).
    pub color_range: (f64, f64, u32),
    /// TBL bounds as heights \[L\] (lower, upper), each when found.
    pub tbl: (Option<f64>, Option<f64>),
    /// Velocity profile points (v/v0, y/H).
    pub velocity_profile: Vec<[f64; 2]>,
    /// The frame's rms velocity fluctuation points (u/v0, y/H).
    pub velocity_fluctuation: Vec<[f64; 2]>,
    /// Density profile points (ρ/ρ0, y/H): raw, Savitzky–Golay, fitted Gaussian.
    pub density: [Vec<[f64; 2]>; 3],
    /// The regime label.
    pub regime: Option<Regime>,
    /// Particles lost so far (left through a rigid layer, frozen; see `sim::lost`).
    pub lost_particles: usize,
    /// Ids of those lost since the previous frame.
    pub newly_lost: Vec<u32>,
}

/// Builds display frames; keeps the colours and grouping of the first frame (they
/// depend on the initial heights only).
pub struct DisplayBuilder {
    view: Option<ParticleView>,
    /// Colour of each particle by id (None: not drawn).
    colors: Vec<Option<Rgb>>,
    settings: crate::output::ViewSettings,
}

impl DisplayBuilder {
    /// A builder with the view settings of the scene (`[output]`).
    pub fn new(settings: crate::output::ViewSettings) -> Self {
        DisplayBuilder {
            view: None,
            colors: Vec::new(),
            settings,
        }
    }

    /// Prepares a frame; None for frames without particles or sliding state.
    pub fn build(&mut self, m: &MeasuredFrame) -> Option<DisplayFrame> {
        let f = &m.frame;
        let s = f.sliding.as_ref()?;
        let p = f.particles.as_ref()?;
        if self.view.as_ref().is_none_or(|v| v.total != p.radius.len()) {
            let view = ParticleView::new(p, &self.settings);
            self.colors = vec![None; view.total];
            for g in &view.groups {
                for (&id, &c) in g.ids.iter().zip(&g.colors) {
                    self.colors[id as usize] = Some(c);
                }
            }
            self.view = Some(view);
        }
        let view = self.view.as_ref()?;
        let mut order: Vec<usize> = (0..p.radius.len())
            .filter(|&i| self.colors[i].is_some())
            .collect();
        order.sort_by(|&a, &b| p.position[a].z.total_cmp(&p.position[b].z));
        let discs: Vec<Disc> = order
            .iter()
            .map(|&i| Disc {
                x: p.position[i].x as f32,
                y: p.position[i].y as f32,
                radius: p.radius[i] as f32,
                color: self.colors[i].unwrap_or([0, 0, 0]),
            })
            .collect();
        let o = m.observation.as_deref();
        let highlighted = match o {
            Some(o) if !o.raw.wear_particle_members.is_empty() => {
                let mut wear = vec![false; p.radius.len()];
                for &id in &o.raw.wear_particle_members {
                    wear[id as usize] = true;
                }
                order
                    .iter()
                    .zip(&discs)
                    .map(|(&i, d)| if wear[i] { WEAR_COLOR } else { d.color })
                    .collect()
            }
            _ => Vec::new(),
        };
        let (lo, hi) = p
            .initial_height
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &h| {
                (a.min(h), b.max(h))
            });
        let h = s.height;
        let bins = o.map_or(0, |o| o.velocity_profile.len());
        let centre = |k: usize| (k as f64 + 0.5) / bins as f64;
        // (value, y/H) of each bin that has a value.
        let points = |values: &[Option<f64>]| -> Vec<[f64; 2]> {
            values
                .iter()
                .enumerate()
                .filter_map(|(k, v)| v.map(|v| [v, centre(k)]))
                .collect()
        };
        let every_point = |values: &[f64]| -> Vec<[f64; 2]> {
            values
                .iter()
                .enumerate()
                .map(|(k, &v)| [v, centre(k)])
                .collect()
        };
        let velocity_profile = o.map(|o| points(&o.velocity_profile)).unwrap_or_default();
        let velocity_fluctuation = o
            .map(|o| points(&o.raw.velocity_fluctuation))
            .unwrap_or_default();
        let density: [Vec<[f64; 2]>; 3] = match o {
            Some(o) => [
                every_point(&o.raw.density),
                every_point(&o.density_smoothed),
                points(&o.density_fit),
            ],
            None => Default::default(),
        };
        Some(DisplayFrame {
            step: f.step,
            time: f.time,
            distance: s.distance,
            length_x: f.lengths.x,
            bottom: s.bottom,
            height: h,
            particles: (view.total, view.shown),
            discs,
            highlighted,
            color_range: (lo, hi, self.settings.color_bands),
            tbl: o.map_or((None, None), |o| {
                let at = |f: Option<f64>| f.map(|f| s.bottom + f * h);
                (at(o.tbl.lower), at(o.tbl.upper))
            }),
            velocity_profile,
            velocity_fluctuation,
            density,
            regime: o.map(|o| o.regime),
            lost_particles: f.lost_particles,
            newly_lost: f.newly_lost.iter().map(|l| l.id).collect(),
        })
    }
}
