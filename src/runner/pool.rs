//! The thread pool the simulation's parallel loops run in.

/// Sets the size of rayon's global pool (once per process; None keeps the default,
/// all cores) and returns the pool's size.
pub fn set_threads(threads: Option<usize>) -> anyhow::Result<usize> {
    if let Some(n) = threads {
        if n == 0 {
            anyhow::bail!("--threads must be at least 1");
        }
        // A second call in the same process (tests) keeps the first pool.
        let _ = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global();
    }
    Ok(rayon::current_num_threads())
}

/// Runs `f` on a worker thread of rayon's global pool and returns its result: every
/// parallel loop then starts on a worker thread instead of waking the pool from
/// outside (measured: 2× faster steps).
pub fn in_pool<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    let mut out = None;
    rayon::scope(|_| out = Some(f()));
    out.expect("the scope ran the closure")
}

/// Throughput of `steps` steps of `particles` particles in `seconds` [1/s] (0 s counts
/// as 1 ns, so an empty run gives 0, not NaN).
pub fn particle_steps_per_second(particles: usize, steps: u64, seconds: f64) -> f64 {
    particles as f64 * steps as f64 / seconds.max(1e-9)
}
