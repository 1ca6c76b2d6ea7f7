//! Property tests of the scene parser and `--set`: random keys, values and nesting,
//! and damaged scene text, give a scene or an error naming the file, never a panic;
//! an accepted scene's sizes are estimated without a panic too.

use super::SceneConfig;
use crate::scene::Footprint;
use proptest::prelude::*;

const FILE: &str = "<proptest scene>";

/// Section and field names of the schema, and a few that are not.
const PARTS: [&str; 40] = [
    "version",
    "name",
    "seed",
    "material",
    "strength",
    "critical_length",
    "surface_energy",
    "restitution",
    "poisson_ratio",
    "large_pair_rule",
    "particles",
    "diameter",
    "size_std",
    "size_min",
    "size_max",
    "integration",
    "dt_factor",
    "skin",
    "packing",
    "fraction",
    "max_steps",
    "run",
    "steps",
    "distance",
    "time",
    "output",
    "frame_time",
    "frame_steps",
    "sliding",
    "length",
    "height",
    "thickness",
    "junction",
    "bulk",
    "size",
    "box",
    "particle",
    "limits",
    "max_particles",
    "0",
];

/// Values: numbers at the edges of every range, other types, and text that is not TOML.
const VALUES: [&str; 28] = [
    "0",
    "-1",
    "1",
    "0.5",
    "1e300",
    "-1e300",
    "1e-300",
    "1e6",
    "nan",
    "inf",
    "-inf",
    "-0.0",
    "18446744073709551615",
    "9223372036854775807",
    "true",
    "\"text\"",
    "[]",
    "[1, 2, 3]",
    "[1e300, 1, 1]",
    "{ steps = 5 }",
    "{}",
    "[[1]]",
    "\"strength\"",
    "\"independent\"",
    "=",
    "[",
    "\"",
    "x.y = 1",
];

fn key() -> impl Strategy<Value = String> {
    prop::collection::vec(
        prop_oneof![
            4 => prop::sample::select(&PARTS[..]).prop_map(str::to_string),
            1 => "[a-z_0-9]{0,6}",
        ],
        1..5,
    )
    .prop_map(|parts| parts.join("."))
}

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => prop::sample::select(&VALUES[..]).prop_map(str::to_string),
        2 => any::<f64>().prop_map(|x| format!("{x:e}")),
        1 => any::<i64>().prop_map(|x| x.to_string()),
        1 => "\\PC{0,12}",
    ]
}

/// Parses and, when accepted, estimates the sizes; fails the property on a panic (the
/// runner reports it) or an error that does not name the file.
fn parse_and_estimate(text: &str, sets: &[String]) -> Result<(), TestCaseError> {
    match SceneConfig::parse(text, FILE, sets) {
        Ok(c) => {
            let _ = Footprint::of(&c);
        }
        Err(e) => {
            let m = e.to_string();
            prop_assert!(m.contains(FILE), "{m}");
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn random_overrides_of_the_default_scene(
        sets in prop::collection::vec((key(), value()), 1..4)
    ) {
        let sets: Vec<String> = sets.iter().map(|(k, v)| format!("{k}={v}")).collect();
        parse_and_estimate(super::DEFAULT_SCENE, &sets)?;
    }

    #[test]
    fn damaged_scene_text(
        cuts in prop::collection::vec((any::<prop::sample::Index>(), "\\PC{0,4}"), 1..4)
    ) {
        let mut text = super::DEFAULT_SCENE.to_string();
        for (at, insert) in &cuts {
            let mut i = at.index(text.len() + 1);
            while !text.is_char_boundary(i) {
                i -= 1;
            }
            let end = (i + 3).min(text.len());
            let end = (end..=text.len()).find(|&e| text.is_char_boundary(e)).unwrap_or(i);
            text.replace_range(i..end, insert);
        }
        parse_and_estimate(&text, &[])?;
    }

    #[test]
    fn random_text(text in "\\PC{0,200}") {
        parse_and_estimate(&text, &[])?;
    }
}
