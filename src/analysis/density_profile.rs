//! Solid-fraction (density) profile from exact sphere–slab intersections
//! (SPEC §6).
//!
//! The box is periodic in x and z, so a sphere is only ever cut by the
//! horizontal planes bounding the bins. The volume of a sphere of radius
//! `r`, centre height `yc`, between planes `y = a` and `y = b` is
//! `∫_a^b π (r² − (y − yc)²) dy` over `[a, b] ∩ [yc − r, yc + r]`.
//!
//! Sphere volume outside `[bins.lo, bins.hi]` is **dropped**: the profile
//! accounts only for the solid inside the binned range. Heights and radii
//! are in L (or any common unit, e.g. y/H with radii scaled by 1/H); the
//! fraction is dimensionless, and density = fraction × ρ (ρ = 1 in reduced
//! units, see [`density_profile`]).

use super::binning::Bins;
use std::f64::consts::PI;

/// `F(w) = r² w − w³/3`, antiderivative of `r² − w²` (w = y − yc).
fn cap_primitive(r2: f64, w: f64) -> f64 {
    r2 * w - w * w * w / 3.0
}

/// Exact volume (L³) of the sphere of radius `r` (L) centred at height `yc`
/// (L) lying between the planes `y = lo` and `y = hi` (L). Zero when the
/// slab misses the sphere, when `hi ≤ lo`, or when `r ≤ 0` / any input is
/// NaN. A slab containing the whole sphere gives 4/3·π·r³.
pub fn sphere_slab_volume(r: f64, yc: f64, lo: f64, hi: f64) -> f64 {
    let a = lo.max(yc - r);
    let b = hi.min(yc + r);
    // Positive tests so that NaN inputs give 0.
    if r > 0.0 && b > a {
        let r2 = r * r;
        // F is increasing on [−r, r]: the difference is ≥ 0 up to round-off.
        (PI * (cap_primitive(r2, b - yc) - cap_primitive(r2, a - yc))).max(0.0)
    } else {
        0.0
    }
}

/// Adds to `volume[k]` the solid volume (L³) of every sphere (centre
/// heights `y`, radii `r`, paired by index) inside bin `k`. Each sphere
/// only visits the bins it overlaps, and the antiderivative is evaluated
/// once per bin edge, so the per-sphere slab volumes telescope to the
/// sphere's clipped volume. Bins beyond `volume.len()` are ignored;
/// spheres with non-finite centre or non-positive radius are skipped.
/// Accumulating several frames into one buffer gives the time-summed
/// volume (divide by the number of frames for the average).
pub fn accumulate_solid_volume(y: &[f64], r: &[f64], bins: &Bins, volume: &mut [f64]) {
    if !bins.is_valid() {
        return;
    }
    for (&yc, &ri) in y.iter().zip(r) {
        let usable = ri > 0.0 && ri.is_finite() && yc.is_finite();
        if !usable {
            continue;
        }
        let Some((first, last)) = bins.index_range(yc - ri, yc + ri) else {
            continue;
        };
        let r2 = ri * ri;
        let clip = |e: f64| (e - yc).clamp(-ri, ri);
        let mut f_lo = cap_primitive(r2, clip(bins.edge(first)));
        for (k, v) in volume.iter_mut().enumerate().take(last + 1).skip(first) {
            let f_hi = cap_primitive(r2, clip(bins.edge(k + 1)));
            *v += (PI * (f_hi - f_lo)).max(0.0);
            f_lo = f_hi;
        }
    }
}

/// Solid volume (L³) per bin: [`accumulate_solid_volume`] into a fresh
/// vector of length `bins.count` (empty for invalid bins).
pub fn solid_volume_profile(y: &[f64], r: &[f64], bins: &Bins) -> Vec<f64> {
    if !bins.is_valid() {
        return Vec::new();
    }
    let mut v = vec![0.0; bins.count];
    accumulate_solid_volume(y, r, bins, &mut v);
    v
}

/// Solid volume fraction per bin (dimensionless): Σ sphere–slab volumes /
/// (bin width · `area`), with `area` = L_x·L_z (L²) the periodic
/// cross-section. Empty vector for invalid bins; every entry NaN when
/// `area` is not finite and positive (no meaningful fraction).
pub fn solid_fraction_profile(y: &[f64], r: &[f64], bins: &Bins, area: f64) -> Vec<f64> {
    let mut v = solid_volume_profile(y, r, bins);
    let slab = bins.width() * area;
    let meaningful = area > 0.0 && slab.is_finite();
    if !meaningful {
        v.fill(f64::NAN);
        return v;
    }
    let inv = 1.0 / slab;
    for x in &mut v {
        *x *= inv;
    }
    v
}

/// Density per bin (M/L³): [`solid_fraction_profile`] × the particle
/// material density `material_density` (ρ = 1 in reduced units).
pub fn density_profile(
    y: &[f64],
    r: &[f64],
    bins: &Bins,
    area: f64,
    material_density: f64,
) -> Vec<f64> {
    let mut v = solid_fraction_profile(y, r, bins, area);
    for x in &mut v {
        *x *= material_density;
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_rng::TestRng;

    fn sphere(r: f64) -> f64 {
        4.0 / 3.0 * PI * r * r * r
    }

    #[test]
    fn slab_volume_basics() {
        let r = 0.3;
        // Whole sphere, half sphere, nothing, and a cap of height h:
        // π h² (3r − h)/3. All O(r³) values from a few flops: 1e-15 rel.
        let tol = 1e-14 * sphere(r);
        assert!((sphere_slab_volume(r, 1.0, 0.0, 2.0) - sphere(r)).abs() < tol);
        assert!((sphere_slab_volume(r, 1.0, 1.0, 5.0) - sphere(r) / 2.0).abs() < tol);
        assert_eq!(sphere_slab_volume(r, 1.0, 2.0, 3.0), 0.0);
        assert_eq!(sphere_slab_volume(r, 1.0, 1.1, 1.0), 0.0);
        assert_eq!(sphere_slab_volume(-r, 1.0, 0.0, 2.0), 0.0);
        let h = 0.1;
        let cap = PI * h * h * (3.0 * r - h) / 3.0;
        assert!((sphere_slab_volume(r, 1.0, 1.0 + r - h, 9.0) - cap).abs() < tol);
    }

    #[test]
    fn sphere_cut_by_many_bins_sums_to_its_volume() {
        // 1000 bins of width 1e-3 cut a sphere of radius 0.1 (span [0.3567, 0.5567]) into 201
        // slabs. The edge primitives telescope, so the sum is the full
        // volume up to ~200 roundings of O(r³) terms: 1e-13 relative.
        let bins = Bins::normalised(1000);
        let r = 0.1;
        let v = solid_volume_profile(&[0.4567], &[r], &bins);
        let total: f64 = v.iter().sum();
        assert!((total - sphere(r)).abs() < 1e-13 * sphere(r));
        assert_eq!(v.iter().filter(|&&x| x > 0.0).count(), 201);
    }

    #[test]
    fn integrated_profile_equals_clipped_volume() {
        // 500 random spheres, many straddling lo = 0.2 or hi = 0.8: the
        // profile × width × area must equal Σ clipped volumes (volume outside
        // [lo, hi) is dropped). ~10⁴ terms summed: 1e-12 relative.
        let bins = Bins::new(0.2, 0.8, 240).expect("valid");
        let area = 0.5;
        let mut s = TestRng(12345);
        let (mut y, mut r) = (Vec::new(), Vec::new());
        for _ in 0..500 {
            y.push(s.uniform() * 1.2 - 0.1);
            r.push(0.005 + 0.02 * s.uniform());
        }
        let f = solid_fraction_profile(&y, &r, &bins, area);
        let integrated: f64 = f.iter().sum::<f64>() * bins.width() * area;
        let expect: f64 = y
            .iter()
            .zip(&r)
            .map(|(&yc, &ri)| sphere_slab_volume(ri, yc, bins.lo, bins.hi))
            .sum();
        let full: f64 = r.iter().map(|&ri| sphere(ri)).sum();
        assert!(expect < full); // some volume really is dropped
        assert!((integrated - expect).abs() < 1e-12 * expect);
    }

    #[test]
    fn simple_cubic_lattice_gives_pi_over_six() {
        // Spheres of radius a/2 on a cubic lattice of spacing a, periodic in
        // x, z (nx × nz cells of area a² each), 30 layers in y. Over exactly
        // 10 lattice periods well inside the slab, the volume inside is 10
        // layers' worth whatever the offset of lo, so the mean fraction is
        // π/6 up to round-off of ~10⁴ terms: 1e-12 relative.
        let a = 0.05;
        let (nx, nz, ny) = (4, 3, 30);
        let (mut y, mut r) = (Vec::new(), Vec::new());
        for j in 0..ny {
            for _ in 0..nx * nz {
                y.push((j as f64 + 0.5) * a);
                r.push(a / 2.0);
            }
        }
        let area = (nx * nz) as f64 * a * a;
        for offset in [0.0, 0.25, 0.5, 0.8] {
            let lo = (10.0 + offset) * a;
            let bins = Bins::new(lo, lo + 10.0 * a, 137).expect("valid");
            let f = solid_fraction_profile(&y, &r, &bins, area);
            let mean = f.iter().sum::<f64>() / f.len() as f64;
            assert!((mean - PI / 6.0).abs() < 1e-12, "offset {offset}: {mean}");
        }
    }

    #[test]
    fn invalid_inputs() {
        let bins = Bins::normalised(4);
        assert!(solid_fraction_profile(&[0.5], &[0.1], &bins, 0.0)
            .iter()
            .all(|x| x.is_nan()));
        let bad = Bins {
            lo: 1.0,
            hi: 0.0,
            count: 4,
        };
        assert!(solid_fraction_profile(&[0.5], &[0.1], &bad, 1.0).is_empty());
        let d = density_profile(&[0.5, f64::NAN], &[0.1, 0.1], &bins, 1.0, 2.0);
        let total: f64 = d.iter().sum::<f64>() * bins.width();
        assert!((total - 2.0 * sphere(0.1)).abs() < 1e-15);
    }
}
