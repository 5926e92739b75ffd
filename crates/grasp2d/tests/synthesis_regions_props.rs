//! `"objective": "regions"` (grasp2d::synthesis::best_regions) against an exhaustive
//! enumeration written here: every multiset of `fingers` edges of the polygon solved by the
//! regions solve, its L the best grasp's; the search's L must equal the exhaustive maximum
//! (and its top k the k largest), although it prunes by its bound (docs/synthesis.md). Small
//! polygons (quadrilaterals to 8 edges, convex and star-shaped, random with fixed seeds),
//! frictionless and with friction, with and without margin; the degenerate cases.

mod brute;
mod common;

use common::Rng;
use grasp2d::geometry::contact::{edge_primitives, Convention};
use grasp2d::regions::reachable::solve_reachable;
use grasp2d::regions::{solve, RegionProblem};
use grasp2d::synthesis::progress::Progress;
use grasp2d::synthesis::{best_regions, best_regions_observed, RegionRules};
use grasp2d::Polygon;
use std::f64::consts::TAU;

/// Every L of every edge multiset, by brute force over the regions solve (0 for no grasp;
/// a multiset with an edge too short for the margin is skipped).
fn exhaustive(poly: &Polygon, rules: &RegionRules) -> Vec<(f64, Vec<usize>)> {
    let edges = poly.edges();
    let n = edges.len();
    let k = rules.fingers;
    let mut out = Vec::new();
    let mut idx = vec![0usize; k];
    loop {
        let e: Vec<_> = idx.iter().map(|&i| edges[i]).collect();
        let mut prims = Vec::new();
        for (c, edge) in e.iter().enumerate() {
            prims.extend(
                edge_primitives(c, edge, poly.center_of_mass(), rules.mu, Convention::Exact)
                    .unwrap(),
            );
        }
        let l = if rules.reachable_only {
            let (r, _) =
                solve_reachable(poly, &e, prims, rules.margin, &grasp2d::cancel::NEVER).unwrap();
            r.best.map_or(0.0, |b| b.min_length)
        } else {
            let ranges: Vec<[f64; 2]> = e.iter().map(|x| x.tau_range()).collect();
            if ranges.iter().all(|r| r[1] - r[0] > 2.0 * rules.margin) {
                let p = RegionProblem::new(ranges, prims)
                    .unwrap()
                    .with_margin(rules.margin)
                    .unwrap();
                solve(&p).unwrap().best.map_or(0.0, |b| b.min_length)
            } else {
                0.0
            }
        };
        out.push((l, idx.clone()));
        // Next multiset (non-decreasing indices).
        let Some(p) = (0..k).rev().find(|&p| idx[p] + 1 < n) else {
            break;
        };
        let v = idx[p] + 1;
        for x in &mut idx[p..] {
            *x = v;
        }
    }
    out.sort_by(|a, b| b.0.total_cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
    out
}

fn check(poly: &Polygon, rules: &RegionRules, name: &str) -> usize {
    let a = best_regions(poly, rules).unwrap();
    let all = exhaustive(poly, rules);
    let want: Vec<f64> = all
        .iter()
        .map(|x| x.0)
        .filter(|&l| l > 0.0)
        .take(rules.top)
        .collect();
    let got: Vec<f64> = a.choices.iter().map(|c| c.min_length()).collect();
    assert_eq!(got.len(), want.len(), "{name}: {got:?} vs {want:?}");
    for (g, w) in got.iter().zip(&want) {
        assert!(
            (g - w).abs() <= 1e-12 * (1.0 + w),
            "{name}: {got:?} vs {want:?}"
        );
    }
    // Each answer's regions are those of its own edges.
    for c in &a.choices {
        let hit = all.iter().find(|x| x.1 == c.edges).unwrap();
        assert!(
            (hit.0 - c.min_length()).abs() <= 1e-12 * (1.0 + hit.0),
            "{name}"
        );
        assert_eq!(c.edges.len(), rules.fingers);
    }
    assert_eq!(a.reason.is_some(), a.choices.is_empty(), "{name}");
    // Edges without room (or unreachable) are not searched: fewer sets, never more.
    assert!(a.stats.edge_sets <= all.len(), "{name}");
    a.stats.solved
}

/// A star-shaped polygon of `n` vertices at random radii around the origin.
fn star(rng: &mut Rng, n: usize) -> Polygon {
    let mut angles: Vec<f64> = (0..n)
        .map(|k| TAU * (k as f64 + rng.range(0.1, 0.9)) / n as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    let pts = angles
        .iter()
        .map(|&a| {
            let r = rng.range(0.5, 1.5);
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    Polygon::new(pts, None).unwrap()
}

#[test]
fn search_equals_the_exhaustive_maximum() {
    let mut rng = Rng(0x0bad_5eed_2026);
    let fixed = [
        (
            "square",
            vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        ),
        (
            "rectangle",
            vec![[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [0.0, 1.0]],
        ),
        (
            "trapezoid",
            vec![[0.0, 0.0], [4.0, 0.0], [3.0, 1.5], [1.0, 1.5]],
        ),
        (
            "kite",
            vec![[0.0, 0.0], [2.0, -1.0], [4.0, 0.0], [2.0, 2.5]],
        ),
        (
            "L",
            vec![
                [0.0, 0.0],
                [3.0, 0.0],
                [3.0, 1.0],
                [1.0, 1.0],
                [1.0, 2.5],
                [0.0, 2.5],
            ],
        ),
    ];
    let mut polys: Vec<(String, Polygon)> = fixed
        .into_iter()
        .map(|(n, p)| (n.to_string(), Polygon::new(p, None).unwrap()))
        .collect();
    for i in 0..8 {
        let n = 4 + i % 5;
        polys.push((format!("star {i} ({n} edges)"), star(&mut rng, n)));
    }
    let (mut solved, mut sets) = (0, 0);
    for (name, poly) in &polys {
        for (fingers, mu, margin, top) in [
            (4, 0.0, 0.0, 1),
            (4, 0.0, 0.05, 3),
            (3, 0.4, 0.0, 2),
            (2, 0.6, 0.02, 1),
        ] {
            let rules = RegionRules {
                fingers,
                mu,
                margin,
                top,
                ..RegionRules::default()
            };
            solved += check(poly, &rules, &format!("{name} {rules:?}"));
            sets += best_regions(poly, &rules).unwrap().stats.edge_sets;
        }
    }
    // The bound prunes: fewer regions problems solved than edge sets.
    assert!(solved < sets, "{solved} of {sets}");
    eprintln!("solved {solved} of {sets} edge sets");
}

#[test]
fn reachable_only_on_a_c() {
    let c = Polygon::new(brute::c_shape(), None).unwrap();
    for (mu, fingers) in [(0.0, 4), (0.5, 2)] {
        let rules = RegionRules {
            fingers,
            mu,
            margin: 0.05,
            reachable_only: true,
            top: 2,
            time_limit: None,
        };
        check(&c, &rules, &format!("C {rules:?}"));
        let a = best_regions(&c, &rules).unwrap();
        assert!(a.choices[0].reachable_ranges.is_some());
        // The cavity's floor and ceiling (edges 2 and 4 face each other) are not reachable.
        assert!(
            !a.choices[0].edges.contains(&2) && !a.choices[0].edges.contains(&4),
            "{:?}",
            a.choices[0].edges
        );
    }
}

#[test]
fn degenerate_cases_are_answers() {
    let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None).unwrap();
    // Three frictionless fingers: never force closure.
    let a = best_regions(
        &square,
        &RegionRules {
            fingers: 3,
            ..RegionRules::default()
        },
    )
    .unwrap();
    assert!(a.choices.is_empty() && a.min_length() == 0.0);
    assert!(a.reason.unwrap().contains("frictionless"));
    // A margin that leaves no room.
    let a = best_regions(
        &square,
        &RegionRules {
            margin: 0.5,
            ..RegionRules::default()
        },
    )
    .unwrap();
    assert!(a.choices.is_empty() && a.reason.unwrap().contains("room"));
    // Too many edges to search: an error naming the polygon.
    let many: Vec<[f64; 2]> = (0..40)
        .map(|k| {
            let a = TAU * k as f64 / 40.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let e = best_regions(&Polygon::new(many, None).unwrap(), &RegionRules::default()).unwrap_err();
    assert!(e.to_string().starts_with("polygon"), "{e}");
    // Bad rules name their field.
    for (rules, field) in [
        (
            RegionRules {
                fingers: 5,
                ..RegionRules::default()
            },
            "fingers",
        ),
        (
            RegionRules {
                mu: -1.0,
                ..RegionRules::default()
            },
            "mu",
        ),
        (
            RegionRules {
                margin: f64::NAN,
                ..RegionRules::default()
            },
            "margin",
        ),
        (
            RegionRules {
                top: 0,
                ..RegionRules::default()
            },
            "top",
        ),
    ] {
        let e = best_regions(&square, &rules).unwrap_err();
        assert!(e.to_string().starts_with(field), "{e}");
    }
}

/// A time limit stops the search between edge sets: the answer is the best found so far, its
/// upper bound is at least the exhaustive L, `certified` is false, the counts add up, and the
/// progress record ends with the answer's values. Without one the bound is the L found.
#[test]
fn time_limit_gives_an_honest_answer() {
    let mut rng = Rng(0x7157);
    let v: Vec<[f64; 2]> = (0..12)
        .map(|k| {
            let a = TAU * k as f64 / 12.0;
            let r = 0.6 + 0.4 * rng.next();
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let poly = Polygon::new(v, None).unwrap();
    for (fingers, mu) in [(4, 0.0), (3, 0.3), (2, 0.5)] {
        let rules = RegionRules {
            fingers,
            mu,
            top: 2,
            ..RegionRules::default()
        };
        let full = best_regions(&poly, &rules).unwrap();
        assert!(full.certified() && !full.timed_out && full.gap() == 0.0);
        assert_eq!(full.upper_bound, full.min_length());
        assert_eq!(full.stats.unexplored, 0);
        let progress = Progress::new();
        let cut = RegionRules {
            time_limit: Some(1e-12),
            ..rules.clone()
        };
        let a = best_regions_observed(&poly, &cut, &grasp2d::cancel::NEVER, &progress).unwrap();
        let s = a.stats;
        assert!(a.timed_out && !a.certified(), "{fingers} {mu}: {s:?}");
        assert_eq!(s.solved, 1, "the first set is always solved");
        assert!(s.unexplored > 0);
        assert_eq!(
            s.no_closure + s.pruned_by_bound + s.solved + s.unexplored,
            s.edge_sets
        );
        assert!(a.min_length() <= full.min_length());
        assert!(
            a.upper_bound >= full.min_length(),
            "{} < {}",
            a.upper_bound,
            full.min_length()
        );
        assert!(a.gap() >= 0.0 && a.gap() <= 1.0);
        let snap = progress.snapshot().unwrap();
        assert_eq!(snap.boxes, 1);
        assert_eq!((snap.lower, snap.upper), (a.min_length(), a.upper_bound));
    }
    for t in [0.0, -1.0, f64::NAN] {
        let rules = RegionRules {
            time_limit: Some(t),
            ..RegionRules::default()
        };
        let e = best_regions(&poly, &rules).unwrap_err();
        assert!(e.to_string().starts_with("time_limit"), "{e}");
    }
}
