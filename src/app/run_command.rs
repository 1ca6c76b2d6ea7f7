//! `thirdbody run`: the command line's options as [`RunOptions`], the viewers it asks
//! for as view sinks, then the library's [`crate::runner::run`].

use super::cli::{RunArgs, SceneArgs};
use super::terminal_progress::TerminalProgress;
use crate::runner::{set_threads, RunOptions, RunOutcome, SceneChoice};

/// The scene the command line names.
pub fn scene_choice(args: &SceneArgs) -> SceneChoice {
    SceneChoice {
        path: args.scene.clone(),
        set: args.set.clone(),
        seed: args.seed,
    }
}

/// The options of `run` as the command line gives them.
pub fn run_options(args: &RunArgs, command_line: &str) -> RunOptions {
    RunOptions {
        scene: scene_choice(&args.target.scene),
        out: args.target.out.clone(),
        distance: args.target.distance,
        steps: args.target.steps,
        checkpoint_every: args.checkpoint_every,
        resume: args.resume.clone(),
        video: args.video.clone(),
        command_line: command_line.to_string(),
    }
}

/// Runs (or resumes) the run the command line asks for, with its viewers.
pub fn run(args: &RunArgs, command_line: &str) -> anyhow::Result<RunOutcome> {
    set_threads(args.target.scene.threads)?;
    let options = run_options(args, command_line);
    let progress = TerminalProgress::new(args.quiet);
    #[cfg(feature = "rerun")]
    {
        let viewer = &args.target.viewer;
        crate::runner::run(
            &options,
            &mut |config, dir, cell, say| {
                super::viewer::start_sinks(viewer, config, dir, cell, say)
            },
            &progress,
        )
    }
    #[cfg(not(feature = "rerun"))]
    crate::runner::run(&options, &mut |_, _, _, _| Ok(Vec::new()), &progress)
}
