//! The sliding system (SPEC §5): the top body moves at v; the time-averaged normal
//! stress on it balances the imposed pressure.

mod common;
use common::*;
use thirdbody::frame::{Frame, FrameContent};
use thirdbody::scene::{SceneKind, TOP};

#[test]
fn top_body_slides_at_v_and_carries_the_imposed_pressure() {
    let config = scene_config(SMALL_SLIDING);
    let mut scene = build(&config);
    let SceneKind::Sliding {
        pressure, velocity, ..
    } = scene.kind
    else {
        panic!("not a sliding scene")
    };
    let sim = &mut scene.sim;
    let area = sim.domain.area_xz();
    let mass = sim.bodies[TOP].mass;
    // Transient: the top body settles onto the bottom one.
    sim.run(3000).unwrap();
    // The frame below averages the body forces over the steps from here.
    sim.reset_body_force_means();
    let v0 = sim.bodies[TOP].velocity.y;
    let f0 = sim.bodies[TOP].force.y;
    let t0 = sim.time;
    let steps = 4000;
    for _ in 0..steps {
        sim.run(1).unwrap();
        assert_eq!(sim.bodies[TOP].velocity.x, velocity);
        assert_eq!(sim.bodies[TOP].velocity.z, 0.0);
    }
    let frame = Frame::capture(sim, &scene.kind, FrameContent::default());
    let s = frame.sliding.unwrap();
    assert_eq!(frame.averaged_steps, steps);
    assert_eq!(s.top_velocity_x, velocity);
    // Momentum balance of the top body over the N steps of the window (velocity Verlet
    // averages the forces at both ends of each step, the frame the forces at the end):
    // M Δv_y = dt [Σ F_y − (F_N − F_0)/2] − p A T, so the averaged stress differs from
    // p by at most M|Δv_y|/(A T) + |F_N − F_0|/(2 N A). That is the tolerance (plus
    // round-off); the body must also be nearly at rest in y.
    let window = sim.time - t0;
    let dv = sim.bodies[TOP].velocity.y - v0;
    let df = sim.bodies[TOP].force.y - f0;
    let bound = mass * dv.abs() / (area * window) + df.abs() / (2.0 * steps as f64 * area) + 1e-12;
    println!(
        "p_N imposed {pressure:.4e}, measured {:.4e} (bound {bound:.2e}), p_T top {:.4e}, bottom {:.4e}",
        s.p_n, s.p_t_top, s.p_t_bottom
    );
    assert!(
        (s.p_n - pressure).abs() <= bound,
        "p_N {} vs {pressure}",
        s.p_n
    );
    assert!(
        bound < 0.1 * pressure,
        "the top body is still accelerating: bound {bound}"
    );
}

/// Both ways of making the interface leave the halves just touching: no overlap between
/// a particle that came from the bottom half and one from the top half, and at least
/// one pair in contact (to 1e-12 L).
#[test]
fn halves_just_touch_without_overlap() {
    for interface in ["cut", "independent"] {
        let mut config = scene_config(SMALL_SLIDING);
        config = thirdbody::config::SceneConfig::parse(
            &toml::to_string(&config).unwrap(),
            "<test>",
            &[format!("sliding.interface=\"{interface}\"")],
        )
        .unwrap();
        let scene = build(&config);
        let p = &scene.sim.particles;
        let d = &scene.sim.domain;
        // Initial heights tell the halves apart: the interface is the largest gap in
        // initial height between consecutive particles around mid-height.
        let mut ys: Vec<f64> = p.initial_height.clone();
        ys.sort_by(f64::total_cmp);
        let h = ys[ys.len() - 1] - ys[0];
        let (mut best, mut cut) = (0.0, 0.0);
        for w in ys.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            if (mid - ys[0] - 0.5 * h).abs() < 0.25 * h && w[1] - w[0] > best {
                best = w[1] - w[0];
                cut = mid;
            }
        }
        let mut min_gap = f64::INFINITY;
        for i in 0..p.len() {
            for j in 0..p.len() {
                let (hi, hj) = (p.initial_height[i], p.initial_height[j]);
                if hi < cut && hj >= cut {
                    let gap = d.minimum_image(p.position[j] - p.position[i]).length()
                        - p.radius[i]
                        - p.radius[j];
                    min_gap = min_gap.min(gap);
                }
            }
        }
        assert!(
            min_gap > -1e-12 && min_gap < 1e-12,
            "{interface}: closest pair gap {min_gap}"
        );
    }
}
