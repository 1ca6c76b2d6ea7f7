//! Wear particles of a frame by either rule (SPEC §6).
//!
//! * **Connectivity** (the earlier rule): a connected component of the interaction
//!   graph that touches neither rigid body. Under a normal load debris is pressed
//!   between the bodies and touches both, so this rule misses it.
//! * **Motion**: every aggregate of rigid clusters ([`rigid_clusters`], grouped by
//!   [`super::aggregates::rigid_aggregates`]: the pieces of one large particle) that
//!   does not belong to a body, is separated from the material around it and sits in a
//!   loose layer is a wear particle. A cluster belongs to a body when it contains that body's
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
use super::aggregates::{rigid_aggregates, AggregateTolerance};
use super::clusters::{find_clusters, BodyTag};
use super::group_motion::{group_motion, placed_group_motion, PlacedGroupMotion};
use super::rigid_clusters::{
    relative_angle, rigid_clusters, RigidThresholds, WindowMotion, NO_CLUSTER,
};
use super::rigid_motion::{RigidFit, RigidMotion};
use glam::DVec3;

/// One wear particle.
#[derive(Clone, Debug, PartialEq)]
pub struct WearParticle {
    /// Particles in it [-].
    pub particles: u32,
    /// Summed sphere volume Σ 4/3·π·r³ \[L³\].
    pub volume: f64,
    /// Equivalent diameter (6V/π)^(1/3) \[L\].
    pub equivalent_diameter: f64,
    /// Its size in the plane: 2√2 R_g, the diameter of the uniform disc with its
    /// particle centres' radius of gyration R_g (unwrapped along its pairs) \[L\]. In the
    /// quasi-2D system a particle is a flat disc, whose equivalent (sphere) diameter
    /// understates its size; the regime's large-particle test compares this with H.
    /// The equivalent diameter when the frame has no window.
    pub span: f64,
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
    /// Radii \[L\], one per particle (their count is the particle count).
    pub radius: &'a [f64],
    /// The window displacements, when the frame has them.
    pub window: Option<WindowMotion<'a>>,
    /// The layer the particles fill, to judge whether a rigid cluster sits in a loose
    /// third body (None: not judged).
    pub layer: Option<LayerDensity>,
}

/// What judging the layer around a rigid cluster needs (see [`in_loose_layer`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerDensity {
    /// Cross-section L_x L_z of the box \[L²\].
    pub area: f64,
    /// The bulk solid fraction ρ0 the density is compared with [-].
    pub initial_density: f64,
    /// A cluster is debris only where the layer's solid fraction is below this fraction
    /// of ρ0 (`measurements.gap_density`) [-].
    pub loose_below: f64,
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
    let tag = |i: &u32| input.body.get(*i as usize).copied().unwrap_or_default();
    let is_body: Vec<bool> = rigid
        .clusters
        .iter()
        .map(|c| c.members.iter().any(|i| tag(i) != BodyTag::Free))
        .collect();
    // Each free region's exact rigid fit over the window (none for a body's), with the
    // offsets it was made from: an aggregate of one region reuses it.
    let mut region_placed: Vec<Option<PlacedGroupMotion>> = rigid
        .clusters
        .iter()
        .enumerate()
        .map(|(c, cluster)| {
            if is_body[c] {
                return None;
            }
            let in_cluster = |i: usize| rigid.cluster_of[i] == c as u32;
            placed_group_motion(&cluster.members, &in_cluster, &adj, w)
        })
        .collect();
    let region_fit: Vec<Option<RigidFit>> = region_placed
        .iter()
        .map(|p| p.as_ref().map(|p| p.motion.fit))
        .collect();
    // Their rotations, a body's none (a rigid layer moves by translation).
    let region_motion: Vec<Option<RigidMotion>> = region_fit
        .iter()
        .zip(&is_body)
        .map(|(f, &body)| {
            if body {
                Some(RigidMotion::translation(DVec3::ZERO))
            } else {
                f.map(|f| f.motion)
            }
        })
        .collect();
    let around = Around {
        rigid: &rigid,
        region_motion: &region_motion,
        adj: &adj,
        w,
        th: &rule.rigid,
        turn: tol,
    };
    let tolerance = AggregateTolerance {
        rotation: rule.rigid.rotation,
        turn: tol,
        slip: SLIP_FACTOR * rule.rigid.agreement * w.scale,
    };
    let mut aggregate_of = vec![NO_CLUSTER; n];
    for (a, regions) in rigid_aggregates(&rigid, &region_fit, &adj, w, &tolerance)
        .iter()
        .enumerate()
    {
        let mut members: Vec<u32> = regions
            .iter()
            .flat_map(|&c| rigid.clusters[c].members.iter().copied())
            .collect();
        members.sort_unstable();
        for &i in &members {
            aggregate_of[i as usize] = a as u32;
        }
        let first = members[0] as usize;
        if detached[report.cluster_of[first] as usize] {
            continue;
        }
        let in_aggregate = |i: usize| aggregate_of[i] == a as u32;
        let placed = match regions[..] {
            // Each region is in one aggregate: its fit is taken once.
            [c] => region_placed[c].take(),
            _ => placed_group_motion(&members, &in_aggregate, &adj, w),
        };
        let Some(placed) = placed else {
            continue;
        };
        let motion = placed.motion;
        if motion.wraps_x {
            // A layer around the periodic box, sliding between two bands: no particle.
            continue;
        }
        let fit = motion.fit;
        let mean: DVec3 = members
            .iter()
            .map(|&i| w.displacement[i as usize])
            .sum::<DVec3>()
            / members.len() as f64;
        let turn = fit.motion.angle() * fit.gyration_radius;
        let with = |body: DVec3| (mean - body).length() <= tol && turn <= tol;
        if with(w.bottom) || with(w.top) {
            continue;
        }
        if !around.separated(&members, &placed, &in_aggregate) {
            // Part of a smooth flow (a gently sheared layer): the material around it
            // moves on with it.
            continue;
        }
        if let Some(layer) = &input.layer {
            if !in_loose_layer(&members, w, input.radius, layer) {
                // A jammed clump of a band as dense as the bulk.
                continue;
            }
        }
        groups.push(members, false);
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

/// What judging the material around a rigid cluster reads (see [`Around::separated`]).
struct Around<'a> {
    rigid: &'a super::rigid_clusters::RigidClusters,
    /// Each region's rotation over the window (a body's: none).
    region_motion: &'a [Option<RigidMotion>],
    adj: &'a Adjacency,
    w: &'a WindowMotion<'a>,
    th: &'a RigidThresholds,
    /// The body tolerance [L]: a relative rotation that moves the cluster's particles by
    /// more than this (about its centroid, at its radius of gyration) is a turn.
    turn: f64,
}

impl Around<'_> {
    /// Whether the material around a rigid cluster moves otherwise: most of its
    /// neighbours (the particles outside it that interact with a member, each once) flow
    /// (no rigid patch), turn otherwise than the cluster (by more than the rotation
    /// tolerance, or, for a neighbour in another region, by enough to move the
    /// cluster's particles by more than the body tolerance) or are missed by its rigid motion by more than [`SLIP_FACTOR`] × the
    /// agreement tolerance. A debris particle is bounded by such a discontinuity (it rolls
    /// or slides on the bodies, or sits in a flowing band); a region of a smooth flow whose
    /// growth stopped where its gradient outgrew the tolerance is not: its neighbours turn
    /// as it does and are missed by about the tolerance only.
    fn separated(
        &self,
        members: &[u32],
        placed: &PlacedGroupMotion,
        in_cluster: &dyn Fn(usize) -> bool,
    ) -> bool {
        let (rigid, adj, w, th) = (self.rigid, self.adj, self.w, self.th);
        let tol = th.agreement * w.scale;
        let own = &placed.motion.fit;
        let mut seen = std::collections::BTreeSet::new();
        let (mut around, mut otherwise) = (0usize, 0usize);
        for &i in members {
            for &k in adj.of(i as usize) {
                let k = k as usize;
                if in_cluster(k) || !seen.insert(k) {
                    continue;
                }
                around += 1;
                let slips = || {
                    placed
                        .misfit(i as usize, k, w)
                        .is_none_or(|e| e > SLIP_FACTOR * tol)
                };
                let region = rigid.cluster_of[k];
                let region_motion = (region != NO_CLUSTER)
                    .then(|| self.region_motion[region as usize])
                    .flatten();
                let fit = rigid.fits[k].filter(|f| f.residual < th.residual);
                let differs = match (region_motion, fit) {
                    // A neighbour in another region turns as its region does: the
                    // region's whole fit, not the neighbour's patch (which straddles
                    // the contact and turns half-way), and a relative rotation that
                    // is small in angle but turns a large cluster by more than the
                    // body tolerance counts (a large particle rolling on a body
                    // turns by only s/D over the window).
                    (Some(m), _) => {
                        let angle = relative_angle(&own.motion, &m);
                        angle > th.rotation || angle * own.gyration_radius > self.turn || slips()
                    }
                    (None, None) => true,
                    (None, Some(f)) => {
                        relative_angle(&own.motion, &f.motion) > th.rotation || slips()
                    }
                };
                otherwise += differs as usize;
            }
        }
        2 * otherwise >= around && around > 0
    }
}

/// Whether the slab of the box that a cluster spans (the heights of its particles'
/// centres, at least one largest diameter thick) holds less solid than
/// `loose_below` × ρ0: debris in a loose third body (the paper's mixed and
/// large-particle regimes, where the layer's density drops to ρ_TBL ≈ 0.5 ρ0), not a
/// jammed clump of a band as dense as the bulk (a shear band's, at ρ ≥ ρ0), which the
/// motion alone cannot tell from a particle. The solid of every particle in the slab
/// counts, by its exact sphere–slab volume.
pub fn in_loose_layer(
    members: &[u32],
    w: &WindowMotion,
    radius: &[f64],
    layer: &LayerDensity,
) -> bool {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut r_max: f64 = 0.0;
    for &i in members {
        let y = w.position[i as usize].y;
        lo = lo.min(y);
        hi = hi.max(y);
        r_max = r_max.max(radius[i as usize]);
    }
    let middle = 0.5 * (lo + hi);
    let half = (0.5 * (hi - lo)).max(r_max);
    let (lo, hi) = (middle - half, middle + half);
    let solid: f64 = w
        .position
        .iter()
        .zip(radius)
        .map(|(x, &r)| super::sphere_slab_volume(r, x.y, lo, hi))
        .sum();
    let fraction = solid / (layer.area * (hi - lo));
    fraction < layer.loose_below * layer.initial_density
}

/// How many agreement tolerances a cluster's motion must miss a neighbour by for the
/// two to slip (see `separated`) [-].
pub const SLIP_FACTOR: f64 = 3.0;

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
                let fit = window.and_then(|w| group_motion(members, &in_group, adj, w));
                let angular_velocity = window
                    .filter(|w| w.duration > 0.0)
                    .and_then(|w| fit.map(|g| g.fit.motion.rotation_vector() / w.duration));
                let equivalent_diameter = (6.0 * volume / std::f64::consts::PI).cbrt();
                WearParticle {
                    particles: members.len() as u32,
                    volume,
                    equivalent_diameter,
                    span: fit.map_or(equivalent_diameter, |g| {
                        2.0 * std::f64::consts::SQRT_2 * g.fit.gyration_radius
                    }),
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
