//! The synthesis search against an independent brute force (issue 9's acceptance): dense
//! sampling of every edge over every edge multiset, then coordinate ascent from the best
//! samples, with its own Q (barycentric test and face distances written here). The search's
//! certified Q is never below the brute force's best by more than 1e-6, its upper bound never
//! below it, its Q is that of its contacts, and every contact keeps the margin.

use grasp2d::synthesis::{synthesize, Rules, Synthesis};
use grasp2d::Polygon;

mod brute;
use brute::{ascend, best_on_grid, next, q_indep, random_sliver, random_star, V3};

/// An edge for the brute force, computed here from the vertices: inward normal, the torque
/// at a parameter t, the margin-limited parameter range.
#[derive(Clone, Copy)]
struct E {
    a: [f64; 2],
    b: [f64; 2],
    n: [f64; 2],
    c: [f64; 2],
    t0: f64,
    t1: f64,
    lambda: f64,
}

impl E {
    fn wrench(&self, t: f64) -> V3 {
        let p = [
            self.a[0] + t * (self.b[0] - self.a[0]),
            self.a[1] + t * (self.b[1] - self.a[1]),
        ];
        let r = [p[0] - self.c[0], p[1] - self.c[1]];
        [
            self.n[0],
            self.n[1],
            self.lambda * (r[0] * self.n[1] - r[1] * self.n[0]),
        ]
    }
}

fn brute_edges(v: &[[f64; 2]], c: [f64; 2], margin: f64, lambda: f64) -> Vec<E> {
    let n = v.len();
    let area: f64 = (0..n)
        .map(|i| v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1])
        .sum();
    let ccw = area > 0.0;
    (0..n)
        .filter_map(|i| {
            let a = v[i];
            let b = v[(i + 1) % n];
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            if 2.0 * margin >= len {
                return None;
            }
            let u = [d[0] / len, d[1] / len];
            let n = if ccw { [-u[1], u[0]] } else { [u[1], -u[0]] };
            Some(E {
                a,
                b,
                n,
                c,
                t0: margin / len,
                t1: 1.0 - margin / len,
                lambda,
            })
        })
        .collect()
}

fn area_centroid(v: &[[f64; 2]]) -> [f64; 2] {
    let n = v.len();
    let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (v[i], v[(i + 1) % n]);
        let cr = p[0] * q[1] - q[0] * p[1];
        a += cr;
        cx += (p[0] + q[0]) * cr;
        cy += (p[1] + q[1]) * cr;
    }
    [cx / (3.0 * a), cy / (3.0 * a)]
}

/// The best Q found by `k` samples per edge over every edge multiset, then coordinate ascent
/// (a shrinking step on each parameter in turn) from the best `starts` samples.
fn brute_force(v: &[[f64; 2]], margin: f64, lambda: f64, k: usize, starts: usize) -> f64 {
    let es = brute_edges(v, area_centroid(v), margin, lambda);
    let m = es.len();
    let grid = |e: &E, i: usize| e.t0 + (e.t1 - e.t0) * i as f64 / (k - 1) as f64;
    let mut tops: Vec<(f64, [usize; 4], [f64; 4])> = Vec::new();
    for a in 0..m {
        for b in a..m {
            for c in b..m {
                for d in c..m {
                    let s = [a, b, c, d];
                    let samples: Vec<Vec<(f64, V3)>> = s
                        .iter()
                        .map(|&e| {
                            (0..k)
                                .map(|i| {
                                    let t = grid(&es[e], i);
                                    (t, es[e].wrench(t))
                                })
                                .collect()
                        })
                        .collect();
                    let best = best_on_grid(std::array::from_fn(|i| &samples[i][..]));
                    if best.0 > 0.0 {
                        tops.push((best.0, s, best.1));
                    }
                }
            }
        }
    }
    tops.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut overall = tops.first().map_or(0.0, |t| t.0);
    for &(q0, s, t0) in tops.iter().take(starts) {
        let eval = |t: &[f64]| q_indep(&std::array::from_fn(|i| es[s[i]].wrench(t[i])));
        let (_, q) = ascend(t0.to_vec(), q0, 1.0 / (k - 1) as f64, 1e-9, |t, i, d| {
            let mut tt = t.to_vec();
            tt[i] = (t[i] + d).clamp(es[s[i]].t0, es[s[i]].t1);
            let qq = eval(&tt);
            Some((tt, qq))
        });
        overall = overall.max(q);
    }
    overall
}

/// Every promise of the answer that does not need the brute force.
fn check_answer(v: &[[f64; 2]], rules: &Rules, a: &Synthesis) {
    assert!(a.upper_bound >= a.quality);
    assert!(a.gap >= 0.0 && a.gap <= 1.0);
    assert_eq!(
        a.certified,
        a.gap <= rules.tolerance && !a.timed_out && !a.box_limit_reached
    );
    let es = brute_edges(v, area_centroid(v), 0.0, rules.lambda);
    let all: Vec<E> = es;
    for g in &a.grasps {
        let w: [V3; 4] = std::array::from_fn(|i| {
            let c = g.contacts[i];
            let e = all[c.edge];
            // The reported point is on the edge at t, and the reported wrench is its own.
            let p = [
                e.a[0] + c.t * (e.b[0] - e.a[0]),
                e.a[1] + c.t * (e.b[1] - e.a[1]),
            ];
            assert!((p[0] - c.point[0]).abs() < 1e-9 && (p[1] - c.point[1]).abs() < 1e-9);
            let len = (e.b[0] - e.a[0]).hypot(e.b[1] - e.a[1]);
            assert!(
                c.t * len >= rules.margin - 1e-9 && (1.0 - c.t) * len >= rules.margin - 1e-9,
                "contact {c:?} does not keep the margin {}",
                rules.margin
            );
            let ww = e.wrench(c.t);
            for k in 0..3 {
                assert!(
                    (ww[k] - g.wrenches[i][k]).abs() < 1e-9,
                    "{ww:?} {:?}",
                    g.wrenches[i]
                );
            }
            ww
        });
        let q = q_indep(&w);
        assert!(
            (q - g.quality).abs() < 1e-9,
            "reported {} recomputed {q}",
            g.quality
        );
        assert!(g.quality <= a.upper_bound);
    }
    if let Some(b) = &a.best {
        assert_eq!(b.quality, a.quality);
        assert_eq!(a.grasps[0].quality, a.quality);
    }
}

fn run_case(name: &str, v: &[[f64; 2]], margin: f64, k: usize) {
    run_case_tol(name, v, margin, k, 1e-6);
}

/// With `tolerance` 1e-6 the certified Q is within 1e-6 (relative) of the optimum, so never
/// below the brute force's best minus 1e-6 for Q ≤ 1; with a looser tolerance the promise is
/// Q ≥ (1 − tolerance)·optimum ≥ (1 − tolerance)·brute, which is what is asserted then.
fn run_case_tol(name: &str, v: &[[f64; 2]], margin: f64, k: usize, tolerance: f64) {
    run_case_top(name, v, margin, k, tolerance, 3);
}

/// `top` 1 takes the search's shortcut (a box's solve skipped when the bound from the centre's
/// normals already falls to the incumbent); `top` > 1 solves every box it opens.
fn run_case_top(name: &str, v: &[[f64; 2]], margin: f64, k: usize, tolerance: f64, top: usize) {
    let polygon = Polygon::new(v.to_vec(), None).unwrap();
    let rules = Rules {
        margin,
        tolerance,
        top,
        ..Rules::default()
    };
    let a = synthesize(&polygon, &rules).unwrap();
    check_answer(v, &rules, &a);
    let brute = brute_force(v, margin, 1.0, k, 12);
    assert!(a.certified, "{name}: not certified: {a:?}");
    assert!(
        a.quality >= (1.0 - tolerance) * brute - 1e-12
            && a.quality >= brute - 1e-6_f64.max(tolerance),
        "{name}: certified Q {} below the brute force's {brute}",
        a.quality
    );
    assert!(
        a.upper_bound >= brute,
        "{name}: upper bound {} below the brute force's {brute}",
        a.upper_bound
    );
    eprintln!(
        "{name}: Q {:.9} brute {:.9} ub {:.9} {:?}",
        a.quality, brute, a.upper_bound, a.stats
    );
}

#[test]
fn quadrilaterals() {
    run_case(
        "square",
        &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
        0.0,
        13,
    );
    run_case(
        "rectangle",
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 0.7], [0.0, 0.7]],
        0.05,
        13,
    );
    run_case_tol(
        "trapezoid",
        &[[0.0, 0.0], [3.0, 0.0], [2.0, 1.2], [0.6, 1.2]],
        0.1,
        13,
        1e-4,
    );
    run_case_tol(
        "kite",
        &[[0.0, 0.0], [1.0, -0.6], [2.5, 0.0], [1.0, 0.8]],
        0.0,
        13,
        1e-4,
    );
    // Non-convex (a dart), clockwise.
    run_case(
        "dart",
        &[[0.0, 0.0], [1.0, 0.4], [2.0, 0.0], [1.0, 2.0]],
        0.02,
        13,
    );
}

#[test]
fn triangles_and_pentagons() {
    run_case("triangle", &[[0.0, 0.0], [2.0, 0.0], [0.5, 1.5]], 0.0, 15);
    let regular: Vec<[f64; 2]> = (0..5)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 5.0 + 0.3;
            [a.cos(), a.sin()]
        })
        .collect();
    run_case("regular pentagon", &regular, 0.05, 11);
    run_case(
        "house",
        &[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.8], [0.0, 1.0]],
        0.0,
        11,
    );
}

#[test]
fn glyph_like_outlines() {
    // An L, a T and a notched block: non-convex outlines of 6–8 edges.
    run_case(
        "L",
        &[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 0.6],
            [0.6, 0.6],
            [0.6, 2.0],
            [0.0, 2.0],
        ],
        0.02,
        9,
    );
    run_case(
        "T",
        &[
            [0.0, 1.4],
            [0.0, 2.0],
            [2.2, 2.0],
            [2.2, 1.4],
            [1.4, 1.4],
            [1.4, 0.0],
            [0.8, 0.0],
            [0.8, 1.4],
        ],
        0.0,
        7,
    );
    run_case(
        "arrow",
        &[
            [0.0, 0.3],
            [1.2, 0.3],
            [1.2, 0.7],
            [2.0, 0.0],
            [1.2, -0.7],
            [1.2, -0.3],
            [0.0, -0.3],
        ],
        0.01,
        8,
    );
}

/// Random star-shaped polygons (sorted angles, random radii), 3 to 6 edges.
#[test]
fn random_polygons() {
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut done = 0;
    while done < 8 {
        let n = 3 + (next(&mut s) * 4.0) as usize;
        let v = random_star(&mut s, n);
        let Ok(_) = Polygon::new(v.clone(), None) else {
            continue;
        };
        let margin = if next(&mut s) < 0.5 { 0.0 } else { 0.03 };
        run_case_top(
            &format!("random {done} ({n} edges)"),
            &v,
            margin,
            9,
            1e-5,
            1,
        );
        done += 1;
    }
}

/// Random star-shaped polygons of 9 to 12 edges (glyph-sized outlines), fewer samples per edge.
#[test]
fn random_polygons_of_nine_to_twelve_edges() {
    let mut s = 0x1234_5678_9abc_def1u64;
    let mut done = 0;
    while done < 4 {
        let n = 9 + (next(&mut s) * 4.0) as usize;
        let v = random_star(&mut s, n);
        let Ok(_) = Polygon::new(v.clone(), None) else {
            continue;
        };
        let margin = if done % 2 == 0 { 0.0 } else { 0.02 };
        let top = 1 + done % 2;
        run_case_top(
            &format!("random {done} ({n} edges)"),
            &v,
            margin,
            6,
            1e-5,
            top,
        );
        done += 1;
    }
}

/// λ = 1/r_max, written here: the largest distance from the area centroid to a vertex.
fn auto_lambda(v: &[[f64; 2]]) -> f64 {
    let c = area_centroid(v);
    1.0 / v
        .iter()
        .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
        .fold(0.0, f64::max)
}

/// A sliver at λ = 1/r_max (the documents' "auto"): certified, against the brute force,
/// within `max_boxes` boxes.
fn run_sliver(name: &str, v: &[[f64; 2]], k: usize, max_boxes: usize) {
    let polygon = Polygon::new(v.to_vec(), None).unwrap();
    let lambda = auto_lambda(v);
    let rules = Rules {
        lambda,
        ..Rules::default()
    };
    let a = synthesize(&polygon, &rules).unwrap();
    check_answer(v, &rules, &a);
    let brute = brute_force(v, 0.0, lambda, k, 12);
    eprintln!(
        "{name}: Q {:e} brute {:e} ub {:e} {:?}",
        a.quality, brute, a.upper_bound, a.stats
    );
    assert!(a.certified, "{name}: not certified: {a:?}");
    assert!(
        a.quality >= (1.0 - rules.tolerance) * brute,
        "{name}: certified Q {} below the brute force's {brute}",
        a.quality
    );
    assert!(
        a.upper_bound >= brute,
        "{name}: bound below the brute force"
    );
    assert!(
        a.stats.boxes <= max_boxes,
        "{name}: {} boxes, more than {max_boxes}",
        a.stats.boxes
    );
}

/// Slivers (issue 9): on the fuzzer's 3-edge sliver every edge set has the same Q_f, and the
/// boxes of the first set, whose bound cannot fall below that cap, took all 5·10⁶ boxes
/// (uncertified, Q 4·10⁻¹⁶) while the sets whose grasps reach the cap were never opened. The
/// queue now opens unopened sets and larger boxes first among equal bounds: 9 boxes. Then
/// random slivers of 3 to 6 edges with aspect ratios 10³ to 10⁸ (fixed seed).
#[test]
fn slivers() {
    run_sliver(
        "fuzzer's sliver",
        &[[5.0, 0.075], [0.296, 2.247], [0.797, 135897930.0]],
        15,
        1000,
    );
    let mut s = 0x5eed_51e7_0000_0001u64;
    let mut done = 0;
    while done < 8 {
        let (n, aspect, v) = random_sliver(&mut s);
        let Ok(_) = Polygon::new(v.clone(), None) else {
            continue;
        };
        run_sliver(
            &format!("sliver {done} ({n} edges, aspect {aspect:.0e})"),
            &v,
            9,
            100_000,
        );
        done += 1;
    }
}
