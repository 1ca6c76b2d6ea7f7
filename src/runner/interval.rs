//! How often something happens during a run, as the command line says it:
//! `20000` (steps), `5t` (simulated time, L/√(E/ρ)), `2.5L` (sliding distance, L),
//! `10min` or `1h` (wall-clock time).

use std::str::FromStr;
use std::time::Duration;

/// An interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Every {
    /// Every so many steps.
    Steps(u64),
    /// Every so much simulated time [L/√(E/ρ)].
    Time(f64),
    /// Every so much sliding distance \[L\] (sliding scenes).
    Distance(f64),
    /// Every so much wall-clock time.
    Wall(Duration),
}

impl FromStr for Every {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let s = s.trim();
        let bad = || {
            format!(
                "`{s}` is not an interval: give steps (`20000`), simulated time (`5t`), sliding distance (`2.5L`) or wall time (`10min`, `1h`)"
            )
        };
        let positive = |v: &str| -> Result<f64, String> {
            match v.trim().parse::<f64>() {
                Ok(x) if x > 0.0 && x.is_finite() => Ok(x),
                _ => Err(bad()),
            }
        };
        if let Ok(n) = s.parse::<u64>() {
            return if n > 0 {
                Ok(Every::Steps(n))
            } else {
                Err(bad())
            };
        }
        if let Some(v) = s.strip_suffix("steps") {
            let n: u64 = v.trim().parse().map_err(|_| bad())?;
            return if n > 0 {
                Ok(Every::Steps(n))
            } else {
                Err(bad())
            };
        }
        if let Some(v) = s.strip_suffix("min") {
            return Ok(Every::Wall(Duration::from_secs_f64(60.0 * positive(v)?)));
        }
        if let Some(v) = s.strip_suffix('h') {
            return Ok(Every::Wall(Duration::from_secs_f64(3600.0 * positive(v)?)));
        }
        if let Some(v) = s.strip_suffix('s') {
            return Ok(Every::Wall(Duration::from_secs_f64(positive(v)?)));
        }
        if let Some(v) = s.strip_suffix('t') {
            return Ok(Every::Time(positive(v)?));
        }
        if let Some(v) = s.strip_suffix('L') {
            return Ok(Every::Distance(positive(v)?));
        }
        Err(bad())
    }
}

impl std::fmt::Display for Every {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Every::Steps(n) => write!(f, "{n}"),
            Every::Time(t) => write!(f, "{t}t"),
            Every::Distance(d) => write!(f, "{d}L"),
            Every::Wall(w) => write!(f, "{}s", w.as_secs_f64()),
        }
    }
}

impl Every {
    /// The interval in steps at time step `dt`, with the sliding velocity `velocity`
    /// [√(E/ρ)] when the scene slides; None for wall-clock intervals. Fails for a
    /// distance interval without sliding.
    pub fn steps(&self, dt: f64, velocity: Option<f64>) -> anyhow::Result<Option<u64>> {
        let steps = |x: f64| {
            let n = (x / dt).round().max(1.0);
            if n.is_finite() && n <= crate::scene::MAX_COUNT {
                Ok(n as u64)
            } else {
                Err(anyhow::anyhow!(
                    "--checkpoint-every {self}: {n:.3e} steps, not a count of at most 2^53"
                ))
            }
        };
        Ok(match *self {
            Every::Steps(n) => Some(n),
            Every::Time(t) => Some(steps(t)?),
            Every::Distance(d) => match velocity {
                Some(v) if v > 0.0 => Some(steps(d / v)?),
                _ => anyhow::bail!(
                    "an interval in sliding distance ({self}) needs a sliding scene with a velocity > 0"
                ),
            },
            Every::Wall(_) => None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_each_unit_and_refuses_the_rest() {
        assert_eq!("2000".parse::<Every>(), Ok(Every::Steps(2000)));
        assert_eq!("5t".parse::<Every>(), Ok(Every::Time(5.0)));
        assert_eq!("2.5L".parse::<Every>(), Ok(Every::Distance(2.5)));
        assert_eq!(
            "10min".parse::<Every>(),
            Ok(Every::Wall(Duration::from_secs(600)))
        );
        for bad in ["0", "-1t", "abc", "1x", ""] {
            assert!(bad.parse::<Every>().is_err(), "{bad}");
        }
        assert_eq!(
            Every::Distance(0.5).steps(0.01, Some(0.1)).unwrap(),
            Some(500)
        );
        assert!(Every::Distance(0.5).steps(0.01, None).is_err());
    }
}
