//! A scene too large to build, or a count that is not a number that fits: the key that
//! made it so, its value, and what it would take.

use thiserror::Error;

/// Largest count accepted anywhere (particles, cells, steps): 2^53, beyond which an f64
/// no longer holds every integer and `step × dt` skips whole steps [-].
pub const MAX_COUNT: f64 = 9_007_199_254_740_992.0;

/// Why a scene's sizes are refused.
#[derive(Debug, Clone, Error, PartialEq)]
#[error("`{key}` = {value} {message}")]
pub struct SizeError {
    /// The dotted key that made the quantity what it is.
    pub key: String,
    /// Its value.
    pub value: String,
    /// What it gives and the limit it exceeds.
    pub message: String,
}

impl SizeError {
    /// The error of `key` = `value`.
    pub fn new(key: &str, value: impl ToString, message: impl Into<String>) -> Self {
        SizeError {
            key: key.to_string(),
            value: value.to_string(),
            message: message.into(),
        }
    }
}

/// A key, its value and how far it is from its default (≥ 1: further), for choosing the
/// key to name when several set a quantity.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Cause {
    pub key: &'static str,
    pub value: f64,
    pub ratio: f64,
}

impl Cause {
    /// `key` = `value`, which grows the quantity by `value / default`.
    pub fn grows(key: &'static str, value: f64, default: f64) -> Self {
        Cause {
            key,
            value,
            ratio: value / default,
        }
    }
    /// `key` = `value`, which grows the quantity by `(default / value)^power`.
    pub fn shrinks(key: &'static str, value: f64, default: f64, power: i32) -> Self {
        Cause {
            key,
            value,
            ratio: (default / value).powi(power),
        }
    }
}

/// The cause furthest from its default (NaN ratios count as furthest; the first on ties).
pub(crate) fn main_cause(causes: &[Cause]) -> &Cause {
    let score = |c: &Cause| {
        if c.ratio.is_nan() {
            f64::INFINITY
        } else {
            c.ratio
        }
    };
    let mut best = &causes[0];
    for c in &causes[1..] {
        if score(c) > score(best) {
            best = c;
        }
    }
    best
}

/// `x` (already rounded) as a count, or an error naming the main cause when it is not
/// finite, negative, or above [`MAX_COUNT`]; `what` names the quantity ("steps").
pub(crate) fn count(x: f64, what: &str, causes: &[Cause]) -> Result<u64, SizeError> {
    if x.is_finite() && (0.0..=MAX_COUNT).contains(&x) {
        return Ok(x as u64);
    }
    let c = main_cause(causes);
    Err(SizeError::new(
        c.key,
        crate::config::number(c.value),
        format!("gives {x:.3e} {what}: not a finite count of at most 2^53"),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_refuse_what_does_not_fit_and_name_the_furthest_key() {
        let causes = [
            Cause::grows("run.distance", 2.0, 1.0),
            Cause::shrinks("sliding.velocity", 1e-300, 0.1, 1),
        ];
        assert_eq!(count(4.0, "steps", &causes), Ok(4));
        assert_eq!(count(MAX_COUNT, "steps", &causes), Ok(1 << 53));
        for x in [f64::INFINITY, f64::NAN, -2.0, 2.0 * MAX_COUNT] {
            let e = count(x, "steps", &causes).unwrap_err();
            assert_eq!(e.key, "sliding.velocity", "{x}");
            assert!(
                e.to_string()
                    .starts_with("`sliding.velocity` = 1e-300 gives"),
                "{e}"
            );
        }
    }
}
