//! The tangential part of the 2022 law (SPEC §2, "The full 2022 law"): a spring with
//! history in the tangent plane of each pair, a dashpot, and a cap that is a cohesive
//! shear strength, as in the authors' LAMMPS pair style (`gran/cohesive/history`).
//!
//! The rotation of each particle enters through its *spin* u = r ω [√(E/ρ)], the
//! velocity of its surface due to its rotation: the relative velocity at the contact of
//! particles i and j (unit normal n from i to j) is
//! v_rel = v_j − v_i − (u_i + u_j) × n, and a tangential force F_t on i (−F_t on j)
//! exerts the torques r_i n × F_t on i and r_j n × F_t on j. With the moment of inertia
//! I = (2/5) m r², both particles' spins change at the rate (n × F_t)/((2/5) m): the
//! kernel adds the same vector G = n × F_t to both ([`TangentialPair::spin_force`]).

use super::PairLaw;
use glam::DVec3;

/// The tangential constants of one pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialConstants {
    /// Tangential stiffness k_t = A_t E/(r_i + r_j) [E·L].
    pub stiffness: f64,
    /// Tangential damping c_t = 2(1 − η)/π √(k_t m_eff) [√(Eρ)·L²].
    pub damping: f64,
    /// Largest tangential force in compression, A_t σ_t,max [E·L²].
    pub cap: f64,
}

/// What the tangential law gives for one pair at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TangentialPair {
    /// Tangential force on i (its opposite on j) [E·L²].
    pub force: DVec3,
    /// The pair's history after this evaluation ξ \[L\]: the elastic tangential
    /// displacement of j relative to i, in the tangent plane; zero beyond the
    /// interaction range (the history is dropped).
    pub history: DVec3,
    /// n × F_t [E·L²]: each particle's torque over its radius (the rate of change of
    /// both spins is G/((2/5) m)).
    pub spin_force: DVec3,
    /// The tangential relative velocity at the contact v_t (of j's surface relative to
    /// i's) [√(E/ρ)]; F_t·v_t is the power the pair takes from the particles' motion.
    pub slip: DVec3,
}

impl TangentialConstants {
    /// The pair's tangential force and its new history, from the unit normal `n` (from i
    /// to j), the gap δ \[L\] (negative = overlap), the end of the interaction δ_cut \[L\],
    /// the relative velocity `velocity` = v_j − v_i [√(E/ρ)], the spin sum
    /// `spin_sum` = u_i + u_j = r_i ω_i + r_j ω_j [√(E/ρ)], the history before the
    /// evaluation and the time step `dt` over which it advances [L/√(E/ρ)] (0: the
    /// history is only read, as at the first evaluation of a run).
    ///
    /// The authors' steps: ξ += v_t dt with v_t the tangential relative velocity at the
    /// contact; the normal part of ξ removed (it stays in the tangent plane as the pair
    /// turns); F_t = k_t ξ + c_t v_t; when |F_t| exceeds A_t σ_t,max ρ_s, with
    /// ρ_s = min(1, 1 − δ/δ_cut) (1 in compression, 0 at the end of the range; δ_cut > 0,
    /// a cohesive law), the force
    /// is scaled down to it and ξ reset to what the capped force implies,
    /// ξ = s (ξ + c_t v_t/k_t) − c_t v_t/k_t with s the scale. Beyond δ_cut: no force and
    /// the history is dropped. Every operation is an IEEE f64 operation in a fixed order
    /// (no fused multiply-add), so the reference and the kernel give the same bits.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        n: DVec3,
        gap: f64,
        cutoff: f64,
        velocity: DVec3,
        spin_sum: DVec3,
        history: DVec3,
        dt: f64,
    ) -> TangentialPair {
        // Branch-free (every quantity computed, then selected), so that the kernel's
        // loop over a block of pairs runs at full vector width.
        // v_rel − (v_rel·n) n: (u_i + u_j) × n is already in the tangent plane.
        let normal_speed = velocity.dot(n);
        let slip = velocity - normal_speed * n - spin_sum.cross(n);
        let advanced = history + slip * dt;
        let xi = advanced - advanced.dot(n) * n;
        let force = self.stiffness * xi + self.damping * slip;
        // The cap times δ_cut: A_t σ_t,max · min(δ_cut, δ_cut − δ), compared with
        // |F_t| δ_cut (one division, for the scale, instead of two).
        let limit = self.cap * (cutoff - gap).min(cutoff);
        let magnitude = force.length() * cutoff;
        let capped = magnitude > limit;
        let scale = limit / magnitude;
        let lag = slip * (self.damping / self.stiffness);
        let force = select(capped, force * scale, force);
        let xi = select(capped, (xi + lag) * scale - lag, xi);
        let inside = gap <= cutoff;
        let force = select(inside, force, DVec3::ZERO);
        TangentialPair {
            force,
            history: select(inside, xi, DVec3::ZERO),
            spin_force: n.cross(force),
            slip: select(inside, slip, DVec3::ZERO),
        }
    }

    /// Elastic energy stored in the tangential spring ½ k_t |ξ|² [E·L³].
    pub fn energy(&self, history: DVec3) -> f64 {
        0.5 * self.stiffness * history.length_squared()
    }
}

impl TangentialPair {
    /// The power the pair's tangential force takes from the particles' motion without
    /// storing it in the spring over a step of `dt` [L/√(E/ρ)] (0: an evaluation that
    /// does not advance the history) [E·L²·√(E/ρ)], from its stiffness k_t [E·L] and
    /// the history `old` before this evaluation \[L\]: the dashpot's (F_t − k_t ξ)·v_t,
    /// and the spring's work at its mean force ½ k_t (ξ_old + ξ)·v_t less the change of
    /// its energy ½ k_t (|ξ|² − |ξ_old|²)/dt = ½ k_t (ξ_old + ξ)·(ξ − ξ_old)/dt. The
    /// second term is zero while the history follows the slip, ξ = ξ_old + v_t dt; it is
    /// the slip's loss at the cap, the release of the spring of a pair that leaves its
    /// range, and what turning the history into the tangent plane removes.
    #[inline(always)]
    pub fn dissipated_power(&self, stiffness: f64, old: DVec3, dt: f64) -> f64 {
        let dashpot = (self.force - stiffness * self.history).dot(self.slip);
        if dt > 0.0 {
            let mean = 0.5 * stiffness * (old + self.history);
            dashpot + mean.dot(self.slip - (self.history - old) / dt)
        } else {
            dashpot
        }
    }
}

impl PairLaw {
    /// The tangential constants of a pair of radii whose sum is `sum`, whose smaller is
    /// `r_eff` \[L\] and whose inverse damping masses add up to `inv_mass_sum` \[1/(ρL³)\]:
    /// those of [`PairLaw::tangential_of`] with the pair's normal constants.
    #[inline(always)]
    pub fn tangential_constants(
        &self,
        sum: f64,
        r_eff: f64,
        inv_mass_sum: f64,
    ) -> TangentialConstants {
        let normal = self.constants_of(sum, r_eff).stiffness;
        let damping = self.damping_of_sum(normal, inv_mass_sum);
        self.tangential_of(normal, damping, sum)
    }

    /// The tangential constants of a pair of normal stiffness `normal_stiffness` k_n
    /// [E·L], normal damping `normal_damping` c_n [√(Eρ)·L²] and radii summing to `sum`
    /// \[L\]: k_t = (A_t/A_n) k_n = A_t E/(r_i + r_j), c_t = √(A_t/A_n) c_n =
    /// 2(1 − η)/π √(k_t m_eff), cap A_t σ_t,max = k_t (r_i + r_j) σ_t,max/E. (The
    /// kernel derives them from the normal constants it already has.)
    #[inline(always)]
    pub fn tangential_of(
        &self,
        normal_stiffness: f64,
        normal_damping: f64,
        sum: f64,
    ) -> TangentialConstants {
        let stiffness = normal_stiffness * self.tangential_ratio;
        TangentialConstants {
            stiffness,
            damping: normal_damping * self.tangential_damping_ratio,
            cap: stiffness * sum * (self.shear_strength / self.youngs_modulus),
        }
    }
}

/// `a` when `pick`, else `b`, component by component (a blend, not a jump).
#[inline(always)]
fn select(pick: bool, a: DVec3, b: DVec3) -> DVec3 {
    DVec3::new(
        if pick { a.x } else { b.x },
        if pick { a.y } else { b.y },
        if pick { a.z } else { b.z },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    const K: TangentialConstants = TangentialConstants {
        stiffness: 2.0e-3,
        damping: 0.0,
        cap: 1.0e-5,
    };

    /// A pair sheared along x with the normal along y: the spring force grows as k_t v t
    /// until the cap, then stays at the cap with the history at cap/k_t.
    #[test]
    fn a_sheared_pair_loads_elastically_then_slides_at_the_cap() {
        let n = DVec3::Y;
        let v = DVec3::new(1e-3, 0.0, 0.0);
        let dt = 1e-3;
        let mut xi = DVec3::ZERO;
        for step in 1..=10 {
            let t = K.evaluate(n, -1e-4, 1e-3, v, DVec3::ZERO, xi, dt);
            xi = t.history;
            let expected = K.stiffness * v.x * dt * step as f64;
            assert!(
                (t.force.x - expected).abs() < 1e-15,
                "{step}: {:?}",
                t.force
            );
        }
        // 1e-5 / (2e-3 · 1e-6) = 5000 steps to the cap.
        for _ in 0..6000 {
            xi = K.evaluate(n, -1e-4, 1e-3, v, DVec3::ZERO, xi, dt).history;
        }
        let t = K.evaluate(n, -1e-4, 1e-3, v, DVec3::ZERO, xi, dt);
        assert!((t.force.length() - K.cap).abs() < 1e-15 * K.cap.max(1.0));
        assert!((t.history.x - K.cap / K.stiffness).abs() < 1e-12);
        // The force on i points along the slip of j relative to i.
        assert!(t.force.x > 0.0);
    }

    /// The cap falls linearly from A_t σ_t,max at contact to 0 at δ_cut.
    #[test]
    fn the_cap_falls_to_zero_at_the_end_of_the_range() {
        let n = DVec3::Y;
        let big = DVec3::new(1.0, 0.0, 0.0);
        let cutoff = 1e-3;
        for (gap, share) in [(-1e-4, 1.0), (0.0, 1.0), (2.5e-4, 0.75), (7.5e-4, 0.25)] {
            let t = K.evaluate(n, gap, cutoff, DVec3::ZERO, DVec3::ZERO, big, 0.0);
            assert!(
                (t.force.length() - K.cap * share).abs() < 1e-15,
                "gap {gap}: {}",
                t.force.length()
            );
            // ξ is what the capped force implies (no damping: F/k_t).
            assert!((t.history * K.stiffness - t.force).length() < 1e-18);
        }
        let end = K.evaluate(n, cutoff, cutoff, DVec3::ZERO, DVec3::ZERO, big, 0.0);
        assert_eq!(end.force, DVec3::ZERO);
        let beyond = K.evaluate(n, 1.01 * cutoff, cutoff, DVec3::ZERO, DVec3::ZERO, big, 1.0);
        assert_eq!((beyond.force, beyond.history), (DVec3::ZERO, DVec3::ZERO));
    }

    /// With damping, the capped history satisfies k_t ξ + c_t v_t = F_t exactly in
    /// direction and size: the force of the next evaluation without motion is
    /// continuous with the spring's.
    #[test]
    fn the_capped_history_implies_the_capped_force() {
        let k = TangentialConstants { damping: 0.3, ..K };
        let n = DVec3::new(0.0, 0.6, 0.8);
        let v = DVec3::new(2e-5, -3e-5, 0.0);
        let xi = DVec3::new(0.04, 0.0, 0.0);
        let t = k.evaluate(n, -1e-5, 1e-3, v, DVec3::ZERO, xi, 0.0);
        let slip = v - v.dot(n) * n;
        let implied = k.stiffness * t.history + k.damping * slip;
        assert!((implied - t.force).length() < 1e-12 * k.cap);
        assert!((t.force.length() - k.cap).abs() < 1e-12 * k.cap);
    }

    /// The history is turned into the tangent plane: rotating the pair's normal by 90°
    /// leaves none of the old history along it, and a history already in the plane is
    /// kept whole.
    #[test]
    fn the_history_stays_in_the_tangent_plane() {
        let xi = DVec3::new(1e-4, 0.0, 0.0);
        let turned = K.evaluate(DVec3::X, -1e-4, 1e-3, DVec3::ZERO, DVec3::ZERO, xi, 0.0);
        assert_eq!(turned.history, DVec3::ZERO);
        let tilted = DVec3::new(0.6, 0.8, 0.0);
        let t = K.evaluate(tilted, -1e-4, 1e-3, DVec3::ZERO, DVec3::ZERO, xi, 0.0);
        assert!(t.history.dot(tilted).abs() < 1e-20);
        assert!((t.history - DVec3::new(0.64e-4, -0.48e-4, 0.0)).length() < 1e-18);
        let kept = K.evaluate(DVec3::Y, -1e-4, 1e-3, DVec3::ZERO, DVec3::ZERO, xi, 0.0);
        assert_eq!(kept.history, xi);
    }

    /// Rolling without slipping loads nothing: j rolls on i when its centre velocity
    /// equals the surface speed its spin carries, v_j − v_i = (u_i + u_j) × n.
    #[test]
    fn rolling_without_slip_loads_no_spring_and_torques_follow_the_force() {
        let n = DVec3::Y;
        let spin_sum = DVec3::new(0.0, 0.0, -2e-3);
        let v = spin_sum.cross(n);
        let t = K.evaluate(n, -1e-4, 1e-3, v, spin_sum, DVec3::ZERO, 1e-2);
        assert_eq!(t.force, DVec3::ZERO);
        // A force along +x on i, normal +y: G = n × F = −F_x ẑ.
        let s = K.evaluate(
            n,
            -1e-4,
            1e-3,
            DVec3::ZERO,
            DVec3::ZERO,
            DVec3::X * 1e-3,
            0.0,
        );
        assert!(s.force.x > 0.0);
        assert_eq!(s.spin_force, n.cross(s.force));
        assert!(s.spin_force.z < 0.0);
    }
}
