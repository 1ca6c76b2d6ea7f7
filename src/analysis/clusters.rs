//! Connected components of the interaction graph: wear particles and body
//! connectivity (SPEC §6, "wear particles").
//!
//! Particles are nodes; each interacting pair is an edge (listing a pair
//! once or twice, in either order, gives the same result; self-pairs and
//! pairs with an index ≥ n are ignored). Components are found with a
//! union–find (path compression + union by size), and numbered `0..` in
//! the order of each component's smallest particle index, so the output
//! depends only on the graph, never on pair order.
//!
//! Rigid-body particles are ordinary nodes: body particles are *not*
//! implicitly merged into one node, so if the pair list omits body–body
//! pairs a body shows up as several clusters. This changes nothing for
//! wear particles (clusters touching neither body) nor for
//! `bodies_connected` (a path exists from some Bottom to some Top particle
//! either way). A lone free particle is a wear particle of size 1; use
//! [`ClusterReport::wear_particles_min`] to require a minimum size.

use super::union_find::UnionFind;

/// Which rigid body a particle belongs to, if any.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum BodyTag {
    /// A deformable particle of the sample (or of the third body).
    #[default]
    Free = 0,
    /// Part of the fixed bottom rigid layer.
    Bottom = 1,
    /// Part of the moving top rigid layer.
    Top = 2,
}

/// One connected component.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cluster {
    /// Number of particles in the component.
    pub particles: u32,
    /// Summed sphere volume Σ 4/3·π·r³ (L³); overlaps are not subtracted.
    pub volume: f64,
    /// Equivalent diameter (6V/π)^(1/3) (L), the "size" of the cluster.
    pub equivalent_diameter: f64,
    /// Contains at least one [`BodyTag::Bottom`] particle.
    pub touches_bottom: bool,
    /// Contains at least one [`BodyTag::Top`] particle.
    pub touches_top: bool,
}

impl Cluster {
    /// A free wear particle: touches neither rigid body.
    pub fn is_wear_particle(&self) -> bool {
        !self.touches_bottom && !self.touches_top
    }
}

/// Result of [`find_clusters`].
#[derive(Clone, Debug, PartialEq)]
pub struct ClusterReport {
    /// Cluster id of each particle (index into `clusters`).
    pub cluster_of: Vec<u32>,
    /// Components, numbered in order of their smallest particle index.
    pub clusters: Vec<Cluster>,
    /// Some component contains both a Bottom and a Top particle.
    pub bodies_connected: bool,
    /// Indices into `clusters` of the wear particles, sorted by size
    /// (volume, i.e. equivalent diameter) descending, then by id ascending.
    pub wear_particles: Vec<usize>,
    /// The first entry of `wear_particles` (largest volume), if any.
    pub largest_wear_particle: Option<usize>,
}

impl ClusterReport {
    /// Wear particles with at least `min_particles` particles, in the order
    /// of `wear_particles` (largest first).
    pub fn wear_particles_min(&self, min_particles: u32) -> Vec<usize> {
        self.wear_particles
            .iter()
            .copied()
            .filter(|&c| self.clusters[c].particles >= min_particles)
            .collect()
    }

    /// Number of wear particles with at least `min_particles` particles.
    pub fn wear_particle_count(&self, min_particles: u32) -> usize {
        self.wear_particles
            .iter()
            .filter(|&&c| self.clusters[c].particles >= min_particles)
            .count()
    }

    /// Equivalent diameter (L) of the largest wear particle having at least
    /// `min_particles` particles, or `None` if there is none.
    pub fn largest_wear_diameter(&self, min_particles: u32) -> Option<f64> {
        self.wear_particles
            .iter()
            .map(|&c| &self.clusters[c])
            .find(|c| c.particles >= min_particles)
            .map(|c| c.equivalent_diameter)
    }
}

/// Connected components of `n` particles linked by `pairs`.
///
/// * `body[i]`: rigid-body tag of particle `i` (missing entries = Free).
/// * `radii[i]`: radius (L) for the volume (missing, negative or non-finite
///   entries contribute 0).
///
/// `n` is capped at `u32::MAX` particles (ids are `u32`).
pub fn find_clusters(
    n: usize,
    pairs: &[(u32, u32)],
    body: &[BodyTag],
    radii: &[f64],
) -> ClusterReport {
    let n = n.min(u32::MAX as usize);
    let mut uf = UnionFind::new(n);
    for &(a, b) in pairs {
        if (a as usize) < n && (b as usize) < n {
            uf.union(a, b);
        }
    }
    const UNSET: u32 = u32::MAX;
    let mut id_of_root = vec![UNSET; n];
    let mut cluster_of = Vec::with_capacity(n);
    let mut clusters: Vec<Cluster> = Vec::new();
    for i in 0..n {
        let root = uf.find(i as u32) as usize;
        if id_of_root[root] == UNSET {
            id_of_root[root] = clusters.len() as u32;
            clusters.push(Cluster {
                particles: 0,
                volume: 0.0,
                equivalent_diameter: 0.0,
                touches_bottom: false,
                touches_top: false,
            });
        }
        let id = id_of_root[root];
        cluster_of.push(id);
        let c = &mut clusters[id as usize];
        c.particles += 1;
        let r = radii.get(i).copied().unwrap_or(0.0);
        if r > 0.0 && r.is_finite() {
            c.volume += 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
        }
        match body.get(i).copied().unwrap_or_default() {
            BodyTag::Bottom => c.touches_bottom = true,
            BodyTag::Top => c.touches_top = true,
            BodyTag::Free => {}
        }
    }
    for c in &mut clusters {
        c.equivalent_diameter = (6.0 * c.volume / std::f64::consts::PI).cbrt();
    }
    let bodies_connected = clusters.iter().any(|c| c.touches_bottom && c.touches_top);
    let mut wear_particles: Vec<usize> = (0..clusters.len())
        .filter(|&c| clusters[c].is_wear_particle())
        .collect();
    wear_particles.sort_by(|&a, &b| {
        clusters[b]
            .volume
            .total_cmp(&clusters[a].volume)
            .then(a.cmp(&b))
    });
    ClusterReport {
        cluster_of,
        clusters,
        bodies_connected,
        largest_wear_particle: wear_particles.first().copied(),
        wear_particles,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use BodyTag::{Bottom as B, Free as F, Top as T};

    // Volumes are a few flops of O(r³) and the cube root adds 1 ulp:
    // 1e-14 relative is safe.
    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-14 * b.abs()
    }

    #[test]
    fn bodies_joined_by_chain() {
        // 0,1 bottom; 2,3,4 free chain; 5,6 top. Pairs listed twice and
        // reversed must not matter.
        let body = [B, B, F, F, F, T, T];
        let pairs = [
            (0, 1),
            (1, 2),
            (2, 3),
            (3, 4),
            (4, 5),
            (5, 6),
            (3, 2),
            (6, 5),
        ];
        let rep = find_clusters(7, &pairs, &body, &[0.01; 7]);
        assert!(rep.bodies_connected);
        assert_eq!(rep.clusters.len(), 1);
        assert!(rep.wear_particles.is_empty());
        assert_eq!(rep.largest_wear_particle, None);
        assert_eq!(rep.cluster_of, vec![0; 7]);
    }

    #[test]
    fn detached_cluster_of_three() {
        // Bodies (0–1 bottom, 5–6 top) not connected; 2,3,4 form a wear
        // particle of volume 3·(4/3)π r³ → diameter (3·8 r³)^(1/3) = 2·3^(1/3)·r.
        let body = [B, B, F, F, F, T, T];
        let pairs = [(0, 1), (2, 3), (4, 3), (5, 6)];
        let r = 0.005;
        let rep = find_clusters(7, &pairs, &body, &[r; 7]);
        assert!(!rep.bodies_connected);
        assert_eq!(rep.clusters.len(), 3);
        assert_eq!(rep.wear_particles, vec![1]);
        let w = rep.clusters[1];
        assert_eq!(w.particles, 3);
        assert!(close(w.equivalent_diameter, 2.0 * 3f64.cbrt() * r));
        assert!(close(w.volume, 4.0 * std::f64::consts::PI * r * r * r));
        assert_eq!(rep.largest_wear_particle, Some(1));
        assert_eq!(rep.largest_wear_diameter(2), Some(w.equivalent_diameter));
        assert_eq!(rep.largest_wear_diameter(4), None);
    }

    #[test]
    fn cluster_ids_and_wear_ordering() {
        // Free particles only: {0, 4}, {1, 2, 3}, {5}, {6, 7}.
        // Ids by smallest member: {0,4}=0, {1,2,3}=1, {5}=2, {6,7}=3.
        // Wear order by size desc then id: 1 (3), 0 (2), 3 (2), 2 (1).
        let pairs = [(7, 6), (3, 2), (4, 0), (1, 2)];
        let rep = find_clusters(8, &pairs, &[], &[0.01; 8]);
        assert_eq!(rep.cluster_of, vec![0, 1, 1, 1, 0, 2, 3, 3]);
        let sizes: Vec<u32> = rep.clusters.iter().map(|c| c.particles).collect();
        assert_eq!(sizes, vec![2, 3, 1, 2]);
        assert_eq!(rep.wear_particles, vec![1, 0, 3, 2]);
        assert_eq!(rep.largest_wear_particle, Some(1));
        // A lone free particle counts as a wear particle of size 1.
        assert_eq!(rep.wear_particle_count(1), 4);
        assert_eq!(rep.wear_particle_count(2), 3);
        assert_eq!(rep.wear_particles_min(3), vec![1]);
    }

    #[test]
    fn size_is_volume_not_count() {
        // Two big particles outweigh three small ones.
        let pairs = [(0, 1), (1, 2), (3, 4)];
        let radii = [0.01, 0.01, 0.01, 0.02, 0.02];
        let rep = find_clusters(5, &pairs, &[F; 5], &radii);
        assert_eq!(rep.wear_particles, vec![1, 0]);
    }

    #[test]
    fn robust_to_bad_input() {
        // Out-of-range and self pairs are ignored; missing radii/tags default.
        let rep = find_clusters(3, &[(0, 9), (1, 1), (2, 1)], &[B], &[0.01, f64::NAN]);
        assert_eq!(rep.cluster_of, vec![0, 1, 1]);
        assert!(rep.clusters[0].touches_bottom);
        assert_eq!(rep.clusters[1].volume, 0.0);
        assert_eq!(rep.wear_particles, vec![1]);
        let empty = find_clusters(0, &[], &[], &[]);
        assert!(empty.clusters.is_empty() && !empty.bodies_connected);
    }
}
