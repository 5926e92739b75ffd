//! The gripper module against brute forces written here (fixed seeds):
//!
//! * `min_mu` against the project's exact force-closure decision (`metrics::check::check` on
//!   four primitive wrenches built here from the physics: unit forces along the cone's edges,
//!   torque (p − c) × f) at μ*(1 ± 10⁻⁹), against an independent angle formula, on degenerate
//!   pairs, and the GraspNet-style label (the least μ of 0.1, 0.2, …, 1.0 that holds);
//! * the jaws' contacts against the crossings of the closing line with every edge of every ring;
//! * the jaw synthesis against a dense search over the closing line's angle and offset, and
//!   against the two-finger friction synthesis on convex outlines with no opening limit.

use grasp2d::gripper::jaw::touches;
use grasp2d::gripper::{jaw_grasp, min_mu, synthesize_jaw, JawPose, JawRules, ParallelJaw};
use grasp2d::metrics::check::check;
use grasp2d::metrics::quality::quality;
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::{Point, Polygon, Wrench};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

/// The four primitive wrenches of two friction contacts, from the physics (λ = 1).
fn physical_wrenches(p: [Point; 2], normal_angle: [f64; 2], c: Point, mu: f64) -> Vec<Wrench> {
    let phi = mu.atan();
    let mut w = Vec::new();
    for k in 0..2 {
        for s in [-1.0, 1.0] {
            let a = normal_angle[k] + s * phi;
            let f = [a.cos(), a.sin()];
            let r = [p[k][0] - c[0], p[k][1] - c[1]];
            w.push([f[0], f[1], r[0] * f[1] - r[1] * f[0]]);
        }
    }
    w
}

fn closes(p: [Point; 2], na: [f64; 2], c: Point, mu: f64) -> bool {
    check(&physical_wrenches(p, na, c, mu))
        .unwrap()
        .force_closure
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

/// μ* by angles: tan of the larger angle between a normal and the line, squeezing or
/// expanding (whichever needs less), written apart from the library's ratio form.
fn independent_min_mu(p: [Point; 2], na: [f64; 2]) -> Option<f64> {
    let d = [p[1][0] - p[0][0], p[1][1] - p[0][1]];
    let a = d[1].atan2(d[0]);
    let b1 = wrap(na[0] - a).abs();
    let b2 = wrap(na[1] - (a + PI)).abs();
    let b = b1.max(b2).min((PI - b1).max(PI - b2));
    (b < FRAC_PI_2).then(|| b.tan())
}

#[test]
fn min_mu_is_the_threshold_of_force_closure() {
    let mut rng = Rng::new(2201);
    let (mut tested, mut never) = (0, 0);
    for _ in 0..4000 {
        let p = [
            [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
            [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
        ];
        let c = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
        let a = (p[1][1] - p[0][1]).atan2(p[1][0] - p[0][0]);
        // Normals near the segment, some beyond π/2 from it.
        let na = [a + rng.range(-PI, PI), a + PI + rng.range(-PI, PI)];
        let n = |x: f64| [x.cos(), x.sin()];
        let got = min_mu(p[0], n(na[0]), p[1], n(na[1])).unwrap();
        let want = independent_min_mu(p, na);
        match (got, want) {
            (Some(g), Some(w)) => {
                assert!((g - w).abs() <= 1e-9 * w.max(1e-6), "{g} vs {w}");
                assert!(closes(p, na, c, g * (1.0 + 1e-9)), "{p:?} {na:?} μ* {g}");
                assert!(!closes(p, na, c, g * (1.0 - 1e-9)), "{p:?} {na:?} μ* {g}");
                tested += 1;
            }
            (None, None) => {
                assert!(!closes(p, na, c, 1e6), "{p:?} {na:?}");
                never += 1;
            }
            _ => panic!("{got:?} vs {want:?} at {p:?} {na:?}"),
        }
    }
    assert!(tested > 1000 && never > 500, "{tested} {never}");
}

#[test]
fn min_mu_degenerate_pairs() {
    let c = [0.3, 0.1];
    // Coincident points: no μ; the decision agrees.
    let p = [[0.5, 0.5], [0.5, 0.5]];
    assert_eq!(min_mu(p[0], [1.0, 0.0], p[1], [-1.0, 0.0]).unwrap(), None);
    assert!(!closes(p, [0.0, PI], c, 100.0));
    // Parallel edges, contacts facing: μ* = 0, an infimum.
    let p = [[0.0, 0.2], [1.0, 0.2]];
    assert_eq!(
        min_mu(p[0], [1.0, 0.0], p[1], [-1.0, 0.0]).unwrap(),
        Some(0.0)
    );
    assert!(closes(p, [0.0, PI], c, 1e-9));
    assert!(!closes(p, [0.0, PI], c, 0.0));
    // A normal at exactly π/2 from the segment: no μ.
    assert_eq!(min_mu(p[0], [0.0, 1.0], p[1], [-1.0, 0.0]).unwrap(), None);
    assert!(!closes(p, [FRAC_PI_2, PI], c, 1e6));
    // A 45° pinch: μ* = 1 (tan π/4), exact by the ratio form.
    let p = [[0.0, 0.0], [1.0, 1.0]];
    assert_eq!(
        min_mu(p[0], [1.0, 0.0], p[1], [-1.0, 0.0]).unwrap(),
        Some(1.0)
    );
}

#[test]
fn graspnet_label_is_mu_star_rounded_up() {
    // GraspNet labels a grasp with the least μ of 0.1, 0.2, …, 1.0 under which it is force
    // closure; with μ* exact that is the first step strictly above μ*.
    let mut rng = Rng::new(2202);
    let mut labelled = 0;
    for _ in 0..1000 {
        let p = [
            [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
            [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)],
        ];
        let c = [rng.range(-0.5, 0.5), rng.range(-0.5, 0.5)];
        let a = (p[1][1] - p[0][1]).atan2(p[1][0] - p[0][0]);
        let na = [a + rng.range(-0.9, 0.9), a + PI + rng.range(-0.9, 0.9)];
        let n = |x: f64| [x.cos(), x.sin()];
        let star = min_mu(p[0], n(na[0]), p[1], n(na[1])).unwrap();
        let scanned = (1..=10).find(|&k| closes(p, na, c, k as f64 / 10.0));
        let from_star = star.and_then(|m| {
            let k = (m * 10.0).floor() as usize + 1;
            (k <= 10).then_some(k)
        });
        assert_eq!(scanned, from_star, "μ* {star:?}");
        labelled += scanned.is_some() as usize;
    }
    assert!(labelled > 300);
}

/// A random star-shaped outline (`n` vertices), with a small square hole about the origin
/// when `hole`.
fn star(rng: &mut Rng, n: usize, hole: bool, deep: f64) -> Polygon {
    // Jittered angles: gaps below π, so the outline is star-shaped about the origin.
    let angles: Vec<f64> = (0..n)
        .map(|k| (k as f64 + rng.range(0.15, 0.85)) * TAU / n as f64)
        .collect();
    let v: Vec<Point> = angles
        .iter()
        .map(|&a| {
            let r = rng.range(1.0 - deep, 1.0);
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    if hole {
        let h = 0.1;
        let sq = vec![[-h, -h], [h, -h], [h, h], [-h, h]];
        // A hole the edges come too close to is left out.
        Polygon::with_holes(v.clone(), vec![sq], None)
            .or_else(|_| Polygon::new(v, None))
            .unwrap()
    } else {
        Polygon::new(v, None).unwrap()
    }
}

fn rings(poly: &Polygon) -> Vec<Vec<Point>> {
    let mut r = vec![poly.vertices().to_vec()];
    r.extend(poly.holes().iter().cloned());
    r
}

/// Every crossing of the line {⟨p, w⟩ = offset} with every edge of every ring, as (s, point).
fn brute_crossings(poly: &Polygon, angle: f64, offset: f64) -> Vec<(f64, Point)> {
    let u = [angle.cos(), angle.sin()];
    let w = [-u[1], u[0]];
    let mut out = Vec::new();
    for ring in rings(poly) {
        for k in 0..ring.len() {
            let (a, b) = (ring[k], ring[(k + 1) % ring.len()]);
            let ha = a[0] * w[0] + a[1] * w[1] - offset;
            let hb = b[0] * w[0] + b[1] * w[1] - offset;
            if (ha <= 0.0 && hb >= 0.0) || (ha >= 0.0 && hb <= 0.0) {
                if ha == hb {
                    continue;
                }
                let t = ha / (ha - hb);
                let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                out.push((p[0] * u[0] + p[1] * u[1], p));
            }
        }
    }
    out
}

#[test]
fn jaws_touch_at_the_extreme_crossings() {
    let mut rng = Rng::new(2203);
    let mut hit = 0;
    for case in 0..300 {
        let poly = star(&mut rng, 5 + case % 9, case % 3 == 0, 0.6);
        for _ in 0..20 {
            let angle = rng.range(-PI, PI);
            let offset = rng.range(-1.1, 1.1);
            let pose = JawPose { angle, offset };
            let got = touches(&poly, &pose).unwrap();
            let brute = brute_crossings(&poly, angle, offset);
            let Some([t1, t2]) = got else {
                assert!(brute.is_empty(), "missed {brute:?}");
                continue;
            };
            hit += 1;
            let lo = brute
                .iter()
                .cloned()
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            let hi = brute
                .iter()
                .cloned()
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            assert!((t1.s - lo.0).abs() < 1e-12 && (t2.s - hi.0).abs() < 1e-12);
            for (t, b) in [(&t1, lo), (&t2, hi)] {
                assert!((t.point[0] - b.1[0]).abs() < 1e-12 && (t.point[1] - b.1[1]).abs() < 1e-12);
                // Each edge listed holds the point, on the exterior.
                for &(e, te) in &t.edges {
                    assert!(e < poly.vertices().len(), "a hole stopped the jaw");
                    let q = poly.edge(e).point_at(te);
                    assert!((q[0] - t.point[0]).abs() < 1e-9 && (q[1] - t.point[1]).abs() < 1e-9);
                }
            }
            let g = jaw_grasp(&poly, &ParallelJaw::new(f64::INFINITY), &pose, 0.4, 1.0).unwrap();
            assert!((g.opening.unwrap() - (hi.0 - lo.0)).abs() < 1e-12);
            // A jaw too narrow is an answer with quality 0 and a reason.
            let narrow = ParallelJaw::new(0.5 * (hi.0 - lo.0));
            if hi.0 > lo.0 {
                let g = jaw_grasp(&poly, &narrow, &pose, 0.4, 1.0).unwrap();
                assert_eq!(g.quality, 0.0);
                assert!(g.reason.unwrap().contains("max_opening"));
            }
        }
    }
    assert!(hit > 3000);
    // A line missing the object.
    let poly = star(&mut rng, 6, false, 0.2);
    let g = jaw_grasp(
        &poly,
        &ParallelJaw::new(3.0),
        &JawPose {
            angle: 0.3,
            offset: 5.0,
        },
        0.4,
        1.0,
    )
    .unwrap();
    assert!(g.contacts.is_empty() && g.quality == 0.0 && g.reason.is_some());
}

/// Does the ray p + s·d (s ≥ 0) meet the segment [a, b]? (Solved as a 2 × 2 system.)
fn ray_hits(p: Point, d: Point, a: Point, b: Point) -> bool {
    let e = [b[0] - a[0], b[1] - a[1]];
    let det = d[0] * (-e[1]) - d[1] * (-e[0]);
    if det.abs() < 1e-15 {
        return false;
    }
    let r = [a[0] - p[0], a[1] - p[1]];
    let s = (r[0] * (-e[1]) - r[1] * (-e[0])) / det;
    let l = (d[0] * r[1] - d[1] * r[0]) / det;
    s >= 0.0 && (0.0..=1.0).contains(&l)
}

/// Q of the jaw grasp on the line (angle, offset), from the test's own crossings and wrenches;
/// 0 outside the opening range or when an approach meets an obstacle.
fn brute_jaw_q_among(
    poly: &Polygon,
    angle: f64,
    offset: f64,
    mu: f64,
    max_open: f64,
    obstacles: &[Vec<Point>],
) -> f64 {
    let u = [angle.cos(), angle.sin()];
    let w = [-u[1], u[0]];
    let v = poly.vertices();
    let n = v.len();
    // Exterior crossings only (holes never hold the extremes), with the edge's inward normal.
    let ccw = poly.is_counter_clockwise();
    let mut xs: Vec<(f64, Point, f64)> = Vec::new();
    for k in 0..n {
        let (a, b) = (v[k], v[(k + 1) % n]);
        let ha = a[0] * w[0] + a[1] * w[1] - offset;
        let hb = b[0] * w[0] + b[1] * w[1] - offset;
        if (ha < 0.0) != (hb < 0.0) && ha != hb {
            let t = ha / (ha - hb);
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let d = [b[0] - a[0], b[1] - a[1]];
            let nrm = if ccw { [-d[1], d[0]] } else { [d[1], -d[0]] };
            xs.push((p[0] * u[0] + p[1] * u[1], p, nrm[1].atan2(nrm[0])));
        }
    }
    if xs.len() < 2 {
        return 0.0;
    }
    let lo = xs
        .iter()
        .cloned()
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap();
    let hi = xs
        .iter()
        .cloned()
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap();
    if hi.0 - lo.0 > max_open {
        return 0.0;
    }
    for r in obstacles {
        for k in 0..r.len() {
            let (a, b) = (r[k], r[(k + 1) % r.len()]);
            if ray_hits(lo.1, [-u[0], -u[1]], a, b) || ray_hits(hi.1, u, a, b) {
                return 0.0;
            }
        }
    }
    let c = poly.center_of_mass();
    quality(&physical_wrenches([lo.1, hi.1], [lo.2, hi.2], c, mu)).unwrap()
}

fn dense_jaw_optimum(poly: &Polygon, mu: f64, max_open: f64) -> f64 {
    dense_jaw_optimum_among(poly, mu, max_open, &[])
}

fn dense_jaw_optimum_among(
    poly: &Polygon,
    mu: f64,
    max_open: f64,
    obstacles: &[Vec<Point>],
) -> f64 {
    let mut best: f64 = 0.0;
    let mut arg = (0.0, 0.0);
    let (na, no) = (240, 100);
    for i in 0..na {
        let angle = PI * (i as f64 + 0.5) / na as f64;
        let w = [-angle.sin(), angle.cos()];
        let hs: Vec<f64> = poly
            .vertices()
            .iter()
            .map(|p| p[0] * w[0] + p[1] * w[1])
            .collect();
        let (lo, hi) = hs
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
        for j in 0..no {
            let offset = lo + (hi - lo) * (j as f64 + 0.5) / no as f64;
            let q = brute_jaw_q_among(poly, angle, offset, mu, max_open, obstacles);
            if q > best {
                best = q;
                arg = (angle, offset);
            }
        }
    }
    if std::env::var("JAW_DEBUG").is_ok() {
        let g = jaw_grasp(
            poly,
            &ParallelJaw::new(max_open),
            &JawPose {
                angle: arg.0,
                offset: arg.1,
            },
            mu,
            1.0,
        )
        .unwrap();
        eprintln!("brute {best} at {arg:?}: {g:?}\npoly {:?}", poly.vertices());
    }
    best
}

#[test]
fn jaw_synthesis_at_or_above_a_dense_search() {
    let mut rng = Rng::new(2204);
    for case in 0..24 {
        let deep = if case % 2 == 0 { 0.0 } else { 0.5 };
        let poly = star(&mut rng, 4 + case % 5, case % 4 == 1, deep);
        let mu = [0.2, 0.5, 1.0][case % 3];
        let max_open = [f64::INFINITY, 1.6, 1.2][case % 3];
        let rules = JawRules::new(
            ParallelJaw {
                max_opening: max_open,
                min_opening: 0.0,
                pad_width: 0.0,
            },
            mu,
        );
        let a = synthesize_jaw(&poly, &rules).unwrap();
        let brute = dense_jaw_optimum(&poly, mu, max_open);
        assert!(a.certified, "case {case}: {a:?}");
        assert!(
            a.upper_bound >= brute * (1.0 - 1e-9),
            "case {case}: {} < {brute}",
            a.upper_bound
        );
        assert!(
            a.quality >= brute * (1.0 - 1e-3) - 1e-12,
            "case {case}: {} < {brute}",
            a.quality
        );
        if let Some(g) = &a.best {
            // The answer is a real jaw grasp: closing again at its pose gives it back.
            let again = jaw_grasp(&poly, &rules.gripper, &g.pose, mu, 1.0).unwrap();
            assert_eq!(again.quality, g.quality);
            assert!(g.opening.unwrap() <= max_open);
            let [p1, p2] = [g.contacts[0].point, g.contacts[1].point];
            let d = ((p1[0] - p2[0]).powi(2) + (p1[1] - p2[1]).powi(2)).sqrt();
            assert!((d - g.opening.unwrap()).abs() < 1e-9);
            assert!(g.min_mu.unwrap() < mu);
        } else {
            assert_eq!(brute, 0.0, "case {case}");
        }
    }
}

#[test]
fn convex_jaw_optimum_is_the_two_finger_optimum() {
    let mut rng = Rng::new(2205);
    for case in 0..12 {
        let poly = star(&mut rng, 4 + case % 6, false, 0.0);
        let mu = [0.3, 0.6][case % 2];
        let jaw =
            synthesize_jaw(&poly, &JawRules::new(ParallelJaw::new(f64::INFINITY), mu)).unwrap();
        let two = synthesize(
            &poly,
            &Rules {
                fingers: 2,
                mu,
                ..Rules::default()
            },
        )
        .unwrap();
        assert!(jaw.certified && two.certified);
        let scale = jaw.quality.max(two.quality);
        assert!(
            (jaw.quality - two.quality).abs() <= 2e-3 * scale,
            "case {case}: jaw {} vs two fingers {}",
            jaw.quality,
            two.quality
        );
        assert!(jaw.upper_bound >= two.quality * (1.0 - 1e-9));
        assert!(two.upper_bound >= jaw.quality * (1.0 - 1e-9));
    }
}

/// The least μ* over a dense grid of finger pairs on distinct edges (every ring).
fn dense_least_friction(poly: &Polygon) -> f64 {
    let n = poly.len();
    let k = 40;
    let mut best = f64::INFINITY;
    for i in 0..n {
        for j in i + 1..n {
            let (ei, ej) = (poly.edge(i), poly.edge(j));
            for a in 0..=k {
                for b in 0..=k {
                    let (ta, tb) = (a as f64 / k as f64, b as f64 / k as f64);
                    let p = [ei.point_at(ta), ej.point_at(tb)];
                    if let Some(m) = independent_min_mu(p, [ei.alpha, ej.alpha]) {
                        best = best.min(m);
                    }
                }
            }
        }
    }
    best
}

/// The least μ* of the jaw grasps over a dense grid of closing lines within the opening.
fn dense_jaw_least_friction(poly: &Polygon, max_open: f64) -> f64 {
    let v = poly.vertices();
    let n = v.len();
    let ccw = poly.is_counter_clockwise();
    let mut best = f64::INFINITY;
    for ia in 0..240 {
        let angle = PI * (ia as f64 + 0.5) / 240.0;
        let u = [angle.cos(), angle.sin()];
        let w = [-u[1], u[0]];
        let hs: Vec<f64> = v.iter().map(|p| p[0] * w[0] + p[1] * w[1]).collect();
        let (lo, hi) = hs
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), &x| (l.min(x), h.max(x)));
        for io in 0..100 {
            let offset = lo + (hi - lo) * (io as f64 + 0.5) / 100.0;
            let mut xs: Vec<(f64, Point, f64)> = Vec::new();
            for k in 0..n {
                let (a, b) = (v[k], v[(k + 1) % n]);
                let ha = a[0] * w[0] + a[1] * w[1] - offset;
                let hb = b[0] * w[0] + b[1] * w[1] - offset;
                if (ha < 0.0) != (hb < 0.0) && ha != hb {
                    let t = ha / (ha - hb);
                    let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                    let d = [b[0] - a[0], b[1] - a[1]];
                    let nrm = if ccw { [-d[1], d[0]] } else { [d[1], -d[0]] };
                    xs.push((p[0] * u[0] + p[1] * u[1], p, nrm[1].atan2(nrm[0])));
                }
            }
            if xs.len() < 2 {
                continue;
            }
            let l = xs
                .iter()
                .cloned()
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            let h = xs
                .iter()
                .cloned()
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .unwrap();
            if h.0 - l.0 > max_open {
                continue;
            }
            if let Some(m) = independent_min_mu([l.1, h.1], [l.2, h.2]) {
                best = best.min(m);
            }
        }
    }
    best
}

#[test]
fn least_friction_at_or_below_a_dense_search() {
    use grasp2d::gripper::least_friction::{least_friction, LeastFrictionRules};
    let mut rng = Rng::new(2206);
    for case in 0..16 {
        let poly = star(&mut rng, 4 + case % 5, case % 4 == 1, [0.0, 0.5][case % 2]);
        let max_open = [f64::INFINITY, 1.5][case % 2];
        for gripper in [None, Some(ParallelJaw::new(max_open))] {
            let rules = LeastFrictionRules {
                gripper,
                obstacles: Default::default(),
                mu: 0.5,
                lambda: 1.0,
                tolerance: 1e-3,
                time_limit: None,
            };
            let a = least_friction(&poly, &rules, &grasp2d::cancel::NEVER).unwrap();
            let brute = match gripper {
                None => dense_least_friction(&poly),
                Some(_) => dense_jaw_least_friction(&poly, max_open),
            };
            assert!(a.certified, "case {case} {gripper:?}: {a:?}");
            assert!(
                a.lower_bound <= brute * (1.0 + 1e-9),
                "case {case}: {} > {brute}",
                a.lower_bound
            );
            let m = a.min_mu.unwrap();
            assert!(
                m <= brute / (1.0 - 1e-3) + 1e-12,
                "case {case} {gripper:?}: {m} > {brute}"
            );
            // The contacts really need μ*.
            let [c1, c2] = [a.contacts[0], a.contacts[1]];
            let again = grasp2d::gripper::min_mu_on_edges(
                &poly.edge(c1.edge),
                c1.t,
                &poly.edge(c2.edge),
                c2.t,
            )
            .unwrap()
            .unwrap();
            assert!((again - m).abs() <= 1e-12 * m.max(1.0), "{again} vs {m}");
            if let Some(j) = &a.jaw {
                assert!(j.opening.unwrap() <= max_open);
                assert_eq!(j.min_mu, Some(m));
            }
        }
    }
}

#[test]
fn jaw_synthesis_on_cavities_is_certified_and_above_the_dense_search() {
    // A "C" (the cavity's floor and ceiling face each other: expanding pairs, no jaw grasp),
    // an "L", a "U" with a hole in its base, and a comb.
    let shapes: Vec<Polygon> = vec![
        Polygon::new(
            vec![
                [0., 0.],
                [4., 0.],
                [4., 1.],
                [1., 1.],
                [1., 3.],
                [4., 3.],
                [4., 4.],
                [0., 4.],
            ],
            None,
        )
        .unwrap(),
        Polygon::new(
            vec![[0., 0.], [3., 0.], [3., 1.], [1., 1.], [1., 2.5], [0., 2.5]],
            None,
        )
        .unwrap(),
        Polygon::with_holes(
            vec![
                [0., 0.],
                [3., 0.],
                [3., 3.],
                [2., 3.],
                [2., 1.2],
                [1., 1.2],
                [1., 3.],
                [0., 3.],
            ],
            vec![vec![[1.2, 0.3], [1.8, 0.3], [1.8, 0.7], [1.2, 0.7]]],
            None,
        )
        .unwrap(),
        Polygon::new(
            vec![
                [0., 0.],
                [5., 0.],
                [5., 2.],
                [4., 2.],
                [4., 1.],
                [3., 1.],
                [3., 2.],
                [2., 2.],
                [2., 1.],
                [1., 1.],
                [1., 2.],
                [0., 2.],
            ],
            None,
        )
        .unwrap(),
        // A hook: a bar inside the outer arm. Squeezing the bar across is the relaxation's
        // best, but every such line crosses the outer wall too (blocked): without the
        // blocked test the search does not certify (534 493 boxes in 5 s, gap 0.31).
        Polygon::new(
            vec![
                [0., 0.],
                [4., 0.],
                [4., 2.],
                [3., 2.],
                [3., 0.5],
                [1., 0.5],
                [1., 1.5],
                [2.5, 1.5],
                [2.5, 2.],
                [0., 2.],
            ],
            None,
        )
        .unwrap(),
    ];
    for (k, poly) in shapes.iter().enumerate() {
        for (mu, max_open) in [(0.4, 3.5), (0.8, 2.2), (0.8, 1.2)] {
            let rules = JawRules::new(ParallelJaw::new(max_open), mu);
            let a = synthesize_jaw(poly, &rules).unwrap();
            let brute = dense_jaw_optimum(poly, mu, max_open);
            assert!(a.certified, "shape {k}: {a:?}");
            assert!(
                a.upper_bound >= brute * (1.0 - 1e-9),
                "shape {k}: {} < {brute}",
                a.upper_bound
            );
            assert!(a.quality >= brute * (1.0 - 1e-3) - 1e-12, "shape {k}");
            assert!(a.infeasible > 0, "shape {k}: the jaw tests dropped nothing");
        }
    }
}

#[test]
fn jaw_synthesis_among_obstacles_at_or_above_a_dense_search() {
    use grasp2d::gripper::{jaw_grasp_among, Obstacles};
    let mut rng = Rng::new(2208);
    let mut blocked_some = 0;
    for case in 0..12 {
        let poly = star(&mut rng, 4 + case % 5, false, [0.0, 0.4][case % 2]);
        // A table under the object, a wall on one side, and a box-shaped neighbour.
        let mut rings = vec![vec![[-3.0, -1.05], [3.0, -1.05]]];
        if case % 3 != 0 {
            let x = rng.range(1.05, 1.4);
            rings.push(vec![[x, -1.0], [x, 1.5]]);
        }
        if case % 2 == 1 {
            let y = rng.range(1.05, 1.3);
            rings.push(vec![[-0.6, y], [0.2, y], [0.2, y + 0.4], [-0.6, y + 0.4]]);
        }
        let mu = [0.3, 0.7][case % 2];
        let mut rules = JawRules::new(ParallelJaw::new(f64::INFINITY), mu);
        rules.obstacles = Obstacles::new(rings.clone()).unwrap();
        let a = synthesize_jaw(&poly, &rules).unwrap();
        let brute = dense_jaw_optimum_among(&poly, mu, f64::INFINITY, &rings);
        let free = dense_jaw_optimum(&poly, mu, f64::INFINITY);
        blocked_some += (brute < free * (1.0 - 1e-3)) as usize;
        // Every jaw blocked: Q 0, and the boxes left about vertices (corner pinches of Q
        // about their width) bound it by little more than rounding.
        let none = a.quality == 0.0 && brute == 0.0 && a.upper_bound < 1e-8;
        assert!(a.certified || none, "case {case}: {a:?}");
        assert!(
            a.upper_bound >= brute * (1.0 - 1e-9),
            "case {case}: {} < {brute}",
            a.upper_bound
        );
        assert!(a.quality >= brute * (1.0 - 1e-3) - 1e-12, "case {case}");
        if let Some(g) = &a.best {
            // Its approach is free: the test's own rays miss every obstacle.
            let u = [g.pose.angle.cos(), g.pose.angle.sin()];
            for r in &rings {
                for k in 0..r.len() {
                    let (p, q) = (r[k], r[(k + 1) % r.len()]);
                    assert!(
                        !ray_hits(g.contacts[0].point, [-u[0], -u[1]], p, q),
                        "case {case}"
                    );
                    assert!(!ray_hits(g.contacts[1].point, u, p, q), "case {case}");
                }
            }
            let again =
                jaw_grasp_among(&poly, &rules.gripper, &g.pose, mu, 1.0, &rules.obstacles).unwrap();
            assert_eq!(again.quality, g.quality);
        }
    }
    assert!(
        blocked_some >= 4,
        "the obstacles changed only {blocked_some} optima"
    );
}

#[test]
fn pads_touch_at_the_extreme_points_within_their_span() {
    use grasp2d::gripper::pads::{pad_grasp, pad_touches};
    let mut rng = Rng::new(2210);
    let mut checked = 0;
    for case in 0..60 {
        let poly = star(&mut rng, 5 + case % 8, case % 3 == 0, 0.5);
        let v = poly.vertices();
        for _ in 0..8 {
            let angle = rng.range(-PI, PI);
            let offset = rng.range(-0.9, 0.9);
            let width = rng.log_range(1e-3, 1.5);
            let pose = JawPose { angle, offset };
            let Some([c1, c2]) = pad_touches(&poly, &pose, width).unwrap() else {
                continue;
            };
            let u = [angle.cos(), angle.sin()];
            let w = [-u[1], u[0]];
            let s = |p: Point| p[0] * u[0] + p[1] * u[1];
            let h = |p: Point| p[0] * w[0] + p[1] * w[1] - offset;
            // Every contact on the boundary, within the span, at the jaw's s.
            for (cs, k) in [(&c1, 0), (&c2, 1)] {
                assert!(!cs.is_empty() && cs.len() <= 2);
                for c in cs.iter() {
                    assert!(h(c.point).abs() <= 0.5 * width + 1e-12);
                    let on = (0..v.len()).any(|i| {
                        let (a, b) = (v[i], v[(i + 1) % v.len()]);
                        let cr = (b[0] - a[0]) * (c.point[1] - a[1])
                            - (b[1] - a[1]) * (c.point[0] - a[0]);
                        cr.abs() <= 1e-12
                            && (c.point[0] - a[0]) * (c.point[0] - b[0]) <= 1e-12
                            && (c.point[1] - a[1]) * (c.point[1] - b[1]) <= 1e-12
                    });
                    assert!(on, "not on the boundary: {c:?}");
                    assert!((s(c.point) - cs[0].s).abs() <= 1e-12);
                    let _ = k;
                }
            }
            // No boundary point of the strip lies beyond either jaw: 301 lines across it.
            for j in 0..=300 {
                let o = offset - 0.5 * width + width * j as f64 / 300.0;
                for (sx, _) in brute_crossings_exterior(&poly, angle, o) {
                    assert!(
                        sx >= c1[0].s - 1e-12 && sx <= c2[0].s + 1e-12,
                        "case {case}"
                    );
                }
            }
            // The grasp: Q of the contacts' primitive wrenches, from the test's physics.
            let g = ParallelJaw {
                max_opening: 10.0,
                min_opening: 0.0,
                pad_width: width,
            };
            let (grasp, normals) = pad_grasp(&poly, &g, &pose, 0.5, 1.0).unwrap();
            let pts: Vec<Point> = grasp.contacts.iter().map(|c| c.point).collect();
            let mut wr = Vec::new();
            for (p, &a) in pts.iter().zip(&normals) {
                for sg in [-1.0, 1.0] {
                    let f = a + sg * 0.5f64.atan();
                    let r = [
                        p[0] - poly.center_of_mass()[0],
                        p[1] - poly.center_of_mass()[1],
                    ];
                    wr.push([f.cos(), f.sin(), r[0] * f.sin() - r[1] * f.cos()]);
                }
            }
            let q = quality(&wr).unwrap();
            assert!(
                (q - grasp.contact_quality).abs() <= 1e-12,
                "{q} vs {}",
                grasp.contact_quality
            );
            checked += 1;
        }
    }
    assert!(checked > 300, "{checked}");
}

/// Crossings of the line with the exterior only, as (s, point).
fn brute_crossings_exterior(poly: &Polygon, angle: f64, offset: f64) -> Vec<(f64, Point)> {
    let holes_free = Polygon::new(poly.vertices().to_vec(), None).unwrap();
    brute_crossings(&holes_free, angle, offset)
}

#[test]
fn flat_pads_on_flat_sides_are_line_contacts() {
    use grasp2d::gripper::pads::pad_grasp;
    // A unit square squeezed along x by pads 2 wide: each pad lies flat on a whole side, two
    // contacts at its corners with the side's normal; force closure for every μ > 0.
    let sq = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None).unwrap();
    let g = ParallelJaw {
        max_opening: 2.0,
        min_opening: 0.0,
        pad_width: 2.0,
    };
    let pose = JawPose {
        angle: 0.0,
        offset: 0.5,
    };
    let (grasp, normals) = pad_grasp(&sq, &g, &pose, 0.1, 1.0).unwrap();
    let pts: Vec<Point> = grasp.contacts.iter().map(|c| c.point).collect();
    assert_eq!(pts, vec![[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [1.0, 1.0]]);
    for (k, a) in normals.iter().enumerate() {
        let want = if k < 2 { 0.0 } else { PI };
        assert!(wrap(a - want).abs() < 1e-12, "{normals:?}");
    }
    assert!(grasp.quality > 0.0);
    assert!(grasp.min_mu.unwrap() < 1e-12, "{:?}", grasp.min_mu);
    // A point pad there needs friction to hold the same line.
    let point = jaw_grasp(&sq, &ParallelJaw::new(2.0), &pose, 0.1, 1.0).unwrap();
    assert!(grasp.quality > point.quality);
    // A vertex on a pad takes the pad's normal: a wedge's tip pointing at jaw 1.
    let wedge = Polygon::new(vec![[0.0, 0.0], [2.0, -1.0], [2.0, 1.0]], None).unwrap();
    let g = ParallelJaw {
        max_opening: 3.0,
        min_opening: 0.0,
        pad_width: 0.5,
    };
    let (grasp, normals) = pad_grasp(
        &wedge,
        &g,
        &JawPose {
            angle: 0.0,
            offset: 0.0,
        },
        0.3,
        1.0,
    )
    .unwrap();
    let pts: Vec<Point> = grasp.contacts.iter().map(|c| c.point).collect();
    assert_eq!(pts[0], [0.0, 0.0]);
    assert!(normals[0].abs() < 1e-15, "{normals:?}");
    assert_eq!(&pts[1..], &[[2.0, -0.25], [2.0, 0.25]]);
    assert!(grasp.quality > 0.0 && grasp.opening == Some(2.0));
}
