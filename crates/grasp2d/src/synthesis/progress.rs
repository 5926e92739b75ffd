//! A live view of a running search, for progress bars (issue 9: "progress bar on long
//! searches"): the boxes evaluated, the incumbent's Q (lower bound), the upper bound and the
//! seconds elapsed, written by the queue ([`crate::synthesis::queue`]) every 32 boxes and at
//! the end, and read from any other thread while the search runs.
//!
//! Each field is its own atomic (an `f64` as its bits), so a reader never waits for the
//! search and the search never waits for a reader. A [`Snapshot`] may mix two consecutive
//! writes; that is harmless for the bounds: the lower bound only rises and the upper bound
//! only falls during a search, so any mix still brackets the optimum. The core knows
//! nothing of terminals or Python: the bindings poll [`Progress::snapshot`].

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The progress record of one search (reset when a search starts with it).
#[derive(Debug)]
pub struct Progress {
    started: AtomicBool,
    boxes: AtomicU64,
    lower: AtomicU64,
    upper: AtomicU64,
    seconds: AtomicU64,
}

/// One reading of a [`Progress`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Snapshot {
    /// Torque boxes evaluated so far, plus the arc nodes split ([`crate::synthesis::Stats`]'s
    /// `boxes + nodes`).
    pub boxes: u64,
    /// The best Q found so far (0 while there is none).
    pub lower: f64,
    /// No grasp under the rules has a larger Q (the largest bound left in the queue).
    pub upper: f64,
    /// Seconds since the search started.
    pub seconds: f64,
}

impl Snapshot {
    /// (upper − lower) / upper, 0 when the upper bound is 0: the search stops once this is
    /// within the tolerance.
    ///
    /// ```
    /// let s = grasp2d::synthesis::Snapshot { boxes: 10, lower: 0.9, upper: 1.0, seconds: 0.1 };
    /// assert!((s.gap() - 0.1).abs() < 1e-12);
    /// ```
    pub fn gap(&self) -> f64 {
        if self.upper > 0.0 {
            (self.upper - self.lower) / self.upper
        } else {
            0.0
        }
    }
}

/// A record nobody reads: the progress of the functions without a progress argument.
pub static IGNORED: Progress = Progress::new();

impl Default for Progress {
    fn default() -> Self {
        Self::new()
    }
}

impl Progress {
    /// A record with nothing written yet.
    ///
    /// ```
    /// let p = grasp2d::synthesis::Progress::new();
    /// assert!(p.snapshot().is_none()); // nothing recorded yet
    /// ```
    pub const fn new() -> Self {
        Progress {
            started: AtomicBool::new(false),
            boxes: AtomicU64::new(0),
            lower: AtomicU64::new(0),
            upper: AtomicU64::new(0),
            seconds: AtomicU64::new(0),
        }
    }

    /// The latest values, or `None` before the search has written any (the edge sets are
    /// still being listed, or the work is not a search).
    ///
    /// ```
    /// use grasp2d::synthesis::{synthesize_observed, Progress, Rules};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let progress = Progress::new();
    /// synthesize_observed(&square, &Rules::default(), &grasp2d::cancel::NEVER, &progress)?;
    /// let s = progress.snapshot().unwrap();
    /// assert!(s.boxes > 0 && s.lower <= s.upper);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn snapshot(&self) -> Option<Snapshot> {
        if !self.started.load(Ordering::Acquire) {
            return None;
        }
        Some(Snapshot {
            boxes: self.boxes.load(Ordering::Relaxed),
            lower: f64::from_bits(self.lower.load(Ordering::Relaxed)),
            upper: f64::from_bits(self.upper.load(Ordering::Relaxed)),
            seconds: f64::from_bits(self.seconds.load(Ordering::Relaxed)),
        })
    }

    /// Forget an earlier search's values (a document of several problems reuses one record).
    pub(crate) fn reset(&self) {
        self.started.store(false, Ordering::Release);
    }

    /// Write the search's state.
    pub(crate) fn record(&self, s: Snapshot) {
        self.boxes.store(s.boxes, Ordering::Relaxed);
        self.lower.store(s.lower.to_bits(), Ordering::Relaxed);
        self.upper.store(s.upper.to_bits(), Ordering::Relaxed);
        self.seconds.store(s.seconds.to_bits(), Ordering::Relaxed);
        self.started.store(true, Ordering::Release);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_before_the_first_record() {
        let p = Progress::new();
        assert_eq!(p.snapshot(), None);
        let s = Snapshot {
            boxes: 7,
            lower: 0.25,
            upper: 0.5,
            seconds: 1.5,
        };
        p.record(s);
        assert_eq!(p.snapshot(), Some(s));
        assert_eq!(s.gap(), 0.5);
        p.reset();
        assert_eq!(p.snapshot(), None);
    }
}
