//! `synthesize` with `"uncertainty"` (issue 23, item 4): a plain `check` of the answer's
//! contacts with the same uncertainty proves the same worst case; its worst grasp's plain Q is
//! `quality_upper`; the nominal Q given up is the plain synthesis' Q less the answer's nominal
//! Q; bad fields are named.

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn the_answer_is_checked_by_check() {
    let plate = json!({
        "exterior": [[0, 0], [3, 0], [3, 2], [0, 2]],
        "holes": [[[1, 0.6], [1, 1.4], [2, 1.4], [2, 0.6]]]
    });
    for (fingers, mu, unc) in [
        (2, 0.5, json!({"contact": 0.2})),
        (3, 0.4, json!({"contact": 0.1, "mu": [0.3, 0.5]})),
    ] {
        let doc = json!({"polygon": plate, "fingers": fingers, "mu": mu, "uncertainty": unc});
        let a = answer("synthesize", &doc);
        let r = &a["robust"];
        assert!(a["certified"].as_bool().unwrap(), "{a}");
        assert_eq!(a["quality"], r["quality_lower"]);
        assert!(f(&r["upper_bound"]) >= f(&r["quality_lower"]));
        let contacts: Vec<Value> = a["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| json!({"edge": c["edge"], "t": c["t"]}))
            .collect();
        // Each worst case of the synthesis is bracketed to a quarter of its tolerance.
        let mut checked = unc.clone();
        checked["tolerance"] = json!(0.25e-3);
        let check = answer(
            "check",
            &json!({"polygon": plate, "mu": mu, "lambda": a["lambda"], "contacts": contacts, "uncertainty": checked}),
        );
        assert_eq!(
            check["robust"]["quality_lower"], r["quality_lower"],
            "{check}"
        );
        assert_eq!(check["quality"], r["nominal_quality"]);
        // The worst grasp, checked plainly at its μ.
        let worst: Vec<Value> = r["worst"]["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| json!({"edge": c["edge"], "t": c["t"]}))
            .collect();
        let plain = answer(
            "check",
            &json!({"polygon": plate, "mu": r["worst"]["mu"], "lambda": a["lambda"], "contacts": worst}),
        );
        assert_eq!(plain["quality"], r["quality_upper"]);
        let nominal = answer(
            "synthesize",
            &json!({"polygon": plate, "fingers": fingers, "mu": mu}),
        );
        assert_eq!(nominal["quality"], r["nominal_optimum"]);
        assert_eq!(
            f(&r["given_up"]),
            f(&nominal["quality"]) - f(&r["nominal_quality"])
        );
    }
}

#[test]
fn bad_fields_are_named() {
    let sq = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    let err = |extra: Value| {
        let mut doc = json!({"polygon": sq, "fingers": 2, "mu": 0.5});
        for (k, v) in extra.as_object().unwrap() {
            doc[k] = v.clone();
        }
        run("synthesize", &doc.to_string()).unwrap_err().to_string()
    };
    for (extra, field) in [
        (
            json!({"uncertainty": {"contact": -0.1}}),
            "uncertainty.contact",
        ),
        (
            json!({"uncertainty": {"contact": "x"}}),
            "uncertainty.contact",
        ),
        (
            json!({"uncertainty": {"contact": [0.1, 0.1]}}),
            "uncertainty.contact",
        ),
        (
            json!({"uncertainty": {"contact": 0.1, "mu": [0.6, 0.2]}}),
            "uncertainty.mu",
        ),
        (
            json!({"uncertainty": {"contact": 0.1, "mu": 0.2}}),
            "uncertainty.mu",
        ),
        (
            json!({"uncertainty": {"contact": 0.1, "pose": [0, 0, 0]}}),
            "uncertainty.pose",
        ),
        (
            json!({"uncertainty": {"contact": 0.1, "radius": true}}),
            "uncertainty.radius",
        ),
        (
            json!({"uncertainty": {"contact": 0.1, "zz": 1}}),
            "uncertainty.zz",
        ),
        (json!({"uncertainty": 3}), "uncertainty"),
        (json!({"uncertainty": {"contact": 0.1}, "top": 2}), "top"),
        (
            json!({"uncertainty": {"contact": 0.1}, "reachable_only": true}),
            "reachable_only",
        ),
        (
            json!({"uncertainty": {"contact": 0.1}, "certify_top": true}),
            "certify_top",
        ),
        (
            json!({"uncertainty": {"contact": 0.1}, "objective": "regions"}),
            "uncertainty",
        ),
        (
            json!({"uncertainty": {"contact": 0.1}, "objective": "min_mu"}),
            "uncertainty",
        ),
    ] {
        let e = err(extra.clone());
        assert!(e.starts_with(&format!("{field}:")), "{extra} -> {e}");
    }
    // NaN cannot be written in JSON; a number beyond the magnitude limit is the field's.
    let e = err(json!({"uncertainty": {"contact": 1e300}}));
    assert!(e.starts_with("uncertainty.contact:"), "{e}");
}

#[test]
fn frictionless_three_fingers_and_zero_friction_are_answers() {
    let sq = json!([[0, 0], [1, 0], [1, 1], [0, 1]]);
    let a = answer(
        "synthesize",
        &json!({"polygon": sq, "fingers": 3, "mu": 0.5, "uncertainty": {"contact": 0.05, "mu": [0, 0.5]}}),
    );
    assert_eq!(f(&a["quality"]), 0.0);
    assert!(a["reason"].as_str().unwrap().contains("frictionless"));
}

/// Random documents, sensible and not (δ 0 to beyond the perimeter, inverted or wide μ
/// intervals, margins eating the edges, holes, 2–4 fingers, short time limits): an answer or
/// an error naming a field, never a panic; an answer's bounds are ordered.
#[test]
fn random_documents_answer_or_name_a_field() {
    let mut state = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let outlines = [
        json!([[0, 0], [2, 0], [2, 1], [0, 1]]),
        json!([[0, 0], [2, 0], [0.6, 1.4]]),
        json!({"exterior": [[0, 0], [3, 0], [3, 2], [0, 2]],
               "holes": [[[1, 0.6], [1, 1.4], [2, 1.4], [2, 0.6]]]}),
    ];
    for i in 0..24 {
        let poly = &outlines[i % outlines.len()];
        let fingers = 2 + (next() * 3.0) as u64;
        let mu = if next() < 0.3 { 0.0 } else { next() };
        let delta = [0.0, 0.05, 0.3, 5.0, -0.1][(next() * 5.0) as usize];
        let mut unc = json!({"contact": delta});
        if next() < 0.4 {
            let (a, b) = (next(), next());
            unc["mu"] = json!([a, b]);
        }
        let mut doc = json!({"polygon": poly, "fingers": fingers, "mu": mu,
                             "uncertainty": unc, "time_limit": 0.1});
        if next() < 0.2 {
            doc["margin"] = json!(next() * 1.2);
        }
        match run("synthesize", &doc.to_string()) {
            Ok(text) => {
                let a: Value = serde_json::from_str(&text).unwrap();
                let r = &a["robust"];
                assert!(f(&a["quality"]) >= 0.0, "{doc}");
                assert!(f(&r["upper_bound"]) >= f(&r["quality_lower"]), "{doc} {a}");
                assert!(
                    f(&r["quality_upper"]) >= f(&r["quality_lower"]),
                    "{doc} {a}"
                );
                if f(&a["quality"]) == 0.0 {
                    assert!(a["reason"].is_string(), "{doc} {a}");
                }
            }
            Err(e) => {
                let e = e.to_string();
                assert!(
                    e.starts_with("uncertainty.contact:") || e.starts_with("uncertainty.mu:"),
                    "{doc}: {e}"
                );
            }
        }
    }
}
