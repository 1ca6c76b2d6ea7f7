//! Mixed precision (f32 pair geometry and forces, f64 positions and sums) against the
//! f64 reference on the same short sliding run.

mod common;
use common::*;

/// From the same packing, 600 steps in each precision. The f32 pair forces carry a
/// relative rounding error of ~6e-8 (2^-24). Breaking a bond is a bifurcation: a pair
/// within rounding of δ_f breaks in one run and holds in the other, and the few
/// particles around it then follow other paths (measured: the largest difference is
/// ~0.07 d0, the 99th percentile ~0.02 d0). The bulk follows the same trajectory
/// (measured median ~1e-4 d0; bound 1e-3 d0), and the mean normal force on each body
/// and the kinetic energy agree within 1% (measured ≤ 0.2%).
#[test]
fn mixed_precision_follows_the_f64_run() {
    let run = |precision: &str| {
        let text = format!("{SMALL_SLIDING}\n[integration]\nprecision = \"{precision}\"\n");
        let mut scene = build(&scene_config(&text));
        scene.sim.run(600).unwrap();
        let (forces, _) = scene.sim.take_body_force_means();
        let p = &scene.sim.particles;
        let mut by_id: Vec<(u32, glam::DVec3)> =
            p.id.iter()
                .copied()
                .zip(p.position.iter().copied())
                .collect();
        by_id.sort_by_key(|&(id, _)| id);
        (by_id, forces, scene.sim.kinetic_energy(), scene.sim.domain)
    };
    let (x64, f64_, ke64, domain) = run("f64");
    let (x32, f32_, ke32, _) = run("mixed");
    let d0 = 0.01;
    let mut diffs: Vec<f64> = x64
        .iter()
        .zip(&x32)
        .map(|(a, b)| domain.minimum_image(a.1 - b.1).length() / d0)
        .collect();
    diffs.sort_by(f64::total_cmp);
    let median = diffs[diffs.len() / 2];
    let p99 = diffs[diffs.len() * 99 / 100];
    let worst = diffs[diffs.len() - 1];
    eprintln!("position difference: median {median:.3e}, 99th percentile {p99:.3e}, largest {worst:.3e} d0");
    assert!(median < 1e-3, "median position difference {median:.3e} d0");
    for (a, b) in f64_.iter().zip(&f32_) {
        let rel = (a.y - b.y).abs() / a.y.abs().max(1e-30);
        eprintln!(
            "body normal force {:.6e} vs {:.6e} (rel {rel:.2e})",
            a.y, b.y
        );
        assert!(rel < 0.01);
    }
    let rel = (ke64 - ke32).abs() / ke64;
    eprintln!("kinetic energy {ke64:.6e} vs {ke32:.6e} (rel {rel:.2e})");
    assert!(rel < 0.01);
}
