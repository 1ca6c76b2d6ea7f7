//! `series.csv`: one row per frame, flushed as it is written so a killed run keeps its
//! rows.
//!
//! The last column, `stop`, is 0 for a regular frame (a multiple of the frame interval)
//! and 1 for a stop row: the state where a run ended between two frames (`--steps` off
//! the frame grid). A stop row's loads are means from the last regular frame to the
//! stop and its measurements are those the frame would get, but it feeds nothing: no
//! later row's interval means or moving averages, no `summary.json`, no
//! `profiles.csv`, `wear_particles.csv` or `events.csv` row. A resumed run removes it
//! (the checkpoint records the file's length before it) and writes the frames the
//! uninterrupted run writes.

use crate::frame::Frame;
use crate::measure::Observation;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Columns of the measurements of sliding scenes (after the frame's own columns). The
/// wear columns follow `measurements.wear_rule`; `wear_window` is the duration of the
/// frame's wear window [L/√(E/ρ)] and `flowing_fraction` the fraction of the free
/// particles whose neighbourhood does not move rigidly over it (motion rule), both
/// empty when the frame has no window.
pub const MEASUREMENT_COLUMNS: [&str; 20] = [
    "h_tbl",
    "h_tbl_over_h",
    "h_tbl_avg",
    "tbl_lower",
    "tbl_upper",
    "rho_tbl",
    "fit",
    "fit_baseline",
    "fit_depth",
    "fit_centre",
    "fit_width",
    "fit_residual",
    "wear_particles",
    "largest_wear_particle",
    "largest_wear_diameter",
    "bodies_connected",
    "regime",
    "wear_window",
    "flowing_fraction",
    "largest_wear_span",
];

/// Column names for a frame (sliding scenes carry the loads and the height, and the
/// measurements when `measured`).
pub fn series_columns(frame: &Frame, measured: bool) -> Vec<&'static str> {
    let mut c = vec!["step", "time"];
    if frame.sliding.is_some() {
        c.extend([
            "distance",
            "height",
            "p_t_top",
            "p_t_bottom",
            "p_n",
            "p_n_bottom",
            "top_velocity_x",
        ]);
    }
    c.push("kinetic_energy");
    if frame.sliding.is_some() {
        c.push("lost_particles");
    }
    if measured && frame.sliding.is_some() {
        c.extend(MEASUREMENT_COLUMNS);
    }
    c.push("stop");
    c
}

fn num(v: f64) -> String {
    format!("{v:.9e}")
}

fn opt(v: Option<f64>) -> String {
    v.map(num).unwrap_or_default()
}

/// Values of one row, matching [`series_columns`]; empty fields for what is undefined
/// (a failed fit, no wear particle). `stop`: a stop row (module documentation).
pub fn series_row(frame: &Frame, observation: Option<&Observation>, stop: bool) -> Vec<String> {
    let mut r = vec![frame.step.to_string(), num(frame.time)];
    if let Some(s) = &frame.sliding {
        for v in [
            s.distance,
            s.height,
            s.p_t_top,
            s.p_t_bottom,
            s.p_n,
            s.p_n_bottom,
            s.top_velocity_x,
        ] {
            r.push(num(v));
        }
    }
    r.push(num(frame.kinetic_energy));
    if frame.sliding.is_some() {
        r.push(frame.lost_particles.to_string());
    }
    if let Some(o) = observation {
        r.push(num(o.h_tbl));
        r.push(num(o.tbl.thickness));
        r.push(num(o.h_tbl_avg));
        r.push(opt(o.tbl.lower));
        r.push(opt(o.tbl.upper));
        r.push(opt(o.rho_tbl));
        r.push(match &o.fit {
            Ok(_) => "ok".to_string(),
            Err(e) => format!("{e:?}"),
        });
        // Fit parameters (ρ/ρ0 and y/H units) and the rms residual.
        let g = o.fit.as_ref().ok();
        r.push(opt(g.map(|g| g.baseline)));
        r.push(opt(g.map(|g| g.depth)));
        r.push(opt(g.map(|g| g.centre)));
        r.push(opt(g.map(|g| g.width)));
        r.push(opt(g.map(|g| g.residual_rms)));
        r.push(o.raw.wear_particles.to_string());
        r.push(o.raw.largest_wear_particles.to_string());
        r.push(opt(o.raw.largest_wear_diameter));
        r.push((o.raw.bodies_connected as u8).to_string());
        r.push(o.regime.as_str().to_string());
        r.push(opt(o.raw.wear_window));
        r.push(opt(o.raw.flowing_fraction));
        r.push(opt(o.raw.largest_wear_span));
    }
    r.push(u8::from(stop).to_string());
    r
}

/// A CSV file written row by row, each row flushed. Knows its length in bytes, so a
/// checkpoint can record where the file ended and a resumed run can cut it back there.
pub struct SeriesWriter {
    out: BufWriter<File>,
    path: PathBuf,
    columns: usize,
    len: u64,
}

impl SeriesWriter {
    /// Creates the file and writes the header.
    pub fn create(path: &Path, columns: &[&str]) -> std::io::Result<Self> {
        let mut w = SeriesWriter {
            out: BufWriter::new(File::create(path)?),
            path: path.to_path_buf(),
            columns: columns.len(),
            len: 0,
        };
        w.line(&columns.join(","))?;
        w.out.flush()?;
        Ok(w)
    }

    /// Opens an existing file for appending after cutting it to its first `len` bytes
    /// (the rows written after a checkpoint are dropped: the resumed run writes them
    /// again). Fails when the file is shorter than `len`.
    pub fn resume(path: &Path, columns: usize, len: u64) -> std::io::Result<Self> {
        let file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open(path)?;
        let actual = file.metadata()?.len();
        if actual < len {
            return Err(std::io::Error::new(
                std::io::ErrorKind::UnexpectedEof,
                format!(
                    "{} has {actual} bytes, fewer than the {len} the checkpoint recorded",
                    path.display()
                ),
            ));
        }
        file.set_len(len)?;
        let mut file = file;
        std::io::Seek::seek(&mut file, std::io::SeekFrom::End(0))?;
        Ok(SeriesWriter {
            out: BufWriter::new(file),
            path: path.to_path_buf(),
            columns,
            len,
        })
    }

    /// Bytes in the file (everything written is flushed).
    pub fn len(&self) -> u64 {
        self.len
    }

    /// True when nothing was written, not even the header.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Number of columns.
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// The file written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// `e` with this file's path in front ("runs/…/series.csv: No space left on device").
    fn named(&self, e: std::io::Error) -> std::io::Error {
        std::io::Error::new(e.kind(), format!("{}: {e}", self.path.display()))
    }

    fn line(&mut self, text: &str) -> std::io::Result<()> {
        writeln!(self.out, "{text}")?;
        self.len += text.len() as u64 + 1;
        Ok(())
    }

    /// Appends a row and flushes it to the file. An error names the file.
    pub fn write(&mut self, values: &[String]) -> std::io::Result<()> {
        debug_assert_eq!(values.len(), self.columns);
        self.line(&values.join(","))
            .and_then(|_| self.out.flush())
            .map_err(|e| self.named(e))
    }

    /// Appends several rows, flushing once. An error names the file.
    pub fn write_many(&mut self, rows: &[Vec<String>]) -> std::io::Result<()> {
        let mut written = Ok(());
        for values in rows {
            written = self.line(&values.join(","));
            if written.is_err() {
                break;
            }
        }
        written
            .and_then(|_| self.out.flush())
            .map_err(|e| self.named(e))
    }
}
