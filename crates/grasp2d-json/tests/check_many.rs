//! `check` on many contacts: N = 200 friction contacts on a regular 200-gon (a documented
//! limit of 1000), and the refusal above the limit.

use grasp2d_json::run;
use serde_json::{json, Value};

fn polygon(n: usize) -> Vec<[f64; 2]> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [a.cos(), a.sin()]
        })
        .collect()
}

#[test]
fn two_hundred_friction_contacts() {
    let n = 200;
    let contacts: Vec<Value> = (0..n).map(|i| json!({"edge": i, "t": 0.5})).collect();
    let doc = json!({"polygon": polygon(n), "mu": 0.5, "contacts": contacts});
    let v: Value = serde_json::from_str(&run("check", &doc.to_string()).unwrap()).unwrap();
    assert_eq!(v["force_closure"], true);
    let q = v["quality"].as_f64().unwrap();
    assert!(q > 0.0 && q.is_finite(), "{q}");
}

#[test]
fn two_frictionless_contacts_are_never_force_closure() {
    let doc =
        json!({"polygon": polygon(4), "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.5}]});
    let v: Value = serde_json::from_str(&run("check", &doc.to_string()).unwrap()).unwrap();
    assert_eq!(v["force_closure"], false);
    assert_eq!(v["quality"].as_f64(), Some(0.0));
}

#[test]
fn above_the_limit_is_refused() {
    let n = 1001;
    let contacts: Vec<Value> = (0..n).map(|i| json!({"edge": i, "t": 0.5})).collect();
    let doc = json!({"polygon": polygon(n), "mu": 0.5, "contacts": contacts});
    let e = run("check", &doc.to_string()).unwrap_err().to_string();
    assert!(
        e.starts_with("contacts: has 1001 contacts, above the limit of 1000"),
        "{e}"
    );
}

#[test]
fn rounding_level_closure_is_flagged_uncertain() {
    let contacts = |eps: f64| {
        json!([
            {"theta": 0.0, "tau": eps}, {"theta": std::f64::consts::FRAC_PI_2, "tau": -eps},
            {"theta": std::f64::consts::PI, "tau": eps}, {"theta": 1.5 * std::f64::consts::PI, "tau": -eps}
        ])
    };
    let answer = |eps: f64| -> Value {
        let doc = json!({"contacts": contacts(eps)});
        serde_json::from_str(&run("check", &doc.to_string()).unwrap()).unwrap()
    };
    // Torques of ±0.5: a clear force-closure grasp.
    let v = answer(0.5);
    assert_eq!(
        (v["force_closure"].as_bool(), v["uncertain"].as_bool()),
        (Some(true), Some(false)),
        "{v}"
    );
    // Torques of ±1e-13: the wrenches nearly span only the force plane.
    let v = answer(1e-13);
    assert_eq!(v["uncertain"], true, "{v}");
    // All torques zero: rank 2, not force closure, and nothing uncertain about it.
    let v = answer(0.0);
    assert_eq!(v["force_closure"], false, "{v}");
}
