//! How the panel words a refused change: the key, the value and the accepted range,
//! without a file name (the source is the panel).

use crate::config::ConfigError;

/// Name of the panel in validation messages.
pub const PANEL_SOURCE: &str = "<panel>";

/// A validation error as the panel shows it: the key, the value and the accepted
/// range, without the file name (it is the panel).
pub fn reason_of(e: &ConfigError) -> String {
    match e {
        ConfigError::Range {
            key,
            value,
            accepted,
            ..
        } => format!("`{key}` = {value} is out of range: accepted {accepted}"),
        ConfigError::Parse { message, .. } | ConfigError::Conflict { message, .. } => {
            message.clone()
        }
        ConfigError::Override { message, .. } => message.clone(),
    }
}
