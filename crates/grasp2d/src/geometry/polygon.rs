//! Planar polygonal objects and their edges (paper 000, section 2.1; paper 001, section 2.1).
//!
//! A [`Polygon`] keeps the vertices in the order the user gave them, clockwise or
//! counter-clockwise: edge `i` runs from vertex `i` to vertex `i + 1` (mod n), so edge
//! indices never move. Orientation is detected once and used to pick the **inward**
//! normal of every edge, which is the direction α of a frictionless contact force.
//!
//! Along an edge the torque τ = (p − c) × f of the unit inward force changes by exactly
//! the distance travelled, so τ is the natural arc coordinate of a contact point
//! (docs/conventions.md, "Conventions"): [`Edge`] (in `geometry::edge`) converts between the
//! edge parameter `t ∈ [0, 1]`, the point and τ.

use crate::error::{finite, Error, Result};
#[cfg(test)]
use crate::geometry::simplicity::area_centroid;
pub(crate) use crate::geometry::simplicity::{check_ring, twice_signed_area};
use crate::tolerances::VERTEX;
use std::f64::consts::TAU;

pub use crate::geometry::edge::{torque, Edge};
pub use crate::geometry::point::Point;
use crate::geometry::point::{cross, norm, sub};

/// A validated simple polygon, possibly with holes, and its centre of mass.
///
/// Edges are numbered ring by ring: the exterior's edges first (edge `i` from exterior vertex
/// `i` to `i + 1`), then each hole's in the order the holes are given, each hole's edges in the
/// order of its vertices (docs/conventions.md, "Holes"). Every ring keeps the order it was
/// given in; each ring's orientation is detected so that every inward normal points into the
/// material: into the exterior, and out of each hole.
#[derive(Debug, Clone, PartialEq)]
pub struct Polygon {
    vertices: Vec<Point>,
    holes: Vec<Vec<Point>>,
    center_of_mass: Point,
    counter_clockwise: bool,
    holes_ccw: Vec<bool>,
    /// `starts[r]`: the index of ring `r`'s first edge (ring 0 the exterior); one more entry,
    /// the number of edges.
    starts: Vec<usize>,
}

impl Polygon {
    /// Validate `vertices` (clockwise or counter-clockwise) and build the polygon.
    ///
    /// The centre of mass defaults to the area centroid. Rejected, with an error naming
    /// the vertex: fewer than 3 vertices, non-finite coordinates, repeated vertices,
    /// zero-length edges, a vertex collinear with its two neighbours (merge the edges),
    /// self-intersection, zero area, vertices so far apart that their extent overflows, and a
    /// non-finite centre of mass. Area, centroid and orientation are computed relative to
    /// vertex 0 and every tolerance is relative to the polygon's extent, so moving a polygon
    /// away from the origin changes the answers only by the rounding of its coordinates
    /// (docs/robustness.md, "Far from the origin").
    ///
    /// ```
    /// use grasp2d::Polygon;
    /// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.center_of_mass(), [0.5, 0.5]);
    /// // A bow tie is not a simple polygon: the error names the problem.
    /// assert!(Polygon::new(vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]], None).is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(vertices: Vec<Point>, center_of_mass: Option<Point>) -> Result<Self> {
        Self::with_holes(vertices, Vec::new(), center_of_mass)
    }

    /// A polygon with holes: `exterior` as for [`Polygon::new`], and `holes`, each a ring
    /// given clockwise or counter-clockwise and checked as the exterior is (errors name
    /// `polygon.holes[k]` and `polygon.holes[k][i]`), and also: strictly inside the exterior,
    /// outside every other hole, and touching neither the exterior nor another hole
    /// ([`crate::geometry::holes`]). The centre of mass defaults to the centroid of the region
    /// (the exterior's area minus the holes'), computed relative to exterior vertex 0.
    ///
    /// ```
    /// use grasp2d::Polygon;
    /// let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    /// let hole = vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]];
    /// let plate = Polygon::with_holes(outer, vec![hole], None)?;
    /// assert!((plate.area() - 15.0).abs() < 1e-12);
    /// assert_eq!(plate.len(), 8); // the hole's edges are edges too
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn with_holes(
        vertices: Vec<Point>,
        holes: Vec<Vec<Point>>,
        center_of_mass: Option<Point>,
    ) -> Result<Self> {
        let n = vertices.len();
        if n < 3 {
            return Err(Error::invalid(
                "polygon",
                format!("needs at least 3 vertices, got {n}"),
            ));
        }
        for (i, v) in vertices.iter().enumerate() {
            finite(format!("polygon[{i}][0]"), v[0])?;
            finite(format!("polygon[{i}][1]"), v[1])?;
        }
        let (mut min_x, mut max_x, mut min_y, mut max_y) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for v in &vertices {
            min_x = min_x.min(v[0]);
            max_x = max_x.max(v[0]);
            min_y = min_y.min(v[1]);
            max_y = max_y.max(v[1]);
        }
        let extent = (max_x - min_x).max(max_y - min_y);
        if !extent.is_finite() {
            return Err(Error::invalid(
                "polygon",
                "the vertices are too far apart: their extent overflows a float",
            ));
        }
        if extent <= 0.0 {
            return Err(Error::invalid("polygon", "all vertices coincide"));
        }
        // Tolerances are relative to the polygon's own size, not to the size of its
        // coordinates: differences of nearby coordinates are exact (Sterbenz), so a polygon far
        // from the origin is as well resolved as its coordinates allow (docs/robustness.md,
        // "Far from the origin"). Vertices closer than this count as repeated.
        check_ring(&vertices, "polygon", extent, [min_x, min_y])?;
        for (k, h) in holes.iter().enumerate() {
            let name = format!("polygon.holes[{k}]");
            if h.len() < 3 {
                return Err(Error::invalid(
                    name,
                    format!("needs at least 3 vertices, got {}", h.len()),
                ));
            }
            for (i, v) in h.iter().enumerate() {
                finite(format!("{name}[{i}][0]"), v[0])?;
                finite(format!("{name}[{i}][1]"), v[1])?;
            }
            check_ring(h, &name, extent, [min_x, min_y])?;
        }
        crate::geometry::holes::check_holes(&vertices, &holes, extent)?;
        let o = vertices[0];
        let (twice_area, moment) = crate::geometry::holes::region_moments(&vertices, &holes, o);
        if twice_area <= extent * extent * VERTEX {
            return Err(Error::invalid("polygon", "has zero area"));
        }
        let center_of_mass = match center_of_mass {
            Some(c) => [
                finite("center_of_mass[0]", c[0])?,
                finite("center_of_mass[1]", c[1])?,
            ],
            None => [
                o[0] + moment[0] / (3.0 * twice_area),
                o[1] + moment[1] / (3.0 * twice_area),
            ],
        };
        let mut starts = vec![0, n];
        for h in &holes {
            starts.push(starts[starts.len() - 1] + h.len());
        }
        Ok(Polygon {
            counter_clockwise: twice_signed_area(&vertices) > 0.0,
            holes_ccw: holes.iter().map(|h| twice_signed_area(h) > 0.0).collect(),
            vertices,
            holes,
            center_of_mass,
            starts,
        })
    }

    /// The holes, each in the order given (empty for a polygon without holes).
    ///
    /// ```
    /// let plate = grasp2d::Polygon::with_holes(
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]],
    ///     None,
    /// )?;
    /// assert_eq!(plate.holes().len(), 1);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn holes(&self) -> &[Vec<Point>] {
        &self.holes
    }

    /// The vertices of ring `r` (0 the exterior, `k + 1` hole `k`).
    ///
    /// ```
    /// let plate = grasp2d::Polygon::with_holes(
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]],
    ///     None,
    /// )?;
    /// assert_eq!(plate.ring(0).len(), 4);
    /// assert_eq!(plate.ring(1).len(), 4);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn ring(&self, r: usize) -> &[Point] {
        if r == 0 {
            &self.vertices
        } else {
            &self.holes[r - 1]
        }
    }

    /// The edge indices of ring `r`: `start..end`.
    ///
    /// ```
    /// let plate = grasp2d::Polygon::with_holes(
    ///     vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]],
    ///     vec![vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]]],
    ///     None,
    /// )?;
    /// assert_eq!(plate.ring_edges(0), 0..4);
    /// assert_eq!(plate.ring_edges(1), 4..8);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn ring_edges(&self, r: usize) -> std::ops::Range<usize> {
        self.starts[r]..self.starts[r + 1]
    }

    /// The ring edge `index` lies on, and its position on the ring.
    fn locate(&self, index: usize) -> (usize, usize) {
        let r = self.starts.partition_point(|&s| s <= index) - 1;
        (r, index - self.starts[r])
    }

    /// The end points of edge `index` (taken modulo the number of edges), cheaply.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.segment(3), ([0.0, 1.0], [0.0, 0.0]));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn segment(&self, index: usize) -> (Point, Point) {
        let (r, k) = self.locate(index % self.len());
        let ring = self.ring(r);
        (ring[k], ring[(k + 1) % ring.len()])
    }

    /// The edge that follows edge `index` on its ring.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.next_edge(3), 0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn next_edge(&self, index: usize) -> usize {
        let (r, k) = self.locate(index % self.len());
        self.starts[r] + (k + 1) % self.ring(r).len()
    }

    /// The vertices, in the order given.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.vertices()[2], [1.0, 1.0]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// Number of edges (= of vertices, over all rings).
    ///
    /// ```
    /// let triangle = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], None)?;
    /// assert_eq!(triangle.len(), 3);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn len(&self) -> usize {
        self.starts[self.starts.len() - 1]
    }

    /// Always false: a polygon has at least three vertices.
    ///
    /// ```
    /// let triangle = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], None)?;
    /// assert!(!triangle.is_empty());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The centre of mass torques are taken about.
    ///
    /// ```
    /// let triangle = grasp2d::Polygon::new(vec![[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]], None)?;
    /// let [x, y] = triangle.center_of_mass();
    /// assert!((x - 1.0).abs() < 1e-12 && (y - 1.0).abs() < 1e-12);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn center_of_mass(&self) -> Point {
        self.center_of_mass
    }

    /// Whether the exterior's vertices were given counter-clockwise.
    ///
    /// ```
    /// // Given clockwise, as here, the vertices are kept as given and the orientation reported.
    /// let cw = grasp2d::Polygon::new(vec![[0.0, 0.0], [0.0, 1.0], [1.0, 1.0], [1.0, 0.0]], None)?;
    /// let ccw = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert!(ccw.is_counter_clockwise() && !cw.is_counter_clockwise());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn is_counter_clockwise(&self) -> bool {
        self.counter_clockwise
    }

    /// Unsigned area of the region (the exterior's minus the holes').
    ///
    /// ```
    /// let rectangle = grasp2d::Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(rectangle.area(), 2.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn area(&self) -> f64 {
        0.5 * crate::geometry::holes::region_moments(&self.vertices, &self.holes, self.vertices[0])
            .0
    }

    /// Edge `index` (from vertex `index` to `index + 1`); the error names `field`.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.edge_checked(1, "edge")?.index, 1);
    /// assert!(square.edge_checked(4, "contacts[0].edge").is_err());
    /// assert!(square.edge_checked(-1, "contacts[0].edge").is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn edge_checked(&self, index: i64, field: &str) -> Result<Edge> {
        let n = self.len();
        if index < 0 || index as usize >= n {
            return Err(Error::invalid(
                field,
                format!("edge index {index} is out of range 0..{}", n - 1),
            ));
        }
        Ok(self.edge(index as usize))
    }

    /// Edge `index` (taken modulo the number of edges).
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let bottom = square.edge(0);
    /// // The inward normal of the bottom side points up; its torques about the centre run -0.5..0.5.
    /// assert!((bottom.alpha - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// let [lo, hi] = bottom.tau_range();
    /// assert!((lo + 0.5).abs() < 1e-15 && (hi - 0.5).abs() < 1e-15);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn edge(&self, index: usize) -> Edge {
        let index = index % self.len();
        let (ring, k) = self.locate(index);
        let vs = self.ring(ring);
        let start = vs[k];
        let end = vs[(k + 1) % vs.len()];
        let d = sub(end, start);
        let length = norm(d);
        let dir = [d[0] / length, d[1] / length];
        // The material is on the left of a counter-clockwise exterior, on the right of a
        // clockwise one; a hole's material is on the other side of its ring.
        let ccw = if ring == 0 {
            self.counter_clockwise
        } else {
            !self.holes_ccw[ring - 1]
        };
        let inward = if ccw {
            [-dir[1], dir[0]]
        } else {
            [dir[1], -dir[0]]
        };
        let alpha = inward[1].atan2(inward[0]).rem_euclid(TAU);
        let c = self.center_of_mass;
        Edge {
            index,
            ring,
            start,
            end,
            length,
            alpha,
            tau_start: torque(start, c, alpha),
            tau_end: torque(end, c, alpha),
            line_distance: cross(sub(start, c), dir).abs(),
        }
    }

    /// All edges, in order.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.edges().len(), 4);
    /// assert!(square.edges().iter().all(|e| e.length == 1.0));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn edges(&self) -> Vec<Edge> {
        (0..self.len()).map(|i| self.edge(i)).collect()
    }

    /// The larger side of the exterior's bounding box (the holes lie inside it): the length
    /// scale of the polygon's tolerances.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None)?;
    /// assert!(square.extent() >= 2.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn extent(&self) -> f64 {
        let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
        for v in &self.vertices {
            for a in 0..2 {
                lo[a] = lo[a].min(v[a]);
                hi[a] = hi[a].max(v[a]);
            }
        }
        (hi[0] - lo[0]).max(hi[1] - lo[1])
    }

    /// The edge nearest to `p`, the parameter `t ∈ [0, 1]` of the nearest point on it and the
    /// distance: `(edge, t, distance)`. A point nearest to a vertex (t = 1 on the edge ending
    /// there) is given as t = 0 on the edge that starts there, so that a vertex always has one
    /// answer. Ties between edges go to the lower index. O(n).
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let (edge, t, distance) = square.nearest_edge([0.25, -0.1]);
    /// assert_eq!(edge, 0);
    /// assert!((t - 0.25).abs() < 1e-12 && (distance - 0.1).abs() < 1e-12);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn nearest_edge(&self, p: Point) -> (usize, f64, f64) {
        let (mut best, mut best_t, mut best_d) = (0, 0.0, f64::INFINITY);
        for i in 0..self.len() {
            let (a, b) = self.segment(i);
            let d = sub(b, a);
            let w = sub(p, a);
            let t = ((w[0] * d[0] + w[1] * d[1]) / (d[0] * d[0] + d[1] * d[1])).clamp(0.0, 1.0);
            let dist = norm(sub(p, [a[0] + t * d[0], a[1] + t * d[1]]));
            if dist < best_d {
                (best, best_t, best_d) = (i, t, dist);
            }
        }
        if best_t == 1.0 {
            (best, best_t) = (self.next_edge(best), 0.0);
        }
        // + 0.0: a clamped −0.0 is written as 0.
        (best, best_t + 0.0, best_d)
    }

    /// The contact at point `p`: the nearest edge and the parameter there ([`Self::nearest_edge`]),
    /// if `p` is within `tolerance` of it (`None`: [`crate::tolerances::SNAP`] × the extent);
    /// else an error naming `field`.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let (edge, t) = square.snap([1.0, 0.75], None, "contacts[0].point")?;
    /// assert_eq!(edge.index, 1);
    /// assert!((t - 0.75).abs() < 1e-12);
    /// assert!(square.snap([5.0, 5.0], None, "contacts[0].point").is_err()); // far from the boundary
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn snap(&self, p: Point, tolerance: Option<f64>, field: &str) -> Result<(Edge, f64)> {
        finite(format!("{field}[0]"), p[0])?;
        finite(format!("{field}[1]"), p[1])?;
        let tol = tolerance.unwrap_or(crate::tolerances::SNAP * self.extent());
        let (i, t, d) = self.nearest_edge(p);
        if d.is_nan() || d > tol {
            return Err(Error::invalid(
                field,
                format!(
                    "{p:?} is {d:.6e} from the nearest edge (edge {i}), farther than the snap \
                     tolerance {tol:.3e} (default 1e-6 × the polygon's extent; set \
                     snap_tolerance to allow more)"
                ),
            ));
        }
        Ok((self.edge(i), t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::paper_object;

    #[test]
    fn paper_object_matches_the_edge_table() {
        // docs/conventions.md: torque ranges to 0.001 and α to 0.001 rad except L23 and L34 (≈0.05 rad off).
        let table = crate::examples::PAPER_EDGES;
        let poly = paper_object();
        for (i, row) in table.iter().enumerate() {
            let e = poly.edge(i);
            // The table's τ ranges come with the table's α (docs/conventions.md).
            let t0 = torque(e.start, poly.center_of_mass(), row.alpha);
            let t1 = torque(e.end, poly.center_of_mass(), row.alpha);
            let (lo, hi) = (t0.min(t1), t0.max(t1));
            assert!(
                (lo - row.tau_min).abs() < 2e-3,
                "edge {i}: {lo} vs {}",
                row.tau_min
            );
            assert!(
                (hi - row.tau_max).abs() < 2e-3,
                "edge {i}: {hi} vs {}",
                row.tau_max
            );
            let tol = if i == 1 || i == 2 { 0.06 } else { 2e-3 };
            let da =
                (e.alpha - row.alpha + std::f64::consts::PI).rem_euclid(TAU) - std::f64::consts::PI;
            assert!(
                da.abs() < tol,
                "edge {i}: alpha {} vs {}",
                e.alpha,
                row.alpha
            );
            let [elo, ehi] = e.tau_range();
            assert!(
                (e.length - (ehi - elo)).abs() < 1e-9,
                "τ is the arc coordinate"
            );
        }
        assert!(!poly.is_counter_clockwise());
        let c = area_centroid(poly.vertices(), -2.0 * poly.area());
        assert!(c[0].hypot(c[1]) < 0.02);
    }

    #[test]
    fn orientation_does_not_change_normals() {
        let sq = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let ccw = Polygon::new(sq.clone(), None).unwrap();
        let mut rev = sq.clone();
        rev.reverse();
        let cw = Polygon::new(rev, None).unwrap();
        // Edge 0 of ccw is the bottom edge: inward normal points up.
        assert!((ccw.edge(0).alpha - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // Edge 0 of the reversed square runs from (0,1) to (1,1): the top edge, normal −y.
        assert!((cw.edge(0).alpha - 1.5 * std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(ccw.center_of_mass(), [0.5, 0.5]);
    }

    #[test]
    fn bad_polygons_are_rejected_with_the_field() {
        let err = |v: Vec<Point>| Polygon::new(v, None).unwrap_err().to_string();
        assert!(err(vec![[0.0, 0.0], [1.0, 0.0]]).contains("at least 3"));
        assert!(err(vec![[0.0, 0.0], [1.0, 0.0], [f64::NAN, 1.0]]).starts_with("polygon[2][0]"));
        assert!(
            err(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0]]).contains("repeats vertex 1")
        );
        assert!(err(vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]]).contains("collinear"));
        // A bow tie.
        assert!(err(vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).contains("not simple"));
        let e = Polygon::new(
            vec![[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
            Some([f64::INFINITY, 0.0]),
        );
        assert!(e.unwrap_err().to_string().starts_with("center_of_mass[0]"));
    }

    #[test]
    fn points_snap_to_the_nearest_edge() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None).unwrap();
        assert_eq!(sq.nearest_edge([0.5, 0.0]), (0, 0.25, 0.0));
        assert_eq!(sq.nearest_edge([2.0, 1.5]), (1, 0.75, 0.0));
        // A vertex is t = 0 on the edge that starts there.
        assert_eq!(sq.nearest_edge([2.0, 0.0]), (1, 0.0, 0.0));
        assert_eq!(sq.nearest_edge([0.0, 0.0]), (0, 0.0, 0.0));
        let (e, t) = sq
            .snap([1.0, 2.0 + 1e-7], None, "contacts[0].point")
            .unwrap();
        assert_eq!((e.index, t), (2, 0.5));
        let err = sq
            .snap([1.0, 1.9], None, "contacts[0].point")
            .unwrap_err()
            .to_string();
        assert!(
            err.starts_with("contacts[0].point: [1.0, 1.9] is 1.0"),
            "{err}"
        );
        assert!(sq.snap([1.0, 1.9], Some(0.2), "p").is_ok());
    }

    #[test]
    fn edge_index_is_checked() {
        let poly = paper_object();
        assert!(poly.edge_checked(8, "fourth_edge").is_err());
        assert!(poly.edge_checked(-1, "fourth_edge").is_err());
        assert_eq!(poly.edge_checked(7, "fourth_edge").unwrap().index, 7);
    }
}
