//! The machine's available memory, and the size check of a scene against it before
//! anything is built (the core estimates, this layer knows the machine).

use crate::config::SceneConfig;
use crate::scene::{Footprint, MemoryLimit};

/// `MemAvailable` of /proc/meminfo \[bytes\]; None where it cannot be read (not Linux).
pub fn available_memory() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    mem_available(&text)
}

/// The `MemAvailable:` line of /proc/meminfo text, in bytes (the file gives kB).
fn mem_available(text: &str) -> Option<f64> {
    let line = text.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Refuses a scene whose estimated size exceeds its `[limits]` or, without
/// `limits.max_memory`, the machine's available memory; `source` names the file.
pub fn check_scene_size(config: &SceneConfig, source: &str) -> anyhow::Result<Footprint> {
    let footprint = Footprint::of(config).map_err(|e| anyhow::anyhow!("{source}: {e}"))?;
    let machine = available_memory().map(|b| MemoryLimit {
        bytes: b,
        source: format!(
            "the {:.1} GB of available memory (MemAvailable in /proc/meminfo; \
             limits.max_memory sets another limit)",
            b / 1e9
        ),
    });
    footprint
        .check(config, machine.as_ref())
        .map_err(|e| anyhow::anyhow!("{source}: {}", crate::scene::SceneError::from(e)))?;
    Ok(footprint)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_mem_available_in_bytes() {
        let text = "MemTotal:       16318480 kB\nMemFree:  1 kB\nMemAvailable:   12000000 kB\n";
        assert_eq!(mem_available(text), Some(12000000.0 * 1024.0));
        assert_eq!(mem_available("MemTotal: 3 kB\n"), None);
    }
}
