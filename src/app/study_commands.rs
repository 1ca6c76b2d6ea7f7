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

/// `thirdbody calibrate tension|shear|junction`.
pub fn calibrate(args: &CalibrateArgs, command_line: &str) -> anyhow::Result<()> {
    match &args.test {
        CalibrateTest::Tension(a) => {
            study::material_test(&a.into(), StrainTest::Tension, command_line)
        }
        CalibrateTest::Shear(a) => study::material_test(&a.into(), StrainTest::Shear, command_line),
        CalibrateTest::Junction(a) => study::junction_sweep(&a.into(), command_line).map(|_| ()),
    }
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
    let analysis = study::analyze(&args.into())?;
    println!("{}", analysis.json);
    eprintln!("written to {}", analysis.out.display());
    Ok(())
}

/// `thirdbody bench` (and `bench --scaling`).
pub fn bench(args: &BenchArgs) -> anyhow::Result<()> {
    println!("{}", study::bench(&args.into())?);
    Ok(())
}

/// `thirdbody video RUN_DIR`.
pub fn video(args: &VideoArgs) -> anyhow::Result<()> {
    let video = study::video_from_dumps(&args.into(), &TerminalProgress::new(args.quiet))?;
    if !args.quiet {
        eprintln!("{video}");
    }
    Ok(())
}
