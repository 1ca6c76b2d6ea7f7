//! What the recorder thread says (a particle lost through a rigid layer, a regime
//! change), carried to the thread that holds the run's [`Progress`]: the run loop hands
//! the lines on at every frame and at the end, so the recorder needs no `Progress` of
//! its own and the library prints nothing.

use super::{LineKind, Progress};
use std::sync::mpsc::{channel, Receiver, Sender};

/// The recorder's end: sends lines, never blocks, and drops them once nobody listens.
#[derive(Debug, Clone)]
pub struct LineSender(Sender<(LineKind, String)>);

/// The simulation thread's end: hands the lines sent so far to a [`Progress`].
#[derive(Debug)]
pub struct LineReceiver(Receiver<(LineKind, String)>);

/// A sender and its receiver.
pub fn recorder_lines() -> (LineSender, LineReceiver) {
    let (tx, rx) = channel();
    (LineSender(tx), LineReceiver(rx))
}

impl LineSender {
    /// A line on what happened ([`Progress::note`]).
    pub fn note(&self, line: String) {
        let _ = self.0.send((LineKind::Note, line));
    }

    /// A warning ([`Progress::warning`]).
    pub fn warning(&self, line: String) {
        let _ = self.0.send((LineKind::Warning, line));
    }
}

impl LineReceiver {
    /// Every line sent so far, in the order they were sent.
    pub fn take(&self) -> Vec<(LineKind, String)> {
        self.0.try_iter().collect()
    }

    /// Hands every line sent so far to `progress`, in the order they were sent.
    pub fn forward(&self, progress: &dyn Progress) {
        for (kind, line) in self.take() {
            match kind {
                LineKind::Note => progress.note(&line),
                LineKind::Warning => progress.warning(&line),
                LineKind::Partial => progress.partial(&line),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runner::Collected;

    #[test]
    fn lines_reach_the_progress_in_order_with_their_kind() {
        let (tx, rx) = recorder_lines();
        let sender = tx.clone();
        std::thread::spawn(move || {
            sender.warning("w".into());
            sender.note("n".into());
        })
        .join()
        .unwrap();
        let c = Collected::default();
        rx.forward(&c);
        assert_eq!(
            c.lines(),
            vec![
                (LineKind::Warning, "w".to_string()),
                (LineKind::Note, "n".to_string())
            ]
        );
        drop(rx);
        tx.note("nobody listens".into());
    }
}
