//! Packings (SPEC §4): stress-free within the tolerance, sizes in range, reproducible.

use glam::DVec3;
use thirdbody::model::{LargePairRule, Material};
use thirdbody::scene::{generate_packing, PackingSpec, SizeDistribution};

mod common;
use common::with_threads;

fn spec(seed: u64) -> PackingSpec {
    PackingSpec {
        lengths: DVec3::new(0.08, 0.08, 0.03),
        movable: [true; 3],
        sizes: SizeDistribution {
            mode: 0.01,
            relative_std: 0.1,
            min: 0.75,
            max: 1.25,
        },
        density: 1.0,
        material: Material::from_critical_length(0.1, 0.1, 0.95, LargePairRule::Strength).unwrap(),
        fraction: 0.64,
        insertion_fraction: 0.5,
        stress_tolerance: 1e-5,
        max_steps: 200_000,
        dt_factor: 0.1,
        skin: 0.003,
        seed,
        stream: 1,
        relax_with_cohesion: true,
    }
}

#[test]
fn packing_is_stress_free_sized_and_reproducible() {
    let s = spec(11);
    let a = with_threads(1, || generate_packing(&s, &mut |_| {}).unwrap());
    let r = a.report;
    println!(
        "packing: {} particles, {} steps, fraction {:.4}, coordination {:.2}, stress {:?}",
        a.radii.len(),
        r.steps,
        r.fraction,
        r.coordination,
        r.stress
    );
    assert!(r.converged, "did not converge: {r:?}");
    assert!(
        r.mean_stress.abs() < s.stress_tolerance,
        "mean stress {}",
        r.mean_stress
    );
    for &rad in &a.radii {
        assert!((0.00375..=0.00625).contains(&rad), "radius {rad}");
    }
    // Same seed, other thread count: the same bits.
    let b = with_threads(2, || generate_packing(&s, &mut |_| {}).unwrap());
    assert_eq!(a, b);
    let c = generate_packing(&spec(12), &mut |_| {}).unwrap();
    assert_ne!(a.positions, c.positions);
    // The cache format round-trips bit for bit and rejects corruption.
    let bytes = a.to_bytes();
    assert_eq!(
        thirdbody::scene::Packing::from_bytes(&bytes).as_ref(),
        Some(&a)
    );
    let mut bad = bytes.clone();
    bad[100] ^= 1;
    assert!(thirdbody::scene::Packing::from_bytes(&bad).is_none());
}

/// The default protocol inserts the particles into the target box at the target solid
/// fraction (`packing.insertion_fraction` = `packing.fraction` = 0.64), overlapping, and
/// relaxes them from there (the paper: random insertion "into the system", then a damped
/// relaxation that minimises the overlaps). The repulsive stage holds the box at the
/// random-close-packing density of frictionless spheres (φ_RCP ≈ 0.64), and switching the
/// cohesion on can only pull the packing tighter (it puts it in tension: the box
/// shrinks), so the delivered φ is at least 0.64. The dilute insertion (0.3, the earlier
/// default) compresses without cohesion and stops on a rate-dependent pressure before
/// the packing jams: looser, with fewer neighbours (docs/calibration.md).
#[test]
fn the_default_protocol_relaxes_from_the_target_density() {
    let defaults = thirdbody::config::PackingConfig::default();
    assert_eq!(defaults.insertion_fraction, defaults.fraction);
    let dense = PackingSpec {
        fraction: defaults.fraction,
        insertion_fraction: defaults.insertion_fraction,
        ..spec(21)
    };
    let dilute = PackingSpec {
        insertion_fraction: 0.3,
        ..dense.clone()
    };
    let a = generate_packing(&dense, &mut |_| {}).unwrap().report;
    let b = generate_packing(&dilute, &mut |_| {}).unwrap().report;
    println!(
        "target insertion: φ = {:.4}, z = {:.2}; dilute: φ = {:.4}, z = {:.2}",
        a.fraction, a.coordination, b.fraction, b.coordination
    );
    assert!(a.converged && b.converged, "{a:?} {b:?}");
    assert!(a.fraction >= 0.64, "φ = {}", a.fraction);
    assert!(
        a.fraction > b.fraction && a.coordination > b.coordination,
        "{a:?} {b:?}"
    );
}

/// The protocol variant without the cohesive stage (`packing.relax_with_cohesion =
/// false`) delivers the jammed, cohesion-free packing: under the full law it starts in
/// tension. Each pair within δ_f pulls with up to A_eff σ_m ≈ 3e-6 E·L², some thirty
/// times the contact forces of the jamming pressure P_A = 1e-3 E (≈ P_A d0²), so the
/// mean stress is tensile and well above P_A.
#[test]
fn the_stage_a_variant_starts_in_tension() {
    let variant = PackingSpec {
        relax_with_cohesion: false,
        ..spec(21)
    };
    assert_ne!(variant.key(), spec(21).key());
    let r = generate_packing(&variant, &mut |_| {}).unwrap().report;
    println!(
        "stage A only: mean stress {:.3e} E, φ = {:.4}, z = {:.2}",
        r.mean_stress, r.fraction, r.coordination
    );
    assert!(r.converged, "{r:?}");
    assert!(r.mean_stress > 1e-3, "{r:?}");
}

/// The paper's quasi-2D thickness B = 3 d0 with the longest cohesive range of its
/// materials (σ_m = 0.2 E, d* = 0.1 L: δ_f = d*σ_m/8 = 0.25 d0, so the pair reach
/// 2 r_max + δ_cut is exactly B/2). Switching cohesion on contracts the packing by about a
/// percent; the z axis must be free to follow, so every normal stress reaches the
/// tolerance. (Held at twice the pair reach, as before b6fbb2f (2026-12-14), it stayed at
/// σ_zz ≈ +1e-2 E.)
#[test]
fn the_thinnest_paper_box_relaxes_along_its_thickness() {
    let mut s = spec(5);
    s.material = Material::from_critical_length(0.2, 0.1, 0.95, LargePairRule::Strength).unwrap();
    s.insertion_fraction = s.fraction;
    let p = generate_packing(&s, &mut |_| {}).unwrap();
    let r = p.report;
    println!("{r:?}, lengths {:?}", p.lengths);
    assert!(r.converged, "did not converge: {r:?}");
    for a in 0..3 {
        assert!(
            r.stress[a][a].abs() < s.stress_tolerance,
            "σ_{a}{a} = {:e}",
            r.stress[a][a]
        );
    }
    assert!(p.lengths.z < 0.03, "B = {} did not contract", p.lengths.z);
}
