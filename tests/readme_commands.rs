//! Every command in the README's `sh` code blocks runs, in a short form (the tiny box of
//! `common::TINY` and a few steps), in the order the README gives them, in one scratch
//! folder: so the README cannot drift from the command line. A command whose comment
//! says `needs a display` or `long-running` is checked against its subcommand's `--help`
//! instead (every flag it uses must be there). The README's example error message is
//! the one the command line prints.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// One command line of a README code block.
#[derive(Debug)]
struct ReadmeCommand {
    /// The line as written, without its comment.
    line: String,
    /// Its words (single quotes group words).
    words: Vec<String>,
    /// Its comment says it needs a display or is long-running: `--help` only.
    help_only: bool,
}

fn repo() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn readme() -> String {
    std::fs::read_to_string(repo().join("README.md")).expect("README.md")
}

/// The command lines of every ```sh block, in order.
fn readme_commands(text: &str) -> Vec<ReadmeCommand> {
    let mut out = Vec::new();
    let mut in_sh = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("```") {
            in_sh = !in_sh && t.trim() == "```sh";
            continue;
        }
        if !in_sh || t.trim().is_empty() {
            continue;
        }
        let (command, comment) = match t.find(" #") {
            Some(i) => (&t[..i], &t[i + 2..]),
            None => (t, ""),
        };
        out.push(ReadmeCommand {
            line: command.trim().to_string(),
            words: split_words(command),
            help_only: comment.contains("needs a display") || comment.contains("long-running"),
        });
    }
    out
}

/// Splits on whitespace, keeping '…' together (quotes removed).
fn split_words(s: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    for c in s.chars() {
        match c {
            '\'' => quoted = !quoted,
            c if c.is_whitespace() && !quoted => {
                if !cur.is_empty() {
                    words.push(std::mem::take(&mut cur));
                }
            }
            c => cur.push(c),
        }
    }
    if !cur.is_empty() {
        words.push(cur);
    }
    words
}

use common::SUBCOMMANDS;

/// thirdbody's arguments for a README line: `thirdbody …` or `cargo run --release [-- …]`.
fn thirdbody_args(words: &[String]) -> Option<Vec<String>> {
    match words.first().map(String::as_str) {
        Some("thirdbody") => Some(words[1..].to_vec()),
        Some("cargo") if words.get(1).map(String::as_str) == Some("run") => {
            let rest = match words.iter().position(|w| w == "--") {
                Some(i) => words[i + 1..].to_vec(),
                None => Vec::new(),
            };
            Some(rest)
        }
        _ => None,
    }
}

/// Removes `flag VALUE` pairs.
fn without(args: &[String], flags: &[&str]) -> Vec<String> {
    let mut out = Vec::new();
    let mut skip = false;
    for a in args {
        if skip {
            skip = false;
        } else if flags.contains(&a.as_str()) {
            skip = true;
        } else {
            out.push(a.clone());
        }
    }
    out
}

fn strings(s: &[&str]) -> Vec<String> {
    s.iter().map(|s| s.to_string()).collect()
}

/// The short form of thirdbody's arguments: a tiny box and a few steps.
fn short_form(args: &[String]) -> Vec<String> {
    let sub = args
        .first()
        .filter(|a| SUBCOMMANDS.contains(&a.as_str()))
        .map(String::as_str)
        .unwrap_or("run");
    let mut out = without(args, &["--distance", "--steps"]);
    match sub {
        "run" => {
            out.extend(strings(&common::TINY));
            out.extend(strings(&["--steps", "60"]));
        }
        "bench" => {
            out.extend(strings(&common::TINY));
            out.extend(strings(&["--steps", "20"]));
        }
        "sweep" => {
            out.extend(strings(&common::TINY));
            out.extend(strings(&["--set", "run={ steps = 60 }", "-q"]));
        }
        "check" | "report" => {}
        other => panic!(
            "tests/readme_commands.rs has no short form for `thirdbody {other}`: add one (or mark \
             the README line `needs a display` or `long-running`)"
        ),
    }
    out
}

/// `thirdbody`, run in `dir`, without a display (a run then records its `.rrd`).
fn thirdbody_in(dir: &Path, args: &[String]) -> std::process::Output {
    let mut c = common::thirdbody();
    c.current_dir(dir)
        .args(args)
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY");
    c.output().expect("thirdbody starts")
}

/// The Rerun CLI; the README's `rerun FILE.rrd` lines need it (no skip here: the
/// opt-out of the viewer tests does not cover the README's commands).
fn rerun_cli() -> PathBuf {
    common::rerun_cli().expect("the README's `rerun FILE.rrd` needs the Rerun CLI")
}

/// A path of the README with `<time>` in it, found in `dir`.
fn resolve(dir: &Path, pattern: &str) -> PathBuf {
    let Some((head, tail)) = pattern.split_once("<time>") else {
        return dir.join(pattern);
    };
    let (parent, prefix) = match head.rsplit_once('/') {
        Some((p, f)) => (dir.join(p), f.to_string()),
        None => (dir.to_path_buf(), head.to_string()),
    };
    let (suffix, below) = match tail.split_once('/') {
        Some((s, b)) => (s.to_string(), Some(b.to_string())),
        None => (tail.to_string(), None),
    };
    let mut found: Vec<PathBuf> = std::fs::read_dir(&parent)
        .unwrap_or_else(|e| panic!("{}: {e}", parent.display()))
        .map(|e| e.expect("entry").path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            name.starts_with(&prefix) && name.ends_with(&suffix)
        })
        .collect();
    found.sort();
    let first = found
        .pop()
        .unwrap_or_else(|| panic!("nothing matches {pattern} in {}", dir.display()));
    match below {
        Some(b) => first.join(b),
        None => first,
    }
}

/// Every `--flag` of a command appears in its subcommand's `--help`.
fn check_against_help(dir: &Path, cmd: &ReadmeCommand, args: &[String]) {
    let sub: Vec<String> = args
        .iter()
        .take(1)
        .filter(|a| SUBCOMMANDS.contains(&a.as_str()))
        .cloned()
        .collect();
    let mut help_args = sub.clone();
    help_args.push("--help".into());
    let out = thirdbody_in(dir, &help_args);
    common::assert_success(&out);
    let help = String::from_utf8_lossy(&out.stdout);
    for flag in args.iter().filter(|a| a.starts_with("--")) {
        let name = flag.split('=').next().unwrap();
        assert!(
            help.contains(name),
            "README: `{}`: {name} is not in `thirdbody {} --help`",
            cmd.line,
            sub.join(" ")
        );
    }
}

#[test]
fn every_readme_command_runs_in_its_short_form() {
    let text = readme();
    let commands = readme_commands(&text);
    assert!(
        commands.len() >= 8,
        "only {} commands found in the README",
        commands.len()
    );
    let dir = std::env::temp_dir().join(format!("thirdbody-readme-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::os::unix::fs::symlink(repo().join("configs"), dir.join("configs")).unwrap();

    let mut ran = 0;
    for cmd in &commands {
        if let Some(args) = thirdbody_args(&cmd.words) {
            if cmd.help_only {
                eprintln!("README: `{}`: against its --help only", cmd.line);
                check_against_help(&dir, cmd, &args);
                continue;
            }
            let short = short_form(&args);
            eprintln!("README: `{}` as `thirdbody {}`", cmd.line, short.join(" "));
            let out = thirdbody_in(&dir, &short);
            assert!(
                out.status.success(),
                "README: `{}` (run as `thirdbody {}`) failed:\n{}",
                cmd.line,
                short.join(" "),
                String::from_utf8_lossy(&out.stderr)
            );
            if args.is_empty() {
                // The README: with no viewer, the default run records recording.rrd in
                // its folder and prints the command that opens it.
                let rrd = resolve(&dir, "runs/default-<time>/recording.rrd");
                assert!(rrd.is_file(), "{} missing", rrd.display());
                let said = format!(
                    "{}{}",
                    String::from_utf8_lossy(&out.stdout),
                    String::from_utf8_lossy(&out.stderr)
                );
                assert!(
                    said.contains("rerun "),
                    "the default run did not say how to open its recording:\n{said}"
                );
            }
            ran += 1;
        } else if cmd.words[0] == "cargo" && cmd.words.get(1).map(String::as_str) == Some("test") {
            // The suite itself: .ci/run must call exactly this command.
            let ci = std::fs::read_to_string(repo().join(".ci/run")).expect(".ci/run");
            assert!(
                ci.lines().any(|l| l.trim() == cmd.line),
                ".ci/run does not run `{}`",
                cmd.line
            );
        } else if cmd.words[0] == "rerun" {
            let file = resolve(&dir, &cmd.words[1]);
            let out = Command::new(rerun_cli())
                .args(["rrd", "verify"])
                .arg(&file)
                .output()
                .expect("rerun starts");
            assert!(
                out.status.success(),
                "`rerun rrd verify {}`:\n{}",
                file.display(),
                String::from_utf8_lossy(&out.stderr)
            );
            ran += 1;
        } else {
            panic!(
                "README: `{}` is neither thirdbody, cargo nor rerun: add it to this test",
                cmd.line
            );
        }
    }
    assert!(ran >= 6, "only {ran} README commands ran");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_readmes_example_error_is_what_the_command_line_prints() {
    let text = readme();
    let line = text
        .lines()
        .find(|l| l.starts_with("error: <embedded default scene>: key `material.strength` = 1.5"))
        .expect("the README's example error");
    let out = common::thirdbody()
        .args(["run", "--headless", "--set", "material.strength=1.5"])
        .output()
        .expect("thirdbody starts");
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.lines().any(|l| l.trim() == line.trim()),
        "README says\n{line}\nthe command line says\n{stderr}"
    );
}
