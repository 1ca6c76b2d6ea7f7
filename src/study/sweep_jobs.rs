//! The members of a sweep run as child processes, `--jobs N` at a time: started in
//! order, reaped as they end, a progress line every 30 s, and an interruption
//! forwarded to them (they write checkpoints; the same command resumes them).

use super::options::SweepOptions;
use super::sweep_plan::{
    command_for, last_series_step, run_options, state_of, MemberState, Sweep, SweepMember,
};
use crate::output::human_duration;
use crate::runner::interrupt_flag;
use crate::runner::Progress;
use anyhow::{bail, Context};
use std::path::PathBuf;
use std::process::{Child, Stdio};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// A member's child process.
struct Running {
    index: usize,
    child: Child,
    started: Instant,
}

/// A sweep's members run as child processes: which there were, how those started
/// ended, and how long it took.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepRun {
    /// The sweep's name (its file's `name`).
    pub name: String,
    /// The sweep's output folder.
    pub out: PathBuf,
    /// Every member, as it stood when the sweep started: the done ones were not run,
    /// the failed ones skipped, the others started (unless interrupted first).
    pub members: Vec<SweepMember>,
    /// The members started, in the order they ended.
    pub ended: Vec<MemberEnd>,
    /// Interrupted: the running members wrote checkpoints and the queued ones were not
    /// started; the same command resumes them.
    pub interrupted: bool,
    /// Wall time from the first start to the last end \[s\].
    pub seconds: f64,
}

/// How a member's child process ended.
#[derive(Debug, Clone, PartialEq)]
pub struct MemberEnd {
    /// The member's index in the sweep [-].
    pub index: usize,
    /// Its label.
    pub label: String,
    /// Its exit status when it failed ("exit status: 1"); None when it exited
    /// successfully.
    pub failure: Option<String>,
    /// Where it stands after the end (done, or resumable after an interruption).
    pub state: MemberState,
    /// Its wall time \[s\].
    pub seconds: f64,
}

impl SweepRun {
    /// The members that were done before the sweep started.
    pub fn already_done(&self) -> impl Iterator<Item = &SweepMember> {
        self.members.iter().filter(|m| m.state == MemberState::Done)
    }

    /// The members skipped because they blew up in an earlier sweep.
    pub fn skipped(&self) -> impl Iterator<Item = &SweepMember> {
        self.members
            .iter()
            .filter(|m| m.state == MemberState::Failed)
    }
}

/// The sweep's last line: interrupted, or finished and how to report it.
impl std::fmt::Display for SweepRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let elapsed = human_duration(self.seconds);
        if self.interrupted {
            write!(
                f,
                "sweep interrupted after {elapsed}: members wrote checkpoints; run the same command again to resume"
            )
        } else {
            write!(
                f,
                "sweep `{}` finished in {elapsed}; tables and figures: thirdbody report {}",
                self.name,
                self.out.display()
            )
        }
    }
}

/// Runs the sweep's unfinished members (`members`: every member's state) as child
/// processes; returns when all have ended or after an interruption. Fails when a
/// member failed, unless interrupted.
pub(super) fn run_all(
    sweep: &Sweep,
    members: Vec<SweepMember>,
    args: &SweepOptions,
    progress: &dyn Progress,
) -> anyhow::Result<SweepRun> {
    let (mut jobs, failed) = Jobs::new(sweep, &members, args, progress)?;
    jobs.announce(&failed);
    let interrupted = interrupt_flag();
    jobs.t0 = Instant::now();
    jobs.last_line = Instant::now();
    jobs.run(&interrupted)?;
    let interrupted = interrupted.load(Ordering::SeqCst);
    jobs.check(interrupted)?;
    Ok(SweepRun {
        name: sweep.file.name.clone(),
        out: sweep.out.clone(),
        members,
        seconds: jobs.t0.elapsed().as_secs_f64(),
        ended: jobs.ended,
        interrupted,
    })
}

/// The state of the child processes of a sweep.
struct Jobs<'a> {
    sweep: &'a Sweep,
    progress: &'a dyn Progress,
    /// Members run at once.
    jobs: usize,
    /// Threads of each member.
    threads: usize,
    exe: PathBuf,
    /// Members to start, the next one last.
    queue: Vec<usize>,
    running: Vec<Running>,
    /// Each member's steps done [-].
    done_steps: Vec<u64>,
    /// Every member's run length [-].
    total: u64,
    /// Steps done when the sweep started [-].
    at_start: u64,
    /// The lines of the members that failed.
    errors: Vec<String>,
    /// How the members started ended.
    ended: Vec<MemberEnd>,
    t0: Instant,
    /// When the last progress line was printed.
    last_line: Instant,
}

impl<'a> Jobs<'a> {
    /// Sorts the members by state (`members`): the unfinished ones queued, the done and
    /// resumable ones' steps counted; returns the failed ones too.
    fn new(
        sweep: &'a Sweep,
        members: &[SweepMember],
        args: &SweepOptions,
        progress: &'a dyn Progress,
    ) -> anyhow::Result<(Self, Vec<usize>)> {
        let jobs = args.jobs.max(1);
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let threads = (args.threads.unwrap_or(cores) / jobs).max(1);
        let exe = std::env::current_exe().context("cannot find the thirdbody executable")?;
        let mut queue = Vec::new();
        let mut done_steps = vec![0u64; sweep.members.len()];
        let mut failed = Vec::new();
        for (k, (p, m)) in sweep.members.iter().zip(members).enumerate() {
            match m.state {
                MemberState::Done => done_steps[k] = p.run_steps,
                MemberState::Failed => failed.push(k),
                MemberState::Resumable(s) => {
                    done_steps[k] = s;
                    queue.push(k);
                }
                MemberState::Pending => queue.push(k),
            }
        }
        let jobs = Jobs {
            sweep,
            progress,
            jobs,
            threads,
            exe,
            queue,
            running: Vec::new(),
            total: sweep.members.iter().map(|p| p.run_steps).sum(),
            at_start: done_steps.iter().sum(),
            done_steps,
            errors: Vec::new(),
            ended: Vec::new(),
            t0: Instant::now(),
            last_line: Instant::now(),
        };
        Ok((jobs, failed))
    }

    /// Says a line through the progress.
    fn say(&self, s: String) {
        self.progress.note(&s);
    }

    /// Says what the sweep will do and warns of the `failed` members; leaves the queue
    /// in starting order (reversed, to pop).
    fn announce(&mut self, failed: &[usize]) {
        let (sweep, n) = (self.sweep, self.sweep.members.len());
        self.say(format!(
            "sweep `{}`: {} members ({} done, {} to run, {} failed), {} at a time with {} threads each → {}",
            sweep.file.name,
            n,
            n - self.queue.len() - failed.len(),
            self.queue.len(),
            failed.len(),
            self.jobs,
            self.threads,
            sweep.out.display()
        ));
        for &k in failed {
            self.progress.warning(&format!(
                "warning: member {k} `{}` blew up earlier and is skipped (see {})",
                sweep.members[k].member.label,
                sweep.members[k].dir.display()
            ));
        }
        self.queue.reverse();
    }

    /// Until every member has ended: starts members while there is room (none after an
    /// interruption, which goes on to the running ones), reaps the ended ones, and
    /// prints the progress every 30 s.
    fn run(&mut self, interrupted: &AtomicBool) -> anyhow::Result<()> {
        let mut signalled = false;
        loop {
            let stop = interrupted.load(Ordering::SeqCst);
            if stop && !signalled {
                // Forward the interruption (a terminal's Ctrl-C reaches the children too;
                // a `kill` of this process only reaches it).
                for r in &self.running {
                    send_term(&r.child);
                }
                signalled = true;
            }
            while !stop && self.running.len() < self.jobs {
                let Some(k) = self.queue.pop() else { break };
                let running = self.start(k)?;
                self.running.push(running);
            }
            if self.running.is_empty() {
                break;
            }
            std::thread::sleep(Duration::from_millis(250));
            self.reap()?;
            for r in &self.running {
                if let Some(s) = last_series_step(&self.sweep.members[r.index].dir) {
                    self.done_steps[r.index] = s;
                }
            }
            if self.last_line.elapsed() >= Duration::from_secs(30) {
                self.last_line = Instant::now();
                self.say(self.progress_line());
            }
        }
        Ok(())
    }

    /// Starts member `k`, its stderr to `run.log` in its folder.
    fn start(&self, k: usize) -> anyhow::Result<Running> {
        let p = &self.sweep.members[k];
        let a = run_options(self.sweep, p)?;
        std::fs::create_dir_all(&p.dir)
            .with_context(|| format!("cannot create {}", p.dir.display()))?;
        let log = std::fs::File::create(p.dir.join("run.log"))
            .with_context(|| format!("cannot create {}", p.dir.join("run.log").display()))?;
        let child = command_for(&self.exe, &a, Some(self.threads))
            .stdout(Stdio::null())
            .stderr(log)
            .spawn()
            .with_context(|| format!("cannot start member {k}"))?;
        self.say(format!(
            "member {k} `{}`: {}",
            p.member.label,
            if a.resume.is_some() {
                "resuming"
            } else {
                "starting"
            }
        ));
        Ok(Running {
            index: k,
            child,
            started: Instant::now(),
        })
    }

    /// Says which members ended, keeping the others running.
    fn reap(&mut self) -> anyhow::Result<()> {
        let mut still = Vec::new();
        for mut r in std::mem::take(&mut self.running) {
            match r.child.try_wait()? {
                None => still.push(r),
                Some(code) => self.ended(&r, code)?,
            }
        }
        self.running = still;
        Ok(())
    }

    /// Records and says how the member of `r` ended with `code`.
    fn ended(&mut self, r: &Running, code: std::process::ExitStatus) -> anyhow::Result<()> {
        let p = &self.sweep.members[r.index];
        let state = state_of(p)?;
        if state == MemberState::Done {
            self.done_steps[r.index] = p.run_steps;
        }
        let end = MemberEnd {
            index: r.index,
            label: p.member.label.clone(),
            failure: (!code.success()).then(|| code.to_string()),
            state,
            seconds: r.started.elapsed().as_secs_f64(),
        };
        let line = format!(
            "member {} `{}`: {} after {}",
            r.index,
            p.member.label,
            match &end.failure {
                None => state.as_str(),
                Some(code) => format!("failed ({code})"),
            },
            human_duration(end.seconds)
        );
        if end.failure.is_some() {
            self.errors
                .push(format!("{line}; see {}", p.dir.join("run.log").display()));
        }
        self.ended.push(end);
        self.say(line);
        Ok(())
    }

    /// The share of the steps done, the members running and queued, and the ETA.
    fn progress_line(&self) -> String {
        let done: u64 = self.done_steps.iter().sum();
        let rate =
            (done - self.at_start.min(done)) as f64 / self.t0.elapsed().as_secs_f64().max(1e-9);
        let eta = if rate > 0.0 {
            human_duration(self.total.saturating_sub(done) as f64 / rate)
        } else {
            "unknown".into()
        };
        format!(
            "sweep: {:.1}% of {} steps, {} running, {} queued, elapsed {}, ETA {eta}",
            100.0 * done as f64 / self.total.max(1) as f64,
            self.total,
            self.running.len(),
            self.queue.len(),
            human_duration(self.t0.elapsed().as_secs_f64())
        )
    }

    /// Fails when a member failed, unless the sweep was `interrupted`.
    fn check(&self, interrupted: bool) -> anyhow::Result<()> {
        if !interrupted && !self.errors.is_empty() {
            bail!(
                "{} member(s) failed:\n{}",
                self.errors.len(),
                self.errors.join("\n")
            );
        }
        Ok(())
    }
}

#[cfg(unix)]
fn send_term(child: &Child) {
    // SAFETY: kill(2) on the id of a child this process started and has not reaped.
    unsafe {
        libc::kill(child.id() as libc::pid_t, libc::SIGTERM);
    }
}

#[cfg(not(unix))]
fn send_term(_child: &Child) {}
