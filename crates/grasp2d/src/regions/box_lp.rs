//! The box problem of one non-redundant grasp (paper 001, section 3.4, Proposition 2 and
//! eq. 23), as two small exact LPs, and the growth of the regions that do not bind.
//!
//! For one non-redundant grasp the force-closure set is {δε < 0} with δ, ε affine in τ_n
//! ([`crate::regions::decomposition`]). Proposition 2: the box is inside it iff all its vertices v
//! satisfy (δ_v ≥ 0 and ε_v ≤ 0) or (δ_v ≤ 0 and ε_v ≥ 0) with the *same* choice for every
//! vertex (eq. 23). Each branch is convex, and because δ is affine, "δ ≥ 0 at all 2^m vertices"
//! is the single linear constraint that its minimum over the box is ≥ 0: δ₀ + Σ_p (c_p > 0 ?
//! c_p τ_p⁻ : c_p τ_p⁺) ≥ 0. So each branch is one small exact LP (max L s.t. L ≤ τ_p⁺ − τ_p⁻,
//! τ_min ≤ τ_p⁻ ≤ τ_p⁺ ≤ τ_max, two constraints); a branch that no point of the edges satisfies
//! is recognised exactly without an LP (`Ctx::surely_infeasible`), and one the whole edges
//! satisfy needs none (`Ctx::whole_edges_fit`). Then the regions that are not binding are grown
//! lexicographically (max-min fairness, `Ctx::grow`).

use crate::error::{Error, Result};
use crate::regions::box_exact::{max_common, Branchrows};
use crate::regions::decomposition::{Affine, Grasp};
use crate::regions::problem::Branch;
use crate::regions::problem::RegionProblem;
use crate::tolerances::{REGION_GROWTH, REGION_LP};
use microlp::{ComparisonOp, OptimizationDirection, Problem as Lp, Variable};

/// Relative size below which a δ/ε coefficient is folded into the constant (see
/// `add_vertex_bound`): keeps each LP row within the 10⁶ coefficient span microlp recommends.
pub(crate) const TINY_COEF: f64 = 1e-7;

/// Relative slack on a held length in the closed-form path (`Ctx::solve_box_exact`).
pub(crate) const HELD_SLACK: f64 = 1e-12;

/// What an LP over the box maximises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Objective {
    /// t, with every free positive-length contact's length ≥ t.
    Common,
    /// The length of one involved contact (index into `contacts`).
    Length(usize),
    /// The sum of the lengths of the contacts in the bit mask (bit q = `contacts[q]`).
    Sum(u32),
}

/// δ or ε restricted to the involved contacts, scaled to unit largest coefficient.
#[derive(Debug, Clone)]
pub(crate) struct Row {
    pub(crate) coef: Vec<f64>,
    pub(crate) constant: f64,
}

pub(crate) fn row(a: &Affine, contacts: &[usize]) -> Row {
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
pub(crate) type Grown = (Vec<f64>, Vec<[f64; 2]>);

/// How the box of one branch is solved.
///
/// [`BoxSolver::Exact`] is the default: the closed form of [`crate::regions::box_exact`]
/// (docs/paper001.md, "Dedicated box solve"). [`BoxSolver::Lp`] is the earlier path, two exact
/// LPs per grasp (microlp), kept as a cross-check.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BoxSolver {
    /// Closed form: the least root of at most six affine functions, then a fractional knapsack.
    #[default]
    Exact,
    /// One general LP (microlp) per branch and per growth step.
    Lp,
}

pub(crate) struct Ctx<'a> {
    pub(crate) problem: &'a RegionProblem,
    pub(crate) solver: BoxSolver,
    pub(crate) contacts: Vec<usize>,
    pub(crate) delta: Row,
    pub(crate) epsilon: Row,
}

impl<'a> Ctx<'a> {
    pub(crate) fn new(problem: &'a RegionProblem, grasp: &Grasp) -> Self {
        Self::with_solver(problem, grasp, BoxSolver::default())
    }

    pub(crate) fn with_solver(
        problem: &'a RegionProblem,
        grasp: &Grasp,
        solver: BoxSolver,
    ) -> Self {
        let contacts = grasp.contacts(&problem.primitives);
        Ctx {
            solver,
            delta: row(&grasp.delta, &contacts),
            epsilon: row(&grasp.epsilon, &contacts),
            contacts,
            problem,
        }
    }

    pub(crate) fn positive(&self, q: usize) -> bool {
        self.problem.length(self.contacts[q]) > 0.0
    }

    /// Add "min over the box of sign·r ≥ 0" (sign = +1) or "max ≤ 0" (sign = −1 on r).
    ///
    /// A coefficient below [`TINY_COEF`] of the row's largest (rows are scaled to 1) would put
    /// the LP outside the solver's recommended coefficient range (nearly parallel edges make
    /// eq. 12–13 blow up); its term is replaced by its worst case over the whole edge, which only
    /// shrinks the feasible set, so every box found still satisfies eq. 23.
    pub(crate) fn add_vertex_bound(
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

    /// One box problem. `floor[q]`: `Some(v)` holds contact q's length ≥ v, `None` makes it
    /// take part in the common t. Returns (objective, box of involved contacts). Solved by
    /// `self.solver`; [`Objective::Sum`] always goes to the LP.
    pub(crate) fn solve_box(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
        match (self.solver, objective) {
            (BoxSolver::Lp, _) | (_, Objective::Sum(_)) => {
                self.solve_box_lp(branch, floor, objective)
            }
            (BoxSolver::Exact, _) => Ok(self.solve_box_exact(branch, floor, objective)),
        }
    }

    /// [`Ctx::solve_box`] in closed form ([`crate::regions::box_exact`]), for
    /// [`Objective::Common`] and [`Objective::Length`]. The floors are relaxed by `REGION_LP`
    /// exactly as the LP's are, so both paths take the same growth decisions.
    fn solve_box_exact(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Option<(f64, Vec<[f64; 2]>)> {
        let m = self.contacts.len();
        let ranges: Vec<[f64; 2]> = self
            .contacts
            .iter()
            .map(|&c| self.problem.ranges[c])
            .collect();
        let relax = |v: f64| (v - REGION_LP * (1.0 + v.abs())).max(0.0);
        let len: Vec<Option<f64>> = (0..m)
            .map(|q| {
                if !self.positive(q) {
                    return Some(0.0);
                }
                match (objective, floor.get(q).copied().flatten()) {
                    (Objective::Length(x), _) if x == q => None,
                    (_, Some(v)) => Some((v * (1.0 - HELD_SLACK)).max(0.0)),
                    (_, None) => None,
                }
            })
            .collect();
        let t_max = (0..m)
            .filter(|&q| len[q].is_none())
            .map(|q| ranges[q][1] - ranges[q][0])
            .fold(f64::INFINITY, f64::min);
        let t_max = if t_max.is_finite() { t_max } else { 0.0 };
        let (sd, se) = match branch {
            Branch::DeltaPositive => (1.0, -1.0),
            Branch::DeltaNegative => (-1.0, 1.0),
        };
        let rows = Branchrows {
            coefs: [&self.delta.coef, &self.epsilon.coef],
            constants: [self.delta.constant, self.epsilon.constant],
            signs: [sd, se],
        };
        let (t, boxes) = max_common(&rows, &ranges, &len, t_max)?;
        if let Objective::Length(q) = objective {
            // The LP's floor on q: below it the LP is infeasible.
            if floor
                .get(q)
                .copied()
                .flatten()
                .is_some_and(|v| t < relax(v))
            {
                return None;
            }
        }
        Some((t, boxes))
    }

    /// One LP of the earlier formulation ([`BoxSolver::Lp`]); arguments as [`Ctx::solve_box`].
    pub(crate) fn solve_box_lp(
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
                    let v = (v - REGION_LP * (1.0 + v.abs())).max(0.0);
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
    pub(crate) fn grow(&self, branch: Branch, l1: f64, mut boxes: Vec<[f64; 2]>) -> Result<Grown> {
        let m = self.contacts.len();
        let tol = REGION_GROWTH * self.problem.scale();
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
            // The LP path first maximises the free contacts' total length to spot most that can
            // grow; the closed form asks each contact directly (it is cheaper than that LP).
            let summed = if self.solver == BoxSolver::Lp {
                let mask = free.iter().fold(0u32, |acc, &q| acc | 1 << q);
                let Some((_, summed)) = self.solve_box(branch, &floors, Objective::Sum(mask))?
                else {
                    break;
                };
                boxes = summed.clone();
                Some(summed)
            } else {
                None
            };
            let mut blocked = Vec::new();
            for &q in &free {
                if summed.as_ref().is_some_and(|b| b[q][1] - b[q][0] > t + tol) {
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
    pub(crate) fn surely_infeasible(&self, branch: Branch) -> bool {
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
            v < -REGION_LP * (1.0 + mag)
        })
    }

    /// Whether the whole edges already satisfy the branch (then every region is its edge).
    pub(crate) fn whole_edges_fit(&self, branch: Branch) -> bool {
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
