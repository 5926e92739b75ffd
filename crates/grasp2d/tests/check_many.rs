//! `check` on many contacts: N = 200 friction contacts on a regular 200-gon (a documented
//! limit of 1000), and the refusal above the limit.

use grasp2d::json::run;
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
