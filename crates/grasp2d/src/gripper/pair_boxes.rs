//! The boxes of a search over pairs of edges (the jaw synthesis and the least-friction search,
//! docs/gripper.md): the edges searched and their normals, a box's two segments, the tests that
//! drop a box holding no jaw grasp, and its bounds.
//!
//! **The jaw constraints only drop boxes that provably hold no jaw grasp** — the bound stays a
//! bound on every jaw grasp left:
//! * jaws squeeze: a jaw grasp has ⟨n₁, p₂ − p₁⟩ > 0 and ⟨n₂, p₁ − p₂⟩ > 0
//!   ([`crate::gripper::jaw`]); both are linear in p₂ − p₁, so a box whose four corner
//!   differences all fail one of them holds none (this drops the expanding grasps of two
//!   faces across a cavity);
//! * the least distance between the two segments exceeds `max_opening`, or the largest is
//!   below `min_opening` (the opening of a jaw grasp is |p₂ − p₁|);
//! * the least friction over the box ([`crate::gripper::min_mu::min_mu_lower_bound`]) is at
//!   least μ: no pair of the box is force closure, Q = 0;
//! * **blocked**: for every pair, the closing line through p₁ and p₂ meets the boundary
//!   beyond p₁ (or beyond p₂), so p₁ is not where jaw 1 touches. The rays from p₁ ∈ S₁ away from
//!   p₂ ∈ S₂ have directions in the cone D spanned by the two angularly extreme corners of the
//!   parallelogram S₁ − S₂ (when it excludes the origin). For a segment [a, b] (not through
//!   S₁'s line), the points p whose ray along a fixed d crosses [a, b] form a convex set (the
//!   segment swept back along −d), and from a fixed p the directions that do form a convex
//!   cone; so if the rays from both ends of S₁ along both extreme directions of D cross
//!   [a, b], every ray from S₁ with a direction in D does. The segment is an exterior edge, or
//!   the chord [a, b] of a vertex v between edges (a, v) and (v, b): a ray crossing the chord
//!   from a point outside the closed triangle a v b enters or leaves the triangle through
//!   (a, v) or (v, b), and S₁ is outside the triangle when it lies strictly on one side of
//!   the line a b and that side is not v's, or strictly beyond the line a v (away from b) or
//!   the line v b (away from a). The tests keep a 10⁻⁹ margin, rounding towards "not blocked".
//!
//! With obstacles ([`crate::gripper::obstacles`]) the same blocked test runs over their edges
//! and vertex chords too: a ray from p₁ away from p₂ that crosses an obstacle is a jaw
//! approach that meets it.

use crate::error::{Error, Result};
use crate::geometry::contact::{edge_primitives, Convention};
use crate::geometry::point::{cross, sub};
use crate::geometry::polygon::{Edge, Point, Polygon};
use crate::geometry::wrench::Wrench;
use crate::gripper::jaw::{ray_crosses, ParallelJaw};
use crate::gripper::min_mu::{angular_extremes, inward_normal, min_mu_lower_bound};
use crate::gripper::obstacles::Obstacles;
use crate::metrics::quality::quality;

/// Most edges a pair search takes (about 2·10⁶ edge pairs, each a box in the queue before
/// the first split); a larger outline is refused, naming `polygon`: simplify it.
pub const MAX_PAIR_EDGES: usize = 2000;

/// What a box search over pairs of edges needs of the polygon: the edges searched (the
/// exterior's with a gripper, every ring's for fingers), their normals, the gripper.
pub(crate) struct Ctx<'a> {
    pub(crate) poly: &'a Polygon,
    pub(crate) gripper: Option<ParallelJaw>,
    pub(crate) obstacles: &'a Obstacles,
    pub(crate) edges: Vec<Edge>,
    pub(crate) normals: Vec<Point>,
    pub(crate) scale: f64,
}

fn lerp(a: Point, b: Point, t: f64) -> Point {
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

fn dist(a: Point, b: Point) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn point_segment(p: Point, a: Point, b: Point) -> f64 {
    let e = sub(b, a);
    let l2 = e[0] * e[0] + e[1] * e[1];
    if l2 == 0.0 {
        return dist(p, a);
    }
    let t = (((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / l2).clamp(0.0, 1.0);
    dist(p, lerp(a, b, t))
}

/// The least distance between two segments (0 when they cross).
fn segment_distance(s1: [Point; 2], s2: [Point; 2]) -> f64 {
    let side = |a: Point, b: Point, p: Point| cross(sub(b, a), sub(p, a));
    let (d1, d2) = (side(s1[0], s1[1], s2[0]), side(s1[0], s1[1], s2[1]));
    let (d3, d4) = (side(s2[0], s2[1], s1[0]), side(s2[0], s2[1], s1[1]));
    if ((d1 < 0.0) != (d2 < 0.0)) && ((d3 < 0.0) != (d4 < 0.0)) {
        return 0.0;
    }
    point_segment(s1[0], s2[0], s2[1])
        .min(point_segment(s1[1], s2[0], s2[1]))
        .min(point_segment(s2[0], s1[0], s1[1]))
        .min(point_segment(s2[1], s1[0], s1[1]))
}

impl<'a> Ctx<'a> {
    /// # Errors
    /// More than [`MAX_PAIR_EDGES`] edges to search, naming `polygon`.
    pub(crate) fn new(
        poly: &'a Polygon,
        gripper: Option<ParallelJaw>,
        obstacles: &'a Obstacles,
    ) -> Result<Self> {
        let range = if gripper.is_some() {
            poly.ring_edges(0)
        } else {
            0..poly.len()
        };
        if range.len() > MAX_PAIR_EDGES {
            return Err(Error::invalid(
                "polygon",
                format!(
                    "has {} edges to search, above the limit of {MAX_PAIR_EDGES} for two-contact \
                     searches: simplify it",
                    range.len()
                ),
            ));
        }
        let edges: Vec<Edge> = range.map(|i| poly.edge(i)).collect();
        let normals = edges.iter().map(inward_normal).collect();
        Ok(Ctx {
            poly,
            gripper,
            obstacles,
            edges,
            normals,
            scale: poly.extent(),
        })
    }

    /// Every pair of distinct searched edges (indices into `edges`).
    pub(crate) fn pairs(&self) -> Vec<(usize, usize)> {
        let n = self.edges.len();
        (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .collect()
    }

    /// The two contacts' points at the box centre.
    pub(crate) fn centre(&self, (i, j): (usize, usize), t: [[f64; 2]; 2]) -> [Point; 2] {
        [
            self.edges[i].point_at(0.5 * (t[0][0] + t[0][1])),
            self.edges[j].point_at(0.5 * (t[1][0] + t[1][1])),
        ]
    }

    /// The box's interval lengths, and the one to halve.
    pub(crate) fn split_axis(&self, (i, j): (usize, usize), t: [[f64; 2]; 2]) -> (usize, f64) {
        let len = [
            (t[0][1] - t[0][0]) * self.edges[i].length,
            (t[1][1] - t[1][0]) * self.edges[j].length,
        ];
        if len[0] >= len[1] {
            (0, len[0])
        } else {
            (1, len[1])
        }
    }

    /// 10⁻⁹ of the polygon's extent: boxes narrower than this are not split.
    pub(crate) fn min_width(&self) -> f64 {
        1e-9 * self.scale
    }

    /// The contacts' segment of a box on edge `e`; its ends at t = 0 and 1 exactly the
    /// edge's vertices (so two edges' segments meet exactly at their shared vertex).
    pub(crate) fn segment(&self, e: usize, t: [f64; 2]) -> [Point; 2] {
        let edge = &self.edges[e];
        let at = |x: f64| {
            if x == 0.0 {
                edge.start
            } else if x == 1.0 {
                edge.end
            } else {
                edge.point_at(x)
            }
        };
        [at(t[0]), at(t[1])]
    }

    /// Strictly (by a margin) on the side of line a→b where `sign` points, both points.
    fn strictly(&self, a: Point, b: Point, s: &[Point; 2], sign: f64) -> bool {
        let e = sub(b, a);
        let n = e[0].hypot(e[1]);
        s.iter()
            .all(|&p| sign * cross(e, sub(p, a)) > 1e-9 * self.scale * n)
    }

    /// Is every ray from `s` along a direction between `lo` and `hi` blocked by the boundary
    /// (module docs)?
    fn blocked(&self, s: &[Point; 2], lo: Point, hi: Point) -> bool {
        let crosses = |a: Point, b: Point| {
            s.iter().all(|&p| {
                ray_crosses(p, lo, a, b, self.scale) && ray_crosses(p, hi, a, b, self.scale)
            })
        };
        let rings = std::iter::once(self.poly.ring(0))
            .chain(self.obstacles.rings().iter().map(|r| r.as_slice()));
        for ring in rings {
            let n = ring.len();
            for k in 0..n {
                let (a, v, b) = (ring[k], ring[(k + 1) % n], ring[(k + 2) % n]);
                if crosses(a, v) {
                    return true;
                }
                let o = cross(sub(v, a), sub(b, a));
                if o.abs() <= 1e-9 * dist(v, a) * dist(b, a) {
                    continue;
                }
                let sv = cross(sub(b, a), sub(v, a)).signum(); // v's side of the line a→b
                let outside = self.strictly(a, b, s, -sv)
                    || (self.strictly(a, b, s, sv)
                        && (self.strictly(a, v, s, -cross(sub(v, a), sub(b, a)).signum())
                            || self.strictly(v, b, s, -cross(sub(b, v), sub(a, v)).signum())));
                if outside && crosses(a, b) {
                    return true;
                }
            }
        }
        false
    }

    /// The box provably holds no jaw grasp of the gripper: its contacts are too far apart or
    /// too close, or every closing line through them is blocked (module docs). Never with
    /// fingers.
    pub(crate) fn holds_no_jaw_grasp(&self, (i, j): (usize, usize), t: [[f64; 2]; 2]) -> bool {
        let Some(g) = &self.gripper else {
            return false;
        };
        let (s1, s2) = (self.segment(i, t[0]), self.segment(j, t[1]));
        let far = [
            dist(s1[0], s2[0]),
            dist(s1[0], s2[1]),
            dist(s1[1], s2[0]),
            dist(s1[1], s2[1]),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        if segment_distance(s1, s2) > g.max_opening * (1.0 + 1e-12)
            || far < g.min_opening * (1.0 - 1e-12)
        {
            return true;
        }
        let corners = [
            sub(s1[0], s2[0]),
            sub(s1[0], s2[1]),
            sub(s1[1], s2[0]),
            sub(s1[1], s2[1]),
        ];
        // Jaws squeeze: ⟨n₁, p₂ − p₁⟩ > 0 and ⟨n₂, p₁ − p₂⟩ > 0 at a jaw grasp; each is
        // linear in p₂ − p₁, so its largest value over the box is at a corner.
        let most = |n: Point, sign: f64| {
            corners
                .iter()
                .map(|c| sign * (n[0] * c[0] + n[1] * c[1]))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        if most(self.normals[i], -1.0) <= 0.0 || most(self.normals[j], 1.0) <= 0.0 {
            return true;
        }
        if let Some([lo, hi]) = angular_extremes(&corners) {
            if self.blocked(&s1, lo, hi) || self.blocked(&s2, [-lo[0], -lo[1]], [-hi[0], -hi[1]]) {
                return true;
            }
        }
        false
    }

    /// A lower bound on μ* over the box (0 when none can be taken).
    pub(crate) fn min_mu_bound(&self, (i, j): (usize, usize), t: [[f64; 2]; 2]) -> f64 {
        let (s1, s2) = (self.segment(i, t[0]), self.segment(j, t[1]));
        min_mu_lower_bound(s1, self.normals[i], s2, self.normals[j]).unwrap_or(0.0)
    }

    /// The box's upper bound on Q at friction `mu`, or `None` when it provably holds no jaw
    /// grasp, or no force-closure one.
    pub(crate) fn bound(
        &self,
        (i, j): (usize, usize),
        t: [[f64; 2]; 2],
        mu: f64,
        lambda: f64,
    ) -> Result<Option<f64>> {
        if self.holds_no_jaw_grasp((i, j), t) || self.min_mu_bound((i, j), t) > mu * (1.0 + 1e-9) {
            return Ok(None);
        }
        let c = self.poly.center_of_mass();
        let mut w: Vec<Wrench> = Vec::with_capacity(8);
        for (e, tt) in [(i, t[0]), (j, t[1])] {
            let edge = &self.edges[e];
            for p in edge_primitives(0, edge, c, mu, Convention::Exact)? {
                for &x in &tt {
                    w.push(p.wrench(edge.tau_at(x), lambda));
                }
            }
        }
        let q = quality(&w)?;
        // Q = 0 is exact: the origin is not strictly inside the larger hull, so no grasp of
        // the box is force closure.
        Ok(Some(q * (1.0 + 1e-9)))
    }
}
