//! The paper's sliding system (SPEC §5): two independently generated halves stacked with
//! a non-matching interface, a fixed bottom rigid layer and a top rigid layer dragged at
//! constant x-velocity under a normal pressure.

use super::Packing;
use crate::sim::{BodyKind, Particles, RigidBody, FREE};
use glam::DVec3;

/// Geometry and loads of a sliding system.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingSetup {
    /// Thickness of each rigid layer [L] (1.5 d0 in the paper).
    pub rigid_layer: f64,
    /// Normal pressure on the top body [E].
    pub pressure: f64,
    /// x-velocity of the top body [√(E/ρ)].
    pub velocity: f64,
    /// Particle density [ρ].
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
/// the driven body. Returns the particles (body tags set), the bodies, and the initial
/// height H (bottom of the bottom layer to top of the top layer) [L].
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
    // Classify: bottom body, top body, free (bottom half then top half).
    let mut groups: [Vec<(DVec3, f64)>; 3] = [Vec::new(), Vec::new(), Vec::new()];
    for &(p, r) in &bottom {
        let g = if p.y < setup.rigid_layer { 0 } else { 2 };
        groups[g].push((p, r));
    }
    for &(p, r) in &top {
        let lifted = DVec3::new(p.x, p.y + shift, p.z);
        let g = if lifted.y > top_of_top - setup.rigid_layer {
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

/// The two rigid bodies of a sheared system: [`BOTTOM`] fixed, [`TOP`] dragged along x
/// at `velocity` [√(E/ρ)] under the normal `pressure` [E] (y free).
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
