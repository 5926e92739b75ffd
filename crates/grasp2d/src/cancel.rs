//! Cancellation: long work stops when its caller asks (issue 8, item 5: Ctrl-C must not wait
//! for the core).
//!
//! The hook is a plain [`AtomicBool`]: the caller owns it, sets it from another thread (the
//! Python bindings set it when `KeyboardInterrupt` arrives while a worker thread runs the
//! document), and the work polls it at its seams — between the problems of a document,
//! between the non-redundant grasps of [`crate::regions::solve_cancellable`], between chunks
//! of samples and of batch rows — and returns [`Error::Interrupted`]. One problem's own
//! arithmetic (one fourth-finger solve, one grasp's LPs, one polygon validation) is not cut
//! short; each takes at most about a second at the documented limits. The core knows nothing
//! of signals or Python.

use crate::error::{Error, Result};
use std::sync::atomic::{AtomicBool, Ordering};

/// A flag that is never set: the work of the functions without a cancellation argument.
pub static NEVER: AtomicBool = AtomicBool::new(false);

/// `Err(Error::Interrupted)` once `flag` is set.
///
/// ```
/// use std::sync::atomic::{AtomicBool, Ordering};
/// let flag = AtomicBool::new(false);
/// assert!(grasp2d::cancel::check(&flag).is_ok());
/// flag.store(true, Ordering::Relaxed);
/// assert_eq!(grasp2d::cancel::check(&flag), Err(grasp2d::Error::Interrupted));
/// ```
pub fn check(flag: &AtomicBool) -> Result<()> {
    if flag.load(Ordering::Relaxed) {
        Err(Error::Interrupted)
    } else {
        Ok(())
    }
}
