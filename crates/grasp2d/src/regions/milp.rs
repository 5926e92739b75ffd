//! The paper's own formulation of the maximal independent regions (paper 001, eq. 24–29):
//! If-Then constraints on every vertex of the box, encoded with big-M, solved as a MILP. Kept
//! as an independent cross-check of the shipped two LPs ([`crate::regions::box_lp`]) and for
//! the benchmark.

use crate::error::{Error, Result};
use crate::regions::box_lp::{Ctx, Row};
use crate::regions::decomposition::Grasp;
use crate::regions::problem::{RegionProblem, Scaled};
use microlp::{ComparisonOp, OptimizationDirection, Problem as Lp, Variable};

/// The paper's formulation (eq. 24–29): max L with the If-Then constraints on all 2^m box
/// vertices, encoded with big-M and binary variables, solved as a MILP.
///
/// Eq. 24 and 27 have the same consequent (all δ_v ≥ 0, all ε_v ≤ 0), as do eq. 25 and 26, so
/// each pair shares one binary: z_A = 0 enforces the consequent of eq. 24/27 and z_A = 1 forbids
/// their antecedents (δ_v ≤ 0 and ε_v ≥ 0 for every v), which is exactly eq. 28–29 with one y per
/// consequent; likewise z_B. Independent of the shipped LPs (vertices enumerated, no sign
/// picking); used to check them and to time them. Returns L and the box of the involved contacts
/// (solved in the internal unit like [`crate::regions::solve`], returned in the problem's unit).
///
/// ```
/// use grasp2d::regions::{decomposition::decompose, milp_max_min_length, solve_grasp, RegionProblem};
/// let square = [(1.5708, [-0.5, 0.5]), (3.1416, [-0.5, 0.5]), (4.7124, [-0.5, 0.5]), (0.0, [-0.5, 0.5])];
/// let p = RegionProblem::frictionless(&square)?;
/// let grasp = &decompose(p.primitives(), 4)?[0];
/// let (l, _) = milp_max_min_length(&p, grasp)?.unwrap();
/// assert!((l - solve_grasp(&p, grasp)?.unwrap().min_length).abs() < 1e-6);
/// # Ok::<(), grasp2d::Error>(())
/// ```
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
    let m = ctx.contacts().len();
    let ranges: Vec<[f64; 2]> = ctx.ranges().to_vec();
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
    use crate::regions::decomposition;
    use crate::regions::independent::tests::paper;
    use crate::regions::independent::{max_min_box, Branch};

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
}
