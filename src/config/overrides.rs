//! `--set key=value` overrides on the parsed TOML tree.

use super::ConfigError;

/// Applies `key=value` (dotted key; array elements by index, e.g. `particle.0.radius`)
/// to a TOML table. The value is parsed as a TOML value (`0.2`, `true`, `[1, 2, 3]`,
/// `"text"`); anything that does not parse is taken as a string.
pub fn apply_override(
    table: &mut toml::Table,
    assignment: &str,
    file: &str,
) -> Result<(), ConfigError> {
    let err = |message: String| ConfigError::Override {
        file: file.to_string(),
        assignment: assignment.to_string(),
        message,
    };
    let (key, raw) = assignment
        .split_once('=')
        .ok_or_else(|| err("expected key=value".to_string()))?;
    let key = key.trim();
    let raw = raw.trim();
    if key.is_empty() {
        return Err(err("empty key".to_string()));
    }
    let value = match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
        Ok(mut t) => t
            .remove("v")
            .unwrap_or(toml::Value::String(raw.to_string())),
        // Digits that TOML refuses are an integer out of its range, not a string.
        Err(_) if is_integer_text(raw) => {
            return Err(err(format!(
                "`{raw}` is an integer outside TOML's range [{}, {}]",
                i64::MIN,
                i64::MAX
            )))
        }
        Err(_) => toml::Value::String(raw.to_string()),
    };
    let parts: Vec<&str> = key.split('.').collect();
    let mut root = toml::Value::Table(std::mem::take(table));
    let result = set_path(&mut root, &parts, value, &err);
    if let toml::Value::Table(t) = root {
        *table = t;
    }
    result
}

/// True for an optional sign and digits (with `_` separators) beyond i64 (`007`, which
/// TOML refuses for its leading zeros, stays text).
fn is_integer_text(raw: &str) -> bool {
    let plain = raw.replace('_', "");
    let digits = plain.strip_prefix(['+', '-']).unwrap_or(&plain);
    !digits.is_empty()
        && digits.chars().all(|c| c.is_ascii_digit())
        && plain.parse::<i64>().is_err()
}

fn set_path(
    root: &mut toml::Value,
    parts: &[&str],
    value: toml::Value,
    err: &dyn Fn(String) -> ConfigError,
) -> Result<(), ConfigError> {
    let mut current = root;
    for (depth, part) in parts.iter().enumerate() {
        let last = depth + 1 == parts.len();
        current = match current {
            toml::Value::Table(t) => {
                if last {
                    t.insert(part.to_string(), value);
                    return Ok(());
                }
                t.entry(part.to_string())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            }
            toml::Value::Array(a) => {
                let index: usize = part
                    .parse()
                    .map_err(|_| err(format!("`{part}` is not an array index")))?;
                let len = a.len();
                let slot = a
                    .get_mut(index)
                    .ok_or_else(|| err(format!("index {index} out of range (0..{len})")))?;
                if last {
                    *slot = value;
                    return Ok(());
                }
                slot
            }
            _ => {
                return Err(err(format!(
                    "`{}` is a value, not a table",
                    parts[..depth].join(".")
                )))
            }
        };
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sets_nested_keys_and_array_elements() {
        let mut t: toml::Table = toml::from_str("a = 1\n[b]\nc = 2.0\n[[p]]\nr = 1.0\n").unwrap();
        apply_override(&mut t, "b.c=0.5", "f").unwrap();
        apply_override(&mut t, "d.e=true", "f").unwrap();
        apply_override(&mut t, "p.0.r=3.0", "f").unwrap();
        apply_override(&mut t, "name=hello", "f").unwrap();
        assert_eq!(t["b"]["c"].as_float(), Some(0.5));
        assert_eq!(t["d"]["e"].as_bool(), Some(true));
        assert_eq!(t["p"][0]["r"].as_float(), Some(3.0));
        assert_eq!(t["name"].as_str(), Some("hello"));
        assert!(apply_override(&mut t, "a.x=1", "f").is_err());
        assert!(apply_override(&mut t, "novalue", "f").is_err());
    }

    #[test]
    fn an_integer_beyond_toml_is_refused_not_taken_as_text() {
        let mut t = toml::Table::new();
        let e = apply_override(&mut t, "run.steps=18446744073709551615", "f.toml")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("f.toml: override `run.steps=18446744073709551615`"),
            "{e}"
        );
        assert!(e.contains("outside TOML's range"), "{e}");
        assert!(apply_override(&mut t, "run.steps=-9_223_372_036_854_775_809", "f").is_err());
        apply_override(&mut t, "name=007", "f").unwrap();
        assert_eq!(t["name"].as_str(), Some("007"));
        apply_override(&mut t, "seed=9223372036854775807", "f").unwrap();
        assert_eq!(t["seed"].as_integer(), Some(i64::MAX));
    }
}
