//! `run_value` and `run_text_value` (the Python bindings' paths, no JSON text) give what `run`
//! gives, parsed: the same answers, the same errors, and the answer budget refused at the
//! same byte (issue 25, item 3).

use grasp2d::cancel::NEVER;
use grasp2d::synthesis::progress::IGNORED;
use grasp2d_json::{parse, run, run_limited, run_text_value, run_value, run_value_limited};
use serde_json::{json, Value};

fn documents() -> Vec<(&'static str, Value)> {
    let square = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    let case3 = json!({
        "fingers": [{"alpha": 0.0, "tau": 0.2}, {"alpha": 2.774, "tau": 1.0},
                    {"alpha": 1.570, "tau": 0.4}],
        "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}
    });
    let regions = json!({"mu": 0.3, "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278}]});
    vec![
        ("fourth-finger", case3.clone()),
        (
            "fourth-finger",
            json!([case3.clone(), {"samples": 3, "fingers": []}]),
        ),
        ("fourth-finger", json!([case3.clone(), case3.clone()])),
        ("regions", regions.clone()),
        (
            "regions",
            json!([regions.clone(), regions.clone(), regions]),
        ),
        (
            "check",
            json!({"wrenches": [[1, 0, 0], [-1, 0, 0], [0, 1, 1], [0, -1, -1]]}),
        ),
        ("polygon", json!({"polygon": square, "simplify": 0.1})),
        (
            "polygon",
            json!([{"polygon": square}, {"polygon": [[0, 0]]}]),
        ),
        ("polygon", json!([])),
        ("check", json!("text")),
        ("nope", json!({})),
    ]
}

fn text_outcome(r: grasp2d::Result<String>) -> Result<Value, String> {
    r.map(|t| parse::document(&t).unwrap())
        .map_err(|e| e.to_string())
}

#[test]
fn values_in_and_out_are_the_text_parsed() {
    for (command, doc) in documents() {
        let text = doc.to_string();
        let want = text_outcome(run(command, &text));
        let got = run_value(command, doc.clone(), &NEVER, &IGNORED).map_err(|e| e.to_string());
        assert_eq!(got, want, "{command} {text}");
        let got = run_text_value(command, &text, &NEVER, &IGNORED).map_err(|e| e.to_string());
        assert_eq!(got, want, "{command} {text}");
    }
}

#[test]
fn the_answer_budget_is_crossed_at_the_same_byte() {
    let regions = documents()[4].1.clone();
    let full = run("regions", &regions.to_string()).unwrap().len();
    let mut kinds = (0, 0);
    for limit in [
        full - 1000,
        full - 3,
        full - 2,
        full - 1,
        full,
        full + 1,
        full + 100,
    ] {
        let want = text_outcome(run_limited("regions", &regions.to_string(), &NEVER, limit));
        let got = run_value_limited("regions", regions.clone(), &NEVER, &IGNORED, limit)
            .map_err(|e| e.to_string());
        assert_eq!(got, want, "limit {limit} of {full}");
        if want.is_ok() {
            kinds.0 += 1;
        } else {
            kinds.1 += 1;
        }
    }
    assert!(kinds.0 > 0 && kinds.1 > 0, "{kinds:?}");
}
