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
//! **The jaw constraints only drop boxes that provably hold no jaw grasp**, by the tests of
//! `gripper::pair_boxes`: the bound stays a bound on every jaw grasp left.
//!
//! **Incumbents** are real jaw grasps: at each box the jaws are closed on the line through the
//! box's centre contacts ([`crate::gripper::jaw::jaw_grasp`]), whatever they touch.
//!
//! Best first; a box is halved along its longer interval (in length). Boxes whose bound is
//! within the tolerance of the incumbent are dropped but their bound is kept for the answer's
//! upper bound; boxes narrower than 10⁻⁹ × the extent are not split again.

use crate::error::{Error, Result};
use crate::geometry::contact::half_angle;
use crate::geometry::polygon::Polygon;
use crate::geometry::wrench::check_lambda;
use crate::gripper::best_first::{best_first, Limits, Objective, PairBox};
use crate::gripper::jaw::{jaw_grasp_among, JawGrasp, JawPose, ParallelJaw};
use crate::gripper::obstacles::Obstacles;
pub(crate) use crate::gripper::pair_boxes::Ctx;
use crate::synthesis::problem::{check_time_limit, check_tolerance};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// Most boxes one search evaluates.
pub const MAX_JAW_BOXES: usize = 2_000_000;

pub use crate::gripper::pair_boxes::MAX_PAIR_EDGES;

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
    ///
    /// ```
    /// use grasp2d::gripper::{JawRules, ParallelJaw};
    /// let r = JawRules::new(ParallelJaw::new(1.0), 0.4);
    /// assert_eq!((r.mu, r.lambda), (0.4, 1.0));
    /// ```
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
        check_tolerance(self.tolerance)?;
        check_time_limit(self.time_limit)?;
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

/// The objective of the jaw search: the best Q, bounded from above per box.
struct BestQuality<'a> {
    ctx: &'a Ctx<'a>,
    poly: &'a Polygon,
    rules: &'a JawRules,
    best_q: f64,
    best: Option<JawGrasp>,
}

impl Objective for BestQuality<'_> {
    const MAXIMISE: bool = true;

    fn bound(&self, pair: (usize, usize), t: PairBox, parent: Option<f64>) -> Result<Option<f64>> {
        let b = self.ctx.bound(pair, t, self.rules.mu, self.rules.lambda)?;
        Ok(b.map(|b| parent.map_or(b, |p| b.min(p))))
    }

    fn try_centre(&mut self, pair: (usize, usize), t: PairBox) -> Result<()> {
        let [p1, p2] = self.ctx.centre(pair, t);
        if let Some(pose) = JawPose::through(p1, p2) {
            let r = self.rules;
            let g = jaw_grasp_among(self.poly, &r.gripper, &pose, r.mu, r.lambda, &r.obstacles)?;
            if g.quality > self.best_q {
                self.best_q = g.quality;
                self.best = Some(g);
            }
        }
        Ok(())
    }

    fn may_improve(&self, b: f64) -> bool {
        b > self.best_q
    }

    fn settled(&self, b: f64) -> bool {
        b * (1.0 - self.rules.tolerance) <= self.best_q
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
///
/// ```
/// use grasp2d::gripper::{synthesize_jaw_cancellable, JawRules, ParallelJaw};
/// use std::sync::atomic::AtomicBool;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let rules = JawRules::new(ParallelJaw::new(1.2), 0.5);
/// let r = synthesize_jaw_cancellable(&square, &rules, &AtomicBool::new(false))?;
/// assert!(r.certified);
/// # Ok::<(), grasp2d::Error>(())
/// ```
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
    let mut objective = BestQuality {
        ctx: &ctx,
        poly,
        rules,
        best_q: 0.0,
        best: None,
    };
    let limits = Limits {
        start,
        time_limit: rules.time_limit,
        max_boxes: MAX_JAW_BOXES,
    };
    let out = best_first(&mut objective, &ctx, &pairs, &limits, cancel)?;
    let (best_q, best) = (objective.best_q, objective.best);
    answer.boxes = out.boxes;
    answer.infeasible = out.infeasible;
    answer.stopped = out.stopped;
    answer.quality = best_q;
    answer.upper_bound = out.kept.unwrap_or(0.0).max(best_q);
    answer.gap = if answer.upper_bound > 0.0 {
        (answer.upper_bound - best_q) / answer.upper_bound
    } else {
        0.0
    };
    answer.certified = answer.gap <= rules.tolerance;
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
    use crate::geometry::polygon::Point;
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
