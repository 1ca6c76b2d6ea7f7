//! Constructed frames for the wear-rule tests (`tests/wear_rule.rs`): blocks of a
//! triangular lattice (spacing d0 = 0.01 L, radius 0.005 L, rows along x, 20 sites per
//! row in a periodic L_x = 0.2 L), three layers thick in a periodic B = 3 d0: a rigid
//! bottom layer (fixed), free rows, a rigid top layer moved by the window's sliding
//! displacement s = 0.02 L (v0 = 0.1 over Δt = 0.2). Particles closer than 1.05 d0
//! interact. The bodies' thermal vibration is Gaussian noise of 1e-4 L per component
//! (the regime scenes show patch misfits of ~0.007 s, which this gives), a flowing
//! band's non-affine motion 0.1 d0 (misfits of ~0.1 s, as measured).
#![allow(dead_code)]

use glam::{DQuat, DVec3};
use thirdbody::analysis::{motion_wear, BodyTag, MotionRule, WearInput, WearReport, WindowMotion};
use thirdbody::config::MeasurementsConfig;
use thirdbody::measure::WearSettings;

pub const D0: f64 = 0.01;
pub const COLUMNS: usize = 20;
pub const LX: f64 = COLUMNS as f64 * D0;
pub const LZ: f64 = 3.0 * D0;
pub const ROW: f64 = 0.866_025_403_784_438_6 * D0;
/// Sliding displacement of the window [L] and its duration [L/√(E/ρ)].
pub const S: f64 = 0.02;
pub const DT: f64 = 0.2;
pub const VIBRATION: f64 = 1e-4;
pub const FLOW_NOISE: f64 = 0.1 * D0;
pub const LAYERS: usize = 3;

/// splitmix64 with Box–Muller normals (deterministic noise).
pub struct Rng(pub u64);
impl Rng {
    /// Uniform in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (((z ^ (z >> 31)) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// Three independent N(0, σ²) components [L].
    pub fn normal3(&mut self, sigma: f64) -> DVec3 {
        let mut n = || {
            let (u, v) = (self.uniform(), self.uniform());
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        DVec3::new(n(), n(), n()) * sigma
    }
}

/// A constructed frame: positions at the end of the window, displacements over it.
pub struct Frame {
    pub position: Vec<DVec3>,
    pub displacement: Vec<DVec3>,
    pub body: Vec<BodyTag>,
    pub radius: Vec<f64>,
    pub pairs: Vec<(u32, u32)>,
}

/// What occupies a site of the free rows: nothing, or a free particle with its
/// displacement.
pub type Site = Option<DVec3>;

/// `free` rows between three bottom and three top rigid rows; `site(row, position)`
/// places the free particles (row 0 is the first free row).
pub fn frame(
    free: usize,
    rng: &mut Rng,
    mut site: impl FnMut(usize, DVec3, &mut Rng) -> Site,
) -> Frame {
    let mut f = Frame {
        position: Vec::new(),
        displacement: Vec::new(),
        body: Vec::new(),
        radius: Vec::new(),
        pairs: Vec::new(),
    };
    for j in 0..free + 6 {
        for i in 0..COLUMNS {
            for k in 0..LAYERS {
                let x = DVec3::new(
                    (i as f64 + 0.5 * (j % 2) as f64 + 0.25) * D0,
                    0.5 * D0 + j as f64 * ROW,
                    (k as f64 + 0.5) * D0,
                );
                let (tag, u) = if j < 3 {
                    (BodyTag::Bottom, DVec3::ZERO)
                } else if j >= free + 3 {
                    (BodyTag::Top, DVec3::X * S)
                } else {
                    match site(j - 3, x, rng) {
                        Some(u) => (BodyTag::Free, u),
                        None => continue,
                    }
                };
                f.position.push(x);
                f.displacement.push(u);
                f.body.push(tag);
                f.radius.push(0.5 * D0);
            }
        }
    }
    let n = f.position.len();
    for a in 0..n {
        for b in a + 1..n {
            let mut d = f.position[b] - f.position[a];
            d.x -= LX * (d.x / LX).round();
            d.z -= LZ * (d.z / LZ).round();
            if d.length() < 1.05 * D0 {
                f.pairs.push((a as u32, b as u32));
            }
        }
    }
    f
}

/// y of free row `r` [L].
pub fn row_y(r: usize) -> f64 {
    0.5 * D0 + (r + 3) as f64 * ROW
}

/// Uniform shear between the bodies over `free` rows: zero at the bottom layer's top
/// row, s at the top layer's bottom row.
pub fn shear(free: usize, y: f64) -> DVec3 {
    let (lo, hi) = (row_y(0) - ROW, row_y(free));
    DVec3::X * S * (y - lo) / (hi - lo)
}

impl Frame {
    /// The rule's input, with the window or without, and the default thresholds.
    pub fn input(&self, with_window: bool) -> (WearInput<'_>, MotionRule, u32) {
        let settings = WearSettings::from(&MeasurementsConfig::default());
        let window = with_window.then(|| WindowMotion {
            position: &self.position,
            displacement: &self.displacement,
            body: &self.body,
            period: DVec3::new(LX, 0.0, LZ),
            bottom: DVec3::ZERO,
            top: DVec3::X * S,
            scale: S,
            duration: DT,
        });
        let input = WearInput {
            pairs: &self.pairs,
            body: &self.body,
            radius: &self.radius,
            window,
            layer: None,
        };
        (input, settings.motion, settings.min_detached)
    }

    /// The motion rule's report with the default thresholds.
    pub fn motion(&self) -> WearReport {
        let (input, rule, min) = self.input(true);
        motion_wear(&input, min, &rule)
    }
}

/// Sites of the disc in each layer, and the in-plane mean square distance of its sites
/// from its centre [d0²]: 1 + 6 + 6 + 6 + 12 sites at 0, 1, √3, 2 and √7 d0.
pub const DISC_SITES: usize = 31;
pub const DISC_GYRATION2: f64 = (6.0 + 18.0 + 24.0 + 84.0) / 31.0;

/// A disc of the lattice: the 31 sites within √7 d0 of `centre` in each layer (93
/// particles over 7 rows), moving rigidly: turned by `angle` about z through its centre
/// and translated by `shift` over the window. The displacement of the site at `x`.
pub fn disc_motion(x: DVec3, centre: DVec3, angle: f64, shift: DVec3) -> Option<DVec3> {
    let r = DVec3::new(x.x - centre.x, x.y - centre.y, 0.0);
    (r.length() <= 2.65 * D0).then(|| rigid_motion(x, centre, angle, shift))
}

/// The displacement of the point ending at `x` under the disc's rigid motion.
pub fn rigid_motion(x: DVec3, centre: DVec3, angle: f64, shift: DVec3) -> DVec3 {
    // End position x = c1 + R(x0 − c0): x0 = c0 + R⁻¹(x − c1), c0 = c1 − shift.
    let start = centre - shift + DQuat::from_rotation_z(-angle) * (x - centre);
    x - start
}

/// Rolling without slip between the bodies: the contact lines lie half a row beyond
/// the disc's outer rows, R = (3 + 1/2)·√3/2 d0 from its centre; the centre moves by
/// s/2 and the disc turns by −s/(2R) = −0.33 rad (clockwise, the top body moving +x).
pub fn rolling() -> (f64, DVec3) {
    let r = 3.5 * ROW;
    (-S / (2.0 * r), DVec3::X * 0.5 * S)
}

/// The vibration σ turns a fitted rotation by ≈ σ/(R_g √N): five times that, over Δt,
/// is the tolerance on the disc's angular velocity [√(E/ρ)/L].
pub fn omega_tolerance() -> f64 {
    let n = (DISC_SITES * LAYERS) as f64;
    5.0 * VIBRATION / (DISC_GYRATION2.sqrt() * D0 * n.sqrt()) / DT
}

/// A plug: the free particles of columns 5–14 in free rows `rows`, moving by `plug`
/// (with the bodies' vibration). Around it, eleven free rows flow: the uniform shear
/// between the bodies, each row slipping on the next by s/4 more (alternately ahead and
/// behind), with the band's noise, so the band flows even where its mean motion is the
/// plug's. Returns the frame and the plug's membership test.
pub fn plug(
    plug: DVec3,
    rows: std::ops::RangeInclusive<usize>,
    seed: u64,
) -> (Frame, impl Fn(DVec3) -> bool) {
    let inside = move |x: DVec3| {
        let r = ((x.y - row_y(0)) / ROW).round() as usize;
        let column = (x.x / D0 - 0.25 - 0.5 * ((r + 3) % 2) as f64).round() as usize;
        rows.contains(&r) && (5..15).contains(&column)
    };
    let mut rng = Rng(seed);
    let f = frame(11, &mut rng, |r, x, rng| {
        if inside(x) {
            return Some(plug + rng.normal3(VIBRATION));
        }
        Some(band(x.y, r) + rng.normal3(FLOW_NOISE))
    });
    (f, inside)
}

/// The mean motion of the band around the plugs, in free row `r`: the uniform shear,
/// rows alternately s/4 ahead and behind.
pub fn band(y: f64, r: usize) -> DVec3 {
    let zigzag = if r.is_multiple_of(2) { 0.25 } else { -0.25 };
    shear(11, y) + DVec3::X * zigzag * S
}

/// The free particles next to `member` ones but not members, whose mean motion `mean`
/// comes within the agreement tolerance plus three standard deviations of the band's
/// noise of `motion`: they may join a cluster's rim by chance.
pub fn ambiguous(
    f: &Frame,
    member: &dyn Fn(usize) -> bool,
    mean: &dyn Fn(usize) -> DVec3,
    motion: &dyn Fn(usize) -> DVec3,
) -> Vec<u32> {
    let tol = MeasurementsConfig::default().wear_agreement * S;
    (0..f.position.len())
        .filter(|&k| f.body[k] == BodyTag::Free && !member(k))
        .filter(|&k| {
            f.pairs.iter().any(|&(a, b)| {
                (a as usize == k && member(b as usize)) || (b as usize == k && member(a as usize))
            })
        })
        .filter(|&k| (mean(k) - motion(k)).length() < tol + 3.0 * 3f64.sqrt() * FLOW_NOISE)
        .map(|k| k as u32)
        .collect()
}
