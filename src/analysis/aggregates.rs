//! Aggregates of rigid regions: a large wear particle is not one rigid region.
//!
//! A rolling aggregate many d* across deforms inside over the window by more than the
//! agreement tolerance (its pieces were welded at different times and it is loaded
//! through its contacts), so region growing splits it into pieces that turn together:
//! measured on the paper's large-particle member at 10 L (σ_m = 0.14 E, ν = 0.2), a
//! particle ≈ 0.4 L across read as free regions of 2 504, 805, 717, 509 and 37
//! particles, 0.005–0.023 rad apart in rotation over the window, while it turned by
//! 0.06 rad against the bodies. An aggregate is grown from the largest free region, one
//! seed at a time: an adjacent free region joins when it turns as the seed does, within
//! the rotation tolerance and by less than the body tolerance at the larger of the two
//! radii of gyration, and does not slip where they touch (the seed's rotation predicts
//! the displacement across most of their interacting pairs within the slip
//! tolerance). Every region is compared with the seed's rotation, not with the region
//! it touches, so a chain of gradually differing regions (a smooth flow) does not add
//! up; two aggregates rolling side by side in one gap turn alike but slip by 2ωR where
//! they touch, and stay two; bodies' regions never join.
//!
//! Everything is a function of the regions in index order: no dependence on thread
//! count.

use super::adjacency::Adjacency;
use super::rigid_clusters::{relative_angle, RigidClusters, WindowMotion, NO_CLUSTER};
use super::rigid_motion::RigidFit;
use std::collections::{BTreeMap, VecDeque};

/// How two regions must agree to be one aggregate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AggregateTolerance {
    /// Largest relative rotation over the window \[rad\].
    pub rotation: f64,
    /// Largest relative rotation times the larger radius of gyration \[L\].
    pub turn: f64,
    /// Largest misfit of the seed's rotation across a pair where two regions touch \[L\].
    pub slip: f64,
}

/// The aggregates of the free regions of `rigid` (`fits[c]`: region c's exact rigid
/// fit, None for a body's region or one without a fit): each a list of region indices,
/// its seed first, the rest ascending; aggregates in order of their seeds (largest
/// region first, ties by index). Regions without a fit are in none.
pub fn rigid_aggregates(
    rigid: &RigidClusters,
    fits: &[Option<RigidFit>],
    adj: &Adjacency,
    w: &WindowMotion,
    tolerance: &AggregateTolerance,
) -> Vec<Vec<usize>> {
    let count = rigid.clusters.len();
    let mut order: Vec<usize> = (0..count).filter(|&c| fits[c].is_some()).collect();
    order.sort_by_key(|&c| (std::cmp::Reverse(rigid.clusters[c].members.len()), c));
    let mut taken = vec![false; count];
    let mut aggregates = Vec::new();
    for &seed in &order {
        if taken[seed] {
            continue;
        }
        taken[seed] = true;
        let seed_fit = fits[seed].expect("seeds have fits");
        let agrees = |c: usize| {
            fits[c].is_some_and(|f| {
                let angle = relative_angle(&seed_fit.motion, &f.motion);
                let radius = seed_fit.gyration_radius.max(f.gyration_radius);
                angle <= tolerance.rotation && angle * radius <= tolerance.turn
            })
        };
        let mut members = vec![seed];
        let mut queue = VecDeque::from([seed]);
        while let Some(c) = queue.pop_front() {
            // The untaken regions touching c: region → (pairs, slipping pairs).
            let mut touching: BTreeMap<usize, (usize, usize)> = BTreeMap::new();
            for &i in &rigid.clusters[c].members {
                for &k in adj.of(i as usize) {
                    let r = rigid.cluster_of[k as usize];
                    if r == NO_CLUSTER || taken[r as usize] {
                        continue;
                    }
                    let offset = w.start_offset(i as usize, k as usize);
                    let relative = w.displacement[k as usize] - w.displacement[i as usize];
                    let predicted =
                        seed_fit.motion.displacement_at(offset) - seed_fit.motion.translation;
                    let entry = touching.entry(r as usize).or_default();
                    entry.0 += 1;
                    entry.1 += ((relative - predicted).length() > tolerance.slip) as usize;
                }
            }
            for (r, (pairs, slipping)) in touching {
                if 2 * slipping < pairs && agrees(r) {
                    taken[r] = true;
                    members.push(r);
                    queue.push_back(r);
                }
            }
        }
        members[1..].sort_unstable();
        aggregates.push(members);
    }
    aggregates
}
