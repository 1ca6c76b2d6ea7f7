//! The parameters in force written as a scene file that `thirdbody run` accepts.

use super::ChangeRecord;
use crate::config::SceneConfig;

/// The scene file of `config` (every field, defaults included, so that no default of a
/// later program version can change it), headed by comments saying where it comes
/// from and which changes it holds. Parsing it gives `config` back exactly: floating
/// values are written in their shortest round-trip form.
pub fn scene_file_text(config: &SceneConfig, origin: &str, changes: &[ChangeRecord]) -> String {
    let mut text = format!(
        "# Exported by thirdbody {} from the panel ({origin}).\n# Run it with: thirdbody run THIS_FILE\n",
        env!("CARGO_PKG_VERSION")
    );
    if !changes.is_empty() {
        text.push_str(
            "# Changes made in the panel since the scene was built (key: old → new, at step):\n",
        );
        for c in changes {
            let old = if c.old.is_empty() { "(unset)" } else { &c.old };
            text.push_str(&format!(
                "#   {}: {old} → {} at step {}\n",
                c.key, c.new, c.step
            ));
        }
    }
    text.push('\n');
    text.push_str(&config.to_toml());
    text
}
