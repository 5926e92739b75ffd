//! Numerical edge cases of the fourth finger with defined answers: nearly parallel forces,
//! extreme λ and coordinates, tiny edges, the origin on a face. Every answer is finite and
//! no dense-search point beats it.

use grasp2d::fourth_finger::{quality_profile, solve, Problem, Solution};

fn check(p: &Problem) -> Solution {
    let s = solve(p).expect("valid input");
    for x in [s.quality, s.q_f] {
        assert!(x.is_finite() && x >= 0.0, "{p:?}: {s:?}");
    }
    if let Some(t) = s.tau_opt {
        assert!(
            t.is_finite() && t >= p.tau_range[0] && t <= p.tau_range[1],
            "{p:?}: {t}"
        );
        let d = s.face_distances.unwrap();
        assert!(d.iter().all(|x| x.is_finite()), "{p:?}: {d:?}");
    }
    for c in &s.candidates {
        assert!(c.tau.is_finite() && c.quality.is_finite(), "{p:?}: {c:?}");
    }
    let [lo, hi] = p.tau_range;
    let taus: Vec<f64> = (0..=2000)
        .map(|i| lo + (hi - lo) * i as f64 / 2000.0)
        .collect();
    let best = quality_profile(p, &taus)
        .unwrap()
        .into_iter()
        .fold(0.0, f64::max);
    let tol = 1e-9 * (1.0 + s.quality);
    assert!(
        best <= s.quality + tol,
        "{p:?}: dense {best} > {}",
        s.quality
    );
    assert_eq!(s.feasible, s.tau_opt.is_some());
    s
}

const CASE3: [(f64, f64); 3] = [(0.0, 0.2), (2.774, 1.0), (1.570, 0.4)];

#[test]
fn nearly_parallel_forces() {
    for eps in [0.0, 1e-15, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4] {
        // Two fingers on (nearly) one edge, as in the degenerate example.
        let p = Problem::new(
            [(1.570 + eps, -0.4), (4.112, -1.0), (1.570, 1.0)],
            4.957,
            [0.032, 1.204],
        );
        let s = check(&p);
        assert!(s.feasible, "eps {eps}");
        assert!(
            (s.quality - 0.122).abs() < 2e-3,
            "eps {eps}: Q {}",
            s.quality
        );
        // The fourth finger (nearly) on a known finger's edge.
        let p = Problem::new(CASE3, 2.774 + eps, [0.244, 1.637]);
        check(&p);
        // Antiparallel known fingers.
        let p = Problem::new(
            [(0.0, 0.3), (std::f64::consts::PI + eps, -0.2), (1.9, 0.5)],
            4.3,
            [-2.0, 2.0],
        );
        check(&p);
    }
}

#[test]
fn extreme_lambda_and_torques() {
    for lambda in [1e-6, 1e-3, 1.0, 1e3, 1e6] {
        let mut p = Problem::new(CASE3, 4.112, [-2.463, -0.160]);
        p.lambda = lambda;
        let s = check(&p);
        assert!(s.feasible, "λ = {lambda}");
    }
    // Coordinates of 1e6: torques of that size, with an edge of the same scale.
    let big = |t: f64| t * 1e6;
    let p = Problem::new(
        [(0.0, big(0.2)), (2.774, big(1.0)), (1.570, big(0.4))],
        4.112,
        [big(-2.463), big(-0.160)],
    );
    let s = check(&p);
    assert!(s.feasible);
}

#[test]
fn tiny_edges() {
    // An edge of length 1e-9 around the case-3 optimum, and one next to it.
    for lo in [-0.938, -0.5, -2.0] {
        let p = Problem::new(CASE3, 4.112, [lo, lo + 1e-9]);
        let s = check(&p);
        assert!(s.feasible, "edge at {lo}");
    }
}

#[test]
fn origin_on_the_fixed_face_gives_no_force_closure() {
    // ω3 chosen so that the origin lies in the plane of ω1, ω2, ω3: det[ω1 ω2 ω3] = 0.
    let (a1, t1, a2, t2, a3) = (0.0f64, 0.5f64, 2.0f64, -0.3f64, 4.0f64);
    // det = t1 sin(a3 − a2) + t2 sin(a1 − a3) + t3 sin(a2 − a1) = 0.
    let t3 = -(t1 * (a3 - a2).sin() + t2 * (a1 - a3).sin()) / (a2 - a1).sin();
    let p = Problem::new([(a1, t1), (a2, t2), (a3, t3)], 5.0, [-3.0, 3.0]);
    let s = check(&p);
    assert!(!s.feasible);
    assert_eq!(s.quality, 0.0);
}

#[test]
fn the_optimum_on_an_edge_end_and_the_end_on_the_range_boundary() {
    // Case 1: the optimum is the edge end −2.463.
    let p = Problem::new(
        [(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)],
        4.112,
        [-2.463, -0.160],
    );
    let s = check(&p);
    assert_eq!(s.tau_opt, Some(-2.463));
    // An edge that ends exactly on the R_fc4 end: still feasible inside, Q → 0 at the end.
    let hi = s.fc_range.unwrap()[1];
    let p = Problem::new(
        [(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)],
        4.112,
        [hi, hi + 1.0],
    );
    let s = check(&p);
    assert!(!s.feasible, "R4 touches the open R_fc4 only at its end");
}
