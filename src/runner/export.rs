//! `thirdbody export`: the particles of a scene as built (its packings assembled, step
//! 0) or of a run's checkpoint, as a LAMMPS data file (atom_style sphere) or an extended
//! XYZ file.

use super::cli::ExportArgs;
use crate::frame::ParticleDump;
use crate::output::{write_lammps_data, write_xyz, DumpWear};
use crate::runner::restore_checkpoint;
use crate::runner::{load_scene, PackingCache};
use crate::scene::build_scene;
use anyhow::Context;
use std::io::Write;

/// Writes the export file.
pub fn export(args: &ExportArgs) -> anyhow::Result<()> {
    let (config, dump, title) = match &args.checkpoint {
        Some(dir) => {
            let r = restore_checkpoint(dir)?;
            let title = format!(
                "`{}` at step {} (checkpoint of {})",
                r.config.name,
                r.sim.step,
                dir.display()
            );
            let dump = ParticleDump::capture(&r.sim, &r.kind);
            (r.config, dump, title)
        }
        None => {
            let (config, source) = load_scene(
                args.scene.scene.as_deref(),
                &args.scene.set,
                args.scene.seed,
            )?;
            let mut cache = PackingCache::default_location();
            let scene = build_scene(&config, &mut cache, &mut |_| {})?;
            let title = format!(
                "`{}` from {source}, seed {}, as built",
                config.name, config.seed
            );
            let dump = ParticleDump::capture(&scene.sim, &scene.kind);
            (config, dump, title)
        }
    };
    let path = &args.out;
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    let xyz = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xyz"));
    if xyz {
        // No frame, no wear window: the detached clusters (docs/wear-rule.md).
        let wear = DumpWear::Connectivity {
            min_particles: config.measurements.min_wear_particles,
        };
        write_xyz(&mut w, &dump, wear)
    } else {
        write_lammps_data(&mut w, &dump, config.particles.density, &title)
    }
    .and_then(|_| w.flush())
    .with_context(|| format!("cannot write {}", path.display()))?;
    eprintln!(
        "{} particles written to {} ({})",
        dump.particles.radius.len(),
        path.display(),
        if xyz {
            "extended XYZ"
        } else {
            "LAMMPS data, atom_style sphere"
        }
    );
    Ok(())
}
