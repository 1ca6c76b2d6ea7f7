//! The material tests' load (SPEC §7): a homogeneous deformation of the periodic box.
//!
//! Every `control_steps` steps the contact stress is sampled and the box is deformed
//! affinely ([`Simulation::scale_box`]): an axis under strain control at its imposed
//! logarithmic rate, a stress-free axis like a barostat, at the rate −σ_aa/(E τ) (clamped
//! to ±0.1 c/L_a), which holds σ_aa at zero to within E τ |ε̇_a| (the lag of a
//! first-order follower). Nothing else acts on the particles: no walls, no bodies.

use crate::config::{StrainConfig, StrainTest};
use crate::sim::{virial_stress, BlowUp, Simulation};
use glam::{DMat3, DVec3};

/// How one box axis is driven.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AxisControl {
    /// Imposed logarithmic strain rate d ln L/dt [√(E/ρ)/L].
    Rate(f64),
    /// The axis follows its normal stress to zero.
    StressFree,
}

/// The load of a material test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrainLoad {
    /// The test.
    pub test: StrainTest,
    /// Control of x, y, z.
    pub axes: [AxisControl; 3],
    /// Relaxation time τ of the stress-free axes [L/√(E/ρ)].
    pub relaxation_time: f64,
    /// Steps between box updates and samples.
    pub control_steps: u64,
    /// Engineering strain ε_xx at which the test ends [-].
    pub max_strain: f64,
}

/// One sample of a material test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrainSample {
    /// Step.
    pub step: u64,
    /// Simulated time [L/√(E/ρ)].
    pub time: f64,
    /// Box lengths \[L\].
    pub lengths: [f64; 3],
    /// Engineering strains L_a/L_a0 − 1 [-].
    pub strain: [f64; 3],
    /// Contact (virial) stress tensor, tension positive, rows \[E\].
    pub stress: [[f64; 3]; 3],
    /// Kinetic energy of the particles [E·L³].
    pub kinetic_energy: f64,
}

impl StrainLoad {
    /// The load a `[strain]` section declares, for a box of lengths `lengths`.
    pub fn from_config(config: &StrainConfig, lengths: DVec3) -> Self {
        let rate = config.rate;
        let axes = match config.test {
            StrainTest::Tension => [
                AxisControl::Rate(rate),
                AxisControl::StressFree,
                AxisControl::StressFree,
            ],
            StrainTest::Shear => [
                AxisControl::Rate(rate),
                AxisControl::Rate(-rate),
                AxisControl::StressFree,
            ],
        };
        StrainLoad {
            test: config.test,
            axes,
            relaxation_time: config
                .relaxation_time
                .unwrap_or(2.0 * lengths.max_element()),
            control_steps: config.control_steps,
            max_strain: config.max_strain,
        }
    }

    /// Runs the test on `sim` from its current state (taken as unstrained) until
    /// ε_xx reaches `max_strain`; `progress` sees every sample as it is taken. Returns
    /// the samples, the first one before any deformation.
    pub fn run(
        &self,
        sim: &mut Simulation,
        progress: &mut dyn FnMut(&StrainSample),
    ) -> Result<Vec<StrainSample>, BlowUp> {
        let initial = sim.domain.lengths;
        let mut samples = Vec::new();
        loop {
            let s = sample(sim, initial);
            progress(&s);
            samples.push(s);
            if s.strain[0] >= self.max_strain {
                return Ok(samples);
            }
            self.deform(sim, &s.stress);
            sim.run(self.control_steps)?;
        }
    }

    /// One box update over the coming `control_steps` steps, from the current stress.
    fn deform(&self, sim: &mut Simulation, stress: &[[f64; 3]; 3]) {
        let interval = sim.settings.dt * self.control_steps as f64;
        let modulus = sim.law.youngs_modulus;
        let mut factors = DVec3::ONE;
        for a in 0..3 {
            let rate = match self.axes[a] {
                AxisControl::Rate(r) => r,
                AxisControl::StressFree => {
                    let limit = 0.1 / sim.domain.lengths[a];
                    // Tension (σ_aa > 0) shortens the axis, compression lengthens it.
                    (-stress[a][a] / (modulus * self.relaxation_time)).clamp(-limit, limit)
                }
            };
            factors[a] = (rate * interval).exp();
        }
        sim.scale_box(factors);
    }

    /// Control intervals the whole test takes, before rounding up (the last one is
    /// completed) [-]; 0 without an imposed rate. The steps are this, rounded up, times
    /// `control_steps` (`crate::scene::run_and_frame_steps` checks that both fit).
    pub fn intervals(&self, dt: f64) -> f64 {
        let rate = match self.axes[0] {
            AxisControl::Rate(r) if r > 0.0 => r,
            _ => return 0.0,
        };
        (1.0 + self.max_strain).ln() / (rate * dt * self.control_steps as f64)
    }

    /// Steps the whole test takes (the last control interval completed); None when
    /// they are not a count of at most 2^53.
    pub fn steps(&self, dt: f64) -> Option<u64> {
        let n = self.intervals(dt).ceil() * self.control_steps as f64;
        (n.is_finite() && n <= super::MAX_COUNT).then_some(n as u64)
    }
}

/// The current state as a sample, strains relative to `initial` lengths.
fn sample(sim: &Simulation, initial: DVec3) -> StrainSample {
    let volume = sim.domain.volume();
    let sigma: DMat3 = virial_stress(
        &sim.particles,
        &sim.neighbours,
        &sim.law,
        &sim.domain,
        volume,
    );
    let l = sim.domain.lengths;
    StrainSample {
        step: sim.step,
        time: sim.time,
        lengths: l.to_array(),
        strain: (l / initial - DVec3::ONE).to_array(),
        // DMat3 is column-major: row r, column c is col(c)[r].
        stress: [0, 1, 2].map(|r| [0, 1, 2].map(|c| sigma.col(c)[r])),
        kinetic_energy: sim.kinetic_energy(),
    }
}
