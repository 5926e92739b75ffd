//! The closed-form box solve (`BoxSolver::Exact`, the default) against the earlier two-LP path
//! (`BoxSolver::Lp`, microlp) and the paper's big-M MILP (eq. 24–29), grasp by grasp, on
//! thousands of random problems with fixed seeds, degenerate ones included (fixed fingers,
//! parallel and opposite edges, tiny edges). Each box of the closed form is also checked here,
//! independently of both solvers: δ/ε at all 2^m vertices (eq. 23) and force closure of its
//! centre by Cramer's rule on the four wrenches.

use grasp2d::geometry::contact::{Convention, Primitive};
use grasp2d::geometry::wrench::Wrench;
use grasp2d::regions::decomposition::{decompose, Grasp};
use grasp2d::regions::{
    max_min_box_with, milp_max_min_length, solve_grasp_with, solve_with, BoxSolver, Branch,
    GraspRegions, RegionProblem,
};
use std::f64::consts::{PI, TAU};

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

/// Directions, edges and tangential torques with degenerate cases mixed in.
fn contacts(rng: &mut Rng, n: usize) -> Vec<(f64, [f64; 2], f64)> {
    let mut c: Vec<(f64, [f64; 2], f64)> = Vec::new();
    for k in 0..n {
        let mut theta = rng.range(0.0, TAU);
        let u = rng.next();
        if k > 0 && u < 0.08 {
            theta = c[k - 1].0; // parallel edges
        } else if k > 0 && u < 0.16 {
            theta = (c[k - 1].0 + PI) % TAU; // opposite edges
        }
        let lo = rng.range(-2.0, 1.0);
        let v = rng.next();
        let len = if v < 0.1 {
            0.0 // a fixed finger
        } else if v < 0.15 {
            1e-6 * rng.next()
        } else {
            rng.range(0.2, 2.5)
        };
        c.push((theta, [lo, lo + len], rng.range(-0.6, 0.6)));
    }
    c
}

fn problem(rng: &mut Rng, friction: bool) -> Option<RegionProblem> {
    if friction {
        let n = 2 + (rng.next() * 3.0) as usize;
        let c = contacts(rng, n);
        let mu = rng.range(0.1, 0.8);
        let conv = if rng.next() < 0.5 {
            Convention::Exact
        } else {
            Convention::Paper
        };
        RegionProblem::with_friction(&c, mu, conv).ok()
    } else {
        let n = 4 + (rng.next() * 3.0) as usize;
        let c: Vec<(f64, [f64; 2])> = contacts(rng, n).iter().map(|x| (x.0, x.1)).collect();
        RegionProblem::frictionless(&c).ok()
    }
}

fn det3(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// The origin strictly inside the hull of four wrenches: the Cramer weights of
/// Σ λ_i w_i = 0 all share one strict sign.
fn force_closure(w: &[Wrench; 4]) -> bool {
    let d = [
        det3(w[1], w[2], w[3]),
        -det3(w[0], w[2], w[3]),
        det3(w[0], w[1], w[3]),
        -det3(w[0], w[1], w[2]),
    ];
    d.iter().all(|&x| x > 0.0) || d.iter().all(|&x| x < 0.0)
}

/// Eq. 23 at every vertex of `g`'s box and force closure at its centre.
fn check_box(p: &RegionProblem, g: &GraspRegions) {
    let c = &g.contacts;
    let scale = p
        .ranges()
        .iter()
        .fold(1.0f64, |m, r| m.max(r[0].abs()).max(r[1].abs()));
    let (dm, em) = (
        magnitude(&g.grasp.delta.coef),
        magnitude(&g.grasp.epsilon.coef),
    );
    for v in 0..(1usize << c.len()) {
        let mut tau: Vec<f64> = g.regions.iter().map(|r| r[0]).collect();
        for (q, &cc) in c.iter().enumerate() {
            tau[cc] = g.regions[cc][v >> q & 1];
        }
        let d = g.grasp.delta.eval(&tau);
        let e = g.grasp.epsilon.eval(&tau);
        let (td, te) = (1e-9 * dm * scale, 1e-9 * em * scale);
        match g.branch {
            Branch::DeltaPositive => assert!(d >= -td && e <= te, "{d} {e} {:?}", g.regions),
            Branch::DeltaNegative => assert!(d <= td && e >= -te, "{d} {e} {:?}", g.regions),
        }
    }
    let centre: Vec<f64> = g.regions.iter().map(|r| 0.5 * (r[0] + r[1])).collect();
    let w = g.grasp.wrenches.map(|i| {
        let q: Primitive = p.primitives()[i];
        q.wrench(centre[q.contact], 1.0)
    });
    assert!(
        force_closure(&w),
        "centre of {:?} is not force closure",
        g.regions
    );
}

fn magnitude(c: &[f64]) -> f64 {
    c.iter().fold(1.0f64, |m, x| m.max(x.abs()))
}

fn sorted_lengths(g: &GraspRegions, p: &RegionProblem) -> Vec<f64> {
    let mut l: Vec<f64> = g
        .contacts
        .iter()
        .filter(|&&c| p.ranges()[c][1] > p.ranges()[c][0])
        .map(|&c| g.regions[c][1] - g.regions[c][0])
        .collect();
    l.sort_by(f64::total_cmp);
    l
}

/// Brute force of stage one (max L of one branch), independent of both solvers: the LP
/// max t s.t. s_q ≥ a_q, s_q + t ≤ b_q (free contacts), t ≥ 0, and min over the box of ±δ, ∓ε
/// ≥ 0, has its optimum at a vertex; enumerate every choice of n tight constraints
/// (n = free contacts + 1), solve the n×n system, keep the feasible ones. `None`: infeasible.
fn oracle_stage_one(p: &RegionProblem, g: &Grasp, branch: Branch) -> Option<f64> {
    let contacts = g.contacts(p.primitives());
    let free: Vec<usize> = contacts
        .iter()
        .copied()
        .filter(|&c| p.ranges()[c][1] > p.ranges()[c][0])
        .collect();
    let n = free.len() + 1; // unknowns: s of each free contact, then t
    let (sd, se) = match branch {
        Branch::DeltaPositive => (1.0, -1.0),
        Branch::DeltaNegative => (-1.0, 1.0),
    };
    // Constraints as (row over the unknowns, rhs): row · x ≥ rhs.
    let mut cons: Vec<(Vec<f64>, f64)> = Vec::new();
    for (k, &c) in free.iter().enumerate() {
        let [a, b] = p.ranges()[c];
        let mut lo = vec![0.0; n];
        lo[k] = 1.0;
        cons.push((lo, a));
        let mut hi = vec![0.0; n];
        hi[k] = -1.0;
        hi[n - 1] = -1.0;
        cons.push((hi, -b));
    }
    let mut t0 = vec![0.0; n];
    t0[n - 1] = 1.0;
    cons.push((t0, 0.0));
    for (sign, f) in [(sd, &g.delta), (se, &g.epsilon)] {
        let mut row = vec![0.0; n];
        let mut rhs = -sign * f.constant;
        for &c in &contacts {
            let coef = sign * f.coef[c];
            match free.iter().position(|&x| x == c) {
                Some(k) => {
                    row[k] += coef;
                    row[n - 1] += coef.min(0.0);
                }
                None => rhs -= coef * p.ranges()[c][0],
            }
        }
        cons.push((row, rhs));
    }
    let mag = |r: &(Vec<f64>, f64), x: &[f64]| {
        r.0.iter().zip(x).map(|(a, b)| (a * b).abs()).sum::<f64>() + r.1.abs() + 1.0
    };
    let mut best: Option<f64> = None;
    let k = cons.len();
    for mask in 0u32..(1 << k) {
        if mask.count_ones() as usize != n {
            continue;
        }
        let rows: Vec<&(Vec<f64>, f64)> = (0..k)
            .filter(|i| mask >> i & 1 == 1)
            .map(|i| &cons[i])
            .collect();
        let Some(x) = gauss(&rows, n) else { continue };
        let ok = cons.iter().all(|r| {
            let v: f64 = r.0.iter().zip(&x).map(|(a, b)| a * b).sum();
            v - r.1 >= -1e-12 * mag(r, &x)
        });
        if ok {
            best = Some(best.map_or(x[n - 1], |b: f64| b.max(x[n - 1])));
        }
    }
    best
}

/// Gaussian elimination with partial pivoting; `None` when singular.
fn gauss(rows: &[&(Vec<f64>, f64)], n: usize) -> Option<Vec<f64>> {
    let mut a: Vec<Vec<f64>> = rows
        .iter()
        .map(|r| {
            let mut v = r.0.clone();
            v.push(r.1);
            v
        })
        .collect();
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        let scale = a.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
        if a[piv][col].abs() <= 1e-12 * scale.max(1e-300) || a[piv][col] == 0.0 {
            return None;
        }
        a.swap(col, piv);
        let pivot = a[col].clone();
        for (i, row) in a.iter_mut().enumerate() {
            if i != col {
                let f = row[col] / pivot[col];
                for (x, p) in row.iter_mut().zip(&pivot).skip(col) {
                    *x -= f * p;
                }
            }
        }
    }
    Some((0..n).map(|i| a[i][n] / a[i][i]).collect())
}

#[derive(Default)]
struct Stats {
    problems: usize,
    grasps: usize,
    with_box: usize,
    worst_l: f64,
    worst_lengths: f64,
    milp: usize,
    over12: usize,
    over9: usize,
    exact_shorter: usize,
    growth_differs: usize,
    oracle: usize,
    worst_oracle: f64,
    lp_off: usize,
    lp_traded: usize,
}

fn compare(p: &RegionProblem, grasps: &[Grasp], with_milp: bool, s: &mut Stats) {
    let size = p
        .ranges()
        .iter()
        .map(|r| r[1] - r[0])
        .fold(1e-300, f64::max);
    let tol = 1e-7 * size;
    s.problems += 1;
    for g in grasps {
        s.grasps += 1;
        let exact = solve_grasp_with(p, g, BoxSolver::Exact).unwrap();
        let lp = solve_grasp_with(p, g, BoxSolver::Lp).unwrap();
        // Stage one alone, both branches.
        for b in [Branch::DeltaPositive, Branch::DeltaNegative] {
            let e = max_min_box_with(p, g, b, BoxSolver::Exact).unwrap();
            let l = max_min_box_with(p, g, b, BoxSolver::Lp).unwrap();
            let (le, ll) = (e.map_or(-1.0, |x| x.0), l.map_or(-1.0, |x| x.0));
            // A branch the LP finds infeasible may be one the closed form reaches at L ≈ 0.
            assert!(
                (le.max(0.0) - ll.max(0.0)).abs() <= tol,
                "stage one {b:?}: exact {le} lp {ll}"
            );
            let o = oracle_stage_one(p, g, b).map_or(-1.0, |x| x);
            if o >= 0.0 || le >= 0.0 {
                let d = (le.max(0.0) - o.max(0.0)).abs() / size;
                s.worst_oracle = s.worst_oracle.max(d);
                assert!(d <= 1e-12, "stage one {b:?}: exact {le} oracle {o}");
                s.oracle += 1;
            }
        }
        match (&exact, &lp) {
            (Some(e), Some(l)) => {
                s.with_box += 1;
                check_box(p, e);
                let d = (e.min_length - l.min_length).abs() / size;
                s.worst_l = s.worst_l.max(d);
                // L itself is checked against the oracle above; the LP misses it beyond its
                // tolerance only on tiny edges (absolute tolerances). Count those.
                if d > 1e-7 {
                    s.lp_off += 1;
                }
                // Against the oracle of the branch kept (two branches within 1e-9 of each
                // other are ranked by their grown regions, the rule of `independent`).
                let o = oracle_stage_one(p, g, e.branch).unwrap_or(0.0);
                // The growth holds each level less 1e-12·(1 + level) (HELD_SLACK).
                assert!(
                    (e.min_length - o).abs() <= 1e-12 * size + 2e-12 * (1.0 + o),
                    "L {} oracle {o} stage one {:?}: exact {:?} lp {:?}",
                    e.min_length,
                    max_min_box_with(p, g, e.branch, BoxSolver::Exact)
                        .unwrap()
                        .map(|x| x.0),
                    sorted_lengths(e, p),
                    sorted_lengths(l, p)
                );
                if d > 1e-12 {
                    s.over12 += 1;
                }
                if d > 1e-9 {
                    s.over9 += 1;
                }
                if e.min_length < l.min_length - 1e-12 * size {
                    s.exact_shorter += 1;
                }
                // The growth after L: the LP relaxes each held level by 1e-9 (its tolerance),
                // which on nearly degenerate grasps lets another region grow by up to ~1e3
                // times that; the closed form holds levels to 1e-12. Count those grasps.
                let (a, b) = (sorted_lengths(e, p), sorted_lengths(l, p));
                let worst = a
                    .iter()
                    .zip(&b)
                    .map(|(x, y)| (x - y).abs() / size)
                    .fold(0.0, f64::max);
                s.worst_lengths = s.worst_lengths.max(worst);
                if worst > 1e-7 {
                    s.growth_differs += 1;
                }
                // Max-min fairness: where the LP's sorted levels beat the exact ones beyond the
                // growth's tolerance (REGION_GROWTH = 1e-7 of 1 + max |τ|), the LP bought it
                // with a shorter earlier region (its 1e-9 relaxation of the held levels).
                let growth = 2e-7
                    * (1.0
                        + p.ranges()
                            .iter()
                            .flatten()
                            .fold(0.0f64, |m, x| m.max(x.abs())));
                if let Some(i) = (0..a.len().min(b.len())).find(|&i| b[i] > a[i] + growth) {
                    assert!(
                        (0..i).any(|j| b[j] < a[j] - 1e-12 * size),
                        "exact levels {a:?} lexicographically below the LP's {b:?}"
                    );
                    s.lp_traded += 1;
                }
            }
            (None, None) => {}
            (e, l) => {
                // Only a box of L ≈ 0 (at the tolerance) may exist on one side only.
                let len = e.as_ref().or(l.as_ref()).map_or(0.0, |x| x.min_length);
                assert!(
                    len <= 1e-6 * size,
                    "one path has no box: exact {e:?} lp {l:?}"
                );
            }
        }
        if with_milp {
            s.milp += 1;
            let m = milp_max_min_length(p, g).unwrap().map_or(0.0, |x| x.0);
            let e = exact.as_ref().map_or(0.0, |x| x.min_length);
            assert!((m - e).abs() <= 1e-5 * size, "milp {m} exact {e}");
        }
    }
}

fn run(seed: u64, friction: bool, count: usize, milp_every: usize) -> Stats {
    let mut rng = Rng(seed);
    let mut s = Stats::default();
    let mut k = 0;
    while s.problems < count {
        let Some(p) = problem(&mut rng, friction) else {
            continue;
        };
        let grasps = decompose(p.primitives(), p.ranges().len()).unwrap();
        compare(&p, &grasps, k % milp_every == 0, &mut s);
        k += 1;
        // The whole solve agrees too: same grasps, same ranking keys.
        let (e, l) = (
            solve_with(&p, BoxSolver::Exact).unwrap(),
            solve_with(&p, BoxSolver::Lp).unwrap(),
        );
        let size = p
            .ranges()
            .iter()
            .map(|r| r[1] - r[0])
            .fold(1e-300, f64::max);
        let keep = |r: &grasp2d::regions::Regions| -> Vec<f64> {
            let mut v: Vec<f64> = r
                .grasps
                .iter()
                .map(|g| g.min_length)
                .filter(|&x| x > 1e-6 * size)
                .collect();
            v.sort_by(f64::total_cmp);
            v
        };
        let (ke, kl) = (keep(&e), keep(&l));
        assert_eq!(ke.len(), kl.len(), "{ke:?} {kl:?}");
        for (a, b) in ke.iter().zip(&kl) {
            assert!((a - b).abs() <= 1e-7 * size, "{ke:?} {kl:?}");
        }
    }
    s
}

/// Problems per test: thousands in a release build (the figures of docs/paper001.md,
/// `cargo test --release -p grasp2d --test regions_exact_vs_lp -- --nocapture`); fewer in the
/// debug build of `make test`, where the brute force and the MILP are slow.
const PROBLEMS: usize = if cfg!(debug_assertions) { 300 } else { 1500 };

#[test]
fn frictionless_exact_matches_lp_and_milp() {
    let s = run(0x5eed_00e1, false, PROBLEMS, 10);
    eprintln!(
        "frictionless: {} problems, {} grasps ({} with a box, {} against the MILP); worst |ΔL|/size {:.1e}, worst |Δlength|/size {:.1e} |ΔL| > 1e-12: {}, > 1e-9: {}, exact L below the LP's: {}, growth differs > 1e-7: {} (LP ahead by trading a shorter region: {}), LP's L off > 1e-7: {}; {} branches against the vertex oracle, worst {:.1e}",
        s.problems, s.grasps, s.with_box, s.milp, s.worst_l, s.worst_lengths, s.over12, s.over9, s.exact_shorter, s.growth_differs, s.lp_traded, s.lp_off, s.oracle, s.worst_oracle
    );
    assert!(s.lp_off * 100 <= s.with_box, "{}", s.lp_off);
    assert!(s.with_box > PROBLEMS / 3, "{}", s.with_box);
    assert!(s.growth_differs * 20 <= s.with_box, "{}", s.growth_differs);
}

#[test]
fn friction_exact_matches_lp_and_milp() {
    let s = run(0x5eed_00e2, true, PROBLEMS, 10);
    eprintln!(
        "friction: {} problems, {} grasps ({} with a box, {} against the MILP); worst |ΔL|/size {:.1e}, worst |Δlength|/size {:.1e} |ΔL| > 1e-12: {}, > 1e-9: {}, exact L below the LP's: {}, growth differs > 1e-7: {} (LP ahead by trading a shorter region: {}), LP's L off > 1e-7: {}; {} branches against the vertex oracle, worst {:.1e}",
        s.problems, s.grasps, s.with_box, s.milp, s.worst_l, s.worst_lengths, s.over12, s.over9, s.exact_shorter, s.growth_differs, s.lp_traded, s.lp_off, s.oracle, s.worst_oracle
    );
    assert!(s.lp_off * 100 <= s.with_box, "{}", s.lp_off);
    assert!(s.with_box > PROBLEMS / 3, "{}", s.with_box);
    assert!(s.growth_differs * 20 <= s.with_box, "{}", s.growth_differs);
}
