//! A rendered video frame of a constructed scene: the viewer's colours where the
//! particles are (interior pixels, fully covered), the background elsewhere, periodic
//! images across the box edge, the wear-particle highlight and the TBL bounds.

use glam::DVec3;
use thirdbody::config::{Background, SceneConfig};
use thirdbody::frame::FrameParticles;
use thirdbody::output::colormap::{darken, viridis, Rgb};
use thirdbody::output::video::{FrameRenderer, Picture, Theme, VideoStyle};
use thirdbody::output::{RIGID_LAYER_SHADE, WEAR_COLOR};
use thirdbody::sim::FREE;

/// Largest channel difference accepted at a fully covered pixel: the rasteriser's
/// coverage is exact there, so only the 8-bit rounding of the blend remains.
const INTERIOR_TOLERANCE: i32 = 1;

/// A unit box (bottom 0, H = 1): a bottom-layer particle, two free ones (one in a wear
/// particle, one across the periodic edge at x = 1), a top-layer particle.
fn scene() -> FrameParticles {
    let rows = [
        // x, y, radius, initial height, body
        (0.25, 0.1, 0.06, 0.1, 0u8),
        (0.5, 0.5, 0.08, 0.5, FREE),
        (0.98, 0.3, 0.05, 0.3, FREE),
        (0.75, 0.9, 0.06, 0.9, 1u8),
        (0.3, 0.7, 0.04, 0.7, FREE),
    ];
    FrameParticles {
        position: rows.iter().map(|r| DVec3::new(r.0, r.1, 0.01)).collect(),
        velocity: vec![DVec3::ZERO; rows.len()],
        radius: rows.iter().map(|r| r.2).collect(),
        initial_height: rows.iter().map(|r| r.3).collect(),
        body: rows.iter().map(|r| r.4).collect(),
    }
}

fn style(background: &str) -> VideoStyle {
    let config = SceneConfig::default_scene(&[
        "video.width=640".into(),
        "video.height=480".into(),
        "video.overlay=false".into(),
        format!("video.background=\"{background}\""),
    ])
    .unwrap();
    VideoStyle::of(&config)
}

fn close(a: Rgb, b: Rgb, tol: i32) -> bool {
    a.iter()
        .zip(&b)
        .all(|(x, y)| (*x as i32 - *y as i32).abs() <= tol)
}

#[test]
fn discs_where_particles_are_background_elsewhere() {
    let p = scene();
    let wear = [4u32];
    let picture = Picture {
        particles: &p,
        wear_particles: &wear,
        box_length: 1.0,
        box_thickness: 0.03,
        bottom: 0.0,
        height: 1.0,
        distance: Some(1.25),
        regime: Some("mixed"),
        tbl: [Some(0.2), None],
        velocity_profile: &[],
        velocity_fluctuation: &[],
    };
    for bg in ["dark", "light"] {
        let style = style(bg);
        let background = Theme::of(if bg == "dark" {
            Background::Dark
        } else {
            Background::Light
        })
        .background;
        let bands = style.color_bands as f64;
        let mut r = FrameRenderer::new(style, &picture).unwrap();
        let layout = r.layout().clone();
        let frame = r.render(&picture).clone();
        assert_eq!((frame.width(), frame.height()), (640, 480));
        let at = |x: f64, y: f64| {
            let (px, py) = layout.to_pixel(x, y);
            frame.pixel(px as u32, py as u32)
        };
        // Initial heights span [0.1, 0.9]; ten bands: the viewer's colours, the rigid
        // layers darkened.
        let band =
            |h: f64| viridis(((((h - 0.1) / 0.8 * bands).floor().min(bands - 1.0)) + 0.5) / bands);
        let expected: [(usize, Rgb); 4] = [
            (0, darken(band(0.1), RIGID_LAYER_SHADE)),
            (1, band(0.5)),
            (2, band(0.3)),
            (3, darken(band(0.9), RIGID_LAYER_SHADE)),
        ];
        for (k, want) in expected {
            let (x, y, radius) = (p.position[k].x, p.position[k].y, p.radius[k]);
            // Centre and half-way to the edge: inside, fully covered.
            for (dx, dy) in [(0.0, 0.0), (-0.5, 0.0), (0.0, -0.5), (-0.35, 0.35)] {
                let got = at(x + dx * radius, y + dy * radius);
                assert!(
                    close(got, want, INTERIOR_TOLERANCE),
                    "{bg}: particle {k} at ({dx}, {dy}) r: {got:?}, want {want:?}"
                );
            }
            // 1.5 radii away (and not on another particle): background.
            let got = at(x - 1.5 * radius, y + 0.2 * radius);
            assert_eq!(got, background, "{bg}: beside particle {k}");
        }
        // Particle 2 crosses x = 1: its periodic image shows at the left edge.
        let got = at(0.01, 0.3);
        assert!(
            close(got, band(0.3), INTERIOR_TOLERANCE),
            "{bg}: periodic image {got:?}"
        );
        // The wear particle is drawn in the highlight colour.
        assert!(
            close(at(0.3, 0.7), WEAR_COLOR, INTERIOR_TOLERANCE),
            "{bg}: wear highlight"
        );
        // The lower TBL bound at y/H = 0.2 crosses the view where no particle is.
        let tbl = at(0.6, 0.2);
        assert_ne!(tbl, background, "{bg}: TBL bound line");
        assert_eq!(at(0.6, 0.25), background, "{bg}: off the TBL line");
        // Outside the view (left margin): background; the colour bar right of it.
        assert_eq!(frame.pixel(2, 240), background);
        let bar = layout.color_bar.expect("colour bar on by default");
        let (bx, by) = ((bar.x + 0.5 * bar.w) as u32, (bar.y + 2.0) as u32);
        assert!(
            close(frame.pixel(bx, by), band(0.9), INTERIOR_TOLERANCE),
            "{bg}: top of the colour bar"
        );
    }
}

/// The profile panel draws the time-averaged v/v0 and the rms fluctuation, each in its
/// theme colour, at its value on the panel's v/v0 axis ([-0.1, 1.1]).
#[test]
fn the_profile_panel_draws_both_curves_in_their_colours() {
    let p = scene();
    let (profile, fluctuation) = ([Some(0.9); 10], [Some(0.3); 10]);
    let picture = Picture {
        particles: &p,
        wear_particles: &[],
        box_length: 1.0,
        box_thickness: 0.03,
        bottom: 0.0,
        height: 1.0,
        distance: None,
        regime: None,
        tbl: [None, None],
        velocity_profile: &profile,
        velocity_fluctuation: &fluctuation,
    };
    let config = SceneConfig::default_scene(&[
        "video.width=960".into(),
        "video.height=480".into(),
        "video.profile_panel=true".into(),
    ])
    .unwrap();
    let style = VideoStyle::of(&config);
    let theme = Theme::of(Background::Dark);
    let mut r = FrameRenderer::new(style, &picture).unwrap();
    let panel = r.layout().panel.expect("profile panel asked for");
    let frame = r.render(&picture).clone();
    // At mid-height, within two pixels of the curve's value, a pixel that is the
    // background blended towards the curve's colour by one coverage α ≥ 1/2 on every
    // channel (the line is antialiased and about 1.3 px wide).
    let y = (panel.y + 0.5 * panel.h) as u32;
    let tinted = |c: Rgb, colour: Rgb| {
        let alphas: Vec<f64> = (0..3)
            .map(|k| (c[k] as f64, colour[k] as f64, theme.background[k] as f64))
            .filter(|(_, want, bg)| (want - bg).abs() > 30.0)
            .map(|(got, want, bg)| (got - bg) / (want - bg))
            .collect();
        let (lo, hi) = alphas
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        lo >= 0.5 && hi <= 1.05 && hi - lo < 0.1
    };
    let found = |v: f32, colour: Rgb| {
        let x = panel.x + (v + 0.1) / 1.2 * panel.w;
        ((x - 2.0) as u32..=(x + 2.0) as u32).any(|px| tinted(frame.pixel(px, y), colour))
    };
    assert!(found(0.9, theme.curve), "v/v0 curve");
    assert!(found(0.3, theme.second_curve), "fluctuation curve");
    assert!(!found(0.6, theme.curve) && !found(0.6, theme.second_curve));
}
