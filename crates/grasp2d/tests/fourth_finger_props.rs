//! Property tests of the fourth-finger solver against brute force (fixed seeds):
//! an independent tetrahedron quality, a dense search over the edge, and a scan of R_fc4.

use grasp2d::fourth_finger::fc_range::range_type_from_directions;
use grasp2d::fourth_finger::force_space::q_f;
use grasp2d::fourth_finger::{solve, Problem, RangeType, METHOD_PAPER};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::f64::consts::{PI, TAU};

/// Independent Q of four wrenches: barycentric coordinates by Gaussian elimination decide
/// whether the origin is strictly inside, then the smallest distance to the face planes.
// Gaussian elimination reads as the textbook with indices (two rows are in use at once).
#[allow(clippy::needless_range_loop)]
fn brute_quality(w: &[[f64; 3]; 4]) -> f64 {
    // Solve [ω1..ω4; 1 1 1 1] λ = (0, 0, 0, 1).
    let mut m = [[0.0f64; 5]; 4];
    for r in 0..3 {
        for c in 0..4 {
            m[r][c] = w[c][r];
        }
    }
    m[3] = [1.0, 1.0, 1.0, 1.0, 1.0];
    for col in 0..4 {
        let piv = (col..4)
            .max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))
            .unwrap();
        if m[piv][col].abs() < 1e-12 {
            return 0.0;
        }
        m.swap(col, piv);
        for r in 0..4 {
            if r != col {
                let f = m[r][col] / m[col][col];
                for c in col..5 {
                    m[r][c] -= f * m[col][c];
                }
            }
        }
    }
    let lambda: Vec<f64> = (0..4).map(|r| m[r][4] / m[r][r]).collect();
    if lambda.iter().any(|&l| l <= 1e-12) {
        return 0.0;
    }
    let mut q = f64::INFINITY;
    for skip in 0..4 {
        let p: Vec<[f64; 3]> = (0..4).filter(|&i| i != skip).map(|i| w[i]).collect();
        let u = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
        let v = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let nn = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        let d = (n[0] * p[0][0] + n[1] * p[0][1] + n[2] * p[0][2]).abs() / nn;
        q = q.min(d);
    }
    q
}

fn wrenches(p: &Problem, tau4: f64) -> [[f64; 3]; 4] {
    let w = |a: f64, t: f64| [a.cos(), a.sin(), p.lambda * t];
    [
        w(p.fingers[0].alpha, p.fingers[0].tau),
        w(p.fingers[1].alpha, p.fingers[1].tau),
        w(p.fingers[2].alpha, p.fingers[2].tau),
        w(p.alpha4, tau4),
    ]
}

/// How the directions are drawn: generic, or one of the degenerate configurations.
#[derive(Debug, Clone, Copy)]
enum Shape {
    Generic,
    TwoOnOneEdge,
    FourthOnKnownEdge,
    Antiparallel,
}

fn problems() -> impl Strategy<Value = Problem> {
    (
        prop_oneof![
            4 => Just(Shape::Generic),
            2 => Just(Shape::TwoOnOneEdge),
            2 => Just(Shape::FourthOnKnownEdge),
            1 => Just(Shape::Antiparallel),
        ],
        prop::array::uniform4(0.0..TAU),
        prop::array::uniform3(-2.0..2.0f64),
        -3.0..2.0f64,
        0.05..3.0f64,
        prop_oneof![3 => Just(1.0), 1 => 0.2..5.0f64],
    )
        .prop_map(|(shape, mut a, tau, lo, len, lambda)| {
            match shape {
                Shape::Generic => {}
                Shape::TwoOnOneEdge => a[2] = a[0],
                Shape::FourthOnKnownEdge => a[3] = a[1],
                Shape::Antiparallel => a[1] = (a[0] + PI).rem_euclid(TAU),
            }
            let mut p = Problem::new(
                [(a[0], tau[0]), (a[1], tau[1]), (a[2], tau[2])],
                a[3],
                [lo, lo + len],
            );
            p.lambda = lambda;
            p
        })
}

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
}

#[test]
fn optimum_beats_a_dense_search_and_matches_an_independent_quality() {
    let feasible = std::cell::Cell::new(0u32);
    runner(3000, 7)
        .run(&problems(), |p| {
            let s = solve(&p).unwrap();
            let [lo, hi] = p.tau_range;
            let n = 2000;
            let mut best_dense: f64 = 0.0;
            for i in 0..=n {
                let t = lo + (hi - lo) * i as f64 / n as f64;
                best_dense = best_dense.max(brute_quality(&wrenches(&p, t)));
            }
            if s.feasible {
                feasible.set(feasible.get() + 1);
                let t = s.tau_opt.unwrap();
                prop_assert!(
                    t >= lo && t <= hi,
                    "τ_opt {} off the edge {:?}",
                    t,
                    p.tau_range
                );
                let q = brute_quality(&wrenches(&p, t));
                prop_assert!(
                    (q - s.quality).abs() < 1e-9,
                    "reported Q {} vs independent {}",
                    s.quality,
                    q
                );
                prop_assert!(
                    best_dense <= s.quality + 1e-9,
                    "dense search finds {} > {}",
                    best_dense,
                    s.quality
                );
                let analytic = s
                    .candidates
                    .iter()
                    .filter(|c| {
                        !c.source.contains("section 3.3") && !c.source.starts_with("tie-break")
                    })
                    .count();
                prop_assert!(
                    analytic <= 4 || s.method != METHOD_PAPER,
                    "{} candidates",
                    analytic
                );
            } else {
                prop_assert!(
                    best_dense < 1e-9,
                    "infeasible but dense search finds Q = {}",
                    best_dense
                );
                prop_assert_eq!(s.quality, 0.0);
            }
            // Lemma 1.
            prop_assert!(s.quality <= s.q_f + 1e-12);
            let alphas = [
                p.fingers[0].alpha,
                p.fingers[1].alpha,
                p.fingers[2].alpha,
                p.alpha4,
            ];
            prop_assert!((s.q_f - q_f(&alphas)).abs() < 1e-15);
            Ok(())
        })
        .unwrap();
    let feasible = feasible.get();
    assert!(
        feasible > 300,
        "only {feasible} feasible cases: the generator is too narrow"
    );
}

#[test]
fn fc_range_matches_a_brute_force_scan() {
    runner(2000, 11)
        .run(&problems(), |p| {
            let s = solve(&p).unwrap();
            for i in 0..=400 {
                let t = -20.0 + 40.0 * i as f64 / 400.0;
                let fc = brute_quality(&wrenches(&p, t)) > 0.0;
                match s.fc_range {
                    None => prop_assert!(!fc, "empty R_fc4 but τ = {} is force closure", t),
                    Some([lo, hi]) => {
                        let near_end = (t - lo).abs() < 1e-6 || (t - hi).abs() < 1e-6;
                        if !near_end {
                            prop_assert_eq!(
                                fc,
                                lo < t && t < hi,
                                "τ = {} vs R_fc4 [{}, {}]",
                                t,
                                lo,
                                hi
                            );
                        }
                    }
                }
            }
            let alphas = [p.fingers[0].alpha, p.fingers[1].alpha, p.fingers[2].alpha];
            if s.fc_range.is_some() && !s.degenerate {
                // Proposition 2: the type follows from the directions alone (when it decides).
                if let Some(t) = range_type_from_directions(alphas, p.alpha4) {
                    prop_assert_eq!(t, s.fc_range_type);
                }
            }
            if s.fc_range.is_none() {
                prop_assert_eq!(s.fc_range_type, RangeType::Empty);
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn optimum_on_the_open_interval_is_where_q_peaks() {
    // With a long edge the optimum is rarely an edge end: exercises the interior candidates.
    runner(1500, 23)
        .run(&problems(), |mut p| {
            p.tau_range = [-6.0, 6.0];
            let s = solve(&p).unwrap();
            if let Some(t) = s.tau_opt {
                for d in [-1e-3, 1e-3] {
                    let u = (t + d).clamp(-6.0, 6.0);
                    let q = brute_quality(&wrenches(&p, u));
                    prop_assert!(
                        q <= s.quality + 1e-9,
                        "Q({}) = {} > Q({}) = {}",
                        u,
                        q,
                        t,
                        s.quality
                    );
                }
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn margin_keeps_the_contact_off_the_vertices() {
    runner(500, 31)
        .run(&problems(), |mut p| {
            let len = p.tau_range[1] - p.tau_range[0];
            p.margin = 0.1 * len;
            let s = solve(&p).unwrap();
            if let Some(t) = s.tau_opt {
                prop_assert!(t >= p.tau_range[0] + p.margin - 1e-12);
                prop_assert!(t <= p.tau_range[1] - p.margin + 1e-12);
            }
            Ok(())
        })
        .unwrap();
}

/// `solve_brief` (the batch's entry) is `solve` without the lists, bit for bit, on random,
/// degenerate (parallel) and antiparallel problems.
#[test]
fn brief_answers_are_the_full_answers() {
    let mut seed = 0x5eed_b41e_f00d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut feasible = 0;
    for case in 0..20_000 {
        let mut a: [f64; 4] = std::array::from_fn(|_| next() * TAU);
        match case % 4 {
            1 => a[3] = a[case % 3],
            2 => a[(case / 4) % 3] = a[3] + PI,
            _ => {}
        }
        let t: [f64; 3] = std::array::from_fn(|_| next() * 4.0 - 2.0);
        let lo = next() * 5.5 - 3.0;
        let p = Problem::new(
            [(a[0], t[0]), (a[1], t[1]), (a[2], t[2])],
            a[3],
            [lo, lo + 0.05 + next() * 3.0],
        );
        let full = solve(&p).unwrap();
        let brief = grasp2d::fourth_finger::solve_brief(&p).unwrap();
        assert!(brief.internal_bounds.is_empty() && brief.candidates.is_empty());
        let bits = |s: &grasp2d::fourth_finger::Solution| {
            (
                s.feasible,
                s.tau_opt.map(f64::to_bits),
                s.quality.to_bits(),
                s.case,
                s.degenerate,
                s.fc_range.map(|r| r.map(f64::to_bits)),
                s.fc_range_type,
                s.q_f.to_bits(),
                s.face_distances.map(|d| d.map(f64::to_bits)),
                s.method,
                s.uncertain,
            )
        };
        assert_eq!(bits(&brief), bits(&full), "{p:?}");
        feasible += usize::from(full.feasible);
    }
    assert!(feasible > 2000, "{feasible}");
}
