//! Several realisations of the junction test per size (the junction cut at several x
//! positions of one packing), tallied: how often a junction of size d detaches a wear
//! particle, and the outcome a size counts as for the bracket on d*.

use super::JunctionOutcome;
use serde::Serialize;

/// The outcomes of every realisation of one junction size.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SizeTally {
    /// Junction side d \[L\].
    pub size: f64,
    /// Realisations run [-].
    pub runs: usize,
    /// Realisations that made a wear particle [-].
    pub wear_particle: usize,
    /// Realisations whose bodies parted without one [-].
    pub separated: usize,
    /// Realisations that flowed, the bodies joined at the end [-].
    pub plastic_flow: usize,
}

impl SizeTally {
    /// Fraction of the realisations that made a wear particle [-].
    pub fn wear_fraction(&self) -> f64 {
        self.wear_particle as f64 / self.runs.max(1) as f64
    }

    /// The outcome the size counts as: a wear particle when at least half of its
    /// realisations made one (the size at which detachment becomes the likelier outcome
    /// is the d* a sweep brackets); otherwise the commoner of separation and plastic
    /// flow (plastic flow on a tie). With one realisation, that realisation's outcome.
    pub fn outcome(&self) -> JunctionOutcome {
        if 2 * self.wear_particle >= self.runs && self.wear_particle > 0 {
            JunctionOutcome::WearParticle
        } else if self.separated > self.plastic_flow {
            JunctionOutcome::Separated
        } else {
            JunctionOutcome::PlasticFlow
        }
    }
}

/// Tallies (size, outcome) pairs in any order by size (sizes equal to the bit), in
/// increasing size.
pub fn tally(results: &[(f64, JunctionOutcome)]) -> Vec<SizeTally> {
    let mut sorted = results.to_vec();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<SizeTally> = Vec::new();
    for (size, outcome) in sorted {
        if out.last().is_none_or(|t| t.size != size) {
            out.push(SizeTally {
                size,
                runs: 0,
                wear_particle: 0,
                separated: 0,
                plastic_flow: 0,
            });
        }
        let t = out.last_mut().expect("just pushed");
        t.runs += 1;
        match outcome {
            JunctionOutcome::WearParticle => t.wear_particle += 1,
            JunctionOutcome::Separated => t.separated += 1,
            JunctionOutcome::PlasticFlow => t.plastic_flow += 1,
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::bracket;
    use JunctionOutcome::{PlasticFlow as P, Separated as S, WearParticle as W};

    #[test]
    fn tallies_realisations_by_size() {
        let t = tally(&[(0.6, W), (0.3, S), (0.6, S), (0.3, P), (0.6, W), (0.3, S)]);
        assert_eq!(t.len(), 2);
        assert_eq!(
            (t[0].size, t[0].runs, t[0].separated, t[0].plastic_flow),
            (0.3, 3, 2, 1)
        );
        assert_eq!(t[0].outcome(), S);
        assert_eq!((t[1].size, t[1].wear_particle, t[1].separated), (0.6, 2, 1));
        assert!((t[1].wear_fraction() - 2.0 / 3.0).abs() < 1e-15);
        assert_eq!(t[1].outcome(), W);
    }

    /// Half the realisations detaching counts as a wear-particle size; fewer do not.
    /// One realisation per size gives the single-run bracket.
    #[test]
    fn a_size_counts_as_wear_from_half_its_realisations() {
        let half = tally(&[(0.5, W), (0.5, P)]);
        assert_eq!(half[0].outcome(), W);
        let third = tally(&[(0.5, W), (0.5, P), (0.5, S)]);
        assert_eq!(third[0].outcome(), P, "tie of P and S goes to plastic flow");
        let single = [(0.05, P), (0.3, S), (0.42, W), (0.6, W)];
        let by_tally: Vec<(f64, JunctionOutcome)> = tally(&single)
            .iter()
            .map(|t| (t.size, t.outcome()))
            .collect();
        assert_eq!(bracket(&by_tally), bracket(&single));
        // A non-monotonic single sweep, made monotonic by its other realisations.
        let runs = [
            (0.6, W),
            (0.6, S),
            (0.6, W),
            (0.85, S),
            (0.85, W),
            (0.85, W),
            (0.42, S),
        ];
        let by_tally: Vec<(f64, JunctionOutcome)> =
            tally(&runs).iter().map(|t| (t.size, t.outcome())).collect();
        let b = bracket(&by_tally);
        assert_eq!(
            (b.lower, b.upper, b.monotonic),
            (Some(0.42), Some(0.6), true)
        );
    }
}
