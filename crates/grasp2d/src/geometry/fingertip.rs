//! Which contacts a round fingertip can reach (issue 22, item 3; docs/gripper.md, "Round
//! fingertips").
//!
//! A fingertip is a disc of radius r. Touching the boundary at p on an edge, its centre sits
//! at c = p + r·n (n the edge's outward unit normal) and it touches the edge tangentially.
//! Coming from outside along −n, it sweeps the half-stadium S(p): every point within r of the
//! ray {c + s·n : s ≥ 0}. The contact is reachable when no other edge of the object (and no
//! obstacle segment) comes closer than r to that ray. Inside a hole the finger is put down
//! where it touches and needs only the disc itself to be free (the ray is the point c), as
//! [`crate::geometry::reach`] does for point fingers.
//!
//! Along an edge the swept regions are translates of one convex set, so for any other segment
//! the distance d(t) from it to the ray of the contact at parameter t is convex in t (the
//! distance between two convex sets is convex under translation). The contacts a segment
//! blocks, {t : d(t) < r}, are therefore one interval, found here by golden-section search
//! for the minimum of d and bisection for its two crossings of r, each to about 10⁻¹⁵ in t.
//!
//! Obstacles (neighbouring parts, walls, a table line: [`Obstacles`]) block the same way, for
//! point fingers too (the ray from the contact itself): an obstacle segment blocks the
//! contacts whose swept region it comes within r of, touching included (within 10⁻⁹ × the
//! scene's extent, so rounding errs towards "blocked", as for the jaws' obstacles).
//!
//! Tolerance as for point fingers: a part of the boundary blocks only where it comes closer
//! than r − [`REACH`] × the extent (so the edges that meet a contact's edge at a convex
//! vertex, tangent to the disc there, do not block it, and a concave corner narrower than the
//! disc does). A radius at most `REACH` × the extent is a point finger: the answers are
//! [`crate::geometry::reach`]'s, bit for bit.

use crate::error::{finite, non_negative, Result};
use crate::geometry::obstacles::Obstacles;
use crate::geometry::point::Point;
use crate::geometry::polygon::{Edge, Polygon};
use crate::geometry::reach;
use crate::geometry::segment::segment_distance;
use crate::tolerances::REACH;

/// A fingertip: a point (radius 0, the default) or a disc of the given radius, in the
/// polygon's units.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Fingertip {
    radius: f64,
}

impl Fingertip {
    /// A point finger (today's contact model: every point of the boundary is a contact).
    ///
    /// ```
    /// use grasp2d::geometry::fingertip::Fingertip;
    /// assert_eq!(Fingertip::point().radius(), 0.0);
    /// assert_eq!(Fingertip::point(), Fingertip::default());
    /// ```
    pub fn point() -> Self {
        Fingertip { radius: 0.0 }
    }

    /// A round fingertip of radius `radius` (finite, ≥ 0); the error names `finger.radius`.
    ///
    /// ```
    /// use grasp2d::geometry::fingertip::Fingertip;
    /// assert_eq!(Fingertip::new(0.5)?.radius(), 0.5);
    /// let e = Fingertip::new(-1.0).unwrap_err().to_string();
    /// assert!(e.contains("finger.radius"));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(radius: f64) -> Result<Self> {
        finite("finger.radius", radius)?;
        non_negative("finger.radius", radius)?;
        Ok(Fingertip { radius })
    }

    /// The radius (0 for a point finger).
    ///
    /// ```
    /// use grasp2d::geometry::fingertip::Fingertip;
    /// assert_eq!(Fingertip::new(2.0)?.radius(), 2.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The radius that counts on `poly`: less the tolerance, or None for a point finger.
    fn effective(&self, poly: &Polygon) -> Option<f64> {
        let r = self.radius - REACH * poly.extent();
        (r > 0.0).then_some(r)
    }
}

/// Whether the contact at parameter `t` of edge `index` is reachable by `tip` (for a point
/// finger, [`reach::reachable`]).
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::Polygon;
/// // A block with a slot 2 wide; edge 4 is the slot's floor, from (6, 2) to (4, 2).
/// let v = vec![
///     [0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [6.0, 10.0],
///     [6.0, 2.0], [4.0, 2.0], [4.0, 10.0], [0.0, 10.0],
/// ];
/// let slot = Polygon::new(v, None)?;
/// assert!(fingertip::reachable(&slot, &Fingertip::new(0.9)?, 4, 0.5));
/// assert!(!fingertip::reachable(&slot, &Fingertip::new(1.1)?, 4, 0.5));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable(poly: &Polygon, tip: &Fingertip, index: usize, t: f64) -> bool {
    reachable_among(poly, tip, &Obstacles::none(), index, t)
}

/// The contacts of edge `index` that `tip` cannot reach, as sorted disjoint intervals of t in
/// [0, 1] (for a point finger, [`reach::blocked`]).
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::Polygon;
/// // A block with a slot 2 wide; edge 4 is the slot's floor, from (6, 2) to (4, 2).
/// let v = vec![
///     [0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [6.0, 10.0],
///     [6.0, 2.0], [4.0, 2.0], [4.0, 10.0], [0.0, 10.0],
/// ];
/// let slot = Polygon::new(v, None)?;
/// // A point finger is blocked at the floor's two concave corners only.
/// assert_eq!(fingertip::blocked(&slot, &Fingertip::point(), 4), vec![[0.0, 0.0], [1.0, 1.0]]);
/// // Wider than the slot: the walls' blocked parts meet over the whole floor.
/// assert_eq!(fingertip::blocked(&slot, &Fingertip::new(1.1)?, 4), vec![[0.0, 1.0]]);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn blocked(poly: &Polygon, tip: &Fingertip, index: usize) -> Vec<[f64; 2]> {
    blocked_among(poly, tip, &Obstacles::none(), index)
}

/// The parts of edge `index` that `tip` reaches, as sorted disjoint intervals of t (the whole
/// `[0, 1]` when nothing blocks; for a point finger, [`reach::reachable_intervals`]).
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::Polygon;
/// // A block with a slot 2 wide; edge 4 is the slot's floor, from (6, 2) to (4, 2).
/// let v = vec![
///     [0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [6.0, 10.0],
///     [6.0, 2.0], [4.0, 2.0], [4.0, 10.0], [0.0, 10.0],
/// ];
/// let slot = Polygon::new(v, None)?;
/// // A disc of radius 0.9 keeps 0.9 from the walls: t in [0.45, 0.55] of the 2-long floor.
/// let free = fingertip::reachable_intervals(&slot, &Fingertip::new(0.9)?, 4);
/// assert_eq!(free.len(), 1);
/// assert!((free[0][0] - 0.45).abs() < 1e-6 && (free[0][1] - 0.55).abs() < 1e-6);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable_intervals(poly: &Polygon, tip: &Fingertip, index: usize) -> Vec<[f64; 2]> {
    reachable_intervals_among(poly, tip, &Obstacles::none(), index)
}

/// [`reachable`] with `obstacles` around the object: the finger's approach may not meet them
/// either. Touching an obstacle blocks (within 10⁻⁹ × the scene's extent, as for the jaws'
/// obstacles): rounding errs towards "blocked", so a contact reported reachable is.
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::geometry::obstacles::Obstacles;
/// use grasp2d::Polygon;
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // A table under the square: its bottom (edge 0) is out of reach, its top (edge 2) is not.
/// let table = Obstacles::new(vec![vec![[-5.0, 0.0], [5.0, 0.0]]])?;
/// let tip = Fingertip::point();
/// assert!(!fingertip::reachable_among(&square, &tip, &table, 0, 0.5));
/// assert!(fingertip::reachable_among(&square, &tip, &table, 2, 0.5));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable_among(
    poly: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    index: usize,
    t: f64,
) -> bool {
    let effective = tip.effective(poly);
    if effective.is_none() && obstacles.is_empty() {
        // A point finger in free space: the point rule, without the sweep's scan of the scene
        // (every contact of every point-finger answer comes here).
        return reach::reachable(poly, index, t);
    }
    let sweep = Sweep::new(poly, obstacles, index, tip.radius);
    let free = |s: (Point, Point), r: f64| sweep.far_from(s, r) || sweep.distance(s, t) >= r;
    let own = match effective {
        None => reach::reachable(poly, index, t),
        Some(r) => (0..poly.len())
            .filter(|&j| j != index)
            .all(|j| free(poly.segment(j), r)),
    };
    let touch = sweep.touching(tip.radius);
    own && obstacles.segments().all(|s| free(s, touch))
}

/// [`blocked`] with `obstacles` around the object ([`reachable_among`]).
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::geometry::obstacles::Obstacles;
/// use grasp2d::Polygon;
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // A table under the square: its bottom (edge 0) is out of reach, its top (edge 2) is not.
/// let table = Obstacles::new(vec![vec![[-5.0, 0.0], [5.0, 0.0]]])?;
/// let tip = Fingertip::new(0.1)?;
/// assert_eq!(fingertip::blocked_among(&square, &tip, &table, 0), vec![[0.0, 1.0]]);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn blocked_among(
    poly: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    index: usize,
) -> Vec<[f64; 2]> {
    let effective = tip.effective(poly);
    if effective.is_none() && obstacles.is_empty() {
        return reach::blocked(poly, index);
    }
    let sweep = Sweep::new(poly, obstacles, index, tip.radius);
    let mut spans: Vec<[f64; 2]> = match effective {
        None => reach::blocked(poly, index),
        Some(r) => (0..poly.len())
            .filter(|&j| j != index)
            .filter_map(|j| sweep.blocked_by(poly.segment(j), r))
            .collect(),
    };
    let touch = sweep.touching(tip.radius);
    spans.extend(
        obstacles
            .segments()
            .filter_map(|s| sweep.blocked_by(s, touch)),
    );
    reach::merged(spans)
}

/// [`reachable_intervals`] with `obstacles` around the object ([`reachable_among`]).
///
/// ```
/// use grasp2d::geometry::fingertip::{self, Fingertip};
/// use grasp2d::geometry::obstacles::Obstacles;
/// use grasp2d::Polygon;
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// // A table under the square: its bottom (edge 0) is out of reach, its top (edge 2) is not.
/// let table = Obstacles::new(vec![vec![[-5.0, 0.0], [5.0, 0.0]]])?;
/// let tip = Fingertip::new(0.1)?;
/// assert!(fingertip::reachable_intervals_among(&square, &tip, &table, 0).is_empty());
/// // On the right side (edge 1, upwards) the disc clears the table from 0.1 up.
/// let side = fingertip::reachable_intervals_among(&square, &tip, &table, 1);
/// assert!(side.len() == 1 && (side[0][0] - 0.1).abs() < 1e-6 && side[0][1] == 1.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn reachable_intervals_among(
    poly: &Polygon,
    tip: &Fingertip,
    obstacles: &Obstacles,
    index: usize,
) -> Vec<[f64; 2]> {
    if tip.effective(poly).is_none() && obstacles.is_empty() {
        return reach::reachable_intervals(poly, index);
    }
    let mut out = Vec::new();
    let mut start = 0.0;
    for [lo, hi] in blocked_among(poly, tip, obstacles, index) {
        if lo > start {
            out.push([start, lo]);
        }
        start = start.max(hi);
    }
    if start < 1.0 {
        out.push([start, 1.0]);
    }
    out
}

/// The region a fingertip sweeps to the contacts of one edge: the centre c(t) on the edge's
/// line moved out by r (the contact itself for a point finger), and the ray from it (its far
/// end past the polygon and every obstacle).
struct Sweep {
    edge: Edge,
    /// The outward unit normal.
    n: Point,
    radius: f64,
    length: f64,
    /// The scene's extent (the polygon's and the obstacles' bounding box), for the slack.
    scene: f64,
}

impl Sweep {
    fn new(poly: &Polygon, obstacles: &Obstacles, index: usize, radius: f64) -> Self {
        let edge = poly.edge(index);
        let n = [-edge.alpha.cos(), -edge.alpha.sin()];
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        let points = poly
            .vertices()
            .iter()
            .chain(obstacles.rings().iter().flatten());
        for p in points {
            for a in 0..2 {
                lo[a] = lo[a].min(p[a]);
                hi[a] = hi[a].max(p[a]);
            }
        }
        let scene = (hi[0] - lo[0]).max(hi[1] - lo[1]);
        // A hole's finger needs only the disc (put down in the hole); the exterior's comes from
        // beyond the scene: 2·(scene + r) is past every vertex from any contact.
        let length = if edge.ring == 0 {
            2.0 * (scene + radius)
        } else {
            0.0
        };
        Sweep {
            edge,
            n,
            radius,
            length,
            scene,
        }
    }

    /// The distance below which an obstacle blocks: the radius, plus the slack that counts a
    /// touch as a hit.
    fn touching(&self, radius: f64) -> f64 {
        radius + REACH * self.scene
    }

    /// The distance from segment `(a, b)` to the ray of the contact at `t`.
    fn distance(&self, (a, b): (Point, Point), t: f64) -> f64 {
        let p = self.edge.point_at(t);
        let c = [
            p[0] + self.radius * self.n[0],
            p[1] + self.radius * self.n[1],
        ];
        let far = [
            c[0] + self.length * self.n[0],
            c[1] + self.length * self.n[1],
        ];
        segment_distance(a, b, c, far)
    }

    /// Whether segment `(a, b)` lies wholly where no contact's swept region can come within
    /// `r` of it: behind the edge's line, beside the strip the rays of its contacts sweep, or
    /// (a hole's finger) beyond the disc's top. A cheap rejection before the search for its
    /// interval; most segments of a large outline are rejected here.
    fn far_from(&self, (a, b): (Point, Point), r: f64) -> bool {
        let e = &self.edge;
        let n = self.n;
        let u = [
            (e.end[0] - e.start[0]) / e.length,
            (e.end[1] - e.start[1]) / e.length,
        ];
        let h = |p: Point| (p[0] - e.start[0]) * n[0] + (p[1] - e.start[1]) * n[1];
        let w = |p: Point| (p[0] - e.start[0]) * u[0] + (p[1] - e.start[1]) * u[1];
        let radius = self.radius;
        let (ha, hb, wa, wb) = (h(a), h(b), w(a), w(b));
        // Every point of the swept regions has height ≥ 0 (the disc touches the line) and
        // lateral position within [−radius, length + radius]; within r of them means within
        // r of that band.
        let top = if self.length > 0.0 {
            f64::INFINITY
        } else {
            2.0 * radius
        };
        ha.max(hb) < -r
            || ha.min(hb) > top + r
            || wa.max(wb) < -radius - r
            || wa.min(wb) > e.length + radius + r
    }

    /// The interval of t whose rays come closer than `r` to segment `s`, if any (one
    /// interval: the distance is convex in t).
    fn blocked_by(&self, s: (Point, Point), r: f64) -> Option<[f64; 2]> {
        if self.far_from(s, r) {
            return None;
        }
        let d = |t: f64| self.distance(s, t);
        // Golden-section search for the minimum of the convex d on [0, 1].
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        let (mut f1, mut f2) = (d(x1), d(x2));
        for _ in 0..80 {
            if f1 <= f2 {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - g * (hi - lo);
                f1 = d(x1);
            } else {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + g * (hi - lo);
                f2 = d(x2);
            }
        }
        // The best of the bracket and the ends (a minimum at an end is common).
        let (mut tmin, mut fmin) = (0.5 * (lo + hi), d(0.5 * (lo + hi)));
        for t in [0.0, 1.0, x1, x2] {
            let f = d(t);
            if f < fmin {
                (tmin, fmin) = (t, f);
            }
        }
        if fmin >= r {
            return None;
        }
        // The crossings of r on each side of the minimum (d decreases to it, then increases),
        // at their blocked side: as for point fingers, the ends of a blocked interval are
        // blocked, so the search's pieces, moved inwards from them until their ends are
        // reachable, keep contacts rounded at an end on the reachable side.
        let crossing = |mut inside: f64, mut outside: f64| {
            for _ in 0..64 {
                let m = 0.5 * (inside + outside);
                if d(m) < r {
                    inside = m;
                } else {
                    outside = m;
                }
            }
            inside
        };
        let t0 = if d(0.0) < r { 0.0 } else { crossing(tmin, 0.0) };
        let t1 = if d(1.0) < r { 1.0 } else { crossing(tmin, 1.0) };
        Some([t0, t1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly(v: &[[f64; 2]]) -> Polygon {
        Polygon::new(v.to_vec(), None).unwrap()
    }

    /// A U: a slot 2 wide and 8 deep in a 10 × 10 block (the slot's floor is edge 4).
    fn u_shape() -> Polygon {
        poly(&[
            [0.0, 0.0],
            [10.0, 0.0],
            [10.0, 10.0],
            [6.0, 10.0],
            [6.0, 2.0],
            [4.0, 2.0],
            [4.0, 10.0],
            [0.0, 10.0],
        ])
    }

    #[test]
    fn a_disc_wider_than_the_slot_reaches_none_of_its_floor() {
        let u = u_shape();
        // The floor (6,2)→(4,2) is edge 4: a point finger reaches all of it, a disc of
        // radius 0.9 the part more than 0.9 from the walls, a disc of radius 1.1 nothing.
        assert_eq!(reach::reachable_intervals(&u, 4), vec![[0.0, 1.0]]);
        let mid = reachable_intervals(&u, &Fingertip::new(0.9).unwrap(), 4);
        assert_eq!(mid.len(), 1);
        assert!(
            (mid[0][0] - 0.45).abs() < 1e-7 && (mid[0][1] - 0.55).abs() < 1e-7,
            "{mid:?}"
        );
        assert!(reachable_intervals(&u, &Fingertip::new(1.1).unwrap(), 4).is_empty());
        assert!(!reachable(&u, &Fingertip::new(1.1).unwrap(), 4, 0.5));
    }

    #[test]
    fn on_a_convex_polygon_every_contact_is_reachable() {
        let sq = poly(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]);
        let tip = Fingertip::new(5.0).unwrap();
        for e in 0..4 {
            assert_eq!(reachable_intervals(&sq, &tip, e), vec![[0.0, 1.0]]);
            for t in [0.0, 0.3, 1.0] {
                assert!(reachable(&sq, &tip, e, t));
            }
        }
    }

    #[test]
    fn a_point_finger_is_the_point_reach_bit_for_bit() {
        let u = u_shape();
        for e in 0..u.len() {
            assert_eq!(
                reachable_intervals(&u, &Fingertip::point(), e),
                reach::reachable_intervals(&u, e)
            );
        }
    }

    #[test]
    fn bad_radii_are_refused_by_name() {
        for r in [-1.0, f64::NAN, f64::INFINITY] {
            let e = Fingertip::new(r).unwrap_err().to_string();
            assert!(e.contains("finger.radius"), "{e}");
        }
    }
}
