//! What is measured on a set of contact wrenches, whichever paper asks.
//!
//! * [`quality`] — the Ferrari–Canny quality Q (paper 000, eq. 1–2);
//! * [`closure`] — force-closure tests: the four cofactors, the rank, the LP test;
//! * [`exact`] — the exact decision "origin strictly inside the hull of these wrenches";
//! * [`exact_small`] — the same verdict for 4 to 32 wrenches on a fast path (`check_batch`);
//! * [`linf`], [`volume`], [`singular`], [`task`] — the metrics `check` reports on request
//!   (`docs/metrics.md`): Q∞, the hull volume, σ_min and the isotropy of the grasp matrix, the
//!   resistance to a task wrench;
//! * [`check`] — the full verdict on a grasp: force closure, Q and whether floating
//!   point decided it.

pub mod check;
pub mod closure;
pub mod exact;
pub mod exact_small;
pub mod linf;
pub mod quality;
pub mod singular;
pub mod task;
pub mod volume;
