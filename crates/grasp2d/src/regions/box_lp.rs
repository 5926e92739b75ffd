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
use crate::regions::box_exact::{
    max_each, max_t, positions, Branchrows, Phi, Quadbox, MAX_INVOLVED,
};
use crate::regions::decomposition::{Grasp, Local};
use crate::regions::problem::Branch;
use crate::regions::problem::RegionProblem;
use crate::tolerances::REGION_LP;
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

/// δ or ε restricted to the involved contacts, scaled to unit largest coefficient (entries past
/// the number of contacts are 0).
#[derive(Debug, Clone)]
pub(crate) struct Row {
    pub(crate) coef: [f64; MAX_INVOLVED],
    pub(crate) constant: f64,
}

pub(crate) fn row(a: &Local) -> Row {
    let mut coef = a.coef;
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

/// One non-redundant grasp's box problem in the internal unit: the involved contacts (at most
/// four, ascending), their ranges, δ and ε over them, and how boxes are solved.
pub(crate) struct Ctx<'a> {
    pub(crate) problem: &'a RegionProblem,
    pub(crate) solver: BoxSolver,
    contacts: [usize; MAX_INVOLVED],
    m: usize,
    ranges: [[f64; 2]; MAX_INVOLVED],
    pub(crate) delta: Row,
    pub(crate) epsilon: Row,
    /// `problem.scale()`, for the tolerances.
    pub(crate) scale: f64,
    /// The closed form's tables of the two branches ([`Branch::DeltaPositive`] first).
    phi: [Phi; 2],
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
        let all = grasp.contacts(&problem.primitives);
        let m = all.len().min(MAX_INVOLVED);
        let mut contacts = [0; MAX_INVOLVED];
        contacts[..m].copy_from_slice(&all[..m]);
        let local = |a: &crate::regions::decomposition::Affine| {
            let mut coef = [0.0; MAX_INVOLVED];
            for (slot, &c) in coef.iter_mut().zip(&contacts[..m]) {
                *slot = a.coef.get(c).copied().unwrap_or(0.0);
            }
            Local {
                coef,
                constant: a.constant,
            }
        };
        Self::from_local(
            problem,
            solver,
            (contacts, m),
            &local(&grasp.delta),
            &local(&grasp.epsilon),
            problem.scale(),
        )
    }

    /// From the involved contacts and δ, ε over them (already in `problem`'s unit); `scale` is
    /// `problem.scale()`, computed once by the caller.
    pub(crate) fn from_local(
        problem: &'a RegionProblem,
        solver: BoxSolver,
        (contacts, m): ([usize; MAX_INVOLVED], usize),
        delta: &Local,
        epsilon: &Local,
        scale: f64,
    ) -> Self {
        let m = m.min(MAX_INVOLVED);
        let mut ranges = [[0.0; 2]; MAX_INVOLVED];
        for (r, &c) in ranges.iter_mut().zip(&contacts[..m]) {
            *r = problem.ranges.get(c).copied().unwrap_or([0.0, 0.0]);
        }
        let (delta, epsilon) = (row(delta), row(epsilon));
        let table = |branch: Branch| {
            let (sd, se) = signs(branch);
            let rows = Branchrows {
                coefs: [&delta.coef[..m], &epsilon.coef[..m]],
                constants: [delta.constant, epsilon.constant],
                signs: [sd, se],
            };
            Phi::new(&rows, m)
        };
        let phi = [table(Branch::DeltaPositive), table(Branch::DeltaNegative)];
        Ctx {
            problem,
            solver,
            contacts,
            m,
            ranges,
            delta,
            epsilon,
            scale,
            phi,
        }
    }

    /// The involved contacts, ascending.
    pub(crate) fn contacts(&self) -> &[usize] {
        &self.contacts[..self.m]
    }

    /// Their ranges, in the order of [`Ctx::contacts`].
    pub(crate) fn ranges(&self) -> &[[f64; 2]] {
        &self.ranges[..self.m]
    }

    /// The q-th involved contact's range length.
    pub(crate) fn full(&self, q: usize) -> f64 {
        self.ranges[q][1] - self.ranges[q][0]
    }

    pub(crate) fn positive(&self, q: usize) -> bool {
        self.full(q) > 0.0
    }

    fn phi(&self, branch: Branch) -> &Phi {
        match branch {
            Branch::DeltaPositive => &self.phi[0],
            Branch::DeltaNegative => &self.phi[1],
        }
    }

    fn branchrows(&self, branch: Branch) -> Branchrows<'_> {
        let (sd, se) = signs(branch);
        Branchrows {
            coefs: [&self.delta.coef[..self.m], &self.epsilon.coef[..self.m]],
            constants: [self.delta.constant, self.epsilon.constant],
            signs: [sd, se],
        }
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
        for (q, &c) in r.coef.iter().enumerate().take(ranges.len()) {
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
    ) -> Result<Option<(f64, Quadbox)>> {
        Ok(self
            .solve_placed(branch, floor, objective)?
            .map(|(t, placed)| (t, self.place(branch, &placed))))
    }

    /// [`Ctx::solve_box`] with the box left unplaced by the closed form ([`Placed::Lengths`]):
    /// the growth replaces most boxes it finds by later ones and places only the last.
    pub(crate) fn solve_placed(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Result<Option<(f64, Placed)>> {
        match (self.solver, objective) {
            (BoxSolver::Lp, _) | (_, Objective::Sum(_)) => Ok(self
                .solve_box_lp(branch, floor, objective)?
                .map(|(t, b)| (t, Placed::Box(b)))),
            (BoxSolver::Exact, _) => Ok(self
                .solve_box_exact(branch, floor, objective)
                .map(|(t, lengths)| (t, Placed::Lengths(lengths)))),
        }
    }

    /// The box of a [`Placed`] (the closed form's knapsack, `box_exact::positions`, for lengths).
    pub(crate) fn place(&self, branch: Branch, placed: &Placed) -> Quadbox {
        match placed {
            Placed::Box(b) => *b,
            Placed::Lengths(lengths) => {
                positions(&self.branchrows(branch), self.ranges(), &lengths[..self.m])
            }
        }
    }

    /// The largest length of each contact in `free` with every other held at `floor`
    /// ([`Objective::Length`], one question per contact; the result's entry q answers for
    /// contact q, `None` when infeasible). The closed form answers all of them in one pass over
    /// the λ of `box_exact` (`max_each`) and places no box.
    pub(crate) fn max_lengths(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        free: &[usize],
    ) -> Result<[Option<f64>; MAX_INVOLVED]> {
        let mut out = [None; MAX_INVOLVED];
        if self.solver == BoxSolver::Lp {
            for &q in free {
                out[q] = self
                    .solve_box_lp(branch, floor, Objective::Length(q))?
                    .map(|x| x.0);
            }
            return Ok(out);
        }
        let m = self.m;
        let mut len = [None; MAX_INVOLVED];
        for (q, slot) in len.iter_mut().enumerate().take(m) {
            *slot = self.held(q, floor);
        }
        let each = max_each(self.phi(branch), self.ranges(), &len[..m], free);
        for &q in free {
            // The LP's floor on q: below it the LP is infeasible.
            out[q] = each[q].filter(|&t| {
                !floor
                    .get(q)
                    .copied()
                    .flatten()
                    .is_some_and(|v| t < relax(v))
            });
        }
        Ok(out)
    }

    /// The length the closed form holds contact q at: 0 for a zero-length edge, its floor less
    /// [`HELD_SLACK`], or `None` (free, in the common t).
    fn held(&self, q: usize, floor: &[Option<f64>]) -> Option<f64> {
        if !self.positive(q) {
            return Some(0.0);
        }
        floor
            .get(q)
            .copied()
            .flatten()
            .map(|v| (v * (1.0 - HELD_SLACK)).max(0.0))
    }

    /// [`Ctx::solve_box`] in closed form ([`crate::regions::box_exact`]), for
    /// [`Objective::Common`] and [`Objective::Length`]: the value and the box's lengths. The
    /// floors are relaxed by `REGION_LP` exactly as the LP's are, so both paths take the same
    /// growth decisions.
    fn solve_box_exact(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Option<(f64, [f64; MAX_INVOLVED])> {
        let m = self.m;
        let mut len = [None; MAX_INVOLVED];
        let mut t_max = f64::INFINITY;
        for (q, slot) in len.iter_mut().enumerate().take(m) {
            *slot = match objective {
                Objective::Length(x) if x == q && self.positive(q) => None,
                _ => self.held(q, floor),
            };
            if slot.is_none() {
                t_max = t_max.min(self.full(q));
            }
        }
        let t_max = if t_max.is_finite() { t_max } else { 0.0 };
        let (t, lengths) = max_t(self.phi(branch), self.ranges(), &len[..m], t_max)?;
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
        Some((t, lengths))
    }

    /// One LP of the earlier formulation ([`BoxSolver::Lp`]); arguments as [`Ctx::solve_box`].
    pub(crate) fn solve_box_lp(
        &self,
        branch: Branch,
        floor: &[Option<f64>],
        objective: Objective,
    ) -> Result<Option<(f64, Quadbox)>> {
        let m = self.m;
        let ranges = self.ranges();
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
        let (sd, se) = signs(branch);
        if !Self::add_vertex_bound(&mut lp, &self.delta, sd, &lo, &hi, ranges)
            || !Self::add_vertex_bound(&mut lp, &self.epsilon, se, &lo, &hi, ranges)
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
        let mut boxes = [[0.0; 2]; MAX_INVOLVED];
        for (q, r) in ranges.iter().enumerate() {
            let a = sol.var_value(lo[q]).clamp(r[0], r[1]);
            let b = sol.var_value(hi[q]).clamp(r[0], r[1]);
            if !(a.is_finite() && b.is_finite()) {
                return Err(Error::Solver(
                    "region LP returned a non-finite value".into(),
                ));
            }
            boxes[q] = [a.min(b), b.max(a)];
        }
        let value = match objective {
            Objective::Common => sol.var_value(t),
            Objective::Length(q) => boxes[q][1] - boxes[q][0],
            Objective::Sum(mask) => boxes[..m]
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

    /// Whether no single point of the edges satisfies the branch, so no LP is needed.
    ///
    /// With f₁ = ±δ and f₂ = ∓ε (both must be ≥ 0), by the minimax theorem some point x of the
    /// edges' box has min(f₁, f₂) ≥ 0 iff φ(λ) = max_x (λ f₁ + (1 − λ) f₂)(x) ≥ 0 for every
    /// λ ∈ [0, 1]; φ is convex and piecewise linear with breaks where a coefficient of
    /// λ f₁ + (1 − λ) f₂ changes sign, so checking λ = 0, 1 and the breaks is exact. Only a clear
    /// negative (beyond rounding) skips the LP.
    pub(crate) fn surely_infeasible(&self, branch: Branch) -> bool {
        let (sd, se) = signs(branch);
        let ranges = self.ranges();
        let mut g1 = [0.0; MAX_INVOLVED];
        let mut g2 = [0.0; MAX_INVOLVED];
        for q in 0..self.m {
            g1[q] = sd * self.delta.coef[q];
            g2[q] = se * self.epsilon.coef[q];
        }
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
        let clearly_negative = |l: f64| {
            let (v, mag) = phi(l);
            v < -REGION_LP * (1.0 + mag)
        };
        if clearly_negative(0.0) || clearly_negative(1.0) {
            return true;
        }
        (0..self.m).any(|q| {
            let d = g2[q] - g1[q];
            let l = g2[q] / d;
            d != 0.0 && l > 0.0 && l < 1.0 && clearly_negative(l)
        })
    }

    /// Whether the whole edges already satisfy the branch (then every region is its edge).
    pub(crate) fn whole_edges_fit(&self, branch: Branch) -> bool {
        let (sd, se) = signs(branch);
        let min_over_box = |r: &Row, sign: f64| {
            sign * r.constant
                + r.coef
                    .iter()
                    .zip(self.ranges())
                    .map(|(&c, &[a, b])| (sign * c * a).min(sign * c * b))
                    .sum::<f64>()
        };
        min_over_box(&self.delta, sd) >= 0.0 && min_over_box(&self.epsilon, se) >= 0.0
    }
}

/// A floor relaxed by the LP path's tolerance (`REGION_LP`).
fn relax(v: f64) -> f64 {
    (v - REGION_LP * (1.0 + v.abs())).max(0.0)
}

/// A box found by [`Ctx::solve_placed`]: placed (the LP path), or only its lengths (the closed
/// form; [`Ctx::place`] places it).
#[derive(Debug, Clone, Copy)]
pub(crate) enum Placed {
    Box(Quadbox),
    Lengths([f64; MAX_INVOLVED]),
}

/// The signs (of δ, of ε) that make both rows of `branch` "≥ 0".
pub(crate) fn signs(branch: Branch) -> (f64, f64) {
    match branch {
        Branch::DeltaPositive => (1.0, -1.0),
        Branch::DeltaNegative => (-1.0, 1.0),
    }
}
