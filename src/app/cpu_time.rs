//! The process's CPU-time clock: what a loaded, shared machine inflates less than wall
//! time (used by `bench` and `tradeoff` to compare costs).

/// CPU time used by the whole process so far [s] (user + system, all threads); None
/// where the clock is not available.
#[cfg(unix)]
pub fn process_cpu_seconds() -> Option<f64> {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec it is given.
    let ok = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) } == 0;
    ok.then(|| t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9)
}

/// CPU time used by the whole process so far [s]; not available here.
#[cfg(not(unix))]
pub fn process_cpu_seconds() -> Option<f64> {
    None
}
