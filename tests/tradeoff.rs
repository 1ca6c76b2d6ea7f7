//! `thirdbody tradeoff` on a tiny scene and a few steps: every variant gets a row with
//! finite costs and errors, the Markdown table and the chart are written.

mod common;
use common::*;

#[test]
fn tradeoff_writes_every_variant_with_finite_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("t");
    // H = 0.13 L: tall enough for the coarsest variant (d0 = 0.02 L, rigid layers of
    // 1.5 d0 below a quarter of the height). The normal-only law, under which every
    // variant applies (the full law has no mixed-precision kernel).
    let result = thirdbody()
        .args([
            "tradeoff",
            "--set",
            "sliding.length=0.1",
            "--set",
            "sliding.height=0.13",
            "--set",
            "material.poisson_ratio=0.25",
        ])
        .args([
            "--set",
            "output.frame_steps=20",
            "--steps",
            "100",
            "--threads",
            "1",
            "-q",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert_success(&result);
    let text = std::fs::read_to_string(out.join("tradeoff.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let variants: Vec<&str> = rows.iter().map(|r| r[1]).collect();
    assert_eq!(
        variants,
        [
            "reference",
            "dt0.05",
            "default",
            "dt0.2",
            "dt0.3",
            "mixed",
            "skin0.15",
            "skin0.5",
            "d0-0.015",
            "d0-0.02",
            "dt0.2+mixed",
            "dt0.3+mixed"
        ]
    );
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    for r in &rows {
        assert_eq!(r.len(), header.len(), "{r:?}");
        for name in [
            "particle_steps",
            "cpu_seconds",
            "wall_seconds",
            "speedup_particle_steps",
            "p_t",
            "err_p_t",
            "err_h_tbl",
            "energy_residual",
        ] {
            let v: f64 = r[column(name)]
                .parse()
                .unwrap_or_else(|_| panic!("{name} in {r:?}"));
            assert!(v.is_finite(), "{name} = {v} in {r:?}");
        }
        assert_eq!(r[column("status")], "completed");
    }
    // The reference is its own zero error; the default's speed-up over itself is 1.
    let at = |v: &str| rows.iter().find(|r| r[1] == v).unwrap();
    assert_eq!(
        at("reference")[column("err_p_t")].parse::<f64>().unwrap(),
        0.0
    );
    assert_eq!(
        at("default")[column("speedup_particle_steps")]
            .parse::<f64>()
            .unwrap(),
        1.0
    );
    let md = std::fs::read_to_string(out.join("tradeoff.md")).unwrap();
    assert!(md.contains("| dt0.3+mixed |") && md.contains("tradeoff-default.png"));
    let png = std::fs::read(out.join("tradeoff-default.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}
