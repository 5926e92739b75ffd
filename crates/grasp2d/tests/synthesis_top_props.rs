//! `top` > 1 (docs/synthesis.md, "Top k") against a brute force of every edge multiset's own
//! optimum, written here (a grid per edge, then coordinate ascent from each set's best
//! sample; Q by barycentric signs and face distances): every grasp the answer labels
//! certified is within the tolerance of its edge set's optimum and no edge set left out beats
//! it by more than the tolerance; every grasp's own upper bound is above its set's optimum;
//! the first is certified.

use grasp2d::synthesis::{synthesize, Rules, Synthesis};
use grasp2d::Polygon;
use std::collections::HashMap;

mod brute;
use brute::{ascend, c_shape, q_indep, V3};

/// Each edge's wrench at t (inward normal, torque about the area centroid, λ = 1), from the
/// vertices alone; `t` limited to the margin.
struct Brute {
    v: Vec<[f64; 2]>,
    c: [f64; 2],
    ccw: bool,
    margin: f64,
}

impl Brute {
    fn new(v: &[[f64; 2]], margin: f64) -> Self {
        let n = v.len();
        let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let (p, q) = (v[i], v[(i + 1) % n]);
            let cr = p[0] * q[1] - q[0] * p[1];
            a += cr;
            cx += (p[0] + q[0]) * cr;
            cy += (p[1] + q[1]) * cr;
        }
        Brute {
            v: v.to_vec(),
            c: [cx / (3.0 * a), cy / (3.0 * a)],
            ccw: a > 0.0,
            margin,
        }
    }
    fn range(&self, i: usize) -> [f64; 2] {
        let (a, b) = (self.v[i], self.v[(i + 1) % self.v.len()]);
        let m = self.margin / (b[0] - a[0]).hypot(b[1] - a[1]);
        [m, 1.0 - m]
    }
    fn wrench(&self, i: usize, t: f64) -> V3 {
        let (a, b) = (self.v[i], self.v[(i + 1) % self.v.len()]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let l = d[0].hypot(d[1]);
        let u = [d[0] / l, d[1] / l];
        let n = if self.ccw {
            [-u[1], u[0]]
        } else {
            [u[1], -u[0]]
        };
        let r = [a[0] + t * d[0] - self.c[0], a[1] + t * d[1] - self.c[1]];
        [n[0], n[1], r[0] * n[1] - r[1] * n[0]]
    }
    /// The optimum of one edge multiset: a grid of `k` per edge, then coordinate ascent.
    fn set_optimum(&self, s: [usize; 4], k: usize) -> f64 {
        let grid = |e: usize, i: usize| {
            let [t0, t1] = self.range(e);
            t0 + (t1 - t0) * i as f64 / (k - 1) as f64
        };
        let eval = |t: &[f64]| q_indep(&std::array::from_fn(|i| self.wrench(s[i], t[i])));
        let mut best = (0.0, [0.0; 4]);
        for a in 0..k {
            for b in 0..k {
                for c in 0..k {
                    for d in 0..k {
                        let t = [grid(s[0], a), grid(s[1], b), grid(s[2], c), grid(s[3], d)];
                        let q = eval(&t);
                        if q > best.0 {
                            best = (q, t);
                        }
                    }
                }
            }
        }
        let (q, t) = best;
        if q <= 0.0 {
            return 0.0;
        }
        ascend(t.to_vec(), q, 1.0 / (k - 1) as f64, 1e-9, |t, i, d| {
            let [t0, t1] = self.range(s[i]);
            let mut tt = t.to_vec();
            tt[i] = (t[i] + d).clamp(t0, t1);
            let qq = eval(&tt);
            Some((tt, qq))
        })
        .1
    }
}

/// Every edge multiset's optimum by the brute force.
fn optima(v: &[[f64; 2]], margin: f64) -> HashMap<[usize; 4], f64> {
    let brute = Brute::new(v, margin);
    let m = v.len();
    let mut optimum: HashMap<[usize; 4], f64> = HashMap::new();
    for a in 0..m {
        for b in a..m {
            for c in b..m {
                for d in c..m {
                    let s = [a, b, c, d];
                    optimum.insert(s, brute.set_optimum(s, 9));
                }
            }
        }
    }
    optimum
}

fn run_case(
    name: &str,
    v: &[[f64; 2]],
    margin: f64,
    top: usize,
    tolerance: f64,
    certify_top: bool,
) {
    let optimum = optima(v, margin);
    let polygon = Polygon::new(v.to_vec(), None).unwrap();
    let rules = Rules {
        margin,
        tolerance,
        top,
        certify_top,
        ..Rules::default()
    };
    let a = synthesize(&polygon, &rules).unwrap();
    assert!(a.certified, "{name}");
    let positive = optimum.values().filter(|&&q| q > 1e-9).count();
    // The search stops when the best is certified: unopened edge sets are not listed. With
    // certify_top it goes on until each of the top is certified: all of them listed.
    assert!(
        !a.grasps.is_empty() && a.grasps.len() <= top.min(positive),
        "{name}"
    );
    if certify_top {
        assert_eq!(a.grasps.len(), top.min(positive), "{name}");
        assert!(a.grasps.iter().all(|g| g.certified), "{name}");
    }
    let labelled = check_labels(name, &optimum, &a, tolerance);
    eprintln!("{name}: {labelled} of {} certified", a.grasps.len());
}

/// Every grasp's bound is above its set's optimum; every grasp labelled certified is within
/// the tolerance of it, and no edge set left out beats it by more. Returns how many are
/// labelled.
fn check_labels(
    name: &str,
    optimum: &HashMap<[usize; 4], f64>,
    a: &Synthesis,
    tolerance: f64,
) -> usize {
    if a.certified {
        assert!(a.grasps[0].certified, "{name}");
    }
    let listed: Vec<[usize; 4]> = a
        .grasps
        .iter()
        .map(|g| std::array::from_fn(|i| g.contacts[i].edge))
        .collect();
    let mut labelled = 0;
    for (g, s) in a.grasps.iter().zip(&listed) {
        let best = optimum[s];
        assert!(
            g.upper_bound >= best - 1e-9,
            "{name}: {s:?} bound {} < {best}",
            g.upper_bound
        );
        assert!(g.upper_bound <= a.upper_bound + 1e-15, "{name}");
        if !g.certified {
            continue;
        }
        labelled += 1;
        assert!(
            g.quality >= (1.0 - tolerance) * best - 1e-9,
            "{name}: {s:?} Q {} below its set's optimum {best}",
            g.quality
        );
        for (other, q) in optimum {
            if !listed.contains(other) {
                assert!(
                    *q <= g.quality / (1.0 - tolerance) + 1e-9,
                    "{name}: {other:?} ({q}) left out beats listed {s:?} ({})",
                    g.quality
                );
            }
        }
    }
    // Up to the last certified one, the j-th best edge set's optimum is within the tolerance
    // of the j-th listed Q.
    let mut sorted: Vec<f64> = optimum.values().copied().collect();
    sorted.sort_by(|x, y| y.total_cmp(x));
    for (g, q) in a.grasps.iter().zip(&sorted).filter(|(g, _)| g.certified) {
        assert!(*q <= g.quality / (1.0 - tolerance) + 1e-9, "{name}");
    }
    labelled
}

#[test]
fn top_k_on_quadrilaterals_and_a_pentagon() {
    let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
    let trapezoid = [[0.0, 0.0], [3.0, 0.0], [2.0, 1.2], [0.6, 1.2]];
    let house = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.8], [0.0, 1.0]];
    for certify_top in [false, true] {
        run_case("square", &square, 0.05, 4, 1e-3, certify_top);
        run_case("trapezoid", &trapezoid, 0.05, 5, 1e-3, certify_top);
        run_case("house", &house, 0.05, 6, 1e-3, certify_top);
    }
}

#[test]
fn top_k_with_reachable_pieces_stays_on_distinct_edge_sets() {
    let poly = Polygon::new(c_shape(), None).unwrap();
    let a = synthesize(
        &poly,
        &Rules {
            margin: 0.05,
            top: 4,
            reachable_only: true,
            ..Rules::default()
        },
    )
    .unwrap();
    assert!(a.certified);
    assert!(a.grasps.len() >= 2, "{a:?}");
    assert!(a.grasps[0].certified);
    for g in &a.grasps {
        assert!(g.upper_bound >= g.quality && g.upper_bound <= a.upper_bound);
        assert!(g.contacts.iter().all(|c| c.reachable));
    }
}

#[test]
fn certify_top_under_time_limits_stays_honest() {
    // Limits from well before the best is certified to past the end of the search on: a
    // limit may fall before the best is certified or while the others are searched; the
    // labels and bounds hold at every one.
    let house = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.8], [0.0, 1.0]];
    let optimum = optima(&house, 0.05);
    let polygon = Polygon::new(house.to_vec(), None).unwrap();
    let (mut limit, mut first_only, mut all, mut runs) = (1e-5, 0, false, 0);
    while !all {
        let rules = Rules {
            margin: 0.05,
            top: 6,
            certify_top: true,
            time_limit: Some(limit),
            ..Rules::default()
        };
        let a = synthesize(&polygon, &rules).unwrap();
        check_labels("house", &optimum, &a, 1e-3);
        runs += 1;
        assert!(a.upper_bound >= a.quality && a.gap <= 1.0);
        if a.certified && a.timed_out {
            first_only += 1;
        }
        all = !a.timed_out;
        if all {
            assert!(a.certified && a.grasps.iter().all(|g| g.certified));
        }
        limit *= 1.5;
        assert!(limit < 100.0, "the search on never ended");
    }
    eprintln!("{runs} limits, {first_only} stopped the search after the best was certified");
}
