//! Particle dumps in the extended XYZ format, which OVITO reads with every column mapped
//! (`pos`, `velo`, `radius` and `id` are its standard names) and ParaView's XYZ reader
//! reads for the positions. One file per dump, `dumps/frame_<step>.xyz` (zero-padded),
//! so both programs load the series as a time sequence.
//!
//! Line 1: the particle count. Line 2:
//! `Lattice="Lx 0 0 0 H 0 0 0 Lz" Origin="0 y0 0" pbc="T F T" Properties=<XYZ_PROPERTIES>
//! Time=<t> step=<n> units="E=rho=L=1" wear_rule=<rule>`. Then one line per particle, in
//! id order, with the columns of [`XYZ_COLUMNS`].
//!
//! The `wear` column: a dump taken at a frame's step carries that frame's wear
//! particles by the run's rule (`wear_rule="motion"` or `"connectivity"`); a dump at any
//! other step has no wear window to judge motion by and carries the detached clusters
//! (`wear_rule="connectivity"`), as does `thirdbody export`.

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
    ("wear", "1 for a particle of a wear particle, by the rule named in the header's wear_rule"),
];

/// The `Properties=` value matching [`XYZ_COLUMNS`].
pub const XYZ_PROPERTIES: &str =
    "species:S:1:pos:R:3:id:I:1:radius:R:1:initial_height:R:1:velo:R:3:body:I:1:cluster:I:1:wear:I:1";

/// File name of the dump of `step`.
pub fn dump_file_name(step: u64) -> String {
    format!("frame_{step:010}.xyz")
}

/// Which particles a dump flags as wear particles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DumpWear<'a> {
    /// The wear particles of the frame taken at the dump's step: their members
    /// (ascending ids) and the rule that found them (its scene-file name).
    Frame {
        /// `measurements.wear_rule` of the run.
        rule: &'a str,
        /// Ids of the wear particles' members, ascending.
        members: &'a [u32],
    },
    /// No frame at this step: detached clusters of at least `min_particles`.
    Connectivity {
        /// Smallest detached cluster counted.
        min_particles: u32,
    },
}

/// Writes one dump, its `wear` column as `wear` says.
pub fn write_xyz(out: &mut impl Write, dump: &ParticleDump, wear: DumpWear) -> std::io::Result<()> {
    let p = &dump.particles;
    let n = p.radius.len();
    let clusters = find_clusters(n, &dump.pairs, &p.body_tags(), &p.radius);
    let (rule, flags) = match wear {
        DumpWear::Frame { rule, members } => {
            let mut flags = vec![false; n];
            for &i in members.iter().filter(|&&i| (i as usize) < n) {
                flags[i as usize] = true;
            }
            (rule, flags)
        }
        DumpWear::Connectivity { min_particles } => (
            "connectivity",
            clusters
                .cluster_of
                .iter()
                .map(|&c| {
                    let cl = &clusters.clusters[c as usize];
                    cl.is_wear_particle() && cl.particles >= min_particles
                })
                .collect(),
        ),
    };
    let l = dump.lengths;
    let o = dump.origin;
    let flag = |b: bool| if b { "T" } else { "F" };
    writeln!(out, "{n}")?;
    writeln!(
        out,
        "Lattice=\"{:e} 0 0 0 {:e} 0 0 0 {:e}\" Origin=\"{:e} {:e} {:e}\" pbc=\"{} {} {}\" Properties={XYZ_PROPERTIES} Time={:e} step={} units=\"E=rho=L=1\" wear_rule=\"{rule}\"",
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
    for (i, &wear) in flags.iter().enumerate() {
        let x = p.position[i];
        let v = p.velocity[i];
        let body: i32 = if p.body[i] == FREE {
            -1
        } else {
            p.body[i] as i32
        };
        let c = clusters.cluster_of[i];
        writeln!(
            out,
            "P {:.9e} {:.9e} {:.9e} {i} {:.9e} {:.9e} {:.6e} {:.6e} {:.6e} {body} {c} {}",
            x.x, x.y, x.z, p.radius[i], p.initial_height[i], v.x, v.y, v.z, wear as u8
        )?;
    }
    Ok(())
}
