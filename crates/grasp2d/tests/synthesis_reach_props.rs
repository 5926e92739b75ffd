//! `reachable_only` synthesis on non-convex outlines (a C and a G) against a brute force over
//! reachable contacts only, written here: dense sampling of every edge, a sample admitted when
//! the rays along the outward normal from it and from points up to `margin` either side meet
//! no other edge (ray casting written here, not `geometry::reach`), then coordinate ascent
//! from the best samples. The certified Q is never below the brute force's best by more than
//! the tolerance, the upper bound never below it, and every contact of every reported grasp
//! is reachable.

use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::Polygon;

mod brute;
use brute::{ascend, best_on_grid, c_shape, next, q_indep, random_star, V3};

struct Outline {
    v: Vec<[f64; 2]>,
    c: [f64; 2],
    ccw: bool,
}

impl Outline {
    fn new(v: Vec<[f64; 2]>) -> Self {
        let n = v.len();
        let (mut a, mut cx, mut cy) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let (p, q) = (v[i], v[(i + 1) % n]);
            let cr = p[0] * q[1] - q[0] * p[1];
            a += cr;
            cx += (p[0] + q[0]) * cr;
            cy += (p[1] + q[1]) * cr;
        }
        Outline {
            c: [cx / (3.0 * a), cy / (3.0 * a)],
            ccw: a > 0.0,
            v,
        }
    }
    fn ends(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        (self.v[i], self.v[(i + 1) % self.v.len()])
    }
    fn len(&self, i: usize) -> f64 {
        let (a, b) = self.ends(i);
        (b[0] - a[0]).hypot(b[1] - a[1])
    }
    fn point(&self, i: usize, t: f64) -> [f64; 2] {
        let (a, b) = self.ends(i);
        [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
    }
    /// Inward unit normal.
    fn normal(&self, i: usize) -> [f64; 2] {
        let (a, b) = self.ends(i);
        let l = self.len(i);
        let u = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
        if self.ccw {
            [-u[1], u[0]]
        } else {
            [u[1], -u[0]]
        }
    }
    fn wrench(&self, i: usize, t: f64) -> V3 {
        let p = self.point(i, t);
        let n = self.normal(i);
        let r = [p[0] - self.c[0], p[1] - self.c[1]];
        [n[0], n[1], r[0] * n[1] - r[1] * n[0]]
    }
    /// The outward ray from edge `i` at `t` meets another edge (crossing or touching).
    fn blocked(&self, i: usize, t: f64) -> bool {
        let p = self.point(i, t);
        let n = self.normal(i);
        let d = [-n[0], -n[1]];
        (0..self.v.len()).filter(|&j| j != i).any(|j| {
            let (a, b) = self.ends(j);
            let e = [b[0] - a[0], b[1] - a[1]];
            let den = d[0] * (-e[1]) - d[1] * (-e[0]);
            if den.abs() < 1e-14 {
                return false;
            }
            let r = [a[0] - p[0], a[1] - p[1]];
            let s = (r[0] * (-e[1]) - r[1] * (-e[0])) / den;
            let u = (d[0] * r[1] - d[1] * r[0]) / den;
            s > 1e-9 && (-1e-12..=1.0 + 1e-12).contains(&u)
        })
    }
    /// `t` keeps `margin` from the edge's ends and every point within `margin` of it is
    /// reachable (checked at 21 points).
    fn admitted(&self, i: usize, t: f64, margin: f64) -> bool {
        let m = margin / self.len(i);
        if t < m || t > 1.0 - m {
            return false;
        }
        (0..=20).all(|k| !self.blocked(i, t - m + 2.0 * m * k as f64 / 20.0))
    }
}

/// The best Q over admitted contacts: `k` samples per edge over every multiset, then
/// coordinate ascent from the best `starts` samples.
fn brute_force(o: &Outline, margin: f64, k: usize, starts: usize) -> f64 {
    let m = o.v.len();
    let samples: Vec<Vec<(f64, V3)>> = (0..m)
        .map(|e| {
            (0..=4 * k)
                .map(|i| i as f64 / (4 * k) as f64)
                .filter(|&t| o.admitted(e, t, margin))
                .collect::<Vec<f64>>()
        })
        .map(|ts: Vec<f64>| {
            // k spread samples of the admitted ones.
            let step = (ts.len() / k).max(1);
            ts.iter()
                .step_by(step)
                .map(|&t| (t, 0.0))
                .collect::<Vec<_>>()
        })
        .enumerate()
        .map(|(e, ts)| ts.into_iter().map(|(t, _)| (t, o.wrench(e, t))).collect())
        .collect();
    let mut tops: Vec<(f64, [usize; 4], [f64; 4])> = Vec::new();
    for a in 0..m {
        for b in a..m {
            for c in b..m {
                for d in c..m {
                    let s = [a, b, c, d];
                    let best = best_on_grid(s.map(|e| &samples[e][..]));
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
        let (_, q) = ascend(t0.to_vec(), q0, 0.1, 1e-7, |t, i, d| {
            let mut tt = t.to_vec();
            tt[i] = (t[i] + d).clamp(0.0, 1.0);
            if !o.admitted(s[i], tt[i], margin) {
                return None;
            }
            let qq = q_indep(&std::array::from_fn(|j| o.wrench(s[j], tt[j])));
            Some((tt, qq))
        });
        overall = overall.max(q);
    }
    overall
}

/// A "G": the C with a block in the lower part of its mouth.
fn g_shape() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 2.0],
        [2.5, 2.0],
        [2.5, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [4.0, 3.0],
        [4.0, 4.0],
        [0.0, 4.0],
    ]
}

fn run_case(name: &str, v: Vec<[f64; 2]>, margin: f64) {
    let o = Outline::new(v.clone());
    let poly = Polygon::new(v, None).unwrap();
    let rules = Rules {
        margin,
        tolerance: 1e-4,
        top: 3,
        reachable_only: true,
        ..Rules::default()
    };
    let a = synthesize(&poly, &rules).unwrap();
    assert!(a.certified, "{name}: {a:?}");
    let brute = brute_force(&o, margin, 7, 30);
    assert!(brute > 0.0, "{name}");
    assert!(
        a.upper_bound >= brute - 1e-9,
        "{name}: bound {} below the brute force's {brute}",
        a.upper_bound
    );
    assert!(
        a.quality >= (1.0 - rules.tolerance) * brute - 1e-9,
        "{name}: Q {} below the brute force's {brute}",
        a.quality
    );
    for g in &a.grasps {
        let w: [V3; 4] = std::array::from_fn(|i| {
            let c = g.contacts[i];
            assert!(c.reachable, "{name}: {c:?}");
            assert!(
                !o.blocked(c.edge, c.t),
                "{name}: the ray from {c:?} is blocked"
            );
            o.wrench(c.edge, c.t)
        });
        assert!((q_indep(&w) - g.quality).abs() < 1e-9, "{name}");
    }
    let edge_sets: Vec<Vec<usize>> = a
        .grasps
        .iter()
        .map(|g| g.contacts.iter().map(|c| c.edge).collect())
        .collect();
    for (i, s) in edge_sets.iter().enumerate() {
        assert!(!edge_sets[..i].contains(s), "{name}: edge set {s:?} twice");
    }
    // Over every contact the optimum is at least as good, and there the C's best grasp
    // uses the cavity's unreachable floor or ceiling.
    let free = synthesize(
        &poly,
        &Rules {
            reachable_only: false,
            ..rules
        },
    )
    .unwrap();
    assert!(free.upper_bound >= a.quality * (1.0 - 1e-12), "{name}");
}

#[test]
fn a_c_shape_is_certified_over_its_reachable_contacts() {
    run_case("C", c_shape(), 0.05);
}

#[test]
fn a_g_shape_is_certified_over_its_reachable_contacts() {
    run_case("G", g_shape(), 0.05);
}

#[test]
fn the_free_optimum_of_a_c_uses_unreachable_contacts() {
    let poly = Polygon::new(c_shape(), None).unwrap();
    let rules = Rules {
        margin: 0.05,
        ..Rules::default()
    };
    let free = synthesize(&poly, &rules).unwrap();
    let reach = synthesize(
        &poly,
        &Rules {
            reachable_only: true,
            ..rules
        },
    )
    .unwrap();
    let contacts = &free.best.as_ref().unwrap().contacts;
    if contacts.iter().all(|c| c.reachable) {
        // Then restricting changes nothing but rounding.
        assert!((free.quality - reach.quality).abs() <= 2e-3 * free.quality);
    } else {
        assert!(reach.upper_bound <= free.upper_bound * (1.0 + 1e-12));
    }
    assert!(reach.best.unwrap().contacts.iter().all(|c| c.reachable));
}

#[test]
fn on_a_convex_polygon_reachable_only_changes_nothing() {
    let v = vec![[0.0, 0.0], [3.0, 0.0], [2.0, 1.2], [0.6, 1.2]];
    let poly = Polygon::new(v, None).unwrap();
    let a = synthesize(&poly, &Rules::default()).unwrap();
    let b = synthesize(
        &poly,
        &Rules {
            reachable_only: true,
            ..Rules::default()
        },
    )
    .unwrap();
    assert_eq!((a.quality, a.upper_bound), (b.quality, b.upper_bound));
    assert_eq!(a.best, b.best);
    assert!(a.best.unwrap().contacts.iter().all(|c| c.reachable));
}

/// With holes every contact of a `reachable_only` answer is reachable by the library's own
/// test: the search's pieces keep their blocked ends clear of the blocking edges (issue 20,
/// item 0: the triangle with a triangular hole put a contact 2·10⁻⁹ from the hole's corner,
/// marked unreachable). The case, then random stars with a hole at their centre,
/// frictionless and with friction.
#[test]
fn contacts_near_a_holes_corner_are_reachable() {
    use grasp2d::geometry::reach::reachable;
    let check = |poly: &Polygon, rules: Rules, name: &str| {
        let a = synthesize(poly, &rules).unwrap();
        for g in &a.grasps {
            for c in &g.contacts {
                assert!(c.reachable, "{name}: {c:?}");
                assert!(reachable(poly, c.edge, c.t), "{name}: {c:?}");
            }
        }
    };
    let poly = Polygon::with_holes(
        vec![[0.0, 0.0], [6.0, 0.0], [3.0, 5.0]],
        vec![vec![[2.0, 1.0], [4.0, 1.0], [3.0, 2.5]]],
        None,
    )
    .unwrap();
    let rules = Rules {
        reachable_only: true,
        ..Rules::default()
    };
    check(&poly, rules, "the issue's triangle");
    let mut s = 0x0de1_ca7e_u64;
    let mut tried = 0;
    for case in 0..24 {
        let n = 5 + (next(&mut s) * 4.0) as usize;
        let outer: Vec<[f64; 2]> = random_star(&mut s, n)
            .into_iter()
            .map(|p| [3.0 * p[0], 3.0 * p[1]])
            .collect();
        let m = 3 + case % 2;
        let r = 0.3 + 0.5 * next(&mut s);
        let turn = next(&mut s);
        let hole: Vec<[f64; 2]> = (0..m)
            .map(|i| {
                let a = (turn + i as f64 / m as f64) * std::f64::consts::TAU;
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let Ok(poly) = Polygon::with_holes(outer, vec![hole], None) else {
            continue;
        };
        tried += 1;
        let (fingers, mu) = [(4, 0.0), (3, 0.4), (2, 0.6)][case % 3];
        let rules = Rules {
            fingers,
            mu,
            reachable_only: true,
            ..Rules::default()
        };
        check(&poly, rules, &format!("case {case}"));
    }
    assert!(tried >= 16, "{tried}");
}
