//! The motion of a connected group of particles over the window: its exact rigid fit,
//! and whether it wraps around the periodic box along x (a layer, not a particle).

use super::adjacency::Adjacency;
use super::rigid_clusters::WindowMotion;
use super::rigid_motion::{fit_rigid_motion, RigidFit};
use glam::DVec3;
use std::collections::{HashMap, VecDeque};

/// What [`group_motion`] gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroupMotion {
    /// The exact rigid fit of all its particles.
    pub fit: RigidFit,
    /// Following its interacting pairs leads back to a particle one box length away
    /// along x: the group closes around the periodic box (a layer across the box).
    pub wraps_x: bool,
}

/// A group's fit with the offsets it was made from, to judge the particles around it.
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedGroupMotion {
    /// The fit.
    pub motion: GroupMotion,
    /// Each member's offset from the group's first member now, unwrapped (by id) \[L\].
    pub offsets: HashMap<u32, DVec3>,
    /// The first member's displacement over the window \[L\].
    pub root_displacement: DVec3,
}

impl PlacedGroupMotion {
    /// How far the group's rigid motion misses the displacement of particle `k`, a
    /// neighbour of its member `i` \[L\].
    pub fn misfit(&self, i: usize, k: usize, w: &WindowMotion) -> Option<f64> {
        let now = *self.offsets.get(&(i as u32))? + w.minimum_image(w.position[k] - w.position[i]);
        let u = w.displacement[k];
        let start = now - (u - self.root_displacement);
        Some((self.motion.fit.motion.displacement_at(start) - u).length())
    }
}

/// The motion of the connected group `members` (ascending ids; `in_group` tells its
/// members). Offsets are unwrapped along its interacting pairs from its first member
/// (breadth first, in id order), so a group wider than half the periodic box still
/// reads whole; a member not reached that way is placed by its minimum image. A pair
/// whose two unwrapped offsets differ from its own minimum-image separation by more
/// than half the box along x closes the group around the box.
pub fn group_motion(
    members: &[u32],
    in_group: &dyn Fn(usize) -> bool,
    adj: &Adjacency,
    w: &WindowMotion,
) -> Option<GroupMotion> {
    placed_group_motion(members, in_group, adj, w).map(|p| p.motion)
}

/// [`group_motion`], with the offsets it was fitted from.
pub fn placed_group_motion(
    members: &[u32],
    in_group: &dyn Fn(usize) -> bool,
    adj: &Adjacency,
    w: &WindowMotion,
) -> Option<PlacedGroupMotion> {
    let root = *members.first()? as usize;
    let mut now: HashMap<u32, DVec3> = HashMap::with_capacity(members.len());
    now.insert(root as u32, DVec3::ZERO);
    let mut queue = VecDeque::from([root]);
    let mut wraps_x = false;
    let half_x = 0.5 * w.period.x;
    while let Some(i) = queue.pop_front() {
        let here = now[&(i as u32)];
        for &k in adj.of(i) {
            if !in_group(k as usize) {
                continue;
            }
            let d = w.minimum_image(w.position[k as usize] - w.position[i]);
            match now.get(&k) {
                Some(&there) => {
                    if half_x > 0.0 && (there - here - d).x.abs() > half_x {
                        wraps_x = true;
                    }
                }
                None => {
                    now.insert(k, here + d);
                    queue.push_back(k as usize);
                }
            }
        }
    }
    let u0 = w.displacement[root];
    let mut start = Vec::with_capacity(members.len());
    let mut disp = Vec::with_capacity(members.len());
    for &k in members {
        let r = now
            .get(&k)
            .copied()
            .unwrap_or_else(|| w.minimum_image(w.position[k as usize] - w.position[root]));
        let u = w.displacement[k as usize];
        start.push(r - (u - u0));
        disp.push(u);
    }
    Some(PlacedGroupMotion {
        motion: GroupMotion {
            fit: fit_rigid_motion(&start, &disp)?,
            wraps_x,
        },
        offsets: now,
        root_displacement: u0,
    })
}
