//! Reachability of contacts on a non-convex polygon (issue 10; docs/conventions.md, "Reachable
//! contacts").
//!
//! A finger that comes from outside along the inward normal of its edge meets the object first
//! at the contact point p exactly when the ray from p along the outward normal meets the
//! polygon nowhere else. Along an edge these rays sweep the half-strip in front of it: another
//! edge blocks the contacts whose rays it crosses, which are the parameters t its part in front
//! of the edge projects onto. So the blocked contacts of an edge are a union of intervals of t,
//! computed exactly per edge in O(n) ([`blocked`]); [`reachable_intervals`] is their complement
//! in [0, 1] and [`reachable`] the test of one contact. On a convex polygon every contact is
//! reachable.
//!
//! Parts of other edges less than [`REACH`] × the extent in front of the edge do not block (so
//! the edges meeting at a convex vertex never do); an edge running along the ray (the wall
//! beside a concave corner) does, so a contact exactly at a concave corner is unreachable.

use crate::geometry::point::sub;
use crate::geometry::polygon::{Edge, Polygon};
use crate::tolerances::REACH;

/// The outward unit normal of `e` (opposite to the force direction α).
fn outward(e: &Edge) -> [f64; 2] {
    [-e.alpha.cos(), -e.alpha.sin()]
}

/// The interval of edge `index`'s parameter that each other edge blocks (the projection of its
/// part in front of the edge), unsorted; edges wholly behind the edge give none.
///
/// On the exterior, the part more than `REACH` × the extent in front blocks (the finger comes
/// from far away). On a hole the finger is put down inside the hole and needs only room in
/// front of the contact: the part within `REACH` × the extent in front blocks (the contact is
/// then jammed in a corner of the hole).
fn spans(poly: &Polygon, index: usize) -> impl Iterator<Item = [f64; 2]> + '_ {
    let e = poly.edge(index);
    let n = outward(&e);
    let d = sub(e.end, e.start);
    let len2 = d[0] * d[0] + d[1] * d[1];
    let eps = REACH * poly.extent();
    let (lo_h, hi_h) = if e.ring == 0 {
        (eps, f64::INFINITY)
    } else {
        (0.0, eps)
    };
    let hole = e.ring != 0;
    (0..poly.len())
        .filter(move |&j| j != index)
        .filter_map(move |j| {
            let (a, b) = poly.segment(j);
            // Height in front of the edge and parameter along it of a point.
            let h = |p: [f64; 2]| dot(n, sub(p, e.start));
            let t = |p: [f64; 2]| dot(d, sub(p, e.start)) / len2;
            let (ha, hb) = (h(a), h(b));
            // Outside the window of heights (lo_h, hi_h] (a hole's: [0, eps], but a part
            // at height 0 only, the shared vertex of a neighbour behind, does not block).
            if (ha <= lo_h && hb <= lo_h) || (ha > hi_h && hb > hi_h) {
                return None;
            }
            if hole && ha <= 0.0 && hb <= 0.0 {
                return None;
            }
            let lerp = |p: [f64; 2], q: [f64; 2], s: f64| {
                [p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]
            };
            // The part of a→b with height in the window: parameters s along a→b.
            let at = |level: f64| (level - ha) / (hb - ha);
            let (mut s0, mut s1) = (0.0f64, 1.0f64);
            if ha < lo_h || hb < lo_h {
                let s = at(lo_h);
                if ha < lo_h {
                    s0 = s0.max(s);
                } else {
                    s1 = s1.min(s);
                }
            }
            if hi_h.is_finite() && (ha > hi_h || hb > hi_h) {
                let s = at(hi_h);
                if ha > hi_h {
                    s0 = s0.max(s);
                } else {
                    s1 = s1.min(s);
                }
            }
            if s0 > s1 {
                return None;
            }
            let (p, q) = (lerp(a, b, s0), lerp(a, b, s1));
            let (tp, tq) = (t(p), t(q));
            let (lo, hi) = (tp.min(tq).max(0.0), tp.max(tq).min(1.0));
            (lo <= hi).then_some([lo, hi])
        })
}

/// The intervals `[t0, t1]` of edge `index`'s parameter whose outward rays meet another edge
/// of the polygon: sorted, disjoint, within [0, 1].
///
/// ```
/// use grasp2d::{geometry::reach::blocked, Polygon};
/// // A convex outline: nothing blocks a finger coming along the inward normal.
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert!((0..4).all(|e| blocked(&square, e).is_empty()));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn blocked(poly: &Polygon, index: usize) -> Vec<[f64; 2]> {
    merged(spans(poly, index).collect())
}

/// `spans` sorted by their start and merged where they meet: sorted, disjoint intervals.
pub(crate) fn merged(mut spans: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    spans.sort_by(|x, y| x[0].total_cmp(&y[0]));
    let mut merged: Vec<[f64; 2]> = Vec::new();
    for s in spans {
        match merged.last_mut() {
            Some(m) if s[0] <= m[1] => m[1] = m[1].max(s[1]),
            _ => merged.push(s),
        }
    }
    merged
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// Whether the contact at parameter `t` of edge `index` is reachable: its outward ray meets
/// no other edge.
///
/// ```
/// use grasp2d::{geometry::reach::reachable, Polygon};
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert!(reachable(&square, 0, 0.5));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable(poly: &Polygon, index: usize, t: f64) -> bool {
    !spans(poly, index).any(|[lo, hi]| lo <= t && t <= hi)
}

/// The reachable parts of edge `index`, as intervals `[t0, t1]` of its parameter (sorted,
/// disjoint; the whole edge `[0, 1]` when nothing blocks it, empty when all is blocked). An
/// interval's ends are the limits of the reachable contacts (the end contacts themselves may
/// be grazed by a blocking edge).
///
/// ```
/// use grasp2d::{geometry::reach::reachable_intervals, Polygon};
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// assert_eq!(reachable_intervals(&square, 2), vec![[0.0, 1.0]]);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable_intervals(poly: &Polygon, index: usize) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    let mut start = 0.0;
    for [lo, hi] in blocked(poly, index) {
        if lo > start {
            out.push([start, lo]);
        }
        start = hi;
    }
    if start < 1.0 {
        out.push([start, 1.0]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A "C" opening to the right: outer 0..4 × 0..4, cavity 1..4 × 1..3.
    fn c_shape() -> Polygon {
        let v = vec![
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [4.0, 3.0],
            [4.0, 4.0],
            [0.0, 4.0],
        ];
        Polygon::new(v, None).unwrap()
    }

    #[test]
    fn convex_edges_are_reachable_everywhere() {
        let sq = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None).unwrap();
        for i in 0..4 {
            assert!(blocked(&sq, i).is_empty());
            assert_eq!(reachable_intervals(&sq, i), vec![[0.0, 1.0]]);
            assert!(reachable(&sq, i, 0.0) && reachable(&sq, i, 1.0));
        }
    }

    #[test]
    fn the_cavity_of_a_c() {
        let c = c_shape();
        // Edge 2 (4,1)→(1,1), the cavity's floor, faces up onto the ceiling (edge 4): blocked.
        assert_eq!(blocked(&c, 2), vec![[0.0, 1.0]]);
        assert!(reachable_intervals(&c, 2).is_empty());
        assert!(!reachable(&c, 4, 0.5));
        // Edge 3 (1,1)→(1,3), the back wall, faces the opening: free but for its two ends,
        // concave corners whose rays run along the floor and the ceiling.
        assert_eq!(blocked(&c, 3), vec![[0.0, 0.0], [1.0, 1.0]]);
        assert!(reachable(&c, 3, 0.5) && !reachable(&c, 3, 0.0) && !reachable(&c, 3, 1.0));
        assert_eq!(reachable_intervals(&c, 3), vec![[0.0, 1.0]]);
        // The outside is free, including the ends of the arms (edges 1 and 5).
        for i in [0, 1, 5, 6, 7] {
            assert!(blocked(&c, i).is_empty(), "edge {i}: {:?}", blocked(&c, i));
        }
    }

    #[test]
    fn a_partly_shadowed_edge() {
        // A step: the low roof (edge 2, y = 1 from x = 3 to 1) is shadowed where the top
        // block's overhang (edges 3–6, above x ∈ [1, 2]) lies over it: t ∈ [0.5, 1].
        let v = vec![
            [0.0, 0.0],
            [3.0, 0.0],
            [3.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [2.0, 2.0],
            [2.0, 3.0],
            [0.0, 3.0],
        ];
        let p = Polygon::new(v, None).unwrap();
        let b = blocked(&p, 2);
        assert_eq!(b.len(), 1);
        assert!((b[0][0] - 0.5).abs() < 1e-12 && b[0][1] == 1.0, "{b:?}");
        let r = reachable_intervals(&p, 2);
        assert_eq!(r.len(), 1);
        assert!(r[0][0] == 0.0 && (r[0][1] - 0.5).abs() < 1e-12);
    }
}
