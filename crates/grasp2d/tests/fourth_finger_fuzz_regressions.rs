//! Fourth-finger answers the `fourth_finger` fuzz target found wrong, each checked against a
//! dense search of Q over the edge (Q from `tetrahedron_quality`, independent of the solver).

use grasp2d::fourth_finger::{solve, Problem, Solution, METHOD_FALLBACK};
use grasp2d::geometry::wrench::wrench;
use grasp2d::metrics::quality::tetrahedron_quality;

fn dense_best(p: &Problem) -> (f64, f64) {
    let [lo, hi] = p.tau_range;
    let q = |t: f64| {
        let w = [
            wrench(p.fingers[0].alpha, p.fingers[0].tau, p.lambda),
            wrench(p.fingers[1].alpha, p.fingers[1].tau, p.lambda),
            wrench(p.fingers[2].alpha, p.fingers[2].tau, p.lambda),
            wrench(p.alpha4, t, p.lambda),
        ];
        tetrahedron_quality(&w)
    };
    (0..=20_000)
        .map(|i| lo + (hi - lo) * i as f64 / 20_000.0)
        .map(|t| (q(t), t))
        .fold((0.0, lo), |best, x| if x.0 > best.0 { x } else { best })
}

/// Solve `p` and check its Q against the dense search's best (to 1e-9 relative).
fn assert_reaches_dense_best(p: &Problem) -> Solution {
    let s = solve(p).unwrap();
    let (best_q, best_tau) = dense_best(p);
    assert!(
        s.quality >= best_q * (1.0 - 1e-9),
        "Q {} at {:?}, dense search {} at {}",
        s.quality,
        s.tau_opt,
        best_q,
        best_tau
    );
    s
}

/// Two forces antiparallel (α = 0 and π) and a third 4.8e-5 rad from the second, λ = 2.7e-5:
/// the paper's case-4 candidate lies off the edge and its nearest end was taken, but Q rises
/// towards the far end (Q = 1.714e-8 there against 1.599e-8).
#[test]
fn nearly_antiparallel_forces_take_the_better_end() {
    let mut p = Problem::new(
        [
            (0.0, -1.9987182421606775),
            (std::f64::consts::PI, -1.99316395819028),
            (3.141640591220885, 2.0),
        ],
        2.248754274508235,
        [-0.2463002828596439, 1.1438718846717282],
    );
    p.lambda = 2.6891669276312848e-5;
    let s = assert_reaches_dense_best(&p);
    assert_eq!(s.method, METHOD_FALLBACK);
    assert!((s.tau_opt.unwrap() - 1.1438718846717282).abs() < 1e-12);
}

/// The same family, found next (CI's fuzz run, from the seed above): the answer was a point
/// with Q 0.06 % below the edge's best. Q is flat there (the fixed face caps it); the answer
/// must reach the dense search's best.
#[test]
fn antiparallel_forces_reach_the_best_q_on_the_edge() {
    let mut p = Problem::new(
        [
            (0.0, -1.6696116578927291),
            (std::f64::consts::PI, -0.24997329671168078),
            (3.141640591220885, 1.9873655298695354),
        ],
        2.248754274508235,
        [-1.5543525955194788, 2.816576275854434],
    );
    p.lambda = 7.632347255454764e-5;
    assert_reaches_dense_best(&p);
}
