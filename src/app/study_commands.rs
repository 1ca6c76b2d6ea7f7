//! The study subcommands, `bench` and `video` among them: the command line's arguments
//! as the studies' options ([`crate::study`]), and the viewers of a sweep member run in
//! this process.

use super::cli::{
    AnalyzeArgs, BenchArgs, CalibrateArgs, CalibrateTest, ReportArgs, SweepArgs, TradeoffArgs,
    VideoArgs,
};
use super::terminal_progress::TerminalProgress;
use crate::config::StrainTest;
use crate::runner::Progress;
use crate::study;

/// `thirdbody calibrate tension|shear|junction`: the table or the bracket on standard
/// output (each junction test's line as it ends), the rest on standard error.
pub fn calibrate(args: &CalibrateArgs, command_line: &str) -> anyhow::Result<()> {
    match &args.test {
        CalibrateTest::Tension(a) => material_test(a, StrainTest::Tension, command_line),
        CalibrateTest::Shear(a) => material_test(a, StrainTest::Shear, command_line),
        CalibrateTest::Junction(a) => {
            let progress = TerminalProgress::new(a.quiet);
            let sweep = study::junction_sweep(&a.into(), command_line, &progress)?;
            println!("{sweep}");
            Ok(())
        }
    }
}

/// `thirdbody calibrate tension|shear`.
fn material_test(
    a: &super::cli::MaterialTestArgs,
    test: StrainTest,
    command_line: &str,
) -> anyhow::Result<()> {
    let progress = TerminalProgress::new(a.quiet);
    let result = study::material_test(&a.into(), test, command_line, &progress)?;
    println!("{result}");
    Ok(())
}

/// `thirdbody sweep`: a member run in this process (`--member K`) gets the viewers `run`
/// gives by default.
pub fn sweep(args: &SweepArgs, command_line: &str) -> anyhow::Result<()> {
    let progress = TerminalProgress::new(args.quiet);
    #[cfg(feature = "rerun")]
    let outcome = {
        let viewer = super::viewer::ViewerArgs::default();
        study::sweep(
            &args.into(),
            command_line,
            &mut |config, dir, cell, say| {
                super::viewer::start_sinks(&viewer, config, dir, cell, say)
            },
            &progress,
        )?
    };
    #[cfg(not(feature = "rerun"))]
    let outcome = study::sweep(
        &args.into(),
        command_line,
        &mut |_, _, _, _| Ok(Vec::new()),
        &progress,
    )?;
    print_sweep(&outcome, &progress);
    Ok(())
}

/// The Slurm script and the member list on standard output; a member found done on
/// standard error, and the sweep's last line as a note.
fn print_sweep(outcome: &study::SweepOutcome, progress: &TerminalProgress) {
    match outcome {
        study::SweepOutcome::SlurmScript(script) => print!("{script}"),
        study::SweepOutcome::Members(members) => {
            for m in members {
                println!("{m}");
            }
        }
        study::SweepOutcome::AlreadyDone(m) => {
            eprintln!("member {} `{}`: already done", m.index, m.label)
        }
        study::SweepOutcome::MemberRan { .. } => {}
        study::SweepOutcome::Ran(run) => progress.note(&run.to_string()),
    }
}

/// `thirdbody tradeoff`: the variants' lines on standard error unless quiet; the
/// redrawn charts of `--replot`, one path a line, on standard error always.
pub fn tradeoff(args: &TradeoffArgs, command_line: &str) -> anyhow::Result<()> {
    let progress = TerminalProgress::new(args.quiet);
    let t = study::tradeoff(&args.into(), command_line, &progress)?;
    if t.replotted {
        for chart in &t.charts {
            eprintln!("{}", chart.display());
        }
    } else {
        progress.note(&t.to_string());
    }
    Ok(())
}

/// `thirdbody report`: the table as Markdown on standard output, what was written on
/// standard error.
pub fn report(args: &ReportArgs) -> anyhow::Result<()> {
    let report = study::report(&args.into())?;
    print!("{}", report.markdown);
    eprintln!("{report}");
    Ok(())
}

/// `thirdbody analyze`.
pub fn analyze(args: &AnalyzeArgs) -> anyhow::Result<()> {
    let analysis = study::analyze(&args.into())?;
    println!("{}", analysis.json);
    eprintln!("written to {}", analysis.out.display());
    Ok(())
}

/// `thirdbody bench` (and `bench --scaling`).
pub fn bench(args: &BenchArgs) -> anyhow::Result<()> {
    println!(
        "{}",
        study::bench(&args.into(), &TerminalProgress::new(false))?
    );
    Ok(())
}

/// `thirdbody video RUN_DIR`.
pub fn video(args: &VideoArgs) -> anyhow::Result<()> {
    let progress = TerminalProgress::new(args.quiet);
    let video = study::video_from_dumps(&args.into(), &progress)?;
    progress.note(&video.to_string());
    Ok(())
}
