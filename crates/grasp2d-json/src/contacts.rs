//! Readers shared by the commands that take contacts (`regions`, `check`): friction μ, the
//! friction convention, the contact list and the primitive wrenches of a
//! contact given at wrench level or on a polygon edge; and the answer forms a search writes
//! (`synthesize`, robust synthesis): a contact it placed, its bounds against time.

use crate::fields::{array, number, optional_number, out};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::contact::{self, Convention, Primitive};
use grasp2d::geometry::polygon::Edge;
use grasp2d::synthesis::problem::TracePoint;
use grasp2d::synthesis::Contact;
use serde_json::{json, Map, Value};

/// `mu` (absent: 0), checked non-negative.
pub fn read_mu(map: &Map<String, Value>) -> Result<f64> {
    let mu = optional_number(map, "mu", "")?.unwrap_or(0.0);
    contact::half_angle(mu)?;
    Ok(mu)
}

/// `convention` (absent: `default`).
pub fn read_convention(map: &Map<String, Value>, default: Convention) -> Result<Convention> {
    match map.get("convention") {
        None | Some(Value::Null) => Ok(default),
        Some(Value::String(s)) => Convention::parse(s, "convention"),
        Some(v) => Err(Error::invalid(
            "convention",
            format!("must be a string, got {v}"),
        )),
    }
}

/// The contact list, checked non-empty and within `limit` contacts.
pub fn contact_list<'a>(
    map: &'a Map<String, Value>,
    key: &str,
    limit: usize,
) -> Result<&'a Vec<Value>> {
    let list = array(map, key, "")?;
    if list.is_empty() {
        return Err(Error::invalid(key, "is empty"));
    }
    if list.len() > limit {
        return Err(Error::invalid(
            key,
            format!("has {} contacts, above the limit of {limit}", list.len()),
        ));
    }
    Ok(list)
}

/// The primitive wrenches of wrench-level contact `c` with direction θ and (if μ > 0) `tau_t`.
pub fn wrench_level_primitives(
    cm: &Map<String, Value>,
    c: usize,
    theta: f64,
    mu: f64,
    convention: Convention,
    path: &str,
) -> Result<Vec<Primitive>> {
    if mu == 0.0 {
        // Validated if given, unused without friction.
        optional_number(cm, "tau_t", path)?;
        return Ok(vec![Primitive::frictionless(c, theta)]);
    }
    let tau_t = number(cm, "tau_t", path)?;
    Ok(contact::primitives(c, theta, tau_t, mu, convention)
        .map_err(|e| e.within(path))?
        .to_vec())
}

/// The primitive wrenches of a contact on polygon edge `edge`.
pub fn polygon_primitives(
    edge: &Edge,
    c: usize,
    center: [f64; 2],
    mu: f64,
    convention: Convention,
) -> Result<Vec<Primitive>> {
    contact::edge_primitives(c, edge, center, mu, convention)
}

/// A contact a search placed, as its answers write it: `{"edge", "t", "point", "tau",
/// "reachable"}`.
pub(crate) fn contact_value(c: &Contact) -> Value {
    json!({
        "edge": c.edge,
        "t": out(c.t),
        "point": [out(c.point[0]), out(c.point[1])],
        "tau": out(c.tau),
        "reachable": c.reachable,
    })
}

/// A search's `trace`: its `[seconds, lower, upper]` rows, the bounds against time.
pub(crate) fn trace_value(trace: &[TracePoint]) -> Value {
    trace
        .iter()
        .map(|p| json!([out(p.seconds), out(p.lower), out(p.upper)]))
        .collect()
}
