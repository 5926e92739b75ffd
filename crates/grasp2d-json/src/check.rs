//! `grasp2d check`: is a given grasp force-closure, and how good is it?
//!
//! Same contact descriptions as `regions` ([`crate::regions`]), with one contact point each:
//! wrench-level `{"mu": 0.3, "contacts": [{"theta": 1.570, "tau": 0.2, "tau_t": 0.331}, …],
//! "lambda": 1}` (paper convention unless `"convention": "exact"`), or polygon
//! `{"polygon": [[x, y], …], "center_of_mass": [x, y], "mu": 0.3, "contacts": [{"edge": i,
//! "t": 0.5}, …]}` (exact convention unless `"convention": "paper"`).
//!
//! or raw wrenches `{"wrenches": [[f_x, f_y, τ], …]}` — points of wrench space as given (no λ,
//! no friction; each wrench counts as one frictionless contact for `linf`), for users with a
//! grasp matrix.
//!
//! Answer: `{"force_closure": bool, "quality": Q, "margin": t*, "uncertain": bool, "rank": r,
//! "wrenches": [[f_x, f_y, λτ], …]}`, the fields of [`grasp2d::metrics::check::Check`]
//! (force closure decided exactly, true exactly when Q > 0; t* is `null` when the origin is not
//! even in the wrenches' affine hull or the LP solver fails — it is informative only).
//!
//! A polygon document with two contacts also answers `"min_mu"`: the exact least friction
//! that holds them (physical convention; `null` when none does; [`grasp2d::gripper::min_mu()`]).
//! Instead of contacts, a polygon document may give a parallel-jaw `"gripper"` and a `"jaw"`
//! pose `{"angle", "offset"}` ([`crate::gripper`]): the contacts are where the jaws touch, and
//! with `"pad_width"` > 0 the pads touch at the extreme points within their span (2 to 4
//! contacts, each with its `normal`; [`grasp2d::gripper::pads`]); the answer adds `jaw`
//! (`angle`, `offset`, `opening`, `min_mu`), `opening`, `min_mu`,
//! `contact_quality` (the contacts' Q whatever the gripper's range) and, when the quality is
//! 0, `reason` (the line misses the object, the opening is out of range, or no force closure).
//!
//! Any form may add `"metrics": ["l1", "linf", "volume", "min_singular", "isotropy", "task"]`
//! (any subset, in any order; `docs/metrics.md`) and, for `"task"`, `"task_wrench": [f_x, f_y,
//! τ]`; the answer then has `"metrics": {"l1": …, …}`. Without `metrics` it is unchanged.

use crate::contacts::{
    contact_list, polygon_primitives, read_convention, read_mu, wrench_level_primitives,
};
use crate::fields::{array, as_number, number, object, only_keys, out};
use crate::units::read_lambda;
use grasp2d::error::{Error, Result};
use grasp2d::geometry::contact::Convention;
use grasp2d::geometry::wrench::Wrench;
use grasp2d::gripper::{jaw_grasp_among, min_mu_on_edges};
use grasp2d::metrics::check::{check, metrics, Metric};
use serde_json::{json, Map, Value};

const WRENCH_KEYS: &[&str] = &[
    "mu",
    "contacts",
    "lambda",
    "convention",
    "metrics",
    "task_wrench",
];
const POLYGON_KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "simplify",
    "snap_tolerance",
    "mu",
    "contacts",
    "lambda",
    "convention",
    "metrics",
    "task_wrench",
    "uncertainty",
    "gripper",
    "jaw",
    "obstacles",
    "finger",
];
const RAW_KEYS: &[&str] = &["wrenches", "metrics", "task_wrench"];

/// Most contacts `check` accepts: one LP and one convex hull of 2N primitive wrenches
/// (about a millisecond at N = 1000), unlike `regions`, whose grasp count grows as N⁴.
pub const MAX_CHECK_CONTACTS: usize = 1000;

/// Most raw wrenches `check` accepts: as many as 1000 friction contacts give.
pub const MAX_CHECK_WRENCHES: usize = 2 * MAX_CHECK_CONTACTS;

/// A wrench `[f_x, f_y, τ]` at `path`.
fn wrench3(v: &Value, path: &str) -> Result<Wrench> {
    match v.as_array() {
        Some(a) if a.len() == 3 => Ok([
            as_number(&a[0], &format!("{path}[0]"))?,
            as_number(&a[1], &format!("{path}[1]"))?,
            as_number(&a[2], &format!("{path}[2]"))?,
        ]),
        _ => Err(Error::invalid(
            path,
            format!("must be a wrench [f_x, f_y, tau], got {v}"),
        )),
    }
}

/// The optional `metrics` list and `task_wrench` of a document.
fn read_metrics(map: &Map<String, Value>) -> Result<Option<(Vec<Metric>, Option<Wrench>)>> {
    let task = map
        .get("task_wrench")
        .map(|v| wrench3(v, "task_wrench"))
        .transpose()?;
    if !map.contains_key("metrics") {
        if task.is_some() {
            return Err(Error::invalid(
                "task_wrench",
                "is only read with \"metrics\": [\"task\"]",
            ));
        }
        return Ok(None);
    }
    let mut selected = Vec::new();
    for (i, v) in array(map, "metrics", "")?.iter().enumerate() {
        let path = format!("metrics[{i}]");
        let name = v
            .as_str()
            .ok_or_else(|| Error::invalid(&path, format!("must be a metric name, got {v}")))?;
        let m = Metric::from_name(name, &path)?;
        if selected.contains(&m) {
            return Err(Error::invalid(path, format!("repeats {name:?}")));
        }
        selected.push(m);
    }
    if task.is_some() && !selected.contains(&Metric::Task) {
        return Err(Error::invalid(
            "task_wrench",
            "is only read with \"metrics\": [\"task\"]",
        ));
    }
    Ok(Some((selected, task)))
}

/// The answer of one grasp: each contact's primitive wrenches (a raw wrench is its own contact).
fn answer(contacts: &[Vec<Wrench>], map: &Map<String, Value>) -> Result<Value> {
    let chosen = read_metrics(map)?;
    let wrenches: Vec<Wrench> = contacts.iter().flatten().copied().collect();
    let c = check(&wrenches)?;
    let mut v = json!({
        "force_closure": c.force_closure,
        "quality": out(c.quality),
        "margin": c.margin.map_or(Value::Null, out),
        "uncertain": c.uncertain,
        "rank": c.rank,
        "wrenches": wrenches.iter().map(|w| json!([out(w[0]), out(w[1]), out(w[2])])).collect::<Vec<_>>(),
    });
    if let Some((selected, task)) = chosen {
        let mut m = Map::new();
        for (metric, x) in metrics(contacts, &selected, task)? {
            m.insert(metric.name().into(), out(x));
        }
        v["metrics"] = Value::Object(m);
    }
    Ok(v)
}

fn solve_raw(map: &Map<String, Value>) -> Result<Value> {
    only_keys(map, RAW_KEYS, "")?;
    let list = array(map, "wrenches", "")?;
    if list.is_empty() {
        return Err(Error::invalid("wrenches", "is empty"));
    }
    if list.len() > MAX_CHECK_WRENCHES {
        return Err(Error::invalid(
            "wrenches",
            format!(
                "has {} wrenches, above the limit of {MAX_CHECK_WRENCHES}",
                list.len()
            ),
        ));
    }
    let contacts = list
        .iter()
        .enumerate()
        .map(|(i, v)| wrench3(v, &format!("wrenches[{i}]")).map(|w| vec![w]))
        .collect::<Result<Vec<_>>>()?;
    answer(&contacts, map)
}

/// Solve one `check` document.
pub fn solve_document(doc: &Value) -> Result<Value> {
    let map = object(doc, "")?;
    if map.contains_key("polygon") {
        return solve_polygon(map);
    }
    if map.contains_key("uncertainty") {
        return Err(Error::invalid(
            "uncertainty",
            "needs a polygon document (contacts on edges move along the boundary)",
        ));
    }
    if map.contains_key("wrenches") {
        return solve_raw(map);
    }
    only_keys(map, WRENCH_KEYS, "")?;
    let mu = read_mu(map)?;
    let lambda = read_lambda(map, None)?;
    let convention = read_convention(map, Convention::Paper)?;
    let mut wrenches: Vec<Vec<Wrench>> = Vec::new();
    for (c, item) in contact_list(map, "contacts", MAX_CHECK_CONTACTS)?
        .iter()
        .enumerate()
    {
        let path = format!("contacts[{c}]");
        let cm = object(item, &path)?;
        only_keys(cm, &["theta", "tau", "tau_t"], &path)?;
        let theta = number(cm, "theta", &path)?;
        let tau = number(cm, "tau", &path)?;
        let prims = wrench_level_primitives(cm, c, theta, mu, convention, &path)?;
        wrenches.push(prims.iter().map(|p| p.wrench(tau, lambda)).collect());
    }
    let mut v = answer(&wrenches, map)?;
    v["lambda"] = json!(lambda);
    Ok(v)
}

fn solve_polygon(map: &Map<String, Value>) -> Result<Value> {
    only_keys(map, POLYGON_KEYS, "")?;
    let outline = crate::outline::read(map, "")?;
    let poly = &outline.polygon;
    let mu = read_mu(map)?;
    let lambda = read_lambda(map, Some(poly))?;
    let convention = read_convention(map, Convention::Exact)?;
    let gripper = crate::gripper::read_gripper(map)?;
    if map.contains_key("jaw") {
        return solve_jaw(map, &outline, gripper, mu, lambda, convention);
    }
    // With contacts, obstacles (like a fingertip) decide each contact's `reachable`.
    let obstacles = crate::gripper::read_obstacles(map)?;
    let tip = crate::gripper::read_fingertip(map)?.unwrap_or_default();
    if gripper.is_some() {
        return Err(Error::invalid(
            "gripper",
            "is read with a \"jaw\" pose {\"angle\", \"offset\"} instead of contacts",
        ));
    }
    let mut wrenches: Vec<Vec<Wrench>> = Vec::new();
    let mut contacts = Vec::new();
    let mut placed = Vec::new();
    let mut points = Vec::new();
    for (c, item) in contact_list(map, "contacts", MAX_CHECK_CONTACTS)?
        .iter()
        .enumerate()
    {
        // {"edge", "t"} or {"point"} (crate::outline::contact).
        let (e, t) = crate::outline::contact(&outline, item, &format!("contacts[{c}]"))?;
        contacts.push(crate::outline::contact_answer_for(
            poly, &tip, &obstacles, &e, t,
        ));
        placed.push((e.index, t));
        points.push((e, t));
        let tau_n = e.tau_at(t);
        let prims = polygon_primitives(&e, c, poly.center_of_mass(), mu, convention)?;
        wrenches.push(prims.iter().map(|p| p.wrench(tau_n, lambda)).collect());
    }
    let mut v = answer(&wrenches, map)?;
    if let Value::Object(m) = &mut v {
        if let [a, b] = points.as_slice() {
            let least = min_mu_on_edges(&a.0, a.1, &b.0, b.1)?;
            m.insert("min_mu".into(), crate::gripper::min_mu_value(least));
        }
        m.insert("contacts".into(), Value::Array(contacts));
        m.insert("lambda".into(), json!(lambda));
        // Issue 23: the certified worst case over the uncertainty set (src/robust.rs).
        if let Some(u) = map.get("uncertainty") {
            let hand = grasp2d::robust::pose_worst::Hand::Fingers;
            let r = crate::robust::answer(&outline, u, placed, (mu, lambda, convention), &hand)?;
            m.insert("robust".into(), r);
        }
    }
    Ok(v)
}

/// A jaw pose on a polygon: where the jaws touch, and that grasp's verdict (quality 0 with the
/// reason when a jaw's approach meets one of the `obstacles`).
fn solve_jaw(
    map: &Map<String, Value>,
    outline: &crate::outline::Outline,
    gripper: Option<grasp2d::gripper::ParallelJaw>,
    mu: f64,
    lambda: f64,
    convention: Convention,
) -> Result<Value> {
    if map.contains_key("contacts") {
        return Err(Error::invalid(
            "contacts",
            "give either contacts or a jaw pose, not both",
        ));
    }
    let Some(gripper) = gripper else {
        return Err(Error::invalid(
            "gripper",
            "is required with a jaw pose: {\"type\": \"parallel-jaw\", \"max_opening\": w}",
        ));
    };
    if convention != Convention::Exact {
        return Err(Error::invalid(
            "convention",
            "jaw grasps use the physical convention \"exact\"",
        ));
    }
    let poly = &outline.polygon;
    let pose = crate::gripper::read_jaw(map)?;
    let obstacles = crate::gripper::read_obstacles(map)?;
    if map.contains_key("uncertainty") {
        // Issue 23 for a jaw pose: point pads in free space only (src/robust.rs).
        if gripper.pad_width > 0.0 {
            return Err(Error::invalid(
                "uncertainty",
                "is modelled for point pads: give gripper.pad_width 0",
            ));
        }
        if !obstacles.is_empty() {
            return Err(Error::invalid(
                "uncertainty",
                "is not modelled among obstacles: give no obstacles",
            ));
        }
    }
    let (g, normals) = if gripper.pad_width > 0.0 {
        if !obstacles.is_empty() {
            return Err(Error::invalid(
                "obstacles",
                "are not modelled with finite pads (the pads' swept strip): give pad_width 0",
            ));
        }
        grasp2d::gripper::pads::pad_grasp(poly, &gripper, &pose, mu, lambda)?
    } else {
        (
            jaw_grasp_among(poly, &gripper, &pose, mu, lambda, &obstacles)?,
            Vec::new(),
        )
    };
    let mut v = if g.wrenches.is_empty() {
        json!({"force_closure": false, "quality": 0.0, "margin": null, "uncertain": false,
               "rank": 0, "wrenches": []})
    } else {
        let per = (g.wrenches.len() / g.contacts.len().max(1)).max(1);
        let grouped: Vec<Vec<Wrench>> = g.wrenches.chunks(per).map(<[Wrench]>::to_vec).collect();
        answer(&grouped, map)?
    };
    if let Value::Object(m) = &mut v {
        // The gripper cannot take the pose (opening, obstacles, normals not facing the jaws),
        // or the contacts are not force closure: quality 0 (the contacts' own Q is reported).
        if g.quality == 0.0 {
            m.insert("force_closure".into(), json!(false));
            m.insert("quality".into(), json!(0.0));
        }
        m.insert("contact_quality".into(), out(g.contact_quality));
        let mut contacts: Vec<Value> = g.contacts.iter().map(crate::gripper::contact).collect();
        // With finite pads each contact's normal (a vertex on a pad has the pad's).
        for (c, a) in contacts.iter_mut().zip(&normals) {
            c["normal"] = json!([out(a.cos()), out(a.sin())]);
        }
        m.insert("contacts".into(), Value::Array(contacts));
        m.insert("jaw".into(), crate::gripper::jaw_value(&g));
        m.insert("opening".into(), g.opening.map_or(Value::Null, out));
        m.insert("min_mu".into(), crate::gripper::min_mu_value(g.min_mu));
        if let Some(r) = &g.reason {
            m.insert("reason".into(), json!(r));
        }
        m.insert("lambda".into(), json!(lambda));
        // Issue 23: the jaw's contacts within δ along the boundary and μ in its interval,
        // and the object's pose moving under the jaws' closing line.
        if let Some(u) = map.get("uncertainty") {
            let placed = g.contacts.iter().map(|c| (c.edge, c.t)).collect();
            let hand = grasp2d::robust::pose_worst::Hand::Jaw { gripper, pose };
            let r = crate::robust::answer(outline, u, placed, (mu, lambda, convention), &hand)?;
            m.insert("robust".into(), r);
        }
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use crate::run;
    use serde_json::Value;

    fn check(doc: &str) -> Value {
        serde_json::from_str(&run("check", doc).unwrap()).unwrap()
    }

    #[test]
    fn paper_combination_4_inside_its_regions() {
        // Centres of combination 4's printed regions: force-closure with friction.
        let v = check(
            r#"{"mu": 0.3, "contacts": [
            {"theta": 1.570, "tau": 0.25, "tau_t": 0.331},
            {"theta": 4.112, "tau": -1.9, "tau_t": 0.083},
            {"theta": 4.957, "tau": 0.6, "tau_t": 0.278}]}"#,
        );
        assert_eq!(v["force_closure"], true);
        assert!(v["quality"].as_f64().unwrap() > 0.0);
        assert!(v["margin"].as_f64().unwrap() > 0.0);
        assert_eq!(v["wrenches"].as_array().unwrap().len(), 6);
        // Without friction three contacts can never be force-closure.
        let v = check(
            r#"{"contacts": [{"theta": 1.570, "tau": 0.25}, {"theta": 4.112, "tau": -1.9},
            {"theta": 4.957, "tau": 0.6}]}"#,
        );
        assert_eq!(v["force_closure"], false);
        assert_eq!(v["quality"], 0.0);
    }

    #[test]
    fn polygon_square() {
        // Midpoints of a square's four edges: all torques 0, not force-closure; with friction
        // two opposite midpoints are.
        let sq = r#""polygon": [[0,0],[1,0],[1,1],[0,1]]"#;
        let v = check(&format!(
            r#"{{{sq}, "contacts": [{{"edge":0,"t":0.5}},{{"edge":1,"t":0.5}},{{"edge":2,"t":0.5}},{{"edge":3,"t":0.5}}]}}"#
        ));
        assert_eq!(v["force_closure"], false);
        let v = check(&format!(
            r#"{{{sq}, "mu": 0.5, "contacts": [{{"edge":0,"t":0.5}},{{"edge":2,"t":0.5}}]}}"#
        ));
        assert_eq!(v["force_closure"], true, "{v}");
    }

    #[test]
    fn raw_wrenches_and_metrics() {
        // The cube's eight corners: Q = 1, volume 8, Q∞ of eight segments, task t = 1/|w|.
        let cube =
            r#"[[-1,-1,-1],[1,-1,-1],[-1,1,-1],[1,1,-1],[-1,-1,1],[1,-1,1],[-1,1,1],[1,1,1]]"#;
        let v = check(&format!(r#"{{"wrenches": {cube}}}"#));
        assert_eq!(v["force_closure"], true);
        assert_eq!(v["quality"], 1.0);
        assert!(v.get("metrics").is_none());
        let v = check(&format!(
            r#"{{"wrenches": {cube}, "metrics": ["volume", "l1", "task", "isotropy"],
                "task_wrench": [0, -0.5, 0]}}"#
        ));
        let m = &v["metrics"];
        assert!((m["volume"].as_f64().unwrap() - 8.0).abs() < 1e-12, "{v}");
        assert_eq!(m["l1"], 1.0);
        assert!((m["task"].as_f64().unwrap() - 2.0).abs() < 1e-12);
        assert!((m["isotropy"].as_f64().unwrap() - 1.0).abs() < 1e-12);
        // Same contacts, wrench level and raw: the same decision and Q.
        let a = check(
            r#"{"contacts": [{"theta": 0.0, "tau": 0.2}, {"theta": 1.5708, "tau": 0.2},
            {"theta": 3.1416, "tau": 0.2}, {"theta": 4.7124, "tau": -0.6}], "metrics": ["linf"]}"#,
        );
        let raw: Vec<Value> = a["wrenches"].as_array().unwrap().clone();
        let b = check(&serde_json::json!({"wrenches": raw, "metrics": ["linf"]}).to_string());
        assert_eq!(a["quality"], b["quality"]);
        assert_eq!(a["metrics"], b["metrics"]);
        assert!(a["metrics"]["linf"].as_f64().unwrap() >= a["quality"].as_f64().unwrap());
    }

    #[test]
    fn errors_name_the_field() {
        let err = |doc: &str| run("check", doc).unwrap_err().to_string();
        assert!(err(r#"{"contacts": [{"theta": 0}]}"#).starts_with("contacts[0].tau"));
        assert!(
            err(r#"{"polygon": [[0,0],[1,0],[1,1]], "contacts": [{"edge": 0, "t": 2}]}"#)
                .starts_with("contacts[0].t")
        );
        assert!(
            err(r#"{"polygon": [[0,0],[1,0],[1,1]], "contacts": [{"edge": 5, "t": 0}]}"#)
                .starts_with("contacts[0].edge")
        );
        assert!(err(r#"{"contacts": []}"#).starts_with("contacts"));
        assert!(err(r#"{"mu": "x", "contacts": [{"theta": 0, "tau": 0}]}"#).starts_with("mu"));
        assert!(err(r#"{"contacts": [{"theta": 0, "tau": 0, "extra": 1}]}"#)
            .starts_with("contacts[0].extra"));
        assert!(err(r#"{"wrenches": [[1, 0]]}"#).starts_with("wrenches[0]"));
        assert!(err(r#"{"wrenches": [[1, 0, "x"]]}"#).starts_with("wrenches[0][2]"));
        assert!(err(r#"{"wrenches": []}"#).starts_with("wrenches"));
        assert!(err(r#"{"wrenches": [[1, 0, 0]], "lambda": 1}"#).starts_with("lambda"));
        assert!(err(r#"{"wrenches": [[1, 0, 0]], "metrics": ["l2"]}"#).starts_with("metrics[0]"));
        assert!(
            err(r#"{"wrenches": [[1, 0, 0]], "metrics": ["l1", "l1"]}"#).starts_with("metrics[1]")
        );
        assert!(err(r#"{"wrenches": [[1, 0, 0]], "metrics": ["task"]}"#).starts_with("task_wrench"));
        assert!(
            err(r#"{"wrenches": [[1, 0, 0]], "task_wrench": [0, 1, 0]}"#)
                .starts_with("task_wrench")
        );
        assert!(
            err(r#"{"wrenches": [[1, 0, 0]], "metrics": ["task"], "task_wrench": [0, 0, 0]}"#)
                .starts_with("task_wrench")
        );
    }
}
