//! Property tests of the extended-XYZ reader that `thirdbody video` uses: dumps written
//! by `write_xyz`, then truncated, cut or with lines and characters changed, and random
//! text, read back as a frame or an error with its line, never a panic nor an
//! allocation sized by an unchecked count.

use super::{read_xyz, write_xyz, DumpWear};
use crate::frame::{FrameParticles, ParticleDump};
use crate::sim::FREE;
use glam::DVec3;
use proptest::prelude::*;

/// A dump of `n` particles as `thirdbody run` writes it.
fn dump_text(n: usize) -> String {
    let p = FrameParticles {
        position: (0..n)
            .map(|i| DVec3::new(0.01 * i as f64, 0.02, 0.01))
            .collect(),
        velocity: vec![DVec3::new(0.1, 0.0, 0.0); n],
        radius: vec![0.005; n],
        initial_height: vec![0.02; n],
        body: (0..n).map(|i| if i % 3 == 0 { 0 } else { FREE }).collect(),
    };
    let dump = ParticleDump {
        step: 100,
        time: 0.5,
        lengths: DVec3::new(1.0, 0.5, 0.03),
        origin: DVec3::ZERO,
        periodic: [true, false, true],
        particles: p,
        pairs: (1..n as u32).map(|i| (i - 1, i)).collect(),
    };
    let mut out = Vec::new();
    write_xyz(&mut out, &dump, DumpWear::Connectivity { min_particles: 2 }).expect("in memory");
    String::from_utf8(out).expect("ASCII")
}

/// Replacement text for a line or a field: counts, numbers and headers that lie.
const LIES: [&str; 12] = [
    "999999999999999999",
    "18446744073709551615",
    "-1",
    "nan",
    "1e309",
    "",
    " ",
    "Properties=pos:R:18446744073709551615:radius:R:1",
    "Properties=pos:R:3:radius:R:1:initial_height:R:1:body:I:1:id:I:9999999999",
    "Lattice=\"1 0 0\"",
    "P 1 2",
    "P x y z 1 2 3 4 5 6 7 8",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn truncated_dumps(n in 0usize..20, at in any::<prop::sample::Index>()) {
        let text = dump_text(n);
        let cut = &text[..at.index(text.len() + 1)];
        let _ = read_xyz(cut);
    }

    #[test]
    fn lines_replaced(
        n in 1usize..12,
        edits in prop::collection::vec(
            (any::<prop::sample::Index>(), prop::sample::select(&LIES[..])), 1..4)
    ) {
        let text = dump_text(n);
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        for (at, lie) in &edits {
            let k = at.index(lines.len());
            lines[k] = if k == 1 {
                // In the header, one key=value replaced.
                lines[k].replacen("Properties=", &format!("{lie} Old="), 1)
            } else {
                lie.to_string()
            };
        }
        let _ = read_xyz(&lines.join("\n"));
    }

    #[test]
    fn bytes_changed(n in 1usize..12, edits in prop::collection::vec(
        (any::<prop::sample::Index>(), any::<char>()), 1..6)
    ) {
        let mut chars: Vec<char> = dump_text(n).chars().collect();
        for (at, c) in &edits {
            let k = at.index(chars.len());
            chars[k] = *c;
        }
        let _ = read_xyz(&chars.into_iter().collect::<String>());
    }

    #[test]
    fn random_text(text in "\\PC{0,300}") {
        let _ = read_xyz(&text);
    }
}

#[test]
fn a_count_larger_than_the_file_is_refused_before_allocating() {
    let text = dump_text(2).replacen("2\n", "999999999999999999\n", 1);
    let e = read_xyz(&text).unwrap_err();
    assert!(
        e.message.contains("ends after 2 of 999999999999999999"),
        "{e}"
    );
}
