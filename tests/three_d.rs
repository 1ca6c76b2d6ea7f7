//! The 3D sliding system (`configs/regimes/3d.toml`: a 0.3 L cube, B = L = 30 d0, the
//! mixed member under the full 2022 law): it checks, builds its packing, runs 100 steps,
//! records for the viewer, and renders a slab of itself as a video frame.

mod common;
use common::*;
use std::path::{Path, PathBuf};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/configs/regimes/3d.toml");

/// Width, height and RGB(A) bytes of a PNG frame.
fn read_png(path: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display())),
    ));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// The PNG frames `thirdbody video` wrote into `dir`, sorted.
fn frames(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "png"))
        .collect();
    v.sort();
    v
}

#[test]
fn the_3d_scene_checks_runs_records_and_renders_a_slab() {
    let tmp = tempfile::tempdir().unwrap();
    // `check`: a block of about 31 000 particles (0.3³ L³ at φ ≈ 0.66 of d0 = 0.01 L
    // spheres: 0.027 × 0.66 / (π/6 · 1e-6) ≈ 34 000 of the mean volume's equivalent).
    let out = thirdbody().args(["check", SCENE]).output().unwrap();
    assert_success(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    let particles: f64 = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("particles"))
        .map(|v| v.trim().parse().unwrap())
        .expect("a particles line");
    assert!((25_000.0..40_000.0).contains(&particles), "{text}");
    assert!(text.contains("normal control           pressure"), "{text}");

    // `run`: 100 steps, a frame every 50, a dump at the end, recorded for the viewer.
    let run = tmp.path().join("run");
    let rrd = tmp.path().join("3d.rrd");
    let out = thirdbody()
        .args(["run", SCENE, "--steps", "100", "-q", "--out"])
        .arg(&run)
        .arg("--save")
        .arg(&rrd)
        .args([
            "--set",
            "output.frame_steps=50",
            "--set",
            "output.dump_steps=100",
        ])
        .output()
        .unwrap();
    assert_success(&out);
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("run.json")).unwrap()).unwrap();
    // The packing protocol delivers at least random close packing (φ_RCP ≈ 0.64,
    // tests/packing.rs) and, cohesion pulling it tighter, below the ordered 0.74; the
    // block is one periodic packing, so its φ is the thin slab's.
    let packing = &meta["packings"][0];
    let phi = packing["fraction"].as_f64().unwrap();
    assert!(packing["converged"].as_bool().unwrap(), "{packing}");
    assert!((0.64..0.70).contains(&phi), "φ = {phi}");
    let n = meta["particles"].as_f64().unwrap();
    assert!(
        (n - particles).abs() < 0.02 * particles,
        "{n} vs {particles}"
    );
    let series = std::fs::read_to_string(run.join("series.csv")).unwrap();
    let last = series.lines().last().unwrap();
    assert!(last.starts_with("100,"), "{last}");

    // The recording is a valid .rrd for the pinned viewer.
    assert_rrd_verifies(&rrd);

    // `video`: the scene's slab (the middle 3 d0 along z), a slab of 1 d0, and the whole
    // block.
    let dirs = ["slab", "thin", "whole"].map(|d| tmp.path().join(d));
    let sets: [&[&str]; 3] = [
        &[],
        &["--set", "video.slab=[0.145,0.155]"],
        &["--set", "video.slab=[0.0,0.3]"],
    ];
    for (dir, sets) in dirs.iter().zip(sets) {
        let out = thirdbody()
            .args(["video"])
            .arg(&run)
            .arg("-o")
            .arg(format!("{}/", dir.display()))
            .args(["--set", "video.width=320", "--set", "video.height=240"])
            .args(sets)
            .output()
            .unwrap();
        assert_success(&out);
    }
    let pictures: Vec<(u32, u32, Vec<u8>)> = dirs
        .iter()
        .map(|d| {
            let f = frames(d);
            assert_eq!(f.len(), 2, "frames at steps 0 and 100 in {}", d.display());
            read_png(f.last().unwrap())
        })
        .collect();
    let (w, h) = (pictures[0].0, pictures[0].1);
    assert_eq!((w, h), (320, 240));
    // Fewer spheres leave more background (the corner pixel's colour) between them: a
    // subset of the discs covers a subset of the pixels. The whole block, nearest
    // spheres drawn over farther ones, is opaque; a slab of 1 d0 is not.
    let background = |px: &[u8]| {
        let c = &px[..3];
        px.chunks(px.len() / (w * h) as usize)
            .filter(|p| &p[..3] == c)
            .count()
    };
    let [slab, thin, whole] = [0, 1, 2].map(|i| background(&pictures[i].2));
    println!(
        "background pixels of {}: slab of 3 d0 {slab}, of 1 d0 {thin}, whole {whole}",
        w * h
    );
    assert!(slab >= whole, "slab {slab} vs whole {whole}");
    assert!(
        thin > whole + (w * h) as usize / 50,
        "1 d0 {thin} vs whole {whole}"
    );
}
