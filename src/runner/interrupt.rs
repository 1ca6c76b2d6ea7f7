//! SIGINT and SIGTERM: a run finishes its current batch of steps, writes a checkpoint
//! (no row: the frames of a resumed run are those of an uninterrupted one), flushes its
//! outputs and ends.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The process's interruption flag, set by SIGINT or SIGTERM (the handler is installed
/// on the first call).
pub fn interrupt_flag() -> Arc<AtomicBool> {
    static FLAG: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let f = flag.clone();
        let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
        flag
    })
    .clone()
}
