//! Range checks of `[bulk]`, the periodic box of a material test.

use super::error::{Bounds, Checker};
use super::validate_reach::Reach;
use super::{BulkConfig, ConfigError, SceneConfig};

impl SceneConfig {
    /// Checks `[bulk]`: each length positive and holding the interaction reach, and the
    /// agitation.
    pub(super) fn validate_bulk(
        c: &Checker,
        b: &BulkConfig,
        reach: &Reach,
    ) -> Result<(), ConfigError> {
        let names = ["bulk.size.0 (x)", "bulk.size.1 (y)", "bulk.size.2 (z)"];
        for (a, name) in names.iter().enumerate() {
            c.range(name, b.size[a], Bounds::POSITIVE, "L")?;
            reach.periodic_ok(c, name, b.size[a])?;
        }
        c.range(
            "bulk.agitation",
            b.agitation,
            Bounds::NON_NEGATIVE,
            "√(E/ρ)",
        )
    }
}
