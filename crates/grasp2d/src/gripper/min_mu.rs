//! The exact least friction μ* of a grasp by two point contacts.
//!
//! Two contacts at p₁ ≠ p₂ with inward unit normals n₁, n₂ and Coulomb friction μ are force
//! closure in the plane exactly when the line p₁p₂ lies strictly inside both friction cones
//! (Nguyen 1988, "Constructing force-closure grasps", the two-finger theorem), with the same
//! sense at both: the two contact forces along the line must cancel, both pointing towards the
//! other contact (a squeeze, as jaws and fingers outside the object) or both away from it (an
//! expanding grasp, fingers inside a hole). The cones have half angle φ = atan μ about the
//! normals (docs/conventions.md: the primitive forces at θ ∓ φ). With d = p₂ − p₁,
//! β₁ = ∠(n₁, d) and β₂ = ∠(n₂, −d), a squeeze holds when max(β₁, β₂) < φ and an expansion
//! when max(π − β₁, π − β₂) < φ, so
//!
//!   μ* = tan(min(max(β₁, β₂), max(π − β₁, π − β₂))),
//!
//! an **infimum**: every μ > μ* holds the grasp, μ = μ* does not (the line is then on a
//! cone's boundary). When both senses need an angle of π/2 or more, or the points coincide, no
//! μ suffices: `None`. μ* = 0 (two normals along the line, a pinch of two parallel edges)
//! means any μ > 0; μ = 0 itself is never force closure for two contacts. The ratio form is
//! used (no trigonometry): tan of the angle between two vectors is |cross| / dot. Tested
//! against the project's exact force-closure decision ([`crate::metrics::check::check`] on
//! the four primitive wrenches of the physical convention) at μ*(1 ± 10⁻⁹) on thousands of
//! random pairs (`tests/gripper_props.rs`).

use crate::error::{finite, Error, Result};
use crate::geometry::point::{cross, sub};
use crate::geometry::polygon::{Edge, Point};

fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// tan ∠(n, d) when the angle is below π/2, else `None` (n need not be unit).
fn tan_angle(n: Point, d: Point) -> Option<f64> {
    let c = dot(n, d);
    if c > 0.0 {
        Some(cross(n, d).abs() / c)
    } else {
        None
    }
}

/// μ* of contacts at `p1`, `p2` with inward normals `n1`, `n2` (any length > 0): the infimum
/// of the μ that make the grasp force closure (module docs); `None` when no μ does.
///
/// ```
/// use grasp2d::gripper::min_mu;
/// // A pinch across a unit square, one contact 0.25 lower: tan β = 0.25.
/// let mu = min_mu([0.0, 0.5], [1.0, 0.0], [1.0, 0.25], [-1.0, 0.0])?;
/// assert!((mu.unwrap() - 0.25).abs() < 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// A non-finite coordinate, or a zero normal, names `p1`, `n1`, `p2` or `n2`.
pub fn min_mu(p1: Point, n1: Point, p2: Point, n2: Point) -> Result<Option<f64>> {
    for (name, v) in [("p1", p1), ("n1", n1), ("p2", p2), ("n2", n2)] {
        finite(format!("{name}[0]"), v[0])?;
        finite(format!("{name}[1]"), v[1])?;
    }
    for (name, n) in [("n1", n1), ("n2", n2)] {
        if n[0] == 0.0 && n[1] == 0.0 {
            return Err(Error::invalid(name, "is the zero vector, not a normal"));
        }
    }
    let d = sub(p2, p1);
    if d[0] == 0.0 && d[1] == 0.0 {
        return Ok(None);
    }
    let m = [-d[0], -d[1]];
    let squeeze = tan_angle(n1, d)
        .zip(tan_angle(n2, m))
        .map(|(a, b)| a.max(b));
    let expand = tan_angle(n1, m)
        .zip(tan_angle(n2, d))
        .map(|(a, b)| a.max(b));
    Ok(match (squeeze, expand) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    })
}

/// The inward normal of an edge, of the edge's length: its direction rotated a quarter turn
/// towards the material, exactly (no trigonometry, so a right angle stays one).
///
/// ```
/// use grasp2d::gripper::min_mu::inward_normal;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let [x, y] = inward_normal(&square.edge(0));
/// assert!(x.abs() < 1e-15 && (y - 1.0).abs() < 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn inward_normal(e: &Edge) -> Point {
    let d = sub(e.end, e.start);
    let left = [-d[1], d[0]];
    if left[0] * e.alpha.cos() + left[1] * e.alpha.sin() > 0.0 {
        left
    } else {
        [d[1], -d[0]]
    }
}

/// [`min_mu`] of contacts at parameters `t1` on `e1` and `t2` on `e2`, each with its edge's
/// inward normal.
///
/// # Errors
/// As [`min_mu`] (only for non-finite `t`).
///
/// ```
/// use grasp2d::gripper::min_mu_on_edges;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // Opposite sides straight across: no friction needed.
/// assert!(min_mu_on_edges(&square.edge(3), 0.5, &square.edge(1), 0.5)?.unwrap() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn min_mu_on_edges(e1: &Edge, t1: f64, e2: &Edge, t2: f64) -> Result<Option<f64>> {
    min_mu(
        e1.point_at(t1),
        inward_normal(e1),
        e2.point_at(t2),
        inward_normal(e2),
    )
}

/// A lower bound on μ* over every pair p₁ ∈ [a₁, b₁], p₂ ∈ [a₂, b₂] (normals fixed), or
/// `None` when the bound cannot be taken (the segments cross, so p₂ − p₁ may point anywhere;
/// segments sharing an end point are bounded over their other pairs, the shared point itself
/// needing infinite friction). The directions d = p₂ − p₁ fill the parallelogram
/// {a₂, b₂} − {a₁, b₁}; when it excludes the origin they lie in the cone spanned by its two
/// angularly extreme corners, and μ* depends on d's direction only, so the bound is the least
/// μ* over the directions of that cone, taken exactly ([`least_over_cone`]). It is exact when
/// both segments are points, and for two segments meeting at a vertex (the directions of
/// their pairs near the vertex fill the cone).
///
/// ```
/// use grasp2d::gripper::min_mu::{min_mu, min_mu_lower_bound};
/// // Two segments; the bound is below μ* of any pair of their points.
/// let (s1, n1) = ([[0.0, 0.0], [0.0, 1.0]], [1.0, 0.0]);
/// let (s2, n2) = ([[2.0, 0.2], [2.0, 0.6]], [-1.0, 0.0]);
/// let b = min_mu_lower_bound(s1, n1, s2, n2).unwrap();
/// assert!(b <= min_mu([0.0, 0.9], n1, [2.0, 0.2], n2)?.unwrap() + 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn min_mu_lower_bound(s1: [Point; 2], n1: Point, s2: [Point; 2], n2: Point) -> Option<f64> {
    let corners = [
        sub(s2[0], s1[0]),
        sub(s2[0], s1[1]),
        sub(s2[1], s1[0]),
        sub(s2[1], s1[1]),
    ];
    let [lo, hi] = angular_extremes(&corners)?;
    let (m1, m2) = ([-n1[0], -n1[1]], [-n2[0], -n2[1]]);
    // Squeezing: d within the cone about n₁ and −d about n₂; expanding: the reverse.
    Some(least_over_cone(n1, m2, lo, hi).min(least_over_cone(m1, n2, lo, hi)))
}

/// The least over the directions d of the cone from `lo` counter-clockwise to `hi` (angle
/// < π) of max(tan ∠(d, g₁), tan ∠(d, g₂)), ∞ where an angle is π/2 or more. Each angle is
/// piecewise linear in d's direction, least at its g, so the maximum of the two is least at
/// an end of the cone, at g₁ or g₂, or where the angles are equal (the bisectors ±(ĝ₁ + ĝ₂)):
/// those candidates inside the cone are evaluated.
///
/// ```
/// use grasp2d::gripper::min_mu::least_over_cone;
/// // A cone holding g₁ = g₂: no friction needed.
/// assert_eq!(least_over_cone([1.0, 0.0], [1.0, 0.0], [1.0, -1.0], [1.0, 1.0]), 0.0);
/// ```
pub fn least_over_cone(g1: Point, g2: Point, lo: Point, hi: Point) -> f64 {
    let unit = |v: Point| {
        let n = v[0].hypot(v[1]);
        [v[0] / n, v[1] / n]
    };
    let (u1, u2) = (unit(g1), unit(g2));
    let bis = [u1[0] + u2[0], u1[1] + u2[1]];
    let inside = |c: Point| {
        if c == [0.0, 0.0] {
            return false;
        }
        if cross(lo, hi) == 0.0 {
            return cross(lo, c) == 0.0 && dot(lo, c) > 0.0;
        }
        cross(lo, c) >= 0.0 && cross(c, hi) >= 0.0
    };
    let f = |d: Point| {
        let a = tan_angle(d, g1).unwrap_or(f64::INFINITY);
        let b = tan_angle(d, g2).unwrap_or(f64::INFINITY);
        a.max(b)
    };
    let mut best = f(lo).min(f(hi));
    for c in [g1, g2, bis, [-bis[0], -bis[1]]] {
        if inside(c) {
            best = best.min(f(c));
        }
    }
    best
}

/// The two vectors of `v` spanning a cone (angle < π, counter-clockwise from the first) that
/// holds all of them, or `None` when none does (the origin between them, or all zero). Zero
/// vectors are left out: for the corners of a parallelogram, a zero corner is a vertex and
/// every other point of the parallelogram lies in the cone of the other corners (two
/// segments sharing an end point).
///
/// ```
/// use grasp2d::gripper::min_mu::angular_extremes;
/// let cone = angular_extremes(&[[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// assert_eq!(cone, [[1.0, 0.0], [0.0, 1.0]]);
/// assert!(angular_extremes(&[[1.0, 0.0], [-1.0, 0.0]]).is_none()); // the origin between them
/// ```
pub fn angular_extremes(v: &[Point]) -> Option<[Point; 2]> {
    let v: Vec<Point> = v.iter().copied().filter(|&w| w != [0.0, 0.0]).collect();
    let v = v.as_slice();
    for &lo in v {
        'hi: for &hi in v {
            if dot(lo, hi) <= 0.0 && cross(lo, hi) <= 0.0 {
                continue;
            }
            if cross(lo, hi) < 0.0 {
                continue;
            }
            for &w in v {
                if cross(lo, w) < 0.0
                    || cross(w, hi) < 0.0
                    || (cross(lo, hi) == 0.0 && dot(lo, w) <= 0.0)
                {
                    continue 'hi;
                }
            }
            return Some([lo, hi]);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degenerate_cases() {
        // Coincident points: never.
        assert_eq!(
            min_mu([1.0, 1.0], [1.0, 0.0], [1.0, 1.0], [-1.0, 0.0]).unwrap(),
            None
        );
        // A pinch of parallel edges: 0 (an infimum).
        assert_eq!(
            min_mu([0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [-1.0, 0.0]).unwrap(),
            Some(0.0)
        );
        // A normal at exactly π/2 to the segment: never.
        assert_eq!(
            min_mu([0.0, 0.0], [0.0, 1.0], [2.0, 0.0], [-1.0, 0.0]).unwrap(),
            None
        );
        // One facing the other, one away: neither sense.
        assert_eq!(
            min_mu([0.0, 0.0], [-1.0, 0.0], [2.0, 0.0], [-1.0, 0.0]).unwrap(),
            None
        );
        // Both away (pins in a hole pushing out): the expanding sense, μ* = 0.
        assert_eq!(
            min_mu([0.0, 0.0], [-1.0, 0.0], [2.0, 0.0], [1.0, 0.0]).unwrap(),
            Some(0.0)
        );
        assert!(min_mu([0.0, 0.0], [0.0, 0.0], [2.0, 0.0], [-1.0, 0.0]).is_err());
        assert!(min_mu([f64::NAN, 0.0], [1.0, 0.0], [2.0, 0.0], [-1.0, 0.0]).is_err());
    }

    #[test]
    fn lower_bound_below_every_pair_and_exact_at_points() {
        let mut rng = crate::test_rng::Rng::new(22);
        for _ in 0..2000 {
            let mut p = || [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
            let (a1, b1, a2, b2, n1, n2) = (p(), p(), p(), p(), p(), p());
            let Some(lb) = min_mu_lower_bound([a1, b1], n1, [a2, b2], n2) else {
                continue;
            };
            for i in 0..=8 {
                for j in 0..=8 {
                    let (s, t) = (i as f64 / 8.0, j as f64 / 8.0);
                    let q1 = [a1[0] + s * (b1[0] - a1[0]), a1[1] + s * (b1[1] - a1[1])];
                    let q2 = [a2[0] + t * (b2[0] - a2[0]), a2[1] + t * (b2[1] - a2[1])];
                    let m = min_mu(q1, n1, q2, n2).unwrap().unwrap_or(f64::INFINITY);
                    assert!(lb <= m * (1.0 + 1e-12) + 1e-15, "{lb} > {m}");
                }
            }
            let at = min_mu_lower_bound([a1, a1], n1, [a2, a2], n2).unwrap();
            let m = min_mu(a1, n1, a2, n2).unwrap().unwrap_or(f64::INFINITY);
            assert!(at == m || (at - m).abs() <= 1e-12 * m, "{at} vs {m}");
        }
    }
}
