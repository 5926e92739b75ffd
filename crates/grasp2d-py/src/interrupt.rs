//! Ctrl-C during long work (issue 8, item 5). The core polls a cancellation flag
//! ([`grasp2d::cancel`]) at its seams; here the work runs on a worker thread with the GIL
//! released while the calling (main) thread waits for it in steps of [`POLL`] and runs
//! `py.check_signals()` between them. When a signal handler raises (`KeyboardInterrupt`), the
//! flag is set, the worker stops at its next seam (between problems, grasps or batch chunks)
//! and the exception is raised. A call that finishes within the first step costs one thread
//! spawn and no wait.

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

/// How long the waiting thread sleeps between two checks for signals.
pub(crate) const POLL: Duration = Duration::from_millis(50);

/// Run `work(cancel)` on a worker thread and return its result, or the exception of a
/// signal handler (after the worker has stopped). `tick` is called (with the GIL) after
/// each step of [`POLL`] the work is still running, before the check for signals: a
/// progress callback. An error of `tick` stops the work as a signal does and is raised.
pub(crate) fn run<T: Send>(
    py: Python<'_>,
    work: impl FnOnce(&AtomicBool) -> T + Send,
    mut tick: impl FnMut(Python<'_>) -> PyResult<()>,
) -> PyResult<T> {
    let cancel = AtomicBool::new(false);
    std::thread::scope(|scope| {
        let (done, result) = mpsc::channel();
        let cancel = &cancel;
        scope.spawn(move || {
            // The receiver only goes away once this thread is joined: a send cannot fail
            // in a way that matters.
            let _ = done.send(work(cancel));
        });
        let mut result = result;
        loop {
            // A Receiver is not Sync: it travels into the GIL-free closure and back.
            let (back, got) = py.detach(move || {
                let got = result.recv_timeout(POLL);
                (result, got)
            });
            result = back;
            match got {
                Ok(value) => return Ok(value),
                Err(mpsc::RecvTimeoutError::Timeout) => {}
                Err(mpsc::RecvTimeoutError::Disconnected) => {
                    // The worker panicked; the scope re-raises the panic as it ends.
                    return Err(pyo3::exceptions::PyRuntimeError::new_err(
                        "grasp2d: the worker thread stopped without an answer",
                    ));
                }
            }
            if let Err(e) = tick(py).and_then(|()| py.check_signals()) {
                cancel.store(true, Ordering::Relaxed);
                // Wait (without the GIL) for the worker to reach its next seam.
                py.detach(move || {
                    let _ = result.recv();
                });
                return Err(e);
            }
        }
    })
}
