//! The rim of the rigid clusters ([`super::rigid_clusters`](mod@super::rigid_clusters)): the particles at a
//! cluster's surface touch something that moves otherwise (a body, the flowing band),
//! so their own patch fits badly and they are no core particles. Up to [`RIM_RINGS`]
//! rings of them are added: a free particle next to a cluster's particle joins that
//! cluster when the motion of the core particle the neighbour belongs by (its own, or
//! the one that admitted it) predicts its displacement within the agreement tolerance,
//! and better than either body's motion does. A body particle never joins. Each ring is
//! decided from the previous ones only, so the order of the particles is moot.

use super::adjacency::Adjacency;
use super::clusters::BodyTag;
use super::window_motion::{PatchFit, WindowMotion, NO_CLUSTER};
use glam::DVec3;

/// Rings of rim. Two reach the corners of a cluster's surface, whose particles have no
/// core neighbour; no more, so a cluster cannot creep into the material around it.
pub const RIM_RINGS: usize = 2;

/// Adds the rim to the clusters of `member_of` (cluster id per particle, or
/// [`NO_CLUSTER`]; on input the core particles only). `tol` is the agreement tolerance
/// [L].
pub(crate) fn grow_rim(
    m: &WindowMotion,
    adj: &Adjacency,
    fits: &[Option<PatchFit>],
    member_of: &mut [u32],
    tol: f64,
) {
    let n = adj.len();
    // For each member: the core particle whose motion it moves by, and its offset from
    // that particle at the start of the window [L].
    let mut carried: Vec<Option<(u32, DVec3)>> = (0..n)
        .map(|k| (member_of[k] != NO_CLUSTER).then_some((k as u32, DVec3::ZERO)))
        .collect();
    for _ in 0..RIM_RINGS {
        let mut ring = Vec::new();
        for k in 0..n {
            let free = m.body.get(k).copied().unwrap_or_default() == BodyTag::Free;
            if member_of[k] != NO_CLUSTER || !free {
                continue;
            }
            let u = m.displacement[k];
            let body_error = (u - m.bottom).length().min((u - m.top).length());
            // (error, cluster, origin, offset from the origin)
            let mut best: Option<(f64, u32, u32, DVec3)> = None;
            for &i in adj.of(k) {
                let Some((origin, offset)) = carried[i as usize] else {
                    continue;
                };
                let Some(fit) = fits[origin as usize] else {
                    continue;
                };
                let r = offset + m.start_offset(i as usize, k);
                let e = (fit.motion.displacement_at(r) - u).length();
                let c = member_of[i as usize];
                let better = best
                    .is_none_or(|(be, bc, bo, _)| e < be || (e == be && (c, origin) < (bc, bo)));
                if e <= tol && e < body_error && better {
                    best = Some((e, c, origin, r));
                }
            }
            if let Some((_, c, origin, r)) = best {
                ring.push((k, c, origin, r));
            }
        }
        if ring.is_empty() {
            break;
        }
        for (k, c, origin, r) in ring {
            member_of[k] = c;
            carried[k] = Some((origin, r));
        }
    }
}
