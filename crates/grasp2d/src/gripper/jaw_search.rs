//! The certified best parallel-jaw grasp of a polygon: a branch and bound over pairs of
//! exterior edges and boxes of contact positions (docs/gripper.md, "Jaw synthesis").
//!
//! **The relaxation.** Every jaw grasp with point pads is a pair of contacts, t₁ on exterior
//! edge e₁ and t₂ on exterior edge e₂ (at a vertex, with either adjacent edge's normal:
//! [`crate::gripper::jaw`]), so the jaw optimum is at most the optimum of two friction
//! fingers on exterior edges. A box is an edge pair with an interval of t on each; its upper
//! bound is **Q of the hull of its eight extreme wrenches** (each primitive wrench at both
//! ends of its contact's interval): a primitive's torque is affine in its contact's position,
//! so every grasp of the box has its four wrenches on the eight wrenches' segments, inside
//! that hull, and Q only grows with the set (a ball about the origin inside the grasp's hull
//! is inside the larger one). The bound is inflated by 10⁻⁹ (relative) against rounding, and
//! is capped by the parent box's. It tends to Q as the box shrinks (Q is Lipschitz in the
//! torques).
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
//!
//! **Incumbents** are real jaw grasps: at each box the jaws are closed on the line through the
//! box's centre contacts ([`crate::gripper::jaw::jaw_grasp`]), whatever they touch.
//!
//! Best first; a box is halved along its longer interval (in length). Boxes whose bound is
//! within the tolerance of the incumbent are dropped but their bound is kept for the answer's
//! upper bound; boxes narrower than 10⁻⁹ × the extent are not split again.

use crate::error::{finite, non_negative, Error, Result};
use crate::geometry::point::{cross, sub};
use crate::geometry::polygon::{Edge, Point, Polygon};
use crate::geometry::wrench::{check_lambda, Wrench};
use crate::gripper::jaw::{jaw_grasp_among, ray_crosses, JawGrasp, JawPose, ParallelJaw};
use crate::gripper::min_mu::{angular_extremes, inward_normal, min_mu_lower_bound};
use crate::gripper::obstacles::Obstacles;
use crate::metrics::quality::quality;
use crate::regions::friction::{edge_primitives, half_angle, Convention};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// Most boxes one search evaluates.
pub const MAX_JAW_BOXES: usize = 2_000_000;

/// Most edges a pair search takes (about 2·10⁶ edge pairs, each a box in the queue before
/// the first split); a larger outline is refused, naming `polygon`: simplify it.
pub const MAX_PAIR_EDGES: usize = 2000;

/// The rules of a jaw synthesis.
#[derive(Debug, Clone, PartialEq)]
pub struct JawRules {
    /// The gripper.
    pub gripper: ParallelJaw,
    /// What the jaws' approach must not meet ([`crate::gripper::obstacles`]).
    pub obstacles: Obstacles,
    /// Coulomb friction at both contacts.
    pub mu: f64,
    /// Metric factor λ.
    pub lambda: f64,
    /// Relative optimality gap to certify, in (0, 1).
    pub tolerance: f64,
    /// Stop after this many seconds.
    pub time_limit: Option<f64>,
}

impl JawRules {
    /// Rules for `gripper` with friction `mu`, λ = 1, tolerance 10⁻³.
    pub fn new(gripper: ParallelJaw, mu: f64) -> Self {
        JawRules {
            gripper,
            obstacles: Obstacles::none(),
            mu,
            lambda: 1.0,
            tolerance: 1e-3,
            time_limit: None,
        }
    }

    fn validate(&self) -> Result<()> {
        self.gripper.validate()?;
        point_pads(&self.gripper)?;
        half_angle(self.mu)?;
        check_lambda(self.lambda)?;
        finite("tolerance", self.tolerance)?;
        if !(self.tolerance > 0.0 && self.tolerance < 1.0) {
            return Err(Error::invalid(
                "tolerance",
                format!("must lie strictly between 0 and 1, got {}", self.tolerance),
            ));
        }
        if let Some(t) = self.time_limit {
            non_negative("time_limit", t)?;
            if t == 0.0 {
                return Err(Error::invalid("time_limit", "must be positive, got 0"));
            }
        }
        Ok(())
    }
}

/// The searches take point pads: a finite pad is refused, naming `gripper.pad_width`.
pub(crate) fn point_pads(g: &ParallelJaw) -> Result<()> {
    if g.pad_width != 0.0 {
        return Err(Error::invalid(
            "gripper.pad_width",
            format!(
                "the searches take point pads (0); a finite pad ({}) is evaluated by check at a jaw pose",
                g.pad_width
            ),
        ));
    }
    Ok(())
}

/// The answer of [`synthesize_jaw`].
#[derive(Debug, Clone, PartialEq)]
pub struct JawSynthesis {
    /// Q of the best jaw grasp found (0 when none).
    pub quality: f64,
    /// No jaw grasp under the rules has a larger Q.
    pub upper_bound: f64,
    /// (upper_bound − quality) / upper_bound, 0 when upper_bound is 0.
    pub gap: f64,
    /// gap ≤ tolerance.
    pub certified: bool,
    /// The best jaw grasp (None when quality is 0).
    pub best: Option<JawGrasp>,
    /// Edge pairs searched, boxes evaluated.
    pub edge_pairs: usize,
    /// Boxes evaluated.
    pub boxes: usize,
    /// Boxes dropped as holding no jaw grasp (opening, friction, blocked).
    pub infeasible: usize,
    /// The time limit or the box limit stopped the search.
    pub stopped: bool,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Why the quality is 0, when it is.
    pub reason: Option<String>,
}

struct Item {
    bound: f64,
    pair: usize,
    t: [[f64; 2]; 2],
}

impl PartialEq for Item {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        self.bound.total_cmp(&o.bound)
    }
}

/// What a box search over pairs of edges needs of the polygon: the edges searched (the
/// exterior's with a gripper, every ring's for fingers), their normals, the gripper.
pub(crate) struct Ctx<'a> {
    pub(crate) poly: &'a Polygon,
    pub(crate) gripper: Option<ParallelJaw>,
    pub(crate) obstacles: &'a Obstacles,
    pub(crate) edges: Vec<Edge>,
    pub(crate) normals: Vec<Point>,
    scale: f64,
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
    fn bound(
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

/// The certified best jaw grasp of `poly` under `rules` (module docs).
///
/// ```
/// use grasp2d::gripper::{synthesize_jaw, JawRules, ParallelJaw};
/// use grasp2d::Polygon;
/// let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let a = synthesize_jaw(&square, &JawRules::new(ParallelJaw::new(1.2), 0.5))?;
/// assert!(a.certified && a.quality > 0.0);
/// assert!(a.best.unwrap().opening.unwrap() <= 1.2);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// Invalid rules, naming the field.
pub fn synthesize_jaw(poly: &Polygon, rules: &JawRules) -> Result<JawSynthesis> {
    synthesize_jaw_cancellable(poly, rules, &crate::cancel::NEVER)
}

/// [`synthesize_jaw`], stopping with [`Error::Interrupted`] once `cancel` is set (polled
/// every 256 boxes).
///
/// # Errors
/// As [`synthesize_jaw`], and `Interrupted`.
pub fn synthesize_jaw_cancellable(
    poly: &Polygon,
    rules: &JawRules,
    cancel: &AtomicBool,
) -> Result<JawSynthesis> {
    rules.validate()?;
    let start = Instant::now();
    let ctx = Ctx::new(poly, Some(rules.gripper), &rules.obstacles)?;
    let mut answer = JawSynthesis {
        quality: 0.0,
        upper_bound: 0.0,
        gap: 0.0,
        certified: true,
        best: None,
        edge_pairs: 0,
        boxes: 0,
        infeasible: 0,
        stopped: false,
        seconds: 0.0,
        reason: None,
    };
    if rules.mu == 0.0 {
        answer.reason =
            Some("two frictionless contacts are never force closure: give mu > 0".into());
        return Ok(answer);
    }
    let pairs = ctx.pairs();
    answer.edge_pairs = pairs.len();
    let mut heap = BinaryHeap::new();
    for (k, &pair) in pairs.iter().enumerate() {
        if k % 4096 == 4095 {
            crate::cancel::check(cancel)?;
        }
        let t = [[0.0, 1.0], [0.0, 1.0]];
        answer.boxes += 1;
        match ctx.bound(pair, t, rules.mu, rules.lambda)? {
            Some(b) if b > 0.0 => heap.push(Item {
                bound: b,
                pair: k,
                t,
            }),
            Some(_) => {}
            None => answer.infeasible += 1,
        }
    }
    let mut best_q = 0.0;
    let mut kept = 0.0f64; // the largest bound set aside (within tolerance, or too small to split)
    let min_width = ctx.min_width();
    let tol = rules.tolerance;
    let try_pose = |ctx: &Ctx,
                    pair: (usize, usize),
                    t: [[f64; 2]; 2],
                    best_q: &mut f64,
                    best: &mut Option<JawGrasp>|
     -> Result<()> {
        let [p1, p2] = ctx.centre(pair, t);
        if let Some(pose) = JawPose::through(p1, p2) {
            let g = jaw_grasp_among(
                poly,
                &rules.gripper,
                &pose,
                rules.mu,
                rules.lambda,
                &rules.obstacles,
            )?;
            if g.quality > *best_q {
                *best_q = g.quality;
                *best = Some(g);
            }
        }
        Ok(())
    };
    let mut best: Option<JawGrasp> = None;
    let mut popped = 0usize;
    while let Some(item) = heap.pop() {
        if item.bound * (1.0 - tol) <= best_q {
            kept = kept.max(item.bound);
            break;
        }
        let stop_time = rules
            .time_limit
            .is_some_and(|l| start.elapsed().as_secs_f64() > l);
        if stop_time || answer.boxes >= MAX_JAW_BOXES {
            answer.stopped = true;
            kept = kept.max(item.bound);
            break;
        }
        popped += 1;
        if popped.is_multiple_of(256) {
            crate::cancel::check(cancel)?;
        }
        let pair = pairs[item.pair];
        try_pose(&ctx, pair, item.t, &mut best_q, &mut best)?;
        let (k, len) = ctx.split_axis(pair, item.t);
        if len < min_width {
            kept = kept.max(item.bound);
            continue;
        }
        let mid = 0.5 * (item.t[k][0] + item.t[k][1]);
        for half in [[item.t[k][0], mid], [mid, item.t[k][1]]] {
            let mut t = item.t;
            t[k] = half;
            answer.boxes += 1;
            match ctx.bound(pair, t, rules.mu, rules.lambda)? {
                Some(b) => {
                    let b = b.min(item.bound);
                    if b <= best_q {
                        continue;
                    }
                    if b * (1.0 - tol) <= best_q {
                        kept = kept.max(b);
                        continue;
                    }
                    heap.push(Item {
                        bound: b,
                        pair: item.pair,
                        t,
                    });
                }
                None => answer.infeasible += 1,
            }
        }
    }
    if let Some(top) = heap.peek() {
        kept = kept.max(top.bound);
    }
    answer.quality = best_q;
    answer.upper_bound = kept.max(best_q);
    answer.gap = if answer.upper_bound > 0.0 {
        (answer.upper_bound - best_q) / answer.upper_bound
    } else {
        0.0
    };
    answer.certified = answer.gap <= tol;
    if best_q == 0.0 {
        answer.reason = Some(if answer.upper_bound == 0.0 {
            format!(
                "no jaw grasp is force closure at mu {} within the opening range",
                rules.mu
            )
        } else {
            format!(
                "no force-closure jaw grasp found; none has Q above {:e} (the upper bound of \
                 the boxes left{})",
                answer.upper_bound,
                if answer.stopped {
                    " when the search stopped"
                } else {
                    ", narrower than 1e-9 of the extent: not split again"
                }
            )
        });
    }
    answer.best = best;
    answer.seconds = start.elapsed().as_secs_f64();
    Ok(answer)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gripper::jaw::{touches, TOUCH_TOLERANCE};
    use crate::test_rng::Rng;

    /// Is (p1 on e1, p2 on e2) a jaw grasp: both extreme crossings of their line, normals
    /// facing the jaws? (The opening is checked apart.)
    fn is_jaw_grasp(
        poly: &Polygon,
        obstacles: &[Vec<Point>],
        p1: Point,
        p2: Point,
        n1: Point,
        n2: Point,
    ) -> bool {
        let Some(pose) = JawPose::through(p1, p2) else {
            return false;
        };
        // The approaches: p1 − s·u and p2 + s·u against every obstacle edge (a 2 × 2 solve).
        let d = [p2[0] - p1[0], p2[1] - p1[1]];
        let hits = |p: Point, d: Point, a: Point, b: Point| {
            let e = [b[0] - a[0], b[1] - a[1]];
            let det = -d[0] * e[1] + d[1] * e[0];
            if det == 0.0 {
                return false;
            }
            let r = [a[0] - p[0], a[1] - p[1]];
            let s = (-r[0] * e[1] + r[1] * e[0]) / det;
            let l = (d[0] * r[1] - d[1] * r[0]) / det;
            s >= 0.0 && (0.0..=1.0).contains(&l)
        };
        for r in obstacles {
            for k in 0..r.len() {
                let (a, b) = (r[k], r[(k + 1) % r.len()]);
                if hits(p1, [-d[0], -d[1]], a, b) || hits(p2, d, a, b) {
                    return false;
                }
            }
        }
        let (u, _) = pose.axes();
        let Some([a, b]) = touches(poly, &pose).unwrap() else {
            return false;
        };
        let s = |p: Point| p[0] * u[0] + p[1] * u[1];
        let tol = 1e3 * TOUCH_TOLERANCE * poly.extent();
        (s(p1) - a.s).abs() <= tol
            && (s(p2) - b.s).abs() <= tol
            && n1[0] * u[0] + n1[1] * u[1] > 0.0
            && n2[0] * u[0] + n2[1] * u[1] < 0.0
    }

    #[test]
    fn dropped_boxes_hold_no_jaw_grasp() {
        // Random outlines with notches, random boxes: wherever the box is dropped (squeeze
        // sense, blocked lines, opening), no sampled pair of it is a jaw grasp in range.
        let mut rng = Rng::new(2207);
        let (mut dropped, mut blocked_only) = (0, 0);
        for case in 0..200 {
            let n = 5 + case % 8;
            let v: Vec<Point> = (0..n)
                .map(|k| {
                    let a = (k as f64 + rng.range(0.2, 0.8)) * std::f64::consts::TAU / n as f64;
                    let r = rng.range(0.3, 1.0);
                    [r * a.cos(), r * a.sin()]
                })
                .collect();
            let poly = Polygon::new(v, None).unwrap();
            let gripper = ParallelJaw::new(rng.range(0.5, 2.5));
            // Half the cases among random segments and triangles about the object.
            let mut rings = Vec::new();
            if case % 2 == 1 {
                for _ in 0..1 + case % 3 {
                    let c = [rng.range(-1.6, 1.6), rng.range(-1.6, 1.6)];
                    let k = 2 + rng.below(2);
                    rings.push(
                        (0..k)
                            .map(|_| [c[0] + rng.range(-0.5, 0.5), c[1] + rng.range(-0.5, 0.5)])
                            .collect::<Vec<Point>>(),
                    );
                }
            }
            let obstacles = Obstacles::new(rings.clone()).unwrap();
            let ctx = Ctx::new(&poly, Some(gripper), &obstacles).unwrap();
            let pairs = ctx.pairs();
            for _ in 0..40 {
                let (i, j) = pairs[rng.below(pairs.len())];
                let mut t = [[0.0; 2]; 2];
                for side in &mut t {
                    let (a, b) = (rng.next(), rng.next());
                    let w = rng.log_range(1e-3, 1.0);
                    *side = [a.min(b) * (1.0 - w), a.min(b) * (1.0 - w) + w];
                }
                if !ctx.holds_no_jaw_grasp((i, j), t) {
                    continue;
                }
                dropped += 1;
                let mut squeeze_or_range = false;
                for a in 0..=6 {
                    for b in 0..=6 {
                        let ta = t[0][0] + (t[0][1] - t[0][0]) * a as f64 / 6.0;
                        let tb = t[1][0] + (t[1][1] - t[1][0]) * b as f64 / 6.0;
                        let (p1, p2) = (ctx.edges[i].point_at(ta), ctx.edges[j].point_at(tb));
                        let (n1, n2) = (ctx.normals[i], ctx.normals[j]);
                        let d = ((p1[0] - p2[0]).powi(2) + (p1[1] - p2[1]).powi(2)).sqrt();
                        let facing = (n1[0] * (p2[0] - p1[0]) + n1[1] * (p2[1] - p1[1])) > 0.0
                            && (n2[0] * (p1[0] - p2[0]) + n2[1] * (p1[1] - p2[1])) > 0.0;
                        if !facing || d > gripper.max_opening {
                            squeeze_or_range = true;
                        }
                        let ok =
                            is_jaw_grasp(&poly, &rings, p1, p2, n1, n2) && d <= gripper.max_opening;
                        assert!(
                            !ok,
                            "case {case}: a jaw grasp in a dropped box {t:?} of {:?}",
                            (i, j)
                        );
                    }
                }
                blocked_only += !squeeze_or_range as usize;
            }
        }
        assert!(
            dropped > 500 && blocked_only > 50,
            "{dropped} {blocked_only}"
        );
    }
}
