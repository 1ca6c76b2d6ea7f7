//! The junction test (SPEC §7): two flat bodies joined by one square junction of side
//! d, sheared without normal load. Junctions smaller than d* flow plastically, larger
//! ones detach into a wear particle; a sweep over d brackets d*.

use super::{fixed_and_driven_bodies, Packing, BOTTOM, TOP};
use crate::sim::{Particles, RigidBody, FREE};

/// Geometry and load of a junction test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JunctionSetup {
    /// Junction side d, along x and y \[L\].
    pub size: f64,
    /// x of the junction's centre \[L\] (periodic in x: any value).
    pub centre: f64,
    /// Thickness of each rigid layer \[L\].
    pub rigid_layer: f64,
    /// x-velocity of the top body [√(E/ρ)].
    pub velocity: f64,
    /// Particle density \[ρ\].
    pub density: f64,
}

/// Cuts the junction system from a stress-free periodic packing of L_x × H × B.
///
/// Particles are kept by their centre: the bottom body below y = (H − d)/2, the top
/// body above (H + d)/2, and between them the junction, the particles within d/2 of
/// x = `centre` (periodic distance); the rest of the gap is emptied. The junction is bonded to both bodies as
/// the packing was (no interface). Centres less than `rigid_layer` from the bottom
/// (top) of the packing form the fixed (driven) body. The test starts in steady motion,
/// not with an impact: the top body's particles move at `velocity` along x, the
/// junction's with the linear profile between the bodies (a sudden start would send
/// the top body's inertia through the junction as a shock). Returns the particles,
/// their body tags set, and the bodies: [`BOTTOM`] fixed, [`TOP`] dragged at
/// `velocity` without normal load.
pub fn assemble_junction(packing: &Packing, setup: &JunctionSetup) -> (Particles, Vec<RigidBody>) {
    let (lx, h) = (packing.lengths.x, packing.lengths.y);
    let d = setup.size;
    let lower = 0.5 * (h - d);
    let upper = 0.5 * (h + d);
    let mut particles = Particles::default();
    for (p, &r) in packing.positions.iter().zip(&packing.radii) {
        let in_gap = p.y >= lower && p.y < upper;
        let dx = p.x - setup.centre;
        if in_gap && (dx - lx * (dx / lx).round()).abs() >= 0.5 * d {
            continue;
        }
        let tag = if p.y < setup.rigid_layer {
            BOTTOM as u8
        } else if p.y > h - setup.rigid_layer {
            TOP as u8
        } else {
            FREE
        };
        let share = ((p.y - lower) / d).clamp(0.0, 1.0);
        let v = glam::DVec3::new(setup.velocity * share, 0.0, 0.0);
        particles.push(*p, v, r, setup.density);
        *particles.body.last_mut().expect("just pushed") = tag;
    }
    (particles, fixed_and_driven_bodies(setup.velocity, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{PackingReport, BOTTOM, TOP};
    use glam::DVec3;

    /// A grid of particles 0.01 apart in a 0.2 × 0.2 × 0.01 box, cut with a junction of
    /// side 0.06 centred at x = `centre`: the particles, their bodies, and the grid's size.
    fn grid_junction(centre: f64) -> (Particles, Vec<RigidBody>, usize) {
        let mut positions = Vec::new();
        for i in 0..20 {
            for j in 0..20 {
                positions.push(DVec3::new(
                    0.005 + 0.01 * i as f64,
                    0.005 + 0.01 * j as f64,
                    0.005,
                ));
            }
        }
        let n = positions.len();
        let packing = Packing {
            lengths: DVec3::new(0.2, 0.2, 0.01),
            positions,
            radii: vec![0.005; n],
            report: PackingReport::default(),
        };
        let setup = JunctionSetup {
            size: 0.06,
            centre,
            rigid_layer: 0.02,
            velocity: 0.05,
            density: 1.0,
        };
        let (p, bodies) = assemble_junction(&packing, &setup);
        (p, bodies, n)
    }

    #[test]
    fn keeps_the_bodies_and_one_junction() {
        let (p, bodies, n) = grid_junction(0.1);
        // Gap rows y ∈ [0.07, 0.13): 6 rows, of which the 6 columns |x − 0.1| < 0.03 stay.
        assert_eq!(p.len(), n - 6 * 20 + 6 * 6);
        let tagged = |k: usize| p.body.iter().filter(|&&b| b == k as u8).count();
        assert_eq!(tagged(BOTTOM), 2 * 20);
        assert_eq!(tagged(TOP), 2 * 20);
        assert!(bodies[BOTTOM].is_fixed());
        assert!(matches!(
            bodies[TOP].kind,
            crate::sim::BodyKind::Driven { pressure, velocity_x } if pressure == 0.0 && velocity_x == 0.05
        ));
        for (x, v) in p.position.iter().zip(&p.velocity) {
            if x.y > 0.07 && x.y < 0.13 {
                assert!((x.x - 0.1).abs() < 0.03, "{x:?}");
            }
            // Steady start: at rest below the junction, at 0.05 above it.
            let expected = 0.05 * ((x.y - 0.07) / 0.06).clamp(0.0, 1.0);
            assert!((v.x - expected).abs() < 1e-12, "{x:?} {v:?}");
        }
    }

    /// A junction centred near the periodic end of x keeps the columns on both sides of
    /// the boundary: the same count as at the centre, the same columns shifted.
    #[test]
    fn a_junction_at_the_boundary_wraps_around_x() {
        let (p, _, n) = grid_junction(0.01);
        assert_eq!(p.len(), n - 6 * 20 + 6 * 6);
        for x in &p.position {
            if x.y > 0.07 && x.y < 0.13 {
                // Columns 0.185, 0.195 and 0.005–0.035 (i = 18, 19 and 0–3).
                assert!(x.x < 0.04 || x.x > 0.18, "{x:?}");
            }
        }
    }
}
