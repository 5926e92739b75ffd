//! The tolerance radius (issue 23, item 2): the largest arc length δ such that every grasp
//! with each perturbed contact within δ of its nominal point (and μ anywhere in the
//! uncertainty's interval) is force closure, or has Q ≥ a floor q_min. Paper 001's independent
//! regions ask the same of force closure for regions of free shape; here the set is the
//! symmetric δ-neighbourhood of a given grasp.
//!
//! The sets grow with δ, so the property is monotone and a bisection over δ brackets the
//! radius: each step is a [`crate::robust::worst::Goal::Floor`] decision, proved (a lower
//! bound clears the floor) or refuted (a grasp of the set falls below it, a witness). The
//! answer is the bracket [proved, refuted]: every δ ≤ proved is safe, some grasp within
//! refuted is not. Both ends are certified; the bisection stops when the bracket is within
//! `rel` of its upper end, or when a step cannot decide (limits), leaving the bracket wider.

use crate::error::{Error, Result};
use crate::geometry::polygon::Polygon;
use crate::robust::arc::ring_perimeter;
use crate::robust::grasp::Grasp;
use crate::robust::worst::{worst_case, Goal, Limits, Uncertainty};

/// A certified bracket of a tolerance radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Radius {
    /// Every grasp within this radius keeps the property (proved).
    pub proved: f64,
    /// Some grasp within this radius fails it (a witness found); `None` when no witness was
    /// found (see [`Radius::unbounded`]).
    pub refuted: Option<f64>,
    /// Proved even with the perturbed contacts anywhere on their rings.
    pub unbounded: bool,
    /// Bisection steps that could not decide within the limits (the bracket stayed wider).
    pub undecided: usize,
}

/// The radius of the contacts in `perturbed` (the others fixed at their nominal points), for
/// the floor `q_min` (`None`: force closure, Q > 0), with friction in `mu` if given.
///
/// # Errors
/// As [`worst_case`]; `perturbed` empty or out of range, a `q_min` negative or not finite,
/// `rel` not in (0, 1).
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{grasp::Grasp, radius::radius, worst::Limits};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let g = Grasp { contacts: vec![(3, 0.5), (1, 0.5)], mu: 0.5, lambda: 1.0, convention: Convention::Exact };
/// let r = radius(&square, &g, &[0, 1], None, None, 0.05, &Limits::default())?;
/// // The pinch stays force closure while each finger moves less than the proved radius.
/// assert!(r.proved > 0.0 && r.refuted.is_none_or(|x| x >= r.proved));
/// # Ok::<(), grasp2d::Error>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn radius(
    poly: &Polygon,
    g: &Grasp,
    perturbed: &[usize],
    mu: Option<[f64; 2]>,
    q_min: Option<f64>,
    rel: f64,
    lim: &Limits,
) -> Result<Radius> {
    g.validate(poly)?;
    if perturbed.is_empty() || perturbed.iter().any(|&i| i >= g.contacts.len()) {
        return Err(Error::invalid(
            "perturbed",
            "must name contacts of the grasp",
        ));
    }
    if let Some(q) = q_min {
        if !(q.is_finite() && q >= 0.0) {
            return Err(Error::invalid(
                "uncertainty.q_min",
                format!("must be finite and non-negative, got {q}"),
            ));
        }
    }
    if !(rel.is_finite() && rel > 0.0 && rel < 1.0) {
        return Err(Error::invalid(
            "rel",
            format!("must lie in (0, 1), got {rel}"),
        ));
    }
    let goal = match q_min {
        None => Goal::Floor {
            q: 0.0,
            strict: true,
        },
        Some(q) => Goal::Floor { q, strict: false },
    };
    let decide = |d: f64| -> Result<Option<bool>> {
        let mut contact = vec![0.0; g.contacts.len()];
        for &i in perturbed {
            contact[i] = d;
        }
        Ok(worst_case(poly, g, &Uncertainty { contact, mu }, lim, goal)?.floor)
    };
    // At half the longest perimeter every perturbed contact ranges over its whole ring.
    let whole = perturbed
        .iter()
        .map(|&i| 0.5 * ring_perimeter(poly, g.contacts[i].0))
        .fold(0.0, f64::max);
    let mut undecided = 0;
    match decide(0.0)? {
        Some(false) => {
            return Ok(Radius {
                proved: 0.0,
                refuted: Some(0.0),
                unbounded: false,
                undecided,
            })
        }
        Some(true) => {}
        None => {
            return Ok(Radius {
                proved: 0.0,
                refuted: None,
                unbounded: false,
                undecided: 1,
            })
        }
    }
    let (mut lo, mut hi) = (0.0, whole);
    let mut refuted = None;
    match decide(whole)? {
        Some(true) => {
            return Ok(Radius {
                proved: whole,
                refuted: None,
                unbounded: true,
                undecided,
            })
        }
        Some(false) => refuted = Some(whole),
        None => undecided += 1,
    }
    for _ in 0..200 {
        if hi - lo <= rel * hi {
            break;
        }
        let mid = 0.5 * (lo + hi);
        if !(mid > lo && mid < hi) {
            break;
        }
        match decide(mid)? {
            Some(true) => lo = mid,
            Some(false) => {
                hi = mid;
                refuted = Some(mid);
            }
            None => {
                undecided += 1;
                break;
            }
        }
    }
    Ok(Radius {
        proved: lo,
        refuted,
        unbounded: false,
        undecided,
    })
}
