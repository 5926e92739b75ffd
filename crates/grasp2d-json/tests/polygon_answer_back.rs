//! The answer of `grasp2d polygon` is a polygon every command takes back, and `simplify` is
//! read by synthesize documents too (issue 20, item 4: the user's path from a file to a grasp).

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

fn error(command: &str, doc: &Value) -> String {
    run(command, &doc.to_string()).unwrap_err().to_string()
}

/// The time and the trace of a search are the only parts of its answer that may differ.
fn without_clock(mut a: Value) -> Value {
    a["stats"]["seconds"] = json!(0);
    a.as_object_mut().unwrap().remove("trace");
    a
}

/// An L with a hole, a collinear vertex (merged by the cleaning) and its own centre of mass.
fn bracket() -> Value {
    json!({"exterior": [[0, 0], [30, 0], [60, 0], [60, 10], [10, 10], [10, 40], [0, 40]],
           "holes": [[[2, 2], [6, 2], [6, 6], [2, 6]]]})
}

#[test]
fn synthesize_takes_a_polygon_answer_back() {
    let doc = json!({"polygon": bracket(), "center_of_mass": [12, 9]});
    let edges = answer("polygon", &doc);
    for rules in [
        json!({"fingers": 3, "mu": 0.4}),
        json!({"fingers": 4}),
        json!({"fingers": 2, "mu": 0.5, "reachable_only": true}),
    ] {
        let mut direct = doc.clone();
        let mut back = json!({"polygon": edges.clone()});
        for (k, v) in rules.as_object().unwrap() {
            direct[k] = v.clone();
            back[k] = v.clone();
        }
        // The answer's centre of mass (12, 9) is used: the same grasp, the same edge numbers.
        assert_eq!(
            without_clock(answer("synthesize", &direct)),
            without_clock(answer("synthesize", &back)),
            "{rules}"
        );
    }
    // A document's own centre of mass wins over the answer's.
    let moved = answer(
        "polygon",
        &json!({"polygon": edges.clone(), "center_of_mass": [20, 5]}),
    );
    assert_eq!(moved["center_of_mass"], json!([20.0, 5.0]));
    // The answer given back to `polygon` is itself again (its cleaning changes nothing).
    let again = answer("polygon", &json!({"polygon": edges.clone()}));
    assert_eq!(again["polygon"], edges["polygon"]);
    assert_eq!(again["holes"], edges["holes"]);
    // The same edges; `from_vertices` now counts the answer's vertices, the input given.
    let geometry = |a: &Value| -> Vec<Value> {
        a["edges"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| json!([e["index"], e["ring"], e["from"], e["to"], e["normal"]]))
            .collect()
    };
    assert_eq!(geometry(&again), geometry(&edges));
    // check and fourth-finger read it too.
    let c = answer(
        "check",
        &json!({"polygon": edges.clone(), "mu": 0.5,
                "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}]}),
    );
    assert_eq!(c["force_closure"], json!(true));
}

#[test]
fn a_broken_polygon_answer_names_its_field() {
    let mut edges = answer("polygon", &json!({"polygon": bracket()}));
    edges["polygon"] = json!([[0, 0], [1, 0]]);
    let e = error("synthesize", &json!({"polygon": edges}));
    assert!(e.starts_with("polygon: needs at least 3 vertices"), "{e}");
    let mut edges = answer("polygon", &json!({"polygon": bracket()}));
    edges["holes"] = json!(3);
    let e = error("synthesize", &json!({"polygon": edges}));
    assert!(e.starts_with("polygon.holes: must be an array"), "{e}");
}

#[test]
fn synthesize_reads_simplify() {
    // A square with a bump of 0.01 on its bottom edge: simplify 0.02 removes the bump.
    let bumpy = json!([[0, 0], [0.5, -0.01], [1, 0], [1, 1], [0, 1]]);
    let square = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    let a = answer(
        "synthesize",
        &json!({"polygon": bumpy, "simplify": 0.02, "fingers": 3, "mu": 0.3}),
    );
    let b = answer(
        "synthesize",
        &json!({"polygon": square, "fingers": 3, "mu": 0.3}),
    );
    assert_eq!(without_clock(a), without_clock(b));
    let e = error(
        "synthesize",
        &json!({"polygon": [[0, 0], [1, 0], [0, 1]], "simplify": -1}),
    );
    assert!(
        e.starts_with("simplify: must be finite and non-negative"),
        "{e}"
    );
}
