//! On-disk cache of generated packings, keyed by every parameter that affects them.

use crate::scene::{generate_packing, Packing, PackingProgress, PackingSource, PackingSpec};
use crate::sim::BlowUp;
use std::path::PathBuf;

/// Packings cached as `<dir>/<key>.pack` (bit-exact binary with a checksum).
pub struct PackingCache {
    /// Cache folder.
    pub dir: Option<PathBuf>,
    /// Packings found in the cache / generated, for reporting.
    pub hits: usize,
    /// Packings generated.
    pub misses: usize,
    /// What went wrong with the cache without stopping the build (a corrupt file
    /// ignored, a packing that could not be saved), for the caller to show.
    pub warnings: Vec<String>,
}

impl PackingCache {
    /// The cache folder: `$THIRDBODY_CACHE`, else `$XDG_CACHE_HOME/thirdbody/packings`,
    /// else `~/.cache/thirdbody/packings`; none if no home is known.
    pub fn default_location() -> Self {
        let dir = std::env::var_os("THIRDBODY_CACHE")
            .map(PathBuf::from)
            .or_else(|| {
                std::env::var_os("XDG_CACHE_HOME")
                    .map(|d| PathBuf::from(d).join("thirdbody").join("packings"))
            })
            .or_else(|| {
                std::env::var_os("HOME").map(|h| {
                    PathBuf::from(h)
                        .join(".cache")
                        .join("thirdbody")
                        .join("packings")
                })
            });
        PackingCache {
            dir,
            hits: 0,
            misses: 0,
            warnings: Vec::new(),
        }
    }

    /// Hands the warnings gathered so far to `progress`.
    pub fn report_warnings(&mut self, progress: &dyn crate::runner::Progress) {
        for w in self.warnings.drain(..) {
            progress.warning(&w);
        }
    }

    fn path(&self, spec: &PackingSpec) -> Option<PathBuf> {
        self.dir
            .as_ref()
            .map(|d| d.join(format!("{}.pack", spec.key())))
    }
}

impl PackingSource for PackingCache {
    fn packing(
        &mut self,
        spec: &PackingSpec,
        progress: &mut dyn FnMut(PackingProgress),
    ) -> Result<Packing, BlowUp> {
        if let Some(path) = self.path(spec) {
            if let Ok(bytes) = std::fs::read(&path) {
                if let Some(p) = Packing::from_bytes(&bytes) {
                    self.hits += 1;
                    return Ok(p);
                }
                self.warnings.push(format!(
                    "warning: ignoring corrupt cached packing {}",
                    path.display()
                ));
            }
        }
        let packing = generate_packing(spec, progress)?;
        self.misses += 1;
        if let Some(path) = self.path(spec) {
            let write = || -> std::io::Result<()> {
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent)?;
                }
                // A name no other writer (process or thread) uses: the rename is atomic.
                static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
                let n = WRITES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                let tmp = path.with_extension(format!("tmp{}-{n}", std::process::id()));
                std::fs::write(&tmp, packing.to_bytes())?;
                std::fs::rename(&tmp, &path)
            };
            if let Err(e) = write() {
                self.warnings.push(format!(
                    "warning: could not cache the packing in {}: {e}",
                    path.display()
                ));
            }
        }
        Ok(packing)
    }
}
