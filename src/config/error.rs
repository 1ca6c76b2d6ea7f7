//! Configuration errors: each names the file, the key, the value and what is accepted.

use thiserror::Error;

/// A scene file could not be used.
#[derive(Debug, Error)]
pub enum ConfigError {
    /// The text is not valid TOML or does not match the schema (unknown key, wrong type).
    #[error("{file}: {message}")]
    Parse {
        /// File name (or `"<embedded default>"`).
        file: String,
        /// What the parser said, with the key.
        message: String,
    },
    /// A value outside its accepted range.
    #[error("{file}: key `{key}` = {value} is out of range: accepted {accepted}")]
    Range {
        /// File name.
        file: String,
        /// Dotted key.
        key: String,
        /// The value given.
        value: String,
        /// The accepted range, with unit.
        accepted: String,
    },
    /// A `--set key=value` override that cannot be applied.
    #[error("{file}: override `{assignment}`: {message}")]
    Override {
        /// File name.
        file: String,
        /// The assignment as given.
        assignment: String,
        /// Why it failed.
        message: String,
    },
    /// Keys that exclude each other, or a missing part.
    #[error("{file}: {message}")]
    Conflict {
        /// File name.
        file: String,
        /// What is wrong.
        message: String,
    },
}

/// An interval of accepted values, each end open or closed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bounds {
    lo: f64,
    hi: f64,
    closed_lo: bool,
    closed_hi: bool,
}

impl Bounds {
    /// (0, ∞).
    pub(crate) const POSITIVE: Bounds = Bounds {
        lo: 0.0,
        hi: f64::INFINITY,
        closed_lo: false,
        closed_hi: false,
    };
    /// [0, ∞).
    pub(crate) const NON_NEGATIVE: Bounds = Bounds {
        lo: 0.0,
        hi: f64::INFINITY,
        closed_lo: true,
        closed_hi: false,
    };

    /// (lo, hi).
    pub(crate) fn open(lo: f64, hi: f64) -> Self {
        Bounds {
            lo,
            hi,
            closed_lo: false,
            closed_hi: false,
        }
    }
    /// [lo, hi].
    pub(crate) fn closed(lo: f64, hi: f64) -> Self {
        Bounds {
            lo,
            hi,
            closed_lo: true,
            closed_hi: true,
        }
    }
    /// [lo, hi).
    pub(crate) fn closed_open(lo: f64, hi: f64) -> Self {
        Bounds {
            lo,
            hi,
            closed_lo: true,
            closed_hi: false,
        }
    }
    /// (lo, hi].
    pub(crate) fn open_closed(lo: f64, hi: f64) -> Self {
        Bounds {
            lo,
            hi,
            closed_lo: false,
            closed_hi: true,
        }
    }

    /// Whether `value` is finite and inside.
    fn contains(&self, value: f64) -> bool {
        let ok_lo = if self.closed_lo {
            value >= self.lo
        } else {
            value > self.lo
        };
        let ok_hi = if self.closed_hi {
            value <= self.hi
        } else {
            value < self.hi
        };
        value.is_finite() && ok_lo && ok_hi
    }

    /// The interval as an error message shows it, e.g. `(0, 1] E`.
    fn describe(&self, unit: &str) -> String {
        let fmt = |v: f64| {
            if v.is_infinite() {
                "∞".to_string()
            } else {
                format!("{v}")
            }
        };
        format!(
            "{}{}, {}{}{}",
            if self.closed_lo { "[" } else { "(" },
            fmt(self.lo),
            fmt(self.hi),
            if self.closed_hi { "]" } else { ")" },
            if unit.is_empty() {
                String::new()
            } else {
                format!(" {unit}")
            }
        )
    }
}

/// A number as messages show it: plain for moderate magnitudes (`0.03`, `1.25`), in
/// exponent form beyond (`1e300`, `2.5e-7`), where plain digits would fill the screen.
pub fn number(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e6).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// One row of a table of range checks: the key, its value, the accepted interval and
/// the unit the message shows after it.
pub(crate) type Row<'a> = (&'a str, f64, Bounds, &'a str);

/// Collects range checks for one file.
pub(crate) struct Checker<'a> {
    pub(crate) file: &'a str,
}

impl Checker<'_> {
    /// Fails unless `value` lies within `bounds` (`unit` is shown in the message).
    pub(crate) fn range(
        &self,
        key: &str,
        value: f64,
        bounds: Bounds,
        unit: &str,
    ) -> Result<(), ConfigError> {
        if bounds.contains(value) {
            return Ok(());
        }
        Err(ConfigError::Range {
            file: self.file.to_string(),
            key: key.to_string(),
            value: number(value),
            accepted: bounds.describe(unit),
        })
    }

    /// `range` on each row of a table in order: the first value outside its interval
    /// fails.
    pub(crate) fn ranges(&self, rows: &[Row]) -> Result<(), ConfigError> {
        for &(key, value, bounds, unit) in rows {
            self.range(key, value, bounds, unit)?;
        }
        Ok(())
    }

    /// `range` on a value that may be left out (then nothing is checked).
    pub(crate) fn range_opt(
        &self,
        key: &str,
        value: Option<f64>,
        bounds: Bounds,
        unit: &str,
    ) -> Result<(), ConfigError> {
        value.map_or(Ok(()), |v| self.range(key, v, bounds, unit))
    }

    /// Fails unless `value ≥ lo`, for integers.
    pub(crate) fn at_least(&self, key: &str, value: u64, lo: u64) -> Result<(), ConfigError> {
        if value >= lo {
            Ok(())
        } else {
            Err(ConfigError::Range {
                file: self.file.to_string(),
                key: key.to_string(),
                value: value.to_string(),
                accepted: format!("integers ≥ {lo}"),
            })
        }
    }

    /// `at_least` on a count that may be left out (then nothing is checked).
    pub(crate) fn at_least_opt(
        &self,
        key: &str,
        value: Option<u64>,
        lo: u64,
    ) -> Result<(), ConfigError> {
        value.map_or(Ok(()), |v| self.at_least(key, v, lo))
    }

    /// A conflict error.
    pub(crate) fn conflict(&self, message: impl Into<String>) -> ConfigError {
        ConfigError::Conflict {
            file: self.file.to_string(),
            message: message.into(),
        }
    }
}
