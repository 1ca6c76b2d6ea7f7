//! The motion wear rule (SPEC §6) on constructed frames: no simulation, every
//! displacement prescribed, so each expectation follows from the construction.
//!
//! The frames (`tests/wear_lattice/`) are blocks of a triangular lattice between a
//! fixed rigid bottom layer and a rigid top layer moved by the window's sliding
//! displacement s = 0.02 L, with the bodies' vibration and a band's non-affine motion
//! of the sizes measured in the regime scenes.

mod wear_lattice;

use glam::DVec3;
use thirdbody::analysis::{connectivity_wear, motion_wear, BodyTag};
use thirdbody::config::MeasurementsConfig;
use wear_lattice::*;

#[test]
fn a_disc_rolling_between_the_bodies_is_one_wear_particle() {
    // Seven free rows: the disc (rows 0–6 at its centre) touches both rigid layers; the
    // rest of the rows is a flowing band.
    let (angle, shift) = rolling();
    let centre = DVec3::new(10.25 * D0, row_y(3), 0.0);
    let mut rng = Rng(11);
    let f = frame(7, &mut rng, |_, x, rng| {
        match disc_motion(x, centre, angle, shift) {
            Some(u) => Some(u + rng.normal3(VIBRATION)),
            None => Some(shear(7, x.y) + rng.normal3(FLOW_NOISE)),
        }
    });
    let disc = |i: usize| disc_motion(f.position[i], centre, angle, shift).is_some();
    let touching = |tag| {
        f.pairs.iter().any(|&(a, b)| {
            let (a, b) = (a as usize, b as usize);
            (disc(a) && f.body[b] == tag) || (disc(b) && f.body[a] == tag)
        })
    };
    assert!(touching(BodyTag::Bottom) && touching(BodyTag::Top));
    // Band particles next to the disc whose mean flow its motion comes close to (near a
    // contact, the disc's surface moves almost with the body there) may join its rim;
    // every other one may not, and every disc particle must.
    let extra = ambiguous(&f, &|k| disc(k), &|k| shear(7, f.position[k].y), &|k| {
        rigid_motion(f.position[k], centre, angle, shift)
    });
    let report = f.motion();
    assert_eq!(report.particles.len(), 1, "{:?}", report.particles);
    let w = &report.particles[0];
    assert!(!w.detached);
    let sites = DISC_SITES * LAYERS;
    for &m in &report.members {
        assert!(disc(m as usize) || extra.contains(&m), "member {m}");
    }
    let inside = report.members.iter().filter(|&&m| disc(m as usize)).count();
    assert_eq!(inside, sites, "every disc particle");
    assert!(extra.len() < 10, "{} ambiguous", extra.len());
    // n spheres of d0: (6V/π)^(1/3) = n^(1/3) d0.
    let n = w.particles as f64;
    assert!((w.equivalent_diameter - n.cbrt() * D0).abs() < 1e-12);
    let omega = w.angular_velocity.expect("the frame has a window");
    let expected = angle / DT;
    let tolerance = omega_tolerance();
    assert!(
        (omega.z - expected).abs() < tolerance,
        "ω_z {} vs {expected} ± {tolerance}",
        omega.z
    );
    assert!(omega.truncate().length() < tolerance, "{omega}");
    // The earlier rule cannot see it: everything is connected to both bodies.
    let (input, _, min) = f.input(true);
    assert!(connectivity_wear(&input, min).particles.is_empty());
    // Pair order does not matter.
    let mut g = f;
    g.pairs.reverse();
    g.pairs.iter_mut().for_each(|p| *p = (p.1, p.0));
    assert_eq!(g.motion(), report);
}

#[test]
fn a_uniform_shear_between_the_bodies_has_no_wear_particle() {
    // An affine shear across h misfits a patch by (γ/2)·√(6/9) d0 ≈ 0.41 d0/h of s:
    // 0.068 across 6 free rows (h ≈ 6 d0), above the 0.05 threshold, so every free
    // particle flows; 0.022 across 21 rows (h ≈ 19 d0): every patch moves rigidly and
    // the layer breaks into regions of one rigid motion each (the gradient outgrows
    // the tolerance), but each region turns as the material around it and is missed
    // by its motion by about the tolerance only: parts of a smooth flow, not debris,
    // so no wear particle either. With the band's non-affine noise every free
    // particle flows.
    // The noise leaves a few patches below the threshold by chance (its misfit, ≈ 0.08 s,
    // spreads by ~15% over a patch's 21 degrees of freedom): 95% flow.
    for (rows, noise, flowing) in [
        (6, 0.0, 1.0),
        (6, FLOW_NOISE, 0.95),
        (21, 0.0, 0.0),
        (21, FLOW_NOISE, 0.95),
    ] {
        let mut rng = Rng(5);
        let f = frame(rows, &mut rng, |_, x, rng| {
            Some(shear(rows, x.y) + rng.normal3(noise))
        });
        let report = f.motion();
        let case = format!("{rows} rows, noise {noise}");
        assert!(
            report.particles.is_empty(),
            "{case}: {:?}",
            report.particles
        );
        let fraction = report.flowing_fraction.unwrap();
        if flowing == 0.0 {
            assert_eq!(fraction, 0.0, "{case}");
        } else {
            assert!(fraction >= flowing, "{case}: {fraction}");
        }
        // The rigid layers are rigid clusters: each body's, or one when the sheared
        // layer joins them.
        assert!(report.rigid_clusters >= 1, "{case}");
    }
}

#[test]
fn a_plug_moving_with_a_body_is_no_wear_particle() {
    // A plug of free rows 3–7 inside the band: a rigid cluster of its own, linked to
    // neither rigid layer, moving with the top body or with the bottom one.
    for (body, motion) in [("top", DVec3::X * S), ("bottom", DVec3::ZERO)] {
        let (f, _) = plug(motion, 3..=7, 3);
        let report = f.motion();
        assert!(
            report.particles.is_empty(),
            "{body}: {:?}",
            report.particles
        );
        assert!(
            report.rigid_clusters >= 3,
            "{body}: {}",
            report.rigid_clusters
        );
    }
    // Attached to the top body (rows 3–10): linked to its rigid layer.
    let (attached, _) = plug(DVec3::X * S, 3..=10, 9);
    assert!(attached.motion().particles.is_empty());
    // The control: the same plug at half the sliding speed moves with neither body and
    // is a wear particle: its 150 particles, rim included, and at most the band
    // particles next to it whose motion could pass for its own; not turning.
    let half = DVec3::X * 0.5 * S;
    let (f, inside) = plug(half, 3..=7, 3);
    let member = |k: usize| inside(f.position[k]);
    let mean = |k: usize| {
        let y = f.position[k].y;
        band(y, ((y - row_y(0)) / ROW).round() as usize)
    };
    let extra = ambiguous(&f, &member, &mean, &|_| half);
    let report = f.motion();
    assert_eq!(report.particles.len(), 1, "{:?}", report.particles);
    let inside_count = report
        .members
        .iter()
        .filter(|&&m| member(m as usize))
        .count();
    assert_eq!(inside_count, 150);
    assert!(report
        .members
        .iter()
        .all(|&m| member(m as usize) || extra.contains(&m)));
    // Not turning about z. The vibration turns the fit by ≈ σ/(R_g √N) (five times
    // that allowed), and each admitted band particle, off by at most the agreement
    // tolerance at a distance r_max from the centre, by at most tol·r_max/(N R_g²).
    // (About x and y the plug, one period thick in z, is ill-determined.)
    let omega = report.particles[0].angular_velocity.unwrap();
    let at = |&k: &u32| f.position[k as usize].truncate();
    let n = report.members.len() as f64;
    let c = report.members.iter().map(at).sum::<glam::DVec2>() / n;
    let rg2 = report
        .members
        .iter()
        .map(|k| (at(k) - c).length_squared())
        .sum::<f64>()
        / n;
    let r_max = report
        .members
        .iter()
        .map(|k| (at(k) - c).length())
        .fold(0.0, f64::max);
    let tol = MeasurementsConfig::default().wear_agreement * S;
    let admitted = (report.members.len() - 150) as f64;
    let bound =
        (5.0 * VIBRATION / (rg2.sqrt() * n.sqrt()) + admitted * tol * r_max / (n * rg2)) / DT;
    assert!(omega.z.abs() < bound, "ω_z {} vs ± {bound}", omega.z);
    // The same plug across the whole box (every column) is a layer sliding between two
    // bands, not a particle.
    let mut rng = Rng(3);
    let layer = frame(11, &mut rng, |r, x, rng| match r {
        3..=7 => Some(half + rng.normal3(VIBRATION)),
        _ => Some(shear(11, x.y) + rng.normal3(FLOW_NOISE)),
    });
    let report = layer.motion();
    assert!(report.particles.is_empty(), "{:?}", report.particles);
    assert!(report.rigid_clusters >= 3, "{}", report.rigid_clusters);
}

#[test]
fn a_detached_cluster_in_vacuum_is_a_wear_particle() {
    // Eleven free rows with only the disc in rows 2–8: no pair reaches a body (the
    // nearest rigid row is three rows, 2.6 d0, away).
    let (angle, shift) = rolling();
    let centre = DVec3::new(10.25 * D0, row_y(5), 0.0);
    let mut rng = Rng(2);
    let f = frame(11, &mut rng, |_, x, rng| {
        disc_motion(x, centre, angle, shift).map(|u| u + rng.normal3(VIBRATION))
    });
    let n = (DISC_SITES * LAYERS) as u32;
    for with_window in [true, false] {
        let (input, rule, min) = f.input(with_window);
        for report in [
            motion_wear(&input, min, &rule),
            connectivity_wear(&input, min),
        ] {
            assert_eq!(report.particles.len(), 1);
            let w = &report.particles[0];
            assert!(w.detached && w.particles == n);
            assert_eq!(w.angular_velocity.is_some(), with_window);
            if let Some(omega) = w.angular_velocity {
                assert!((omega.z - angle / DT).abs() < omega_tolerance());
            }
            assert_eq!(report.members.len(), n as usize);
        }
    }
    // Still one wear particle when it moves exactly with a body: detached is enough.
    let mut rng = Rng(4);
    let with_top = frame(11, &mut rng, |_, x, _| {
        disc_motion(x, centre, 0.0, DVec3::X * S)
    });
    assert_eq!(with_top.motion().particles.len(), 1);
}

/// In a real frame the motion rule also asks where a rigid cluster sits: debris lives
/// in a loose third body (a gap between the bodies), while a rigid clump of a band as
/// dense as the bulk is a jammed part of a shear band, which its motion alone cannot
/// tell from a particle. The rolling disc of the first test, in its full band (the
/// lattice's own density ρ0 = π d0/(6·ROW)), is therefore no wear particle once the
/// layer is judged; with three band sites in four left empty (a gap around it) it is
/// one again.
#[test]
fn a_rigid_clump_in_a_dense_band_is_no_wear_particle() {
    use thirdbody::analysis::LayerDensity;
    let (angle, shift) = rolling();
    let centre = DVec3::new(10.25 * D0, row_y(3), 0.0);
    let layer = LayerDensity {
        area: LX * LZ,
        initial_density: std::f64::consts::PI * D0 / (6.0 * ROW),
        loose_below: MeasurementsConfig::default().gap_density,
    };
    for (keep, expected) in [(1.0, 0), (0.25, 1)] {
        let mut rng = Rng(11);
        let f = frame(7, &mut rng, |_, x, rng| {
            match disc_motion(x, centre, angle, shift) {
                Some(u) => Some(u + rng.normal3(VIBRATION)),
                None if rng.uniform() < keep => Some(shear(7, x.y) + rng.normal3(FLOW_NOISE)),
                None => None,
            }
        });
        let (mut input, rule, min) = f.input(true);
        // By motion only (a thinned band leaves a few detached pairs, which are wear
        // particles of the connectivity part whatever the layer).
        let by_motion = |input: &thirdbody::analysis::WearInput| -> Vec<u32> {
            let report = motion_wear(input, min, &rule);
            report
                .particles
                .iter()
                .filter(|p| !p.detached)
                .map(|p| p.particles)
                .collect()
        };
        assert_eq!(by_motion(&input), vec![93], "band kept {keep}, unjudged");
        input.layer = Some(layer);
        let judged = by_motion(&input);
        assert_eq!(judged.len(), expected, "band kept {keep}: {judged:?}");
    }
}

/// A disc 10.4 d0 across rolling without slip across 13 free rows, its right half
/// shifted by 0.1 s and turned by 0.03 rad more than its left over the window: beyond the agreement tolerance (0.05 s), so region growing reads two
/// pieces, but within the slip tolerance (3 × 0.05 s) where they touch, and turning
/// alike within the rotation tolerance (0.05 rad). It is one wear particle: the pieces
/// of a large aggregate deformed over the window (measured: the paper's large-particle
/// member at 10 L read as five regions 0.005–0.023 rad apart).
#[test]
fn a_rolling_disc_in_two_pieces_is_one_wear_particle() {
    const FREE: usize = 13;
    let radius = 5.2 * D0;
    let r_contact = (6.0 + 0.5) * ROW;
    let (angle, shift) = (-S / (2.0 * r_contact), DVec3::X * 0.5 * S);
    let centre = DVec3::new(10.25 * D0, row_y(6), 0.0);
    // Measured on this construction without the aggregation: pieces of 155 and 136
    // particles (every step from 0.075 s, or a turn of 0.04 rad alone, splits it).
    let (extra_shift, extra_turn) = (0.1, 0.03);
    let in_disc = |x: DVec3| DVec3::new(x.x - centre.x, x.y - centre.y, 0.0).length() <= radius;
    let piece = |x: DVec3| {
        if !in_disc(x) {
            None
        } else if x.x > centre.x {
            Some(rigid_motion(x, centre, angle + extra_turn, shift) + DVec3::X * extra_shift * S)
        } else {
            Some(rigid_motion(x, centre, angle, shift))
        }
    };
    let mut rng = Rng(12);
    let f = frame(FREE, &mut rng, |_, x, rng| match piece(x) {
        Some(u) => Some(u + rng.normal3(VIBRATION)),
        None => Some(shear(FREE, x.y) + rng.normal3(FLOW_NOISE)),
    });
    let disc = |i: usize| f.body[i] == BodyTag::Free && in_disc(f.position[i]);
    let sites = (0..f.position.len()).filter(|&i| disc(i)).count();
    let report = f.motion();
    assert_eq!(report.particles.len(), 1, "{:?}", report.particles);
    assert!(
        report.particles[0].particles as usize <= sites + 10,
        "{:?}",
        report.particles
    );
    // A particle on the seam (within a neighbour distance of the cut) has a patch that
    // straddles the step and fits neither piece: it may stay out; the rest is in.
    let seam = |i: usize| (f.position[i].x - centre.x).abs() <= 1.05 * D0;
    let inside = report.members.iter().filter(|&&m| disc(m as usize)).count();
    let on_seam = (0..f.position.len())
        .filter(|&i| disc(i) && seam(i))
        .count();
    assert!(
        inside + on_seam >= sites,
        "{inside} of the disc's {sites} particles"
    );
    let omega = report.particles[0].angular_velocity.unwrap();
    let expected = (angle + 0.5 * extra_turn) / DT;
    assert!(
        (omega.z - expected).abs() < 0.5 * extra_turn / DT,
        "ω_z {} vs {expected}",
        omega.z
    );
}

/// Two discs rolling side by side in one gap, touching: they turn alike, but their
/// surfaces move oppositely where they touch (by 2ωR over the window, far beyond the
/// slip tolerance), so they are two wear particles, not one aggregate.
#[test]
fn two_discs_rolling_side_by_side_are_two_wear_particles() {
    let (angle, shift) = rolling();
    let centres = [
        DVec3::new(4.25 * D0, row_y(3), 0.0),
        DVec3::new(10.25 * D0, row_y(3), 0.0),
    ];
    let which = |x: DVec3| {
        centres
            .iter()
            .position(|&c| disc_motion(x, c, angle, shift).is_some())
    };
    let mut rng = Rng(13);
    let f = frame(7, &mut rng, |_, x, rng| match which(x) {
        Some(d) => Some(disc_motion(x, centres[d], angle, shift).unwrap() + rng.normal3(VIBRATION)),
        None => Some(shear(7, x.y) + rng.normal3(FLOW_NOISE)),
    });
    let touching = f.pairs.iter().any(|&(a, b)| {
        let (a, b) = (which(f.position[a as usize]), which(f.position[b as usize]));
        a.is_some() && b.is_some() && a != b
    });
    assert!(touching, "the discs must touch");
    let report = f.motion();
    assert_eq!(report.particles.len(), 2, "{:?}", report.particles);
    for w in &report.particles {
        let members = DISC_SITES * LAYERS;
        assert!(
            (w.particles as usize) >= members && (w.particles as usize) < members + 10,
            "{w:?}"
        );
    }
}
