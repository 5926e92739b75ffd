//! The unit of length drops out (issue 10, "Units"; docs/conventions.md, "Units").
//!
//! With the default `"lambda": "auto"` (λ = 1/r_max), a polygon-form document and its copy
//! scaled by 10^k (k = −3..=3), rotated and translated, with its contact points moved alike,
//! (by up to 5 times its size) give the same Q, the same optimal fourth-finger parameter t and contact points that are
//! the moved ones: `fourth-finger` and `check` on random star-shaped polygons (fixed seeds),
//! contacts as `{"edge", "t"}` and as `{"point"}`. Q agrees to 10⁻⁹ relative, t to 10⁻⁹ and
//! points to 10⁻⁹ of the object's size. The same comparison with `"lambda": 1` must fail
//! (Q changes with the unit), so the property is not vacuous. The λ the answers report is
//! checked against r_max computed here from the vertices, and the `check` Q against the
//! quality of wrenches built here with that λ.

use grasp2d::geometry::wrench::wrench;
use grasp2d::metrics::quality::quality;
use grasp2d::{Point, Polygon};
use grasp2d_json::run;
use serde_json::{json, Value};
use std::f64::consts::TAU;

#[path = "../../grasp2d/src/test_rng.rs"]
mod rng;
use rng::Rng;

/// A star-shaped polygon about a random centre, 4–16 vertices, radii in [0.4, 1].
fn star(rng: &mut Rng) -> Vec<Point> {
    let n = 4 + rng.below(13);
    let c = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
    (0..n)
        .map(|k| {
            let a = TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = rng.range(0.4, 1.0);
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

/// A similarity: scale s, rotation θ, then translation d.
#[derive(Clone, Copy)]
struct Move {
    s: f64,
    theta: f64,
    d: Point,
}

impl Move {
    fn apply(&self, p: Point) -> Point {
        let (c, s) = (self.theta.cos(), self.theta.sin());
        [
            self.s * (c * p[0] - s * p[1]) + self.d[0],
            self.s * (s * p[0] + c * p[1]) + self.d[1],
        ]
    }
}

fn answer(command: &str, doc: &Value) -> Result<Value, String> {
    run(command, &doc.to_string())
        .map(|t| serde_json::from_str(&t).unwrap())
        .map_err(|e| e.to_string())
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn point(v: &Value) -> Point {
    [f(&v[0]), f(&v[1])]
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// r_max written here: the largest distance from the area centroid to a vertex.
fn r_max(v: &[Point]) -> f64 {
    let n = v.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (p, q) = (v[i], v[(i + 1) % n]);
        let w = p[0] * q[1] - q[0] * p[1];
        a2 += w;
        cx += (p[0] + q[0]) * w;
        cy += (p[1] + q[1]) * w;
    }
    let c = [cx / (3.0 * a2), cy / (3.0 * a2)];
    v.iter()
        .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
        .fold(0.0, f64::max)
}

struct Case {
    vertices: Vec<Point>,
    fingers: Vec<(usize, f64)>,
    fourth: usize,
}

fn case(rng: &mut Rng) -> Option<Case> {
    let vertices = star(rng);
    Polygon::new(vertices.clone(), None).ok()?;
    let n = vertices.len();
    let fingers = (0..3)
        .map(|_| (rng.below(n), rng.range(0.05, 0.95)))
        .collect();
    Some(Case {
        vertices,
        fingers,
        fourth: rng.below(n),
    })
}

/// The fourth-finger document of `c` moved by `m`, fingers as points or as (edge, t).
fn fourth_doc(c: &Case, m: Move, as_points: bool, lambda: Option<f64>) -> Value {
    let v: Vec<Point> = c.vertices.iter().map(|&p| m.apply(p)).collect();
    let n = v.len();
    let fingers: Vec<Value> = c
        .fingers
        .iter()
        .map(|&(e, t)| {
            if as_points {
                let (a, b) = (c.vertices[e], c.vertices[(e + 1) % n]);
                let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                json!({"point": m.apply(p)})
            } else {
                json!({"edge": e, "t": t})
            }
        })
        .collect();
    let mut doc = json!({"polygon": v, "fingers": fingers, "fourth_edge": c.fourth});
    if let Some(l) = lambda {
        doc["lambda"] = json!(l);
    }
    doc
}

fn moves(rng: &mut Rng) -> Vec<Move> {
    (-3..=3)
        .map(|k| {
            // Translations of the object's own size: a shift far beyond it rounds the
            // coordinates themselves (tests/polygon_translation.rs covers that).
            let s = 10f64.powi(k);
            Move {
                s,
                theta: rng.range(0.0, TAU),
                d: [s * rng.range(-5.0, 5.0), s * rng.range(-5.0, 5.0)],
            }
        })
        .collect()
}

#[test]
fn fourth_finger_answers_do_not_depend_on_the_unit() {
    let mut rng = Rng(0x5eed_0010);
    let (mut feasible, mut lambda_one_differs) = (0, 0);
    for _ in 0..300 {
        let Some(c) = case(&mut rng) else { continue };
        let id = Move {
            s: 1.0,
            theta: 0.0,
            d: [0.0, 0.0],
        };
        let Ok(base) = answer("fourth-finger", &fourth_doc(&c, id, false, None)) else {
            continue;
        };
        assert!(close(f(&base["lambda"]), 1.0 / r_max(&c.vertices), 1e-12));
        if base["feasible"] != true {
            continue;
        }
        feasible += 1;
        let q0 = f(&base["quality"]);
        let t0 = f(&base["t"]);
        let p0 = point(&base["point"]);
        for m in moves(&mut rng) {
            for as_points in [false, true] {
                let a = answer("fourth-finger", &fourth_doc(&c, m, as_points, None))
                    .unwrap_or_else(|e| panic!("×{}: {e}", m.s));
                let lambda = f(&a["lambda"]);
                let r = r_max(&c.vertices) * m.s;
                assert!(close(lambda * r, 1.0, 1e-12), "λ {lambda}, r_max {r}");
                assert_eq!(a["feasible"], true, "×{}", m.s);
                let q = f(&a["quality"]);
                assert!(close(q, q0, 1e-9 * q0), "×{}: Q {q} vs {q0}", m.s);
                let t = f(&a["t"]);
                assert!(close(t, t0, 1e-9), "×{}: t {t} vs {t0}", m.s);
                let (p, want) = (point(&a["point"]), m.apply(p0));
                let tol = 1e-9 * m.s;
                assert!(
                    close(p[0], want[0], tol) && close(p[1], want[1], tol),
                    "×{}: {p:?} vs {want:?}",
                    m.s
                );
                for (k, &(e, t)) in c.fingers.iter().enumerate() {
                    let fk = &a["fingers"][k];
                    assert_eq!(fk["edge"], json!(e));
                    assert!(close(f(&fk["t"]), t, 1e-9), "{fk}");
                }
            }
            // λ = 1 at every scale: Q follows the unit, unless the optimum is a face of
            // forces alone (Q_f), which λ does not reach.
            if m.s != 1.0 {
                let fixed = answer("fourth-finger", &fourth_doc(&c, m, false, Some(1.0)));
                let fixed0 = answer("fourth-finger", &fourth_doc(&c, id, false, Some(1.0)));
                if let (Ok(a), Ok(b)) = (fixed, fixed0) {
                    if (f(&a["quality"]) - f(&b["quality"])).abs() > 1e-6 * f(&b["quality"]) {
                        lambda_one_differs += 1;
                    }
                }
            }
        }
    }
    assert!(feasible >= 30, "only {feasible} feasible cases");
    assert!(
        lambda_one_differs >= 30,
        "λ = 1 changed Q in {lambda_one_differs} moves only"
    );
}

#[test]
fn check_quality_does_not_depend_on_the_unit() {
    let mut rng = Rng(0x5eed_0011);
    let mut closed = 0;
    for _ in 0..300 {
        let Some(c) = case(&mut rng) else { continue };
        let n = c.vertices.len();
        let e4 = (c.fourth, rng.range(0.05, 0.95));
        let contacts: Vec<(usize, f64)> = c.fingers.iter().copied().chain([e4]).collect();
        let doc = |m: Move| {
            let v: Vec<Point> = c.vertices.iter().map(|&p| m.apply(p)).collect();
            let cs: Vec<Value> = contacts
                .iter()
                .map(|&(e, t)| {
                    let (a, b) = (c.vertices[e], c.vertices[(e + 1) % n]);
                    json!({"point": m.apply([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])])})
                })
                .collect();
            json!({"polygon": v, "contacts": cs})
        };
        let id = Move {
            s: 1.0,
            theta: 0.0,
            d: [0.0, 0.0],
        };
        let base = answer("check", &doc(id)).unwrap();
        // Q of the wrenches built here with λ = 1/r_max.
        let poly = Polygon::new(c.vertices.clone(), None).unwrap();
        let lambda = 1.0 / r_max(&c.vertices);
        let ws: Vec<_> = contacts
            .iter()
            .map(|&(e, t)| {
                let edge = poly.edge(e);
                wrench(edge.alpha, edge.tau_at(t), lambda)
            })
            .collect();
        let q_here = quality(&ws).unwrap();
        let q0 = f(&base["quality"]);
        assert!(close(q0, q_here, 1e-12), "{q0} vs {q_here}");
        if base["force_closure"] != true {
            continue;
        }
        closed += 1;
        for m in moves(&mut rng) {
            let a = answer("check", &doc(m)).unwrap();
            assert_eq!(a["force_closure"], true);
            let q = f(&a["quality"]);
            assert!(close(q, q0, 1e-9 * q0), "×{}: Q {q} vs {q0}", m.s);
            assert!(close(
                f(&a["lambda"]) * r_max(&c.vertices) * m.s,
                1.0,
                1e-12
            ));
        }
    }
    assert!(closed >= 20, "only {closed} force-closure grasps");
}

#[test]
fn lambda_forms_and_errors() {
    let sq = json!([[0, 0], [2, 0], [2, 2], [0, 2]]);
    let four = json!([{"edge": 0, "t": 0.3}, {"edge": 1, "t": 0.6}, {"edge": 2, "t": 0.4}, {"edge": 3, "t": 0.7}]);
    let a = answer("check", &json!({"polygon": sq, "contacts": four})).unwrap();
    let b = answer(
        "check",
        &json!({"polygon": sq, "contacts": four, "lambda": "auto"}),
    )
    .unwrap();
    assert_eq!(a, b);
    assert!(close(f(&a["lambda"]), 0.5f64.sqrt(), 1e-15));
    let one = answer(
        "check",
        &json!({"polygon": sq, "contacts": four, "lambda": 1}),
    )
    .unwrap();
    assert_eq!(one["lambda"], 1.0);
    assert_ne!(one["quality"], a["quality"]);
    // Wrench level: λ = 1 by default, "auto" refused.
    let wl = json!({"contacts": [{"theta": 0, "tau": 0.1}, {"theta": 2, "tau": 0.1}, {"theta": 4, "tau": -0.3}]});
    assert_eq!(answer("check", &wl).unwrap()["lambda"], 1.0);
    let mut bad = wl.clone();
    bad["lambda"] = json!("auto");
    let e = answer("check", &bad).unwrap_err();
    assert!(e.starts_with("lambda: \"auto\" needs a polygon"), "{e}");
    for cmd in ["fourth-finger", "regions"] {
        let doc = match cmd {
            "regions" => {
                json!({"contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}], "lambda": "auto"})
            }
            _ => {
                json!({"fingers": [{"alpha": 0, "tau": 0}, {"alpha": 2, "tau": 0}, {"alpha": 4, "tau": 0}],
                         "fourth": {"alpha": 1, "tau_min": 0, "tau_max": 1}, "lambda": "auto"})
            }
        };
        let e = answer(cmd, &doc).unwrap_err();
        assert!(
            e.starts_with("lambda: \"auto\" needs a polygon"),
            "{cmd}: {e}"
        );
    }
    let e = answer(
        "check",
        &json!({"polygon": sq, "contacts": four, "lambda": "metres"}),
    )
    .unwrap_err();
    assert!(e.starts_with("lambda: must be a number or \"auto\""), "{e}");
    // An object 10¹⁰ across: 1/r_max is below λ's range, named.
    let huge = json!([[0, 0], [2e10, 0], [2e10, 2e10], [0, 2e10]]);
    let e = answer("check", &json!({"polygon": huge, "contacts": four})).unwrap_err();
    assert!(e.starts_with("lambda: \"auto\" is 1/r_max"), "{e}");
    let ok = answer(
        "check",
        &json!({"polygon": huge, "contacts": four, "lambda": 1e-9}),
    )
    .unwrap();
    assert_eq!(ok["lambda"], 1e-9);
    // regions: λ does not change the regions; the default is reported (null out of range).
    let r = answer("regions", &json!({"polygon": sq, "edges": [0, 1, 2, 3]})).unwrap();
    assert!(close(f(&r["lambda"]), 0.5f64.sqrt(), 1e-15));
    let r1 = answer(
        "regions",
        &json!({"polygon": sq, "edges": [0, 1, 2, 3], "lambda": 1}),
    )
    .unwrap();
    assert_eq!(r["grasps"], r1["grasps"]);
    let r = answer("regions", &json!({"polygon": huge, "edges": [0, 1, 2, 3]})).unwrap();
    assert!(r["lambda"].is_null());
    // polygon: r_max and the default λ.
    let p = answer("polygon", &json!({"polygon": sq})).unwrap();
    assert!(close(f(&p["r_max"]), 2f64.sqrt(), 1e-15));
    assert!(close(f(&p["lambda"]), 0.5f64.sqrt(), 1e-15));
}
