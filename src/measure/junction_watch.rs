//! The junction test's stopping rule and verdict, fed one check at a time.
//!
//! The test ends at a confirmed wear particle (a detached cluster of side ≥
//! `wear_fraction`·d seen in [`CONFIRMING_CHECKS`] consecutive checks), or once the top
//! body has travelled `travel`·d. A junction that has parted from one body may tear
//! free of the other only later (at 6 d*, σ_m = 0.1 E, d* = 0.1 L, the bodies
//! disconnected at 1.3 d and the wear particle appeared at 1.6 d, docs/calibration.md),
//! so while the bodies are disconnected the end is pushed to at least
//! `after_separation`·d past the separation. What is left at the end is plastic flow
//! (the bodies still joined through the smeared junction) or a separation (the bodies
//! apart, the junction's material left on the surfaces, no wear particle).

use super::junction_outcome::{JunctionCheck, JunctionOutcome, JunctionResult, CONFIRMING_CHECKS};
use crate::config::JunctionConfig;

/// Follows a running junction test: when to stop and what it became.
#[derive(Debug, Clone)]
pub struct JunctionWatch {
    /// Top-body travel per step, velocity·dt [L].
    step_travel: f64,
    /// The planned travel, `travel`·d [L].
    planned: f64,
    /// The travel the test runs on for after a separation, `after_separation`·d [L].
    after_separation: f64,
    /// Side a detached cluster needs to be the wear particle [L].
    wear_side: f64,
    /// Consecutive checks with a wear-particle-sized detached cluster.
    seen: usize,
    /// Travel at the first of the confirming checks [L].
    detached_at: Option<f64>,
    /// Travel at the first check of the current run of disconnected checks [L].
    separated_at: Option<f64>,
    /// Every check so far.
    checks: Vec<JunctionCheck>,
}

impl JunctionWatch {
    /// A watch for a junction of side `size` \[L\], its top body moving `step_travel` \[L\]
    /// per step.
    pub fn new(config: &JunctionConfig, size: f64, step_travel: f64) -> Self {
        JunctionWatch {
            step_travel,
            planned: config.travel * size,
            after_separation: config.after_separation * size,
            wear_side: config.wear_fraction * size,
            seen: 0,
            detached_at: None,
            separated_at: None,
            checks: Vec::new(),
        }
    }

    /// Records one check.
    pub fn record(&mut self, check: JunctionCheck) {
        self.seen = if check.debris_side >= self.wear_side {
            self.seen + 1
        } else {
            0
        };
        if self.seen >= CONFIRMING_CHECKS && self.detached_at.is_none() {
            let first = self.checks.len() + 1 - CONFIRMING_CHECKS;
            self.detached_at = Some(self.checks.get(first).unwrap_or(&check).travel);
        }
        self.separated_at = match (check.bodies_connected, self.separated_at) {
            (true, _) => None,
            (false, None) => Some(check.travel),
            (false, kept) => kept,
        };
        self.checks.push(check);
    }

    /// The travel at which the test ends as things stand \[L\]: the planned travel, or
    /// `after_separation` past a lasting separation first seen within the planned
    /// travel (so the test runs at most `travel + after_separation` d).
    pub fn end_travel(&self) -> f64 {
        match self.separated_at {
            Some(s) if s <= self.planned => self.planned.max(s + self.after_separation),
            _ => self.planned,
        }
    }

    /// Steps from the start of the test to [`JunctionWatch::end_travel`].
    pub fn end_step(&self) -> u64 {
        (self.end_travel() / self.step_travel).ceil() as u64
    }

    /// True once the test is over after `steps` steps: a wear particle is confirmed or
    /// the end travel is reached.
    pub fn finished(&self, steps: u64) -> bool {
        self.detached_at.is_some() || steps >= self.end_step()
    }

    /// Travel at the confirmed wear particle's first sighting \[L\].
    pub fn detached_at(&self) -> Option<f64> {
        self.detached_at
    }

    /// Travel at which the bodies disconnected for good (disconnected from that check
    /// to the last) \[L\].
    pub fn separated_at(&self) -> Option<f64> {
        self.separated_at
    }

    /// The verdict so far: a wear particle once confirmed; else a separation when the
    /// last check found the bodies apart; else plastic flow.
    pub fn outcome(&self) -> JunctionOutcome {
        if self.detached_at.is_some() {
            JunctionOutcome::WearParticle
        } else if self.separated_at.is_some() {
            JunctionOutcome::Separated
        } else {
            JunctionOutcome::PlasticFlow
        }
    }

    /// The checks, giving the watch up.
    pub fn into_checks(self) -> Vec<JunctionCheck> {
        self.checks
    }
}

impl JunctionWatch {
    /// The result of the finished junction test of side `size` and thickness
    /// `thickness` this watch followed.
    pub fn into_result(self, size: f64, thickness: f64) -> JunctionResult {
        let outcome = self.outcome();
        let (detached_at, separated_at) = (self.detached_at(), self.separated_at());
        let checks = self.into_checks();
        let largest = checks
            .iter()
            .max_by(|a, b| a.debris_side.total_cmp(&b.debris_side))
            .copied();
        let peak = checks.iter().map(|c| c.shear_force).fold(0.0, f64::max);
        JunctionResult {
            size,
            thickness,
            outcome,
            largest_debris_side: largest.map(|c| c.debris_side).unwrap_or(0.0),
            largest_debris_particles: largest.map(|c| c.debris_particles).unwrap_or(0),
            detached_at,
            separated_at,
            peak_shear_force: peak,
            peak_junction_stress: peak / (size * thickness),
            bodies_connected_at_end: checks.last().map(|c| c.bodies_connected).unwrap_or(true),
            checks,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Sizes and steps exact in binary, so step counts are exact.
    const D: f64 = 0.125;
    /// One step moves the top body d/1024.
    const STEP: f64 = D / 1024.0;

    /// Steps to a travel of `t` d.
    fn steps(t: f64) -> u64 {
        (t * 1024.0).round() as u64
    }

    fn watch() -> JunctionWatch {
        let config = JunctionConfig {
            size: D,
            travel: 1.5,
            after_separation: 1.0,
            wear_fraction: 0.5,
            ..JunctionConfig::default()
        };
        JunctionWatch::new(&config, D, STEP)
    }

    fn check(travel_over_d: f64, connected: bool, debris_over_d: f64) -> JunctionCheck {
        JunctionCheck {
            step: steps(travel_over_d),
            travel: travel_over_d * D,
            shear_force: 0.0,
            bodies_connected: connected,
            debris_particles: if debris_over_d > 0.0 { 100 } else { 0 },
            debris_side: debris_over_d * D,
        }
    }

    #[test]
    fn a_connected_junction_ends_at_the_planned_travel_as_plastic_flow() {
        let mut w = watch();
        for k in 1..=30 {
            w.record(check(0.05 * k as f64, true, 0.1));
        }
        assert!((w.end_travel() - 1.5 * D).abs() < 1e-15);
        assert_eq!(w.end_step(), steps(1.5));
        assert!(!w.finished(steps(1.5) - 1) && w.finished(steps(1.5)));
        assert_eq!(w.outcome(), JunctionOutcome::PlasticFlow);
        assert_eq!(w.detached_at(), None);
    }

    /// The 6 d* junction of docs/calibration.md: apart at 1.3 d, torn free at 1.6 d,
    /// after the planned 1.5 d.
    #[test]
    fn a_separation_before_the_end_extends_the_test_and_a_late_wear_particle_counts() {
        let mut w = watch();
        for k in 1..=25 {
            w.record(check(0.05 * k as f64, true, 0.0));
        }
        w.record(check(1.30, false, 0.0));
        assert_eq!(w.separated_at(), Some(1.30 * D));
        assert!((w.end_travel() - 2.3 * D).abs() < 1e-15);
        assert!(
            !w.finished(steps(1.5)),
            "the planned end no longer ends the test"
        );
        for t in [1.35, 1.40, 1.45, 1.50, 1.55] {
            w.record(check(t, false, 0.2));
        }
        assert_eq!(w.outcome(), JunctionOutcome::Separated);
        w.record(check(1.60, false, 1.1));
        w.record(check(1.65, false, 1.1));
        assert_eq!(w.detached_at(), Some(1.60 * D));
        assert!(w.finished(steps(1.65)));
        assert_eq!(w.outcome(), JunctionOutcome::WearParticle);
    }

    #[test]
    fn a_lasting_separation_without_debris_ends_as_separated() {
        let mut w = watch();
        w.record(check(0.5, true, 0.0));
        w.record(check(0.75, false, 0.0));
        // 1.0 d after the separation, past the planned 1.5 d.
        assert!((w.end_travel() - 1.75 * D).abs() < 1e-15);
        assert!(!w.finished(steps(1.75) - 1));
        w.record(check(1.75, false, 0.3));
        assert!(w.finished(steps(1.75)));
        assert_eq!(w.outcome(), JunctionOutcome::Separated);
    }

    #[test]
    fn a_reconnection_cancels_the_extension_and_a_late_separation_gets_none() {
        let mut w = watch();
        w.record(check(1.2, false, 0.0));
        assert!((w.end_travel() - 2.2 * D).abs() < 1e-15);
        w.record(check(1.25, true, 0.0));
        assert_eq!(w.separated_at(), None);
        assert!((w.end_travel() - 1.5 * D).abs() < 1e-15);
        // Apart at the planned end: extended by after_separation.
        w.record(check(1.5, false, 0.0));
        assert!((w.end_travel() - 2.5 * D).abs() < 1e-15);
        assert_eq!(w.outcome(), JunctionOutcome::Separated);
        // Joined again and apart once more past the planned travel: no new extension,
        // so reconnections cannot run the test on for ever.
        w.record(check(2.0, true, 0.0));
        w.record(check(2.1, false, 0.0));
        assert!((w.end_travel() - 1.5 * D).abs() < 1e-15);
        assert!(w.finished(steps(2.1)));
    }

    #[test]
    fn one_sighting_of_a_large_cluster_is_not_a_wear_particle() {
        let mut w = watch();
        w.record(check(0.5, true, 1.0));
        w.record(check(0.55, true, 0.1));
        w.record(check(0.6, true, 1.0));
        assert_eq!(w.detached_at(), None);
        assert_eq!(w.outcome(), JunctionOutcome::PlasticFlow);
    }
}
