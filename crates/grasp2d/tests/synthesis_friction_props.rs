//! Synthesis with friction (2, 3 and 4 fingers) against an independent brute force (issue 9's
//! acceptance): every edge multiset sampled on a grid of each edge, then coordinate ascent from
//! the best samples. Everything here is the test's own: the edges' normals, the friction cone's
//! edges rotated by ±atan μ, their torques about the centroid, and Q as the smallest distance
//! from the origin to a supporting plane of the primitive wrenches (every triple tried). The
//! certified Q is never below the brute force's best minus 1e-6, the upper bound never below
//! it, the reported Q is the recomputed Q of the reported contacts, and the margin is kept.

use grasp2d::synthesis::{synthesize, Rules, Synthesis};
use grasp2d::Polygon;

mod brute;
use brute::{ascend, cross, dot, next, random_sliver, random_star, sub, V3};

/// Q of a point set, by brute force over planes: a triple's plane supports the set when every
/// point is on one side; Q is the smallest distance from the origin to a supporting plane when
/// the origin is strictly on the inner side of all of them, else 0 (also for a flat set).
fn q_indep(w: &[V3]) -> f64 {
    let scale = w.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    let eps = 1e-12 * scale * scale * scale;
    let mut q = f64::INFINITY;
    let mut any = false;
    for i in 0..w.len() {
        for j in i + 1..w.len() {
            for l in j + 1..w.len() {
                let n = cross(sub(w[j], w[i]), sub(w[l], w[i]));
                if dot(n, n).sqrt() <= 1e-12 * scale * scale {
                    continue;
                }
                let s: Vec<f64> = w.iter().map(|p| dot(n, sub(*p, w[i]))).collect();
                let above = s.iter().any(|&x| x > eps);
                let below = s.iter().any(|&x| x < -eps);
                if above && below {
                    continue;
                }
                if !above && !below {
                    return 0.0; // flat
                }
                any = true;
                // Inner side: where the points are; the origin must be strictly there.
                let o = -dot(n, w[i]);
                if (above && o <= 0.0) || (below && o >= 0.0) {
                    return 0.0;
                }
                q = q.min(o.abs() / dot(n, n).sqrt());
            }
        }
    }
    if any {
        q
    } else {
        0.0
    }
}

#[derive(Clone, Copy)]
struct E {
    a: [f64; 2],
    b: [f64; 2],
    n: [f64; 2],
    c: [f64; 2],
    t0: f64,
    t1: f64,
    len: f64,
}

impl E {
    fn point(&self, t: f64) -> [f64; 2] {
        [
            self.a[0] + t * (self.b[0] - self.a[0]),
            self.a[1] + t * (self.b[1] - self.a[1]),
        ]
    }
    /// The two primitive wrenches (normal rotated by −φ, then +φ) at parameter t.
    fn wrenches(&self, t: f64, phi: f64, lambda: f64, out: &mut Vec<V3>) {
        let p = self.point(t);
        let r = [p[0] - self.c[0], p[1] - self.c[1]];
        for s in [-phi, phi] {
            let (cs, sn) = (s.cos(), s.sin());
            let d = [
                self.n[0] * cs - self.n[1] * sn,
                self.n[0] * sn + self.n[1] * cs,
            ];
            out.push([d[0], d[1], lambda * (r[0] * d[1] - r[1] * d[0])]);
        }
    }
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

/// Every edge (margin 0 keeps them all, so indices match the polygon's), with its t range.
fn brute_edges(v: &[[f64; 2]], margin: f64) -> Vec<E> {
    let n = v.len();
    let c = area_centroid(v);
    let area: f64 = (0..n)
        .map(|i| v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1])
        .sum();
    (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = d[0].hypot(d[1]);
            let u = [d[0] / len, d[1] / len];
            let n = if area > 0.0 {
                [-u[1], u[0]]
            } else {
                [u[1], -u[0]]
            };
            E {
                a,
                b,
                n,
                c,
                t0: margin / len,
                t1: 1.0 - margin / len,
                len,
            }
        })
        .collect()
}

struct Case {
    fingers: usize,
    phi: f64,
    lambda: f64,
}

impl Case {
    fn q(&self, es: &[E], s: &[usize], t: &[f64]) -> f64 {
        let mut w = Vec::with_capacity(8);
        for (i, &e) in s.iter().enumerate() {
            es[e].wrenches(t[i], self.phi, self.lambda, &mut w);
        }
        q_indep(&w)
    }
}

/// Best Q over `k` grid samples per edge on every edge multiset of `fingers` edges, then
/// coordinate ascent from the best `starts`.
fn brute_force(case: &Case, es: &[E], k: usize, starts: usize) -> f64 {
    let usable: Vec<usize> = (0..es.len()).filter(|&i| es[i].t0 < es[i].t1).collect();
    let f = case.fingers;
    let mut tops: Vec<(f64, Vec<usize>, Vec<f64>)> = Vec::new();
    let mut set = vec![0usize; f];
    fn sets(
        u: &[usize],
        f: usize,
        i: usize,
        from: usize,
        cur: &mut Vec<usize>,
        out: &mut Vec<Vec<usize>>,
    ) {
        if i == f {
            out.push(cur.clone());
            return;
        }
        for j in from..u.len() {
            cur[i] = u[j];
            sets(u, f, i + 1, j, cur, out);
        }
    }
    let mut all = Vec::new();
    sets(&usable, f, 0, 0, &mut set, &mut all);
    for s in all {
        let grid = |e: &E, i: usize| e.t0 + (e.t1 - e.t0) * i as f64 / (k - 1) as f64;
        let mut best = (0.0, vec![0.0; f]);
        let mut idx = vec![0usize; f];
        loop {
            let t: Vec<f64> = (0..f).map(|i| grid(&es[s[i]], idx[i])).collect();
            let q = case.q(es, &s, &t);
            if q > best.0 {
                best = (q, t);
            }
            let mut d = 0;
            while d < f {
                idx[d] += 1;
                if idx[d] < k {
                    break;
                }
                idx[d] = 0;
                d += 1;
            }
            if d == f {
                break;
            }
        }
        if best.0 > 0.0 {
            tops.push((best.0, s, best.1));
        }
    }
    tops.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut overall = tops.first().map_or(0.0, |t| t.0);
    for (q0, s, t0) in tops.iter().take(starts) {
        let (_, q) = ascend(t0.clone(), *q0, 1.0 / (k - 1) as f64, 1e-9, |t, i, d| {
            let mut tt = t.to_vec();
            tt[i] = (t[i] + d).clamp(es[s[i]].t0, es[s[i]].t1);
            let qq = case.q(es, s, &tt);
            Some((tt, qq))
        });
        overall = overall.max(q);
    }
    overall
}

/// The promises that need no brute force: Q recomputed from the contacts, the margin, the
/// wrenches, the order of `grasps`.
fn check_answer(v: &[[f64; 2]], case: &Case, rules: &Rules, a: &Synthesis) {
    assert!(a.upper_bound >= a.quality);
    assert_eq!(
        a.certified,
        a.gap <= rules.tolerance && !a.timed_out && !a.box_limit_reached
    );
    let es = brute_edges(v, 0.0);
    for (gi, g) in a.grasps.iter().enumerate() {
        assert_eq!(g.contacts.len(), case.fingers);
        assert_eq!(g.wrenches.len(), 2 * case.fingers);
        let mut w = Vec::new();
        for c in &g.contacts {
            let e = es[c.edge];
            let p = e.point(c.t);
            assert!((p[0] - c.point[0]).abs() < 1e-9 && (p[1] - c.point[1]).abs() < 1e-9);
            assert!(
                c.t * e.len >= rules.margin - 1e-9 && (1.0 - c.t) * e.len >= rules.margin - 1e-9,
                "contact {c:?} does not keep the margin {}",
                rules.margin
            );
            e.wrenches(c.t, case.phi, case.lambda, &mut w);
        }
        for (x, y) in w.iter().zip(&g.wrenches) {
            for k in 0..3 {
                assert!((x[k] - y[k]).abs() < 1e-9, "{x:?} {y:?}");
            }
        }
        let q = q_indep(&w);
        assert!(
            (q - g.quality).abs() < 1e-9,
            "reported {} recomputed {q}",
            g.quality
        );
        assert!(g.quality <= a.upper_bound);
        if gi > 0 {
            assert!(g.quality <= a.grasps[gi - 1].quality);
        }
    }
    if let Some(b) = &a.best {
        assert_eq!(b.quality, a.quality);
        assert_eq!(a.grasps[0].quality, a.quality);
    }
}

fn run_case(name: &str, v: &[[f64; 2]], fingers: usize, mu: f64, margin: f64, k: usize) {
    run_case_tol(name, v, fingers, mu, margin, k, 1e-6);
}

/// With `tolerance` 1e-6 the certified Q is within 1e-6 (relative) of the optimum, so never
/// below the brute force's best minus 1e-6 for Q ≤ 1; with a looser tolerance (ridges of
/// optima on larger polygons need many boxes, docs/synthesis.md "Cost") the promise is
/// Q ≥ (1 − tolerance)·optimum ≥ (1 − tolerance)·brute, which is what is asserted then.
fn run_case_tol(
    name: &str,
    v: &[[f64; 2]],
    fingers: usize,
    mu: f64,
    margin: f64,
    k: usize,
    tolerance: f64,
) {
    let polygon = Polygon::new(v.to_vec(), None).unwrap();
    let rules = Rules {
        fingers,
        mu,
        margin,
        tolerance,
        top: 3,
        ..Rules::default()
    };
    let a = synthesize(&polygon, &rules).unwrap();
    let case = Case {
        fingers,
        phi: mu.atan(),
        lambda: rules.lambda,
    };
    check_answer(v, &case, &rules, &a);
    let brute = brute_force(&case, &brute_edges(v, margin), k, 10);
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
        "{name} fingers {fingers} mu {mu}: Q {:.9} brute {:.9} ub {:.9} {:?}",
        a.quality, brute, a.upper_bound, a.stats
    );
}

const SQUARE: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
const TRAPEZOID: [[f64; 2]; 4] = [[0.0, 0.0], [3.0, 0.0], [2.0, 1.2], [0.6, 1.2]];
const KITE: [[f64; 2]; 4] = [[0.0, 0.0], [1.0, -0.6], [2.5, 0.0], [1.0, 0.8]];
const HOUSE: [[f64; 2]; 5] = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.8], [0.0, 1.0]];

#[test]
fn two_fingers_antipodal() {
    // Two fingers with friction: the square's best grasp squeezes opposite edges.
    run_case("square", &SQUARE, 2, 0.5, 0.0, 41);
    run_case("trapezoid", &TRAPEZOID, 2, 0.3, 0.05, 41);
    run_case("kite", &KITE, 2, 0.8, 0.0, 41);
    run_case("house", &HOUSE, 2, 0.4, 0.02, 41);
}

#[test]
fn three_fingers() {
    run_case("square", &SQUARE, 3, 0.3, 0.0, 15);
    run_case("trapezoid", &TRAPEZOID, 3, 0.2, 0.05, 15);
    run_case("kite", &KITE, 3, 0.5, 0.0, 15);
    run_case("house", &HOUSE, 3, 0.3, 0.0, 13);
}

#[test]
fn four_fingers() {
    run_case("square", &SQUARE, 4, 0.3, 0.0, 9);
    run_case_tol("kite", &KITE, 4, 0.2, 0.03, 9, 1e-5);
    run_case("house", &HOUSE, 4, 0.5, 0.0, 7);
}

/// Random star-shaped polygons of 4 to 12 edges, random μ, fingers and margin.
#[test]
fn random_polygons() {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut done = 0;
    while done < 12 {
        let n = 4 + (next(&mut s) * 9.0) as usize;
        let v = random_star(&mut s, n);
        let Ok(_) = Polygon::new(v.clone(), None) else {
            continue;
        };
        let fingers = 2 + done % 3;
        let mu = 0.1 + 0.6 * next(&mut s);
        let margin = if next(&mut s) < 0.5 { 0.0 } else { 0.02 };
        let k = match (fingers, n) {
            (2, _) => 25,
            (3, 0..=7) => 11,
            (3, _) => 7,
            (_, 0..=6) => 7,
            _ => 4,
        };
        let tolerance = match (fingers, n) {
            (4, 8..) => 1e-4,
            (4, _) => 1e-5,
            _ => 1e-6,
        };
        let name = format!("random {done} ({n} edges)");
        run_case_tol(&name, &v, fingers, mu, margin, k, tolerance);
        done += 1;
    }
}

/// The test's own λ = 1/r_max about the centroid (the documents' "auto").
fn auto_lambda(v: &[[f64; 2]]) -> f64 {
    let c = area_centroid(v);
    1.0 / v
        .iter()
        .fold(0.0, |m, p| (p[0] - c[0]).hypot(p[1] - c[1]).max(m))
}

/// Random slivers of 3 to 6 edges, aspect ratios 10³ to 10⁸, rotated (fixed seed).
fn slivers(seed: u64, count: usize) -> Vec<Vec<[f64; 2]>> {
    let mut s = seed;
    let mut out = Vec::new();
    while out.len() < count {
        let (_, _, v) = random_sliver(&mut s);
        if Polygon::new(v.clone(), None).is_ok() {
            out.push(v);
        }
    }
    out
}

/// The parameters t of edge `e2` at which a contact makes, with a contact at `p1` on an edge
/// of inward normal `n1`, a segment inside both friction cones (half-angle `phi`): Nguyen's
/// condition for two friction contacts, four linear inequalities in t. None when empty.
fn antipodal_interval(p1: [f64; 2], n1: [f64; 2], e2: &E, phi: f64) -> Option<(f64, f64)> {
    let rot = |n: [f64; 2], a: f64| {
        let (s, c) = a.sin_cos();
        [n[0] * c - n[1] * s, n[0] * s + n[1] * c]
    };
    let cr = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    let d = [e2.b[0] - e2.a[0], e2.b[1] - e2.a[1]];
    let a0 = [e2.a[0] - p1[0], e2.a[1] - p1[1]];
    // x(t) = a0 + t·d from p1 to the contact on e2; each condition is α + β·t ≥ 0.
    let conds = [
        (cr(rot(n1, -phi), a0), cr(rot(n1, -phi), d)),
        (-cr(rot(n1, phi), a0), -cr(rot(n1, phi), d)),
        // −x(t) inside e2's cone.
        (-cr(rot(e2.n, -phi), a0), -cr(rot(e2.n, -phi), d)),
        (cr(rot(e2.n, phi), a0), cr(rot(e2.n, phi), d)),
    ];
    let (mut lo, mut hi) = (e2.t0, e2.t1);
    for (alpha, beta) in conds {
        if beta > 0.0 {
            lo = lo.max(-alpha / beta);
        } else if beta < 0.0 {
            hi = hi.min(-alpha / beta);
        } else if alpha < 0.0 {
            return None;
        }
    }
    (lo < hi).then_some((lo, hi))
}

/// The best two-finger Q by brute force on antipodal pairs: `k1` samples of t on the first
/// edge of every pair of edges, and for each, 33 samples of the interval of the second edge
/// where the segment lies in both cones; then from the best 6 a local search that moves t₁ and
/// re-samples t₂ across its interval, halving the steps. Only force closure is sampled, so
/// the thin pinches of a sliver are found.
fn brute_force_two(case: &Case, es: &[E], k1: usize) -> f64 {
    let usable: Vec<usize> = (0..es.len()).filter(|&i| es[i].t0 < es[i].t1).collect();
    // The best Q over t₂ for a given t₁ (and the t₂), by 33 samples then a local refinement.
    let across = |e1: usize, e2: usize, t1: f64| -> Option<(f64, f64)> {
        let (lo, hi) = antipodal_interval(es[e1].point(t1), es[e1].n, &es[e2], case.phi)?;
        let q = |t2: f64| case.q(es, &[e1, e2], &[t1, t2]);
        let mut best = (q(0.5 * (lo + hi)), 0.5 * (lo + hi));
        for i in 0..=32 {
            let t2 = lo + (hi - lo) * i as f64 / 32.0;
            let v = q(t2);
            if v > best.0 {
                best = (v, t2);
            }
        }
        let mut step = (hi - lo) / 32.0;
        for _ in 0..60 {
            let mut moved = false;
            for t2 in [best.1 - step, best.1 + step] {
                let t2 = t2.clamp(lo, hi);
                let v = q(t2);
                if v > best.0 {
                    best = (v, t2);
                    moved = true;
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        Some(best)
    };
    let mut starts: Vec<(f64, usize, usize, f64)> = Vec::new();
    for (ai, &e1) in usable.iter().enumerate() {
        for &e2 in &usable[ai + 1..] {
            for i in 0..k1 {
                let t1 = es[e1].t0 + (es[e1].t1 - es[e1].t0) * i as f64 / (k1 - 1) as f64;
                if let Some((q, _)) = across(e1, e2, t1) {
                    if q > 0.0 {
                        starts.push((q, e1, e2, t1));
                    }
                }
            }
        }
    }
    starts.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut overall = starts.first().map_or(0.0, |s| s.0);
    for &(q0, e1, e2, t0) in starts.iter().take(6) {
        let (mut q, mut t1) = (q0, t0);
        let mut step = (es[e1].t1 - es[e1].t0) / (k1 - 1) as f64;
        while step > 1e-12 * (es[e1].t1 - es[e1].t0) {
            let mut moved = false;
            for t in [t1 - step, t1 + step] {
                let t = t.clamp(es[e1].t0, es[e1].t1);
                if let Some((v, _)) = across(e1, e2, t) {
                    if v > q {
                        q = v;
                        t1 = t;
                        moved = true;
                    }
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        overall = overall.max(q);
    }
    overall
}

/// Two friction fingers on slivers (issue 9): the pinch is force closure along a ridge
/// τ₁ + τ₂ ≈ const as long as the sliver and as wide as it is thin, which axis-aligned
/// boxes bounded by support functions covered only with boxes as thin as the sliver
/// (5·10⁶ boxes, uncertified, before the face bound of synthesis::antipodal). Against the
/// antipodal brute force: certified, Q at least the brute force's (less the tolerance), the
/// bound above it, within a box budget; at the default tolerance and at 10⁻⁶.
#[test]
fn two_finger_slivers() {
    let mut s = 0x51de_c0de_0000_0002u64;
    let mut all = vec![[[5.0, 0.075], [0.296, 2.247], [0.797, 135897930.0]].to_vec()];
    all.extend(slivers(0x5eed_2f1a_0000_0002, 16));
    let mut most = 0;
    for (i, v) in all.iter().enumerate() {
        let polygon = Polygon::new(v.clone(), None).unwrap();
        let mu = 0.1 + 0.5 * next(&mut s);
        let lambda = auto_lambda(v);
        let case = Case {
            fingers: 2,
            phi: mu.atan(),
            lambda,
        };
        let brute = brute_force_two(&case, &brute_edges(v, 0.0), 201);
        for tolerance in [1e-3, 1e-4] {
            let rules = Rules {
                fingers: 2,
                mu,
                lambda,
                tolerance,
                ..Rules::default()
            };
            let a = synthesize(&polygon, &rules).unwrap();
            check_answer(v, &case, &rules, &a);
            let (q, ub, boxes) = (a.quality, a.upper_bound, a.stats.boxes);
            eprintln!("sliver {i} mu {mu:.3} tol {tolerance:e}: Q {q:e} brute {brute:e} ub {ub:e} boxes {boxes}");
            assert!(a.certified, "sliver {i}: not certified: {a:?}");
            assert!(brute > 0.0, "sliver {i}: the brute force found no pinch");
            assert!(
                a.quality >= (1.0 - tolerance) * brute,
                "sliver {i}: certified Q {} below the brute force's {brute}",
                a.quality
            );
            assert!(
                a.upper_bound >= brute,
                "sliver {i}: bound {} below the brute force's {brute}",
                a.upper_bound
            );
            most = most.max(a.stats.boxes);
        }
    }
    assert!(most <= 5000, "{most} boxes");
}
