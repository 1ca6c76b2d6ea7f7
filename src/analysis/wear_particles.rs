//! Wear particles of a frame by either rule (SPEC §6).
//!
//! * **Connectivity** (the earlier rule): a connected component of the interaction
//!   graph that touches neither rigid body. Under a normal load debris is pressed
//!   between the bodies and touches both, so this rule misses it.
//! * **Motion**: every rigid cluster ([`rigid_clusters`]) that does not belong to a
//!   body is a wear particle. A cluster belongs to a body when it contains that body's
//!   rigid-layer particles (it is then linked to the layer: the layer moves rigidly with
//!   it), or when it moves with the body's bulk: its centroid displacement is within
//!   `body_tolerance`·s of the body's (zero for the fixed bottom, the top body's
//!   displacement for the top) and its rotation turns its radius of gyration by less
//!   than that. A cluster that wraps around the periodic box along x is a layer
//!   sliding as a plug between two bands, not a particle: it is not counted. The
//!   detached components of the connectivity rule stay wear particles
//!   (debris in vacuum, the junction test's), whatever their motion; a rigid cluster
//!   inside one is not counted twice. A frame without a window (the first frame of a
//!   run) has only those.
//!
//! Both rules give each wear particle's size and, when the frame has a window, its
//! angular velocity: the rotation of the exact rigid fit of all its particles over the
//! window, divided by the window's duration.

use super::adjacency::Adjacency;
use super::clusters::{find_clusters, BodyTag};
use super::group_motion::group_motion;
use super::rigid_clusters::{rigid_clusters, RigidThresholds, WindowMotion, NO_CLUSTER};
use glam::DVec3;

/// One wear particle.
#[derive(Clone, Debug, PartialEq)]
pub struct WearParticle {
    /// Particles in it [-].
    pub particles: u32,
    /// Summed sphere volume Σ 4/3·π·r³ [L³].
    pub volume: f64,
    /// Equivalent diameter (6V/π)^(1/3) [L].
    pub equivalent_diameter: f64,
    /// Angular velocity: rotation vector over the window / Δt [√(E/ρ)/L]; None without
    /// a window. Mostly along z in the quasi-2D system.
    pub angular_velocity: Option<DVec3>,
    /// It touches neither body (a detached component); false: found by its motion.
    pub detached: bool,
    /// Its smallest particle id.
    pub first_member: u32,
}

/// The wear particles of a frame.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct WearReport {
    /// Wear particles, largest volume first (ties: smallest first member).
    pub particles: Vec<WearParticle>,
    /// Ids of their particles, ascending.
    pub members: Vec<u32>,
    /// A path of interacting particles joins the two bodies.
    pub bodies_connected: bool,
    /// Fraction of the free particles whose patch does not move rigidly (motion rule
    /// with a window; None otherwise) [-].
    pub flowing_fraction: Option<f64>,
    /// Rigid clusters found, bodies' included (motion rule with a window) [-].
    pub rigid_clusters: usize,
}

/// The motion rule's thresholds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionRule {
    /// Rigid-cluster thresholds.
    pub rigid: RigidThresholds,
    /// A cluster moving with a body within this fraction of s belongs to it [-].
    pub body_tolerance: f64,
}

/// What both rules read.
#[derive(Clone, Copy, Debug)]
pub struct WearInput<'a> {
    /// Interacting pairs by id.
    pub pairs: &'a [(u32, u32)],
    /// Rigid body of each particle.
    pub body: &'a [BodyTag],
    /// Radii [L], one per particle (their count is the particle count).
    pub radius: &'a [f64],
    /// The window displacements, when the frame has them.
    pub window: Option<WindowMotion<'a>>,
}

impl WearInput<'_> {
    /// The window, if its scale is usable (a positive sliding displacement).
    fn usable_window(&self) -> Option<&WindowMotion<'_>> {
        self.window.as_ref().filter(|w| {
            let n = self.radius.len();
            w.scale > 0.0
                && w.scale.is_finite()
                && w.position.len() == n
                && w.displacement.len() == n
        })
    }
}

/// Wear particles by the connectivity rule: detached components of at least
/// `min_particles` particles.
pub fn connectivity_wear(input: &WearInput, min_particles: u32) -> WearReport {
    let n = input.radius.len();
    let adj = Adjacency::new(n, input.pairs);
    let report = find_clusters(n, input.pairs, input.body, input.radius);
    let mut groups = Groups::new(n);
    let mut buckets = components(&report.cluster_of, report.clusters.len());
    for c in report.wear_particles_min(min_particles) {
        groups.push(std::mem::take(&mut buckets[c]), true);
    }
    groups.finish(input, &adj, report.bodies_connected, None, 0)
}

/// Wear particles by the motion rule (see the module documentation); detached
/// components need `min_detached` particles.
pub fn motion_wear(input: &WearInput, min_detached: u32, rule: &MotionRule) -> WearReport {
    let n = input.radius.len();
    let adj = Adjacency::new(n, input.pairs);
    let report = find_clusters(n, input.pairs, input.body, input.radius);
    let mut groups = Groups::new(n);
    let mut detached = vec![false; report.clusters.len()];
    let mut buckets = components(&report.cluster_of, report.clusters.len());
    for c in report.wear_particles_min(min_detached) {
        detached[c] = true;
        groups.push(std::mem::take(&mut buckets[c]), true);
    }
    let Some(w) = input.usable_window() else {
        return groups.finish(input, &adj, report.bodies_connected, None, 0);
    };
    let rigid = rigid_clusters(w, &adj, &rule.rigid);
    let free: Vec<usize> = (0..n)
        .filter(|&i| input.body.get(i).copied().unwrap_or_default() == BodyTag::Free)
        .collect();
    let flowing = free
        .iter()
        .filter(|&&i| !rigid.is_rigid(i, &rule.rigid))
        .count();
    let flowing_fraction = (!free.is_empty()).then(|| flowing as f64 / free.len() as f64);
    let tol = rule.body_tolerance * w.scale;
    for (c, cluster) in rigid.clusters.iter().enumerate() {
        let first = cluster.members[0] as usize;
        if detached[report.cluster_of[first] as usize] {
            continue;
        }
        let tag = |i: &u32| input.body.get(*i as usize).copied().unwrap_or_default();
        if cluster.members.iter().any(|i| tag(i) != BodyTag::Free) {
            continue;
        }
        let in_cluster = |i: usize| rigid.cluster_of[i] == c as u32;
        let Some(motion) = group_motion(&cluster.members, &in_cluster, &adj, w) else {
            continue;
        };
        if motion.wraps_x {
            // A layer around the periodic box, sliding between two bands: no particle.
            continue;
        }
        let fit = motion.fit;
        let mean: DVec3 = cluster
            .members
            .iter()
            .map(|&i| w.displacement[i as usize])
            .sum::<DVec3>()
            / cluster.members.len() as f64;
        let turn = fit.motion.angle() * fit.gyration_radius;
        let with = |body: DVec3| (mean - body).length() <= tol && turn <= tol;
        if with(w.bottom) || with(w.top) {
            continue;
        }
        groups.push(cluster.members.clone(), false);
    }
    let count = rigid.clusters.len();
    groups.finish(
        input,
        &adj,
        report.bodies_connected,
        flowing_fraction,
        count,
    )
}

/// The members of each of `count` components, ascending ids.
fn components(cluster_of: &[u32], count: usize) -> Vec<Vec<u32>> {
    let mut out = vec![Vec::new(); count];
    for (i, &c) in cluster_of.iter().enumerate() {
        out[c as usize].push(i as u32);
    }
    out
}

/// The wear particles of a report, gathered before they are measured.
struct Groups {
    list: Vec<(Vec<u32>, bool)>,
    group_of: Vec<u32>,
}

impl Groups {
    fn new(n: usize) -> Self {
        Groups {
            list: Vec::new(),
            group_of: vec![NO_CLUSTER; n],
        }
    }

    fn push(&mut self, members: Vec<u32>, detached: bool) {
        for &i in &members {
            self.group_of[i as usize] = self.list.len() as u32;
        }
        self.list.push((members, detached));
    }

    fn finish(
        self,
        input: &WearInput,
        adj: &Adjacency,
        bodies_connected: bool,
        flowing_fraction: Option<f64>,
        rigid_clusters: usize,
    ) -> WearReport {
        let window = input.usable_window();
        let mut particles: Vec<WearParticle> = self
            .list
            .iter()
            .enumerate()
            .map(|(g, (members, detached))| {
                let volume: f64 = members
                    .iter()
                    .map(|&i| input.radius[i as usize])
                    .filter(|r| *r > 0.0 && r.is_finite())
                    .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r * r * r)
                    .sum();
                let in_group = |i: usize| self.group_of[i] == g as u32;
                let angular_velocity = window.filter(|w| w.duration > 0.0).and_then(|w| {
                    group_motion(members, &in_group, adj, w)
                        .map(|g| g.fit.motion.rotation_vector() / w.duration)
                });
                WearParticle {
                    particles: members.len() as u32,
                    volume,
                    equivalent_diameter: (6.0 * volume / std::f64::consts::PI).cbrt(),
                    angular_velocity,
                    detached: *detached,
                    first_member: members[0],
                }
            })
            .collect();
        particles.sort_by(|a, b| {
            b.volume
                .total_cmp(&a.volume)
                .then(a.first_member.cmp(&b.first_member))
        });
        let mut members: Vec<u32> = self.list.into_iter().flat_map(|(m, _)| m).collect();
        members.sort_unstable();
        WearReport {
            particles,
            members,
            bodies_connected,
            flowing_fraction,
            rigid_clusters,
        }
    }
}
