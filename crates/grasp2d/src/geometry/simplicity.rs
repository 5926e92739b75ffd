//! Is a list of vertices a simple polygon? Repeated vertices and crossing edges, found in
//! O(n log n) (a grid hash and a Shamos–Hoey sweep), reporting the same first offending
//! pair as the double loops over all pairs would, so that errors name the same vertices;
//! and the whole check of one ring of a polygon (`check_ring`: repeats, folds, crossings,
//! zero area).

use crate::error::{Error, Result};
use crate::geometry::point::{cross, norm, sub, Point};
use crate::tolerances::{COLLINEAR, TOUCH, VERTEX};

/// Whether the closed segments `ab` and `cd` intersect (touching counts).
pub(crate) fn segments_intersect(a: Point, b: Point, c: Point, d: Point, eps: f64) -> bool {
    let d1 = cross(sub(b, a), sub(c, a));
    let d2 = cross(sub(b, a), sub(d, a));
    let d3 = cross(sub(d, c), sub(a, c));
    let d4 = cross(sub(d, c), sub(b, c));
    let straddles = |x: f64, y: f64| (x > eps && y < -eps) || (x < -eps && y > eps);
    if straddles(d1, d2) && straddles(d3, d4) {
        return true;
    }
    let on_segment = |p: Point, q: Point, r: Point, dd: f64| {
        dd.abs() <= eps
            && r[0] >= p[0].min(q[0]) - eps.sqrt()
            && r[0] <= p[0].max(q[0]) + eps.sqrt()
            && r[1] >= p[1].min(q[1]) - eps.sqrt()
            && r[1] <= p[1].max(q[1]) + eps.sqrt()
    };
    on_segment(a, b, c, d1)
        || on_segment(a, b, d, d2)
        || on_segment(c, d, a, d3)
        || on_segment(c, d, b, d4)
}

/// The first pair `(i, j)`, `i < j` (in the order of a double loop over `i` then `j`), of
/// vertices at most `tol` apart, or `None`. Vertices are hashed into square cells of side
/// `2·tol`, so only the 3 × 3 cells around a vertex can hold its close neighbours: O(n) expected.
pub(crate) fn first_repeated_vertex(v: &[Point], tol: f64, min: Point) -> Option<(usize, usize)> {
    use std::collections::HashMap;
    // Cells of 2·tol: two close vertices are half a cell apart, so the rounding of the cell
    // coordinates below (relative 2ε of at most 10¹²) cannot put them two cells apart. A `tol`
    // that underflowed to 0 (subnormal extent) only has exact repeats to find.
    let cell_size = if tol > 0.0 {
        2.0 * tol
    } else {
        f64::MIN_POSITIVE
    };
    // (x − min)/cell ≤ extent/(2·tol) = 5·10¹¹ (or saturates for a subnormal extent): fits in i64.
    let cell = |p: Point| {
        (
            ((p[0] - min[0]) / cell_size).floor() as i64,
            ((p[1] - min[1]) / cell_size).floor() as i64,
        )
    };
    let mut cells: HashMap<(i64, i64), Vec<usize>> = HashMap::with_capacity(v.len());
    for (i, &p) in v.iter().enumerate() {
        cells.entry(cell(p)).or_default().push(i); // indices ascending in every cell
    }
    for (i, &p) in v.iter().enumerate() {
        let (cx, cy) = cell(p);
        let mut best: Option<usize> = None;
        for dx in -1..=1_i64 {
            for dy in -1..=1_i64 {
                let key = (cx.saturating_add(dx), cy.saturating_add(dy));
                let Some(list) = cells.get(&key) else {
                    continue;
                };
                let start = list.partition_point(|&j| j <= i);
                if let Some(&j) = list[start..].iter().find(|&&j| norm(sub(p, v[j])) <= tol) {
                    best = Some(best.map_or(j, |b| b.min(j)));
                }
            }
        }
        if let Some(j) = best {
            return Some((i, j));
        }
    }
    None
}

/// Whether a Shamos–Hoey sweep finds two non-adjacent edges that [`segments_intersect`] flags
/// (O(n log n) comparisons; the status is a sorted `Vec`, so inserting moves its tail). The
/// status is ordered with exact orientations (`robust::orient2d`); until two edges cross, the
/// leftmost crossing pair is neighbours in it at some event, so a simple polygon sweeps
/// through with nothing flagged. `true` also when the sweep cannot decide (a zero-length
/// edge): the caller then finds the pair with [`first_intersecting_edges`].
pub(crate) fn sweep_flags_an_intersection(v: &[Point], eps: f64) -> bool {
    use robust::{orient2d, Coord};
    use std::cmp::Ordering;
    let n = v.len();
    let lex = |p: Point, q: Point| p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]));
    // Each edge from its lexicographically smaller ("left") end to its larger one.
    let mut seg: Vec<(Point, Point)> = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        match lex(a, b) {
            Ordering::Less => seg.push((a, b)),
            Ordering::Greater => seg.push((b, a)),
            Ordering::Equal => return true,
        }
    }
    let c = |p: Point| Coord { x: p[0], y: p[1] };
    let orient = |s: (Point, Point), p: Point| orient2d(c(s.0), c(s.1), c(p));
    // Whether edge `b` lies above edge `a` where both are under the sweep line.
    let above = |a: usize, b: usize| -> bool {
        let (sa, sb) = (seg[a], seg[b]);
        let (o1, o2) = (orient(sa, sb.0), orient(sa, sb.1));
        if o1 >= 0.0 && o2 >= 0.0 && (o1 > 0.0 || o2 > 0.0) {
            return true;
        }
        if o1 <= 0.0 && o2 <= 0.0 && (o1 < 0.0 || o2 < 0.0) {
            return false;
        }
        if o1 == 0.0 && o2 == 0.0 {
            return b > a; // collinear: any fixed order (they overlap or are flagged anyway)
        }
        // `b` straddles `a`'s line: decide by the side of `a` relative to `b`'s line.
        let (o3, o4) = (orient(sb, sa.0), orient(sb, sa.1));
        if o3 <= 0.0 && o4 <= 0.0 {
            return true;
        }
        if o3 >= 0.0 && o4 >= 0.0 {
            return false;
        }
        o1 > 0.0 // a crossing: flagged by its neighbours' test, any answer will do
    };
    let flagged = |a: usize, b: usize| {
        let (i, j) = (a.min(b), a.max(b));
        !(j == i + 1 || (i == 0 && j == n - 1))
            && segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps)
    };
    // Events: (point, 0 = insert / 1 = delete, edge); inserts first at a common point.
    let mut events: Vec<(Point, u8, usize)> = Vec::with_capacity(2 * n);
    for (k, s) in seg.iter().enumerate() {
        events.push((s.0, 0, k));
        events.push((s.1, 1, k));
    }
    events.sort_by(|x, y| lex(x.0, y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut status: Vec<usize> = Vec::new();
    for &(_, kind, k) in &events {
        if kind == 0 {
            let pos = status.partition_point(|&a| above(a, k));
            status.insert(pos, k);
            if pos > 0 && flagged(status[pos - 1], k) {
                return true;
            }
            if pos + 1 < status.len() && flagged(status[pos + 1], k) {
                return true;
            }
        } else {
            let guess = status.partition_point(|&a| a != k && above(a, k));
            let pos = match status.get(guess) {
                Some(&a) if a == k => guess,
                // The order is inconsistent (an unflagged crossing): find the edge directly.
                _ => match status.iter().position(|&a| a == k) {
                    Some(p) => p,
                    None => return true,
                },
            };
            status.remove(pos);
            if pos > 0 && pos < status.len() && flagged(status[pos - 1], status[pos]) {
                return true;
            }
        }
    }
    false
}

/// The first pair `(i, j)`, `i < j`, of non-adjacent edges that [`segments_intersect`] flags,
/// or `None`: the answer of the double loop over all pairs, found by a sweep over the edges'
/// bounding boxes (sorted by their left side; only boxes that overlap, inflated by `pad`, are
/// tested). `pad` must cover what `segments_intersect` counts as touching.
pub(crate) fn first_intersecting_edges(v: &[Point], eps: f64, pad: f64) -> Option<(usize, usize)> {
    let n = v.len();
    let boxes: Vec<[f64; 4]> = (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            [
                a[0].min(b[0]) - pad,
                a[0].max(b[0]) + pad,
                a[1].min(b[1]) - pad,
                a[1].max(b[1]) + pad,
            ]
        })
        .collect();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| boxes[a][0].total_cmp(&boxes[b][0]));
    let mut active: Vec<usize> = Vec::new();
    let mut best: Option<(usize, usize)> = None;
    for &k in &order {
        let bk = boxes[k];
        active.retain(|&a| boxes[a][1] >= bk[0]);
        for &a in &active {
            let ba = boxes[a];
            if ba[2] > bk[3] || bk[2] > ba[3] {
                continue;
            }
            let (i, j) = (a.min(k), a.max(k));
            // Adjacent edges share a vertex and are checked by the collinearity test.
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue;
            }
            if best.is_some_and(|b| b <= (i, j)) {
                continue;
            }
            if segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps) {
                best = Some((i, j));
            }
        }
        active.push(k);
    }
    best
}

/// Check one ring (`name` is `polygon` or `polygon.holes[k]`; vertex fields `{name}[i]`) with
/// tolerances from `extent` (the exterior's) and `min` (the corner its vertex grid starts at).
pub(crate) fn check_ring(vertices: &[Point], name: &str, extent: f64, min: Point) -> Result<()> {
    let n = vertices.len();
    let len_tol = extent * VERTEX;
    if let Some((i, j)) = first_repeated_vertex(vertices, len_tol, min) {
        return Err(Error::invalid(
            format!("{name}[{j}]"),
            format!("repeats vertex {i} ({:?})", vertices[i]),
        ));
    }
    for i in 0..n {
        let prev = vertices[(i + n - 1) % n];
        let cur = vertices[i];
        let next = vertices[(i + 1) % n];
        let a = sub(cur, prev);
        let b = sub(next, cur);
        if cross(a, b).abs() <= COLLINEAR * norm(a) * norm(b) {
            return Err(Error::invalid(
                format!("{name}[{i}]"),
                "is collinear with its two neighbours (a folded-back corner: the boundary turns back on itself)",
            ));
        }
    }
    let area_eps = extent * extent * TOUCH;
    // Boxes padded well beyond what `segments_intersect` counts as touching (√area_eps).
    // The sweep clears simple polygons in O(n log n); when it flags a pair, the box sweep
    // names the first pair of all.
    if sweep_flags_an_intersection(vertices, area_eps) {
        if let Some((i, j)) = first_intersecting_edges(vertices, area_eps, extent * 1e-10) {
            return Err(Error::invalid(
                name,
                format!("is not simple: edge {i} intersects edge {j}"),
            ));
        }
    }
    if twice_signed_area(vertices).abs() <= extent * extent * VERTEX {
        return Err(Error::invalid(name, "has zero area"));
    }
    Ok(())
}

/// Twice the signed area (positive counter-clockwise), by the shoelace formula on the
/// vertices minus vertex 0: the products are of the polygon's size, not of its coordinates',
/// so nothing cancels when the polygon lies far from the origin.
pub(crate) fn twice_signed_area(v: &[Point]) -> f64 {
    let o = v[0];
    let n = v.len();
    (0..n)
        .map(|i| cross(sub(v[i], o), sub(v[(i + 1) % n], o)))
        .sum()
}

/// The area centroid; `twice_area` is [`twice_signed_area`] of `v`.
#[cfg(test)]
pub(crate) fn area_centroid(v: &[Point], twice_area: f64) -> Point {
    let n = v.len();
    // Relative to the first vertex, like `twice_signed_area`: the moments are of the
    // polygon's size and only the final sum `o + …` rounds to the coordinates' resolution.
    let o = v[0];
    let (mut cx, mut cy) = (0.0, 0.0);
    for i in 0..n {
        let p = sub(v[i], o);
        let q = sub(v[(i + 1) % n], o);
        let w = cross(p, q);
        cx += (p[0] + q[0]) * w;
        cy += (p[1] + q[1]) * w;
    }
    [
        o[0] + cx / (3.0 * twice_area),
        o[1] + cy / (3.0 * twice_area),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    type Pair = Option<(usize, usize)>;

    /// The double loops the sweeps replaced: the reference for the first pair reported.
    fn brute_pairs(v: &[Point], tol: f64, eps: f64) -> (Pair, Pair) {
        let n = v.len();
        let rep = (0..n)
            .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
            .find(|&(i, j)| norm(sub(v[i], v[j])) <= tol);
        let int = (0..n)
            .flat_map(|i| ((i + 1)..n).map(move |j| (i, j)))
            .filter(|&(i, j)| !(j == i + 1 || (i == 0 && j == n - 1)))
            .find(|&(i, j)| segments_intersect(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n], eps));
        (rep, int)
    }

    #[test]
    fn sweeps_report_the_pairs_of_the_double_loops() {
        const CASES: usize = 2000;
        let (mut checked, mut crossing) = (0, 0);
        let mut rng = crate::test_rng::Rng::new(2024);
        for case in 0..CASES {
            let n = 3 + (rng.next() * 40.0) as usize;
            let size = 10f64.powf(rng.range(-3.0, 3.0));
            let shift = 10f64.powf(rng.range(0.0, 9.0));
            let grid = rng.next() < 0.5; // grid points (4 × 4): many exact repeats and touches
            let mut v: Vec<Point> = (0..n)
                .map(|_| {
                    let (x, y) = if grid {
                        ((rng.next() * 4.0).floor(), (rng.next() * 4.0).floor())
                    } else {
                        (rng.next(), rng.next())
                    };
                    [shift + size * x, shift + size * y]
                })
                .collect();
            if grid && rng.next() < 0.5 {
                // Distinct grid points: touching and collinear overlapping edges, no repeats.
                let mut distinct: Vec<Point> = Vec::new();
                for p in v {
                    if !distinct.contains(&p) {
                        distinct.push(p);
                    }
                }
                v = distinct;
                if v.len() < 3 {
                    continue;
                }
            } else if rng.next() < 0.3 {
                // A star-shaped (simple) polygon, sometimes with a near-repeat.
                v = (0..n)
                    .map(|k| {
                        let a = std::f64::consts::TAU * k as f64 / n as f64;
                        let r = size * rng.range(0.5, 1.0);
                        [shift + r * a.cos(), shift + r * a.sin()]
                    })
                    .collect();
                if rng.next() < 0.3 {
                    let k = (rng.next() * (n - 1) as f64) as usize;
                    v[k + 1] = [v[k][0] + size * 1e-13, v[k][1]];
                }
            }
            let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
            for p in &v {
                for k in 0..2 {
                    lo[k] = lo[k].min(p[k]);
                    hi[k] = hi[k].max(p[k]);
                }
            }
            let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
            let (tol, eps) = (extent * 1e-12, extent * extent * 1e-24);
            let (rep, int) = brute_pairs(&v, tol, eps);
            assert_eq!(
                first_repeated_vertex(&v, tol, lo),
                rep,
                "case {case}: {v:?}"
            );
            assert_eq!(
                first_intersecting_edges(&v, eps, extent * 1e-10),
                int,
                "case {case}: {v:?}"
            );
            // On what `Polygon::new` gives it (no repeated vertex, no collinear corner), the
            // O(n log n) sweep flags exactly the polygons with a flagged pair.
            let n = v.len();
            let corner = (0..n).any(|i| {
                let a = sub(v[i], v[(i + n - 1) % n]);
                let b = sub(v[(i + 1) % n], v[i]);
                cross(a, b).abs() <= 1e-12 * norm(a) * norm(b)
            });
            if rep.is_none() && !corner {
                checked += 1;
                crossing += usize::from(int.is_some());
                let sweep = sweep_flags_an_intersection(&v, eps);
                assert_eq!(sweep, int.is_some(), "case {case}: {int:?} in {v:?}");
            }
        }
        // Both kinds are exercised.
        assert!(
            crossing > CASES / 20 && checked - crossing > CASES / 20,
            "{checked} {crossing}"
        );
    }
}
