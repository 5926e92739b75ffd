//! Resistance to a task wrench: the largest multiple t of a given disturbance w (gravity, a
//! tool load) that the grasp resists with a total contact force of at most 1, t* = max { t :
//! −t·w ∈ P1 } (Li and Sastry 1988, "task-oriented quality measures"; GraspIt!'s and
//! Dex-Net's wrench resistance). It is the distance along −w from the origin to ∂P1 divided by
//! |w|, so 1/t* is the total force needed to hold w.
//!
//! From the exact hull's facets ([`crate::geometry::hull`]): with outward normal n and offset
//! d = det[a b c] (the facet is n·x ≤ d), −t·w stays inside while t·(−n·w) ≤ d, so
//! t* = min over facets with n·w < 0 of d / (−n·w), with d and n exact and rounded once. The
//! grasp must be force-closure (decided exactly, [`crate::metrics::exact`]); t* = 0 otherwise.

use crate::error::{finite, Error, Result};
use crate::geometry::wrench::{dot3, Wrench};
use crate::metrics::exact::{exact_det, exact_normal, validate, WrenchHull};

/// The largest t with −t·`task` in the convex hull of `wrenches` (0 unless force closure).
///
/// ```
/// use grasp2d::metrics::task::task_resistance;
/// let cube: Vec<[f64; 3]> = (0..8)
///     .map(|i| [(i & 1) as f64 * 2.0 - 1.0, (i >> 1 & 1) as f64 * 2.0 - 1.0, (i >> 2 & 1) as f64 * 2.0 - 1.0])
///     .collect();
/// // Gravity of 0.5 along −y: the cube's face y = 1 stops −t·w = (0, t/2, 0) at t = 2.
/// assert!((task_resistance(&cube, [0.0, -0.5, 0.0])? - 2.0).abs() < 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s, and a non-finite or zero `task` (field
/// `task_wrench`).
pub fn task_resistance(wrenches: &[Wrench], task: Wrench) -> Result<f64> {
    validate(wrenches)?;
    for (c, x) in task.iter().enumerate() {
        finite(format!("task_wrench[{c}]"), *x)?;
    }
    let tm = task.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if tm == 0.0 {
        return Err(Error::invalid("task_wrench", "must not be zero"));
    }
    let Some(hull) = WrenchHull::new(wrenches)? else {
        return Ok(0.0);
    };
    if !hull.origin_inside() {
        return Ok(0.0);
    }
    let d = task.map(|x| x / tm);
    let p = &hull.scaled.points;
    let mut t = f64::INFINITY;
    for f in &hull.facets {
        let (a, b, c) = (p[f[0]], p[f[1]], p[f[2]]);
        let along = -dot3(exact_normal(a, b, c), d);
        if along > 0.0 {
            t = t.min(exact_det(a, b, c) / along);
        }
    }
    // A bounded P1 with the origin inside meets every ray: t is finite.
    Ok(if t.is_finite() {
        hull.scaled.unscale(t) / tm
    } else {
        0.0
    })
}
