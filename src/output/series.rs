//! `series.csv`: one row per frame, flushed as it is written so a killed run keeps its
//! rows.

use crate::frame::Frame;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

/// Column names for a frame (sliding scenes carry the loads and the height).
pub fn series_columns(frame: &Frame) -> Vec<&'static str> {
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
    c
}

/// Values of one row, matching [`series_columns`].
pub fn series_row(frame: &Frame) -> Vec<String> {
    let mut r = vec![frame.step.to_string(), format!("{:.9e}", frame.time)];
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
            r.push(format!("{v:.9e}"));
        }
    }
    r.push(format!("{:.9e}", frame.kinetic_energy));
    r
}

/// Writes `series.csv` row by row.
pub struct SeriesWriter {
    out: BufWriter<File>,
    columns: usize,
}

impl SeriesWriter {
    /// Creates the file and writes the header.
    pub fn create(path: &Path, columns: &[&str]) -> std::io::Result<Self> {
        let mut out = BufWriter::new(File::create(path)?);
        writeln!(out, "{}", columns.join(","))?;
        out.flush()?;
        Ok(SeriesWriter {
            out,
            columns: columns.len(),
        })
    }

    /// Appends a row and flushes it to the file.
    pub fn write(&mut self, values: &[String]) -> std::io::Result<()> {
        debug_assert_eq!(values.len(), self.columns);
        writeln!(self.out, "{}", values.join(","))?;
        self.out.flush()
    }
}
