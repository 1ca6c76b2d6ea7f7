//! Export of a packing (or any particle state) as a LAMMPS data file for
//! `atom_style sphere`, which LAMMPS' `read_data` and OVITO read.
//!
//! ```text
//! LAMMPS data file: thirdbody <version>, <title>; units E = rho = L = 1, atom_style sphere
//!
//! <N> atoms
//! <T> atom types
//!
//! 0 <Lx> xlo xhi
//! <ylo> <yhi> ylo yhi
//! 0 <Lz> zlo zhi
//!
//! Atoms # sphere
//!
//! <id> <type> <diameter> <density> <x> <y> <z>      (N lines, id = particle id + 1)
//!
//! Velocities
//!
//! <id> <vx> <vy> <vz> 0 0 0                          (N lines)
//! ```
//!
//! Atom types: 1 free particle, 2 + k for rigid body k (sliding system: 2 bottom rigid
//! layer, 3 top rigid layer; T = 3). On a periodic
//! axis the box is the simulation cell; on an open axis it spans the particles' extent
//! (centre ± radius), as LAMMPS requires every atom inside the box.

use crate::frame::ParticleDump;
use crate::sim::FREE;
use std::io::Write;

/// Writes `state` as a LAMMPS data file; `density` is the particles' material density
/// \[ρ\], `title` goes into the first line.
pub fn write_lammps_data(
    out: &mut impl Write,
    state: &ParticleDump,
    density: f64,
    title: &str,
) -> std::io::Result<()> {
    let p = &state.particles;
    let n = p.radius.len();
    writeln!(
        out,
        "LAMMPS data file: thirdbody {}, {title}; units E = rho = L = 1, atom_style sphere",
        env!("CARGO_PKG_VERSION")
    )?;
    writeln!(out)?;
    writeln!(out, "{n} atoms")?;
    let types = 1 + p
        .body
        .iter()
        .filter(|&&b| b != FREE)
        .map(|&b| b as usize + 1)
        .max()
        .unwrap_or(0);
    writeln!(out, "{types} atom types")?;
    writeln!(out)?;
    for (a, name) in ["x", "y", "z"].iter().enumerate() {
        let (lo, hi) = if state.periodic[a] {
            (state.origin[a], state.origin[a] + state.lengths[a])
        } else {
            let lo = (0..n)
                .map(|i| p.position[i][a] - p.radius[i])
                .fold(f64::INFINITY, f64::min);
            let hi = (0..n)
                .map(|i| p.position[i][a] + p.radius[i])
                .fold(f64::NEG_INFINITY, f64::max);
            if lo.is_finite() && hi.is_finite() {
                (lo, hi)
            } else {
                (state.origin[a], state.origin[a] + state.lengths[a])
            }
        };
        writeln!(out, "{lo:.12e} {hi:.12e} {name}lo {name}hi")?;
    }
    writeln!(out)?;
    writeln!(out, "Atoms # sphere")?;
    writeln!(out)?;
    for i in 0..n {
        let t = if p.body[i] == FREE {
            1
        } else {
            2 + p.body[i] as usize
        };
        let x = p.position[i];
        writeln!(
            out,
            "{} {t} {:.12e} {density:e} {:.12e} {:.12e} {:.12e}",
            i + 1,
            2.0 * p.radius[i],
            x.x,
            x.y,
            x.z
        )?;
    }
    writeln!(out)?;
    writeln!(out, "Velocities")?;
    writeln!(out)?;
    for i in 0..n {
        let v = p.velocity[i];
        writeln!(
            out,
            "{} {:.12e} {:.12e} {:.12e} 0 0 0",
            i + 1,
            v.x,
            v.y,
            v.z
        )?;
    }
    Ok(())
}
