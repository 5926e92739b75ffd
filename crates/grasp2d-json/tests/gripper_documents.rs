//! The gripper in the documents (issue 22): `min_mu` of two polygon contacts in `check`, a
//! parallel-jaw pose in `check`, the jaw synthesis in `synthesize`, and the errors naming
//! their field.

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

fn error(command: &str, doc: &Value) -> String {
    run(command, &doc.to_string()).unwrap_err().to_string()
}

fn square() -> Value {
    json!([[0, 0], [1, 0], [1, 1], [0, 1]])
}

fn close(a: &Value, want: f64, tol: f64) -> bool {
    a.as_f64().is_some_and(|x| (x - want).abs() <= tol)
}

#[test]
fn check_reports_the_least_friction_of_two_contacts() {
    // (0.5, 0) and (0.75, 1) on a unit square: tan β = 0.25 at both.
    let doc = |mu: f64| {
        json!({"polygon": square(), "mu": mu,
               "contacts": [{"edge": 0, "t": 0.5}, {"edge": 2, "t": 0.25}]})
    };
    let a = answer("check", &doc(0.3));
    assert!(close(&a["min_mu"], 0.25, 1e-15), "{a}");
    assert_eq!(a["force_closure"], true);
    // The infimum: just above it holds, just below it does not.
    assert_eq!(
        answer("check", &doc(0.25 * (1.0 + 1e-9)))["force_closure"],
        true
    );
    assert_eq!(
        answer("check", &doc(0.25 * (1.0 - 1e-9)))["force_closure"],
        false
    );
    // A contact whose normal never faces the other: null.
    let a = answer(
        "check",
        &json!({"polygon": square(), "mu": 0.5, "contacts": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.0}]}),
    );
    assert_eq!(a["min_mu"], Value::Null, "{a}");
    // (0.5, 0) and (1, 0.5): 45° at both, μ* = 1.
    let a = answer(
        "check",
        &json!({"polygon": square(), "mu": 0.5, "contacts": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}]}),
    );
    assert!(close(&a["min_mu"], 1.0, 1e-12), "{a}");
    // Three contacts: no min_mu.
    let a = answer(
        "check",
        &json!({"polygon": square(), "mu": 0.5, "contacts": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 2, "t": 0.5}]}),
    );
    assert!(a.get("min_mu").is_none());
}

fn jaw_doc(angle: f64, offset: f64, max_opening: f64) -> Value {
    json!({"polygon": square(), "mu": 0.5,
           "gripper": {"type": "parallel-jaw", "max_opening": max_opening},
           "jaw": {"angle": angle, "offset": offset}})
}

#[test]
fn check_a_jaw_pose() {
    // Along x through y = 0.3: jaw 1 on the left side (edge 3), jaw 2 on the right (edge 1).
    let a = answer("check", &jaw_doc(0.0, 0.3, 2.0));
    assert_eq!(a["force_closure"], true, "{a}");
    assert_eq!(a["contacts"][0]["edge"], 3);
    assert_eq!(a["contacts"][1]["edge"], 1);
    assert!(close(&a["contacts"][0]["point"][1], 0.3, 1e-15));
    assert!(close(&a["opening"], 1.0, 1e-15) && close(&a["jaw"]["opening"], 1.0, 1e-15));
    assert!(close(&a["min_mu"], 0.0, 1e-15), "{a}");
    assert!(a["quality"].as_f64().unwrap() > 0.0);
    assert_eq!(a["wrenches"].as_array().unwrap().len(), 4);
    // The same contacts given as contacts: the same Q.
    let b = answer(
        "check",
        &json!({"polygon": square(), "mu": 0.5, "contacts": [{"edge": 3, "t": 0.7}, {"edge": 1, "t": 0.3}]}),
    );
    assert!(
        close(&b["quality"], a["quality"].as_f64().unwrap(), 1e-12),
        "{a} {b}"
    );
    // The diagonal through two corners: opening √2, μ* = tan 45° = 1 > 0.5.
    let a = answer("check", &jaw_doc(std::f64::consts::FRAC_PI_4, 0.0, 2.0));
    assert!(close(&a["opening"], 2f64.sqrt(), 1e-12), "{a}");
    assert!(close(&a["min_mu"], 1.0, 1e-12), "{a}");
    assert_eq!(a["quality"], 0.0);
    assert!(
        a["reason"]
            .as_str()
            .unwrap()
            .contains("the contacts need mu > 0.99"),
        "{a}"
    );
    // Too narrow a gripper: quality 0, the reason, the contacts still reported.
    let a = answer("check", &jaw_doc(0.0, 0.3, 0.8));
    assert_eq!(a["quality"], 0.0);
    assert_eq!(a["force_closure"], false);
    assert!(a["contact_quality"].as_f64().unwrap() > 0.0);
    assert!(a["reason"].as_str().unwrap().contains("max_opening"), "{a}");
    assert_eq!(a["contacts"].as_array().unwrap().len(), 2);
    // A line missing the object.
    let a = answer("check", &jaw_doc(0.0, 3.0, 2.0));
    assert_eq!(a["quality"], 0.0);
    assert_eq!(a["contacts"], json!([]));
    assert!(a["reason"].as_str().unwrap().contains("misses"), "{a}");
}

#[test]
fn a_hole_does_not_stop_the_jaws() {
    let plate = json!({"exterior": [[-2, -2], [2, -2], [2, 2], [-2, 2]],
                       "holes": [[[-1, -1], [1, -1], [1, 1], [-1, 1]]]});
    let a = answer(
        "check",
        &json!({"polygon": plate, "mu": 0.5,
                "gripper": {"type": "parallel-jaw", "max_opening": 5},
                "jaw": {"angle": 0, "offset": 0}}),
    );
    assert!(close(&a["opening"], 4.0, 1e-15), "{a}");
    assert_eq!(a["force_closure"], true);
}

#[test]
fn synthesize_with_a_gripper() {
    let doc = |w: f64| {
        json!({"polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "mu": 0.4,
               "gripper": {"type": "parallel-jaw", "max_opening": w}})
    };
    // Wide enough for the 1-wide side only.
    let a = answer("synthesize", &doc(1.5));
    assert_eq!(a["certified"], true, "{a}");
    let q = a["quality"].as_f64().unwrap();
    assert!(q > 0.0 && a["upper_bound"].as_f64().unwrap() >= q);
    assert!(a["jaw"]["opening"].as_f64().unwrap() <= 1.5, "{a}");
    assert!(a["jaw"]["min_mu"].as_f64().unwrap() < 0.4);
    assert_eq!(a["contacts"].as_array().unwrap().len(), 2);
    // check at the answered pose gives the same grasp back.
    let c = answer(
        "check",
        &json!({"polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "mu": 0.4,
                "gripper": {"type": "parallel-jaw", "max_opening": 1.5},
                "jaw": {"angle": a["jaw"]["angle"], "offset": a["jaw"]["offset"]}}),
    );
    assert!(close(&c["quality"], q, 1e-12 * q), "{a} {c}");
    assert_eq!(c["contacts"], a["contacts"]);
    // Too narrow for any grasp: an answer, quality 0, the reason.
    let a = answer("synthesize", &doc(0.9));
    assert_eq!(a["quality"], 0.0);
    assert_eq!(a["certified"], true);
    assert!(a["reason"].as_str().unwrap().contains("opening"), "{a}");
    assert_eq!(a["jaw"], Value::Null);
}

#[test]
fn gripper_errors_name_the_field() {
    let g = |extra: Value| {
        let mut g = json!({"type": "parallel-jaw", "max_opening": 2});
        for (k, v) in extra.as_object().unwrap() {
            g[k] = v.clone();
        }
        json!({"polygon": square(), "mu": 0.5, "gripper": g, "jaw": {"angle": 0, "offset": 0.5}})
    };
    let starts = |e: String, f: &str| assert!(e.starts_with(f), "{e}");
    starts(
        error("check", &g(json!({"type": "suction"}))),
        "gripper.type",
    );
    starts(
        error("check", &g(json!({"pad_width": -0.1}))),
        "gripper.pad_width",
    );
    starts(
        error("check", &g(json!({"finger_width": 0.1}))),
        "gripper.finger_width",
    );
    starts(
        error("check", &g(json!({"max_opening": -1}))),
        "gripper.max_opening",
    );
    starts(
        error("check", &g(json!({"min_opening": 3}))),
        "gripper.min_opening",
    );
    starts(error("check", &g(json!({"extra": 3}))), "gripper.extra");
    assert!(run("check", &g(json!({"pad_width": 0})).to_string()).is_ok());
    let mut d = g(json!({}));
    d["jaw"] = json!({"angle": "x", "offset": 0});
    starts(error("check", &d), "jaw.angle");
    d["jaw"] = json!({"angle": 0});
    starts(error("check", &d), "jaw.offset");
    d["jaw"] = json!({"angle": 0, "offset": 0.5});
    d["contacts"] = json!([{"edge": 0, "t": 0.5}]);
    starts(error("check", &d), "contacts");
    let no_gripper = json!({"polygon": square(), "jaw": {"angle": 0, "offset": 0.5}});
    starts(error("check", &no_gripper), "gripper");
    let no_jaw = json!({"polygon": square(), "contacts": [{"edge": 0, "t": 0.5}],
                        "gripper": {"type": "parallel-jaw", "max_opening": 2}});
    starts(error("check", &no_jaw), "gripper");
    let s = json!({"polygon": square(), "mu": 0.5, "fingers": 2,
                   "gripper": {"type": "parallel-jaw", "max_opening": 2}});
    starts(error("synthesize", &s), "fingers");
    let s = json!({"polygon": square(), "mu": 0.5, "objective": "regions",
                   "gripper": {"type": "parallel-jaw", "max_opening": 2}});
    starts(error("synthesize", &s), "objective");
}

#[test]
fn synthesize_the_least_friction() {
    // An equilateral triangle: any two sides' normals are 120° apart, so the best line makes
    // 30° with both: μ* = tan 30°, fingers or jaws alike.
    let h = 3f64.sqrt() / 2.0;
    let tri = json!([[0, 0], [1, 0], [0.5, h]]);
    let want = (std::f64::consts::PI / 6.0).tan();
    for extra in [
        json!({}),
        json!({"gripper": {"type": "parallel-jaw", "max_opening": 2}}),
    ] {
        let mut doc = json!({"polygon": tri, "objective": "min_mu", "mu": 0.7});
        for (k, v) in extra.as_object().unwrap() {
            doc[k] = v.clone();
        }
        let a = answer("synthesize", &doc);
        assert_eq!(a["certified"], true, "{a}");
        let m = a["min_mu"].as_f64().unwrap();
        assert!(m >= want * (1.0 - 1e-9) && m <= want * (1.0 + 2e-3), "{a}");
        assert!(a["lower_bound"].as_f64().unwrap() <= want * (1.0 + 1e-9));
        assert!(a["quality"].as_f64().unwrap() > 0.0, "{a}");
        assert_eq!(a["contacts"].as_array().unwrap().len(), 2);
        // check agrees on the contacts' μ*.
        let c = answer(
            "check",
            &json!({"polygon": tri, "mu": 0.7, "contacts": [
                {"edge": a["contacts"][0]["edge"], "t": a["contacts"][0]["t"]},
                {"edge": a["contacts"][1]["edge"], "t": a["contacts"][1]["t"]}]}),
        );
        assert!(close(&c["min_mu"], m, 1e-12), "{c}");
        if extra.get("gripper").is_some() {
            assert!(close(&a["jaw"]["min_mu"], m, 0.0));
        }
    }
    // A rectangle's opposite sides: no friction needed.
    let a = answer(
        "synthesize",
        &json!({"polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "objective": "min_mu"}),
    );
    assert!(a["min_mu"].as_f64().unwrap() < 1e-12, "{a}");
    assert_eq!(a["quality"], 0.0); // mu 0: no quality
                                   // A jaw 0.001 wide still pinches a corner (point pads), within its opening.
    let a = answer(
        "synthesize",
        &json!({"polygon": tri, "objective": "min_mu",
                "gripper": {"type": "parallel-jaw", "max_opening": 0.001}}),
    );
    assert_eq!(a["certified"], true);
    assert!(a["jaw"]["opening"].as_f64().unwrap() <= 0.001, "{a}");
    // A minimum opening above the triangle's size: no jaw grasp at all.
    let a = answer(
        "synthesize",
        &json!({"polygon": tri, "objective": "min_mu",
                "gripper": {"type": "parallel-jaw", "max_opening": 5, "min_opening": 2}}),
    );
    assert!(a["min_mu"].is_null() && a["certified"] == true, "{a}");
    assert!(a["reason"].is_string());
    let e = error(
        "synthesize",
        &json!({"polygon": tri, "objective": "min_mu", "fingers": 3}),
    );
    assert!(e.starts_with("fingers"), "{e}");
}

#[test]
fn too_many_edges_for_a_pair_search_is_refused_by_name() {
    let n = 2001;
    let circle: Vec<Value> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            json!([a.cos(), a.sin()])
        })
        .collect();
    let doc = json!({"polygon": circle, "mu": 0.5,
                     "gripper": {"type": "parallel-jaw", "max_opening": 3}});
    assert!(error("synthesize", &doc).starts_with("polygon: has 2001 edges"));
    // check at a pose has no such limit (one pass over the edges).
    let mut c = doc.clone();
    c["jaw"] = json!({"angle": 0, "offset": 0});
    let a = answer("check", &c);
    assert!(close(&a["opening"], 2.0, 1e-5), "{a}");
}

#[test]
fn obstacles_block_the_jaws_approach() {
    // A unit square on a table (y = −0.01) with a wall at x = 1.2 on its right: closing
    // vertically crosses the table, horizontally the wall.
    let scene = json!([[[-5, -0.01], [5, -0.01]], [[1.2, -1], [1.2, 3]]]);
    let doc = |angle: f64, offset: f64| {
        json!({"polygon": square(), "mu": 0.5, "obstacles": scene,
               "gripper": {"type": "parallel-jaw", "max_opening": 2},
               "jaw": {"angle": angle, "offset": offset}})
    };
    let a = answer("check", &doc(std::f64::consts::FRAC_PI_2, -0.5));
    assert_eq!(a["quality"], 0.0);
    assert!(
        a["reason"]
            .as_str()
            .unwrap()
            .contains("jaw 1's approach meets obstacle 0"),
        "{a}"
    );
    let a = answer("check", &doc(0.0, 0.5));
    assert!(
        a["reason"]
            .as_str()
            .unwrap()
            .contains("jaw 2's approach meets obstacle 1"),
        "{a}"
    );
    // The best jaw grasp among them closes diagonally, above the table and left of the wall's
    // reach... or is none: whatever it is, its approach is free.
    let s = answer(
        "synthesize",
        &json!({"polygon": square(), "mu": 0.5, "obstacles": scene,
                "gripper": {"type": "parallel-jaw", "max_opening": 2}}),
    );
    let free = answer(
        "synthesize",
        &json!({"polygon": square(), "mu": 0.5, "gripper": {"type": "parallel-jaw", "max_opening": 2}}),
    );
    assert!(
        s["quality"].as_f64().unwrap() < free["quality"].as_f64().unwrap(),
        "{s}"
    );
    if !s["jaw"].is_null() {
        let c = answer(
            "check",
            &doc(
                s["jaw"]["angle"].as_f64().unwrap(),
                s["jaw"]["offset"].as_f64().unwrap(),
            ),
        );
        assert!(
            c["reason"].is_null() || c["quality"].as_f64().unwrap() > 0.0,
            "{c}"
        );
        assert!(
            close(&c["quality"], s["quality"].as_f64().unwrap(), 1e-9),
            "{c} {s}"
        );
    }
    // Errors name the obstacle.
    let mut d = doc(0.0, 0.5);
    d["obstacles"] = json!([[[0, 0]]]);
    assert!(error("check", &d).starts_with("obstacles[0]"));
    d["obstacles"] = json!([[[0, 0], [1, "x"]]]);
    assert!(error("check", &d).starts_with("obstacles[0][1]"));
    // Without a gripper the fingers' approach along the normal must miss them (issue 22), for
    // the quality objective; the regions and min_mu searches of fingers refuse them.
    let fingers = answer(
        "synthesize",
        &json!({"polygon": square(), "obstacles": scene, "fingers": 2, "mu": 0.5}),
    );
    for c in fingers["contacts"].as_array().unwrap() {
        assert_eq!(c["reachable"], json!(true), "{fingers}");
    }
    for objective in ["regions", "min_mu"] {
        let d = json!({"polygon": square(), "obstacles": scene, "fingers": 2, "mu": 0.5,
                       "objective": objective});
        assert!(error("synthesize", &d).starts_with("obstacles: "));
    }
}

/// Every number of the gripper documents replaced in turn by extreme values: each answer is
/// an answer or an error naming a field, never a solver error or a panic, and its numbers
/// finite (a short, deterministic form of the fuzzer's property).
#[test]
fn extreme_numbers_in_gripper_documents() {
    let docs = [
        json!({"polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "mu": 0.4,
               "gripper": {"type": "parallel-jaw", "max_opening": 1.5, "min_opening": 0.1},
               "jaw": {"angle": 0.2, "offset": 0.5}, "obstacles": [[[-1, -0.1], [3, -0.1]]]}),
        json!({"polygon": [[0, 0], [2, 0], [2, 1], [0, 1]], "mu": 0.4, "tolerance": 0.01,
               "time_limit": 0.1, "gripper": {"type": "parallel-jaw", "max_opening": 1.5},
               "obstacles": [[[-1, -0.1], [3, -0.1]]]}),
        json!({"polygon": [[0, 0], [1, 0], [0.5, 0.8]], "mu": 0.4, "objective": "min_mu",
               "tolerance": 0.01, "time_limit": 0.1, "gripper": {"type": "parallel-jaw", "max_opening": 1.5}}),
    ];
    let extremes = [0.0, -0.0, 1e308, -1e308, 1e-320, 1e-300, -1.0, 1e12, 3.0];
    fn numbers(v: &Value, path: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
        match v {
            Value::Number(_) => out.push(path.clone()),
            Value::Array(a) => a.iter().enumerate().for_each(|(i, x)| {
                path.push(i.to_string());
                numbers(x, path, out);
                path.pop();
            }),
            Value::Object(m) => m.iter().for_each(|(k, x)| {
                path.push(k.clone());
                numbers(x, path, out);
                path.pop();
            }),
            _ => {}
        }
    }
    fn finite(v: &Value) {
        match v {
            Value::Number(n) => assert!(n.as_f64().unwrap().is_finite()),
            Value::Array(a) => a.iter().for_each(finite),
            Value::Object(m) => m.values().for_each(finite),
            _ => {}
        }
    }
    let mut runs = 0;
    for doc in &docs {
        let mut paths = Vec::new();
        numbers(doc, &mut Vec::new(), &mut paths);
        for path in &paths {
            for &x in &extremes {
                let mut d = doc.clone();
                let mut at = &mut d;
                for key in path {
                    at = match at {
                        Value::Array(a) => &mut a[key.parse::<usize>().unwrap()],
                        Value::Object(m) => m.get_mut(key).unwrap(),
                        _ => unreachable!(),
                    };
                }
                *at = json!(x);
                let command = if d.get("jaw").is_some() {
                    "check"
                } else {
                    "synthesize"
                };
                match run(command, &d.to_string()) {
                    Ok(text) => finite(&serde_json::from_str(&text).unwrap()),
                    Err(grasp2d::Error::InvalidInput { .. }) => {}
                    Err(e) => panic!("{e} on {d}"),
                }
                runs += 1;
            }
        }
    }
    assert!(runs > 200);
}

#[test]
fn finite_pads_in_check_and_refused_by_the_searches() {
    // Pads 2 wide flat on a unit square's sides: four contacts (the corners), each with its
    // normal; no friction needed.
    let doc = json!({"polygon": square(), "mu": 0.2,
                     "gripper": {"type": "parallel-jaw", "max_opening": 2, "pad_width": 2},
                     "jaw": {"angle": 0, "offset": 0.5}});
    let a = answer("check", &doc);
    assert_eq!(a["force_closure"], true, "{a}");
    let c = a["contacts"].as_array().unwrap();
    assert_eq!(c.len(), 4);
    assert_eq!(c[0]["point"], json!([0.0, 0.0]));
    assert!(close(&c[0]["normal"][0], 1.0, 1e-15) && close(&c[3]["normal"][0], -1.0, 1e-15));
    assert_eq!(a["wrenches"].as_array().unwrap().len(), 8);
    assert!(a["min_mu"].as_f64().unwrap() < 1e-12);
    // With obstacles: refused (not modelled with pads).
    let mut d = doc.clone();
    d["obstacles"] = json!([[[-1, -0.1], [2, -0.1]]]);
    assert!(error("check", &d).starts_with("obstacles"));
    // The searches take point pads.
    let s = json!({"polygon": square(), "mu": 0.2,
                   "gripper": {"type": "parallel-jaw", "max_opening": 2, "pad_width": 0.5}});
    assert!(error("synthesize", &s).starts_with("gripper.pad_width"));
    let mut m = s.clone();
    m["objective"] = json!("min_mu");
    assert!(error("synthesize", &m).starts_with("gripper.pad_width"));
}
