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
//! **Shipped formulation.** Each branch (δ ≥ 0 & ε ≤ 0, or δ ≤ 0 & ε ≥ 0) is solved in closed
//! form ([`crate::regions::box_exact`], docs/paper001.md "Dedicated box solve"); the better
//! branch wins. [`BoxSolver::Lp`] solves the same branch as a small exact LP
//! ([`crate::regions::box_lp`]), the earlier path, kept as a cross-check. The paper's own formulation, If-Then
//! constraints (eq. 24–27) encoded with big-M (eq. 28–29) over all vertices, is
//! [`crate::regions::milp::milp_max_min_length`], kept as a cross-check and for the benchmark.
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
//! **Scale invariance.** Every entry point solves in the problem's internal unit and scales
//! the answer back ([`crate::regions::problem`], "Scale invariance").

use crate::cancel;
use crate::error::{Error, Result};
use crate::metrics::closure::cofactor_sign_filtered;
use crate::regions::box_exact::{Quadbox, MAX_INVOLVED};
use crate::regions::box_lp::{BoxSolver, Ctx, Objective, Placed};
use crate::regions::decomposition::{self, Grasp, Local, Quad};
use crate::regions::growth::grow;
use crate::regions::problem::Scaled;
pub use crate::regions::problem::{
    Branch, GraspRegions, RegionProblem, Regions, MAX_CONTACTS, MAX_GRASPS,
};
use rayon::prelude::*;
use std::sync::atomic::AtomicBool;

/// Below this many non-redundant grasps [`solve`] solves them on the calling thread: each takes
/// about a microsecond, less than handing work to the thread pool.
const PARALLEL_FROM: usize = 256;

/// Stage one for one branch: the largest L and a box reaching it (involved contacts, in the
/// order of [`Grasp::contacts`]), in the problem's unit. `Ok(None)` when the branch admits no
/// box.
///
/// ```
/// use grasp2d::regions::{decomposition::decompose, max_min_box, solve_grasp, Branch, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let g = &decompose(p.primitives(), 4)?[0];
/// let best = [Branch::DeltaPositive, Branch::DeltaNegative]
///     .iter()
///     .filter_map(|&b| max_min_box(&p, g, b).unwrap().map(|(l, _)| l))
///     .fold(0.0, f64::max);
/// // One finger per side of a square: a branch admits a box, as the whole solve finds.
/// assert!(best > 0.0 && solve_grasp(&p, g)?.unwrap().min_length > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn max_min_box(
    problem: &RegionProblem,
    grasp: &Grasp,
    branch: Branch,
) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
    max_min_box_with(problem, grasp, branch, BoxSolver::default())
}

/// [`max_min_box`] with the box solved by `solver` (the LP path is the cross-check).
///
/// ```
/// use grasp2d::regions::{decomposition::decompose, max_min_box, max_min_box_with, BoxSolver, Branch, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let g = &decompose(p.primitives(), 4)?[0];
/// for b in [Branch::DeltaPositive, Branch::DeltaNegative] {
///     let l = |r: Option<(f64, Vec<[f64; 2]>)>| r.map_or(0.0, |x| x.0);
///     let (exact, lp) = (l(max_min_box(&p, g, b)?), l(max_min_box_with(&p, g, b, BoxSolver::Lp)?));
///     assert!((exact - lp).abs() < 1e-6);
/// }
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn max_min_box_with(
    problem: &RegionProblem,
    grasp: &Grasp,
    branch: Branch,
    solver: BoxSolver,
) -> Result<Option<(f64, Vec<[f64; 2]>)>> {
    let scaled = Scaled::new(problem);
    let g = scaled.grasp(grasp);
    let ctx = Ctx::with_solver(&scaled.problem, &g, solver);
    let m = ctx.contacts().len();
    let floor = [None; MAX_INVOLVED];
    Ok(ctx
        .solve_box(branch, &floor[..m], Objective::Common)?
        .map(|(l, b)| scaled.boxes(ctx.contacts(), l, b[..m].to_vec())))
}

/// The maximal independent regions of one non-redundant grasp: max L over both branches, then
/// the lexicographic growth. `Ok(None)` when the grasp admits no force-closure box. Solved in
/// the internal unit (module docs, "Scale invariance"); the answer is in the problem's unit.
///
/// ```
/// use grasp2d::regions::{decomposition::decompose, solve_grasp, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let grasp = &decompose(p.primitives(), 4)?[0];
/// let r = solve_grasp(&p, grasp)?.unwrap();
/// assert!(r.min_length > 0.0 && r.min_length <= 1.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_grasp(problem: &RegionProblem, grasp: &Grasp) -> Result<Option<GraspRegions>> {
    solve_grasp_with(problem, grasp, BoxSolver::default())
}

/// [`solve_grasp`] with the boxes solved by `solver`.
///
/// ```
/// use grasp2d::regions::{decomposition::decompose, solve_grasp, solve_grasp_with, BoxSolver, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let g = &decompose(p.primitives(), 4)?[0];
/// let (a, b) = (solve_grasp(&p, g)?.unwrap(), solve_grasp_with(&p, g, BoxSolver::Lp)?.unwrap());
/// assert!((a.min_length - b.min_length).abs() < 1e-6);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_grasp_with(
    problem: &RegionProblem,
    grasp: &Grasp,
    solver: BoxSolver,
) -> Result<Option<GraspRegions>> {
    let scaled = Scaled::new(problem);
    let g = scaled.grasp(grasp);
    let ctx = Ctx::with_solver(&scaled.problem, &g, solver);
    let Some((boxes, branch)) = best_box(&ctx, &grasp.wrenches, &forces(problem))? else {
        return Ok(None);
    };
    Ok(Some(scaled.grasp_regions(
        grasp.clone(),
        labels(problem, &grasp.wrenches)?,
        ctx.contacts(),
        &boxes,
        branch,
    )))
}

/// The static labels of a grasp's four primitive wrenches ([`GraspRegions::labels`]).
fn labels(problem: &RegionProblem, wrenches: &[usize; 4]) -> Result<[&'static str; 4]> {
    let mut out = [""; 4];
    for (slot, &w) in out.iter_mut().zip(wrenches) {
        *slot = problem
            .primitives
            .get(w)
            .and_then(|p| p.static_label())
            .ok_or_else(|| Error::invalid("contacts", "a primitive wrench has no label"))?;
    }
    Ok(out)
}

/// One grasp's box (involved contacts, internal unit) and branch: max L over both branches,
/// then the lexicographic growth ([`crate::regions::growth`]); `None` when no branch admits a
/// force-closure box. `wrenches`: the grasp's four primitive wrenches, for the check of the
/// box's centre; `forces[w]` = (cos θ_w, sin θ_w) of every primitive.
fn best_box(
    ctx: &Ctx<'_>,
    wrenches: &[usize; 4],
    forces: &[[f64; 2]],
) -> Result<Option<(Quadbox, Branch)>> {
    let problem = ctx.problem;
    let m = ctx.contacts().len();
    let floor = [None; MAX_INVOLVED];
    let tol = crate::tolerances::REGION_LP * ctx.scale;
    let any_positive = (0..m).any(|q| ctx.positive(q));
    let mut candidates: [Option<(f64, Branch, Placed)>; 2] = [None, None];
    for (slot, branch) in candidates
        .iter_mut()
        .zip([Branch::DeltaPositive, Branch::DeltaNegative])
    {
        // Fast paths: a branch no point of the edges satisfies, and whole edges inside the
        // branch. The closed form needs no separate test of the first: its own check of
        // Φ(0, λ) rejects every branch the test rejects (the same Φ(0, λ), a smaller margin).
        let stage1 = if ctx.solver == BoxSolver::Lp && ctx.surely_infeasible(branch) {
            None
        } else if ctx.whole_edges_fit(branch) {
            let mut boxes = [[0.0; 2]; MAX_INVOLVED];
            boxes[..m].copy_from_slice(ctx.ranges());
            let l = (0..m)
                .filter(|&q| ctx.positive(q))
                .map(|q| ctx.full(q))
                .fold(f64::INFINITY, f64::min);
            Some((if l.is_finite() { l } else { 0.0 }, Placed::Box(boxes)))
        } else {
            ctx.solve_placed(branch, &floor[..m], Objective::Common)?
        };
        if let Some((l, boxes)) = stage1 {
            if l > tol || !any_positive {
                *slot = Some((l, branch, boxes));
            }
        }
    }
    // A branch clearly shorter than the other is dropped; within `tol` both are grown and kept
    // in branch order, so that rounding noise in L does not pick the branch.
    if let [Some((a, ..)), Some((b, ..))] = candidates {
        if a - b > tol {
            candidates[1] = None;
        } else if b - a > tol {
            candidates[0] = None;
        }
    }
    let mut best: Option<([f64; MAX_INVOLVED], Quadbox, Branch)> = None;
    for (l, branch, start) in candidates.into_iter().flatten() {
        let (mut levels, boxes) = grow(ctx, branch, l, start)?;
        // The centre of a box inside one branch is force-closure unless δ or ε vanishes on it.
        let mut w = [[0.0; 3]; 4];
        for (slot, &i) in w.iter_mut().zip(wrenches) {
            let (Some(p), Some(&[cos, sin])) = (problem.primitives.get(i), forces.get(i)) else {
                return Ok(None);
            };
            let Some(q) = ctx.contacts().iter().position(|&c| c == p.contact) else {
                return Ok(None);
            };
            // `Primitive::wrench` at the centre, λ = 1, with the cosines computed once.
            *slot = [cos, sin, p.torque(0.5 * (boxes[q][0] + boxes[q][1]))];
        }
        if cofactor_sign_filtered(&w) == 0 {
            continue;
        }
        levels[..m].sort_by(f64::total_cmp);
        let better = match &best {
            None => true,
            Some((old, _, _)) => levels[..m]
                .iter()
                .zip(&old[..m])
                .find(|(a, b)| (*a - *b).abs() > tol)
                .is_some_and(|(a, b)| a > b),
        };
        if better {
            best = Some((levels, boxes, branch));
        }
    }
    Ok(best.map(|(_, boxes, branch)| (boxes, branch)))
}

/// Decompose (section 4) and solve every non-redundant grasp; rank by L (section 4, last
/// paragraph: the best set of independent regions is the one with the largest L).
/// At most [`MAX_GRASPS`] non-redundant grasps: more is an error naming `contacts`.
///
/// ```
/// use grasp2d::examples::{REGIONS_CONTACTS, REGIONS_MU};
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::regions::{solve, RegionProblem};
/// // Paper 001, section 5: three friction contacts, twelve non-redundant grasps.
/// let contacts: Vec<(f64, [f64; 2], f64)> =
///     REGIONS_CONTACTS.iter().map(|c| (c.theta, [c.tau_min, c.tau_max], c.tau_t)).collect();
/// let answer = solve(&RegionProblem::with_friction(&contacts, REGIONS_MU, Convention::Paper)?)?;
/// assert_eq!(answer.grasps.len(), 12);
/// assert!(answer.best.unwrap().min_length > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve(problem: &RegionProblem) -> Result<Regions> {
    solve_cancellable(problem, &cancel::NEVER)
}

/// [`solve`] with the boxes solved by `solver` ([`BoxSolver::Lp`] is the cross-check).
///
/// ```
/// use grasp2d::regions::{solve, solve_with, BoxSolver, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let (exact, lp) = (solve(&p)?, solve_with(&p, BoxSolver::Lp)?);
/// let l = |r: &grasp2d::regions::Regions| r.best.as_ref().map(|b| b.min_length);
/// assert!((l(&exact).unwrap() - l(&lp).unwrap()).abs() < 1e-6);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_with(problem: &RegionProblem, solver: BoxSolver) -> Result<Regions> {
    solve_inner(problem, &cancel::NEVER, solver)
}

/// [`solve`], stopping with [`crate::Error::Interrupted`] once `cancel` is set: it is polled
/// after the decomposition and before each grasp ([`crate::cancel`]).
///
/// ```
/// use grasp2d::regions::{solve_cancellable, RegionProblem};
/// use std::sync::atomic::AtomicBool;
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// assert_eq!(solve_cancellable(&p, &AtomicBool::new(true)), Err(grasp2d::Error::Interrupted));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_cancellable(problem: &RegionProblem, cancel: &AtomicBool) -> Result<Regions> {
    solve_inner(problem, cancel, BoxSolver::default())
}

/// (cos θ, sin θ) of every primitive wrench's force.
fn forces(problem: &RegionProblem) -> Vec<[f64; 2]> {
    problem
        .primitives
        .iter()
        .map(|p| [p.theta.cos(), p.theta.sin()])
        .collect()
}

/// One grasp's outcome in [`solve`], before its answer is built.
enum Outcome {
    /// No force-closure box.
    Nothing,
    /// Its LPs could not be solved ([`Regions::unsolved`]).
    Unsolved,
    /// A box: the involved contacts, the box and L in the caller's unit, the branch.
    Found(([usize; MAX_INVOLVED], usize), Quadbox, f64, Branch),
}

fn solve_inner(problem: &RegionProblem, cancel: &AtomicBool, solver: BoxSolver) -> Result<Regions> {
    // The decomposition depends on the force directions only; δ, ε are mapped to the internal
    // unit per grasp, and a grasp's full δ, ε and labels are built only if it has a box.
    let n = problem.ranges.len();
    let (quads, sines) = decomposition::quads_at_most(&problem.primitives, n, MAX_GRASPS)?;
    cancel::check(cancel)?;
    let scaled = Scaled::new(problem);
    let scale = scaled.problem.scale();
    let forces = forces(problem);
    let one = |q: &Quad| -> Result<Outcome> {
        cancel::check(cancel)?;
        let (contacts, d, e) = decomposition::local(&problem.primitives, &sines, q)?;
        // Only the constants (from τ_t) carry the unit (`Scaled::grasp`).
        let in_unit = |l: Local| Local {
            constant: l.constant / scaled.unit,
            ..l
        };
        let ctx = Ctx::from_local(
            &scaled.problem,
            solver,
            contacts,
            &in_unit(d),
            &in_unit(e),
            scale,
        );
        match best_box(&ctx, &q.wrenches, &forces) {
            Ok(Some((boxes, branch))) => {
                let (mapped, l) = scaled.mapped(ctx.contacts(), &boxes);
                Ok(Outcome::Found(contacts, mapped, l, branch))
            }
            Ok(None) => Ok(Outcome::Nothing),
            // A grasp whose LPs the solver cannot solve is counted in `unsolved`, not an error.
            Err(Error::Solver(_)) => Ok(Outcome::Unsolved),
            Err(e) => Err(e),
        }
    };
    // Each non-redundant grasp is its own problem (section 4): many are solved in parallel.
    let outcomes: Vec<Result<Outcome>> = if quads.len() < PARALLEL_FROM {
        quads.iter().map(one).collect()
    } else {
        quads.par_iter().map(one).collect()
    };
    let mut unsolved = 0;
    // (L, index) of the grasps with a box, by L descending, ties in decomposition order.
    let mut order: Vec<(f64, usize)> = Vec::new();
    for (i, o) in outcomes.iter().enumerate() {
        match o {
            Err(_) => {}
            Ok(Outcome::Nothing) => {}
            Ok(Outcome::Unsolved) => unsolved += 1,
            Ok(Outcome::Found(_, _, l, _)) => order.push((*l, i)),
        }
    }
    if let Some(Err(e)) = outcomes.iter().find(|o| o.is_err()) {
        return Err(e.clone());
    }
    order.sort_by(|a, b| b.0.total_cmp(&a.0));
    // The answers, built once each in their final place.
    let build = |&(_, i): &(f64, usize)| -> Result<GraspRegions> {
        let (Some(q), Some(Ok(Outcome::Found((contacts, m), mapped, l, branch)))) =
            (quads.get(i), outcomes.get(i))
        else {
            return Err(Error::Solver("a solved grasp went missing".into()));
        };
        let grasp = decomposition::make_grasp(&problem.primitives, n, &sines, q)?;
        let labels = labels(problem, &q.wrenches)?;
        Ok(scaled.answer(grasp, labels, &contacts[..*m], mapped, *l, *branch))
    };
    let mut solved: Vec<GraspRegions> = Vec::with_capacity(order.len());
    if order.len() < PARALLEL_FROM {
        for key in &order {
            solved.push(build(key)?);
        }
    } else {
        let built: Vec<Result<GraspRegions>> = order.par_iter().map(build).collect();
        for b in built {
            solved.push(b?);
        }
    }
    let reason = if quads.is_empty() {
        Some("no four primitive wrenches of these contacts positively span the force plane, so no non-redundant grasp exists (the edges' normals, with friction cones, all lie in one half-plane or are otherwise degenerate)".to_string())
    } else if solved.is_empty() && unsolved > 0 {
        Some(format!(
            "no force-closure box found; the LP solver failed on {unsolved} of the {} non-redundant grasps",
            quads.len()
        ))
    } else if solved.is_empty() {
        Some(format!(
            "none of the {} non-redundant grasps admits force closure with the fingers on these edges",
            quads.len()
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

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::geometry::contact::Convention;

    pub(crate) fn paper() -> RegionProblem {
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
