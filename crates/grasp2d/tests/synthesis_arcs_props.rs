//! The hierarchical search over arcs (issue 20) against the multiset search it replaced and
//! against grasps sampled here with this file's own Q (`brute::q_indep`): the same certified
//! answers on small outlines, bounds above every sampled grasp on long ones, regular polygons
//! certified, and the limits (time, cancellation, reachable pieces) kept in the front stage.
//! The brute-force property tests of synthesis_props.rs, synthesis_friction_props.rs and
//! synthesis_reach_props.rs run the hierarchical search too (it is `synthesize`).

use grasp2d::synthesis::search::synthesize_by_multisets;
use grasp2d::synthesis::{synthesize, synthesize_cancellable, Rules, Synthesis};
use grasp2d::{Error, Polygon};
use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;

mod brute;
use brute::{next, q_indep, random_star, V3};

/// Both answers certified (each Q within the tolerance of its own bound), each bound above
/// the other's Q, so each Q is within the tolerance of the other.
fn agree(new: &Synthesis, old: &Synthesis, tol: f64, what: &str) {
    assert!(new.certified && old.certified, "{what}: not certified");
    assert!(
        new.upper_bound >= old.quality,
        "{what}: bound below the old Q"
    );
    assert!(
        old.upper_bound >= new.quality,
        "{what}: old bound below the new Q"
    );
    assert!(
        new.quality >= (1.0 - tol) * old.quality,
        "{what}: Q {} below the old Q {}",
        new.quality,
        old.quality
    );
    assert!(old.quality >= (1.0 - tol) * new.quality, "{what}");
}

#[test]
fn same_answers_as_the_multiset_search() {
    let mut s = 0x20_a5c5_u64;
    let rule_sets = [
        Rules::default(),
        Rules {
            margin: 0.02,
            lambda: 0.5,
            ..Rules::default()
        },
        Rules {
            mu: 0.3,
            fingers: 2,
            ..Rules::default()
        },
        Rules {
            mu: 0.4,
            fingers: 3,
            margin: 0.01,
            ..Rules::default()
        },
        Rules {
            mu: 0.25,
            fingers: 4,
            ..Rules::default()
        },
    ];
    let mut outlines: Vec<Polygon> = (0..8)
        .map(|i| Polygon::new(random_star(&mut s, 5 + i), None).unwrap())
        .collect();
    // With a hole: its edges are searched as well (fingers inside the hole).
    outlines.push(
        Polygon::with_holes(
            vec![[0.0, 0.0], [6.0, 0.0], [6.0, 4.0], [0.0, 4.0]],
            vec![vec![[2.0, 1.0], [4.0, 1.0], [3.0, 2.5]]],
            None,
        )
        .unwrap(),
    );
    for (i, p) in outlines.iter().enumerate() {
        for (j, r) in rule_sets.iter().enumerate() {
            let rules = Rules {
                tolerance: 1e-4,
                ..r.clone()
            };
            let new = synthesize(p, &rules).unwrap();
            let old = synthesize_by_multisets(p, &rules).unwrap();
            agree(&new, &old, 1e-4, &format!("outline {i}, rules {j}"));
            assert_eq!(new.stats.edge_sets, old.stats.edge_sets);
        }
    }
}

/// The wrench of a frictionless contact at parameter t of edge (a, b) of a counter-clockwise
/// ring about `c`, computed here.
fn wrench(a: [f64; 2], b: [f64; 2], t: f64, c: [f64; 2]) -> V3 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l = d[0].hypot(d[1]);
    let n = [-d[1] / l, d[0] / l];
    let p = [a[0] + t * d[0] - c[0], a[1] + t * d[1] - c[1]];
    [n[0], n[1], p[0] * n[1] - p[1] * n[0]]
}

fn star(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let r = if k % 2 == 0 { 1.0 } else { 0.55 };
            let a = 2.0 * PI * k as f64 / n as f64;
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

fn blob(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|k| {
            let a = 2.0 * PI * k as f64 / n as f64;
            let r = 1.0 + 0.25 * (3.0 * a).sin() + 0.15 * (5.0 * a + 1.0).cos();
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// Long outlines are accepted and answered (a time limit keeps the debug build quick); the
/// bound is above Q of 3 000 random four-finger grasps, and the answer's Q is its own.
#[test]
fn long_outlines_are_answered_with_honest_bounds() {
    let mut s = 0x20_b10b_u64;
    for (name, v) in [("star", star(1000)), ("blob", blob(1200))] {
        let c = [0.0, 0.0];
        let p = Polygon::new(v.clone(), Some(c)).unwrap();
        let rules = Rules {
            time_limit: Some(3.0),
            ..Rules::default()
        };
        let a = synthesize(&p, &rules).unwrap();
        assert!(a.quality > 0.0 && a.upper_bound >= a.quality, "{name}");
        let n = v.len();
        assert_eq!(
            a.stats.edge_sets,
            n * (n + 1) * (n + 2) * (n + 3) / 24,
            "{name}"
        );
        let best = a.best.as_ref().unwrap();
        let w: [V3; 4] = std::array::from_fn(|i| {
            let e = best.contacts[i].edge;
            wrench(v[e], v[(e + 1) % v.len()], best.contacts[i].t, c)
        });
        assert!(
            (q_indep(&w) - a.quality).abs() < 1e-9,
            "{name}: Q is its own"
        );
        for _ in 0..3000 {
            let w: [V3; 4] = std::array::from_fn(|_| {
                let e = ((next(&mut s) * n as f64) as usize).min(n - 1);
                wrench(v[e], v[(e + 1) % n], next(&mut s), c)
            });
            assert!(
                q_indep(&w) <= a.upper_bound,
                "{name}: a grasp above the bound"
            );
        }
    }
}

/// Regular 64-, 256- and 1024-gons certify at the tolerance (ties of symmetric shapes), at
/// or above the grasp written here: four edges 90° apart, fingers at alternate ends.
#[test]
fn regular_polygons_certify() {
    for n in [64usize, 256, 1024] {
        let v: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                let a = 2.0 * PI * k as f64 / n as f64;
                [a.cos(), a.sin()]
            })
            .collect();
        let c = [0.0, 0.0];
        let p = Polygon::new(v.clone(), Some(c)).unwrap();
        let a = synthesize(&p, &Rules::default()).unwrap();
        assert!(a.certified, "{n}-gon: not certified");
        let w: [V3; 4] = std::array::from_fn(|i| {
            let e = i * n / 4;
            wrench(v[e], v[(e + 1) % n], (i % 2) as f64, c)
        });
        let mine = q_indep(&w);
        assert!(mine > 0.0);
        assert!(a.upper_bound >= mine, "{n}-gon: bound below a grasp");
        assert!(a.quality >= (1.0 - 1e-3) * mine, "{n}-gon: Q below a grasp");
    }
}

/// The time limit and cancellation act in the front stage (before any edge set of most of
/// the outline is formed): an honest, uncertified answer; `Interrupted`.
#[test]
fn limits_hold_in_the_front_stage() {
    let p = Polygon::new(star(3000), None).unwrap();
    let rules = Rules {
        mu: 0.3,
        fingers: 3,
        time_limit: Some(0.02),
        ..Rules::default()
    };
    let a = synthesize(&p, &rules).unwrap();
    assert!(a.timed_out && !a.certified);
    assert!(a.upper_bound >= a.quality);
    assert!(a.stats.unexplored > 0);
    assert_eq!(
        a.stats.edge_sets,
        a.stats.solved + a.stats.unexplored + a.stats.pruned_by_bound
    );
    let stop = AtomicBool::new(true);
    let r = synthesize_cancellable(&p, &Rules::default(), &stop);
    assert!(matches!(r, Err(Error::Interrupted)), "{r:?}");
}

/// `reachable_only` on an outline of more than 100 reachable pieces (a C with every edge cut
/// in 20): every contact reachable, the bound above the answer.
#[test]
fn reachable_pieces_beyond_the_old_wall() {
    let c = brute::c_shape();
    let mut v = Vec::new();
    for i in 0..c.len() {
        let (a, b) = (c[i], c[(i + 1) % c.len()]);
        // Outward bumps at alternate points (the ring is counter-clockwise): serrated
        // edges, no collinear vertices.
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l = dx.hypot(dy);
        for k in 0..20 {
            let t = k as f64 / 20.0;
            let h = 0.002 * (k % 2) as f64;
            v.push([a[0] + t * dx + h * dy / l, a[1] + t * dy - h * dx / l]);
        }
    }
    let p = Polygon::new(v, None).unwrap();
    let rules = Rules {
        reachable_only: true,
        margin: 0.01,
        time_limit: Some(3.0),
        ..Rules::default()
    };
    let a = synthesize(&p, &rules).unwrap();
    assert!(a.quality > 0.0 && a.upper_bound >= a.quality);
    assert!(a.best.unwrap().contacts.iter().all(|c| c.reachable));
    assert!(synthesize_by_multisets(&p, &rules).is_err());
}
