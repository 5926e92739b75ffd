//! The facet of a few wrenches' hull nearest the origin, found without the rest of the hull:
//! an expanding polytope (the EPA of collision detection, van den Bergen 2001) on
//! [`crate::geometry::small_hull`], with exact signs. The fast path of `check_batch` when only
//! the decision and Q are asked (docs/metrics.md, "Speed of the batches").
//!
//! # Why it is enough
//!
//! Let P = conv(w) and Pₖ ⊂ P the hull of some of the points. Take the face f of Pₖ of least
//! signed distance d from the origin (negative when the origin is above its plane). If no
//! point is strictly above f's plane (decided exactly), that plane supports P, and:
//!
//! * d ≤ 0 (the origin on or above it): the origin is not strictly inside P, which is the
//!   exact "not force closure";
//! * d > 0: every face of Pₖ has the origin strictly below at distance ≥ d, so the ball of
//!   radius d about the origin lies in Pₖ ⊂ P and Q ≥ d; P lies below f's plane, so Q ≤ d.
//!   Q = d, and f is a facet of P.
//!
//! Otherwise the point farthest above f is added (it is outside Pₖ, so each step adds a point
//! and there are at most k − 4 steps). Farthest-first construction adds every vertex of P;
//! this adds only those on the way to the nearest facet. For the bench's 16 wrenches that is
//! about 3 points and 10 faces, against 12 vertices, 20 faces and about 36 faces made for the
//! whole hull.
//!
//! The search only chooses faces and points; their signs are the small hull's exact ones. The
//! caller still certifies that f is the nearest face to within its accuracy and takes the
//! whole hull when it cannot (near ties, flat sets).

use crate::geometry::columns::{max_of, tag, tagged, Columns};
use crate::geometry::small_hull::{Face, SmallHull, STATIC};
use crate::geometry::wrench::Wrench;

/// Where the search ended: at a facet of P (its index among the hull's faces).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Nearest {
    /// Face `f` is a facet of P, the origin strictly below its plane, and of least float
    /// distance among the faces of the polytope built: Q is its distance (module docs).
    Inside(usize),
    /// Face `f` is a facet of P with the origin on or above its plane (exact): not force
    /// closure.
    Outside(usize),
}

/// The facet nearest the origin of the hull of `pts` (4 to 32 points, also in `columns`,
/// scaled as for [`SmallHull::build`]), the polytope built on the way left in `hull`. `None`
/// when the points may be coplanar or the polytope outgrows `CAP` faces (the caller builds
/// the whole hull, or takes the general path).
pub(crate) fn nearest_facet<const N: usize, const CAP: usize>(
    hull: &mut SmallHull<CAP>,
    pts: &[Wrench],
    columns: &Columns<N>,
) -> Option<Nearest> {
    hull.start(pts, columns)?;
    // Each step adds a point strictly outside, so there are at most k − 4 of them; the bound
    // makes that a fact of the loop, not only of the signs' consistency.
    for _ in 0..pts.len() {
        let f = least_signed_distance(hull);
        let face = hull.face(f);
        match farthest_above(columns, &face, pts) {
            Some(j) => hull.add(pts, j, pts[usize::from(j)])?,
            None if face.origin_det(pts) > 0.0 => return Some(Nearest::Inside(f)),
            None => return Some(Nearest::Outside(f)),
        }
    }
    None
}

/// The face of least signed distance ô/|n̂| from the origin (compared as ô·|ô|/|n̂|², no root):
/// the face the origin is farthest above, or when it is below them all, the nearest.
fn least_signed_distance<const CAP: usize>(hull: &SmallHull<CAP>) -> usize {
    let d2 = hull.distances2();
    let mut keys = [0.0; CAP];
    for (key, (f, &d2)) in keys.iter_mut().zip(d2.iter().enumerate()) {
        *key = tagged(-d2, f);
    }
    tag(max_of(&keys[..d2.len()])).min(d2.len().saturating_sub(1))
}

/// A point strictly above `face`'s plane (exact), the farthest in floating point when one is
/// certainly above; `None` when every point is on or below it.
fn farthest_above<const N: usize>(columns: &Columns<N>, face: &Face, pts: &[Wrench]) -> Option<u8> {
    let far = columns.farthest(face.n, face.plane_offset(), STATIC);
    // A value above STATIC is certainly above the plane, so not one of the face's corners
    // (theirs is rounding only, within STATIC of 0). The key is the value to within 2⁻⁴⁶
    // (relative): above STATIC · (1 + 2⁻⁴⁰), the value is above STATIC.
    if far.key > STATIC * (1.0 + 2f64.powi(-40)) {
        return Some(far.at as u8);
    }
    // The corners are always within STATIC of the plane: when they are the only points
    // there, every other point is certainly below.
    if far.near <= 3 {
        return None;
    }
    // Some other points the static filter cannot place: each exactly.
    let corners = face.v.map(usize::from);
    (0..columns.len())
        .filter(|j| !corners.contains(j) && face.value(pts[*j]) >= -STATIC)
        .find(|&j| face.side(pts, pts[j]) > 0.0)
        .map(|j| j as u8)
}

#[cfg(test)]
#[path = "nearest_facet_tests.rs"]
mod tests;
