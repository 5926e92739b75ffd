//! `grasp2d synthesize` with `"objective": "regions"`: the answer is the `regions` answer of
//! the edge set it chose (checked by asking `regions` for those edges), bad input names its
//! field, and a rule set with no force-closure edge set is an answer with L 0 and the reason.

use grasp2d_json::run;
use serde_json::{json, Value};

fn ask(doc: Value) -> Value {
    serde_json::from_str(&run("synthesize", &doc.to_string()).unwrap()).unwrap()
}

#[test]
fn the_answer_is_the_regions_answer_of_its_edges() {
    let pentagon = json!([[0, 0], [2, 0], [2.4, 1.2], [1, 2], [-0.3, 1]]);
    for (mu, fingers, margin) in [(0.0, 4, 0.0), (0.3, 3, 0.05), (0.5, 2, 0.0)] {
        let a = ask(
            json!({"polygon": pentagon, "objective": "regions", "mu": mu,
                           "fingers": fingers, "margin": margin, "top": 3}),
        );
        assert_eq!(a["objective"], "regions");
        let edges = a["edges"].as_array().unwrap().clone();
        assert_eq!(edges.len(), fingers);
        let l = a["min_length"].as_f64().unwrap();
        assert!(l > 0.0, "{a}");
        assert_eq!(a["best"]["min_length"].as_f64().unwrap(), l);
        let r: Value = serde_json::from_str(
            &run(
                "regions",
                &json!({"polygon": pentagon, "edges": edges, "mu": mu, "margin": margin})
                    .to_string(),
            )
            .unwrap(),
        )
        .unwrap();
        assert_eq!(r["best"], a["best"], "mu {mu}");
        assert_eq!(r["grasps"], a["grasps"]);
        // The top list: best first, distinct edge sets, the first the answer's.
        let top = a["top"].as_array().unwrap();
        assert!(!top.is_empty() && top.len() <= 3);
        assert_eq!(top[0]["edges"], a["edges"]);
        for w in top.windows(2) {
            assert!(w[0]["min_length"].as_f64() >= w[1]["min_length"].as_f64());
            assert_ne!(w[0]["edges"], w[1]["edges"]);
        }
        let s = &a["stats"];
        assert!(s["solved"].as_u64().unwrap() <= s["edge_sets"].as_u64().unwrap());
        // Points on the polygon for every region, as the regions command gives them.
        assert!(a["best"]["points"].is_array());
    }
}

#[test]
fn no_force_closure_is_an_answer() {
    let square = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    let a = ask(json!({"polygon": square, "objective": "regions", "fingers": 3}));
    assert_eq!(a["best"], Value::Null);
    assert_eq!(a["min_length"], 0.0);
    assert_eq!(a["edges"], Value::Null);
    assert!(a["reason"].as_str().unwrap().contains("frictionless"));
    let a = ask(json!({"polygon": square, "objective": "regions", "margin": 0.5}));
    assert_eq!(a["min_length"], 0.0);
    assert!(a["reason"].as_str().unwrap().contains("room"));
}

#[test]
fn bad_input_names_the_field() {
    let square = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    for (doc, field) in [
        (json!({"polygon": square, "objective": "area"}), "objective"),
        (json!({"polygon": square, "objective": 3}), "objective"),
        (
            json!({"polygon": square, "objective": "regions", "tolerance": 1e-3}),
            "tolerance",
        ),
        (
            json!({"polygon": square, "objective": "regions", "time_limit": 0}),
            "time_limit",
        ),
        (
            json!({"polygon": square, "objective": "regions", "time_limit": "1"}),
            "time_limit",
        ),
        (
            json!({"polygon": square, "objective": "regions", "fingers": 5}),
            "fingers",
        ),
        (
            json!({"polygon": square, "objective": "regions", "mu": -1}),
            "mu",
        ),
        (
            json!({"polygon": square, "objective": "regions", "margin": -0.1}),
            "margin",
        ),
        (
            json!({"polygon": square, "objective": "regions", "top": 0}),
            "top",
        ),
        (
            json!({"polygon": square, "objective": "regions", "reachable_only": 1}),
            "reachable_only",
        ),
        (
            json!({"polygon": square, "objective": "regions", "certify_top": true}),
            "certify_top",
        ),
    ] {
        let e = run("synthesize", &doc.to_string()).unwrap_err().to_string();
        assert!(e.starts_with(field), "{doc}: {e}");
    }
    // The default objective is unchanged.
    let a = ask(json!({"polygon": square, "objective": "quality"}));
    assert!(a["quality"].as_f64().unwrap() > 0.4);
}

/// `time_limit` stops the search early with an honest answer (the best so far, a bound on L
/// above the exhaustive L, `certified` false); without one the answer is exhaustive.
#[test]
fn time_limit_answers_honestly() {
    let dodecagon: Vec<[f64; 2]> = (0..12)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 12.0;
            let r = if k % 3 == 0 { 1.0 } else { 0.8 };
            [r * a.cos(), r * a.sin()]
        })
        .collect();
    let full = ask(json!({"polygon": dodecagon, "objective": "regions", "mu": 0.3, "fingers": 3}));
    assert_eq!(full["certified"], true);
    assert_eq!(full["timed_out"], false);
    assert_eq!(full["upper_bound"], full["min_length"]);
    assert_eq!(full["gap"], 0.0);
    assert_eq!(full["stats"]["unexplored"], 0);
    let cut = ask(
        json!({"polygon": dodecagon, "objective": "regions", "mu": 0.3, "fingers": 3,
        "time_limit": 1e-12}),
    );
    assert_eq!(cut["certified"], false);
    assert_eq!(cut["timed_out"], true);
    assert_eq!(cut["stats"]["solved"], 1);
    assert!(cut["stats"]["unexplored"].as_u64().unwrap() > 0);
    let l = full["min_length"].as_f64().unwrap();
    assert!(cut["upper_bound"].as_f64().unwrap() >= l);
    assert!(cut["min_length"].as_f64().unwrap() <= l);
    assert!(cut["stats"]["seconds"].as_f64().unwrap() >= 0.0);
}
