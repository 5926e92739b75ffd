//! Properties of the independent regions (paper 001, section 3.4), on random problems with fixed
//! seeds: every returned box is force-closure (checked by the cofactor test and the LP test,
//! independent of δ/ε), and no single non-redundant grasp admits a box with a larger minimum
//! length (checked with the paper's big-M MILP, eq. 24–29, which enumerates the box vertices and
//! shares no code path with the shipped two-LP formulation beyond the δ/ε rows).

use grasp2d::geometry::contact::{Convention, Primitive};
use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::closure::{closure_lp, cofactor_sign};
use grasp2d::regions::decomposition::decompose;
use grasp2d::regions::{milp_max_min_length, solve, GraspRegions, RegionProblem};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::f64::consts::TAU;

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

fn wrenches_at(p: &RegionProblem, g: &GraspRegions, tau_n: &[f64]) -> [Wrench; 4] {
    g.grasp.wrenches.map(|w| {
        let q: Primitive = p.primitives()[w];
        q.wrench(tau_n[q.contact], 1.0)
    })
}

/// The whole check of one problem; `rng` drives the interior sample points.
fn check_problem(p: &RegionProblem, seed: u64) -> Result<(), TestCaseError> {
    let mut s = seed | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let r = solve(p).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let all = decompose(p.primitives(), p.ranges().len()).unwrap();
    prop_assert!(r.grasps.len() <= all.len());
    prop_assert!(r
        .grasps
        .windows(2)
        .all(|w| w[0].min_length >= w[1].min_length));
    prop_assert_eq!(r.best.as_ref(), r.grasps.first());
    prop_assert_eq!(r.best.is_none(), r.reason.is_some());
    for g in &r.grasps {
        // Regions lie in their edges; contacts not involved keep the whole edge.
        for (c, (reg, edge)) in g.regions.iter().zip(p.ranges()).enumerate() {
            prop_assert!(reg[0] >= edge[0] - 1e-9 && reg[1] <= edge[1] + 1e-9 && reg[0] <= reg[1]);
            if !g.contacts.contains(&c) {
                prop_assert_eq!(reg, edge);
            }
        }
        let shortest = g
            .contacts
            .iter()
            .map(|&c| g.regions[c][1] - g.regions[c][0])
            .fold(f64::INFINITY, f64::min);
        prop_assert!((shortest - g.min_length).abs() < 1e-9 && g.min_length > 0.0);
        // The box shrunk slightly: every vertex and random interior points are force-closure.
        let shrunk: Vec<[f64; 2]> = g
            .regions
            .iter()
            .map(|r| {
                let d = 1e-3 * (r[1] - r[0]);
                [r[0] + d, r[1] - d]
            })
            .collect();
        let m = g.contacts.len();
        for v in 0..(1usize << m) {
            let mut tau: Vec<f64> = shrunk.iter().map(|r| r[0]).collect();
            for (q, &c) in g.contacts.iter().enumerate() {
                tau[c] = shrunk[c][v >> q & 1];
            }
            let w = wrenches_at(p, g, &tau);
            prop_assert!(
                cofactor_sign(&w) != 0,
                "vertex {} of {:?}: {:?}",
                v,
                g.labels,
                g.regions
            );
            prop_assert!(
                closure_lp(&w).unwrap().force_closure,
                "LP at vertex {} of {:?}",
                v,
                g.labels
            );
        }
        for _ in 0..10 {
            let tau: Vec<f64> = shrunk
                .iter()
                .map(|r| r[0] + next() * (r[1] - r[0]))
                .collect();
            prop_assert!(cofactor_sign(&wrenches_at(p, g, &tau)) != 0);
        }
        // Growth (lexicographic max-min): no region can be lengthened at either end with the
        // others (shrunk by a hair) kept, unless it already is its whole edge there.
        let eta = |r: [f64; 2]| 1e-3 * (r[1] - r[0]) + 1e-6;
        for (q, &c) in g.contacts.iter().enumerate() {
            let reg = g.regions[c];
            let edge = p.ranges()[c];
            for end in 0..2 {
                let room = if end == 0 {
                    reg[0] - edge[0]
                } else {
                    edge[1] - reg[1]
                };
                if room <= eta(reg) {
                    continue;
                }
                let mut b: Vec<[f64; 2]> = g
                    .regions
                    .iter()
                    .map(|r| {
                        let d = 1e-9 * (r[1] - r[0]);
                        [r[0] + d, r[1] - d]
                    })
                    .collect();
                b[c] = reg;
                b[c][end] += if end == 0 { -eta(reg) } else { eta(reg) };
                let all_fc = (0..(1usize << m)).all(|v| {
                    let mut tau: Vec<f64> = b.iter().map(|r| r[0]).collect();
                    for (qq, &cc) in g.contacts.iter().enumerate() {
                        tau[cc] = b[cc][v >> qq & 1];
                    }
                    cofactor_sign(&wrenches_at(p, g, &tau)) != 0
                });
                prop_assert!(
                    !all_fc,
                    "{:?}: region {} of {:?} can grow at end {}",
                    g.labels,
                    q,
                    g.regions,
                    end
                );
            }
        }
        // Optimality of L for this grasp, by the independent big-M MILP.
        let milp = milp_max_min_length(p, &g.grasp)
            .unwrap()
            .map_or(0.0, |x| x.0);
        prop_assert!(
            milp <= g.min_length + 1e-5,
            "{:?}: MILP {} > {}",
            g.labels,
            milp,
            g.min_length
        );
        prop_assert!(
            milp >= g.min_length - 1e-5,
            "{:?}: MILP {} < {}",
            g.labels,
            milp,
            g.min_length
        );
    }
    // Grasps without a box: the MILP finds none either (or only a degenerate one).
    for g in &all {
        if r.grasps.iter().any(|x| x.grasp.wrenches == g.wrenches) {
            continue;
        }
        let milp = milp_max_min_length(p, g).unwrap().map_or(0.0, |x| x.0);
        prop_assert!(
            milp <= 1e-6,
            "grasp {:?} dropped but the MILP finds L = {}",
            g.wrenches,
            milp
        );
    }
    Ok(())
}

fn frictionless_problem() -> impl Strategy<Value = RegionProblem> {
    prop::collection::vec((0.0..TAU, -2.0..1.0f64, 0.2..2.5f64), 4..=8).prop_map(|cs| {
        let c: Vec<(f64, [f64; 2])> = cs.iter().map(|&(t, lo, len)| (t, [lo, lo + len])).collect();
        RegionProblem::frictionless(&c).unwrap()
    })
}

fn friction_problem() -> impl Strategy<Value = RegionProblem> {
    (
        prop::collection::vec((0.0..TAU, -2.0..1.0f64, 0.2..2.5f64, -0.6..0.6f64), 2..=5),
        0.1..0.8f64,
        any::<bool>(),
    )
        .prop_map(|(cs, mu, exact)| {
            let c: Vec<(f64, [f64; 2], f64)> = cs
                .iter()
                .map(|&(t, lo, len, tt)| (t, [lo, lo + len], tt))
                .collect();
            let conv = if exact {
                Convention::Exact
            } else {
                Convention::Paper
            };
            RegionProblem::with_friction(&c, mu, conv).unwrap()
        })
}

proptest! {
    #![proptest_config(config(14, 0x5eed_0001))]
    #[test]
    fn frictionless_boxes_are_force_closure_and_optimal(p in frictionless_problem(), seed in any::<u64>()) {
        check_problem(&p, seed)?;
    }
}

proptest! {
    #![proptest_config(config(14, 0x5eed_0002))]
    #[test]
    fn friction_boxes_are_force_closure_and_optimal(p in friction_problem(), seed in any::<u64>()) {
        check_problem(&p, seed)?;
    }
}

proptest! {
    #![proptest_config(config(40, 0x5eed_0003))]
    /// Extreme but finite input never panics: an answer or an error.
    #[test]
    fn extreme_input_never_panics(
        cs in prop::collection::vec((-1e6..1e6f64, -1e9..1e9f64, 0.0..1e9f64, -1e6..1e6f64), 1..=6),
        mu in prop_oneof![Just(0.0), 0.0..1e3f64],
    ) {
        let c: Vec<(f64, [f64; 2], f64)> = cs.iter().map(|&(t, lo, len, tt)| (t, [lo, lo + len], tt)).collect();
        let p = if mu == 0.0 {
            RegionProblem::frictionless(&c.iter().map(|x| (x.0, x.1)).collect::<Vec<_>>())
        } else {
            RegionProblem::with_friction(&c, mu, Convention::Paper)
        };
        if let Ok(p) = p {
            let _ = solve(&p);
        }
    }
}
