//! What a particle view draws: the particles split into groups (the two rigid layers
//! and the two bodies), their colours and radii, and the decimation that caps the
//! number of points per frame. Independent of any viewer.

use super::colormap::{darken, HeightColors, Rgb};
use crate::frame::FrameParticles;
use crate::scene::{BOTTOM, TOP};

/// How the particles are drawn (from `[output]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSettings {
    /// Most points per frame [-].
    pub max_points: usize,
    /// Discrete colour bands of the height colormap; 0 = continuous.
    pub color_bands: u32,
    /// Draw wear particles again in a highlight colour.
    pub highlight_wear_particles: bool,
}

impl From<&crate::config::OutputConfig> for ViewSettings {
    fn from(o: &crate::config::OutputConfig) -> Self {
        ViewSettings {
            max_points: usize::try_from(o.max_points).unwrap_or(usize::MAX),
            color_bands: o.color_bands,
            highlight_wear_particles: o.highlight_wear_particles,
        }
    }
}

/// Brightness of the rigid layers relative to the colormap (the paper draws them
/// darker) [-].
pub const RIGID_LAYER_SHADE: f64 = 0.45;

/// Highlight colour of the particles in wear particles (red: not in viridis).
pub const WEAR_COLOR: Rgb = [0xe6, 0x2e, 0x2e];

/// Radius of a highlighted particle relative to its own, so that the highlight
/// covers the particle drawn at the same place [-].
pub const WEAR_RADIUS_SCALE: f32 = 1.08;

/// Which particles a group holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GroupKind {
    /// The fixed bottom rigid layer.
    BottomLayer,
    /// The dragged top rigid layer.
    TopLayer,
    /// Free particles that started below the initial interface.
    LowerBody,
    /// Free particles that started above it.
    UpperBody,
}

impl GroupKind {
    /// Entity name of the group (below `particles/`).
    pub fn name(self) -> &'static str {
        match self {
            GroupKind::BottomLayer => "bottom_layer",
            GroupKind::TopLayer => "top_layer",
            GroupKind::LowerBody => "lower_body",
            GroupKind::UpperBody => "upper_body",
        }
    }

    /// The group never moves (the fixed layer): its positions are drawn once.
    pub fn is_fixed(self) -> bool {
        self == GroupKind::BottomLayer
    }
}

/// One batch of points: fixed membership, colours and radii.
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleGroup {
    /// Which particles.
    pub kind: GroupKind,
    /// Particle ids, ascending.
    pub ids: Vec<u32>,
    /// Radii \[L\].
    pub radii: Vec<f32>,
    /// Colours (by initial height).
    pub colors: Vec<Rgb>,
}

/// The groups of a particle view and the decimation.
#[derive(Debug, Clone, PartialEq)]
pub struct ParticleView {
    /// Non-empty groups, bottom layer first.
    pub groups: Vec<ParticleGroup>,
    /// Every `stride`-th particle by id is drawn (1: all).
    pub stride: usize,
    /// Particles in the frame.
    pub total: usize,
    /// Particles drawn per frame.
    pub shown: usize,
    /// Height of the initial interface between the bodies \[L\].
    pub interface_height: f64,
}

/// Decimation stride: the smallest k with ⌈total / k⌉ ≤ max_points.
pub fn stride(total: usize, max_points: usize) -> usize {
    total.div_ceil(max_points.max(1)).max(1)
}

impl ParticleView {
    /// Splits the particles of a first frame into groups. The interface is taken
    /// half-way between the lowest and highest initial heights.
    pub fn new(p: &FrameParticles, settings: &ViewSettings) -> Self {
        let total = p.radius.len();
        let stride = stride(total, settings.max_points);
        let colors = Self::height_colors(p, settings.color_bands);
        let interface_height = 0.5 * (colors.lo + colors.hi);
        let kinds = [
            GroupKind::BottomLayer,
            GroupKind::TopLayer,
            GroupKind::LowerBody,
            GroupKind::UpperBody,
        ];
        let mut groups: Vec<ParticleGroup> = kinds
            .iter()
            .map(|&kind| ParticleGroup {
                kind,
                ids: Vec::new(),
                radii: Vec::new(),
                colors: Vec::new(),
            })
            .collect();
        for id in (0..total).step_by(stride) {
            let h = p.initial_height[id];
            let kind = match p.body[id] as usize {
                BOTTOM => GroupKind::BottomLayer,
                TOP => GroupKind::TopLayer,
                _ if h < interface_height => GroupKind::LowerBody,
                _ => GroupKind::UpperBody,
            };
            let mut c = colors.color(h);
            if matches!(kind, GroupKind::BottomLayer | GroupKind::TopLayer) {
                c = darken(c, RIGID_LAYER_SHADE);
            }
            let g = &mut groups[kinds.iter().position(|&k| k == kind).unwrap_or(0)];
            g.ids.push(id as u32);
            g.radii.push(p.radius[id] as f32);
            g.colors.push(c);
        }
        groups.retain(|g| !g.ids.is_empty());
        let shown = groups.iter().map(|g| g.ids.len()).sum();
        ParticleView {
            groups,
            stride,
            total,
            shown,
            interface_height,
        }
    }

    /// The colormap over the range of initial heights of `p` (lowest particle: bottom
    /// colour, highest: top colour), in `bands` bands (0: continuous).
    pub fn height_colors(p: &FrameParticles, bands: u32) -> HeightColors {
        let (lo, hi) = p
            .initial_height
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &h| {
                (a.min(h), b.max(h))
            });
        HeightColors { lo, hi, bands }
    }

    /// Whether particle `id` is drawn.
    pub fn shows(&self, id: u32) -> bool {
        (id as usize).is_multiple_of(self.stride) && (id as usize) < self.total
    }

    /// Positions of a group's particles \[L\], as f32 for the viewer.
    pub fn positions(group: &ParticleGroup, p: &FrameParticles) -> Vec<[f32; 3]> {
        group
            .ids
            .iter()
            .map(|&id| p.position[id as usize].as_vec3().to_array())
            .collect()
    }

    /// The drawn particles among `members` (e.g. the wear particles): positions \[L\] and
    /// highlight radii \[L\].
    pub fn highlight(&self, members: &[u32], p: &FrameParticles) -> (Vec<[f32; 3]>, Vec<f32>) {
        members
            .iter()
            .filter(|&&id| self.shows(id))
            .map(|&id| {
                let k = id as usize;
                (
                    p.position[k].as_vec3().to_array(),
                    p.radius[k] as f32 * WEAR_RADIUS_SCALE,
                )
            })
            .unzip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::FREE;
    use glam::DVec3;

    fn particles(n: usize) -> FrameParticles {
        let h: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
        FrameParticles {
            position: h.iter().map(|&y| DVec3::new(0.5, y, 0.01)).collect(),
            velocity: vec![DVec3::ZERO; n],
            radius: vec![0.005; n],
            initial_height: h.clone(),
            body: h
                .iter()
                .map(|&y| {
                    if y < 0.1 {
                        BOTTOM as u8
                    } else if y > 0.9 {
                        TOP as u8
                    } else {
                        FREE
                    }
                })
                .collect(),
        }
    }

    fn settings(max_points: usize) -> ViewSettings {
        ViewSettings {
            max_points,
            color_bands: 10,
            highlight_wear_particles: true,
        }
    }

    #[test]
    fn stride_is_the_smallest_that_fits() {
        assert_eq!(stride(100, 100), 1);
        assert_eq!(stride(101, 100), 2);
        assert_eq!(stride(35_000, 10_000), 4);
        assert_eq!(stride(0, 10), 1);
        assert_eq!(stride(10, 0), 10);
    }

    #[test]
    fn groups_split_by_body_and_initial_half() {
        let p = particles(100);
        let v = ParticleView::new(&p, &settings(1000));
        let kinds: Vec<GroupKind> = v.groups.iter().map(|g| g.kind).collect();
        assert_eq!(
            kinds,
            [
                GroupKind::BottomLayer,
                GroupKind::TopLayer,
                GroupKind::LowerBody,
                GroupKind::UpperBody
            ]
        );
        assert_eq!(v.shown, 100);
        let lower = &v.groups[2];
        assert!(lower
            .ids
            .iter()
            .all(|&i| p.initial_height[i as usize] < 0.5));
        // Rigid layers are drawn darker than the free particle just above them.
        let bottom = &v.groups[0];
        let lum = |c: Rgb| c.iter().map(|&x| x as u32).sum::<u32>();
        assert!(lum(*bottom.colors.last().unwrap()) < lum(lower.colors[0]));
    }

    #[test]
    fn decimation_caps_points_and_keeps_the_same_particles() {
        let p = particles(1000);
        let v = ParticleView::new(&p, &settings(300));
        assert_eq!(v.stride, 4);
        assert_eq!(v.shown, 250);
        assert!(v.groups.iter().flat_map(|g| &g.ids).all(|&i| i % 4 == 0));
        let (pos, radii) = v.highlight(&[3, 4, 8, 9], &p);
        assert_eq!(pos.len(), 2);
        assert_eq!(radii[0], 0.005 * WEAR_RADIUS_SCALE);
    }
}
