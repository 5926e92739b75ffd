//! The verdict on a grasp given by its contact wrenches: force closure, the Ferrari–Canny
//! quality Q (paper 000, eq. 1–2) and whether floating point decided the answer.
//!
//! Force closure is the LP test of [`crate::metrics::closure::closure_lp`] (any number of
//! wrenches, rank and margin); Q is [`crate::metrics::quality::quality`], computed only for a
//! force-closure grasp. The answer is `uncertain` when the LP margin or Q is within
//! [`UNCERTAIN`] of zero (relative to the largest torque coordinate, at least 1), or the
//! wrenches are flat only by the rank tolerance ([`crate::tolerances::RANK_STRICT`]): there a
//! rounding-level change of the input could flip `force_closure`.

use crate::error::Result;
use crate::geometry::wrench::Wrench;
use crate::metrics::closure::{closure_lp, rank_with_tolerance};
use crate::metrics::quality::quality;
use crate::tolerances::{RANK_STRICT, UNCERTAIN};

/// What [`check`] finds about a set of contact wrenches.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Check {
    /// The origin is strictly inside the convex hull of the wrenches.
    pub force_closure: bool,
    /// The Ferrari–Canny quality Q (0 when not force-closure).
    pub quality: f64,
    /// The LP margin t* (−∞ when the origin is not in the wrenches' affine hull).
    pub margin: f64,
    /// Rounding decides `force_closure` (module docs).
    pub uncertain: bool,
    /// The numerical rank of the wrenches.
    pub rank: usize,
}

/// Force closure, Q and uncertainty of the grasp whose contact wrenches are `wrenches`
/// (`(f_x, f_y, λτ)`, λ already applied).
///
/// ```
/// use grasp2d::geometry::wrench::wrench;
/// use grasp2d::metrics::check::check;
///
/// // Four fingers on a square, torques that close it.
/// let w: Vec<_> = [(0.0, 0.2), (1.5708, 0.2), (3.1416, 0.2), (4.7124, -0.6)]
///     .iter()
///     .map(|&(alpha, tau)| wrench(alpha, tau, 1.0))
///     .collect();
/// let c = check(&w)?;
/// assert!(c.force_closure && c.quality > 0.0 && !c.uncertain);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// An empty set, more than [`crate::metrics::closure::MAX_WRENCHES`] wrenches or a
/// non-finite component give [`crate::Error::InvalidInput`] naming the wrench.
pub fn check(wrenches: &[Wrench]) -> Result<Check> {
    let lp = closure_lp(wrenches)?;
    let quality = if lp.force_closure {
        quality(wrenches)?
    } else {
        0.0
    };
    let scale = wrenches.iter().fold(1.0_f64, |m, w| m.max(w[2].abs()));
    let tiny = UNCERTAIN * scale;
    let flat_by_tolerance = lp.rank < 3 && rank_with_tolerance(wrenches, RANK_STRICT) == 3;
    let uncertain = (lp.margin.is_finite() && lp.margin.abs() < tiny)
        || (lp.force_closure && quality < tiny)
        || (lp.margin > 0.0 && flat_by_tolerance);
    Ok(Check {
        force_closure: lp.force_closure,
        quality,
        margin: lp.margin,
        uncertain,
        rank: lp.rank,
    })
}
