//! Documents that once ended in a solver failure (exit 1, "please report"; issue 8 item 6,
//! issue 11): each now gets an answer, and the answer agrees with the exact decision.

use grasp2d_json::run;
use serde_json::Value;

fn check(doc: &str) -> Value {
    let text = run("check", doc).unwrap_or_else(|e| panic!("{doc}: {e}"));
    serde_json::from_str(&text).unwrap()
}

#[test]
fn tiny_torque_frictionless_four_contacts() {
    // The LP failed on τ = 1e-30 (issue 8 item 6).
    let v = check(
        r#"{"contacts":[{"theta":0.5,"tau":0.3},{"theta":2.0,"tau":1e-30},{"theta":3.5,"tau":-0.4},{"theta":5.0,"tau":0.2}]}"#,
    );
    let q = v["quality"].as_f64().unwrap();
    assert_eq!(v["force_closure"].as_bool().unwrap(), q > 0.0, "{v}");
}

#[test]
fn huge_tangential_torque_with_friction() {
    // τ_t = 1e8 beside unit forces (issue 8 item 6): the hull is very thin in the force plane.
    let v = check(
        r#"{"contacts":[{"theta":0,"tau":-2.7,"tau_t":1e8},{"theta":0,"tau":-2.4,"tau_t":-1.6}],"mu":10}"#,
    );
    let q = v["quality"].as_f64().unwrap();
    assert_eq!(v["force_closure"].as_bool().unwrap(), q > 0.0, "{v}");
    // Both contacts push along θ = 0: the forces cannot balance, never force closure.
    assert_eq!(v["force_closure"], false, "{v}");
}
