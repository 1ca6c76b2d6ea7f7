//! Property tests of the checkpoint decoder on a real checkpoint (a small scene stepped
//! past its first list build, under each pair law): random bytes, truncations and bit
//! flips give an error, never a panic nor an allocation sized by an unchecked length.
//! Flips are also tried with the checksum recomputed, so that the damage reaches the
//! payload and the simulation state decoder behind it.

use super::Checkpoint;
use crate::codec::reseal;
use crate::codec::{Reader, Writer};
use crate::config::SceneConfig;
use crate::model::PairLaw;
use crate::scene::{build_scene, GeneratePackings};
use crate::sim::Simulation;
use proptest::prelude::*;
use std::sync::OnceLock;

/// Eight particles in a periodic box, in contact in pairs, moving.
fn scene(poisson_ratio: f64) -> SceneConfig {
    let mut text = format!(
        "version = 1\nname = \"ck\"\n[material]\npoisson_ratio = {poisson_ratio}\n\
         [box]\nsize = [0.1, 0.1, 0.1]\nperiodic = [true, false, true]\n"
    );
    for k in 0..8 {
        let x = 0.012 * k as f64 + 0.01;
        text.push_str(&format!(
            "[[particle]]\nposition = [{x}, {}, 0.05]\nradius = 0.005\nvelocity = [0.01, {}, 0]\n",
            0.05 + 0.001 * (k % 2) as f64,
            -0.01 * (k % 3) as f64
        ));
    }
    SceneConfig::parse(&text, "<checkpoint props>", &[]).expect("valid scene")
}

/// The checkpoint bytes of each law's scene after 20 steps, and its configuration.
fn checkpoints() -> &'static [(Vec<u8>, SceneConfig)] {
    static CK: OnceLock<Vec<(Vec<u8>, SceneConfig)>> = OnceLock::new();
    CK.get_or_init(|| {
        [0.25, 0.2]
            .into_iter()
            .map(|nu| {
                let config = scene(nu);
                let mut s =
                    build_scene(&config, &mut GeneratePackings, &mut |_| {}).expect("scene builds");
                for _ in 0..20 {
                    s.sim.step().expect("stable");
                }
                let mut w = Writer::new();
                s.sim.encode_state(&mut w);
                let c = Checkpoint {
                    program_version: "test".into(),
                    config_toml: config.to_toml(),
                    kind: s.kind,
                    run_steps: 40,
                    frame_steps: 10,
                    simulation: w.bytes,
                    recorder: vec![0; 16],
                };
                (c.to_bytes(), config)
            })
            .collect()
    })
}

/// Decodes as `run --resume` does, up to the simulation state.
fn decode(bytes: &[u8]) -> Result<Simulation, String> {
    let c = Checkpoint::from_bytes(bytes).map_err(|e| e.to_string())?;
    let config = SceneConfig::parse(&c.config_toml, "<ck>", &[]).map_err(|e| e.to_string())?;
    let law = PairLaw::new(&config.material().map_err(|e| e.to_string())?);
    decode_state(&c.simulation, law)
}

fn decode_state(bytes: &[u8], law: PairLaw) -> Result<Simulation, String> {
    let mut r = Reader::new(bytes);
    let sim = Simulation::decode_state(&mut r, law).map_err(|e| e.to_string())?;
    r.finish("simulation state").map_err(|e| e.to_string())?;
    Ok(sim)
}

#[test]
fn the_sample_checkpoints_decode() {
    for (bytes, _) in checkpoints() {
        let sim = decode(bytes).expect("intact");
        assert_eq!(sim.step, 20);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..600), header in any::<bool>()) {
        let mut bytes = bytes;
        if header && bytes.len() >= 28 {
            bytes[..8].copy_from_slice(super::MAGIC);
            bytes[8..12].copy_from_slice(&super::FORMAT_VERSION.to_le_bytes());
            let len = (bytes.len() - 28) as u64;
            bytes[12..20].copy_from_slice(&len.to_le_bytes());
            reseal(&mut bytes);
        }
        prop_assert!(decode(&bytes).is_err());
    }

    #[test]
    fn truncations(law in 0usize..2, at in any::<prop::sample::Index>(), seal in any::<bool>()) {
        let bytes = &checkpoints()[law].0;
        let mut cut = bytes[..at.index(bytes.len())].to_vec();
        if seal {
            reseal(&mut cut);
        }
        prop_assert!(decode(&cut).is_err());
    }

    #[test]
    fn bit_flips(
        law in 0usize..2,
        flips in prop::collection::vec((any::<prop::sample::Index>(), 0u8..8), 1..4),
        seal in any::<bool>(),
    ) {
        let original = &checkpoints()[law].0;
        let mut bytes = original.clone();
        for (at, bit) in &flips {
            let k = at.index(bytes.len());
            bytes[k] ^= 1 << bit;
        }
        if seal {
            reseal(&mut bytes);
        }
        let result = decode(&bytes);
        if !seal && &bytes != original {
            prop_assert!(result.is_err());
        }
    }

    #[test]
    fn simulation_state_flips(
        law in 0usize..2,
        flips in prop::collection::vec((any::<prop::sample::Index>(), 0u8..8), 1..3),
    ) {
        let (bytes, config) = &checkpoints()[law];
        let c = Checkpoint::from_bytes(bytes).expect("intact");
        let mut state = c.simulation.clone();
        for (at, bit) in &flips {
            let k = at.index(state.len());
            state[k] ^= 1 << bit;
        }
        let law = PairLaw::new(&config.material().expect("valid"));
        let _ = decode_state(&state, law);
    }
}
