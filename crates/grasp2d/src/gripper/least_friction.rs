//! `"objective": "min_mu"`: the grasp by two fingers, or by a parallel jaw, that needs the
//! least friction, certified (docs/gripper.md, "The grasp needing least friction").
//!
//! A branch and bound over pairs of edges × boxes of contact positions that **minimises** μ*
//! ([`crate::gripper::min_mu()`]). A box's lower bound is
//! [`crate::gripper::min_mu::min_mu_lower_bound`]: the directions p₂ − p₁ of its pairs fill
//! the parallelogram S₂ − S₁, which lies in the cone of its two angularly extreme corners when
//! it excludes the origin, and over that cone the least angle to each normal is exact
//! (0 inside, else at the nearer extreme ray); so the bound is exact at a point box and tends
//! to μ* as the box shrinks. The incumbent is μ* of the box centre's two contacts (fingers), or
//! of the jaw grasp on the closing line through them ([`crate::gripper::jaw::jaw_grasp`],
//! within the gripper's opening). With a gripper the boxes that provably hold no jaw grasp are
//! dropped as in [`crate::gripper::jaw_search`]. Fingers search every ring's edges (two
//! fingers in a hole pushing outward are an expanding grasp), jaws the exterior's.
//!
//! Certified when the incumbent is within the tolerance of the lower bound, relatively, or
//! within 10⁻¹² absolutely (μ* = 0, two parallel edges facing, is reached only in the limit
//! of rounding).

use crate::error::Result;
use crate::geometry::contact::half_angle;
use crate::geometry::polygon::Polygon;
use crate::geometry::wrench::check_lambda;
use crate::gripper::best_first::{best_first, Limits, Objective, PairBox};
use crate::gripper::jaw::{jaw_grasp_among, pair_quality, JawGrasp, JawPose, ParallelJaw};
use crate::gripper::jaw_search::Ctx;
use crate::gripper::min_mu::min_mu_on_edges;
use crate::gripper::obstacles::Obstacles;
use crate::synthesis::problem::{check_time_limit, check_tolerance};
use crate::synthesis::Contact;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// Most boxes one search evaluates.
pub const MAX_BOXES: usize = 2_000_000;

/// The rules of a least-friction search.
#[derive(Debug, Clone, PartialEq)]
pub struct LeastFrictionRules {
    /// A parallel-jaw gripper, or `None` for two point fingers anywhere on the boundary.
    pub gripper: Option<ParallelJaw>,
    /// What the jaws' approach must not meet (read with a gripper only).
    pub obstacles: Obstacles,
    /// The friction at which the answer's `quality` is reported (0: none reported).
    pub mu: f64,
    /// Metric factor λ of that quality.
    pub lambda: f64,
    /// Relative gap to certify, in (0, 1).
    pub tolerance: f64,
    /// Stop after this many seconds.
    pub time_limit: Option<f64>,
}

/// The answer of [`least_friction`].
#[derive(Debug, Clone, PartialEq)]
pub struct LeastFriction {
    /// μ* of the best grasp found; `None` when none is force closure for any friction.
    pub min_mu: Option<f64>,
    /// No grasp under the rules needs less friction (∞ when no grasp can be force closure).
    pub lower_bound: f64,
    /// (min_mu − lower_bound) / min_mu, 0 when both are 0 or none was found and none exists.
    pub gap: f64,
    /// Within the tolerance (module docs).
    pub certified: bool,
    /// The two contacts of the best grasp.
    pub contacts: Vec<Contact>,
    /// The jaw grasp, with a gripper.
    pub jaw: Option<JawGrasp>,
    /// Q of the best grasp's contacts at `mu` (0 when μ ≤ μ*).
    pub quality: f64,
    /// Boxes evaluated.
    pub boxes: usize,
    /// The time or box limit stopped the search.
    pub stopped: bool,
    /// Wall-clock seconds.
    pub seconds: f64,
    /// Why there is no grasp, when there is none.
    pub reason: Option<String>,
}

/// The objective of the least-friction search: the least μ*, bounded from below per box.
struct LeastMu<'a> {
    ctx: &'a Ctx<'a>,
    poly: &'a Polygon,
    rules: &'a LeastFrictionRules,
    /// The incumbent: μ*, the pair (edge, t) twice, the jaw grasp.
    best: f64,
    best_pair: Option<[(usize, f64); 2]>,
    best_jaw: Option<JawGrasp>,
}

impl Objective for LeastMu<'_> {
    const MAXIMISE: bool = false;

    fn bound(&self, pair: (usize, usize), t: PairBox, parent: Option<f64>) -> Result<Option<f64>> {
        if self.ctx.holds_no_jaw_grasp(pair, t) {
            return Ok(None);
        }
        Ok(Some(
            self.ctx.min_mu_bound(pair, t).max(parent.unwrap_or(0.0)),
        ))
    }

    fn try_centre(&mut self, pair: (usize, usize), t: PairBox) -> Result<()> {
        let ctx = self.ctx;
        match &self.rules.gripper {
            None => {
                let (i, j) = pair;
                let ti = 0.5 * (t[0][0] + t[0][1]);
                let tj = 0.5 * (t[1][0] + t[1][1]);
                let m = min_mu_on_edges(&ctx.edges[i], ti, &ctx.edges[j], tj)?;
                if let Some(m) = m.filter(|&m| m < self.best) {
                    self.best = m;
                    self.best_pair = Some([(ctx.edges[i].index, ti), (ctx.edges[j].index, tj)]);
                }
            }
            Some(g) => {
                let [p1, p2] = ctx.centre(pair, t);
                if let Some(pose) = JawPose::through(p1, p2) {
                    let r = self.rules;
                    let jg = jaw_grasp_among(self.poly, g, &pose, r.mu, r.lambda, &r.obstacles)?;
                    let fits = jg.opening.is_some_and(|o| g.refuses(o).is_none());
                    if let Some(m) = jg.min_mu.filter(|&m| fits && m < self.best) {
                        self.best = m;
                        self.best_pair = Some([
                            (jg.contacts[0].edge, jg.contacts[0].t),
                            (jg.contacts[1].edge, jg.contacts[1].t),
                        ]);
                        self.best_jaw = Some(jg);
                    }
                }
            }
        }
        Ok(())
    }

    fn may_improve(&self, b: f64) -> bool {
        b.is_finite() && b < self.best
    }

    fn settled(&self, b: f64) -> bool {
        within(self.best, b, self.rules.tolerance)
    }
}

fn within(best: f64, lower: f64, tol: f64) -> bool {
    best.is_finite() && (best - lower <= tol * best || best - lower <= 1e-12)
}

/// The grasp needing the least friction (module docs).
///
/// ```
/// use grasp2d::gripper::least_friction::{least_friction, LeastFrictionRules};
/// use grasp2d::Polygon;
/// // A rectangle: opposite sides are parallel, so no friction is needed at all (μ* = 0).
/// let r = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None)?;
/// let rules = LeastFrictionRules { gripper: None, obstacles: Default::default(), mu: 0.0, lambda: 1.0, tolerance: 1e-3, time_limit: None };
/// let a = least_friction(&r, &rules, &grasp2d::cancel::NEVER)?;
/// assert!(a.certified && a.min_mu.unwrap() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// Invalid rules, naming the field; `Interrupted` once `cancel` is set.
pub fn least_friction(
    poly: &Polygon,
    rules: &LeastFrictionRules,
    cancel: &AtomicBool,
) -> Result<LeastFriction> {
    if let Some(g) = &rules.gripper {
        g.validate()?;
        crate::gripper::jaw_search::point_pads(g)?;
    }
    half_angle(rules.mu)?;
    check_lambda(rules.lambda)?;
    check_tolerance(rules.tolerance)?;
    check_time_limit(rules.time_limit)?;
    let start = Instant::now();
    let ctx = Ctx::new(poly, rules.gripper, &rules.obstacles)?;
    let pairs = ctx.pairs();
    let mut objective = LeastMu {
        ctx: &ctx,
        poly,
        rules,
        best: f64::INFINITY,
        best_pair: None,
        best_jaw: None,
    };
    let limits = Limits {
        start,
        time_limit: rules.time_limit,
        max_boxes: MAX_BOXES,
    };
    let out = best_first(&mut objective, &ctx, &pairs, &limits, cancel)?;
    let LeastMu {
        best,
        best_pair,
        best_jaw,
        ..
    } = objective;
    let (boxes, stopped) = (out.boxes, out.stopped);
    // The least bound set aside or left (∞: none, no grasp can be force closure).
    let lower = out.kept.unwrap_or(f64::INFINITY);
    let lower_bound = lower.min(best);
    let gap = if best.is_finite() && best > 0.0 {
        (best - lower_bound) / best
    } else if best.is_finite() || lower_bound.is_infinite() {
        0.0
    } else {
        1.0
    };
    let certified = if best.is_finite() {
        within(best, lower_bound, rules.tolerance)
    } else {
        lower_bound.is_infinite()
    };
    let contact = |(e, t): (usize, f64)| {
        let edge = poly.edge(e);
        Contact {
            edge: e,
            t,
            tau: edge.tau_at(t),
            point: edge.point_at(t),
            reachable: crate::geometry::reach::reachable(poly, e, t),
        }
    };
    let contacts: Vec<Contact> = best_pair.map_or(Vec::new(), |p| p.map(contact).to_vec());
    let quality = match (&best_jaw, best_pair) {
        (Some(j), _) => j.quality,
        (None, Some([(a, ta), (b, tb)])) if rules.mu > 0.0 => {
            let (ea, eb) = (poly.edge(a), poly.edge(b));
            pair_quality(poly, (&ea, ta), (&eb, tb), rules.mu, rules.lambda)?.0
        }
        _ => 0.0,
    };
    let reason = best_pair.is_none().then(|| {
        if lower_bound.is_infinite() {
            "no two-contact grasp is force closure for any friction".to_string()
        } else {
            "no force-closure grasp found before the search stopped".to_string()
        }
    });
    Ok(LeastFriction {
        min_mu: best.is_finite().then_some(best),
        lower_bound,
        gap,
        certified,
        contacts,
        jaw: best_jaw,
        quality,
        boxes,
        stopped,
        seconds: start.elapsed().as_secs_f64(),
        reason,
    })
}
