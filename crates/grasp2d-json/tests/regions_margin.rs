//! `margin` in `regions` (issue 10): every region keeps that clearance from the ends of its
//! edge. Checked against the same document with the ranges shrunk by hand (wrench level), on
//! the papers' octagon in polygon form (each region's end points at least `margin` from the
//! edge's vertices), with reachable_only, and for bad values.

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(doc: &Value) -> Value {
    serde_json::from_str(&run("regions", &doc.to_string()).unwrap()).unwrap()
}

fn err(doc: &Value) -> String {
    run("regions", &doc.to_string()).unwrap_err().to_string()
}

const PAPER: [(f64, f64, f64, f64); 3] = [
    (1.570, -0.603, 2.196, 0.331),
    (4.112, -2.463, -0.160, 0.083),
    (4.957, 0.032, 1.204, 0.278),
];

fn paper(shrink: f64, margin: Option<f64>) -> Value {
    let contacts: Vec<Value> = PAPER
        .iter()
        .map(|&(theta, lo, hi, tt)| {
            json!({"theta": theta, "tau_min": lo + shrink, "tau_max": hi - shrink, "tau_t": tt})
        })
        .collect();
    let mut doc = json!({"mu": 0.3, "contacts": contacts});
    if let Some(m) = margin {
        doc["margin"] = json!(m);
    }
    doc
}

#[test]
fn margin_is_the_ranges_shrunk() {
    for m in [0.05, 0.2, 0.5] {
        let a = answer(&paper(0.0, Some(m)));
        let b = answer(&paper(m, None));
        assert_eq!(a, b, "margin {m}");
        for g in a["grasps"].as_array().unwrap() {
            for (c, r) in g["regions"].as_array().unwrap().iter().enumerate() {
                let (lo, hi) = (r[0].as_f64().unwrap(), r[1].as_f64().unwrap());
                assert!(lo >= PAPER[c].1 + m - 1e-12 && hi <= PAPER[c].2 - m + 1e-12);
            }
        }
    }
    assert_eq!(answer(&paper(0.0, Some(0.0))), answer(&paper(0.0, None)));
    // The shortest edge (contact 3, 1.172 long) leaves no room for 2 × 0.6.
    let e = err(&paper(0.0, Some(0.6)));
    assert!(
        e.starts_with("margin: 0.6 leaves no room on contact 3"),
        "{e}"
    );
    assert!(err(&paper(0.0, Some(-0.1))).starts_with("margin: must be finite and non-negative"));
    let e = err(&json!({"contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}], "margin": "x"}));
    assert!(e.starts_with("margin: must be a number"), "{e}");
}

#[test]
fn polygon_regions_keep_clear_of_the_vertices() {
    let poly: Vec<[f64; 2]> = grasp2d::examples::PAPER_VERTICES.to_vec();
    let m = 0.1;
    let doc = |margin: f64, reachable: bool| {
        json!({"polygon": poly, "center_of_mass": [0, 0], "mu": 0.3, "edges": [6, 5, 1],
               "margin": margin, "reachable_only": reachable, "lambda": 1})
    };
    for reachable in [false, true] {
        let a = answer(&doc(m, reachable));
        assert!(a["best"].is_object(), "{a}");
        for g in a["grasps"].as_array().unwrap() {
            for (c, &e) in [6usize, 5, 1].iter().enumerate() {
                let (p, q) = (poly[e], poly[(e + 1) % poly.len()]);
                let len = (q[0] - p[0]).hypot(q[1] - p[1]);
                for end in g["points"][c].as_array().unwrap() {
                    let x = [end[0].as_f64().unwrap(), end[1].as_f64().unwrap()];
                    let d = (x[0] - p[0])
                        .hypot(x[1] - p[1])
                        .min((x[0] - q[0]).hypot(x[1] - q[1]));
                    assert!(d >= m - 1e-9, "edge {e}: {x:?} is {d} from a vertex");
                    assert!(d <= len);
                }
            }
        }
        // A margin cannot lengthen the best region.
        let free = answer(&doc(0.0, reachable));
        assert!(
            a["best"]["min_length"].as_f64().unwrap()
                <= free["best"]["min_length"].as_f64().unwrap() + 1e-12
        );
    }
}
