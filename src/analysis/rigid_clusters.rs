//! Rigid clusters (SPEC §6, wear particles): regions that move as one body over a short
//! window of sliding, found from the particles' window displacements.
//!
//! 1. **Patch fits.** For every free particle, the rigid motion (exact finite rotation,
//!    [`fit_rigid_motion`]) that best takes its *patch* (itself and its interacting
//!    neighbours, positions relative to it) from where it was at the start of the
//!    window to where it is at the end. Its residual is the rms misfit over the
//!    sliding displacement s = v0·Δt of the window: small inside a region that moves as
//!    one body, large in a flowing band. A patch of fewer than [`MIN_PATCH`] points has
//!    no fit (its residual cannot tell rigid from flowing). A rigid layer's particle
//!    moves with its layer: its motion is the layer's translation, residual 0.
//! 2. **Regions.** Grown one at a time from seeds, the rigidly moving particles
//!    (residual below [`RigidThresholds::residual`]) in order of their residual, rigid
//!    layers' particles first: a rigid neighbour of the region joins it when the
//!    region's rigid motion (the seed's patch fit, refitted to the whole region each
//!    time the region doubles) predicts its displacement within
//!    [`RigidThresholds::agreement`]·s and its own patch turns as the region does
//!    (within [`RigidThresholds::rotation`]). A region is one rigid motion, not a chain
//!    of neighbours that agree pairwise: pairwise links joined a rolling aggregate to
//!    both bodies through a few contacts where the motions changed gradually
//!    (measured in the 0.3 L scenes under the full 2022 law), and they join the whole
//!    of a uniform shear whose gradient is small. A free particle joins a layer's
//!    region only when it moves with that layer; a patch straddling a contact, whose
//!    fit is a compromise between the two sides, does not turn as either.
//! 3. **Cores.** Regions of at least [`RigidThresholds::min_particles`] particles. A
//!    smaller one (a particle whose patch happens to fit, a clump of a dense band) is
//!    no region: its particles stay free for other regions and the rims.
//! 4. **Rim.** The particles at a cluster's surface touch something that moves
//!    otherwise (the bodies, the flowing band), so their own patch fits badly: up to two
//!    rings of them are added ([`super::rim`]), each particle when the motion of the
//!    cluster's particle next to it predicts its displacement within the agreement
//!    tolerance and better than either body's motion does.
//!
//! Everything is a function of the input arrays in id order: no dependence on pair
//! order or thread count.

use super::adjacency::Adjacency;
use super::clusters::BodyTag;
use super::rigid_motion::{fit_rigid_motion, RigidMotion};
use super::rim::grow_rim;
pub use super::window_motion::{PatchFit, WindowMotion, NO_CLUSTER};
use glam::DVec3;

/// Fewest points (the particle and its neighbours) a patch fit needs. Three points
/// determine a rigid motion (6 unknowns, 9 data); a fourth gives a residual that
/// measures misfit rather than noise.
pub const MIN_PATCH: usize = 4;

/// Thresholds of the rigid-cluster rule, relative to the window's sliding displacement
/// s = v0·Δt (dimensionless), and the smallest cluster.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidThresholds {
    /// Largest patch residual (rms misfit / s) of a rigidly moving particle [-].
    pub residual: f64,
    /// Largest difference between a neighbour's displacement and the one a particle's
    /// fitted motion predicts for it, over s [-].
    pub agreement: f64,
    /// Fewest linked particles of a rigid cluster's core (its rim comes on top) [-].
    pub min_particles: u32,
    /// Largest angle between two linked particles' fitted rotations \[rad\].
    pub rotation: f64,
}

/// The angle of the rotation that takes `a`'s fitted rotation to `b`'s \[rad\].
pub fn relative_angle(a: &RigidMotion, b: &RigidMotion) -> f64 {
    let q = a.rotation.inverse() * b.rotation;
    2.0 * DVec3::new(q.x, q.y, q.z).length().atan2(q.w.abs())
}

/// A rigid cluster.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidCluster {
    /// Its particles, ascending ids (core and rim).
    pub members: Vec<u32>,
    /// How many of them are core particles (linked, small residual); the rest is rim.
    pub core: u32,
}

/// Result of [`rigid_clusters`].
#[derive(Clone, Debug, PartialEq)]
pub struct RigidClusters {
    /// Patch fit of each particle (None: too few neighbours, or bad input).
    pub fits: Vec<Option<PatchFit>>,
    /// Cluster of each particle (index into `clusters`), or [`NO_CLUSTER`].
    pub cluster_of: Vec<u32>,
    /// The clusters, numbered in order of their smallest core particle.
    pub clusters: Vec<RigidCluster>,
}

impl RigidClusters {
    /// Whether particle `i`'s patch moves rigidly by `th`.
    pub fn is_rigid(&self, i: usize, th: &RigidThresholds) -> bool {
        self.fits[i].is_some_and(|f| f.residual < th.residual)
    }
}

/// Fits every particle's patch (see the module documentation).
pub fn patch_fits(m: &WindowMotion, adj: &Adjacency) -> Vec<Option<PatchFit>> {
    let mut start = Vec::new();
    let mut disp = Vec::new();
    (0..adj.len())
        .map(|i| {
            if m.scale.is_nan() || m.scale <= 0.0 {
                return None;
            }
            // A rigid layer's particle moves with its layer: no fit needed.
            let body = match m.tag(i) {
                BodyTag::Bottom => Some(m.bottom),
                BodyTag::Top => Some(m.top),
                BodyTag::Free => None,
            };
            if let Some(t) = body {
                return Some(PatchFit {
                    motion: RigidMotion::translation(t),
                    residual: 0.0,
                });
            }
            let partners = adj.of(i);
            if partners.len() + 1 < MIN_PATCH {
                return None;
            }
            start.clear();
            disp.clear();
            start.push(DVec3::ZERO);
            disp.push(*m.displacement.get(i)?);
            for &k in partners {
                start.push(m.start_offset(i, k as usize));
                disp.push(m.displacement[k as usize]);
            }
            let fit = fit_rigid_motion(&start, &disp)?;
            Some(PatchFit {
                motion: fit.motion,
                residual: fit.rms / m.scale,
            })
        })
        .collect()
}

/// The rigid clusters of the particles of `m` linked by `adj` (see the module
/// documentation). `m`'s arrays must hold `adj.len()` particles.
pub fn rigid_clusters(m: &WindowMotion, adj: &Adjacency, th: &RigidThresholds) -> RigidClusters {
    let n = adj.len();
    let fits = patch_fits(m, adj);
    let tol = th.agreement * m.scale;
    let rigid = |i: usize| fits[i].is_some_and(|f| f.residual < th.residual);
    // Seeds in order of their residual (rigid layers' particles first), ties by id.
    let mut seeds: Vec<usize> = (0..n).filter(|&i| rigid(i)).collect();
    seeds.sort_by(|&a, &b| {
        let (ra, rb) = (
            fits[a].map_or(0.0, |f| f.residual),
            fits[b].map_or(0.0, |f| f.residual),
        );
        ra.total_cmp(&rb).then(a.cmp(&b))
    });
    let mut core_of = vec![NO_CLUSTER; n];
    let mut tried = vec![false; n];
    let mut offset = vec![DVec3::ZERO; n];
    let mut cores: Vec<Vec<u32>> = Vec::new();
    let mut grown = Vec::new();
    let mut queue = std::collections::VecDeque::new();
    for &seed in &seeds {
        if core_of[seed] != NO_CLUSTER || tried[seed] {
            continue;
        }
        tried[seed] = true;
        // Grow one region from the seed: a rigid neighbour joins when the region's
        // rigid motion (the seed's patch fit, refitted to the whole region each time it
        // doubles) predicts its displacement within the agreement tolerance and its own
        // patch turns as the region does. The offsets from the seed are carried along
        // the growth, so a region may span the periodic box.
        let id = cores.len() as u32;
        let Some(seed_fit) = fits[seed] else {
            continue;
        };
        let mut motion = seed_fit.motion;
        grown.clear();
        grown.push(seed as u32);
        core_of[seed] = id;
        offset[seed] = DVec3::ZERO;
        queue.clear();
        queue.push_back(seed);
        let mut refit_at = 8;
        while let Some(i) = queue.pop_front() {
            for &k in adj.of(i) {
                let k = k as usize;
                if core_of[k] != NO_CLUSTER || !rigid(k) {
                    continue;
                }
                let Some(fk) = fits[k] else {
                    continue;
                };
                let r = offset[i] + m.start_offset(i, k);
                let agrees = (motion.displacement_at(r) - m.displacement[k]).length() <= tol
                    && relative_angle(&motion, &fk.motion) <= th.rotation;
                if agrees {
                    core_of[k] = id;
                    offset[k] = r;
                    grown.push(k as u32);
                    queue.push_back(k);
                }
            }
            if grown.len() >= refit_at {
                refit_at *= 2;
                let start: Vec<DVec3> = grown.iter().map(|&k| offset[k as usize]).collect();
                let disp: Vec<DVec3> = grown.iter().map(|&k| m.displacement[k as usize]).collect();
                if let Some(fit) = fit_rigid_motion(&start, &disp) {
                    motion = fit.motion;
                }
            }
        }
        if (grown.len() as u32) < th.min_particles {
            // No region: its particles stay free for other regions and the rims.
            for &k in &grown {
                core_of[k as usize] = NO_CLUSTER;
            }
            continue;
        }
        grown.sort_unstable();
        cores.push(grown.clone());
    }
    // Numbered in order of their smallest particle.
    let mut order: Vec<usize> = (0..cores.len()).collect();
    order.sort_by_key(|&c| cores[c][0]);
    let mut renumber = vec![0u32; cores.len()];
    for (new, &old) in order.iter().enumerate() {
        renumber[old] = new as u32;
    }
    for c in core_of.iter_mut().filter(|c| **c != NO_CLUSTER) {
        *c = renumber[*c as usize];
    }
    let cores: Vec<Vec<u32>> = order
        .iter()
        .map(|&c| std::mem::take(&mut cores[c]))
        .collect();
    let mut member_of = core_of;
    grow_rim(m, adj, &fits, &mut member_of, tol);
    let mut members: Vec<Vec<u32>> = cores.iter().map(|_| Vec::new()).collect();
    for (k, &c) in member_of.iter().enumerate() {
        if c != NO_CLUSTER {
            members[c as usize].push(k as u32);
        }
    }
    let mut cluster_of = vec![NO_CLUSTER; n];
    let mut clusters = Vec::new();
    for (core, list) in cores.iter().zip(members) {
        for &k in &list {
            cluster_of[k as usize] = clusters.len() as u32;
        }
        clusters.push(RigidCluster {
            members: list,
            core: core.len() as u32,
        });
    }
    RigidClusters {
        fits,
        cluster_of,
        clusters,
    }
}
