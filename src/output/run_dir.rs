//! The run folder: effective configuration, metadata, and the status at the end.

use std::path::{Path, PathBuf};

/// A run's output folder.
pub struct RunDir {
    /// Its path.
    pub path: PathBuf,
}

impl RunDir {
    /// Creates `dir`, or `runs/<name>-<UTC time>` when none is given.
    pub fn create(dir: Option<&Path>, name: &str) -> std::io::Result<Self> {
        let path = match dir {
            Some(d) => d.to_path_buf(),
            None => PathBuf::from("runs").join(format!("{name}-{}", timestamp())),
        };
        std::fs::create_dir_all(&path).map_err(|e| named(&path, e))?;
        Ok(RunDir { path })
    }

    /// Path of a file in the folder.
    pub fn file(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }

    /// Writes a text file into the folder. An error names the file
    /// ("runs/…/status.json: No space left on device").
    pub fn write(&self, name: &str, text: &str) -> std::io::Result<()> {
        let path = self.file(name);
        std::fs::write(&path, text).map_err(|e| named(&path, e))
    }
}

/// `e` with the path in front ("runs/…/status.json: No space left on device").
fn named(path: &Path, e: std::io::Error) -> std::io::Error {
    std::io::Error::new(e.kind(), format!("{}: {e}", path.display()))
}

/// Current UTC time as `YYYYMMDD-HHMMSS`.
pub fn timestamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0);
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}{:02}",
        rem / 3600,
        (rem % 3600) / 60,
        rem % 60
    )
}
