//! The study subcommands, `bench` and `video` among them: the command line's arguments
//! as the studies' options ([`crate::study`]), and the viewers of a sweep member run in
//! this process.

use super::cli::{
    AnalyzeArgs, BenchArgs, CalibrateArgs, CalibrateTest, ReportArgs, SweepArgs, TradeoffArgs,
    VideoArgs,
};
use super::terminal_progress::TerminalProgress;
use crate::config::StrainTest;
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
    #[cfg(feature = "rerun")]
    {
        let viewer = super::viewer::ViewerArgs::default();
        study::sweep(&args.into(), command_line, &mut |config, dir, cell, say| {
            super::viewer::start_sinks(&viewer, config, dir, cell, say)
        })
    }
    #[cfg(not(feature = "rerun"))]
    study::sweep(&args.into(), command_line, &mut |_, _, _, _| Ok(Vec::new()))
}

/// `thirdbody tradeoff`.
pub fn tradeoff(args: &TradeoffArgs, command_line: &str) -> anyhow::Result<()> {
    study::tradeoff(&args.into(), command_line)
}

/// `thirdbody report`.
pub fn report(args: &ReportArgs) -> anyhow::Result<()> {
    study::report(&args.into())
}

/// `thirdbody analyze`.
pub fn analyze(args: &AnalyzeArgs) -> anyhow::Result<()> {
    study::analyze(&args.into()).map(|_| ())
}

/// `thirdbody bench` (and `bench --scaling`).
pub fn bench(args: &BenchArgs) -> anyhow::Result<()> {
    study::bench(&args.into())
}

/// `thirdbody video RUN_DIR`.
pub fn video(args: &VideoArgs) -> anyhow::Result<()> {
    let video = study::video_from_dumps(&args.into(), &TerminalProgress::new(args.quiet))?;
    if !args.quiet {
        eprintln!("{video}");
    }
    Ok(())
}
