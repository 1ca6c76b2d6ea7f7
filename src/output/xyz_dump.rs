//! Particle dumps in the extended XYZ format, which OVITO reads with every column mapped
//! (`pos`, `velo`, `radius` and `id` are its standard names) and ParaView's XYZ reader
//! reads for the positions. One file per dump, `dumps/frame_<step>.xyz` (zero-padded),
//! so both programs load the series as a time sequence.
//!
//! Line 1: the particle count. Line 2:
//! `Lattice="Lx 0 0 0 H 0 0 0 Lz" Origin="0 y0 0" pbc="T F T" Properties=<XYZ_PROPERTIES>
//! Time=<t> step=<n> units="E=rho=L=1"`. Then one line per particle, in id order, with
//! the columns of [`XYZ_COLUMNS`].

use crate::analysis::find_clusters;
use crate::frame::ParticleDump;
use crate::sim::FREE;
use std::io::Write;

/// The columns of a dump line, with their unit.
pub const XYZ_COLUMNS: [(&str, &str); 13] = [
    ("species", "always P (one particle kind)"),
    ("x", "L"),
    ("y", "L"),
    ("z", "L"),
    ("id", "stable particle id (index when the scene was built)"),
    ("radius", "L"),
    ("initial_height", "y at the start of the run, L"),
    ("vx", "√(E/ρ)"),
    ("vy", "√(E/ρ)"),
    ("vz", "√(E/ρ)"),
    ("body", "0 bottom rigid layer, 1 top rigid layer, -1 free"),
    ("cluster", "connected component of interacting particles (gap ≤ δ_cut), numbered from 0 in order of smallest id"),
    ("wear", "1 when the cluster is a wear particle (touches neither body, at least min_wear_particles particles)"),
];

/// The `Properties=` value matching [`XYZ_COLUMNS`].
pub const XYZ_PROPERTIES: &str =
    "species:S:1:pos:R:3:id:I:1:radius:R:1:initial_height:R:1:velo:R:3:body:I:1:cluster:I:1:wear:I:1";

/// File name of the dump of `step`.
pub fn dump_file_name(step: u64) -> String {
    format!("frame_{step:010}.xyz")
}

/// Writes one dump. `min_wear_particles` is the smallest cluster counted as a wear
/// particle.
pub fn write_xyz(
    out: &mut impl Write,
    dump: &ParticleDump,
    min_wear_particles: u32,
) -> std::io::Result<()> {
    let p = &dump.particles;
    let n = p.radius.len();
    let clusters = find_clusters(n, &dump.pairs, &p.body_tags(), &p.radius);
    let l = dump.lengths;
    let o = dump.origin;
    let flag = |b: bool| if b { "T" } else { "F" };
    writeln!(out, "{n}")?;
    writeln!(
        out,
        "Lattice=\"{:e} 0 0 0 {:e} 0 0 0 {:e}\" Origin=\"{:e} {:e} {:e}\" pbc=\"{} {} {}\" Properties={XYZ_PROPERTIES} Time={:e} step={} units=\"E=rho=L=1\"",
        l.x,
        l.y,
        l.z,
        o.x,
        o.y,
        o.z,
        flag(dump.periodic[0]),
        flag(dump.periodic[1]),
        flag(dump.periodic[2]),
        dump.time,
        dump.step
    )?;
    for i in 0..n {
        let x = p.position[i];
        let v = p.velocity[i];
        let body: i32 = if p.body[i] == FREE {
            -1
        } else {
            p.body[i] as i32
        };
        let c = clusters.cluster_of[i];
        let cl = &clusters.clusters[c as usize];
        let wear = cl.is_wear_particle() && cl.particles >= min_wear_particles;
        writeln!(
            out,
            "P {:.9e} {:.9e} {:.9e} {i} {:.9e} {:.9e} {:.6e} {:.6e} {:.6e} {body} {c} {}",
            x.x, x.y, x.z, p.radius[i], p.initial_height[i], v.x, v.y, v.z, wear as u8
        )?;
    }
    Ok(())
}
