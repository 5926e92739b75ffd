//! Translation invariance of the polygon model (issue 8, item 3), fixed seeds.
//!
//! A polygon moved by a shift `s` must give the same area, centroid − s, orientation, edge
//! directions α, edge torques τ and grasp quality Q as the unmoved polygon, up to the
//! resolution its coordinates have left. Adding `s` rounds every coordinate to a multiple of
//! ulp(|s|) ≈ 2.2·10⁻¹⁶·|s|: a shift of 10¹² on an object of size 1 leaves only ~10⁻⁴ of
//! resolution, so no answer can be better than that. The tests therefore scale the object
//! with the shift (size L ≥ 10⁻³·|s|) and measure every error in units of
//!
//!   u = ε·(|s|∞ + L)/L      (ε = 2⁻⁵², the relative resolution of the moved coordinates
//!                            with respect to the object's size; u ≤ 2.2·10⁻¹³ here),
//!
//! allowing [`C`]·u (lengths, relative to L), [`C`]·u·L/ℓ for the direction of an edge of
//! length ℓ (its end points move by ~u·L), and [`C`]·u·L²/(ℓ·d) for the fourth finger's
//! parameter t. C = 10⁴ covers the n-term sums (area, centroid), the conditioning of
//! Q and of the fourth finger's optimum, with a margin; the errors measured with the
//! relative computation are below 10²·u. Before the fix the same cases were off by up to 100 %
//! (wrong orientation, "has zero area", centroids off by more than the object).
//! Coordinates stay within the documents' bound |x| ≤ 10¹² (README, "Limits").

use grasp2d::geometry::wrench::wrench;
use grasp2d::metrics::quality::quality;
use grasp2d::{Point, Polygon};
use grasp2d_json::run;
use serde_json::{json, Value};
use std::f64::consts::{PI, TAU};

#[path = "../../grasp2d/src/test_rng.rs"]
mod rng;
use rng::Rng;

/// Allowed error in units of `u` (see the module documentation).
const C: f64 = 1e4;

const OCTAGON: [Point; 8] = [
    [-1.403, -0.352],
    [-1.402, 0.647],
    [-0.276, 0.975],
    [0.296, 2.247],
    [0.797, 1.447],
    [0.295, 0.148],
    [2.195, -1.154],
    [-0.604, -1.151],
];

/// A star-shaped polygon about the origin: angles with jitter, radii in [0.4, 1]·size.
fn star(rng: &mut Rng, size: f64) -> Vec<Point> {
    let n = 3 + rng.below(14);
    (0..n)
        .map(|k| {
            let a = TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = size * rng.range(0.4, 1.0);
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// A convex polygon: sorted random angles on a rotated ellipse.
fn convex(rng: &mut Rng, size: f64) -> Vec<Point> {
    let n = 3 + rng.below(20);
    let mut angles: Vec<f64> = (0..n)
        .map(|k| TAU * (k as f64 + rng.range(0.0, 0.8)) / n as f64)
        .collect();
    angles.sort_by(f64::total_cmp);
    let (ax, ay, rot) = (size, size * rng.range(0.2, 1.0), rng.range(0.0, PI));
    angles
        .iter()
        .map(|a| {
            let (x, y) = (ax * a.cos(), ay * a.sin());
            [x * rot.cos() - y * rot.sin(), x * rot.sin() + y * rot.cos()]
        })
        .collect()
}

/// A rotated rectangle `size` × `size·aspect`, aspect down to 10⁻³.
fn thin_rectangle(rng: &mut Rng, size: f64) -> Vec<Point> {
    let h = size * 10f64.powf(rng.range(-3.0, -1.0));
    let rot = rng.range(0.0, PI);
    [[0.0, 0.0], [size, 0.0], [size, h], [0.0, h]]
        .iter()
        .map(|&[x, y]| [x * rot.cos() - y * rot.sin(), x * rot.sin() + y * rot.cos()])
        .collect()
}

fn octagon(size: f64) -> Vec<Point> {
    OCTAGON.iter().map(|&[x, y]| [x * size, y * size]).collect()
}

fn shifted(v: &[Point], s: Point) -> Vec<Point> {
    v.iter().map(|&[x, y]| [x + s[0], y + s[1]]).collect()
}

fn angle_diff(a: f64, b: f64) -> f64 {
    ((a - b + PI).rem_euclid(TAU) - PI).abs()
}

/// The object size L: the largest distance between two vertices' coordinates.
fn extent(v: &[Point]) -> f64 {
    let span = |k: usize| {
        let lo = v.iter().map(|p| p[k]).fold(f64::MAX, f64::min);
        let hi = v.iter().map(|p| p[k]).fold(f64::MIN, f64::max);
        hi - lo
    };
    span(0).max(span(1))
}

/// Fixed contacts: four (edge, t) pairs, and the λ that makes Q independent of the size.
fn contacts(rng: &mut Rng, n: usize) -> Vec<(usize, f64)> {
    (0..4)
        .map(|_| (rng.below(n), rng.range(0.05, 0.95)))
        .collect()
}

fn lambda_for(size: f64) -> f64 {
    (1.0 / size).clamp(1e-9, 1e9)
}

fn q_of(poly: &Polygon, cs: &[(usize, f64)], lambda: f64) -> f64 {
    let w: Vec<_> = cs
        .iter()
        .map(|&(i, t)| {
            let e = poly.edge(i);
            wrench(e.alpha, e.tau_at(t), lambda)
        })
        .collect();
    quality(&w).expect("finite wrenches")
}

/// Compare the polygon `v` with its copy moved by `s`; `u` as in the module documentation.
fn compare(v: &[Point], s: Point, rng: &mut Rng, what: &str) {
    let Ok(p0) = Polygon::new(v.to_vec(), None) else {
        return; // the random generator made an invalid polygon (collinear corner): skip it
    };
    let moved = shifted(v, s);
    let size = extent(v);
    let u = f64::EPSILON * (s[0].abs().max(s[1].abs()) + size) / size;
    let p1 = Polygon::new(moved.clone(), None)
        .unwrap_or_else(|e| panic!("{what}: moved by {s:?}: {e} (unmoved is valid)"));
    let ctx = format!(
        "{what}, n = {}, size {size:e}, shift {s:?}, u = {u:e}",
        v.len()
    );
    assert_eq!(
        p0.is_counter_clockwise(),
        p1.is_counter_clockwise(),
        "{ctx}: orientation"
    );
    let da = (p1.area() - p0.area()).abs() / (size * size);
    assert!(da <= C * u, "{ctx}: area {} vs {}", p1.area(), p0.area());
    let (c0, c1) = (p0.center_of_mass(), p1.center_of_mass());
    for k in 0..2 {
        let d = ((c1[k] - s[k]) - c0[k]).abs() / size;
        assert!(d <= C * u, "{ctx}: centroid {c1:?} − shift vs {c0:?}");
    }
    for i in 0..v.len() {
        let (e0, e1) = (p0.edge(i), p1.edge(i));
        let rel = size / e0.length;
        assert!(
            angle_diff(e0.alpha, e1.alpha) <= C * u * rel,
            "{ctx}: edge {i} alpha {} vs {}",
            e1.alpha,
            e0.alpha
        );
        for (a, b, name) in [
            (e0.tau_start, e1.tau_start, "tau_start"),
            (e0.tau_end, e1.tau_end, "tau_end"),
        ] {
            assert!(
                (a - b).abs() <= C * u * rel * size,
                "{ctx}: edge {i} {name} {b} vs {a}"
            );
        }
    }
    let lambda = lambda_for(size);
    for _ in 0..3 {
        let cs = contacts(rng, v.len());
        let (q0, q1) = (q_of(&p0, &cs, lambda), q_of(&p1, &cs, lambda));
        // With λ = 1/L the wrenches are of size 1 and Q moves with them.
        let rel = cs
            .iter()
            .map(|&(i, _)| size / p0.edge(i).length)
            .fold(1.0, f64::max);
        assert!(
            (q0 - q1).abs() <= C * u * rel,
            "{ctx}: Q of {cs:?}: {q1} vs {q0}"
        );
    }
    fourth_finger(v, &moved, s, size, rng, &ctx, u);
}

/// The polygon-level fourth finger (the JSON path the CLI and Python use) on both copies.
fn fourth_finger(
    v: &[Point],
    moved: &[Point],
    s: Point,
    size: f64,
    rng: &mut Rng,
    ctx: &str,
    u: f64,
) {
    let n = v.len();
    let cs = contacts(rng, n);
    let doc = |poly: &[Point]| {
        json!({
            "polygon": poly,
            "fingers": cs[..3].iter().map(|&(e, t)| json!({"edge": e, "t": t})).collect::<Vec<_>>(),
            "fourth_edge": cs[3].0,
            "lambda": lambda_for(size),
        })
        .to_string()
    };
    let a0: Value = serde_json::from_str(&run("fourth-finger", &doc(v)).expect("unmoved")).unwrap();
    let a1: Value = serde_json::from_str(
        &run("fourth-finger", &doc(moved)).unwrap_or_else(|e| panic!("{ctx}: {e}")),
    )
    .unwrap();
    let rel = cs
        .iter()
        .map(|&(i, _)| size / (v[(i + 1) % n][0] - v[i][0]).hypot(v[(i + 1) % n][1] - v[i][1]))
        .fold(1.0, f64::max);
    let (q0, q1) = (
        a0["quality"].as_f64().unwrap(),
        a1["quality"].as_f64().unwrap(),
    );
    assert!(
        (q0 - q1).abs() <= C * u * rel,
        "{ctx}: fourth finger {cs:?}: Q {q1} vs {q0}"
    );
    // The optimum's position is well conditioned only away from ties and from Q = 0.
    if q0 > 1e-3 && a0["uncertain"] == false && a1["uncertain"] == false {
        let (t0, t1) = (a0["t"].as_f64().unwrap(), a1["t"].as_f64().unwrap());
        let p0 = &a0["point"];
        let p1 = &a1["point"];
        if (t0 - t1).abs() <= C * u * rel * rel / q0 {
            for k in 0..2 {
                let d = ((p1[k].as_f64().unwrap() - s[k]) - p0[k].as_f64().unwrap()).abs();
                assert!(
                    d <= C * u * rel * size / q0 + C * u * size,
                    "{ctx}: point {p1} vs {p0}"
                );
            }
        } else {
            panic!("{ctx}: fourth finger {cs:?}: t {t1} vs {t0} (Q {q0})");
        }
    }
}

/// A shift of magnitude up to 9.9·10¹¹ in a random direction and an object size of
/// 10⁻³…10⁻²·|s| (at least 1), so that coordinates stay within 10¹².
fn shift_and_size(rng: &mut Rng, max_exp: f64) -> (Point, f64) {
    let m = 10f64.powf(rng.range(0.0, max_exp)).min(9.9e11);
    let a = rng.range(0.0, TAU);
    let size = (m * 10f64.powf(rng.range(-3.0, -2.0))).max(1.0);
    ([m * a.cos(), m * a.sin()], size)
}

#[test]
fn random_polygons_are_translation_invariant() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for case in 0..600 {
        let (s, size) = shift_and_size(&mut rng, 12.0);
        let mut v = match case % 4 {
            0 => star(&mut rng, size),
            1 => convex(&mut rng, size),
            2 => thin_rectangle(&mut rng, size),
            _ => octagon(size),
        };
        if rng.next() < 0.5 {
            v.reverse();
        }
        compare(&v, s, &mut rng, &format!("case {case}"));
    }
}

#[test]
fn large_shifts_of_unit_size_objects_keep_their_resolution() {
    // An object of size 1 moved by 10⁸…10¹²: the coordinates keep ~ε·|s| of resolution, and
    // the answers are as good as that (u is large here, up to 2·10⁻⁴, but never wrong).
    let mut rng = Rng(12345);
    for case in 0..200 {
        let m = 10f64.powf(rng.range(8.0, 12.0)).min(9.9e11);
        let a = rng.range(0.0, TAU);
        let s = [m * a.cos(), m * a.sin()];
        let v = match case % 3 {
            0 => convex(&mut rng, 1.0),
            1 => octagon(1.0),
            _ => star(&mut rng, 1.0),
        };
        let p0 = match Polygon::new(v.clone(), None) {
            Ok(p) => p,
            Err(_) => continue,
        };
        let p1 = Polygon::new(shifted(&v, s), None)
            .unwrap_or_else(|e| panic!("case {case}, shift {s:?}: {e}"));
        let u = f64::EPSILON * m;
        assert_eq!(p0.is_counter_clockwise(), p1.is_counter_clockwise());
        assert!((p0.area() - p1.area()).abs() <= 100.0 * u, "case {case}");
        for (k, sk) in s.iter().enumerate() {
            let d = (p1.center_of_mass()[k] - sk) - p0.center_of_mass()[k];
            assert!(d.abs() <= 100.0 * u, "case {case}: centroid off by {d}");
        }
    }
}

#[test]
fn octagon_at_5e8_keeps_its_quality() {
    // Issue 8, item 3: the README octagon with the default centre of mass, moved by
    // (5·10⁸, 5·10⁸), gave Q = 0.03817 instead of 0.06353 (with λ = 1, the default then).
    let doc = |s: f64| {
        json!({
            "polygon": shifted(&OCTAGON, [s, s]),
            "fingers": [{"edge": 0, "t": 0.5}, {"edge": 4, "t": 0.5}, {"edge": 6, "t": 0.4}],
            "fourth_edge": 5,
            "lambda": 1,
        })
        .to_string()
    };
    let a0: Value = serde_json::from_str(&run("fourth-finger", &doc(0.0)).unwrap()).unwrap();
    let a1: Value = serde_json::from_str(&run("fourth-finger", &doc(5e8)).unwrap()).unwrap();
    let (q0, q1) = (
        a0["quality"].as_f64().unwrap(),
        a1["quality"].as_f64().unwrap(),
    );
    assert!((q0 - 0.06353).abs() < 1e-5, "{q0}");
    // u = ε·5·10⁸/3.4 ≈ 3·10⁻⁸.
    assert!((q1 - q0).abs() < 1e-5, "{q1} vs {q0}");
    assert!((a1["t"].as_f64().unwrap() - a0["t"].as_f64().unwrap()).abs() < 1e-5);
    for k in 0..2 {
        let d = a1["point"][k].as_f64().unwrap() - 5e8 - a0["point"][k].as_f64().unwrap();
        assert!(d.abs() < 1e-5, "{}", a1["point"]);
    }
    assert_eq!(a1["feasible"], true);
}

#[test]
fn rectangle_at_1e9_has_its_area() {
    // Issue 8, item 3: the 2×1 rectangle at (10⁹, 10⁹) "has zero area".
    let s = 1e9;
    let p = Polygon::new(
        vec![[s, s], [s + 2.0, s], [s + 2.0, s + 1.0], [s, s + 1.0]],
        None,
    )
    .unwrap();
    assert_eq!(p.area(), 2.0);
    assert_eq!(p.center_of_mass(), [s + 1.0, s + 0.5]);
    assert!(p.is_counter_clockwise());
    // Inward normals: up on the bottom edge, torques as at the origin.
    let e = p.edge(0);
    assert!((e.alpha - PI / 2.0).abs() < 1e-15);
    assert_eq!((e.tau_start, e.tau_end), (-1.0, 1.0));
    // Reversed: clockwise, same normals.
    let mut v = p.vertices().to_vec();
    v.reverse();
    let r = Polygon::new(v, None).unwrap();
    assert!(!r.is_counter_clockwise());
    assert_eq!(r.center_of_mass(), [s + 1.0, s + 0.5]);
    assert!((r.edge(2).alpha - PI / 2.0).abs() < 1e-15);
}

#[test]
fn validation_is_relative_to_the_polygon() {
    // Far from the origin, the rejections are the same as at the origin.
    let s = [3e11, -7e11];
    let err = |v: &[Point]| Polygon::new(shifted(v, s), None).unwrap_err().to_string();
    assert!(err(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [1.0, 0.0]]).contains("repeats vertex 1"));
    assert!(err(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [1.0, 1.0]]).contains("collinear"));
    assert!(err(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]).contains("not simple"));
    assert!(err(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]).contains("collinear"));
    // A small object far away is still valid, at the resolution of its coordinates (ulp 1.2e-4).
    let tiny = [[0.0, 0.0], [0.01, 0.0], [0.01, 0.005], [0.0, 0.005]];
    let p = Polygon::new(shifted(&tiny, s), None).unwrap();
    assert!((p.area() - 5e-5).abs() < 5e-5 * 0.1);
}
