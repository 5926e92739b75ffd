//! The optimal fourth finger (paper 000, section 3: Proposition 3, sections 3.3 and 3.4).
//!
//! Given three frictionless fingers ω₁, ω₂, ω₃ and the edge of a fourth (direction α₄,
//! torque range R₄), find τ₄ maximising the Ferrari–Canny quality Q of the tetrahedron
//! conv{ω₁..ω₄} — analytically, from at most four candidates:
//!
//! 1. R_fc4 and its type ([`crate::fourth_finger::fc_range`], section 3.1, Proposition 2);
//! 2. Q_f and the internal bound C_ij not involving f₄ ([`crate::fourth_finger::force_space`]) give the
//!    case of Proposition 3: Infinite/Limited × C_ij ≥ Q_f or C_ij < Q_f;
//! 3. the efficient procedure of section 3.4: τ' from D_j = D_k (the two faces that close
//!    the range, or in case 4 the closing face and the face D_k whose limit is C_ij), then
//!    τ'' and τ''' from the third face only when it undercuts τ', and in cases 3–4 the
//!    maximum τ'''' of D_k (eq. 11, 23, 26);
//! 4. section 3.3: if the optimum lies outside R₄ ∩ R_fc4, the nearest end of it, because
//!    Q rises monotonically towards the optimum inside R_fc4; an empty intersection means
//!    no force-closure position on that edge (an answer, not an error).
//!
//! Q(τ₄) is reported with **all four** faces: the face {ω₁, ω₂, ω₃} does not move with τ₄
//! but may cap Q, which then is flat around the optimum; the τ₄ chosen is still the one
//! that maximises the three moving faces (docs/conventions.md), the paper's own tie-break in the
//! degenerate example.
//!
//! Degenerate configurations (two forces with the same direction: two fingers on one
//! edge, or the fourth finger on a known finger's edge) make a face distance constant and
//! P_f a triangle. There the candidates are all crossings and maxima of the non-constant
//! faces, and ties of Q are broken by maximising the non-constant faces, which is the
//! paper's choice of τ₄' in its degenerate example.

use crate::error::Result;
use crate::fourth_finger::fc_range::{fc_range, fc_range_unit, FcRange, RangeType};
use crate::fourth_finger::force_space::{chord_distance, fourth_neighbours, internal_bounds, q_f};
pub use crate::fourth_finger::problem::{
    Candidate, Finger, InternalBound, Problem, Solution, METHOD_DEGENERATE, METHOD_FALLBACK,
    METHOD_PAPER,
};
use crate::fourth_finger::setup::{crossing_label, Setup};
use crate::tolerances::UNCERTAIN;

/// The nominal optimum on the infinite edge: a finite candidate or ±∞.
struct Nominal {
    tau: f64,
    candidates: Vec<(f64, &'static str)>,
}

/// Section 3.4, the efficient procedure, for a non-degenerate configuration.
/// `None` when a step the paper takes for granted is impossible (then the caller falls
/// back to [`exhaustive`]).
fn paper_procedure(s: &Setup, range: &FcRange, case: u8, k: usize) -> Option<Nominal> {
    let open_end = if range.lo.is_infinite() {
        f64::NEG_INFINITY
    } else {
        f64::INFINITY
    };
    if case == 1 {
        // Proposition 3, case 1: every piece of Q is monotone, τ4opt = ±∞ towards the open end.
        return Some(Nominal {
            tau: open_end,
            candidates: Vec::new(),
        });
    }
    // Step 2: the faces D_j, D_k whose crossing is τ'.
    let (j, kk) = match case {
        2 | 3 => (range.lo_face?, range.hi_face?),
        _ => {
            let closing = range.lo_face.or(range.hi_face)?;
            if closing == k {
                return None;
            }
            (closing, k)
        }
    };
    let i = 3 - j - kk;
    let mut candidates: Vec<(f64, &'static str)> = Vec::new();
    match s.best_crossing(j, kk, range) {
        // Step 3a: the third face lies above: τ' is the candidate.
        Some(t) if s.faces[i].eval(t) >= s.faces[j].eval(t) => {
            candidates.push((t, crossing_label(j, kk)))
        }
        // Step 3b: it undercuts τ': τ'' from D_i = D_j and τ''' from D_i = D_k.
        other => {
            if let Some(t) = other {
                candidates.push((t, crossing_label(j, kk)));
            }
            if let Some(t) = s.best_crossing(i, j, range) {
                candidates.push((t, crossing_label(i, j)));
            }
            if let Some(t) = s.best_crossing(i, kk, range) {
                candidates.push((t, crossing_label(i, kk)));
            }
        }
    }
    if case == 3 || case == 4 {
        // Step 4: the maximum of D_k (eq. 23 and 26, solved by eq. 11).
        if let Some(t) = s.faces[k].maximum().filter(|&t| range.contains(t)) {
            candidates.push((t, "max D_k (eq. 11, 23, 26)"));
        }
    }
    // Step 5: the candidate with the largest minimum.
    let best = candidates
        .iter()
        .map(|c| c.0)
        .max_by(|a, b| s.moving(*a).total_cmp(&s.moving(*b)));
    let tau = match (case, best) {
        (4, None) => open_end,
        // Case 4 also keeps τ4opt = ±∞ when Q still rises towards the open end.
        (4, Some(t)) if s.moving_limit() > s.moving(t) => open_end,
        (_, Some(t)) => t,
        (_, None) => return None,
    };
    Some(Nominal { tau, candidates })
}

/// All crossings and maxima of the non-constant moving faces inside R_fc4, plus the open
/// ends. Q restricted to R_fc4 is quasi-concave (each D_ρ is single-peaked away from its
/// zero, and its zero is never inside R_fc4), so its maximum is one of these points.
fn exhaustive(s: &Setup, range: &FcRange, r4: [f64; 2]) -> Nominal {
    let mut moving = [0usize; 3];
    let mut n_moving = 0;
    for r in (0..3).filter(|&r| !s.constant[r]) {
        moving[n_moving] = r;
        n_moving += 1;
    }
    let moving = &moving[..n_moving];
    let middle = 0.5 * (r4[0].max(range.lo) + r4[1].min(range.hi));
    if moving.is_empty() {
        // Q does not depend on τ4: every position is optimal; take the middle.
        return Nominal {
            tau: middle,
            candidates: vec![(middle, "constant Q")],
        };
    }
    let mut candidates: Vec<(f64, &'static str)> = Vec::new();
    for (x, &a) in moving.iter().enumerate() {
        for &b in &moving[x + 1..] {
            for &t in s.crossings(a, b, range).as_slice() {
                candidates.push((t, crossing_label(a, b)));
            }
        }
        if let Some(t) = s.faces[a].maximum().filter(|&t| range.contains(t)) {
            candidates.push((t, "max D (eq. 11)"));
        }
    }
    let mut best = middle;
    let mut best_value = f64::NEG_INFINITY;
    for &(t, _) in &candidates {
        let v = s.moving(t);
        if v > best_value {
            best = t;
            best_value = v;
        }
    }
    for end in [range.lo, range.hi] {
        if end.is_infinite() && s.moving_limit() > best_value {
            best = end;
            best_value = s.moving_limit();
        }
    }
    Nominal {
        tau: best,
        candidates,
    }
}

/// Source of the candidate added when the fixed face caps Q (see [`solve`]).
const TIE_BREAK: &str = "tie-break: largest moving faces where D0 caps Q";

/// The moving faces at a nominal optimum (their limit at an open end).
fn value_at(s: &Setup, tau: f64) -> f64 {
    if tau.is_infinite() {
        s.moving_limit()
    } else {
        s.moving(tau)
    }
}

/// Solve one problem (paper 000, section 3). Errors only for invalid input.
///
/// ```
/// use grasp2d::fourth_finger::{solve, Problem};
/// // Paper 000, example 3: τ_opt = -0.938 and Q = 0.167 as printed.
/// let best = solve(&Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]))?;
/// assert!((best.tau_opt.unwrap() + 0.938).abs() < 1e-3 && (best.quality - 0.167).abs() < 1e-3);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve(problem: &Problem) -> Result<Solution> {
    solve_with(problem, true)
}

/// [`solve`]'s answer without its lists: `internal_bounds` and `candidates` are left empty
/// (every other field is the same, bit for bit). What a batch reports, without allocating
/// (`fourth_finger_batch` calls it).
///
/// ```
/// use grasp2d::fourth_finger::{solve, solve_brief, Problem};
///
/// // The fingers and fourth edge of paper 000's case 1 example.
/// let p = Problem::new([(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)], 4.112, [-2.463, -0.160]);
/// let (brief, full) = (solve_brief(&p)?, solve(&p)?);
/// assert!(brief.candidates.is_empty() && brief.internal_bounds.is_empty());
/// assert_eq!((brief.tau_opt, brief.quality), (full.tau_opt, full.quality));
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// ```
/// use grasp2d::fourth_finger::{solve, solve_brief, Problem};
/// let p = Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]);
/// assert_eq!(solve_brief(&p)?.tau_opt, solve(&p)?.tau_opt);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn solve_brief(problem: &Problem) -> Result<Solution> {
    solve_with(problem, false)
}

/// [`solve`], with the lists (`internal_bounds`, `candidates`) only when `lists`.
fn solve_with(problem: &Problem, lists: bool) -> Result<Solution> {
    problem.validate()?;
    let s = Setup::new(problem);
    let q_f = q_f(&s.alphas);
    let bounds = if lists {
        internal_bounds(&s.alphas)
            .map(|(fingers, value)| InternalBound { fingers, value })
            .to_vec()
    } else {
        Vec::new()
    };
    // Two forces with the same direction (two fingers on one edge, or on parallel edges
    // facing the same way).
    let degenerate = s.parallel_pair(true);
    let r4 = [
        problem.tau_range[0] + problem.margin,
        problem.tau_range[1] - problem.margin,
    ];
    let empty = Solution {
        feasible: false,
        tau_opt: None,
        quality: 0.0,
        case: 0,
        degenerate,
        fc_range: None,
        fc_range_type: RangeType::Empty,
        q_f,
        internal_bounds: bounds,
        face_distances: None,
        candidates: Vec::new(),
        method: METHOD_PAPER,
        uncertain: false,
    };
    // The sizes decisions are measured against: torques (τ units) and wrenches.
    let tau_scale = s.unit.max(1.0);
    let wrench_scale = 1.0 + problem.lambda * s.unit;
    let Some(range) = fc_range_unit(&s.known, s.sin_cos[3], problem.lambda) else {
        let d123 = crate::geometry::wrench::det3(s.known[0], s.known[1], s.known[2]);
        return Ok(Solution {
            uncertain: d123.abs() < UNCERTAIN * wrench_scale,
            ..empty
        });
    };
    let range_type = range.range_type();
    let (i, j, k) = fourth_neighbours(&s.alphas);
    let c_ij = chord_distance(s.alphas[i], s.alphas[j]);
    let case = match (range_type, c_ij >= q_f) {
        (RangeType::Infinite, true) => 1,
        (RangeType::Limited, true) => 2,
        (RangeType::Limited, false) => 3,
        _ => 4,
    };
    let mut solution = Solution {
        case,
        fc_range: Some([range.lo, range.hi]),
        fc_range_type: range_type,
        ..empty
    };
    // Section 3.3: R4 ∩ R_fc4 must be non-empty (R_fc4 is open: Q = 0 at its ends).
    if !(r4[0] < range.hi && range.lo < r4[1]) {
        let gap = (range.lo - r4[1]).max(r4[0] - range.hi);
        solution.uncertain = gap < UNCERTAIN * tau_scale;
        return Ok(solution);
    }
    let mut method = METHOD_PAPER;
    let nominal = if degenerate || s.constant.iter().any(|&c| c) {
        method = METHOD_DEGENERATE;
        exhaustive(&s, &range, r4)
    } else {
        match paper_procedure(&s, &range, case, k) {
            // Q is capped by the fixed face {ω1, ω2, ω3} at the paper's optimum: Q is flat
            // there and every τ with moving faces ≥ D0 is optimal. Proposition 3 assumes the
            // moving faces stay below Q_f, which need not hold then, so the tie-break (the
            // largest moving faces, as in the degenerate example) takes every candidate.
            Some(n) if value_at(&s, n.tau) < s.d0 => n,
            Some(mut n) => {
                let tie = exhaustive(&s, &range, r4);
                n.tau = tie.tau;
                if tie.tau.is_finite() {
                    n.candidates.push((tie.tau, TIE_BREAK));
                }
                n
            }
            None => {
                method = METHOD_FALLBACK;
                exhaustive(&s, &range, r4)
            }
        }
    };
    // Section 3.3: the nearest end of R4 ∩ R_fc4 when the optimum lies off the edge.
    let mut nominal = nominal;
    let mut tau_opt = nominal.tau.clamp(r4[0], r4[1]);
    // The nearest end is right because Q is unimodal on R_fc4. Where the directions make the
    // paper's candidates unreliable (two forces antiparallel to rounding: C_ij ≈ 0), the far
    // end can be better, which disproves the premise: then every crossing and maximum decide.
    if method == METHOD_PAPER && nominal.tau != tau_opt {
        let far = if tau_opt == r4[0] { r4[1] } else { r4[0] };
        if s.quality(&range, far) > s.quality(&range, tau_opt) {
            method = METHOD_FALLBACK;
            nominal = exhaustive(&s, &range, r4);
            tau_opt = nominal.tau.clamp(r4[0], r4[1]);
        }
    }
    // Two antiparallel forces (|sin| below PARALLEL, opposite ways) put the origin on a chord of
    // P_f (C_ij = 0), where Proposition 3's case analysis and the unimodality of Q on R_fc4 no
    // longer hold to rounding (the fuzz target found both). There the optimum on the edge is
    // taken directly: Q = min of faces that each have one maximum, so its maximum over R4 lies
    // at a crossing, a face's maximum or an end of R4 — every one of them is compared by Q.
    if s.parallel_pair(false) {
        let all = exhaustive(&s, &range, r4);
        let on_edge = all
            .candidates
            .iter()
            .map(|&(t, _)| t)
            .chain([r4[0], r4[1]])
            .filter(|&t| t >= r4[0] && t <= r4[1]);
        let key = |t: f64| (s.quality(&range, t), value_at(&s, t));
        let mut best = (tau_opt, key(tau_opt));
        for t in on_edge {
            let k = key(t);
            if k.0 > best.1 .0 || (k.0 == best.1 .0 && k.1 > best.1 .1) {
                best = (t, k);
            }
        }
        if best.0 != tau_opt {
            method = METHOD_FALLBACK;
            nominal.candidates.extend(all.candidates);
            nominal.tau = best.0;
            tau_opt = best.0;
        }
    }
    solution.feasible = true;
    solution.method = method;
    solution.tau_opt = Some(tau_opt);
    solution.quality = s.quality(&range, tau_opt);
    solution.uncertain = solution.quality < UNCERTAIN * wrench_scale;
    solution.face_distances = Some(s.faces.map(|f| f.eval(tau_opt)));
    if !lists {
        return Ok(solution);
    }
    solution.candidates = nominal
        .candidates
        .iter()
        .map(|&(tau, source)| Candidate {
            tau,
            quality: s.quality(&range, tau),
            source,
        })
        .collect();
    if nominal.tau != tau_opt {
        solution.candidates.push(Candidate {
            tau: tau_opt,
            quality: solution.quality,
            source: "nearest end of R4 ∩ R_fc4 (section 3.3)",
        });
    }
    Ok(solution)
}

/// Q(τ₄) at every τ of `taus` (0 outside R_fc4): for plots and brute-force checks.
///
/// ```
/// use grasp2d::fourth_finger::{quality_profile, solve, Problem};
/// let p = Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]);
/// let best = solve(&p)?;
/// let q = quality_profile(&p, &[-2.0, best.tau_opt.unwrap(), -0.5])?;
/// assert!(q.iter().all(|&x| x <= best.quality + 1e-9));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn quality_profile(problem: &Problem, taus: &[f64]) -> Result<Vec<f64>> {
    problem.validate()?;
    let s = Setup::new(problem);
    let Some(range) = fc_range(&s.known, problem.alpha4, problem.lambda) else {
        return Ok(vec![0.0; taus.len()]);
    };
    Ok(taus.iter().map(|&t| s.quality(&range, t)).collect())
}

/// D₁, D₂, D₃ and the fixed face D₀ at every τ of `taus` (the curves of Figures 4–8).
///
/// ```
/// use grasp2d::fourth_finger::{face_profiles, quality_profile, Problem};
/// let p = Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]);
/// let (faces, q) = (face_profiles(&p, &[-1.0])?, quality_profile(&p, &[-1.0])?);
/// // Inside R_fc4, Q is the least face distance.
/// assert!((faces[0].iter().cloned().fold(f64::INFINITY, f64::min) - q[0]).abs() < 1e-9);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn face_profiles(problem: &Problem, taus: &[f64]) -> Result<Vec<[f64; 4]>> {
    problem.validate()?;
    let s = Setup::new(problem);
    Ok(taus
        .iter()
        .map(|&t| {
            let d = s.faces.map(|f| f.eval(t));
            [d[0], d[1], d[2], s.d0]
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    use crate::test_rng::Rng;

    #[test]
    fn paper_procedure_reaches_the_exhaustive_optimum() {
        // Proposition 3 with section 3.4 picks from at most four candidates; the exhaustive
        // set (every crossing and maximum) must not find anything better.
        let mut rng = Rng(0x9e3779b97f4a7c15);
        let mut by_case = [0usize; 5];
        let mut fallbacks = 0;
        for _ in 0..20000 {
            let a: Vec<f64> = (0..4).map(|_| rng.next() * TAU).collect();
            let t: Vec<f64> = (0..3).map(|_| rng.next() * 4.0 - 2.0).collect();
            let p = Problem::new(
                [(a[0], t[0]), (a[1], t[1]), (a[2], t[2])],
                a[3],
                [-50.0, 50.0],
            );
            let s = Setup::new(&p);
            let Some(range) = fc_range(&s.known, p.alpha4, 1.0) else {
                continue;
            };
            let sol = solve(&p).unwrap();
            if sol.degenerate || !sol.feasible {
                continue;
            }
            let (_, _, k) = fourth_neighbours(&s.alphas);
            let r4 = p.tau_range;
            let Some(paper) = paper_procedure(&s, &range, sol.case, k) else {
                fallbacks += 1;
                continue;
            };
            by_case[sol.case as usize] += 1;
            let full = exhaustive(&s, &range, r4);
            // Q with the fixed face: the paper's candidates must reach the optimum.
            let q = |tau: f64| value_at(&s, tau).min(s.d0);
            assert!(
                q(paper.tau) >= q(full.tau) - 1e-9,
                "case {}: paper τ {} ({}) vs exhaustive τ {} ({}) for {p:?}",
                sol.case,
                paper.tau,
                q(paper.tau),
                full.tau,
                q(full.tau)
            );
            // The tie-break: among equal Q, the largest moving faces.
            let chosen = value_at(&s, sol.tau_opt.unwrap());
            let ideal = value_at(&s, full.tau.clamp(r4[0], r4[1]));
            if full.tau.is_finite() {
                assert!(
                    chosen >= ideal - 1e-9,
                    "tie-break: {chosen} < {ideal} for {p:?}"
                );
            }
        }
        assert!(
            by_case[1..].iter().all(|&n| n > 100),
            "cases seen: {by_case:?}"
        );
        assert!(fallbacks < 200, "{fallbacks} fallbacks");
    }

    #[test]
    fn validation_names_fields() {
        let ok = Problem::new([(0.0, 0.0), (2.0, 0.5), (4.0, -0.5)], 5.0, [0.0, 1.0]);
        assert!(ok.validate().is_ok());
        let mut p = ok;
        p.fingers[1].tau = f64::NAN;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("fingers[1].tau"));
        let mut p = ok;
        p.tau_range = [1.0, 0.0];
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("is above tau_max"));
        let mut p = ok;
        p.tau_range = [1.0, 1.0];
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("zero-length"));
        let mut p = ok;
        p.lambda = -1.0;
        assert!(p.validate().unwrap_err().to_string().starts_with("lambda"));
        let mut p = ok;
        p.margin = 0.6;
        assert!(p
            .validate()
            .unwrap_err()
            .to_string()
            .contains("leaves no room"));
    }

    #[test]
    fn no_force_closure_is_an_answer() {
        // All forces in one half-plane: R_fc4 is empty.
        let p = Problem::new([(0.0, 0.0), (0.5, 0.5), (1.0, -0.5)], 1.5, [0.0, 1.0]);
        let s = solve(&p).unwrap();
        assert!(!s.feasible);
        assert_eq!(s.case, 0);
        assert_eq!(s.fc_range_type, RangeType::Empty);
        assert_eq!(s.quality, 0.0);
    }

    #[test]
    fn an_edge_off_the_range_is_infeasible_with_the_range_reported() {
        // Case 1 example with the fourth edge moved above R_fc4 = (−∞, −1.755).
        let p = Problem::new(
            [(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)],
            4.112,
            [-1.0, 0.0],
        );
        let s = solve(&p).unwrap();
        assert!(!s.feasible);
        assert_eq!(s.case, 1);
        assert!(s.fc_range.is_some());
    }

    #[test]
    fn margin_moves_an_edge_end_optimum_inwards() {
        let mut p = Problem::new(
            [(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)],
            4.112,
            [-2.463, -0.160],
        );
        p.margin = 0.05;
        let s = solve(&p).unwrap();
        assert!((s.tau_opt.unwrap() - (-2.413)).abs() < 1e-12);
    }
}
