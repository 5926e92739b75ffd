//! `check` with `"uncertainty"` (issue 23): the answer's worst grasp recomputed by a plain
//! `check` has exactly `quality_upper`; the tolerance radius agrees with `regions` (paper 001's
//! independent regions of the same contacts); bad fields are named.

use grasp2d_json::run;
use serde_json::{json, Value};

fn answer(command: &str, doc: &Value) -> Value {
    serde_json::from_str(&run(command, &doc.to_string()).unwrap()).unwrap()
}

fn err(doc: &Value) -> String {
    run("check", &doc.to_string()).unwrap_err().to_string()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// A hexagon with a hole, its polygon value.
fn plate() -> Value {
    json!({
        "exterior": [[0, 0], [3, -0.4], [4.2, 1], [3.6, 3], [1, 3.4], [-0.6, 1.5]],
        "holes": [[[1.2, 1.0], [2.2, 1.0], [2.2, 2.0], [1.2, 2.0]]]
    })
}

#[test]
fn worst_recomputed_by_check_is_quality_upper() {
    let grasps = [
        (
            0.0,
            json!([{"edge":0,"t":0.4},{"edge":2,"t":0.5},{"edge":3,"t":0.6},{"edge":5,"t":0.5}]),
        ),
        (
            0.5,
            json!([{"edge":0,"t":0.5},{"edge":3,"t":0.5},{"edge":7,"t":0.5}]),
        ),
        (0.4, json!([{"edge":1,"t":0.9},{"edge":4,"t":0.1}])),
    ];
    let mut seen = 0;
    for (mu, contacts) in grasps {
        for delta in [0.0, 0.05, 0.3, 1.0] {
            let mut unc = json!({"contact": delta});
            if mu > 0.0 {
                unc["mu"] = json!([mu * 0.7, mu * 1.2]);
            }
            let doc =
                json!({"polygon": plate(), "mu": mu, "contacts": contacts, "uncertainty": unc});
            let a = answer("check", &doc);
            let r = &a["robust"];
            assert_eq!(r["certified"], true, "{a}");
            assert!(f(&r["quality_lower"]) <= f(&r["quality_upper"]));
            assert!(f(&r["quality_upper"]) <= f(&a["quality"]) + 1e-15, "{a}");
            let worst: Vec<Value> = r["worst"]["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| json!({"edge": c["edge"], "t": c["t"]}))
                .collect();
            let again = answer(
                "check",
                &json!({"polygon": plate(), "mu": r["worst"]["mu"], "contacts": worst}),
            );
            assert_eq!(again["quality"], r["quality_upper"], "{a}");
            if f(&r["quality_upper"]) > 0.0 {
                seen += 1;
            }
            if delta == 0.0 && mu == 0.0 {
                // No uncertainty at all: the nominal grasp.
                assert_eq!(r["quality_upper"], a["quality"]);
            }
        }
    }
    assert!(seen >= 4, "{seen}");
}

/// Paper 001's regions on four frictionless contacts: `best.min_length` L is the longest
/// shortest region of any force-closure box. The δ-neighbourhood of the regions' centres lies
/// in their box while δ ≤ L/2, so the radius is at least L/2.
#[test]
fn radius_agrees_with_regions() {
    let square = json!([[0, 0], [2, 0], [2, 1.6], [0, 1.6]]);
    let star = json!([
        [0, 0],
        [2, -0.5],
        [3, 0.8],
        [2.4, 2.6],
        [0.6, 2.9],
        [-0.8, 1.2]
    ]);
    let mut compared = 0;
    for (poly, edges) in [
        (square.clone(), vec![0, 1, 2, 3]),
        (star.clone(), vec![0, 2, 3, 5]),
        (star.clone(), vec![0, 1, 3, 4]),
        (star.clone(), vec![1, 2, 4, 5]),
    ] {
        let reg = answer("regions", &json!({"polygon": poly, "edges": edges}));
        let best = &reg["best"];
        if best.is_null() {
            continue;
        }
        let l = f(&best["min_length"]);
        let ts = best["t"].as_array().unwrap();
        let contacts: Vec<Value> = edges
            .iter()
            .zip(ts)
            .map(|(e, t)| json!({"edge": e, "t": 0.5 * (f(&t[0]) + f(&t[1]))}))
            .collect();
        let a = answer(
            "check",
            &json!({"polygon": poly, "contacts": contacts, "uncertainty": {"radius": true}}),
        );
        let r = &a["robust"]["radius"]["force_closure"];
        let (proved, refuted) = (f(&r["proved"]), f(&r["refuted"]));
        assert!(
            proved <= refuted && refuted - proved <= 1e-5 * refuted,
            "{r}"
        );
        // Every δ ≤ L/2 keeps the neighbourhood inside the regions: proved.
        assert!(proved >= 0.5 * l * (1.0 - 1e-6), "{l} {r}");
        // Beyond, a force-closure neighbourhood on the edges would be a box of regions all
        // longer than L; here the neighbourhoods of the shortest regions reach a vertex at L/2,
        // and every case fails just past it as well: the radius is L/2.
        assert!(refuted <= 0.5 * l * (1.0 + 1e-5), "{l} {r}");
        compared += 1;
    }
    assert!(compared == 4, "{compared}");
    // With friction (three contacts, six primitives) a neighbourhood may stay force closure
    // through different primitive subsets than the regions' one: the radius is at least L/2.
    let mut friction = 0;
    for (edges, mu) in [
        (vec![0, 2, 4], 0.4),
        (vec![0, 3, 4], 0.5),
        (vec![1, 3, 5], 0.3),
    ] {
        let reg = answer(
            "regions",
            &json!({"polygon": star, "edges": edges, "mu": mu}),
        );
        let best = &reg["best"];
        if best.is_null() {
            continue;
        }
        let l = f(&best["min_length"]);
        let ts = best["t"].as_array().unwrap();
        let contacts: Vec<Value> = edges
            .iter()
            .zip(ts)
            .map(|(e, t)| json!({"edge": e, "t": 0.5 * (f(&t[0]) + f(&t[1]))}))
            .collect();
        let a = answer(
            "check",
            &json!({"polygon": star, "mu": mu, "contacts": contacts, "uncertainty": {"radius": true}}),
        );
        let r = &a["robust"]["radius"]["force_closure"];
        assert!(f(&r["proved"]) >= 0.5 * l * (1.0 - 1e-6), "{l} {r}");
        friction += 1;
    }
    assert!(friction >= 2, "{friction}");
}

#[test]
fn radius_per_finger_and_quality_floor() {
    let doc = json!({"polygon": plate(), "mu": 0.5,
        "contacts": [{"edge":0,"t":0.5},{"edge":3,"t":0.5},{"edge":7,"t":0.5}],
        "uncertainty": {"radius": {"q_min": 0.02}}});
    let a = answer("check", &doc);
    let r = &a["robust"]["radius"];
    let fc = f(&r["force_closure"]["proved"]);
    let q = f(&r["quality"]["proved"]);
    // A floor above 0 is harder to keep than force closure.
    assert!(q <= fc, "{r}");
    let fingers = r["fingers"].as_array().unwrap();
    assert_eq!(fingers.len(), 3);
    for fi in fingers {
        // One finger moving is easier than all three.
        assert!(
            fi["force_closure"]["unbounded"] == true || f(&fi["force_closure"]["proved"]) >= fc
        );
    }
    // Each refuted end is a real failure: the worst case there falls below the floor.
    let d = f(&r["quality"]["refuted"]);
    let w = answer(
        "check",
        &json!({"polygon": plate(), "mu": 0.5, "contacts": doc["contacts"], "uncertainty": {"contact": d}}),
    );
    assert!(f(&w["robust"]["quality_upper"]) < 0.02, "{w}");
    let p = f(&r["quality"]["proved"]);
    let w = answer(
        "check",
        &json!({"polygon": plate(), "mu": 0.5, "contacts": doc["contacts"], "uncertainty": {"contact": p}}),
    );
    assert!(
        f(&w["robust"]["quality_lower"]) >= 0.02 * (1.0 - 1e-3),
        "{w}"
    );
}

#[test]
fn limits_stop_honestly() {
    let doc = json!({"polygon": plate(), "mu": 0.5,
        "contacts": [{"edge":0,"t":0.5},{"edge":3,"t":0.5},{"edge":7,"t":0.5}],
        "uncertainty": {"contact": 0.02, "mu": [0.45, 0.55], "tolerance": 1e-9, "max_boxes": 5}});
    let a = answer("check", &doc);
    let r = &a["robust"];
    assert_eq!(r["certified"], false, "{r}");
    assert_eq!(r["stop"], "max_boxes");
    assert!(f(&r["quality_lower"]) <= f(&r["quality_upper"]));
    // A time limit of 0 still evaluates a first box: a worst grasp of the set, honestly
    // uncertified.
    let mut d = doc.clone();
    d["uncertainty"] = json!({"contact": 0.02, "mu": [0.45, 0.55], "tolerance": 1e-12,
        "time_limit": 0, "max_boxes": 1e9});
    let a = answer("check", &d);
    let r = &a["robust"];
    assert_eq!(r["stop"], "time_limit", "{r}");
    assert_eq!(r["certified"], false);
    assert!(f(&r["quality_upper"]) <= f(&a["quality"]));
}

#[test]
fn errors_name_the_field() {
    let base =
        json!({"polygon": plate(), "contacts": [{"edge":0,"t":0.5},{"edge":3,"t":0.5}], "mu": 0.5});
    let with = |u: Value| {
        let mut d = base.clone();
        d["uncertainty"] = u;
        d
    };
    assert!(err(&with(json!({"contact": -1}))).starts_with("uncertainty.contact"));
    assert!(err(&with(json!({"contact": [0.1]}))).starts_with("uncertainty.contact"));
    assert!(err(&with(json!({"contact": [0.1, "x"]}))).starts_with("uncertainty.contact[1]"));
    assert!(err(&with(json!({"mu": [0.5, 0.2]}))).starts_with("uncertainty.mu"));
    assert!(err(&with(json!({"mu": 0.5}))).starts_with("uncertainty.mu"));
    assert!(err(&with(json!({"mu": [-0.1, 0.2]}))).starts_with("uncertainty.mu"));
    assert!(err(&with(json!({"tolerance": 2}))).starts_with("uncertainty.tolerance"));
    assert!(err(&with(json!({"max_boxes": 0}))).starts_with("uncertainty.max_boxes"));
    assert!(err(&with(json!({"time_limit": -1}))).starts_with("uncertainty.time_limit"));
    assert!(err(&with(json!({"radius": 3}))).starts_with("uncertainty.radius"));
    assert!(err(&with(json!({"radius": {"q_min": -1}}))).starts_with("uncertainty.q_min"));
    assert!(err(&with(json!({"pose": [0, 0]}))).starts_with("uncertainty.pose"));
    assert!(err(&with(json!({"pose": [0, 0, -1]}))).starts_with("uncertainty.pose"));
    assert!(err(&with(json!({"pose": [1e300, 0, 0]}))).starts_with("uncertainty.pose"));
    assert!(err(&with(json!({"pose": [0, 0, 0], "pose_max_boxes": 0})))
        .starts_with("uncertainty.pose_max_boxes"));
    assert!(err(&with(json!({"pose": [0, 0, 0], "pose_samples": 1.5})))
        .starts_with("uncertainty.pose_samples"));
    assert!(err(&with(json!(3))).starts_with("uncertainty"));
    let many: Vec<Value> = (0..33).map(|i| json!({"edge": i % 6, "t": 0.5})).collect();
    let mut d = with(json!({"contact": 0.1}));
    d["contacts"] = json!(many);
    assert!(err(&d).starts_with("uncertainty: takes at most 32"));
    assert!(err(&with(json!({"probability": {"width": 1e-4}})))
        .starts_with("uncertainty.probability.samples"));
    assert!(err(&with(json!({"pose": [0, 0, 0], "pose_samples": 2e6})))
        .starts_with("uncertainty.pose_samples"));
    assert!(
        err(&json!({"contacts": [{"theta": 0, "tau": 0}], "uncertainty": {}}))
            .starts_with("uncertainty")
    );
}

#[test]
fn probability_beside_the_worst_case() {
    let contacts = json!([{"edge":0,"t":0.5},{"edge":3,"t":0.5},{"edge":7,"t":0.5}]);
    let doc = json!({"polygon": plate(), "mu": 0.5, "contacts": contacts,
        "uncertainty": {"contact": 0.1, "mu": [0.4, 0.6],
            "probability": {"samples": 300, "seed": 3}}});
    let a = answer("check", &doc);
    let r = &a["robust"];
    let p = &r["probability"];
    assert_eq!(p["samples"], 300);
    // Uniform samples of the set itself never fall below the proved bound.
    assert!(
        f(&p["min_quality"]) >= f(&r["quality_lower"]) - 1e-12,
        "{r}"
    );
    let mq = &p["mean_quality"];
    assert!(f(&mq["interval"][0]) <= f(&mq["value"]) && f(&mq["value"]) <= f(&mq["interval"][1]));
    assert_eq!(answer("check", &doc), a, "seeded");
    // The width asks for n = ⌈ln(2/α)/(2h²)⌉ samples: 0.2 wide at 95 % is 185.
    let mut d = doc.clone();
    d["uncertainty"]["probability"] =
        json!({"width": 0.2, "distribution": "normal", "sigma": 0.05, "mu_sigma": 0.05});
    let b = answer("check", &d);
    assert_eq!(b["robust"]["probability"]["samples"], 185);
    let bad = |pr: Value| {
        let mut d = doc.clone();
        d["uncertainty"]["probability"] = pr;
        err(&d)
    };
    assert!(
        bad(json!({"distribution": "cauchy"})).starts_with("uncertainty.probability.distribution")
    );
    assert!(bad(json!({"sigma": 0.1})).starts_with("uncertainty.probability.sigma"));
    assert!(bad(json!({"samples": 10, "width": 0.1})).starts_with("uncertainty.probability.width"));
    assert!(bad(json!({"samples": 0})).starts_with("uncertainty.probability.samples"));
    assert!(bad(json!({"confidence": 1.5})).starts_with("uncertainty.probability.confidence"));
    assert!(bad(json!({"seed": -1})).starts_with("uncertainty.probability.seed"));
    assert!(bad(json!({"distribution": "normal", "sigma": [0.1]}))
        .starts_with("uncertainty.probability.sigma"));
}

#[test]
fn pose_is_proved_and_its_worst_recomputed_by_check() {
    let contacts = json!([{"edge":0,"t":0.5},{"edge":3,"t":0.5},{"edge":7,"t":0.5}]);
    let doc = json!({"polygon": plate(), "mu": 0.5, "contacts": contacts,
        "uncertainty": {"pose": [0.02, 0.02, 0.01], "pose_samples": 100, "tolerance": 0.01}});
    let a = answer("check", &doc);
    let p = &a["robust"]["pose"];
    assert_eq!(p["proved"], true);
    assert_eq!(p["samples"], 109);
    assert_eq!(p["max_boxes"], 20000);
    assert!(f(&p["min_quality"]) <= f(&a["quality"]));
    let (lo, hi) = (f(&p["quality_lower"]), f(&p["quality_upper"]));
    assert!(lo > 0.0 && lo <= hi && hi <= f(&p["min_quality"]), "{p}");
    assert_eq!(p["certified"], hi - lo <= 0.01 * hi, "{p}");
    // Its worst grasp, recomputed by check.
    let worst: Vec<Value> = p["worst"]["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| json!({"edge": c["edge"], "t": c["t"]}))
        .collect();
    let again = answer(
        "check",
        &json!({"polygon": plate(), "mu": p["worst"]["mu"], "contacts": worst}),
    );
    assert_eq!(again["quality"], p["quality_upper"]);
    let mut d = doc.clone();
    d["uncertainty"]["pose_max_boxes"] = json!(0);
    assert!(err(&d).starts_with("uncertainty.pose_max_boxes"));
    d["uncertainty"]["pose_max_boxes"] = json!(-2);
    assert!(err(&d).starts_with("uncertainty.pose_max_boxes"));
    // Stopped at a limit, the bound stays proved, only wider.
    d["uncertainty"]["pose_max_boxes"] = json!(3);
    let b = answer("check", &d);
    let q = &b["robust"]["pose"];
    assert_eq!(q["stop"], "max_boxes");
    assert!(f(&q["quality_lower"]) <= lo);
}

/// A jaw pose reads `uncertainty` (contact δ, μ interval, pose) instead of ignoring it.
#[test]
fn jaw_pose_reads_uncertainty() {
    let base = json!({"polygon": plate(), "mu": 0.5,
        "gripper": {"type": "parallel-jaw", "max_opening": 6},
        "jaw": {"angle": 0.3, "offset": 1.2}});
    let plain = answer("check", &base);
    assert!(plain.get("robust").is_none());
    let mut doc = base.clone();
    doc["uncertainty"] = json!({"contact": 0.05, "mu": [0.4, 0.6],
        "pose": [0.02, 0.02, 0.02], "pose_samples": 50, "tolerance": 0.01});
    let a = answer("check", &doc);
    assert_eq!(a["quality"], plain["quality"]);
    let r = &a["robust"];
    assert!(f(&r["quality_lower"]) > 0.0, "{r}");
    assert!(f(&r["quality_lower"]) <= f(&r["quality_upper"]));
    // The contact part: the jaw's two contacts moved along the boundary.
    let worst: Vec<Value> = r["worst"]["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| json!({"edge": c["edge"], "t": c["t"]}))
        .collect();
    assert_eq!(worst.len(), 2);
    let again = answer(
        "check",
        &json!({"polygon": plate(), "mu": r["worst"]["mu"], "contacts": worst}),
    );
    assert_eq!(again["quality"], r["quality_upper"]);
    // The pose part: the worst jaw pose in the object's frame, recomputed by a jaw check.
    let p = &r["pose"];
    assert_eq!(p["proved"], true);
    assert!(f(&p["quality_lower"]) > 0.0 && f(&p["quality_lower"]) <= f(&p["quality_upper"]));
    let mut d = base.clone();
    d["jaw"] = p["worst"]["jaw"].clone();
    d["mu"] = p["worst"]["mu"].clone();
    assert_eq!(answer("check", &d)["quality"], p["quality_upper"], "{p}");
    // Finite pads and obstacles are not modelled: refused, naming the field.
    let mut d = doc.clone();
    d["gripper"]["pad_width"] = json!(0.2);
    assert!(err(&d).starts_with("uncertainty"), "{}", err(&d));
    let mut d = doc.clone();
    d["obstacles"] = json!([[[10, 10], [11, 10], [11, 11]]]);
    assert!(err(&d).starts_with("uncertainty"), "{}", err(&d));
    // A closing line that misses the object: bound 0 with the reason.
    let mut d = doc.clone();
    d["jaw"]["offset"] = json!(50);
    d["uncertainty"] = json!({"pose": [0.01, 0.01, 0.0], "pose_samples": 5});
    let m = answer("check", &d);
    assert_eq!(m["robust"]["quality_lower"], 0.0);
    assert_eq!(m["robust"]["pose"]["quality_upper"], 0.0);
}

#[path = "../../grasp2d/src/test_rng.rs"]
mod test_rng;

/// Random uncertainty fields, sensible and not (huge radii, wide or inverted μ intervals,
/// tiny tolerances, holes): an answer or an error naming a field, never a panic; every
/// answer's bounds ordered.
#[test]
fn random_uncertainty_documents_never_panic() {
    let mut rng = test_rng::Rng::new(99);
    let pick = |rng: &mut test_rng::Rng, xs: &[f64]| xs[rng.below(xs.len())];
    for _ in 0..150 {
        let k = 1 + rng.below(4);
        let contacts: Vec<Value> = (0..k)
            .map(|_| json!({"edge": rng.below(10), "t": rng.next()}))
            .collect();
        let mut unc = serde_json::Map::new();
        if rng.next() < 0.8 {
            unc.insert(
                "contact".into(),
                json!(pick(&mut rng, &[0.0, 0.01, 0.3, 2.0, 1e300, -1.0])),
            );
        }
        if rng.next() < 0.5 {
            let lo = pick(&mut rng, &[0.0, 0.2, 0.5, 1e6]);
            let hi = lo + pick(&mut rng, &[0.0, 0.1, 1.0, -0.1]);
            unc.insert("mu".into(), json!([lo, hi]));
        }
        if rng.next() < 0.3 {
            unc.insert(
                "tolerance".into(),
                json!(pick(&mut rng, &[1e-300, 1e-6, 0.5, 0.0])),
            );
        }
        unc.insert("max_boxes".into(), json!(1 + rng.below(500)));
        if rng.next() < 0.2 {
            unc.insert("radius".into(), json!(true));
        }
        if rng.next() < 0.2 {
            unc.insert(
                "probability".into(),
                json!({"samples": 1 + rng.below(20), "seed": rng.below(5)}),
            );
        }
        if rng.next() < 0.2 {
            unc.insert(
                "pose".into(),
                json!([0.1, pick(&mut rng, &[0.0, 5.0]), 0.3]),
            );
            unc.insert("pose_samples".into(), json!(rng.below(10)));
            unc.insert("pose_max_boxes".into(), json!(1 + rng.below(200)));
        }
        let doc = json!({"polygon": plate(), "mu": pick(&mut rng, &[0.0, 0.4]),
            "contacts": contacts, "uncertainty": Value::Object(unc)});
        match run("check", &doc.to_string()) {
            Ok(text) => {
                let a: Value = serde_json::from_str(&text).unwrap();
                let r = &a["robust"];
                assert!(
                    f(&r["quality_lower"]) <= f(&r["quality_upper"]),
                    "{doc} {r}"
                );
                assert!(f(&r["quality_lower"]) >= 0.0);
            }
            Err(e) => {
                let e = e.to_string();
                assert!(
                    e.starts_with("uncertainty") || e.starts_with("contacts"),
                    "{e}"
                );
            }
        }
    }
}
