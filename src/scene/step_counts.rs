//! Step counts of a run from its configuration: the run length, the frame and dump
//! intervals. Each is checked to be a finite count that fits (never a saturated cast),
//! and a refusal names the key that made it so large.

use super::size_error::{count, Cause, SizeError};
use super::StrainLoad;
use crate::config::{OutputConfig, ParticlesConfig, SceneConfig};
use glam::DVec3;

/// Steps of a run with no run length and no scene length to derive one from [-].
pub const DEFAULT_STEPS: u64 = 10_000;

/// The keys besides the run length that multiply a step count: a small C_dt or d0 makes
/// dt small.
fn dt_causes(config: &SceneConfig) -> [Cause; 2] {
    [
        Cause::shrinks(
            "integration.dt_factor",
            config.integration.dt_factor,
            0.1,
            1,
        ),
        Cause::shrinks(
            "particles.diameter",
            config.particles.diameter,
            ParticlesConfig::default().diameter,
            1,
        ),
    ]
}

/// The run length in steps before the check (`None`: given as `run.steps`, or the
/// default), and the keys that set it.
pub(crate) fn run_length(config: &SceneConfig, dt: f64) -> (Option<f64>, Vec<Cause>) {
    let [c_dt, c_d0] = dt_causes(config);
    if let Some(s) = config.run.steps {
        return (None, vec![Cause::grows("run.steps", s as f64, 1e4)]);
    }
    if let Some(t) = config.run.time {
        return (
            Some((t / dt).ceil()),
            vec![Cause::grows("run.time", t, 10.0), c_dt, c_d0],
        );
    }
    if let Some(s) = &config.sliding {
        let d = config.run.distance.unwrap_or(1.0);
        let causes = vec![
            Cause::grows("run.distance", d, 1.0),
            Cause::shrinks("sliding.velocity", s.velocity, 0.1, 1),
            c_dt,
            c_d0,
        ];
        let steps = (s.velocity > 0.0).then(|| (d / (s.velocity * dt)).ceil());
        return (steps, causes);
    }
    if let Some(j) = &config.junction {
        let causes = vec![
            Cause::grows("junction.travel", j.travel, 3.0),
            Cause::grows("junction.size", j.size, 0.1),
            Cause::shrinks("junction.velocity", j.velocity, 0.05, 1),
            c_dt,
            c_d0,
        ];
        return (Some((j.travel * j.size / (j.velocity * dt)).ceil()), causes);
    }
    if let (Some(b), Some(s)) = (&config.bulk, &config.strain) {
        let causes = vec![
            Cause::shrinks("strain.rate", s.rate, 0.01, 1),
            Cause::grows("strain.control_steps", s.control_steps as f64, 10.0),
            c_dt,
            c_d0,
        ];
        let load = StrainLoad::from_config(s, DVec3::from_array(b.size));
        return (
            Some(load.intervals(dt).ceil() * s.control_steps as f64),
            causes,
        );
    }
    (None, vec![c_dt])
}

/// Steps of the run and between frames, from the `[run]` and `[output]` sections.
/// Without a run length: 1 L of sliding, the junction's travel, the material test's
/// strain, or [`DEFAULT_STEPS`]. Refused, naming the key, when a count is not finite
/// or above 2^53.
pub fn run_and_frame_steps(config: &SceneConfig, dt: f64) -> Result<(u64, u64), SizeError> {
    let run = match (config.run.steps, run_length(config, dt)) {
        (Some(s), _) => s,
        (None, (Some(x), causes)) => count(x, "steps of the run", &causes)?,
        (None, (None, _)) => DEFAULT_STEPS,
    };
    let frame = match config.output.frame_steps {
        Some(f) => f,
        None => {
            let [c_dt, c_d0] = dt_causes(config);
            let t = config.output.frame_time;
            let default = OutputConfig::default().frame_time;
            let causes = [Cause::grows("output.frame_time", t, default), c_dt, c_d0];
            count((t / dt).round().max(1.0), "steps between frames", &causes)?
        }
    };
    Ok((run.max(1), frame.max(1)))
}

/// Steps between particle dumps, from `[output]` (`dump_steps`, else `dump_time`); None
/// without dumps. A `dump_time` of more than 2^53 steps counts as no dump (the run never
/// reaches one): use [`dump_steps_checked`] to refuse it instead.
pub fn dump_steps(config: &SceneConfig, dt: f64) -> Option<u64> {
    dump_steps_checked(config, dt).unwrap_or(None)
}

/// Steps between particle dumps, refused when `dump_time / dt` is not a count that fits.
pub fn dump_steps_checked(config: &SceneConfig, dt: f64) -> Result<Option<u64>, SizeError> {
    if let Some(s) = config.output.dump_steps {
        return Ok(Some(s));
    }
    let Some(t) = config.output.dump_time else {
        return Ok(None);
    };
    let [c_dt, c_d0] = dt_causes(config);
    let causes = [Cause::grows("output.dump_time", t, 1.0), c_dt, c_d0];
    count((t / dt).round().max(1.0), "steps between dumps", &causes).map(Some)
}
