//! The paper's sliding system (SPEC §5): two independently generated halves stacked with
//! a non-matching interface, a fixed bottom rigid layer and a top rigid layer dragged at
//! constant x-velocity under a normal pressure.

use super::Packing;
use crate::sim::{BodyKind, Particles, RigidBody, FREE};
use glam::DVec3;

/// Geometry and loads of a sliding system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingSetup {
    /// Thickness of each rigid layer \[L\] (1.5 d0 in the paper).
    pub rigid_layer: f64,
    /// Amplitude a of the layers' corrugation \[L\] (0: flat, as in the paper).
    pub roughness: f64,
    /// Requested wavelength λ of the corrugation \[L\] (rounded to a whole number per box
    /// length).
    pub wavelength: f64,
    /// Normal pressure on the top body \[E\].
    pub pressure: f64,
    /// x-velocity of the top body [√(E/ρ)].
    pub velocity: f64,
    /// Particle density \[ρ\].
    pub density: f64,
}

/// Index of the fixed bottom body in the simulation's bodies (and its particles' tag).
pub const BOTTOM: usize = 0;
/// Index of the driven top body.
pub const TOP: usize = 1;

/// Cuts a stress-free periodic packing of the whole system into two halves at
/// mid-height and stacks them with a non-matching interface.
///
/// The top half is shifted along x by `x_offset` (periodic), so its lower surface no
/// longer fits the bottom half's upper surface, then lowered onto the bottom half by the
/// smallest distance that leaves no overlap: the two surfaces just touch and no particle
/// belongs to both. Particles with centres less than `rigid_layer` above the bottom of
/// the packing form the fixed body; those less than `rigid_layer` below its top form
/// the driven body (plus the corrugation's profile, [`LayerProfile`]). Returns the
/// particles (body tags set), the bodies, and the initial height H (bottom of the bottom
/// layer to top of the top layer) \[L\].
pub fn assemble_sliding(
    packing: &Packing,
    x_offset: f64,
    setup: &SlidingSetup,
) -> (Particles, Vec<RigidBody>, f64) {
    let lx = packing.lengths.x;
    let mid = 0.5 * packing.lengths.y;
    let mut bottom = Vec::new();
    let mut top = Vec::new();
    for (p, &r) in packing.positions.iter().zip(&packing.radii) {
        if p.y < mid {
            bottom.push((*p, r));
        } else {
            let x = (p.x + x_offset).rem_euclid(lx);
            top.push((DVec3::new(x, p.y - mid, p.z), r));
        }
    }
    stack(
        bottom,
        top,
        mid,
        packing.lengths.y - mid,
        packing.lengths,
        setup,
    )
}

/// Stacks two independently generated packings (SPEC §5 as written): the top one's
/// x and z coordinates are scaled to the bottom one's box (their relaxed lengths differ
/// by a fraction of a percent), then it is lowered until the surfaces just touch.
pub fn assemble_sliding_independent(
    bottom: &Packing,
    top: &Packing,
    setup: &SlidingSetup,
) -> (Particles, Vec<RigidBody>, f64) {
    let sx = bottom.lengths.x / top.lengths.x;
    let sz = bottom.lengths.z / top.lengths.z;
    let lower = bottom
        .positions
        .iter()
        .copied()
        .zip(bottom.radii.iter().copied())
        .collect();
    let upper = top
        .positions
        .iter()
        .zip(&top.radii)
        .map(|(p, &r)| (DVec3::new(p.x * sx, p.y, p.z * sz), r))
        .collect();
    stack(
        lower,
        upper,
        bottom.lengths.y,
        top.lengths.y,
        bottom.lengths,
        setup,
    )
}

/// Lowers `top` (local y from 0 to `top_height`) onto `bottom` (upper edge `mid`) until
/// the surfaces just touch, and makes the rigid layers.
fn stack(
    bottom: Vec<(DVec3, f64)>,
    top: Vec<(DVec3, f64)>,
    mid: f64,
    top_height: f64,
    lengths: DVec3,
    setup: &SlidingSetup,
) -> (Particles, Vec<RigidBody>, f64) {
    let (lx, lz) = (lengths.x, lengths.z);
    let min_image = |mut d: f64, l: f64| {
        d -= l * (d / l).round();
        d
    };
    // Smallest lift of the top half (its local y starts at 0) that avoids every overlap
    // with the bottom half.
    let band = 4.0 * bottom.iter().chain(&top).map(|p| p.1).fold(0.0, f64::max);
    let low_top: Vec<usize> = (0..top.len()).filter(|&j| top[j].0.y < band).collect();
    let mut shift = f64::NEG_INFINITY;
    for &(pi, ri) in &bottom {
        if pi.y < mid - band {
            continue;
        }
        for &j in &low_top {
            let (pj, rj) = top[j];
            let dx = min_image(pj.x - pi.x, lx);
            let dz = min_image(pj.z - pi.z, lz);
            let sum = ri + rj;
            let lateral2 = dx * dx + dz * dz;
            if lateral2 < sum * sum {
                shift = shift.max(pi.y - pj.y + (sum * sum - lateral2).sqrt());
            }
        }
    }
    if !shift.is_finite() {
        shift = mid;
    }
    let top_of_top = shift + top_height;
    let profile = LayerProfile::new(setup.roughness, setup.wavelength, lx);
    // Classify: bottom body, top body, free (bottom half then top half).
    let mut groups: [Vec<(DVec3, f64)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for &(p, r) in &bottom {
        let g = if p.y < setup.rigid_layer + profile.bottom(p.x) {
            0
        } else {
            2
        };
        groups[g].push((p, r));
    }
    for &(p, r) in &top {
        let lifted = DVec3::new(p.x, p.y + shift, p.z);
        let g = if lifted.y > top_of_top - setup.rigid_layer - profile.top(p.x) {
            1
        } else {
            2
        };
        groups[g].push((lifted, r));
    }
    let mut particles = Particles::default();
    for (tag, g) in [BOTTOM as u8, TOP as u8, FREE].iter().zip(&groups) {
        for &(p, r) in g {
            particles.push(p, DVec3::ZERO, r, setup.density);
            *particles.body.last_mut().expect("just pushed") = *tag;
        }
    }
    let bottom_of_system = groups[0]
        .iter()
        .map(|(p, r)| p.y - r)
        .fold(f64::INFINITY, f64::min);
    let top_of_system = groups[1]
        .iter()
        .map(|(p, r)| p.y + r)
        .fold(f64::NEG_INFINITY, f64::max);
    let bodies = fixed_and_driven_bodies(setup.velocity, setup.pressure);
    (particles, bodies, top_of_system - bottom_of_system)
}

/// The corrugation of the rigid layers: a(1 + sin 2πx/λ) added to the layers' thickness
/// \[L\], λ the requested wavelength rounded so that the box length `lx` holds a whole
/// number of them; the top layer's profile is shifted by λ/4. With a = 0 both are 0.
#[derive(Debug, Clone, Copy)]
pub struct LayerProfile {
    amplitude: f64,
    wavelength: f64,
}

impl LayerProfile {
    /// The profile of amplitude `amplitude` \[L\] and requested wavelength `wavelength`
    /// \[L\] in a box of length `lx` \[L\].
    pub fn new(amplitude: f64, wavelength: f64, lx: f64) -> Self {
        let periods = (lx / wavelength).round().max(1.0);
        LayerProfile {
            amplitude,
            wavelength: lx / periods,
        }
    }

    /// The wavelength in use \[L\].
    pub fn wavelength(&self) -> f64 {
        self.wavelength
    }

    /// Height of the teeth above the flat layer's thickness, 2a \[L\].
    pub fn crest(&self) -> f64 {
        2.0 * self.amplitude
    }

    /// Extra thickness of the bottom layer at x \[L\].
    pub fn bottom(&self, x: f64) -> f64 {
        if self.amplitude == 0.0 {
            return 0.0;
        }
        let phase = std::f64::consts::TAU * x / self.wavelength;
        self.amplitude * (1.0 + phase.sin())
    }

    /// Extra thickness of the top layer at x \[L\].
    pub fn top(&self, x: f64) -> f64 {
        self.bottom(x + 0.25 * self.wavelength)
    }
}

/// The two rigid bodies of a sheared system: [`BOTTOM`] fixed, [`TOP`] dragged along x
/// at `velocity` [√(E/ρ)] under the normal `pressure` \[E\] (y free).
pub fn fixed_and_driven_bodies(velocity: f64, pressure: f64) -> Vec<RigidBody> {
    vec![
        RigidBody::fixed("bottom"),
        RigidBody {
            name: "top".into(),
            kind: BodyKind::Driven {
                velocity_x: velocity,
                pressure,
            },
            mass: 0.0,
            velocity: DVec3::new(velocity, 0.0, 0.0),
            displacement: DVec3::ZERO,
            force: DVec3::ZERO,
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::packing::PackingReport;

    /// A simple cubic lattice of spheres of diameter `d`, `n` × `m` × 2 of them.
    fn lattice(n: usize, m: usize, d: f64) -> Packing {
        let mut positions = Vec::new();
        for i in 0..n {
            for j in 0..m {
                for k in 0..2 {
                    let c = |a: usize| (a as f64 + 0.5) * d;
                    positions.push(DVec3::new(c(i), c(j), c(k)));
                }
            }
        }
        Packing {
            lengths: DVec3::new(n as f64 * d, m as f64 * d, 2.0 * d),
            radii: vec![0.5 * d; positions.len()],
            positions,
            report: PackingReport {
                stress: [[0.0; 3]; 3],
                mean_stress: 0.0,
                fraction: 0.52,
                coordination: 6.0,
                contact_coordination: 6.0,
                steps: 0,
                converged: true,
            },
        }
    }

    fn setup(roughness: f64, wavelength: f64) -> SlidingSetup {
        SlidingSetup {
            rigid_layer: 0.012,
            roughness,
            wavelength,
            pressure: 0.01,
            velocity: 0.1,
            density: 1.0,
        }
    }

    /// Corrugated layers hold exactly the particles under their profile (the top one's
    /// shifted by λ/4), the wavelength fits the box a whole number of times, and a zero
    /// amplitude gives the flat layers.
    #[test]
    fn corrugated_layers_follow_their_profile() {
        let d = 0.01;
        let packing = lattice(40, 40, d);
        let (flat, _, h_flat) = assemble_sliding(&packing, 0.0, &setup(0.0, 0.1));
        let (rough, _, h_rough) = assemble_sliding(&packing, 0.0, &setup(0.02, 0.13));
        assert_eq!(h_flat, h_rough);
        let profile = LayerProfile::new(0.02, 0.13, 0.4);
        assert!((profile.wavelength() - 0.4 / 3.0).abs() < 1e-15);
        let count =
            |p: &Particles, body: usize| p.body.iter().filter(|&&b| b == body as u8).count();
        // Flat: the row of centres within 1.2 d0 of each end (40 × 2 particles).
        assert_eq!(count(&flat, BOTTOM), 80);
        assert_eq!(count(&flat, TOP), 80);
        assert!(count(&rough, BOTTOM) > 80 && count(&rough, TOP) > 80);
        // The lattice starts at y = 0 and the top half, stacked without offset, ends
        // at the system's top: the layers are measured from 0 and from H.
        let top_of_top = h_rough;
        for i in 0..rough.len() {
            let (p, b) = (rough.position[i], rough.body[i]);
            let in_bottom = p.y < 0.012 + profile.bottom(p.x);
            let in_top = p.y > top_of_top - 0.012 - profile.top(p.x);
            assert_eq!(b == BOTTOM as u8, in_bottom, "particle {i} at {p}");
            assert_eq!(b == TOP as u8, in_top, "particle {i} at {p}");
        }
        // The profile: 0 at its troughs, 2a at its crests, λ/4 apart from top to bottom.
        let lam = profile.wavelength();
        assert!(profile.bottom(0.75 * lam).abs() < 1e-15);
        assert!((profile.bottom(0.25 * lam) - 0.04).abs() < 1e-15);
        assert!((profile.top(0.0) - 0.04).abs() < 1e-15);
    }
}
