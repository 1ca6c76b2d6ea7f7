//! The sweep and report studies without the command line, as a script would run them:
//! `study::sweep` lists a small sweep, runs its members in this process one by one
//! (`member`), finds them done, writes its Slurm script; `study::report` reads the
//! finished members back as typed rows, with the files and figures it wrote.

mod common;

use common::no_views;
use thirdbody::runner::{Collected, LineKind, Silent};
use thirdbody::study::{self, MemberState, ReportOptions, SweepOptions, SweepOutcome};

/// The members and their states, as `list` gives them.
fn listed(options: &SweepOptions) -> Vec<study::SweepMember> {
    let list = SweepOptions {
        list: true,
        ..options.clone()
    };
    match study::sweep(&list, "test", &mut no_views, &Silent).unwrap() {
        SweepOutcome::Members(m) => m,
        other => panic!("--list gave {other:?}"),
    }
}

#[test]
fn a_script_runs_a_sweep_member_by_member_and_reads_its_report() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let options = SweepOptions {
        file: common::write_tiny_sweep(tmp.path()),
        jobs: 1,
        out: Some(out.clone()),
        threads: Some(1),
        slurm_time: "01:00:00".into(),
        ..SweepOptions::default()
    };
    let before = listed(&options);
    let labels: Vec<&str> = before.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels, ["p0.01", "p0.02"]);
    assert!(before
        .iter()
        .all(|m| m.state == MemberState::Pending && m.run_steps == 150));
    assert!(
        before[1].to_string().starts_with("  1  p0.02 "),
        "{}",
        before[1]
    );

    // Each member in this process, as a scheduler's array task would run it.
    let said = Collected::default();
    for k in 0..2 {
        let one = SweepOptions {
            member: Some(k),
            ..options.clone()
        };
        match study::sweep(&one, "test", &mut no_views, &said).unwrap() {
            SweepOutcome::MemberRan { member, run } => {
                assert_eq!(member.index, k);
                assert_eq!((run.status.as_str(), run.steps), ("completed", 150));
                assert_eq!(run.dir, out.join(&member.label));
            }
            other => panic!("member {k} gave {other:?}"),
        }
    }
    // A member run in this process speaks through the sweep's channel: its header, its
    // packing and its last line, for each member, and no warning.
    let lines = said.lines();
    let notes = |prefix: &str| {
        lines
            .iter()
            .filter(|(kind, l)| *kind == LineKind::Note && l.starts_with(prefix))
            .count()
    };
    assert_eq!(notes("thirdbody "), 2, "{lines:?}");
    assert_eq!(notes("packing 0: "), 2, "{lines:?}");
    assert_eq!(notes("completed at step 150 of 150"), 2, "{lines:?}");
    assert!(
        lines.iter().all(|(kind, _)| *kind == LineKind::Note),
        "{lines:?}"
    );
    let said = Collected::default();
    let again = SweepOptions {
        member: Some(0),
        ..options.clone()
    };
    let outcome = study::sweep(&again, "test", &mut no_views, &said).unwrap();
    assert!(
        matches!(&outcome, SweepOutcome::AlreadyDone(m) if m.label == "p0.01"),
        "{outcome:?}"
    );
    // A member already done runs nothing and says nothing.
    assert!(said.lines().is_empty(), "{:?}", said.lines());
    assert!(listed(&options)
        .iter()
        .all(|m| m.state == MemberState::Done));
    let slurm = SweepOptions {
        emit_slurm: true,
        ..options.clone()
    };
    match study::sweep(&slurm, "test", &mut no_views, &Silent).unwrap() {
        SweepOutcome::SlurmScript(s) => {
            assert!(s.contains("#SBATCH --array=0-1"), "{s}");
            assert!(s.contains("#SBATCH --time=01:00:00"), "{s}");
        }
        other => panic!("--emit-slurm gave {other:?}"),
    }

    // The report, read as typed rows.
    let report = study::report(&ReportOptions {
        sweep_dir: out.clone(),
        out: None,
    })
    .unwrap();
    assert_eq!(report.out, out.join("report"));
    let rows: Vec<(&str, f64)> = report
        .rows
        .iter()
        .map(|r| (r.label.as_str(), r.pressure))
        .collect();
    assert_eq!(rows, [("p0.01", 0.01), ("p0.02", 0.02)]);
    for r in &report.rows {
        assert_eq!(r.status, "completed");
        assert!(r.distance > 0.0 && !r.thickness.is_empty(), "{r:?}");
        assert!(r.h_tbl.is_some_and(|h| (0.0..=1.0).contains(&h)), "{r:?}");
    }
    let md = std::fs::read_to_string(&report.tables[1]).unwrap();
    assert_eq!(md, report.markdown);
    assert!(md.contains("| p0.02 |"), "{md}");
    assert_eq!(
        std::fs::read_to_string(&report.tables[0])
            .unwrap()
            .lines()
            .count(),
        3
    );
    assert_eq!(report.figures.len(), 4);
    for stem in &report.figures {
        assert!(stem.with_extension("png").exists() && stem.with_extension("svg").exists());
    }
    assert!(report.to_string().starts_with("2 members → "), "{report}");
}
