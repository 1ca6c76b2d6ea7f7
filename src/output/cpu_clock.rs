//! CPU-time clocks: what a loaded, shared machine inflates less than wall time, so
//! that a cost can be told apart from waiting for a core (`bench`, `tradeoff`, the
//! video sink's drawing time).

/// Whose CPU time.
#[derive(Debug, Clone, Copy)]
enum Clock {
    /// The calling thread's.
    Thread,
    /// The whole process's (user + system, all threads).
    Process,
}

/// CPU seconds used by the calling thread so far, where the platform tells.
pub fn thread_cpu_seconds() -> Option<f64> {
    clock_seconds(Clock::Thread)
}

/// CPU seconds used by the whole process so far (user + system, all threads), where
/// the platform tells.
pub fn process_cpu_seconds() -> Option<f64> {
    clock_seconds(Clock::Process)
}

#[cfg(unix)]
fn clock_seconds(clock: Clock) -> Option<f64> {
    let id = match clock {
        Clock::Thread => libc::CLOCK_THREAD_CPUTIME_ID,
        Clock::Process => libc::CLOCK_PROCESS_CPUTIME_ID,
    };
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec it is given.
    let ok = unsafe { libc::clock_gettime(id, &mut t) } == 0;
    ok.then_some(t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9)
}

#[cfg(not(unix))]
fn clock_seconds(_: Clock) -> Option<f64> {
    None
}
