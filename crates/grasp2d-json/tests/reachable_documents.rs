//! Reachability in the documents (issue 10): every polygon contact of an answer says
//! `reachable`, and `regions` with `"reachable_only": true` keeps its regions on the parts of
//! the edges a finger along the normal can reach. Checked on a "C" and on a step, whose hidden
//! parts are known by construction (and against grasp2d::geometry::reach, itself tested
//! against ray sampling in crates/grasp2d/tests/reach_props.rs).

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

/// A "C" opening to the right: outer 0..4 × 0..4, cavity 1..4 × 1..3. Edge 2 is the cavity's
/// floor, 3 its back wall, 4 its ceiling.
fn c_shape() -> Value {
    json!([
        [0, 0],
        [4, 0],
        [4, 1],
        [1, 1],
        [1, 3],
        [4, 3],
        [4, 4],
        [0, 4]
    ])
}

/// A step: edge 2 (y = 1, from x = 3 to 1) is hidden under the overhang for x < 2 (t > 0.5).
fn step() -> Value {
    json!([
        [0, 0],
        [3, 0],
        [3, 1],
        [1, 1],
        [1, 2],
        [2, 2],
        [2, 3],
        [0, 3]
    ])
}

#[test]
fn contacts_say_whether_they_are_reachable() {
    let doc = json!({"polygon": c_shape(), "contacts": [
        {"point": [2, 1]}, {"point": [1, 2]}, {"point": [2, 3]}, {"point": [0, 2]}, {"point": [2, 0]}]});
    let a = answer("check", &doc);
    let r: Vec<&Value> = a["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| &c["reachable"])
        .collect();
    assert_eq!(
        r,
        [
            &json!(false),
            &json!(true),
            &json!(false),
            &json!(true),
            &json!(true)
        ]
    );
    // The fourth finger's optimum on the step's roof, and the fingers.
    let doc = json!({"polygon": step(), "fingers": [{"point": [0, 1.5]}, {"point": [1.5, 0]},
        {"point": [1, 3]}], "fourth_edge": 2});
    let a = answer("fourth-finger", &doc);
    assert!(a["fingers"][0]["reachable"].is_boolean());
    if a["feasible"] == true {
        let t = a["t"].as_f64().unwrap();
        assert_eq!(a["reachable"], json!(t < 0.5), "{a}");
    } else {
        assert!(a["reachable"].is_null());
    }
}

#[test]
fn regions_keep_to_the_reachable_parts() {
    // Frictionless, four edges of the step: the roof's region must stay in t ∈ [0, 0.5].
    let edges = json!([0, 2, 6, 7]);
    let all = answer(
        "regions",
        &json!({"polygon": step(), "edges": edges, "mu": 0.3}),
    );
    let only = answer(
        "regions",
        &json!({"polygon": step(), "edges": edges, "mu": 0.3, "reachable_only": true}),
    );
    assert!(only["best"].is_object(), "{only}");
    let roof = only["reachable_t"][1].as_array().unwrap();
    assert_eq!(roof[0], 0.0);
    assert!((roof[1].as_f64().unwrap() - 0.5).abs() < 1e-12, "{roof:?}");
    for g in only["grasps"].as_array().unwrap() {
        let t = g["t"][1].as_array().unwrap();
        let (a, b) = (t[0].as_f64().unwrap(), t[1].as_f64().unwrap());
        assert!(a.min(b) >= -1e-12 && a.max(b) <= 0.5 + 1e-12, "{g}");
    }
    // Holding contacts to less of their edges cannot make the best region longer.
    let l = |v: &Value| v["best"]["min_length"].as_f64().unwrap_or(0.0);
    assert!(l(&only) <= l(&all) + 1e-12);
    // Without the flag the answer is unchanged by it (no reachable_ranges).
    assert!(all.get("reachable_ranges").is_none());
    // The C's cavity floor is hidden everywhere: no grasp, with the reason.
    let c = answer(
        "regions",
        &json!({"polygon": c_shape(), "edges": [2, 0, 7], "mu": 0.5, "reachable_only": true}),
    );
    assert!(c["best"].is_null());
    let reason = c["reason"].as_str().unwrap();
    assert!(
        reason.starts_with("no contact on edge 2 (contact 1) is reachable"),
        "{reason}"
    );
    // Bad value, named.
    let e = run(
        "regions",
        &json!({"polygon": step(), "edges": edges, "reachable_only": 1}).to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("reachable_only: must be true or false"),
        "{e}"
    );
}

#[test]
fn edges_as_points() {
    // regions' edges and fourth_edge may be named by a point on them.
    let by_index = answer(
        "regions",
        &json!({"polygon": step(), "edges": [0, 2, 6, 7], "mu": 0.3}),
    );
    let by_point = answer(
        "regions",
        &json!({"polygon": step(), "mu": 0.3,
                "edges": [{"point": [1.5, 0]}, {"point": [2.5, 1]}, {"point": [1, 3]}, 7]}),
    );
    assert_eq!(by_index, by_point);
    let ff = |fourth: Value| {
        answer(
            "fourth-finger",
            &json!({"polygon": c_shape(), "fingers": [{"point": [0, 2]}, {"point": [2, 0]},
                    {"point": [2, 4]}], "fourth_edge": fourth}),
        )
    };
    assert_eq!(ff(json!(3)), ff(json!({"point": [1, 2]})));
    let e = run(
        "fourth-finger",
        &json!({"polygon": c_shape(), "fingers": [{"point": [0, 2]}, {"point": [2, 0]},
                {"point": [2, 4]}], "fourth_edge": {"point": [2, 2]}})
        .to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("fourth_edge.point: [2.0, 2.0] is"), "{e}");
    let e = run(
        "regions",
        &json!({"polygon": step(), "edges": [0.5]}).to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.starts_with("edges[0]: must be an integer edge index"),
        "{e}"
    );
    let e = run(
        "regions",
        &json!({"polygon": step(), "edges": [{"edge": 1}]}).to_string(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.starts_with("edges[0].edge: unknown field"), "{e}");
}
