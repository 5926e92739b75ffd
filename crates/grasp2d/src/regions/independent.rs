//! Maximal independent regions (paper 001, section 3.4: Proposition 2, eq. 23–29; section 4).
//!
//! An *independent region* is a segment of each contact's edge such that a finger anywhere in
//! each segment gives force closure; the criterion, as in the paper, is to maximise the shortest
//! one, L. Regions are intervals [τ_p⁻, τ_p⁺] of the normal torque τ_n (the arc coordinate of the
//! edge), so a set of regions is a box in τ_n-space.
//!
//! For one non-redundant grasp the force-closure set is {δε < 0} with δ, ε affine in τ_n
//! ([`crate::regions::decomposition`]). Proposition 2: the box is inside it iff all its vertices v satisfy
//! (δ_v ≥ 0 and ε_v ≤ 0) or (δ_v ≤ 0 and ε_v ≥ 0) with the *same* choice for every vertex
//! (eq. 23): the set is the union of two convex sets, and a convex box lies in the union only by
//! lying in one of them (the boundary δ = 0 or ε = 0 is included, as in the paper; the open
//! interior of the box is force-closure).
//!
//! **Shipped formulation.** Each branch (δ ≥ 0 & ε ≤ 0, or δ ≤ 0 & ε ≥ 0) is convex, and because
//! δ is affine, "δ ≥ 0 at all 2^m vertices" is the single linear constraint that its minimum over
//! the box is ≥ 0: δ₀ + Σ_p (c_p > 0 ? c_p τ_p⁻ : c_p τ_p⁺) ≥ 0. So each branch is one small exact
//! LP (max L s.t. L ≤ τ_p⁺ − τ_p⁻, τ_min ≤ τ_p⁻ ≤ τ_p⁺ ≤ τ_max, two constraints); the better
//! branch wins (a branch that no point of the edges satisfies is recognised exactly without an
//! LP, and one the whole edges satisfy needs none). The paper's own formulation, If-Then
//! constraints (eq. 24–27) encoded with big-M (eq. 28–29) over all vertices, is
//! [`milp_max_min_length`], kept as a cross-check and for the benchmark.
//!
//! **Beyond the paper.** Only the shortest region is fixed by "max L" (docs/conventions.md: the table's
//! other regions are one optimum among many). After L is found, the regions that are not binding
//! are grown as far as force closure allows, lexicographically (max-min fairness): the next
//! shortest is maximised with the first held, and so on. Contacts the grasp does not involve get
//! their whole edge. A contact whose edge has zero length (τ_min = τ_max, a fixed finger) keeps
//! that point and does not count in L.
//!
//! [`solve`] applies this to every non-redundant grasp of the decomposition (section 4, last
//! paragraph) and ranks them by L. The answer is the best box inside *one* non-redundant grasp's
//! force-closure set, as in the paper; a larger box covered only by the union of several could
//! exist.
//!
//! **Scale invariance.** Force closure does not depend on the unit of length: multiplying every
//! torque (every τ_n range and τ_t) by s > 0 multiplies δ and ε by s and leaves the force-closure
//! set, scaled, the same. The LPs, their tolerances and the cofactor check of a box's centre do
//! not share that invariance (microlp's tolerances are absolute, and a unit force next to a
//! torque of 10⁶ makes a wrench nearly parallel to the torque axis). So every entry point
//! ([`solve`], [`solve_grasp`], [`max_min_box`], [`milp_max_min_length`]) first divides every
//! torque by an internal unit, the power of ten nearest to the problem's characteristic length
//! (the largest |τ| of any edge end or τ_t), solves there (every |τ| below 3.2), and multiplies
//! the regions and L back; an end of a region at its edge's end is returned as that end exactly.
//! A power of ten, not the length itself: a change of unit by 10^k (mm, m, km) gives the same
//! internal problem up to rounding, so the answer for 10^k·P is 10^k times the answer for P up
//! to rounding, and a problem already of size ~1 (unit 1, like the paper's) is solved exactly as
//! before. Any other factor s gives an internal problem scaled by s/10^k ∈ [0.32, 3.2], whose
//! answer agrees to the solver's tolerances (~10⁻⁹ of the size in L).

use crate::error::{finite, Error, Result};
use crate::metrics::closure::cofactor_sign;
use crate::regions::decomposition::{self, Affine, Grasp};
use crate::regions::friction::{self, Convention, Primitive};
use microlp::{ComparisonOp, OptimizationDirection, Problem as Lp, Variable};
use rayon::prelude::*;

/// Largest number of contacts accepted by [`RegionProblem::new`] (also at most
/// [`decomposition::MAX_PRIMITIVES`] primitive wrenches).
pub const MAX_CONTACTS: usize = 64;

/// Relative size below which a δ/ε coefficient is folded into the constant (see
/// `add_vertex_bound`): keeps each LP row within the 10⁶ coefficient span microlp recommends.
const TINY_COEF: f64 = 1e-7;

/// A region problem: each contact's normal-torque range (its edge) and the primitive wrenches.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionProblem {
    ranges: Vec<[f64; 2]>,
    primitives: Vec<Primitive>,
}

impl RegionProblem {
    /// Validate and build. `ranges[c] = [τ_min, τ_max]` of contact c (finite, τ_min ≤ τ_max);
    /// every primitive must name a contact in range. Errors name `contacts[c].tau_min` etc.
    pub fn new(ranges: Vec<[f64; 2]>, primitives: Vec<Primitive>) -> Result<Self> {
        if ranges.is_empty() {
            return Err(Error::invalid("contacts", "is empty"));
        }
        if ranges.len() > MAX_CONTACTS {
            return Err(Error::invalid(
                "contacts",
                format!(
                    "has {} contacts, above the limit of {MAX_CONTACTS}",
                    ranges.len()
                ),
            ));
        }
        for (c, r) in ranges.iter().enumerate() {
            finite(format!("contacts[{c}].tau_min"), r[0])?;
            finite(format!("contacts[{c}].tau_max"), r[1])?;
            if r[0] > r[1] {
                return Err(Error::invalid(
                    format!("contacts[{c}].tau_min"),
                    format!(
                        "is {} but tau_max is {} (tau_min must not exceed tau_max)",
                        r[0], r[1]
                    ),
                ));
            }
        }
        if primitives.len() > decomposition::MAX_PRIMITIVES {
            return Err(Error::invalid(
                "contacts",
                format!(
                    "give {} primitive wrenches, above the limit of {}",
                    primitives.len(),
                    decomposition::MAX_PRIMITIVES
                ),
            ));
        }
        for (w, p) in primitives.iter().enumerate() {
            if p.contact >= ranges.len() {
                return Err(Error::invalid(
                    format!("primitives[{w}].contact"),
                    format!("is {} but there are {} contacts", p.contact, ranges.len()),
                ));
            }
            for (name, v) in [("theta", p.theta), ("scale", p.scale), ("offset", p.offset)] {
                finite(format!("contacts[{}].{name}", p.contact), v)?;
            }
        }
        Ok(RegionProblem { ranges, primitives })
    }

    /// Frictionless contacts given as (θ, [τ_min, τ_max]).
    pub fn frictionless(contacts: &[(f64, [f64; 2])]) -> Result<Self> {
        let prims = contacts
            .iter()
            .enumerate()
            .map(|(c, &(th, _))| Primitive::frictionless(c, th))
            .collect();
        Self::new(contacts.iter().map(|c| c.1).collect(), prims)
    }

    /// Friction contacts given at wrench level as (θ, [τ_min, τ_max], τ_t) with μ > 0, in the
    /// chosen convention ([`Convention::Paper`] reproduces the paper's table).
    pub fn with_friction(
        contacts: &[(f64, [f64; 2], f64)],
        mu: f64,
        convention: Convention,
    ) -> Result<Self> {
        let mut prims = Vec::with_capacity(2 * contacts.len());
        for (c, &(th, _, tt)) in contacts.iter().enumerate() {
            prims.extend(
                friction::primitives(c, th, tt, mu, convention)
                    .map_err(|e| e.within(format!("contacts[{c}]")))?,
            );
        }
        Self::new(contacts.iter().map(|c| c.1).collect(), prims)
    }

    /// The contacts' normal-torque ranges.
    pub fn ranges(&self) -> &[[f64; 2]] {
        &self.ranges
    }

    /// The primitive wrenches.
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    fn length(&self, c: usize) -> f64 {
        self.ranges[c][1] - self.ranges[c][0]
    }

    /// The unit of length of the internal computations (module docs, "Scale invariance"): the
    /// power of ten nearest (in ratio) to the characteristic length, the largest |τ| of any
    /// edge end or primitive offset τ_t; 1 when every one is 0.
    fn unit(&self) -> f64 {
        let m = self
            .ranges
            .iter()
            .flatten()
            .chain(self.primitives.iter().map(|p| &p.offset))
            .fold(0.0_f64, |m, x| m.max(x.abs()));
        if !(m > 0.0 && m.is_finite()) {
            return 1.0;
        }
        // |log10 m| ≤ 324, so the cast is exact; 10^k is exact for |k| ≤ 22.
        let u = 10f64.powi(m.log10().round() as i32);
        if u.is_normal() {
            u
        } else {
            m
        }
    }

    /// The same problem with every torque divided by `unit` (force directions and the factors a
    /// of τ = a·τ_n + b are dimensionless and stay).
    fn in_unit(&self, unit: f64) -> RegionProblem {
        RegionProblem {
            ranges: self
                .ranges
                .iter()
                .map(|r| [r[0] / unit, r[1] / unit])
                .collect(),
            primitives: self
                .primitives
                .iter()
                .map(|p| Primitive {
                    offset: p.offset / unit,
                    ..*p
                })
                .collect(),
        }
    }

    /// Largest |τ| of any edge end, for tolerances (plus 1: only used on problems in the
    /// internal unit, where it lies in [1, 4.2]).
    fn scale(&self) -> f64 {
        1.0 + self
            .ranges
            .iter()
            .flatten()
            .fold(0.0_f64, |m, x| m.max(x.abs()))
    }
}

/// Which convex branch of eq. 23 a box lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Branch {
    /// δ ≥ 0 and ε ≤ 0 at every vertex (S_h⁺ ∩ S_i⁻ of eq. 20).
    DeltaPositive,
    /// δ ≤ 0 and ε ≥ 0 at every vertex (S_h⁻ ∩ S_i⁺).
    DeltaNegative,
}

/// The regions of one non-redundant grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct GraspRegions {
    /// The grasp and its δ/ε.
    pub grasp: Grasp,
    /// Labels of its primitive wrenches (1-based contact index, `r`/`l` with friction).
    pub labels: Vec<String>,
    /// The contacts it involves.
    pub contacts: Vec<usize>,
    /// L: the shortest region over the involved contacts of positive edge length.
    pub min_length: f64,
    /// One region [τ⁻, τ⁺] per contact (whole edge for contacts not involved).
    pub regions: Vec<[f64; 2]>,
    /// The branch of eq. 23 the box lies in.
    pub branch: Branch,
}

/// All regions of a problem: every non-redundant grasp with a force-closure box, best first.
#[derive(Debug, Clone, PartialEq)]
pub struct Regions {
    /// The grasp with the largest L (`None` if no grasp admits force closure).
    pub best: Option<GraspRegions>,
    /// Every grasp that admits force closure, by L descending (ties keep decomposition order).
    pub grasps: Vec<GraspRegions>,
    /// Why `best` is `None`.
    pub reason: Option<String>,
    /// Non-redundant grasps left out because the LP solver failed on them (with and without
    /// presolve): an answer, never an error. 0 on every problem of the tests.
    pub unsolved: usize,
}

/// What an LP over the box maximises.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Objective {
    /// t, with every free positive-length contact's length ≥ t.
    Common,
    /// The length of one involved contact (index into `contacts`).
    Length(usize),
    /// The sum of the lengths of the contacts in the bit mask (bit q = `contacts[q]`).
    Sum(u32),
}

/// δ or ε restricted to the involved contacts, scaled to unit largest coefficient.
#[derive(Debug, Clone)]
struct Row {
    coef: Vec<f64>,
    constant: f64,
}

fn row(a: &Affine, contacts: &[usize]) -> Row {
    let mut coef: Vec<f64> = contacts
        .iter()
        .map(|&c| a.coef.get(c).copied().unwrap_or(0.0))
        .collect();
    let m = coef.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let mut constant = a.constant;
    if m > 0.0 {
        for x in coef.iter_mut() {
            *x /= m;
            if x.abs() < 1e-12 {
                *x = 0.0;
            }
        }
        constant /= m;
    }
    Row { coef, constant }
}

/// Levels reached by the lexicographic growth and the box reaching them.
type Grown = (Vec<f64>, Vec<[f64; 2]>);

struct Ctx<'a> {
    problem: &'a RegionProblem,
    contacts: Vec<usize>,
    delta: Row,
    epsilon: Row,
}

impl<'a> Ctx<'a> {
    fn new(problem: &'a RegionProblem, grasp: &Grasp) -> Self {
        let contacts = grasp.contacts(&problem.primitives);
        Ctx {
            delta: row(&grasp.delta, &contacts),
            epsilon: row(&grasp.epsilon, &contacts),
            contacts,
            problem,
        }
    }

    fn positive(&self, q: usize) -> bool {
        self.problem.length(self.contacts[q]) > 0.0
    }

    /// Add "min over the box of sign·r ≥ 0" (sign = +1) or "max ≤ 0" (sign = −1 on r).
    ///
    /// A coefficient below [`TINY_COEF`] of the row's largest (rows are scaled to 1) would put
    /// the LP outside the solver's recommended coefficient range (nearly parallel edges make
    /// eq. 12–13 blow up); its term is replaced by its worst case over the whole edge, which only
    /// shrinks the feasible set, so every box found still satisfies eq. 23.
    fn add_vertex_bound(
        lp: &mut Lp,
        r: &Row,
        sign: f64,
        lo: &[Variable],
        hi: &[Variable],
        ranges: &[[f64; 2]],
    ) -> bool {
        // min over the box of sign·(r₀ + Σ c_p τ_p) ≥ 0.
        let mut terms = Vec::new();
        let mut rhs = -sign * r.constant;
        for (q, &c) in r.coef.iter().enumerate() {
            let c = sign * c;
            if c.abs() <= TINY_COEF {
                if let Some(&[a, b]) = ranges.get(q) {
                    rhs -= (c * a).min(c * b);
                }
            } else if c > 0.0 {
                terms.push((lo[q], c));
            } else {
                terms.push((hi[q], c));
            }
        }
        if terms.is_empty() {
            return rhs <= 0.0;
        }
        lp.add_constraint(terms.as_slice(), ComparisonOp::Ge, rhs);
        true
    }

    /// One LP of the shipped formulation. `floor[q]`: `Some(v)` holds contact q's length ≥ v,
    /// `None` makes it take part in the common t. Returns (objective, box of involved contacts).
    fn solve_box(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
        let m = self.contacts.len();
        let ranges: Vec<[f64; 2]> = self
            .contacts
            .iter()
            .map(|&c| self.problem.ranges[c])
            .collect();
        let mut lp = Lp::new(OptimizationDirection::Maximize);
        let free: Vec<usize> = (0..m)
            .filter(|&q| self.positive(q) && floor[q].is_none())
            .collect();
        let t_max = free
            .iter()
            .map(|&q| ranges[q][1] - ranges[q][0])
            .fold(f64::INFINITY, f64::min);
        let t_max = if t_max.is_finite() { t_max } else { 0.0 };
        let t_obj = if objective == Objective::Common {
            1.0
        } else {
            0.0
        };
        let t = lp.add_var(t_obj, (0.0, t_max));
        let mut lo = Vec::with_capacity(m);
        let mut hi = Vec::with_capacity(m);
        for (q, r) in ranges.iter().enumerate() {
            let w = match objective {
                Objective::Length(x) if x == q => 1.0,
                Objective::Sum(mask) if mask >> q & 1 == 1 => 1.0,
                _ => 0.0,
            };
            lo.push(lp.add_var(-w, (r[0], r[1])));
            hi.push(lp.add_var(w, (r[0], r[1])));
        }
        for q in 0..m {
            lp.add_constraint(
                [(hi[q], 1.0), (lo[q], -1.0)].as_slice(),
                ComparisonOp::Ge,
                0.0,
            );
            if !self.positive(q) {
                continue;
            }
            match floor[q] {
                None => lp.add_constraint(
                    [(hi[q], 1.0), (lo[q], -1.0), (t, -1.0)].as_slice(),
                    ComparisonOp::Ge,
                    0.0,
                ),
                Some(v) => {
                    let v = (v - 1e-9 * (1.0 + v.abs())).max(0.0);
                    lp.add_constraint(
                        [(hi[q], 1.0), (lo[q], -1.0)].as_slice(),
                        ComparisonOp::Ge,
                        v,
                    )
                }
            }
        }
        let (sd, se) = match branch {
            Branch::DeltaPositive => (1.0, -1.0),
            Branch::DeltaNegative => (-1.0, 1.0),
        };
        if !Self::add_vertex_bound(&mut lp, &self.delta, sd, &lo, &hi, &ranges)
            || !Self::add_vertex_bound(&mut lp, &self.epsilon, se, &lo, &hi, &ranges)
        {
            return Ok(None);
        }
        // These LPs have a handful of rows; presolve costs more than it saves (about 30 %).
        // A solver failure (not infeasibility) is retried once with presolve, which starts
        // from another basis; a second failure is the caller's to turn into an answer.
        let attempt = |presolve: bool| {
            let mut options = microlp::SolveOptions::default();
            options.presolve = presolve;
            lp.solve_with(options)
        };
        let solved = match attempt(false) {
            Err(e) if !matches!(e, microlp::Error::Infeasible) => attempt(true),
            other => other,
        };
        let sol = match solved {
            Ok(outcome) => match outcome.into_solution() {
                Ok(s) => s,
                Err(_) => return Err(Error::Solver("region LP was interrupted".into())),
            },
            Err(microlp::Error::Infeasible) => return Ok(None),
            Err(e) => return Err(Error::Solver(format!("region LP: {e}"))),
        };
        let mut boxes = Vec::with_capacity(m);
        for (q, r) in ranges.iter().enumerate() {
            let a = sol.var_value(lo[q]).clamp(r[0], r[1]);
            let b = sol.var_value(hi[q]).clamp(r[0], r[1]);
            if !(a.is_finite() && b.is_finite()) {
                return Err(Error::Solver(
                    "region LP returned a non-finite value".into(),
                ));
            }
            boxes.push([a.min(b), b.max(a)]);
        }
        let value = match objective {
            Objective::Common => sol.var_value(t),
            Objective::Length(q) => boxes[q][1] - boxes[q][0],
            Objective::Sum(mask) => boxes
                .iter()
                .enumerate()
                .filter(|(q, _)| mask >> q & 1 == 1)
                .map(|(_, b)| b[1] - b[0])
                .sum(),
        };
        if !value.is_finite() {
            return Err(Error::Solver(
                "region LP returned a non-finite value".into(),
            ));
        }
        Ok(Some((value, boxes)))
    }

    /// Lexicographic max-min growth after L (module docs), from the stage-one box `boxes`.
    /// Returns the levels and the box reaching them.
    ///
    /// Progressive filling: with the blocked contacts held at their levels and the others at
    /// ≥ t, a free contact is blocked when even alone it cannot exceed t. One LP maximising the
    /// free contacts' total length shows most contacts that can grow; only those it leaves at t
    /// get their own LP. By convexity the contacts that can each exceed t can do so together,
    /// so the next level comes from one more LP.
    fn grow(&self, branch: Branch, l1: f64, mut boxes: Vec<[f64; 2]>) -> Result<Grown> {
        let m = self.contacts.len();
        let tol = 1e-7 * self.problem.scale();
        let full: Vec<f64> = self
            .contacts
            .iter()
            .map(|&c| self.problem.length(c))
            .collect();
        let mut level: Vec<Option<f64>> = (0..m)
            .map(|q| if self.positive(q) { None } else { Some(0.0) })
            .collect();
        if self.whole_edges_fit(branch) {
            let edges = self
                .contacts
                .iter()
                .map(|&c| self.problem.ranges[c])
                .collect();
            return Ok((full, edges));
        }
        let mut t = l1;
        loop {
            // A contact whose whole edge is no longer than t cannot grow.
            for q in 0..m {
                if level[q].is_none() && full[q] <= t + tol {
                    level[q] = Some(t.min(full[q]));
                }
            }
            let free: Vec<usize> = (0..m).filter(|&q| level[q].is_none()).collect();
            if free.is_empty() {
                break;
            }
            if let [q] = free[..] {
                // The last free contact: its level is simply its largest length.
                match self.solve_box(branch, &level, Objective::Common)? {
                    Some((next, b)) if next >= t => {
                        level[q] = Some(next);
                        boxes = b;
                    }
                    _ => level[q] = Some(t),
                }
                break;
            }
            let floors: Vec<Option<f64>> = level.iter().map(|l| Some(l.unwrap_or(t))).collect();
            let mask = free.iter().fold(0u32, |acc, &q| acc | 1 << q);
            let Some((_, summed)) = self.solve_box(branch, &floors, Objective::Sum(mask))? else {
                break;
            };
            boxes = summed;
            let mut blocked = Vec::new();
            for &q in &free {
                if boxes[q][1] - boxes[q][0] > t + tol {
                    continue;
                }
                match self.solve_box(branch, &floors, Objective::Length(q))? {
                    Some((len, _)) if len > t + tol => {}
                    _ => blocked.push(q),
                }
            }
            for &q in &blocked {
                level[q] = Some(t);
            }
            if level.iter().all(Option::is_some) {
                break;
            }
            if level.iter().filter(|l| l.is_none()).count() == 1 {
                continue;
            }
            match self.solve_box(branch, &level, Objective::Common)? {
                Some((next, b)) if next > t + tol => {
                    t = next;
                    boxes = b;
                }
                // Numerically stalled: hold the rest at t (the current box reaches it).
                _ => {
                    for l in level.iter_mut().filter(|l| l.is_none()) {
                        *l = Some(t);
                    }
                    break;
                }
            }
        }
        Ok((level.iter().map(|l| l.unwrap_or(t)).collect(), boxes))
    }

    /// Whether no single point of the edges satisfies the branch, so no LP is needed.
    ///
    /// With f₁ = ±δ and f₂ = ∓ε (both must be ≥ 0), by the minimax theorem some point x of the
    /// edges' box has min(f₁, f₂) ≥ 0 iff φ(λ) = max_x (λ f₁ + (1 − λ) f₂)(x) ≥ 0 for every
    /// λ ∈ [0, 1]; φ is convex and piecewise linear with breaks where a coefficient of
    /// λ f₁ + (1 − λ) f₂ changes sign, so checking λ = 0, 1 and the breaks is exact. Only a clear
    /// negative (beyond rounding) skips the LP.
    fn surely_infeasible(&self, branch: Branch) -> bool {
        let (sd, se) = match branch {
            Branch::DeltaPositive => (1.0, -1.0),
            Branch::DeltaNegative => (-1.0, 1.0),
        };
        let ranges: Vec<[f64; 2]> = self
            .contacts
            .iter()
            .map(|&c| self.problem.ranges[c])
            .collect();
        let g1: Vec<f64> = self.delta.coef.iter().map(|c| sd * c).collect();
        let g2: Vec<f64> = self.epsilon.coef.iter().map(|c| se * c).collect();
        let (k1, k2) = (sd * self.delta.constant, se * self.epsilon.constant);
        let phi = |l: f64| {
            let mut v = l * k1 + (1.0 - l) * k2;
            let mut mag = v.abs();
            for (q, r) in ranges.iter().enumerate() {
                let g = l * g1[q] + (1.0 - l) * g2[q];
                v += (g * r[0]).max(g * r[1]);
                mag += (g * r[0]).abs().max((g * r[1]).abs());
            }
            (v, mag)
        };
        let mut lambdas = vec![0.0, 1.0];
        for q in 0..ranges.len() {
            let d = g2[q] - g1[q];
            if d != 0.0 {
                let l = g2[q] / d;
                if l > 0.0 && l < 1.0 {
                    lambdas.push(l);
                }
            }
        }
        lambdas.into_iter().any(|l| {
            let (v, mag) = phi(l);
            v < -1e-9 * (1.0 + mag)
        })
    }

    /// Whether the whole edges already satisfy the branch (then every region is its edge).
    fn whole_edges_fit(&self, branch: Branch) -> bool {
        let (sd, se) = match branch {
            Branch::DeltaPositive => (1.0, -1.0),
            Branch::DeltaNegative => (-1.0, 1.0),
        };
        let min_over_box = |r: &Row, sign: f64| {
            sign * r.constant
                + r.coef
                    .iter()
                    .zip(&self.contacts)
                    .map(|(&c, &contact)| {
                        let [a, b] = self.problem.ranges[contact];
                        (sign * c * a).min(sign * c * b)
                    })
                    .sum::<f64>()
        };
        min_over_box(&self.delta, sd) >= 0.0 && min_over_box(&self.epsilon, se) >= 0.0
    }
}

/// Stage one for one branch: the largest L and a box reaching it (involved contacts, in the
/// order of [`Grasp::contacts`]), in the problem's unit. `Ok(None)` when the branch admits no
/// box.
pub fn max_min_box(
    problem: &RegionProblem,
    grasp: &Grasp,
    branch: Branch,
) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
    let scaled = Scaled::new(problem);
    let g = scaled.grasp(grasp);
    let ctx = Ctx::new(&scaled.problem, &g);
    let floor = vec![None; ctx.contacts.len()];
    Ok(ctx
        .solve_box(branch, &floor, Objective::Common)?
        .map(|(l, b)| scaled.boxes(&ctx.contacts, l, b)))
}

fn full_regions(problem: &RegionProblem, contacts: &[usize], boxes: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut regions = problem.ranges.clone();
    for (q, &c) in contacts.iter().enumerate() {
        if let (Some(slot), Some(b)) = (regions.get_mut(c), boxes.get(q)) {
            *slot = *b;
        }
    }
    regions
}

/// A problem in its internal unit: the original, the unit, the problem in that unit.
struct Scaled<'a> {
    original: &'a RegionProblem,
    unit: f64,
    problem: RegionProblem,
}

impl<'a> Scaled<'a> {
    fn new(original: &'a RegionProblem) -> Self {
        let unit = original.unit();
        Scaled {
            original,
            unit,
            problem: original.in_unit(unit),
        }
    }

    /// A grasp of the original problem with its δ, ε in the internal unit: they are linear in
    /// the primitive torques, so only the constants (from τ_t) change.
    fn grasp(&self, g: &Grasp) -> Grasp {
        let mut g = g.clone();
        g.delta.constant /= self.unit;
        g.epsilon.constant /= self.unit;
        g
    }

    /// An interval of contact c back in the original unit: an end at the edge's end is that end
    /// exactly, any other is multiplied by the unit and kept within the edge.
    fn interval(&self, c: usize, r: [f64; 2]) -> [f64; 2] {
        let (Some(&edge), Some(&scaled)) =
            (self.original.ranges.get(c), self.problem.ranges.get(c))
        else {
            return r;
        };
        let back = |v: f64| {
            if v == scaled[0] {
                edge[0]
            } else if v == scaled[1] {
                edge[1]
            } else {
                (v * self.unit).clamp(edge[0], edge[1])
            }
        };
        let (a, b) = (back(r[0]), back(r[1]));
        [a.min(b), a.max(b)]
    }

    /// The boxes of the involved `contacts` and L back in the original unit.
    fn boxes(&self, contacts: &[usize], l: f64, boxes: Vec<[f64; 2]>) -> (f64, Vec<[f64; 2]>) {
        let boxes = boxes
            .into_iter()
            .zip(contacts)
            .map(|(b, &c)| self.interval(c, b))
            .collect();
        (l * self.unit, boxes)
    }

    /// One grasp's regions back in the original unit; L is recomputed from the mapped regions
    /// so that it is exactly the shortest of them.
    fn regions(&self, grasp: &Grasp, g: GraspRegions) -> GraspRegions {
        let regions: Vec<[f64; 2]> = g
            .regions
            .iter()
            .enumerate()
            .map(|(c, &r)| self.interval(c, r))
            .collect();
        let min_length = g
            .contacts
            .iter()
            .filter(|&&c| self.original.length(c) > 0.0)
            .filter_map(|&c| regions.get(c).map(|r| r[1] - r[0]))
            .fold(f64::INFINITY, f64::min);
        GraspRegions {
            grasp: grasp.clone(),
            min_length: if min_length.is_finite() {
                min_length
            } else {
                0.0
            },
            regions,
            ..g
        }
    }
}

/// The maximal independent regions of one non-redundant grasp: max L over both branches, then
/// the lexicographic growth. `Ok(None)` when the grasp admits no force-closure box. Solved in
/// the internal unit (module docs, "Scale invariance"); the answer is in the problem's unit.
pub fn solve_grasp(problem: &RegionProblem, grasp: &Grasp) -> Result<Option<GraspRegions>> {
    let scaled = Scaled::new(problem);
    Ok(solve_grasp_in_unit(&scaled.problem, &scaled.grasp(grasp))?
        .map(|g| scaled.regions(grasp, g)))
}

/// [`solve_grasp`] on a problem already in the internal unit.
fn solve_grasp_in_unit(problem: &RegionProblem, grasp: &Grasp) -> Result<Option<GraspRegions>> {
    let ctx = Ctx::new(problem, grasp);
    let floor = vec![None; ctx.contacts.len()];
    let tol = 1e-9 * problem.scale();
    let any_positive = (0..ctx.contacts.len()).any(|q| ctx.positive(q));
    let mut candidates = Vec::new();
    for branch in [Branch::DeltaPositive, Branch::DeltaNegative] {
        // Fast path: whole edges inside the branch need no LP.
        let stage1 = if ctx.surely_infeasible(branch) {
            None
        } else if ctx.whole_edges_fit(branch) {
            let boxes: Vec<[f64; 2]> = ctx.contacts.iter().map(|&c| problem.ranges[c]).collect();
            let l = (0..ctx.contacts.len())
                .filter(|&q| ctx.positive(q))
                .map(|q| boxes[q][1] - boxes[q][0])
                .fold(f64::INFINITY, f64::min);
            Some((if l.is_finite() { l } else { 0.0 }, boxes))
        } else {
            ctx.solve_box(branch, &floor, Objective::Common)?
        };
        if let Some((l, boxes)) = stage1 {
            if l > tol || !any_positive {
                candidates.push((l, branch, boxes));
            }
        }
    }
    // A branch clearly shorter than the other is dropped; within `tol` both are grown and kept
    // in branch order, so that rounding noise in L does not pick the branch.
    if let [(a, ..), (b, ..)] = candidates[..] {
        if a - b > tol {
            candidates.truncate(1);
        } else if b - a > tol {
            candidates.remove(0);
        }
    }
    let mut best: Option<(Vec<f64>, Vec<[f64; 2]>, Branch)> = None;
    for (l, branch, start) in candidates {
        let (mut levels, boxes) = ctx.grow(branch, l, start)?;
        // The center of a box inside one branch is force-closure unless δ or ε vanishes on it.
        let center: Vec<f64> = full_regions(problem, &ctx.contacts, &boxes)
            .iter()
            .map(|r| 0.5 * (r[0] + r[1]))
            .collect();
        let w: Vec<_> = grasp
            .wrenches
            .iter()
            .filter_map(|&i| problem.primitives.get(i))
            .map(|p| p.wrench(center[p.contact], 1.0))
            .collect();
        let Ok(w4) = <[_; 4]>::try_from(w) else {
            continue;
        };
        if cofactor_sign(&w4) == 0 {
            continue;
        }
        levels.sort_by(f64::total_cmp);
        let better = match &best {
            None => true,
            Some((old, _, _)) => levels
                .iter()
                .zip(old)
                .find(|(a, b)| (*a - *b).abs() > tol)
                .is_some_and(|(a, b)| a > b),
        };
        if better {
            best = Some((levels, boxes, branch));
        }
    }
    let Some((_, boxes, branch)) = best else {
        return Ok(None);
    };
    let min_length = (0..ctx.contacts.len())
        .filter(|&q| ctx.positive(q))
        .map(|q| boxes[q][1] - boxes[q][0])
        .fold(f64::INFINITY, f64::min);
    let min_length = if min_length.is_finite() {
        min_length
    } else {
        0.0
    };
    Ok(Some(GraspRegions {
        labels: grasp.labels(&problem.primitives),
        regions: full_regions(problem, &ctx.contacts, &boxes),
        contacts: ctx.contacts.clone(),
        grasp: grasp.clone(),
        min_length,
        branch,
    }))
}

/// Decompose (section 4) and solve every non-redundant grasp; rank by L (section 4, last
/// paragraph: the best set of independent regions is the one with the largest L).
pub fn solve(problem: &RegionProblem) -> Result<Regions> {
    // The decomposition depends on the force directions only; δ, ε are mapped to the internal
    // unit per grasp.
    let grasps = decomposition::decompose(&problem.primitives, problem.ranges.len())?;
    let scaled = Scaled::new(problem);
    // Each non-redundant grasp is its own set of LPs (section 4): solve them in parallel.
    // A grasp whose LPs the solver cannot solve is counted in `unsolved`, not an error.
    let per_grasp: Vec<std::result::Result<Option<GraspRegions>, ()>> = grasps
        .par_iter()
        .map(
            |g| match solve_grasp_in_unit(&scaled.problem, &scaled.grasp(g)) {
                Ok(r) => Ok(Ok(r.map(|r| scaled.regions(g, r)))),
                Err(Error::Solver(_)) => Ok(Err(())),
                Err(e) => Err(e),
            },
        )
        .collect::<Result<_>>()?;
    let unsolved = per_grasp.iter().filter(|r| r.is_err()).count();
    let per_grasp: Vec<Option<GraspRegions>> = per_grasp.into_iter().flatten().collect();
    let mut solved: Vec<GraspRegions> = per_grasp.into_iter().flatten().collect();
    solved.sort_by(|a, b| b.min_length.total_cmp(&a.min_length));
    let reason = if grasps.is_empty() {
        Some("no four primitive wrenches of these contacts positively span the force plane, so no non-redundant grasp exists (the edges' normals, with friction cones, all lie in one half-plane or are otherwise degenerate)".to_string())
    } else if solved.is_empty() && unsolved > 0 {
        Some(format!(
            "no force-closure box found; the LP solver failed on {unsolved} of the {} non-redundant grasps",
            grasps.len()
        ))
    } else if solved.is_empty() {
        Some(format!(
            "none of the {} non-redundant grasps admits force closure with the fingers on these edges",
            grasps.len()
        ))
    } else {
        None
    };
    Ok(Regions {
        best: solved.first().cloned(),
        grasps: solved,
        reason,
        unsolved,
    })
}

/// The paper's formulation (eq. 24–29): max L with the If-Then constraints on all 2^m box
/// vertices, encoded with big-M and binary variables, solved as a MILP.
///
/// Eq. 24 and 27 have the same consequent (all δ_v ≥ 0, all ε_v ≤ 0), as do eq. 25 and 26, so
/// each pair shares one binary: z_A = 0 enforces the consequent of eq. 24/27 and z_A = 1 forbids
/// their antecedents (δ_v ≤ 0 and ε_v ≥ 0 for every v), which is exactly eq. 28–29 with one y per
/// consequent; likewise z_B. Independent of the shipped LPs (vertices enumerated, no sign
/// picking); used to check them and to time them. Returns L and the box of the involved contacts
/// (solved in the internal unit like [`solve`], returned in the problem's unit).
pub fn milp_max_min_length(
    problem: &RegionProblem,
    grasp: &Grasp,
) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
    let scaled = Scaled::new(problem);
    let g = scaled.grasp(grasp);
    Ok(milp_in_unit(&scaled.problem, &g)?
        .map(|(l, b)| scaled.boxes(&g.contacts(&problem.primitives), l, b)))
}

/// [`milp_max_min_length`] on a problem already in the internal unit.
fn milp_in_unit(problem: &RegionProblem, grasp: &Grasp) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
    let ctx = Ctx::new(problem, grasp);
    let m = ctx.contacts.len();
    let ranges: Vec<[f64; 2]> = ctx.contacts.iter().map(|&c| problem.ranges[c]).collect();
    let bound = |r: &Row| {
        r.constant.abs()
            + r.coef
                .iter()
                .zip(&ranges)
                .map(|(c, rg)| c.abs() * rg[0].abs().max(rg[1].abs()))
                .sum::<f64>()
    };
    let big_m = 1.0 + 2.0 * bound(&ctx.delta).max(bound(&ctx.epsilon));
    let mut lp = Lp::new(OptimizationDirection::Maximize);
    let t_max = (0..m)
        .filter(|&q| ctx.positive(q))
        .map(|q| ranges[q][1] - ranges[q][0])
        .fold(f64::INFINITY, f64::min);
    let t_max = if t_max.is_finite() { t_max } else { 0.0 };
    let l = lp.add_var(1.0, (0.0, t_max));
    let lo: Vec<Variable> = ranges
        .iter()
        .map(|r| lp.add_var(0.0, (r[0], r[1])))
        .collect();
    let hi: Vec<Variable> = ranges
        .iter()
        .map(|r| lp.add_var(0.0, (r[0], r[1])))
        .collect();
    for q in 0..m {
        lp.add_constraint(
            [(hi[q], 1.0), (lo[q], -1.0)].as_slice(),
            ComparisonOp::Ge,
            0.0,
        );
        if ctx.positive(q) {
            lp.add_constraint(
                [(hi[q], 1.0), (lo[q], -1.0), (l, -1.0)].as_slice(),
                ComparisonOp::Ge,
                0.0,
            );
        }
    }
    let za = lp.add_binary_var(0.0);
    let zb = lp.add_binary_var(0.0);
    // value_v(r) = r₀ + Σ c_p·(vertex bit p ? τ_p⁺ : τ_p⁻): terms and the constant.
    let at_vertex = |r: &Row, v: usize| -> Vec<(Variable, f64)> {
        (0..m)
            .filter(|&q| r.coef[q] != 0.0)
            .map(|q| (if v >> q & 1 == 1 { hi[q] } else { lo[q] }, r.coef[q]))
            .collect()
    };
    // Add  s·value + k·z  ≤ rhs  (the constant of value moved to the right-hand side).
    let add = |lp: &mut Lp, r: &Row, v: usize, s: f64, z: Variable, k: f64, rhs: f64| {
        let mut terms: Vec<(Variable, f64)> = at_vertex(r, v)
            .into_iter()
            .map(|(x, c)| (x, s * c))
            .collect();
        terms.push((z, k));
        lp.add_constraint(terms.as_slice(), ComparisonOp::Le, rhs - s * r.constant);
    };
    let (d, e) = (&ctx.delta, &ctx.epsilon);
    for v in 0..(1usize << m) {
        // Eq. 24: F = δ_v ≤ M(1 − z_A); eq. 27: F = −ε_v ≤ M(1 − z_A).
        add(&mut lp, d, v, 1.0, za, big_m, big_m);
        add(&mut lp, e, v, -1.0, za, big_m, big_m);
        // Consequent of 24/27 (eq. 29): −δ_v ≤ M z_A, ε_v ≤ M z_A.
        add(&mut lp, d, v, -1.0, za, -big_m, 0.0);
        add(&mut lp, e, v, 1.0, za, -big_m, 0.0);
        // Eq. 25: F = −δ_v ≤ M(1 − z_B); eq. 26: F = ε_v ≤ M(1 − z_B).
        add(&mut lp, d, v, -1.0, zb, big_m, big_m);
        add(&mut lp, e, v, 1.0, zb, big_m, big_m);
        // Consequent of 25/26: δ_v ≤ M z_B, −ε_v ≤ M z_B.
        add(&mut lp, d, v, 1.0, zb, -big_m, 0.0);
        add(&mut lp, e, v, -1.0, zb, -big_m, 0.0);
    }
    let sol = match lp.solve() {
        Ok(outcome) => match outcome.into_solution() {
            Ok(s) => s,
            Err(_) => return Err(Error::Solver("region MILP was interrupted".into())),
        },
        Err(microlp::Error::Infeasible) => return Ok(None),
        Err(e) => return Err(Error::Solver(format!("region MILP: {e}"))),
    };
    let boxes: Vec<[f64; 2]> = (0..m)
        .map(|q| [sol.var_value(lo[q]), sol.var_value(hi[q])])
        .collect();
    let value = sol.var_value(l);
    if !value.is_finite() || boxes.iter().flatten().any(|x| !x.is_finite()) {
        return Err(Error::Solver(
            "region MILP returned a non-finite value".into(),
        ));
    }
    Ok(Some((value, boxes)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::regions::friction::Convention;

    fn paper() -> RegionProblem {
        RegionProblem::with_friction(
            &[
                (1.570, [-0.603, 2.196], 0.331),
                (4.112, [-2.463, -0.160], 0.083),
                (4.957, [0.032, 1.204], 0.278),
            ],
            0.3,
            Convention::Paper,
        )
        .unwrap()
    }

    #[test]
    fn paper_best_is_combination_4() {
        let r = solve(&paper()).unwrap();
        let best = r.best.unwrap();
        assert_eq!(best.labels, ["1r", "1l", "2l", "3r"]);
        assert!(
            (best.min_length - 1.172).abs() < 3e-3,
            "{}",
            best.min_length
        );
        assert_eq!(r.grasps.len(), 12);
    }

    #[test]
    fn milp_agrees_with_the_two_lps_on_the_paper() {
        let p = paper();
        for g in decomposition::decompose(p.primitives(), 3).unwrap() {
            let a = max_min_box(&p, &g, Branch::DeltaPositive)
                .unwrap()
                .map(|x| x.0)
                .unwrap_or(0.0);
            let b = max_min_box(&p, &g, Branch::DeltaNegative)
                .unwrap()
                .map(|x| x.0)
                .unwrap_or(0.0);
            let milp = milp_max_min_length(&p, &g)
                .unwrap()
                .map(|x| x.0)
                .unwrap_or(0.0);
            assert!(
                (a.max(b) - milp).abs() < 1e-5,
                "{:?}: {a} {b} {milp}",
                g.labels(p.primitives())
            );
        }
    }

    #[test]
    fn pruning_only_skips_infeasible_branches() {
        let p = paper();
        let mut pruned = 0;
        let mut none = 0;
        for g in decomposition::decompose(p.primitives(), 3).unwrap() {
            let ctx = Ctx::new(&p, &g);
            for b in [Branch::DeltaPositive, Branch::DeltaNegative] {
                let lp = max_min_box(&p, &g, b).unwrap();
                none += lp.is_none() as usize;
                if ctx.surely_infeasible(b) {
                    pruned += 1;
                    assert!(lp.is_none(), "{:?} {b:?}", g.labels(p.primitives()));
                }
            }
        }
        // The exact test finds every infeasible branch of the example.
        assert_eq!(pruned, none);
        assert!(pruned > 0);
    }

    #[test]
    fn growth_keeps_the_box_force_closure_and_l() {
        let p = paper();
        let r = solve(&p).unwrap();
        for g in &r.grasps {
            let stage1 = [Branch::DeltaPositive, Branch::DeltaNegative]
                .iter()
                .filter_map(|&b| max_min_box(&p, &g.grasp, b).unwrap())
                .map(|x| x.0)
                .fold(0.0, f64::max);
            assert!((g.min_length - stage1).abs() < 1e-6);
            // Every vertex of the box satisfies eq. 23 with one branch.
            let c = &g.contacts;
            for v in 0..(1usize << c.len()) {
                let mut tau: Vec<f64> = g.regions.iter().map(|r| r[0]).collect();
                for (q, &cc) in c.iter().enumerate() {
                    tau[cc] = if v >> q & 1 == 1 {
                        g.regions[cc][1]
                    } else {
                        g.regions[cc][0]
                    };
                }
                let d = g.grasp.delta.eval(&tau);
                let e = g.grasp.epsilon.eval(&tau);
                match g.branch {
                    Branch::DeltaPositive => assert!(d >= -1e-6 && e <= 1e-6),
                    Branch::DeltaNegative => assert!(d <= 1e-6 && e >= -1e-6),
                }
            }
        }
    }

    #[test]
    fn validation() {
        assert!(RegionProblem::frictionless(&[]).is_err());
        let e = RegionProblem::frictionless(&[(0.0, [1.0, 0.0])]).unwrap_err();
        assert!(e.to_string().starts_with("contacts[0].tau_min"));
        let e =
            RegionProblem::frictionless(&[(0.0, [0.0, 1.0]), (1.0, [f64::NAN, 1.0])]).unwrap_err();
        assert!(e.to_string().starts_with("contacts[1].tau_min"));
        let many: Vec<(f64, [f64; 2])> = (0..65).map(|i| (i as f64, [0.0, 1.0])).collect();
        assert!(RegionProblem::frictionless(&many).is_err());
        assert!(
            RegionProblem::with_friction(&[(0.0, [0.0, 1.0], 0.1)], -1.0, Convention::Paper)
                .is_err()
        );
    }

    #[test]
    fn no_force_closure_is_an_answer() {
        // All normals in one half-plane.
        let p = RegionProblem::frictionless(&[
            (0.0, [0.0, 1.0]),
            (0.5, [0.0, 1.0]),
            (1.0, [0.0, 1.0]),
            (1.5, [0.0, 1.0]),
        ])
        .unwrap();
        let r = solve(&p).unwrap();
        assert!(r.best.is_none() && r.grasps.is_empty() && r.reason.is_some());
    }

    #[test]
    fn fixed_finger_keeps_its_point() {
        // A square, three fixed fingers and one free edge: the fourth-finger setting.
        use std::f64::consts::FRAC_PI_2;
        let p = RegionProblem::frictionless(&[
            (0.0, [0.2, 0.2]),
            (FRAC_PI_2, [0.2, 0.2]),
            (2.0 * FRAC_PI_2, [0.2, 0.2]),
            (3.0 * FRAC_PI_2, [-0.5, 0.5]),
        ])
        .unwrap();
        let r = solve(&p).unwrap();
        let best = r.best.unwrap();
        // (τ0 + τ2)(τ1 + τ3) < 0 ⇔ τ3 < −0.2: region [−0.5, −0.2].
        assert!(
            (best.regions[3][0] + 0.5).abs() < 1e-6 && (best.regions[3][1] + 0.2).abs() < 1e-6,
            "{:?}",
            best.regions
        );
        assert!((best.min_length - 0.3).abs() < 1e-6);
        assert_eq!(best.regions[0], [0.2, 0.2]);
    }
}
