//! The viewer flags of `run` (Rerun's own `--spawn`, `--connect`, `--save`, `--stdout`,
//! plus `--headless` and `--no-blueprint`) and the choice of destinations.
//!
//! The flags are Rerun's (`rerun::clap::RerunArgs`, flattened as its examples do),
//! but read here so that they combine: a live view and a file at once, and a default
//! that depends on the machine (spawn the viewer when one can be shown, else record a
//! file and say how to open it).

use crate::config::SceneConfig;
use crate::output::rerun::{Destination, RecordingOptions};
use crate::output::{timestamp, FrameSink, RunDir, ViewSettings};
use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use glam::DVec3;
use std::path::{Path, PathBuf};

/// File name of the default recording in the run folder.
pub const DEFAULT_RECORDING: &str = "recording.rrd";

/// How to get the viewer.
pub const INSTALL_HINT: &str = "pip install rerun-sdk==0.36.3";

const HEADING: &str = "Viewer (Rerun)";

/// The flags of Rerun's `RerunArgs` that apply here (`--serve` and its server
/// options need the web viewer, which is not built).
const RERUN_FLAGS: [&str; 4] = ["spawn", "connect", "save", "stdout"];

/// Viewer flags, as given on the command line.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ViewerArgs {
    /// `--spawn` was given.
    pub spawn: bool,
    /// `--connect [URL]`: Some(None) without a URL.
    pub connect: Option<Option<String>>,
    /// `--save FILE.rrd`.
    pub save: Option<PathBuf>,
    /// `--stdout`.
    pub stdout: bool,
    /// `--headless`: no viewer and no recording.
    pub headless: bool,
    /// `--no-blueprint`: let the viewer choose the layout.
    pub no_blueprint: bool,
}

impl FromArgMatches for ViewerArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut args = ViewerArgs::default();
        args.update_from_arg_matches(m)?;
        Ok(args)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        let given = |id: &str| m.value_source(id) == Some(ValueSource::CommandLine);
        self.spawn = given("spawn");
        self.connect = given("connect").then(|| m.get_one::<String>("connect").cloned());
        self.save = m.get_one::<PathBuf>("save").cloned();
        self.stdout = given("stdout");
        self.headless = m.get_flag("headless");
        self.no_blueprint = m.get_flag("no_blueprint");
        Ok(())
    }
}

impl Args for ViewerArgs {
    fn augment_args(cmd: Command) -> Command {
        // Rerun's arguments, without the command-level attributes of `RerunArgs`
        // (its name, version and about would replace ours).
        let rerun = rerun::clap::RerunArgs::augment_args(Command::new("rerun"));
        let mut cmd = cmd;
        for arg in rerun
            .get_arguments()
            .filter(|a| RERUN_FLAGS.contains(&a.get_id().as_str()))
        {
            let mut arg = arg.clone().help_heading(HEADING);
            if arg.get_id() == "spawn" {
                arg = arg.default_value(None::<&'static str>).help(
                    "Spawn the Rerun viewer (`rerun` on PATH) and stream to it live \
                     [default when a viewer can be shown; else the run records \
                     recording.rrd in its folder]",
                );
            }
            if arg.get_id() == "save" {
                arg = arg.help(
                    "Record every frame to an .rrd file (combines with --spawn or --connect)",
                );
            }
            cmd = cmd.arg(arg);
        }
        cmd.arg(
            Arg::new("headless")
                .long("headless")
                .action(ArgAction::SetTrue)
                .conflicts_with_all(RERUN_FLAGS)
                .help_heading(HEADING)
                .help("No viewer and no recording (the CSV outputs only)"),
        )
        .arg(
            Arg::new("no_blueprint")
                .long("no-blueprint")
                .action(ArgAction::SetTrue)
                .help_heading(HEADING)
                .help("Do not send the layout; the viewer arranges the views itself"),
        )
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

/// What the machine offers for a live view.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ViewerAvailability {
    /// The `rerun` executable found on PATH.
    pub executable: Option<PathBuf>,
    /// A display to open a window on (Linux: `DISPLAY` or `WAYLAND_DISPLAY`).
    pub display: bool,
}

impl ViewerAvailability {
    /// Looks at PATH and the environment.
    pub fn detect() -> Self {
        let executable = std::env::var_os("PATH").and_then(|paths| {
            std::env::split_paths(&paths)
                .map(|d| d.join(if cfg!(windows) { "rerun.exe" } else { "rerun" }))
                .find(|p| p.is_file())
        });
        let display = !cfg!(target_os = "linux")
            || ["DISPLAY", "WAYLAND_DISPLAY"]
                .iter()
                .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()));
        ViewerAvailability {
            executable,
            display,
        }
    }
}

/// The destinations the flags ask for, and what to tell the user about them.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Plan {
    /// Where the recording goes (empty: headless).
    pub destinations: Vec<Destination>,
    /// Lines to print before the run.
    pub notes: Vec<String>,
}

/// Chooses the destinations: the flags given, or the default (spawn the viewer when
/// it is on PATH and a display is there, else record `recording.rrd` in `run_dir`).
pub fn plan(
    args: &ViewerArgs,
    run_dir: &Path,
    machine: &ViewerAvailability,
) -> anyhow::Result<Plan> {
    let mut plan = Plan::default();
    if args.headless {
        return Ok(plan);
    }
    plan.destinations = flag_destinations(args, machine)?;
    if plan.destinations.is_empty() {
        default_destination(&mut plan, run_dir, machine);
    }
    Ok(plan)
}

/// The destinations the flags name (`--spawn`, `--connect`, `--save`, `--stdout`).
fn flag_destinations(
    args: &ViewerArgs,
    machine: &ViewerAvailability,
) -> anyhow::Result<Vec<Destination>> {
    let mut destinations = Vec::new();
    if args.spawn && args.connect.is_some() {
        anyhow::bail!("give --spawn or --connect, not both (one live viewer per run)");
    }
    if args.spawn {
        if machine.executable.is_none() {
            anyhow::bail!(
                "--spawn: no `rerun` viewer on PATH; install it with `{INSTALL_HINT}`, \
                 or record with --save FILE.rrd"
            );
        }
        destinations.push(Destination::Spawn);
    }
    if let Some(url) = &args.connect {
        let url = url
            .clone()
            .unwrap_or_else(|| rerun::DEFAULT_CONNECT_URL.to_string());
        destinations.push(Destination::Connect(url));
    }
    if let Some(path) = &args.save {
        destinations.push(Destination::File(path.clone()));
    }
    if args.stdout {
        destinations.push(Destination::Stdout);
    }
    Ok(destinations)
}

/// No flag: spawn the viewer when it is on PATH and a display is there, else record
/// to the run folder, with notes saying why and how to open the recording.
fn default_destination(plan: &mut Plan, run_dir: &Path, machine: &ViewerAvailability) {
    match (&machine.executable, machine.display) {
        (Some(exe), true) => {
            plan.notes.push(format!(
                "viewer: spawning {} (--headless for none, --save FILE.rrd to record)",
                exe.display()
            ));
            plan.destinations.push(Destination::Spawn);
        }
        (exe, _) => {
            let path = default_recording_path(run_dir);
            let why = if exe.is_some() {
                "no display to show the Rerun viewer on"
            } else {
                "no Rerun viewer (`rerun`) on PATH"
            };
            plan.notes
                .push(format!("viewer: {why}; recording to {}", path.display()));
            plan.notes
                .push(format!("  open it with: rerun {}", path.display()));
            if exe.is_none() {
                plan.notes
                    .push(format!("  install the viewer with: {INSTALL_HINT}"));
            }
            plan.destinations.push(Destination::File(path));
        }
    }
}

/// `recording.rrd` in `run_dir`, or, when it exists (a resumed run), the first free
/// `recording-2.rrd`, `recording-3.rrd`, …: a resumed run never overwrites the frames
/// recorded before the interruption.
fn default_recording_path(run_dir: &Path) -> PathBuf {
    let first = run_dir.join(DEFAULT_RECORDING);
    if !first.exists() {
        return first;
    }
    (2..)
        .map(|k| run_dir.join(format!("recording-{k}.rrd")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

/// Starts one sink per destination of the plan (messages through `say`); the
/// recorder feeds them.
pub fn start_sinks(
    args: &ViewerArgs,
    config: &SceneConfig,
    dir: &RunDir,
    cell: (DVec3, DVec3),
    say: &dyn Fn(String),
) -> anyhow::Result<Vec<FrameSink>> {
    let plan = plan(args, &dir.path, &ViewerAvailability::detect())?;
    for note in &plan.notes {
        say(note.clone());
    }
    let run_name = dir
        .path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| config.name.clone());
    let options = RecordingOptions {
        recording_id: format!("{run_name}-{}", timestamp()),
        recording_name: run_name,
        blueprint: !args.no_blueprint,
        view: ViewSettings::from(&config.output),
    };
    plan.destinations
        .iter()
        .map(|d| crate::output::rerun::start(d, &options, cell))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_resumed_run_records_beside_the_earlier_recording() {
        let dir = std::env::temp_dir().join(format!("thirdbody-viewer-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        assert_eq!(default_recording_path(&dir), dir.join("recording.rrd"));
        std::fs::write(dir.join("recording.rrd"), b"x").unwrap();
        assert_eq!(default_recording_path(&dir), dir.join("recording-2.rrd"));
        std::fs::write(dir.join("recording-2.rrd"), b"x").unwrap();
        assert_eq!(default_recording_path(&dir), dir.join("recording-3.rrd"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    fn machine(exe: bool, display: bool) -> ViewerAvailability {
        ViewerAvailability {
            executable: exe.then(|| PathBuf::from("/usr/bin/rerun")),
            display,
        }
    }

    fn parse(args: &[&str]) -> ViewerArgs {
        let cmd = ViewerArgs::augment_args(Command::new("t"));
        let m = cmd
            .try_get_matches_from(std::iter::once("t").chain(args.iter().copied()))
            .unwrap_or_else(|e| panic!("{e}"));
        ViewerArgs::from_arg_matches(&m).unwrap()
    }

    #[test]
    fn flags_are_read_as_given() {
        assert_eq!(parse(&[]), ViewerArgs::default());
        let a = parse(&["--spawn", "--save", "x.rrd"]);
        assert!(a.spawn && a.connect.is_none());
        assert_eq!(a.save, Some(PathBuf::from("x.rrd")));
        assert_eq!(parse(&["--connect"]).connect, Some(None));
        assert_eq!(
            parse(&["--connect", "rerun+http://127.0.0.1:9877/proxy"]).connect,
            Some(Some("rerun+http://127.0.0.1:9877/proxy".into()))
        );
        assert!(parse(&["--headless", "--no-blueprint"]).no_blueprint);
        let cmd = ViewerArgs::augment_args(Command::new("t"));
        assert!(cmd
            .try_get_matches_from(["t", "--headless", "--save", "x.rrd"])
            .is_err());
    }

    #[test]
    fn the_default_spawns_only_when_a_viewer_can_be_shown() {
        let dir = Path::new("runs/r");
        let p = plan(&ViewerArgs::default(), dir, &machine(true, true)).unwrap();
        assert_eq!(p.destinations, [Destination::Spawn]);
        for m in [machine(false, true), machine(true, false)] {
            let p = plan(&ViewerArgs::default(), dir, &m).unwrap();
            assert_eq!(
                p.destinations,
                [Destination::File(dir.join("recording.rrd"))]
            );
            assert!(p
                .notes
                .iter()
                .any(|n| n.contains("rerun runs/r/recording.rrd")));
        }
        let p = plan(&ViewerArgs::default(), dir, &machine(false, true)).unwrap();
        assert!(p.notes.iter().any(|n| n.contains(INSTALL_HINT)));
    }

    #[test]
    fn live_and_file_combine_and_headless_has_none() {
        let dir = Path::new("r");
        let args = ViewerArgs {
            connect: Some(None),
            save: Some("a.rrd".into()),
            ..Default::default()
        };
        let p = plan(&args, dir, &machine(false, false)).unwrap();
        assert_eq!(
            p.destinations,
            [
                Destination::Connect(rerun::DEFAULT_CONNECT_URL.into()),
                Destination::File("a.rrd".into())
            ]
        );
        let headless = ViewerArgs {
            headless: true,
            ..Default::default()
        };
        assert!(plan(&headless, dir, &machine(true, true))
            .unwrap()
            .destinations
            .is_empty());
        let spawn = ViewerArgs {
            spawn: true,
            ..Default::default()
        };
        let err = plan(&spawn, dir, &machine(false, true))
            .unwrap_err()
            .to_string();
        assert!(err.contains(INSTALL_HINT), "{err}");
    }
}
