//! Polygons with holes in the documents (issue 10, "Holes"): internal grasps on a hole's
//! boundary, as in fixturing. A square plate with a square hole, four frictionless fingers in
//! the hole pushing outward into the material; a ring whose best grasp is inside; the hole's
//! contacts reachable from inside the hole.

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

/// The plate −2..2 × −2..2 with the hole −1..1 × −1..1 (given counter-clockwise: the normals
/// do not depend on it). Edges 0–3 the exterior, 4–7 the hole (4 its bottom, 5 its right side,
/// 6 its top, 7 its left side).
fn plate() -> Value {
    json!({
        "exterior": [[-2, -2], [2, -2], [2, 2], [-2, 2]],
        "holes": [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]
    })
}

#[test]
fn four_fingers_in_the_hole_pushing_outward_are_force_closure() {
    // Bottom at x = −0.5 (force −y), right at y = 0.5 (+x), top at x = 0.5 (+y), left at
    // y = −0.5 (−x). The null combination has equal weights on the two pairs and the torques
    // −c(a₃ − a₁) + c′(b₄ − b₂) = −1 + 1 cancel with positive weights: force closure.
    let pts = [[-0.5, -1.0], [1.0, 0.5], [0.5, 1.0], [-1.0, -0.5]];
    let contacts: Vec<Value> = pts.iter().map(|p| json!({ "point": p })).collect();
    let a = answer("check", &json!({"polygon": plate(), "contacts": contacts}));
    assert_eq!(a["force_closure"], true, "{a}");
    assert!(a["quality"].as_f64().unwrap() > 0.05, "{a}");
    // The wrenches: forces outward from the hole, into the material.
    let w = &a["wrenches"];
    assert!((w[0][1].as_f64().unwrap() + 1.0).abs() < 1e-12, "{w}");
    assert!((w[1][0].as_f64().unwrap() - 1.0).abs() < 1e-12, "{w}");
    // Every finger at the middle of its side: no torque, not force closure.
    let mids = [[0.0, -1.0], [1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]];
    let contacts: Vec<Value> = mids.iter().map(|p| json!({ "point": p })).collect();
    let a = answer("check", &json!({"polygon": plate(), "contacts": contacts}));
    assert_eq!(a["force_closure"], false, "{a}");
    // The same contacts by edge and t.
    let by_edge = json!([{"edge": 4, "t": 0.25}, {"edge": 5, "t": 0.75}, {"edge": 6, "t": 0.25}, {"edge": 7, "t": 0.75}]);
    let a = answer("check", &json!({"polygon": plate(), "contacts": by_edge}));
    assert_eq!(a["force_closure"], true, "{a}");
}

#[test]
fn hole_contacts_are_reachable_from_inside_the_hole() {
    let doc = json!({
        "polygon": plate(),
        "fingers": [{"edge": 4, "t": 0.25}, {"edge": 5, "t": 0.75}, {"edge": 6, "t": 0.25}],
        "fourth_edge": 7
    });
    let a = answer("fourth-finger", &doc);
    for f in a["fingers"].as_array().unwrap() {
        assert_eq!(f["reachable"], true, "{f}");
    }
    // The optimal fourth finger is the pinwheel's: the left side at y = −0.5 (t = 0.75).
    assert_eq!(a["reachable"], true, "{a}");
    assert!((a["t"].as_f64().unwrap() - 0.75).abs() < 1e-9, "{a}");
    assert!(a["quality"].as_f64().unwrap() > 0.1, "{a}");
    // A hole's corners: the finger's way runs along the next side.
    let corner = json!({
        "polygon": plate(),
        "fingers": [{"edge": 4, "t": 1}, {"edge": 4, "t": 0}, {"edge": 6, "t": 0.5}],
        "fourth_edge": 7
    });
    let a = answer("fourth-finger", &corner);
    assert_eq!(a["fingers"][0]["reachable"], false, "{a}");
    assert_eq!(a["fingers"][1]["reachable"], false, "{a}");
    assert_eq!(a["fingers"][2]["reachable"], true, "{a}");
}

#[test]
fn regions_on_the_hole() {
    let doc = json!({"polygon": plate(), "mu": 0, "edges": [4, 5, 6, 7], "reachable_only": true});
    let a = answer("regions", &doc);
    // Independent regions of the pinwheel: half of each side of the hole.
    let l = a["best"]["min_length"].as_f64().unwrap();
    assert!((l - 1.0).abs() < 1e-6, "{a}");
}

/// A 16-gon of radius 2 round a square hole of half-side 0.8: the outside's normals pass near
/// the centre (torques at most 2·sin(π/16) ≈ 0.39), the hole's reach 0.8, so the best
/// four-finger grasp of the ring holds it from inside.
#[test]
fn synthesize_uses_the_hole() {
    let outer: Vec<[f64; 2]> = (0..16)
        .map(|k| {
            let a = std::f64::consts::TAU * (k as f64 + 0.5) / 16.0;
            [2.0 * a.cos(), 2.0 * a.sin()]
        })
        .collect();
    let hole = json!([[-0.8, -0.8], [-0.8, 0.8], [0.8, 0.8], [0.8, -0.8]]);
    let ring = answer(
        "synthesize",
        &json!({"polygon": {"exterior": outer, "holes": [hole]}, "tolerance": 1e-2}),
    );
    let alone = answer(
        "synthesize",
        &json!({"polygon": {"exterior": outer}, "tolerance": 1e-2, "lambda": ring["lambda"]}),
    );
    let (q_ring, q_alone) = (
        ring["quality"].as_f64().unwrap(),
        alone["quality"].as_f64().unwrap(),
    );
    assert!(q_ring > q_alone, "{q_ring} vs {q_alone}");
    let edges: Vec<u64> = ring["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["edge"].as_u64().unwrap())
        .collect();
    assert!(edges.iter().any(|&e| e >= 16), "{edges:?}");
}
