//! Queries on a bare ring, a closed list of points that need not be a valid [`Polygon`] (a
//! traced contour, a drawing's loop): its signed area, and where a point lies against it or
//! against a polygon's region (issue 25, item 4: the Python package asks the core instead of
//! its own shoelace and its own point-in-polygon test).
//!
//! * [`signed_area`] — the shoelace formula, relative to the first point (as
//!   [`Polygon::area`]), positive for a counter-clockwise ring;
//! * [`locate`] — inside, on the boundary or outside a ring, **decided exactly**: the winding
//!   number of the ring about the point (Sunday's crossing rule: an upward edge with the point
//!   strictly left of it counts +1, a downward edge with the point strictly right −1, each edge
//!   half-open in y), every side decided by Shewchuk's exact `orient2d` (`robust`), and the
//!   point on the boundary when it lies exactly on an edge (`orient2d` zero, within the edge's
//!   bounding box). Inside means a non-zero winding number (the same as the even-odd rule for
//!   a simple ring);
//! * [`locate_in`] — the same for a polygon's region: on a ring's boundary, else inside when
//!   inside the exterior and no hole.

use crate::error::{finite, Result};
use crate::geometry::point::Point;
use crate::geometry::polygon::Polygon;
use crate::geometry::simplicity::twice_signed_area;
use robust::{orient2d, Coord};

/// Where a point lies against a ring or a region.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Location {
    /// Strictly inside.
    Inside,
    /// Exactly on an edge or a vertex.
    Boundary,
    /// Strictly outside.
    Outside,
}

/// The ring's coordinates checked finite (`name[i][0]`, `name[i][1]` otherwise).
fn check(ring: &[Point], name: &str) -> Result<()> {
    for (i, v) in ring.iter().enumerate() {
        finite(format!("{name}[{i}][0]"), v[0])?;
        finite(format!("{name}[{i}][1]"), v[1])?;
    }
    Ok(())
}

/// The signed area of the ring `ring` (positive counter-clockwise; 0 for fewer than three
/// points), by the shoelace formula relative to its first point; a closing repeat of the first
/// point changes nothing. Errors name `ring[i][0]` for a coordinate that is not finite.
///
/// ```
/// use grasp2d::geometry::ring::signed_area;
/// let square = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
/// assert_eq!(signed_area(&square).unwrap(), 4.0);
/// let clockwise: Vec<_> = square.iter().rev().copied().collect();
/// assert_eq!(signed_area(&clockwise).unwrap(), -4.0);
/// ```
pub fn signed_area(ring: &[Point]) -> Result<f64> {
    check(ring, "ring")?;
    if ring.len() < 3 {
        return Ok(0.0);
    }
    Ok(0.5 * twice_signed_area(ring))
}

/// Where `p` lies against the ring `ring` (see the module docs; a ring of fewer than three
/// points has no inside: `p` is on it or outside). Errors name `ring[i][0]` or `point[0]`
/// for a coordinate that is not finite.
///
/// ```
/// use grasp2d::geometry::ring::{locate, Location};
/// let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// assert_eq!(locate(&square, [0.5, 0.5]).unwrap(), Location::Inside);
/// assert_eq!(locate(&square, [1.0, 0.3]).unwrap(), Location::Boundary);
/// assert_eq!(locate(&square, [1.5, 0.5]).unwrap(), Location::Outside);
/// ```
pub fn locate(ring: &[Point], p: Point) -> Result<Location> {
    check(ring, "ring")?;
    finite("point[0]", p[0])?;
    finite("point[1]", p[1])?;
    Ok(locate_checked(ring, p))
}

/// [`locate`] on coordinates known to be finite.
fn locate_checked(ring: &[Point], p: Point) -> Location {
    let n = ring.len();
    let at = |v: Point| Coord { x: v[0], y: v[1] };
    let q = at(p);
    let mut winding = 0i64;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let side = orient2d(at(a), at(b), q);
        if side == 0.0
            && a[0].min(b[0]) <= p[0]
            && p[0] <= a[0].max(b[0])
            && a[1].min(b[1]) <= p[1]
            && p[1] <= a[1].max(b[1])
        {
            return Location::Boundary;
        }
        if a[1] <= p[1] {
            if b[1] > p[1] && side > 0.0 {
                winding += 1;
            }
        } else if b[1] <= p[1] && side < 0.0 {
            winding -= 1;
        }
    }
    if winding != 0 {
        Location::Inside
    } else {
        Location::Outside
    }
}

/// Where `p` lies against the region of `polygon` (its exterior minus its holes): on the
/// boundary of any ring, else inside when inside the exterior and outside every hole. Errors
/// name `point[0]` or `point[1]` for a coordinate that is not finite.
///
/// ```
/// use grasp2d::geometry::ring::{locate_in, Location};
/// use grasp2d::Polygon;
/// let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
/// let hole = vec![[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]];
/// let p = Polygon::with_holes(outer, vec![hole], None).unwrap();
/// assert_eq!(locate_in(&p, [1.5, 1.5]).unwrap(), Location::Outside);
/// assert_eq!(locate_in(&p, [3.0, 3.0]).unwrap(), Location::Inside);
/// assert_eq!(locate_in(&p, [2.0, 1.5]).unwrap(), Location::Boundary);
/// ```
pub fn locate_in(polygon: &Polygon, p: Point) -> Result<Location> {
    finite("point[0]", p[0])?;
    finite("point[1]", p[1])?;
    match locate_checked(polygon.vertices(), p) {
        Location::Inside => {}
        other => return Ok(other),
    }
    for hole in polygon.holes() {
        match locate_checked(hole, p) {
            Location::Outside => {}
            Location::Inside => return Ok(Location::Outside),
            Location::Boundary => return Ok(Location::Boundary),
        }
    }
    Ok(Location::Inside)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Even-odd ray casting to +x, in exact rationals of the (dyadic) test coordinates: i128
    /// numerators over a common power of two.
    fn brute(ring: &[Point], p: Point) -> Location {
        let s = |x: f64| (x * 1_048_576.0) as i128; // the test's points: multiples of 1/2048
        let (px, py) = (s(p[0]), s(p[1]));
        let n = ring.len();
        let mut inside = false;
        for i in 0..n {
            let (ax, ay) = (s(ring[i][0]), s(ring[i][1]));
            let (bx, by) = (s(ring[(i + 1) % n][0]), s(ring[(i + 1) % n][1]));
            let cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
            let within =
                ax.min(bx) <= px && px <= ax.max(bx) && ay.min(by) <= py && py <= ay.max(by);
            if cross == 0 && within {
                return Location::Boundary;
            }
            if (ay > py) != (by > py) {
                // x of the edge at height py, compared with px: (px - ax)(by - ay) < (bx - ax)(py - ay)
                let lhs = (px - ax) * (by - ay);
                let rhs = (bx - ax) * (py - ay);
                if (by > ay && lhs < rhs) || (by < ay && lhs > rhs) {
                    inside = !inside;
                }
            }
        }
        if inside {
            Location::Inside
        } else {
            Location::Outside
        }
    }

    #[test]
    fn locate_matches_exact_ray_casting_on_random_star_rings() {
        let mut rng = crate::test_rng::Rng::new(25);
        for _ in 0..200 {
            let n = 3 + (rng.next() * 12.0) as usize;
            // A star-shaped ring on a 1/1024 lattice (simple), points on and off it.
            let ring: Vec<Point> = (0..n)
                .map(|k| {
                    let a = std::f64::consts::TAU * (k as f64 + 0.3 * rng.next()) / n as f64;
                    let r = 1.0 + 3.0 * rng.next();
                    [
                        (r * a.cos() * 1024.0).round() / 1024.0,
                        (r * a.sin() * 1024.0).round() / 1024.0,
                    ]
                })
                .collect();
            for k in 0..40 {
                let p = if k % 4 == 0 {
                    ring[k % n] // a vertex
                } else if k % 4 == 1 {
                    let (a, b) = (ring[k % n], ring[(k + 1) % n]);
                    [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0] // an edge's middle (dyadic)
                } else {
                    [
                        ((rng.next() * 10.0 - 5.0) * 64.0).round() / 64.0,
                        ((rng.next() * 10.0 - 5.0) * 64.0).round() / 64.0,
                    ]
                };
                assert_eq!(locate(&ring, p).unwrap(), brute(&ring, p), "{ring:?} {p:?}");
            }
        }
    }

    #[test]
    fn degenerate_rings_and_bad_points() {
        assert_eq!(locate(&[], [0.0, 0.0]).unwrap(), Location::Outside);
        assert_eq!(
            locate(&[[1.0, 1.0]], [1.0, 1.0]).unwrap(),
            Location::Boundary
        );
        let segment = [[0.0, 0.0], [2.0, 0.0]];
        assert_eq!(locate(&segment, [1.0, 0.0]).unwrap(), Location::Boundary);
        assert_eq!(locate(&segment, [1.0, 1e-300]).unwrap(), Location::Outside);
        assert_eq!(signed_area(&segment).unwrap(), 0.0);
        let e = locate(&segment, [f64::NAN, 0.0]).unwrap_err().to_string();
        assert!(e.starts_with("point[0]:"), "{e}");
        let e = signed_area(&[[0.0, 0.0], [1.0, f64::INFINITY], [0.0, 1.0]])
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("ring[1][1]:"), "{e}");
        // A point a hair off an edge far from the origin: decided exactly.
        let far = [
            [1e9, 1e9],
            [1e9 + 1.0, 1e9],
            [1e9 + 1.0, 1e9 + 1.0],
            [1e9, 1e9 + 1.0],
        ];
        let just_in = [1e9 + 0.5, 1e9 + f64::EPSILON * 1e9];
        assert_eq!(locate(&far, just_in).unwrap(), Location::Inside);
        assert_eq!(locate(&far, [1e9 + 0.5, 1e9]).unwrap(), Location::Boundary);
    }
}
