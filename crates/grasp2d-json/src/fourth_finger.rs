//! `grasp2d fourth-finger`: documents for [`grasp2d::fourth_finger`].
//!
//! Wrench-level input (the paper's tables):
//! `{"fingers": [{"alpha": 0, "tau": -0.2}, …3], "fourth": {"alpha": 4.112, "tau_min": -2.463,
//! "tau_max": -0.160}, "lambda": 1, "margin": 0}`.
//! Geometric input: `{"polygon": [[x, y], …], "center_of_mass": [x, y], "fingers": [{"edge": i,
//! "t": 0.5}, …3], "fourth_edge": j, "margin": 0}`; the answer then adds `point` and `t`.

use crate::fields::{array, number, object, only_keys, optional_number, out, shown};
use grasp2d::error::{Error, Result};
use grasp2d::fourth_finger::{
    face_profiles, quality_profile, solve, Finger, Problem, RangeType, Solution,
};
use serde_json::{json, Map, Value};

const WRENCH_KEYS: &[&str] = &["fingers", "fourth", "lambda", "margin", "samples"];

/// Largest `samples` accepted (points of the optional profile).
pub const MAX_SAMPLES: u64 = 100_000;

/// Largest total of `samples` over the problems of one document (issue 8, item 4: 100
/// problems of 100 000 samples asked for 2 GB at once). A profile point costs about 200
/// bytes of answer (six numbers, pretty-printed) and its `Value`s while it is written, so the
/// budget keeps a document's profiles near 200 MB of text: ten problems at [`MAX_SAMPLES`].
pub const MAX_DOCUMENT_SAMPLES: u64 = 1_000_000;

/// The `samples` a fourth-finger problem asks for, when it is a valid count (an invalid one
/// is the problem's own error, reported when it is solved); 0 otherwise.
pub fn requested_samples(doc: &Value) -> u64 {
    doc.get("samples")
        .and_then(Value::as_u64)
        .filter(|n| (2..=MAX_SAMPLES).contains(n))
        .unwrap_or(0)
}
const GEOMETRIC_KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "simplify",
    "snap_tolerance",
    "fingers",
    "fourth_edge",
    "lambda",
    "margin",
    "samples",
];

/// λ (`None`: wrench level, default 1; a polygon: default `"auto"`, [`crate::units`]),
/// `margin` and `samples`.
fn common(
    map: &Map<String, Value>,
    p: &mut Problem,
    polygon: Option<&grasp2d::Polygon>,
) -> Result<Option<usize>> {
    p.lambda = crate::units::read_lambda(map, polygon)?;
    if let Some(m) = optional_number(map, "margin", "")? {
        p.margin = m;
    }
    match map.get("samples") {
        None | Some(Value::Null) => Ok(None),
        Some(v) => match v.as_u64() {
            Some(n) if (2..=MAX_SAMPLES).contains(&n) => Ok(Some(n as usize)),
            _ => Err(Error::invalid(
                "samples",
                format!(
                    "must be an integer from 2 to {MAX_SAMPLES}, got {}",
                    shown(v)
                ),
            )),
        },
    }
}

/// Solve, and add the wrenches at the optimum and, when asked, the sampled curves
/// D₁…D₃, D₀ and Q over the whole edge (Figures 4–8 of the paper).
fn solve_with_extras(p: &Problem, samples: Option<usize>) -> Result<(Solution, Value)> {
    let s = solve(p)?;
    let mut v = answer(&s);
    v["lambda"] = json!(p.lambda);
    if let (Value::Object(m), Some(tau4)) = (&mut v, s.tau_opt) {
        let w = |alpha: f64, tau: f64| json!([alpha.cos(), alpha.sin(), p.lambda * tau]);
        let mut ws: Vec<Value> = p.fingers.iter().map(|f| w(f.alpha, f.tau)).collect();
        ws.push(w(p.alpha4, tau4));
        m.insert("wrenches".into(), Value::Array(ws));
    }
    if let (Value::Object(m), Some(n)) = (&mut v, samples) {
        let [lo, hi] = p.tau_range;
        let taus: Vec<f64> = (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect();
        let faces = face_profiles(p, &taus)?;
        let q = quality_profile(p, &taus)?;
        m.insert(
            "profile".into(),
            json!({
                "tau": taus.iter().map(|&t| out(t)).collect::<Vec<_>>(),
                "faces": faces.iter().map(|d| d.map(out).to_vec()).collect::<Vec<_>>(),
                "quality": q.iter().map(|&x| out(x)).collect::<Vec<_>>(),
            }),
        );
    }
    Ok((s, v))
}

/// The three known fingers, each an object with exactly the keys `keys`, read by `finger`
/// (which gets the object and its path, e.g. `fingers[1]`).
fn three_fingers(
    map: &Map<String, Value>,
    keys: &[&str],
    mut finger: impl FnMut(&Map<String, Value>, &str) -> Result<Finger>,
) -> Result<[Finger; 3]> {
    let list = array(map, "fingers", "")?;
    if list.len() != 3 {
        return Err(Error::invalid(
            "fingers",
            format!("needs exactly 3 known fingers, got {}", list.len()),
        ));
    }
    let mut fingers = [Finger {
        alpha: 0.0,
        tau: 0.0,
    }; 3];
    for (i, (slot, f)) in fingers.iter_mut().zip(list).enumerate() {
        let path = format!("fingers[{i}]");
        let fm = object(f, &path)?;
        only_keys(fm, keys, &path)?;
        *slot = finger(fm, &path)?;
    }
    Ok(fingers)
}

/// Solve one fourth-finger document.
pub fn solve_document(doc: &Value) -> Result<Value> {
    let map = object(doc, "")?;
    if map.contains_key("polygon") {
        return solve_geometric(map);
    }
    only_keys(map, WRENCH_KEYS, "")?;
    let fingers = three_fingers(map, &["alpha", "tau"], |fm, path| {
        Ok(Finger {
            alpha: number(fm, "alpha", path)?,
            tau: number(fm, "tau", path)?,
        })
    })?;
    let fourth = map
        .get("fourth")
        .ok_or_else(|| Error::invalid("fourth", "is missing (or give a polygon)"))?;
    let fm = object(fourth, "fourth")?;
    only_keys(fm, &["alpha", "tau_min", "tau_max"], "fourth")?;
    let mut p = Problem {
        fingers,
        alpha4: number(fm, "alpha", "fourth")?,
        tau_range: [
            number(fm, "tau_min", "fourth")?,
            number(fm, "tau_max", "fourth")?,
        ],
        lambda: 1.0,
        margin: 0.0,
    };
    let samples = common(map, &mut p, None)?;
    Ok(solve_with_extras(&p, samples)?.1)
}

fn solve_geometric(map: &Map<String, Value>) -> Result<Value> {
    only_keys(map, GEOMETRIC_KEYS, "")?;
    let outline = crate::outline::read(map, "")?;
    let poly = &outline.polygon;
    let mut contacts = Vec::new();
    // Each finger {"edge", "t"} or {"point"} (crate::outline::contact).
    let fingers = three_fingers(map, &["edge", "t", "point"], |fm, path| {
        let (edge, t) = crate::outline::contact(&outline, &Value::Object(fm.clone()), path)?;
        contacts.push(crate::outline::contact_answer(&outline.polygon, &edge, t));
        Ok(Finger::on_edge(&edge, t))
    })?;
    let e4 = match map.get("fourth_edge") {
        Some(v) => crate::outline::edge_ref(&outline, v, "fourth_edge")?,
        None => return Err(Error::invalid("fourth_edge", "is missing")),
    };
    let mut p = Problem::on_edge(fingers, &e4);
    let samples = common(map, &mut p, Some(poly))?;
    let (s, mut v) = solve_with_extras(&p, samples)?;
    if let Value::Object(m) = &mut v {
        let (point, t, reachable) = match s.tau_opt {
            Some(tau) => {
                let t = e4.t_at_tau(tau);
                let r = grasp2d::geometry::reach::reachable(poly, e4.index, t);
                (json!(e4.point_at_tau(tau)), out(t), json!(r))
            }
            None => (Value::Null, Value::Null, Value::Null),
        };
        m.insert("point".into(), point);
        m.insert("t".into(), t);
        m.insert("reachable".into(), reachable);
        m.insert("fourth_edge".into(), json!(e4.index));
        m.insert("fingers".into(), Value::Array(contacts));
    }
    Ok(v)
}

/// The answer document for one solution (infinite range ends as `null`).
pub fn answer(s: &Solution) -> Value {
    let range_type = match s.fc_range_type {
        RangeType::Infinite => "infinite",
        RangeType::Limited => "limited",
        RangeType::Empty => "empty",
    };
    let reason = if s.feasible {
        Value::Null
    } else if s.fc_range.is_none() {
        json!("R_fc4 is empty: no position of the fourth finger on this edge's line gives force closure")
    } else {
        json!("R4 ∩ R_fc4 is empty: the force-closure range lies off this edge")
    };
    json!({
        "feasible": s.feasible,
        "tau_opt": s.tau_opt.map(out),
        "quality": out(s.quality),
        "case": s.case,
        "degenerate": s.degenerate,
        "fc_range": s.fc_range.map(|[lo, hi]| json!([out(lo), out(hi)])),
        "fc_range_type": range_type,
        "q_f": out(s.q_f),
        "internal_bounds": s.internal_bounds.iter().map(|b| json!({
            "fingers": [b.fingers.0, b.fingers.1],
            "value": out(b.value),
        })).collect::<Vec<_>>(),
        "face_distances": s.face_distances.map(|d| d.map(out).to_vec()),
        "candidates": s.candidates.iter().map(|c| json!({
            "tau": out(c.tau),
            "quality": out(c.quality),
            "source": c.source,
        })).collect::<Vec<_>>(),
        "reason": reason,
        "method": s.method,
        "uncertain": s.uncertain,
    })
}

#[cfg(test)]
mod tests {
    use crate::run;
    use serde_json::Value;

    fn run_ok(doc: &str) -> Value {
        serde_json::from_str(&run("fourth-finger", doc).unwrap()).unwrap()
    }

    fn run_err(doc: &str) -> String {
        run("fourth-finger", doc).unwrap_err().to_string()
    }

    const CASE1: &str = r#"{"fingers": [{"alpha": 0, "tau": -0.2}, {"alpha": 4.957, "tau": 0.5},
        {"alpha": 2.774, "tau": 1.0}], "fourth": {"alpha": 4.112, "tau_min": -2.463, "tau_max": -0.160}}"#;

    #[test]
    fn paper_case_1_through_json() {
        let v = run_ok(CASE1);
        assert!((v["tau_opt"].as_f64().unwrap() + 2.463).abs() < 1e-9);
        assert!((v["quality"].as_f64().unwrap() - 0.038).abs() < 1e-3);
        assert_eq!(v["case"], 1);
        assert_eq!(v["fc_range"][0], Value::Null);
        assert_eq!(v["fc_range_type"], "infinite");
        assert_eq!(v["feasible"], true);
    }

    #[test]
    fn profile_and_wrenches_on_request() {
        let doc = CASE1.replace("}}", "}, \"samples\": 11}");
        let v = run_ok(&doc);
        let prof = &v["profile"];
        assert_eq!(prof["tau"].as_array().unwrap().len(), 11);
        assert_eq!(prof["faces"][0].as_array().unwrap().len(), 4);
        // The first sample is the edge end, which is the optimum of case 1.
        assert!(
            (prof["quality"][0].as_f64().unwrap() - v["quality"].as_f64().unwrap()).abs() < 1e-12
        );
        assert_eq!(v["wrenches"].as_array().unwrap().len(), 4);
        let bad = CASE1.replace("}}", "}, \"samples\": 1}");
        assert!(run_err(&bad).starts_with("samples: must be an integer"));
    }

    #[test]
    fn uncertain_near_the_boundary_of_force_closure() {
        assert_eq!(run_ok(CASE1)["uncertain"], false);
        // An edge [end − 1e-12, end − 1e-13] just inside R_fc4 = (−∞, end): Q ≈ 1e-13.
        let end = -1.754_489_759_865_223_4;
        let doc = CASE1
            .replace("-2.463", &format!("{}", end - 1e-12))
            .replace("-0.160", &format!("{}", end - 1e-13));
        let v = run_ok(&doc);
        assert_eq!(v["feasible"], true, "{v}");
        assert_eq!(v["uncertain"], true, "{v}");
    }

    #[test]
    fn arrays_give_arrays() {
        let v = run_ok(&format!("[{CASE1}, {CASE1}]"));
        assert_eq!(v.as_array().unwrap().len(), 2);
    }

    #[test]
    fn geometric_input_on_the_paper_object() {
        let poly: Vec<[f64; 2]> = grasp2d::examples::PAPER_VERTICES.to_vec();
        let doc = serde_json::json!({
            "polygon": poly, "center_of_mass": [0.0, 0.0],
            "fingers": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 4, "t": 0.5}],
            "fourth_edge": 5, "margin": 0.05
        });
        let v = run_ok(&doc.to_string());
        assert_eq!(v["feasible"], true);
        let t = v["t"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&t));
        assert_eq!(v["point"].as_array().unwrap().len(), 2);
    }

    #[test]
    fn bad_documents_name_the_field() {
        assert!(run_err("{").starts_with("document: is not valid JSON"));
        assert!(run_err("[]").contains("empty array"));
        assert!(run_err("3").starts_with("document: must be an object"));
        let bad_alpha = CASE1.replace("\"alpha\": 4.957", "\"alpha\": \"x\"");
        assert!(run_err(&bad_alpha).starts_with("fingers[1].alpha: must be a number"));
        let inverted = CASE1.replace("-2.463", "0.5");
        assert!(run_err(&inverted).starts_with("fourth: tau_min"));
        let typo = CASE1.replace("tau_min", "tau_mni");
        assert!(run_err(&typo).starts_with("fourth.tau_mni: unknown field"));
        let two = r#"{"fingers": [{"alpha": 0, "tau": 0}, {"alpha": 1, "tau": 0}], "fourth": {"alpha": 2, "tau_min": 0, "tau_max": 1}}"#;
        assert!(run_err(two).starts_with("fingers: needs exactly 3"));
        assert!(run_err(&format!("[{CASE1}, 5]")).starts_with("[1]: must be an object"));
        let margin = CASE1.replace("}}", "}, \"margin\": -1}");
        assert!(
            run_err(&margin).starts_with("margin: must be finite and non-negative"),
            "{}",
            run_err(&margin)
        );
        let big = r#"{"polygon": [[0,0],[1,0],[0,1]], "fingers": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 2, "t": 1.5}], "fourth_edge": 0}"#;
        assert!(run_err(big).starts_with("fingers[2].t: contact parameter must lie in [0, 1]"));
        let out_of_range = big
            .replace("1.5", "0.5")
            .replace("\"fourth_edge\": 0", "\"fourth_edge\": 3");
        assert!(run_err(&out_of_range).starts_with("fourth_edge: edge index 3 is out of range"));
        assert!(run("no-such", CASE1)
            .unwrap_err()
            .to_string()
            .starts_with("command: unknown command"));
    }
}
