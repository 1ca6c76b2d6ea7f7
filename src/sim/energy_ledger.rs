//! The energy ledger a simulation keeps while it is open: the drives' work and the
//! dissipated energy, step by step (the balance is in `energy.rs`).

/// Energy flows accumulated since the ledger was opened ([`super::Simulation::open_energy_ledger`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyLedger {
    /// Work of the drives ∫ −F_x v_x dt, trapezoid rule [E·L³].
    pub drive_work: f64,
    /// Energy dissipated by the pair dashpots (and global damping), midpoint rule [E·L³].
    pub dissipated: f64,
    /// Energy E when the ledger was opened [E·L³].
    pub initial_energy: f64,
    /// −Σ p A y of the driven bodies at opening (y: body displacement) [E·L³].
    pub(super) initial_load_potential: f64,
    /// Drive power −Σ F_x v_x at the start of the current step [E·L²·√(E/ρ)].
    pub(super) step_start_drive_power: f64,
    /// Drive power and dissipated power of the latest force evaluation [E·L²·√(E/ρ)].
    pub(super) latest: (f64, f64),
}

impl EnergyLedger {
    /// Records what the latest force evaluation gave: drive power −Σ F_x v_x and the
    /// power dissipated by damping [E·L²·√(E/ρ)].
    pub(super) fn record_evaluation(&mut self, drive_power: f64, dissipation_power: f64) {
        self.latest = (drive_power, dissipation_power);
    }

    /// Closes a step of length `dt` [L/√(E/ρ)] whose force evaluation was the latest
    /// recorded one.
    pub(super) fn close_step(&mut self, dt: f64) {
        let (drive, dissipation) = self.latest;
        self.drive_work += 0.5 * dt * (self.step_start_drive_power + drive);
        self.dissipated += dt * dissipation;
        self.step_start_drive_power = drive;
    }
}
