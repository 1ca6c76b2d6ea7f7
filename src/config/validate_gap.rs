//! Range checks of gap-controlled sliding (`sliding.normal = "gap"`).

use super::error::{Bounds, Checker};
use super::{ConfigError, NormalControl, SlidingConfig};

/// Checks `sliding.gap_change` and `sliding.gap_ramp`: the gap may close or open by less
/// than half the height, over a positive sliding distance, and only under gap control.
pub(super) fn validate_gap(c: &Checker, s: &SlidingConfig) -> Result<(), ConfigError> {
    let half = 0.5 * s.height;
    c.range(
        "sliding.gap_change",
        s.gap_change,
        Bounds::open(-half, half),
        "L (below half the height either way)",
    )?;
    c.range(
        "sliding.gap_ramp",
        s.gap_ramp,
        Bounds::NON_NEGATIVE,
        "L of sliding",
    )?;
    match s.normal {
        NormalControl::Pressure if s.gap_change != 0.0 || s.gap_ramp != 0.0 => Err(c.conflict(
            "`sliding.gap_change` and `sliding.gap_ramp` need `sliding.normal = \"gap\"` \
             (under \"pressure\" the top body's height follows p_N)",
        )),
        NormalControl::Gap if s.gap_change != 0.0 && s.gap_ramp == 0.0 => Err(c.conflict(
            "`sliding.gap_change` needs `sliding.gap_ramp` > 0 L: the compression is applied \
             over that sliding distance",
        )),
        _ => Ok(()),
    }
}
