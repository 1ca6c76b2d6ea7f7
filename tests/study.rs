//! The study tools: sweeps (skip finished members, `--member`, Slurm script), the
//! report's table and figures, particle dumps and the LAMMPS data export.

mod common;
use common::thirdbody;
use std::path::Path;

fn run(cmd: &mut std::process::Command) -> String {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&out.stdout)
}

fn modified(p: &Path) -> std::time::SystemTime {
    std::fs::metadata(p).unwrap().modified().unwrap()
}

#[test]
fn sweep_runs_skips_finished_members_runs_one_member_and_reports() {
    let tmp = tempfile::tempdir().unwrap();
    let file = common::write_tiny_sweep(tmp.path());
    let out = tmp.path().join("out");
    run(thirdbody()
        .arg("sweep")
        .arg(&file)
        .args(["--jobs", "2", "--threads", "2", "--out"])
        .arg(&out));
    for m in ["p0.01", "p0.02"] {
        let s = std::fs::read_to_string(out.join(m).join("status.json")).unwrap();
        assert!(s.contains("\"completed\""), "{m}: {s}");
    }
    // A second run does no work.
    let stamp = modified(&out.join("p0.01").join("series.csv"));
    let text = run(thirdbody().arg("sweep").arg(&file).arg("--out").arg(&out));
    assert!(text.contains("2 done, 0 to run"), "{text}");
    assert_eq!(stamp, modified(&out.join("p0.01").join("series.csv")));
    // --member 1 runs only the second member.
    let single = tmp.path().join("single");
    run(thirdbody()
        .arg("sweep")
        .arg(&file)
        .args(["--member", "1", "-q", "--threads", "1", "--out"])
        .arg(&single));
    assert!(!single.join("p0.01").exists());
    assert!(single.join("p0.02").join("summary.json").exists());
    // The Slurm script: one array task per member.
    let script = run(thirdbody().arg("sweep").arg(&file).arg("--emit-slurm"));
    assert!(script.contains("#SBATCH --array=0-1"), "{script}");
    assert!(
        script.contains("--member \"$SLURM_ARRAY_TASK_ID\""),
        "{script}"
    );

    // The report: tables and non-empty figures.
    run(thirdbody().arg("report").arg(&out));
    let report = out.join("report");
    let csv = std::fs::read_to_string(report.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(csv.starts_with("member,p_n_imposed,d_star,sigma_m"));
    let md = std::fs::read_to_string(report.join("results.md")).unwrap();
    assert!(md.contains("| p0.02 |"), "{md}");
    for fig in [
        "fig4_h_tbl",
        "fig5a_rho_vs_pressure_by_dstar",
        "fig5b_rho_vs_pressure_by_strength",
        "fig_pt_vs_tau_rho",
    ] {
        for ext in ["png", "svg"] {
            let p = report.join(format!("{fig}.{ext}"));
            let len = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
            assert!(len > 1000, "{} is missing or empty", p.display());
        }
    }
    let png = std::fs::read(report.join("fig4_h_tbl.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn xyz_dump_parses_back_and_lammps_data_has_the_header_and_atoms() {
    let tmp = tempfile::tempdir().unwrap();
    let scene = ["--set", "sliding.length=0.1", "--set", "sliding.height=0.1"];
    let xyz = tmp.path().join("packing.xyz");
    let data = tmp.path().join("packing.data");
    run(thirdbody().arg("export").args(scene).arg("--out").arg(&xyz));
    run(thirdbody()
        .arg("export")
        .args(scene)
        .arg("--out")
        .arg(&data));

    let text = std::fs::read_to_string(&xyz).unwrap();
    let mut lines = text.lines();
    let n: usize = lines.next().unwrap().trim().parse().unwrap();
    let comment = lines.next().unwrap();
    assert!(
        comment.contains(thirdbody::output::XYZ_PROPERTIES),
        "{comment}"
    );
    assert!(
        comment.contains("Lattice=\"") && comment.contains("pbc=\"T F T\""),
        "{comment}"
    );
    let columns: Vec<&str> = thirdbody::output::XYZ_COLUMNS.iter().map(|c| c.0).collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split_whitespace().collect()).collect();
    assert!(n > 100);
    assert_eq!(rows.len(), n);
    let col = |name: &str| columns.iter().position(|c| *c == name).unwrap();
    let mut bodies = std::collections::BTreeSet::new();
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), columns.len());
        assert_eq!(r[col("species")], "P");
        assert_eq!(r[col("id")].parse::<usize>().unwrap(), k);
        let radius: f64 = r[col("radius")].parse().unwrap();
        assert!((0.00375..=0.00625).contains(&radius), "radius {radius}");
        let y: f64 = r[col("y")].parse().unwrap();
        let y0: f64 = r[col("initial_height")].parse().unwrap();
        assert_eq!(y, y0, "as built, every particle is at its initial height");
        for v in ["x", "z", "vx", "vy", "vz"] {
            assert!(r[col(v)].parse::<f64>().unwrap().is_finite());
        }
        bodies.insert(r[col("body")].parse::<i32>().unwrap());
        r[col("cluster")].parse::<u32>().unwrap();
        assert!(matches!(r[col("wear")], "0" | "1"));
    }
    assert_eq!(bodies.into_iter().collect::<Vec<_>>(), [-1, 0, 1]);

    let text = std::fs::read_to_string(&data).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("LAMMPS data file"), "{}", lines[0]);
    assert!(lines[0].contains("atom_style sphere"));
    assert!(lines.contains(&format!("{n} atoms").as_str()), "atom count");
    assert!(lines.contains(&"3 atom types"));
    for axis in ["xlo xhi", "ylo yhi", "zlo zhi"] {
        assert!(lines.iter().any(|l| l.ends_with(axis)), "{axis}");
    }
    let atoms = lines.iter().position(|l| *l == "Atoms # sphere").unwrap();
    let velocities = lines.iter().position(|l| *l == "Velocities").unwrap();
    let atom_rows: Vec<&&str> = lines[atoms + 1..velocities]
        .iter()
        .filter(|l| !l.is_empty())
        .collect();
    assert_eq!(atom_rows.len(), n);
    // id type diameter density x y z
    let first: Vec<&str> = atom_rows[0].split_whitespace().collect();
    assert_eq!(first.len(), 7);
    assert_eq!(first[0], "1");
    let vel_rows = lines[velocities + 1..]
        .iter()
        .filter(|l| !l.is_empty())
        .count();
    assert_eq!(vel_rows, n);
}

#[test]
fn a_run_writes_dumps_at_the_configured_interval() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("dumped");
    run(thirdbody()
        .args(["run", "--steps", "100", "-q", "--threads", "1", "--out"])
        .arg(&out)
        .args([
            "--set",
            "sliding.length=0.1",
            "--set",
            "sliding.height=0.1",
            "--set",
            "output.dump_steps=50",
        ]));
    let mut names: Vec<String> = std::fs::read_dir(out.join("dumps"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(
        names,
        [
            "frame_0000000000.xyz",
            "frame_0000000050.xyz",
            "frame_0000000100.xyz"
        ]
    );
}
