//! Reading the extended XYZ particle dumps back (for `thirdbody video`): the header's
//! cell, origin, step and time, and the columns named by its `Properties=`, so a dump
//! with extra or reordered columns still reads.

use crate::frame::FrameParticles;
use crate::sim::FREE;
use glam::DVec3;
use thiserror::Error;

/// A dump that cannot be read: the line (1-based) and what is wrong.
#[derive(Debug, Error, PartialEq, Eq)]
#[error("line {line}: {message}")]
pub struct XyzReadError {
    /// Line number, from 1.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// One dump read back.
#[derive(Debug, Clone, PartialEq)]
pub struct XyzFrame {
    /// Step number (`step=`).
    pub step: u64,
    /// Simulated time (`Time=`) [L/√(E/ρ)].
    pub time: f64,
    /// Cell lengths (`Lattice=` diagonal) \[L\]; y is the current height H.
    pub lengths: DVec3,
    /// Lower corner (`Origin=`) \[L\]; y is the bottom of the system.
    pub origin: DVec3,
    /// Particles in id order (velocities zero when the dump has no `velo`).
    pub particles: FrameParticles,
    /// Ids of the particles in wear particles (`wear` = 1), ascending.
    pub wear_particles: Vec<u32>,
}

fn err(line: usize, message: impl Into<String>) -> XyzReadError {
    XyzReadError {
        line,
        message: message.into(),
    }
}

/// `key=value` pairs of the comment line; values may be double-quoted.
fn header_pairs(line: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = line.trim();
    while let Some(eq) = rest.find('=') {
        let key = rest[..eq].trim().to_string();
        let after = &rest[eq + 1..];
        let (value, next) = if let Some(quoted) = after.strip_prefix('"') {
            match quoted.find('"') {
                Some(end) => (&quoted[..end], &quoted[end + 1..]),
                None => (quoted, ""),
            }
        } else {
            match after.find(char::is_whitespace) {
                Some(end) => (&after[..end], &after[end..]),
                None => (after, ""),
            }
        };
        out.push((key, value.to_string()));
        rest = next.trim_start();
    }
    out
}

fn numbers(value: &str, line: usize, key: &str) -> Result<Vec<f64>, XyzReadError> {
    value
        .split_whitespace()
        .map(|t| {
            t.parse::<f64>()
                .map_err(|_| err(line, format!("{key}: `{t}` is not a number")))
        })
        .collect()
}

/// Column offset and count of each property.
fn columns(properties: &str) -> Result<Vec<(String, usize, usize)>, XyzReadError> {
    let parts: Vec<&str> = properties.split(':').collect();
    if !parts.len().is_multiple_of(3) {
        return Err(err(
            2,
            format!("Properties=`{properties}` is not name:type:count triplets"),
        ));
    }
    let mut out = Vec::new();
    let mut offset: usize = 0;
    for t in parts.chunks(3) {
        let count: usize = t[2]
            .parse()
            .map_err(|_| err(2, format!("Properties: count `{}` of `{}`", t[2], t[0])))?;
        out.push((t[0].to_string(), offset, count));
        offset = offset
            .checked_add(count)
            .ok_or_else(|| err(2, format!("Properties: count `{}` of `{}`", t[2], t[0])))?;
    }
    Ok(out)
}

/// Parses one dump.
pub fn read_xyz(text: &str) -> Result<XyzFrame, XyzReadError> {
    let mut lines = text.lines();
    let n: usize = lines
        .next()
        .and_then(|l| l.trim().parse().ok())
        .ok_or_else(|| err(1, "the first line is not a particle count"))?;
    // Checked before the arrays are allocated: one line per particle after two.
    let lines_left = text.lines().count().saturating_sub(2);
    if n > lines_left {
        return Err(err(
            lines_left + 3,
            format!("the file ends after {lines_left} of {n} particles"),
        ));
    }
    let header = header_pairs(lines.next().ok_or_else(|| err(2, "no comment line"))?);
    let get = |k: &str| {
        header
            .iter()
            .find(|(key, _)| key.eq_ignore_ascii_case(k))
            .map(|(_, v)| v.as_str())
    };
    let lattice = numbers(
        get("Lattice").ok_or_else(|| err(2, "no Lattice="))?,
        2,
        "Lattice",
    )?;
    if lattice.len() != 9 {
        return Err(err(2, "Lattice= needs 9 numbers"));
    }
    let origin = match get("Origin") {
        Some(v) => numbers(v, 2, "Origin")?,
        None => vec![0.0; 3],
    };
    if origin.len() != 3 {
        return Err(err(2, "Origin= needs 3 numbers"));
    }
    let step = get("step").and_then(|s| s.parse().ok()).unwrap_or(0);
    let time = get("Time").and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let cols = columns(get("Properties").ok_or_else(|| err(2, "no Properties="))?)?;
    let col = |name: &str| cols.iter().find(|c| c.0 == name).map(|c| (c.1, c.2));
    let need = |name: &str, count: usize| match col(name) {
        Some((o, c)) if c == count => Ok(o),
        _ => Err(err(
            2,
            format!("Properties has no `{name}` column of {count}"),
        )),
    };
    let (pos, radius, height, body) = (
        need("pos", 3)?,
        need("radius", 1)?,
        need("initial_height", 1)?,
        need("body", 1)?,
    );
    let (id, velo, wear) = (
        col("id").map(|c| c.0),
        col("velo").map(|c| c.0),
        col("wear").map(|c| c.0),
    );
    // Offsets and counts add up without overflow (checked in `columns`).
    let width = cols.iter().map(|c| c.1 + c.2).max().unwrap_or(0);
    let mut p = FrameParticles {
        position: vec![DVec3::ZERO; n],
        velocity: vec![DVec3::ZERO; n],
        radius: vec![0.0; n],
        initial_height: vec![0.0; n],
        body: vec![FREE; n],
    };
    let mut seen = vec![false; n];
    let mut wear_particles = Vec::new();
    // Not sized by `width`: a Properties count is not a length to allocate.
    let mut fields: Vec<&str> = Vec::new();
    for k in 0..n {
        let line_no = k + 3;
        let line = lines
            .next()
            .ok_or_else(|| err(line_no, format!("the file ends after {k} of {n} particles")))?;
        fields.clear();
        fields.extend(line.split_whitespace());
        if fields.len() < width {
            return Err(err(
                line_no,
                format!("{} columns, Properties needs {width}", fields.len()),
            ));
        }
        let f = |c: usize| {
            fields[c]
                .parse::<f64>()
                .map_err(|_| err(line_no, format!("`{}` is not a number", fields[c])))
        };
        let i = match id {
            Some(c) => fields[c]
                .parse::<usize>()
                .ok()
                .filter(|&i| i < n)
                .ok_or_else(|| err(line_no, format!("id `{}` not in [0, {n})", fields[c])))?,
            None => k,
        };
        if std::mem::replace(&mut seen[i], true) {
            return Err(err(line_no, format!("id {i} appears twice")));
        }
        p.position[i] = DVec3::new(f(pos)?, f(pos + 1)?, f(pos + 2)?);
        if let Some(v) = velo {
            p.velocity[i] = DVec3::new(f(v)?, f(v + 1)?, f(v + 2)?);
        }
        p.radius[i] = f(radius)?;
        p.initial_height[i] = f(height)?;
        let b = f(body)?;
        p.body[i] = if b < 0.0 { FREE } else { b as u8 };
        if wear.is_some_and(|w| fields[w] == "1") {
            wear_particles.push(i as u32);
        }
    }
    wear_particles.sort_unstable();
    Ok(XyzFrame {
        step,
        time,
        lengths: DVec3::new(lattice[0], lattice[4], lattice[8]),
        origin: DVec3::new(origin[0], origin[1], origin[2]),
        particles: p,
        wear_particles,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = "2\n\
Lattice=\"1e0 0 0 0 9.9e-1 0 0 0 3e-2\" Origin=\"0e0 -1e-2 0e0\" pbc=\"T F T\" Properties=species:S:1:pos:R:3:id:I:1:radius:R:1:initial_height:R:1:velo:R:3:body:I:1:cluster:I:1:wear:I:1 Time=2.5e0 step=500 units=\"E=rho=L=1\"\n\
P 5e-1 4e-1 1e-2 1 5e-3 4.1e-1 1e-1 0 0 -1 0 1\n\
P 2e-1 0e0 1e-2 0 6e-3 0e0 0 0 0 0 1 0\n";

    #[test]
    fn a_dump_reads_back_by_its_properties() {
        let f = read_xyz(SAMPLE).unwrap();
        assert_eq!((f.step, f.time), (500, 2.5));
        assert_eq!(f.lengths, DVec3::new(1.0, 0.99, 0.03));
        assert_eq!(f.origin.y, -0.01);
        let p = &f.particles;
        assert_eq!(p.position[1], DVec3::new(0.5, 0.4, 0.01));
        assert_eq!((p.radius[0], p.initial_height[1]), (6e-3, 0.41));
        assert_eq!((p.body[0], p.body[1]), (0, FREE));
        assert_eq!(p.velocity[1].x, 0.1);
        assert_eq!(f.wear_particles, vec![1]);
    }

    #[test]
    fn what_write_xyz_writes_reads_back() {
        use crate::frame::ParticleDump;
        let particles = FrameParticles {
            position: vec![
                DVec3::new(0.1, 0.2, 0.01),
                DVec3::new(0.15, 0.2, 0.01),
                DVec3::new(0.5, 0.0, 0.02),
            ],
            velocity: vec![DVec3::new(0.1, -0.2, 0.0), DVec3::ZERO, DVec3::ZERO],
            radius: vec![0.025, 0.025, 0.01],
            initial_height: vec![0.2, 0.21, 0.0],
            body: vec![FREE, FREE, 0],
        };
        let dump = ParticleDump {
            step: 42,
            time: 0.5,
            lengths: DVec3::new(1.0, 0.9, 0.03),
            origin: DVec3::new(0.0, -0.01, 0.0),
            periodic: [true, false, true],
            particles: particles.clone(),
            pairs: vec![(0, 1)],
        };
        let mut out = Vec::new();
        let connectivity = crate::output::DumpWear::Connectivity { min_particles: 2 };
        crate::output::write_xyz(&mut out, &dump, connectivity).unwrap();
        let f = read_xyz(std::str::from_utf8(&out).unwrap()).unwrap();
        assert_eq!(
            (f.step, f.time, f.lengths, f.origin),
            (42, 0.5, dump.lengths, dump.origin)
        );
        // Written with 10 significant digits.
        for i in 0..3 {
            assert!((f.particles.position[i] - particles.position[i]).length() < 1e-9);
            assert!((f.particles.radius[i] - particles.radius[i]).abs() < 1e-11);
            assert_eq!(f.particles.initial_height[i], particles.initial_height[i]);
            assert_eq!(f.particles.body[i], particles.body[i]);
        }
        assert!((f.particles.velocity[0].y + 0.2).abs() < 1e-6);
        // The two free particles in contact are a wear particle; the body one is not.
        assert_eq!(f.wear_particles, vec![0, 1]);
        // At a frame's step, the frame's wear particles, whatever the pairs say.
        let mut out = Vec::new();
        let frame = crate::output::DumpWear::Frame {
            rule: "motion",
            members: &[1],
        };
        crate::output::write_xyz(&mut out, &dump, frame).unwrap();
        let text = std::str::from_utf8(&out).unwrap();
        assert!(text
            .lines()
            .nth(1)
            .unwrap()
            .ends_with("wear_rule=\"motion\""));
        assert_eq!(read_xyz(text).unwrap().wear_particles, vec![1]);
    }

    #[test]
    fn damaged_dumps_name_the_line() {
        let cut: String = SAMPLE.lines().take(3).collect::<Vec<_>>().join("\n");
        assert_eq!(read_xyz(&cut).unwrap_err().line, 4);
        let bad = SAMPLE.replace("5e-3", "five");
        let e = read_xyz(&bad).unwrap_err();
        assert_eq!(e.line, 3);
        assert!(e.message.contains("five"), "{e}");
        let no_radius = SAMPLE.replace("radius:R:1:", "");
        assert!(read_xyz(&no_radius).unwrap_err().message.contains("radius"));
    }
}
