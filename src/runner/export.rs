//! `thirdbody export`: the particles of a scene as built (its packings assembled, step
//! 0) or of a run's checkpoint, as a LAMMPS data file (atom_style sphere) or an extended
//! XYZ file.

use super::options::ExportOptions;
use super::{build_cached, load_scene, restore_checkpoint, Progress};
use crate::config::SceneConfig;
use crate::frame::ParticleDump;
use crate::output::{write_lammps_data, write_xyz, DumpWear};
use anyhow::Context;
use std::io::Write;
use std::path::Path;

/// What `export` wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    /// Particles written.
    pub particles: usize,
    /// The file written.
    pub path: std::path::PathBuf,
    /// Extended XYZ (the file ends in `.xyz`), else a LAMMPS data file.
    pub xyz: bool,
}

impl std::fmt::Display for Exported {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} particles written to {} ({})",
            self.particles,
            self.path.display(),
            if self.xyz {
                "extended XYZ"
            } else {
                "LAMMPS data, atom_style sphere"
            }
        )
    }
}

/// Writes the export file and says what it holds; the packing cache's warnings go to
/// `progress`.
pub fn export_particles(
    options: &ExportOptions,
    progress: &dyn Progress,
) -> anyhow::Result<Exported> {
    let (config, dump, title) = exported_state(options, progress)?;
    let path = &options.out;
    let xyz = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("xyz"));
    write_export(path, xyz, &dump, &config, &title)?;
    Ok(Exported {
        particles: dump.particles.radius.len(),
        path: path.clone(),
        xyz,
    })
}

/// The particles to export, their scene and the data file's title: the checkpoint's
/// state, or the scene as built.
fn exported_state(
    options: &ExportOptions,
    progress: &dyn Progress,
) -> anyhow::Result<(SceneConfig, ParticleDump, String)> {
    match &options.checkpoint {
        Some(dir) => {
            let r = restore_checkpoint(dir)?;
            let title = format!(
                "`{}` at step {} (checkpoint of {})",
                r.config.name,
                r.sim.step,
                dir.display()
            );
            let dump = ParticleDump::capture(&r.sim, &r.kind);
            Ok((r.config, dump, title))
        }
        None => {
            let scene = &options.scene;
            let (config, source) = load_scene(scene.path.as_deref(), &scene.set, scene.seed)?;
            let (built, _) = build_cached(&config, &mut |_| {}, progress)?;
            let title = format!(
                "`{}` from {source}, seed {}, as built",
                config.name, config.seed
            );
            let dump = ParticleDump::capture(&built.sim, &built.kind);
            Ok((config, dump, title))
        }
    }
}

/// Writes the extended XYZ file (`xyz`) or the LAMMPS data file.
fn write_export(
    path: &Path,
    xyz: bool,
    dump: &ParticleDump,
    config: &SceneConfig,
    title: &str,
) -> anyhow::Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    if xyz {
        // No frame, no wear window: the detached clusters (docs/wear-rule.md).
        let wear = DumpWear::Connectivity {
            min_particles: config.measurements.min_wear_particles,
        };
        write_xyz(&mut w, dump, wear)
    } else {
        write_lammps_data(&mut w, dump, config.particles.density, title)
    }
    .and_then(|_| w.flush())
    .with_context(|| format!("cannot write {}", path.display()))
}
