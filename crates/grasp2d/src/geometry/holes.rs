//! Holes of a polygon (issue 10, "Holes"; docs/conventions.md, "Holes"): the checks that make
//! the exterior and its holes one region, and the area and centre of mass of that region.
//!
//! A region with holes is valid when every ring is simple ([`crate::Polygon::with_holes`]
//! checks each one), no two rings cross or touch (a vertex within `TOUCH` × E²/ℓ of an edge of
//! length ℓ, E the extent, as edges of one ring are), every hole lies strictly inside the exterior and no hole lies inside another.
//! Both are decided by one Shamos–Hoey sweep over every ring's edges
//! (`geometry/sweep.rs`): O(n log n) for n edges, however they are laid out. When two
//! rings meet, the pair the errors name (the lowest later ring, then the lowest earlier one) is
//! found by bisection over the rings with the same sweep, O(n log n log r) for r rings; with no
//! two rings meeting, the sweep's nesting of the rings decides inside and outside.
//!
//! The area is the exterior's minus the holes'; the first moments likewise, each ring's
//! shoelace sums taken relative to one origin (exterior vertex 0), so the products are of the
//! object's size and nothing cancels far from the origin (docs/robustness.md).

use crate::error::{Error, Result};
use crate::geometry::point::{cross, sub, Point};
use crate::geometry::simplicity::segments_intersect;
use crate::geometry::sweep::{sweep_rings, Sweep};
use crate::tolerances::TOUCH;

/// Check the holes against the exterior and each other; each hole is already a valid ring
/// ([`crate::Polygon::with_holes`] checks it as it checks the exterior). Errors name
/// `polygon.holes[k]`.
pub(crate) fn check_holes(exterior: &[Point], holes: &[Vec<Point>], extent: f64) -> Result<()> {
    if holes.is_empty() {
        return Ok(());
    }
    let eps = extent * extent * TOUCH;
    let mut rings: Vec<&[Point]> = vec![exterior];
    rings.extend(holes.iter().map(Vec::as_slice));
    let parent = match sweep_rings(&rings, eps) {
        Sweep::Apart { parent } => parent,
        Sweep::Meets(_) => {
            let (a, b) = first_meeting_pair(&rings, eps, extent * 1e-10);
            return Err(meeting_error(a, b));
        }
    };
    nesting_errors(&parent)
}

/// The error of rings `a < b` that cross or touch.
fn meeting_error(a: usize, b: usize) -> Error {
    let other = if a == 0 {
        "the exterior".to_string()
    } else {
        format!("polygon.holes[{}]", a - 1)
    };
    Error::invalid(
        format!("polygon.holes[{}]", b - 1),
        format!("crosses or touches {other} (holes must lie strictly inside the exterior, apart from each other)"),
    )
}

/// The first hole (by index) outside the exterior or inside another hole, from `parent[r]`, the
/// ring directly enclosing ring `r` (0 the exterior, `k + 1` hole `k`). The holes enclosing a
/// hole are its ancestors; the error names the lowest-numbered one.
fn nesting_errors(parent: &[Option<usize>]) -> Result<()> {
    let n = parent.len();
    // known[r] = (ring r lies inside the exterior, the lowest hole enclosing it). A parent
    // starts before its child in the sweep, so the chains have no cycle; `n` bounds them anyway.
    let mut known: Vec<Option<(bool, Option<usize>)>> = vec![None; n];
    for r in 0..n {
        let mut chain = Vec::new();
        let mut q = Some(r);
        while let Some(c) = q {
            if known[c].is_some() || chain.len() > n {
                break;
            }
            chain.push(c);
            q = parent[c];
        }
        for &c in chain.iter().rev() {
            known[c] = Some(match parent[c] {
                None => (false, None),
                Some(p) => {
                    let (inside, lowest) = known[p].unwrap_or((false, None));
                    if p == 0 {
                        (true, lowest)
                    } else {
                        (inside, Some(lowest.map_or(p - 1, |l| l.min(p - 1))))
                    }
                }
            });
        }
    }
    for (k, value) in known.iter().enumerate().skip(1) {
        let (inside, lowest) = value.unwrap_or((false, None));
        if !inside {
            return Err(Error::invalid(
                format!("polygon.holes[{}]", k - 1),
                "lies outside the exterior",
            ));
        }
        if let Some(l) = lowest {
            return Err(Error::invalid(
                format!("polygon.holes[{}]", k - 1),
                format!("lies inside polygon.holes[{l}] (holes must be disjoint)"),
            ));
        }
    }
    Ok(())
}

/// The pair of rings `(a, b)`, `a < b`, that meet, the lowest later ring `b` and then the
/// lowest earlier one `a` (the pair [`first_meeting_rings`] reports), by bisection with the
/// sweep: the lowest `b` whose rings `0..=b` meet, then the lowest `a` whose rings `0..=a` meet
/// ring `b` (rings `0..b` are apart, so the pair the last sweep flags is `(a, b)`). Should a
/// sweep not decide (an order made inconsistent by rounding), the box sweep over every ring
/// does (quadratic in the worst case, as it was before the sweep).
fn first_meeting_pair(rings: &[&[Point]], eps: f64, pad: f64) -> (usize, usize) {
    let sweep = |subset: Vec<&[Point]>| match sweep_rings(&subset, eps) {
        Sweep::Meets(pair) => Some(pair),
        Sweep::Apart { .. } => None,
    };
    let lowest = |lo: usize, hi: usize, test: &dyn Fn(usize) -> bool| {
        let (mut lo, mut hi) = (lo, hi);
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if test(mid) {
                hi = mid;
            } else {
                lo = mid + 1;
            }
        }
        lo
    };
    let r = rings.len();
    if r < 2 {
        return (0, 1); // not reached: check_holes sweeps only with holes
    }
    let b = lowest(1, r - 1, &|b| sweep(rings[..=b].to_vec()).is_some());
    let with_b = |a: usize| {
        let mut subset = rings[..=a].to_vec();
        subset.push(rings[b]);
        sweep(subset)
    };
    let a = lowest(0, b - 1, &|a| with_b(a).is_some());
    // In the last subset, ring b is ring a + 1: the pair flagged must be (a, b).
    if with_b(a) == Some(Some((a, a + 1))) {
        return (a, b);
    }
    first_meeting_rings(rings, eps, pad).unwrap_or((a, b))
}

/// The first pair of rings `(a, b)`, `a < b`, with edges that intersect or touch, by a sweep
/// over the edges' x-intervals (padded by `pad`).
pub(crate) fn first_meeting_rings(
    rings: &[&[Point]],
    eps: f64,
    pad: f64,
) -> Option<(usize, usize)> {
    struct Seg {
        ring: usize,
        a: Point,
        b: Point,
        lo: [f64; 2],
        hi: [f64; 2],
    }
    let mut segs: Vec<Seg> = Vec::new();
    for (r, ring) in rings.iter().enumerate() {
        let n = ring.len();
        for i in 0..n {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            segs.push(Seg {
                ring: r,
                a,
                b,
                lo: [a[0].min(b[0]) - pad, a[1].min(b[1]) - pad],
                hi: [a[0].max(b[0]) + pad, a[1].max(b[1]) + pad],
            });
        }
    }
    segs.sort_by(|x, y| x.lo[0].total_cmp(&y.lo[0]));
    let mut active: Vec<usize> = Vec::new();
    let mut found: Option<(usize, usize)> = None;
    for (j, s) in segs.iter().enumerate() {
        active.retain(|&i| segs[i].hi[0] >= s.lo[0]);
        for &i in &active {
            let t = &segs[i];
            if t.ring != s.ring
                && t.lo[1] <= s.hi[1]
                && s.lo[1] <= t.hi[1]
                && segments_intersect(t.a, t.b, s.a, s.b, eps)
            {
                let pair = (t.ring.min(s.ring), t.ring.max(s.ring));
                // The pair with the lowest later ring, then the lowest earlier one.
                if found.is_none_or(|f| (pair.1, pair.0) < (f.1, f.0)) {
                    found = Some(pair);
                }
            }
        }
        active.push(j);
    }
    found
}

/// Twice the signed area and the first moments (Σ (p + q)·(p × q)) of ring `v`, relative to `o`.
fn ring_moments(v: &[Point], o: Point) -> (f64, [f64; 2]) {
    let n = v.len();
    let (mut a, mut mx, mut my) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let p = sub(v[i], o);
        let q = sub(v[(i + 1) % n], o);
        let w = cross(p, q);
        a += w;
        mx += (p[0] + q[0]) * w;
        my += (p[1] + q[1]) * w;
    }
    (a, [mx, my])
}

/// Twice the area of the region (exterior minus holes, each ring's orientation whatever it is)
/// and its first moments relative to `o`: the centroid is `o + moment / (3 · twice_area)`.
pub(crate) fn region_moments(
    exterior: &[Point],
    holes: &[Vec<Point>],
    o: Point,
) -> (f64, [f64; 2]) {
    let (a, m) = ring_moments(exterior, o);
    let s = a.signum();
    let (mut area, mut moment) = (s * a, [s * m[0], s * m[1]]);
    for h in holes {
        let (a, m) = ring_moments(h, o);
        let s = a.signum();
        area -= s * a;
        moment[0] -= s * m[0];
        moment[1] -= s * m[1];
    }
    (area, moment)
}

#[cfg(test)]
mod tests {
    use crate::Polygon;

    fn square(c: [f64; 2], r: f64) -> Vec<[f64; 2]> {
        vec![
            [c[0] - r, c[1] - r],
            [c[0] + r, c[1] - r],
            [c[0] + r, c[1] + r],
            [c[0] - r, c[1] + r],
        ]
    }

    #[test]
    fn a_plate_with_a_hole() {
        let hole: Vec<_> = square([1.0, 0.0], 0.5).into_iter().rev().collect();
        let p = Polygon::with_holes(square([0.0, 0.0], 2.0), vec![hole], None).unwrap();
        // 16 − 1 = 15; centroid: −1·(1, 0)/15.
        assert!((p.area() - 15.0).abs() < 1e-12);
        let c = p.center_of_mass();
        assert!(
            (c[0] + 1.0 / 15.0).abs() < 1e-12 && c[1].abs() < 1e-12,
            "{c:?}"
        );
        assert_eq!(p.len(), 8);
        // Hole edge 4 runs (0.5, 0.5) → (1.5, 0.5) (given clockwise): its material is above.
        let e = p.edge(4);
        assert_eq!((e.ring, e.start, e.end), (1, [0.5, 0.5], [1.5, 0.5]));
        assert!((e.alpha - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // Given counter-clockwise, the same normals.
        let p2 = Polygon::with_holes(square([0.0, 0.0], 2.0), vec![square([1.0, 0.0], 0.5)], None)
            .unwrap();
        // Edge 4 there is the hole's bottom (0.5, −0.5) → (1.5, −0.5): material below.
        assert!((p2.edge(4).alpha - 1.5 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(p2.next_edge(7), 4);
        assert_eq!(p2.next_edge(3), 0);
        assert_eq!(p2.nearest_edge([1.0, 0.4]), (6, 0.5, 0.09999999999999998));
        assert_eq!(p2.nearest_edge([0.5, 0.5]), (7, 0.0, 0.0));
    }

    #[test]
    fn bad_holes_are_named() {
        let ext = square([0.0, 0.0], 2.0);
        let err = |holes: Vec<Vec<[f64; 2]>>| {
            Polygon::with_holes(ext.clone(), holes, None)
                .unwrap_err()
                .to_string()
        };
        assert!(err(vec![square([5.0, 0.0], 0.5)]).starts_with("polygon.holes[0]: lies outside"));
        let e = err(vec![square([1.8, 0.0], 0.5)]);
        assert!(
            e.starts_with("polygon.holes[0]: crosses or touches the exterior"),
            "{e}"
        );
        // Touching the exterior at x = 2.
        let e = err(vec![square([1.5, 0.0], 0.5)]);
        assert!(
            e.starts_with("polygon.holes[0]: crosses or touches the exterior"),
            "{e}"
        );
        let e = err(vec![square([0.0, 0.0], 0.5), square([0.5, 0.5], 0.5)]);
        assert!(
            e.starts_with("polygon.holes[1]: crosses or touches polygon.holes[0]"),
            "{e}"
        );
        let e = err(vec![square([0.0, 0.0], 1.0), square([0.0, 0.0], 0.5)]);
        assert!(
            e.starts_with("polygon.holes[1]: lies inside polygon.holes[0]"),
            "{e}"
        );
        let e = err(vec![vec![[0.0, 0.0], [1.0, 0.0]]]);
        assert!(e.starts_with("polygon.holes[0]: needs at least 3"), "{e}");
        let e = err(vec![vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]]);
        assert!(e.starts_with("polygon.holes[0]: is not simple"), "{e}");
        let e = err(vec![vec![[0.0, 0.0], [f64::NAN, 1.0], [1.0, 0.0]]]);
        assert!(e.starts_with("polygon.holes[0][1][0]"), "{e}");
        let e = err(vec![vec![[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [0.0, 1.0]]]);
        assert!(e.starts_with("polygon.holes[0][1]: is collinear"), "{e}");
    }
}
