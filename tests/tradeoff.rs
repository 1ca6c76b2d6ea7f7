//! `thirdbody tradeoff` on a tiny scene over a short distance: every variant gets a row
//! with finite costs and errors; the costs follow the knobs (steps as 1/C_dt, fewer
//! particles for a coarser d0), the energy residual grows with C_dt; the Markdown table
//! and the chart are written.

mod common;
use common::*;

#[test]
fn tradeoff_costs_and_energy_residuals_follow_the_knobs() {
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
            // 0.005 L: 101 steps of the default, 401 of the reference.
            "--distance",
            "0.005",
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
    let at = |v: &str| rows.iter().find(|r| r[1] == v).unwrap();
    let value = |v: &str, name: &str| -> f64 { at(v)[column(name)].parse().unwrap() };
    // Over one sliding distance the steps go as 1/C_dt: the default (C_dt = 0.1) does
    // C_dt/0.1 times the particle-steps of a variant at C_dt, to within a step of
    // either.
    let default_steps = value("default", "steps");
    for (v, c_dt) in [
        ("reference", 0.025),
        ("dt0.05", 0.05),
        ("dt0.2", 0.2),
        ("dt0.3", 0.3),
    ] {
        let (speedup, steps) = (value(v, "speedup_particle_steps"), value(v, "steps"));
        let expected = c_dt / 0.1;
        assert!(
            (speedup - expected).abs() <= expected * (1.0 / steps + 1.0 / default_steps),
            "{v}: {steps} steps, speed-up {speedup} in particle-steps, expected {expected}"
        );
    }
    // A coarser d0 has fewer particles, (d0/0.01)⁻² as many in a slab of 3 d0 layers
    // (within the packing's granularity), and is faster in particle-steps.
    for (v, d0) in [("d0-0.015", 0.015), ("d0-0.02", 0.02)] {
        let ratio = value(v, "particles") / value("default", "particles");
        let expected = (d0 / 0.01f64).powi(-2);
        assert!(
            (ratio / expected - 1.0).abs() < 0.15,
            "{v}: {ratio} of the particles, expected {expected}"
        );
    }
    assert!(
        value("d0-0.02", "speedup_particle_steps") > value("d0-0.015", "speedup_particle_steps")
            && value("d0-0.015", "speedup_particle_steps") > 1.0,
        "a coarser d0 is not faster in particle-steps"
    );
    // The integrator's energy error grows with the time step (as C_dt² for velocity
    // Verlet over a fixed time): four times C_dt at least doubles the residual, and
    // the largest C_dt has a larger residual than the default.
    let residual = |v: &str| value(v, "energy_residual");
    for (small, large) in [("reference", "default"), ("dt0.05", "dt0.2")] {
        assert!(
            residual(large) > 2.0 * residual(small),
            "energy residual {} at {large} against {} at {small}",
            residual(large),
            residual(small)
        );
    }
    assert!(
        residual("dt0.3") > residual("default"),
        "energy residual of dt0.3 not above the default's"
    );
    let md = std::fs::read_to_string(out.join("tradeoff.md")).unwrap();
    assert!(md.contains("| dt0.3+mixed |") && md.contains("tradeoff-default.png"));
    let png = std::fs::read(out.join("tradeoff-default.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
}
