//! The variants `thirdbody tradeoff` compares: the reference, the default and the
//! speed-for-accuracy knobs of issue 9, each a list of `--set` overrides applied on top
//! of the scene (and of the command's own `--set`).

use crate::config::SceneConfig;

/// The reference's time-step factor C_dt (a quarter of the default).
pub const REFERENCE_DT_FACTOR: f64 = 0.025;

/// What a variant is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Fine time step, f64: the errors are measured against it.
    Reference,
    /// The scene as given: the speed-ups are measured against it.
    Default,
    /// A knob turned.
    Candidate,
}

/// One variant of a scene.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Short name (table rows, `--variants`).
    pub name: String,
    /// `key=value` overrides.
    pub overrides: Vec<String>,
    /// What it is for.
    pub role: Role,
}

impl Variant {
    fn new(name: &str, role: Role, overrides: &[String]) -> Self {
        Variant {
            name: name.to_string(),
            overrides: overrides.to_vec(),
            role,
        }
    }
}

/// The standard variants of `base`: the reference (C_dt 0.025, f64), C_dt 0.05, the
/// default, C_dt 0.2 and 0.3, mixed precision, skins 0.15 and 0.5 d0, coarser
/// particles d0 = 0.015 and 0.02 L at the same system size and material (with B = the
/// scene's B/d0 ratio times the new d0, so the box keeps its number of particle layers
/// across), and two combinations (C_dt 0.2 and 0.3 with mixed precision). Under the
/// full 2022 law (material.poisson_ratio < 0.25) the mixed-precision variants are left
/// out: its tangential kernel runs in f64 only, and such a scene refuses
/// `integration.precision = "mixed"`.
pub fn standard_variants(base: &SceneConfig) -> Vec<Variant> {
    let dt = |f: f64| format!("integration.dt_factor={f}");
    let mixed = "integration.precision=\"mixed\"".to_string();
    let skin = |s: f64| format!("integration.skin={s}");
    let layers = base
        .sliding
        .as_ref()
        .map_or(3.0, |s| s.thickness / base.particles.diameter);
    let coarse = |d0: f64| {
        vec![
            format!("particles.diameter={d0}"),
            format!("sliding.thickness={}", layers * d0),
        ]
    };
    use Role::*;
    let all = vec![
        Variant::new("reference", Reference, &[dt(REFERENCE_DT_FACTOR)]),
        Variant::new("dt0.05", Candidate, &[dt(0.05)]),
        Variant::new("default", Default, &[]),
        Variant::new("dt0.2", Candidate, &[dt(0.2)]),
        Variant::new("dt0.3", Candidate, &[dt(0.3)]),
        Variant::new("mixed", Candidate, std::slice::from_ref(&mixed)),
        Variant::new("skin0.15", Candidate, &[skin(0.15)]),
        Variant::new("skin0.5", Candidate, &[skin(0.5)]),
        Variant::new("d0-0.015", Candidate, &coarse(0.015)),
        Variant::new("d0-0.02", Candidate, &coarse(0.02)),
        Variant::new("dt0.2+mixed", Candidate, &[dt(0.2), mixed.clone()]),
        Variant::new("dt0.3+mixed", Candidate, &[dt(0.3), mixed.clone()]),
    ];
    let tangential = base.material.poisson_ratio < crate::model::NORMAL_ONLY_POISSON_RATIO;
    all.into_iter()
        .filter(|v| !(tangential && v.overrides.contains(&mixed)))
        .collect()
}

/// The variants named in `names` (all when empty), the reference and the default
/// always included; an unknown name is an error listing the known ones.
pub fn select(all: Vec<Variant>, names: &[String]) -> anyhow::Result<Vec<Variant>> {
    if let Some(bad) = names.iter().find(|n| !all.iter().any(|v| &v.name == *n)) {
        let known: Vec<&str> = all.iter().map(|v| v.name.as_str()).collect();
        anyhow::bail!(
            "--variants: unknown variant `{bad}`; known: {}",
            known.join(", ")
        );
    }
    Ok(all
        .into_iter()
        .filter(|v| names.is_empty() || v.role != Role::Candidate || names.contains(&v.name))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_full_law_has_no_mixed_precision_variant() {
        let base = SceneConfig::default_scene(&["material.poisson_ratio=0.2".into()]).unwrap();
        let names: Vec<String> = standard_variants(&base)
            .into_iter()
            .map(|v| v.name)
            .collect();
        assert_eq!(names.len(), 9, "{names:?}");
        assert!(names.iter().all(|n| !n.contains("mixed")), "{names:?}");
        let base = SceneConfig::default_scene(&["material.poisson_ratio=0.25".into()]).unwrap();
        assert_eq!(standard_variants(&base).len(), 12);
    }

    #[test]
    fn every_variant_parses_and_turns_its_knob() {
        for law in ["0.2", "0.25"] {
            every_variant_parses_under(&format!("material.poisson_ratio={law}"));
        }
    }

    fn every_variant_parses_under(law: &str) {
        let base = SceneConfig::default_scene(&[law.into()]).unwrap();
        let all = standard_variants(&base);
        assert_eq!(all.iter().filter(|v| v.role == Role::Reference).count(), 1);
        assert_eq!(all.iter().filter(|v| v.role == Role::Default).count(), 1);
        for v in &all {
            let overrides: Vec<String> = std::iter::once(law.to_string())
                .chain(v.overrides.iter().cloned())
                .collect();
            let c = SceneConfig::default_scene(&overrides)
                .unwrap_or_else(|e| panic!("{}: {e}", v.name));
            if v.name.starts_with("d0-") {
                let s = c.sliding.as_ref().unwrap();
                assert!((s.thickness / c.particles.diameter - 3.0).abs() < 1e-12);
            }
            if v.role == Role::Reference {
                assert_eq!(c.integration.dt_factor, REFERENCE_DT_FACTOR);
            }
        }
    }

    #[test]
    fn selection_keeps_reference_and_default_and_refuses_unknown_names() {
        let base = SceneConfig::default_scene(&["material.poisson_ratio=0.25".into()]).unwrap();
        let picked = select(standard_variants(&base), &["mixed".into()]).unwrap();
        let names: Vec<&str> = picked.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["reference", "default", "mixed"]);
        let err = select(standard_variants(&base), &["dt9".into()]).unwrap_err();
        assert!(err.to_string().contains("unknown variant `dt9`"), "{err}");
    }
}
