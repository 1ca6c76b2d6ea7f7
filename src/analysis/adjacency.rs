//! The interaction graph as neighbour lists (compressed rows): each particle's
//! interacting partners in ascending order, so every walk over it is deterministic.

/// Neighbours of each of `n` particles.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Adjacency {
    start: Vec<usize>,
    list: Vec<u32>,
}

impl Adjacency {
    /// The graph of `n` particles linked by `pairs` (either order; duplicates, self
    /// pairs and ids ≥ n ignored).
    pub fn new(n: usize, pairs: &[(u32, u32)]) -> Self {
        let mut edges: Vec<(u32, u32)> = pairs
            .iter()
            .filter(|&&(a, b)| a != b && (a as usize) < n && (b as usize) < n)
            .flat_map(|&(a, b)| [(a, b), (b, a)])
            .collect();
        edges.sort_unstable();
        edges.dedup();
        let mut start = vec![0usize; n + 1];
        for &(a, _) in &edges {
            start[a as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        Adjacency {
            start,
            list: edges.into_iter().map(|(_, b)| b).collect(),
        }
    }

    /// Number of particles.
    pub fn len(&self) -> usize {
        self.start.len() - 1
    }

    /// No particle.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The partners of particle `i`, ascending.
    pub fn of(&self, i: usize) -> &[u32] {
        &self.list[self.start[i]..self.start[i + 1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_each_partner_once_in_order() {
        let a = Adjacency::new(4, &[(2, 0), (0, 2), (1, 0), (3, 3), (0, 9)]);
        assert_eq!(a.len(), 4);
        assert_eq!(a.of(0), &[1, 2]);
        assert_eq!(a.of(1), &[0]);
        assert_eq!(a.of(2), &[0]);
        assert!(a.of(3).is_empty());
        assert!(Adjacency::new(0, &[]).is_empty());
    }
}
