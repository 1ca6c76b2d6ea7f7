//! The junction test's outcome (SPEC §7): plastic flow, separation or a wear particle,
//! from the connected components of the interaction graph; and the bracket a sweep over
//! the junction size d puts on d*.

use crate::analysis::find_clusters;
use crate::frame::Frame;
use serde::Serialize;

/// Consecutive checks a detached cluster must be seen in to count as the wear
/// particle (one check could catch a chunk between two contacts).
pub const CONFIRMING_CHECKS: usize = 2;

/// What the junction became.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum JunctionOutcome {
    /// No detached cluster of the junction's size and the bodies still joined at the
    /// end: the junction flowed (smeared).
    PlasticFlow,
    /// A detached cluster of size ≈ d formed.
    WearParticle,
    /// The bodies parted without a wear particle, even `after_separation`·d after
    /// they did: the junction broke, leaving its material on both surfaces (a ductile
    /// break). Below d* like plastic flow, for the bracket.
    Separated,
}

impl JunctionOutcome {
    /// The label used in outputs.
    pub fn as_str(self) -> &'static str {
        match self {
            JunctionOutcome::PlasticFlow => "plastic-flow",
            JunctionOutcome::WearParticle => "wear-particle",
            JunctionOutcome::Separated => "separated",
        }
    }
}

/// One check of a running junction test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct JunctionCheck {
    /// Step.
    pub step: u64,
    /// Displacement of the top body \[L\].
    pub travel: f64,
    /// Tangential force on the top body −F_x, mean since the previous check [E·L²].
    pub shear_force: f64,
    /// A path of interacting particles joins the bodies.
    pub bodies_connected: bool,
    /// Particles of the largest detached cluster (0 without one).
    pub debris_particles: u32,
    /// Equivalent square side √(V_solid/(φ0 B)) of the largest detached cluster \[L\]:
    /// d for a block of the junction's size.
    pub debris_side: f64,
}

/// The result of one junction test.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JunctionResult {
    /// Junction side d \[L\].
    pub size: f64,
    /// Thickness B \[L\].
    pub thickness: f64,
    /// The outcome.
    pub outcome: JunctionOutcome,
    /// Largest detached cluster's equivalent side over the test \[L\].
    pub largest_debris_side: f64,
    /// Its particle count.
    pub largest_debris_particles: u32,
    /// Top-body displacement at which the wear particle was first seen \[L\].
    pub detached_at: Option<f64>,
    /// Top-body displacement from which the bodies stayed apart to the end \[L\].
    pub separated_at: Option<f64>,
    /// Largest mean shear force on the top body [E·L²].
    pub peak_shear_force: f64,
    /// Peak shear force over the junction's area d·B: the junction's shear strength \[E\].
    pub peak_junction_stress: f64,
    /// Bodies connected at the last check.
    pub bodies_connected_at_end: bool,
    /// Every check.
    pub checks: Vec<JunctionCheck>,
}

/// Checks a junction frame (particles and pairs captured): the bodies' connectivity
/// and the largest detached cluster of at least `min_particles` particles.
pub fn check_frame(
    frame: &Frame,
    thickness: f64,
    solid_fraction: f64,
    min_particles: u32,
) -> Option<(bool, u32, f64)> {
    let p = frame.particles.as_ref()?;
    let pairs = frame.pairs.as_ref()?;
    let report = find_clusters(p.radius.len(), pairs, &p.body_tags(), &p.radius);
    let largest = report
        .wear_particles_min(min_particles)
        .first()
        .map(|&c| report.clusters[c]);
    let (count, side) = largest
        .map(|c| {
            (
                c.particles,
                (c.volume / (solid_fraction * thickness)).sqrt(),
            )
        })
        .unwrap_or((0, 0.0));
    Some((report.bodies_connected, count, side))
}

/// The bracket a sweep puts on d*.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DStarBracket {
    /// Largest size without a wear particle (plastic flow or separated) below the
    /// smallest wear-particle size \[L\].
    pub lower: Option<f64>,
    /// Smallest size that made a wear particle \[L\].
    pub upper: Option<f64>,
    /// Geometric mean of the bounds, when both exist \[L\].
    pub estimate: Option<f64>,
    /// Every size below `upper` made no wear particle and every size from it on did.
    pub monotonic: bool,
}

/// Brackets d* from (size, outcome) pairs in any order.
pub fn bracket(results: &[(f64, JunctionOutcome)]) -> DStarBracket {
    let mut sorted = results.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let upper = sorted
        .iter()
        .find(|r| r.1 == JunctionOutcome::WearParticle)
        .map(|r| r.0);
    let lower = sorted
        .iter()
        .filter(|r| r.1 != JunctionOutcome::WearParticle && upper.is_none_or(|u| r.0 < u))
        .map(|r| r.0)
        .next_back();
    let monotonic = match upper {
        Some(u) => sorted
            .iter()
            .all(|r| (r.0 < u) == (r.1 != JunctionOutcome::WearParticle)),
        None => true,
    };
    DStarBracket {
        lower,
        upper,
        estimate: lower.zip(upper).map(|(l, u)| (l * u).sqrt()),
        monotonic,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::FrameParticles;
    use crate::sim::FREE;
    use glam::DVec3;
    use JunctionOutcome::{PlasticFlow as P, Separated as S, WearParticle as W};

    /// Bottom body 0–1, top body 2–3, a detached chain 4–5–6 and a lone particle 7.
    #[test]
    fn a_frame_gives_the_detached_cluster_and_its_side() {
        let r = 0.005;
        let n = 8;
        let frame = Frame {
            step: 0,
            time: 0.0,
            dt: 1e-4,
            law: crate::model::PairLaw::new(
                &crate::model::Material::new(
                    0.1,
                    3.125e-5,
                    0.95,
                    crate::model::LargePairRule::Strength,
                )
                .unwrap(),
            ),
            lengths: DVec3::ONE,
            kinetic_energy: 0.0,
            lost_particles: 0,
            newly_lost: Vec::new(),
            averaged_steps: 0,
            sliding: None,
            particles: Some(FrameParticles {
                position: vec![DVec3::ZERO; n],
                velocity: vec![DVec3::ZERO; n],
                radius: vec![r; n],
                initial_height: vec![0.0; n],
                body: vec![0, 0, 1, 1, FREE, FREE, FREE, FREE],
            }),
            pairs: Some(vec![(0, 1), (2, 3), (4, 5), (5, 6)]),
            window: None,
        };
        let (connected, count, side) = check_frame(&frame, 0.03, 0.6, 2).unwrap();
        assert!(!connected);
        assert_eq!(count, 3);
        let volume = 3.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        assert!((side - (volume / (0.6 * 0.03)).sqrt()).abs() < 1e-15);
        // Joined to the top body, the chain is no wear particle.
        let mut joined = frame.clone();
        joined.pairs.as_mut().unwrap().push((3, 4));
        assert_eq!(check_frame(&joined, 0.03, 0.6, 2).unwrap().1, 0);
    }

    #[test]
    fn brackets_a_monotonic_sweep() {
        let b = bracket(&[(0.2, W), (0.05, P), (0.1, P), (0.14, W)]);
        assert_eq!((b.lower, b.upper), (Some(0.1), Some(0.14)));
        assert!(b.monotonic);
        assert!((b.estimate.unwrap() - (0.1f64 * 0.14).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn flags_a_non_monotonic_sweep_and_open_brackets() {
        let b = bracket(&[(0.05, P), (0.1, W), (0.14, P), (0.2, W)]);
        assert_eq!((b.lower, b.upper), (Some(0.05), Some(0.1)));
        assert!(!b.monotonic);
        let all_plastic = bracket(&[(0.05, P), (0.1, P)]);
        assert_eq!((all_plastic.lower, all_plastic.upper), (Some(0.1), None));
        assert_eq!(all_plastic.estimate, None);
        // A separation is below d*, like plastic flow.
        let parted = bracket(&[(0.05, P), (0.3, S), (0.42, W), (0.6, W)]);
        assert_eq!((parted.lower, parted.upper), (Some(0.3), Some(0.42)));
        assert!(parted.monotonic);
        let parted_above = bracket(&[(0.05, P), (0.3, W), (0.42, S)]);
        assert!(!parted_above.monotonic);
        let all_wear = bracket(&[(0.05, W)]);
        assert_eq!((all_wear.lower, all_wear.upper), (None, Some(0.05)));
    }
}
