//! Robust synthesis (issue 23, item 4; docs/robust.md, "Robust synthesis"): the grasp whose
//! **worst-case** Q over its uncertainty set is largest (max–min), with a certified upper bound
//! no grasp under the rules exceeds, and the nominal Q given up for robustness.
//!
//! For a nominal grasp g (one arc-length position per finger on an edge), N(g) is the set
//! [`crate::robust::worst`] bounds: every contact within arc length δ of its nominal point
//! along its ring (crossing vertices), μ over its interval; R(g) = min over N(g) of Q. The
//! search is the synthesis' best-first branch and bound ([`crate::synthesis::queue`]), its edge
//! sets reached through the hierarchy of arcs (`synthesis::hierarchy`, whose nominal bounds at
//! the least μ of the set bound R too), over boxes of nominal positions, one edge per finger,
//! with its own bound:
//!
//! * **lower**: R(centre), `quality_lower` of [`worst_case`] at the box centre (proved), the
//!   incumbent;
//! * **upper**: with c_i the centre and h_i the half-width of finger i's interval, every g of
//!   the box has, in N(g), the arc interval of radius max(0, δ − h_i) about c_i and a point of
//!   its own edge within max(0, h_i − δ) of c_i. So R(g) ≤ Q(x*) + λ·max_i max(0, h_i − δ),
//!   x* any grasp of the set with those radii about the centre (its worst one found, a real
//!   grasp: `quality_upper`). When every h_i ≤ δ this is the exact least Q over the common
//!   part C(B) = ∩ N(g) of the box (the corner theorem), and it tends to R(centre) as the
//!   boxes shrink; wider boxes pay the Lipschitz term of the nominal Q (Lemma 2), or, finger by
//!   finger, λ|u_z|ρ_i along the facet normals u of the hull at x* (the support form).

use crate::error::{Error, Result};
use crate::fourth_finger::force_space::q_f;
use crate::geometry::polygon::Polygon;
use crate::metrics::quality::quality_and_normals;
use crate::regions::friction::{edge_primitives, Convention};
use crate::robust::grasp::{quality, wrenches, Grasp as RobustGrasp};
use crate::robust::worst::{worst_case, Goal, Limits, Stop, Uncertainty, Worst};
use crate::synthesis::arcs::{multichoose, ArcTree, Families};
use crate::synthesis::hierarchy::{Leaf, Leaves, Tiered};
use crate::synthesis::problem::{Contact, Rules, TracePoint};
use crate::synthesis::progress::IGNORED;
use crate::synthesis::queue::{run, BoxSearch, Incumbents, Node};
use crate::tolerances::BOUND_SLACK;
use std::collections::BinaryHeap;
use std::sync::atomic::AtomicBool;
use web_time::Instant;

/// The uncertainty of every grasp the synthesis considers: the same arc-length radius δ for
/// every finger (fingers are interchangeable) and an optional friction interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetUncertainty {
    /// δ ≥ 0: each contact anywhere within arc length δ of its nominal point.
    pub contact: f64,
    /// μ ∈ [lo, hi] (0 ≤ lo ≤ hi) instead of the rules' nominal μ; `None`: the nominal μ.
    pub mu: Option<[f64; 2]>,
}

/// The answer of [`robust_synthesize`].
#[derive(Debug, Clone, PartialEq)]
pub struct RobustSynthesis {
    /// Proved: every grasp of the answer's uncertainty set has Q ≥ this (its worst-case Q).
    pub quality_lower: f64,
    /// The Q of the worst grasp found in the answer's set ([`RobustSynthesis::worst`]).
    pub quality_upper: f64,
    /// No grasp under the rules has a worst-case Q above this.
    pub upper_bound: f64,
    /// (upper_bound − quality_lower) / upper_bound (0 when the bound is 0).
    pub gap: f64,
    /// The gap is within the rules' tolerance and the search ran to its end.
    pub certified: bool,
    /// The nominal contacts of the answer (empty when no grasp has a positive worst case).
    pub contacts: Vec<Contact>,
    /// The worst case of the answer's set (None without contacts).
    pub worst: Option<Worst>,
    /// The answer's Q at its nominal contacts and the rules' μ (what `check` gives).
    pub nominal_quality: f64,
    /// The ordinary synthesis under the same rules: its best Q, and its upper bound.
    pub nominal_optimum: f64,
    /// The ordinary synthesis' upper bound.
    pub nominal_upper_bound: f64,
    /// nominal_optimum − nominal_quality: the nominal Q given up for robustness (within the
    /// tolerance of the nominal search, so it may be slightly negative).
    pub given_up: f64,
    /// Edge multisets of `fingers` edges with room for a contact (most never opened).
    pub edge_sets: usize,
    /// Boxes evaluated (each two worst-case searches).
    pub boxes: usize,
    /// Seconds, both searches.
    pub seconds: f64,
    /// The time limit stopped the robust search.
    pub timed_out: bool,
    /// The box limit stopped it.
    pub box_limit_reached: bool,
    /// Why the worst-case Q is 0, when it is.
    pub reason: Option<String>,
    /// The robust search's bounds against time.
    pub trace: Vec<TracePoint>,
}

/// Check `u` and the rules the robust search supports.
fn validate(rules: &Rules, u: &SetUncertainty) -> Result<()> {
    rules.validate()?;
    if !(u.contact.is_finite() && u.contact >= 0.0) {
        return Err(Error::invalid(
            "uncertainty.contact",
            format!("must be finite and non-negative, got {}", u.contact),
        ));
    }
    if let Some([lo, hi]) = u.mu {
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo <= hi) {
            return Err(Error::invalid(
                "uncertainty.mu",
                format!("must be [lo, hi] with 0 <= lo <= hi, finite, got [{lo}, {hi}]"),
            ));
        }
    }
    if rules.top != 1 {
        return Err(Error::invalid(
            "top",
            "robust synthesis (\"uncertainty\") reports one grasp: top must be 1",
        ));
    }
    if rules.certify_top {
        return Err(Error::invalid(
            "certify_top",
            "is not supported with \"uncertainty\" (one grasp is reported)",
        ));
    }
    if rules.reachable_only {
        return Err(Error::invalid(
            "reachable_only",
            "is not supported with \"uncertainty\" (perturbed contacts leave the reachable pieces)",
        ));
    }
    Ok(())
}

/// The polygon edges longer than twice the margin.
fn usable_edges(poly: &Polygon, margin: f64) -> Vec<usize> {
    (0..poly.len())
        .filter(|&i| poly.edge(i).length > 2.0 * margin)
        .collect()
}

/// The box search: nominal positions are arc lengths s along each finger's edge.
struct Search<'a> {
    poly: &'a Polygon,
    /// Polygon edge of each usable edge.
    edges: Vec<usize>,
    sets: Vec<[u32; 4]>,
    k: usize,
    mu: f64,
    unc: SetUncertainty,
    lambda: f64,
    limits: Limits,
    /// Rounding allowance added to every upper bound.
    slack: f64,
    found: Incumbents,
    last: f64,
    /// atan μ_lo: the roots' Q_f and the arcs' bounds are at the least μ of the set.
    phi: f64,
    margin: f64,
}

impl Search<'_> {
    fn contacts(&self, set: u32, s: &[f64; 4]) -> Vec<(usize, f64)> {
        let es = self.sets[set as usize];
        (0..self.k)
            .map(|i| {
                let e = self.edges[es[i] as usize];
                (e, (s[i] / self.poly.edge(e).length).clamp(0.0, 1.0))
            })
            .collect()
    }

    /// The worst case of the grasp at positions `s` of `set`, radii `radii`.
    fn worst(&self, set: u32, s: &[f64; 4], radii: Vec<f64>) -> Result<Worst> {
        let g = RobustGrasp {
            contacts: self.contacts(set, s),
            mu: self.mu,
            lambda: self.lambda,
            convention: Convention::Exact,
        };
        let u = Uncertainty {
            contact: radii,
            mu: self.unc.mu,
        };
        worst_case(self.poly, &g, &u, &self.limits, Goal::Worst)
    }
}

impl Search<'_> {
    /// The support bound of Theorem 2 (docs/robust.md): for each facet normal u of the hull at
    /// the worst grasp `x` found, max(0, max_j ⟨u, w_j⟩ + λ|u_z|·ρ_i(j)), ρ_i = max(0, h_i − δ)
    /// the room finger i's own edge leaves; the least over u (infinity without facets).
    fn support_bound(&self, x: &Worst, half: &[f64]) -> Result<f64> {
        let w = wrenches(self.poly, &x.contacts, x.mu, self.lambda, Convention::Exact)?;
        let mut normals = Vec::new();
        quality_and_normals(&w, &mut normals)?;
        let per = w.len() / self.k.max(1);
        let rho: Vec<f64> = half
            .iter()
            .map(|&h| (h - self.unc.contact).max(0.0))
            .collect();
        Ok(normals.iter().fold(f64::INFINITY, |best, u| {
            let m = w.iter().enumerate().fold(f64::NEG_INFINITY, |m, (j, wj)| {
                let d = u[0] * wj[0] + u[1] * wj[1] + u[2] * wj[2];
                m.max(d + self.lambda * u[2].abs() * rho[j / per.max(1)])
            });
            best.min(m.max(0.0))
        }))
    }
}

impl BoxSearch for Search<'_> {
    fn dims(&self) -> usize {
        self.k
    }
    fn edge_set(&self, set: u32) -> [u32; 4] {
        self.sets[set as usize]
    }
    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<f64> {
        let k = self.k;
        let delta = self.unc.contact;
        let centre: [f64; 4] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let half: [f64; 4] = std::array::from_fn(|i| 0.5 * (hi[i] - lo[i]));
        // Lower: the proved worst case at the centre.
        let own = self.worst(set, &centre, vec![delta; k])?;
        self.last = own.quality_lower;
        if own.quality_lower > 0.0 && self.found.improves(set, own.quality_lower) {
            self.found.record(set, centre, own.quality_lower);
        }
        // Upper: the common part of the box's sets, and the Lipschitz term beyond it.
        let radii: Vec<f64> = half[..k].iter().map(|&h| (delta - h).max(0.0)).collect();
        let rho = half[..k]
            .iter()
            .fold(0.0_f64, |m, &h| m.max((h - delta).max(0.0)));
        if half[..k].iter().all(|&h| h == 0.0) {
            return Ok((own.quality_upper + self.slack).min(cap));
        }
        let x = self.worst(set, &centre, radii)?;
        let mut ub = x.quality_upper + self.lambda * rho;
        if rho > 0.0 {
            ub = ub.min(self.support_bound(&x, &half[..k])?);
        }
        Ok((ub + self.slack).min(cap))
    }
    fn last_quality(&self) -> f64 {
        self.last
    }
    fn best(&self) -> f64 {
        self.found.best
    }
    fn threshold(&self) -> f64 {
        self.found.threshold()
    }
    fn incumbents(&self) -> &Incumbents {
        &self.found
    }
}

impl Search<'_> {
    /// Q_f of the primitive directions of edge set `s` (usable-edge indices) at μ_lo.
    fn cap(&self, s: &[u32; 4]) -> f64 {
        let mut alphas = Vec::with_capacity(2 * self.k);
        for &i in &s[..self.k] {
            let a = self.poly.edge(self.edges[i as usize]).alpha;
            if self.phi > 0.0 {
                alphas.push((a - self.phi).rem_euclid(std::f64::consts::TAU));
                alphas.push((a + self.phi).rem_euclid(std::f64::consts::TAU));
            } else {
                alphas.push(a);
            }
        }
        q_f(&alphas)
    }
}

/// The hierarchy of arcs feeds edge sets; its nominal bounds (at μ_lo) bound R too
/// (R(g) ≤ Q(g, μ_lo)). No corners or samples are tried ahead: the seeds' roots are
/// evaluated as any box.
impl Leaves for Search<'_> {
    fn fingers(&self) -> usize {
        self.k
    }
    fn lambda(&self) -> f64 {
        self.lambda
    }
    fn add_set(&mut self, edges: [u32; 4]) -> Result<Leaf> {
        let cap = self.cap(&edges);
        if cap <= 0.0 {
            return Ok(Leaf::NoSpan);
        }
        let (mut lo, mut hi) = ([0.0; 4], [0.0; 4]);
        for j in 0..self.k {
            lo[j] = self.margin;
            hi[j] = self.poly.edge(self.edges[edges[j] as usize]).length - self.margin;
        }
        self.sets.push(edges);
        self.found.push_set(edges.map(|i| self.edges[i as usize]));
        Ok(Leaf::Root(Node {
            ub: cap + BOUND_SLACK,
            set: (self.sets.len() - 1) as u32,
            lo,
            hi,
            fresh: true,
            depth: 0,
            lower: 0.0,
            arcs: false,
        }))
    }
    fn set_normals(
        &self,
        _edges: [u32; 4],
        _out: &mut Vec<crate::geometry::wrench::Wrench>,
    ) -> Result<()> {
        Ok(())
    }
    fn try_corners(&mut self, _set: u32) -> Result<()> {
        Ok(())
    }
    fn sample(&self, _edges: [u32; 4], _at: [f64; 4]) -> Result<f64> {
        Ok(0.0)
    }
    fn try_grasp(&mut self, _set: u32, _at: [f64; 4]) -> Result<()> {
        Ok(())
    }
    fn best_normals(&self, _out: &mut Vec<crate::geometry::wrench::Wrench>) -> Result<()> {
        Ok(())
    }
}

/// The contact of `poly` at parameter `t` of edge `e`, as the synthesis reports it.
fn contact(poly: &Polygon, (e, t): (usize, f64)) -> Contact {
    let edge = poly.edge(e);
    Contact {
        edge: e,
        t,
        tau: edge.tau_at(t),
        point: edge.point_at(t),
        reachable: crate::geometry::reach::reachable(poly, e, t),
    }
}

/// The grasp of `rules.fingers` fingers on `poly` whose worst-case Q over `u` is largest, with
/// a certified upper bound, and the ordinary synthesis under the same rules for the nominal Q
/// given up (module docs, docs/robust.md). `rules.tolerance` is the relative gap certified;
/// each worst case is bracketed to a quarter of it.
///
/// # Errors
/// [`Error::InvalidInput`] naming the field: invalid rules, δ negative or not finite, a bad μ
/// interval, `top` > 1, `certify_top`, `reachable_only`; [`Error::Interrupted`] once `cancel` is set.
///
/// ```
/// use grasp2d::robust::synthesis::{robust_synthesize, SetUncertainty};
/// use grasp2d::synthesis::Rules;
/// let rect = grasp2d::Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]], None)?;
/// let rules = Rules { fingers: 2, mu: 0.5, ..Rules::default() };
/// let u = SetUncertainty { contact: 0.2, mu: None };
/// let a = robust_synthesize(&rect, &rules, &u, &grasp2d::cancel::NEVER)?;
/// // A proved worst case within its bound, bought with some nominal Q.
/// assert!(a.certified && 0.0 < a.quality_lower && a.quality_lower <= a.upper_bound);
/// assert!(a.quality_lower <= a.nominal_quality);
/// assert!(a.nominal_quality <= a.nominal_upper_bound);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn robust_synthesize(
    poly: &Polygon,
    rules: &Rules,
    u: &SetUncertainty,
    cancel: &AtomicBool,
) -> Result<RobustSynthesis> {
    validate(rules, u)?;
    let start = Instant::now();
    let nominal = crate::synthesis::synthesize_cancellable(poly, rules, cancel)?;
    let k = rules.fingers;
    let edges = usable_edges(poly, rules.margin);
    let mu_lo = u.mu.map_or(rules.mu, |m| m[0]);
    let mut answer = RobustSynthesis {
        quality_lower: 0.0,
        quality_upper: 0.0,
        upper_bound: 0.0,
        gap: 0.0,
        certified: true,
        contacts: Vec::new(),
        worst: None,
        nominal_quality: 0.0,
        nominal_optimum: nominal.quality,
        nominal_upper_bound: nominal.upper_bound,
        given_up: 0.0,
        edge_sets: 0,
        boxes: 0,
        seconds: 0.0,
        timed_out: false,
        box_limit_reached: false,
        reason: None,
        trace: Vec::new(),
    };
    if mu_lo == 0.0 && k < 4 {
        answer.reason = Some(format!(
            "{k} frictionless contacts cannot reach force closure in the plane, and μ = 0 is in the uncertainty set: every grasp's worst case is 0 (use fingers 4 or a friction interval above 0)"
        ));
        answer.seconds = start.elapsed().as_secs_f64();
        return Ok(answer);
    }
    if edges.is_empty() {
        answer.reason = Some(format!(
            "margin {} leaves no room for a contact on any edge",
            rules.margin
        ));
        answer.seconds = start.elapsed().as_secs_f64();
        return Ok(answer);
    }
    answer.edge_sets =
        usize::try_from(multichoose(edges.len() as u64, k as u64)).unwrap_or(usize::MAX);
    let phi = mu_lo.atan();
    let c = poly.center_of_mass();
    // The arcs' families at μ_lo, as the plain search builds them: per edge its inward normal
    // (frictionless) or its two cone edges, with their torque ranges over the margin's room.
    let mut prims: Vec<Families> = Vec::with_capacity(edges.len());
    let mut scale = 1.0_f64;
    for &i in &edges {
        let e = poly.edge(i);
        scale = scale.max(e.length);
        let [lo, hi] = e.tau_range();
        let room = [lo + rules.margin, hi - rules.margin];
        if phi > 0.0 {
            prims.push(
                edge_primitives(0, &e, c, mu_lo, Convention::Exact)?
                    .iter()
                    .map(|p| {
                        let (a, b) = (p.torque(room[0]), p.torque(room[1]));
                        (p.theta, [a.min(b), a.max(b)])
                    })
                    .collect(),
            );
        } else {
            prims.push(vec![(e.alpha, room)]);
        }
    }
    let tree = ArcTree::new(&prims, rules.lambda);
    let directions: Vec<f64> = edges.iter().map(|&i| poly.edge(i).alpha).collect();
    let r_max = (0..poly.len())
        .map(|i| crate::geometry::point::norm(crate::geometry::point::sub(poly.edge(i).start, c)))
        .fold(0.0, f64::max);
    let search = Search {
        poly,
        edges,
        found: Incumbents::new(0),
        sets: Vec::new(),
        k,
        mu: rules.mu,
        unc: *u,
        lambda: rules.lambda,
        limits: Limits {
            tolerance: 0.25 * rules.tolerance,
            ..Limits::default()
        },
        slack: BOUND_SLACK * (1.0 + (rules.lambda * r_max).powi(2)).sqrt(),
        last: 0.0,
        phi,
        margin: rules.margin,
    };
    let (mut t, root) = Tiered::new(search, tree);
    let mut heap = Vec::new();
    if root.ub > 0.0 {
        heap.push(root);
        t.seed(&directions, &mut heap)?;
    }
    let mut outcome = run(
        &mut t,
        BinaryHeap::from(heap),
        rules,
        start,
        scale,
        cancel,
        &IGNORED,
    )?;
    outcome.boxes += t.seeded;
    let spanning = t.spanning + t.inner.sets.len();
    let search = t.inner;
    answer.boxes = outcome.boxes;
    answer.timed_out = outcome.timed_out;
    answer.box_limit_reached = outcome.box_limit;
    answer.trace = outcome.trace;
    let best_at = search.found.best_at;
    if let Some((set, s)) = best_at {
        let w = search.worst(set, &s, vec![u.contact; k])?;
        let contacts = search.contacts(set, &s);
        answer.nominal_quality =
            quality(poly, &contacts, rules.mu, rules.lambda, Convention::Exact)?;
        answer.contacts = contacts.iter().map(|&x| contact(poly, x)).collect();
        answer.quality_lower = w.quality_lower;
        answer.quality_upper = w.quality_upper;
        answer.given_up = answer.nominal_optimum - answer.nominal_quality;
        answer.worst = Some(w);
    }
    answer.upper_bound = outcome.upper_bound.max(answer.quality_lower);
    answer.gap = if answer.upper_bound > 0.0 {
        (answer.upper_bound - answer.quality_lower) / answer.upper_bound
    } else {
        0.0
    };
    answer.certified = outcome.first_certified && answer.gap <= rules.tolerance;
    if answer.quality_lower <= 0.0 {
        answer.reason = Some(if spanning == 0 {
            format!("no {k} edges have force directions that positively span the plane at μ = {mu_lo}: no force-closure grasp")
        } else if answer.upper_bound <= 0.0 {
            format!(
                "no placement of {k} fingers keeps force closure over the whole uncertainty set"
            )
        } else {
            "no grasp with a positive worst case found before the search stopped".to_string()
        });
    }
    answer.seconds = start.elapsed().as_secs_f64();
    Ok(answer)
}

/// The name of a worst-case search's stop, as the JSON answers write it.
///
/// ```
/// use grasp2d::robust::{synthesis::stop_name, worst::Stop};
/// assert_eq!(stop_name(Stop::Done), "done");
/// assert_eq!(stop_name(Stop::Boxes), "max_boxes");
/// ```
pub fn stop_name(s: Stop) -> &'static str {
    match s {
        Stop::Done => "done",
        Stop::Boxes => "max_boxes",
        Stop::Time => "time_limit",
        Stop::Resolution => "resolution",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_uncertainty_is_named() {
        let sq = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None).unwrap();
        let rules = Rules {
            fingers: 2,
            mu: 0.5,
            ..Rules::default()
        };
        let bad = |u: SetUncertainty, r: &Rules| match robust_synthesize(
            &sq,
            r,
            &u,
            &crate::cancel::NEVER,
        ) {
            Err(Error::InvalidInput { field, .. }) => field,
            other => panic!("{other:?}"),
        };
        let u = SetUncertainty {
            contact: -0.1,
            mu: None,
        };
        assert_eq!(bad(u, &rules), "uncertainty.contact");
        let u = SetUncertainty {
            contact: f64::NAN,
            mu: None,
        };
        assert_eq!(bad(u, &rules), "uncertainty.contact");
        let u = SetUncertainty {
            contact: 0.1,
            mu: Some([0.5, 0.2]),
        };
        assert_eq!(bad(u, &rules), "uncertainty.mu");
        let u = SetUncertainty {
            contact: 0.1,
            mu: None,
        };
        assert_eq!(
            bad(
                u,
                &Rules {
                    top: 2,
                    ..rules.clone()
                }
            ),
            "top"
        );
        assert_eq!(
            bad(
                u,
                &Rules {
                    reachable_only: true,
                    ..rules
                }
            ),
            "reachable_only"
        );
    }
}
