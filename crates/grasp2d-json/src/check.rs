//! `grasp2d check`: is a given grasp force-closure, and how good is it?
//!
//! Same contact descriptions as `regions` ([`crate::regions`]), with one contact point each:
//! wrench-level `{"mu": 0.3, "contacts": [{"theta": 1.570, "tau": 0.2, "tau_t": 0.331}, …],
//! "lambda": 1}` (paper convention unless `"convention": "exact"`), or polygon
//! `{"polygon": [[x, y], …], "center_of_mass": [x, y], "mu": 0.3, "contacts": [{"edge": i,
//! "t": 0.5}, …]}` (exact convention unless `"convention": "paper"`).
//!
//! Answer: `{"force_closure": bool, "quality": Q, "margin": t*, "uncertain": bool, "rank": r,
//! "wrenches": [[f_x, f_y, λτ], …]}`, the fields of [`grasp2d::metrics::check::Check`] (t* is
//! `null` when the origin is not even in the wrenches' affine hull).

use crate::contacts::{
    contact_list, polygon_primitives, read_convention, read_lambda, read_mu,
    wrench_level_primitives,
};
use crate::fields::{number, object, only_keys, out};
use grasp2d::error::Result;
use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::check::check;
use grasp2d::regions::friction::Convention;
use serde_json::{json, Map, Value};

const WRENCH_KEYS: &[&str] = &["mu", "contacts", "lambda", "convention"];
const POLYGON_KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "simplify",
    "snap_tolerance",
    "mu",
    "contacts",
    "lambda",
    "convention",
];

/// Most contacts `check` accepts: one LP and one convex hull of 2N primitive wrenches
/// (about a millisecond at N = 1000), unlike `regions`, whose grasp count grows as N⁴.
pub const MAX_CHECK_CONTACTS: usize = 1000;

fn answer(wrenches: &[Wrench]) -> Result<Value> {
    let c = check(wrenches)?;
    Ok(json!({
        "force_closure": c.force_closure,
        "quality": out(c.quality),
        "margin": out(c.margin),
        "uncertain": c.uncertain,
        "rank": c.rank,
        "wrenches": wrenches.iter().map(|w| json!([out(w[0]), out(w[1]), out(w[2])])).collect::<Vec<_>>(),
    }))
}

/// Solve one `check` document.
pub fn solve_document(doc: &Value) -> Result<Value> {
    let map = object(doc, "")?;
    if map.contains_key("polygon") {
        return solve_polygon(map);
    }
    only_keys(map, WRENCH_KEYS, "")?;
    let mu = read_mu(map)?;
    let lambda = read_lambda(map)?;
    let convention = read_convention(map, Convention::Paper)?;
    let mut wrenches = Vec::new();
    for (c, item) in contact_list(map, "contacts", MAX_CHECK_CONTACTS)?
        .iter()
        .enumerate()
    {
        let path = format!("contacts[{c}]");
        let cm = object(item, &path)?;
        only_keys(cm, &["theta", "tau", "tau_t"], &path)?;
        let theta = number(cm, "theta", &path)?;
        let tau = number(cm, "tau", &path)?;
        for p in wrench_level_primitives(cm, c, theta, mu, convention, &path)? {
            wrenches.push(p.wrench(tau, lambda));
        }
    }
    answer(&wrenches)
}

fn solve_polygon(map: &Map<String, Value>) -> Result<Value> {
    only_keys(map, POLYGON_KEYS, "")?;
    let outline = crate::outline::read(map, "")?;
    let poly = &outline.polygon;
    let mu = read_mu(map)?;
    let lambda = read_lambda(map)?;
    let convention = read_convention(map, Convention::Exact)?;
    let mut wrenches = Vec::new();
    let mut contacts = Vec::new();
    for (c, item) in contact_list(map, "contacts", MAX_CHECK_CONTACTS)?
        .iter()
        .enumerate()
    {
        // {"edge", "t"} or {"point"} (crate::outline::contact).
        let (e, t) = crate::outline::contact(&outline, item, &format!("contacts[{c}]"))?;
        contacts.push(crate::outline::contact_answer(&e, t));
        let tau_n = e.tau_at(t);
        for p in polygon_primitives(&e, c, poly.center_of_mass(), mu, convention)? {
            wrenches.push(p.wrench(tau_n, lambda));
        }
    }
    let mut v = answer(&wrenches)?;
    if let Value::Object(m) = &mut v {
        m.insert("contacts".into(), Value::Array(contacts));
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
    }
}
