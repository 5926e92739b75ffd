//! `grasp2d synthesize`: documents for [`grasp2d::synthesis`].
//!
//! `{"polygon": [[x, y], …], "center_of_mass"?: [x, y], "fingers": 2|3|4 (4), "mu": 0,
//! "lambda"?: 1, "margin": 0, "tolerance": 1e-3, "top": 1, "time_limit"?: seconds,
//! "reachable_only": false}` (true: only the reachable parts of the edges are searched). With
//! `mu` > 0 each contact gives two primitive wrenches (the physical convention); two or three
//! frictionless fingers are an answer with quality 0 and the reason.
//! The answer: `quality`, `upper_bound`, `gap`, `certified`, `contacts` (`edge`, `t`, `point`,
//! `tau`, `reachable`), `wrenches`, `grasps` (the `top` best on distinct edge sets, each
//! with `edges`, `quality`, `upper_bound` (its edge set's own), `certified`, `contacts`,
//! `wrenches`), `stats`, `trace` (`[seconds, lower, upper]` rows: the bounds against time),
//! and `reason` when the quality is 0.

use crate::contacts::read_mu;
use crate::fields::{only_keys, optional_number, out, shown};
use crate::units::read_lambda;
use grasp2d::error::{Error, Result};
use grasp2d::synthesis::progress::{Progress, IGNORED};
use grasp2d::synthesis::{synthesize_observed, Contact, Grasp, Rules};
use serde_json::{json, Map, Value};
use std::sync::atomic::AtomicBool;

const KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "fingers",
    "mu",
    "lambda",
    "margin",
    "tolerance",
    "top",
    "time_limit",
    "reachable_only",
];

/// Largest `top` accepted.
pub const MAX_TOP: u64 = 1000;

fn integer(map: &Map<String, Value>, key: &str, lo: u64, hi: u64) -> Result<Option<u64>> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => match v.as_u64() {
            Some(n) if (lo..=hi).contains(&n) => Ok(Some(n)),
            _ => Err(Error::invalid(
                key,
                format!("must be an integer from {lo} to {hi}, got {}", shown(v)),
            )),
        },
    }
}

fn contact(c: &Contact) -> Value {
    json!({"edge": c.edge, "t": out(c.t), "point": [out(c.point[0]), out(c.point[1])], "tau": out(c.tau), "reachable": c.reachable})
}

/// One of `grasps`: its edge set, its Q, its set's own upper bound, `certified` (Q within the
/// tolerance of the answer's upper bound: docs/synthesis.md, "Top k") and contacts.
fn grasp(g: &Grasp) -> Value {
    json!({
        "edges": g.contacts.iter().map(|c| c.edge).collect::<Vec<_>>(),
        "quality": out(g.quality),
        "upper_bound": out(g.upper_bound),
        "certified": g.certified,
        "contacts": g.contacts.iter().map(contact).collect::<Vec<_>>(),
        "wrenches": g.wrenches.iter().map(|w| w.map(out).to_vec()).collect::<Vec<_>>(),
    })
}

/// Read one synthesis document, search, and write the answer.
pub fn solve_document(doc: &Value) -> Result<Value> {
    solve_document_cancellable(doc, &grasp2d::cancel::NEVER)
}

/// [`solve_document`], stopping with `Error::Interrupted` once `cancel` is set.
pub fn solve_document_cancellable(doc: &Value, cancel: &AtomicBool) -> Result<Value> {
    solve_document_observed(doc, cancel, &IGNORED)
}

/// [`solve_document_cancellable`], writing the search's state to `progress` as it runs.
pub fn solve_document_observed(
    doc: &Value,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Value> {
    let map = crate::fields::object(doc, "")?;
    only_keys(map, KEYS, "")?;
    let poly = crate::outline::read(map, "")?.polygon;
    let mut rules = Rules {
        mu: read_mu(map)?,
        lambda: read_lambda(map, Some(&poly))?,
        ..Rules::default()
    };
    if let Some(k) = integer(map, "fingers", 2, 4)? {
        rules.fingers = k as usize;
    }
    if let Some(m) = optional_number(map, "margin", "")? {
        rules.margin = m;
    }
    if let Some(t) = optional_number(map, "tolerance", "")? {
        rules.tolerance = t;
    }
    if let Some(k) = integer(map, "top", 1, MAX_TOP)? {
        rules.top = k as usize;
    }
    rules.time_limit = optional_number(map, "time_limit", "")?;
    rules.reachable_only = crate::regions::read_bool(map, "reachable_only")?;
    let a = synthesize_observed(&poly, &rules, cancel, progress)?;
    let (contacts, wrenches) = match &a.best {
        Some(g) => (
            g.contacts.iter().map(contact).collect::<Vec<_>>(),
            g.wrenches
                .iter()
                .map(|w| Value::from(w.map(out).to_vec()))
                .collect::<Vec<_>>(),
        ),
        None => (Vec::new(), Vec::new()),
    };
    let s = a.stats;
    Ok(json!({
        "quality": out(a.quality),
        "upper_bound": out(a.upper_bound),
        "gap": out(a.gap),
        "certified": a.certified,
        "contacts": contacts,
        "wrenches": wrenches,
        "grasps": a.grasps.iter().map(grasp).collect::<Vec<_>>(),
        "stats": {
            "edge_sets": s.edge_sets,
            "pruned_by_bound": s.pruned_by_bound,
            "solved": s.solved,
            "unexplored": s.unexplored,
            "boxes": s.boxes,
            "unbalanced": s.unbalanced,
            "seconds": out(s.seconds),
        },
        "trace": a
            .trace
            .iter()
            .map(|p| json!([out(p.seconds), out(p.lower), out(p.upper)]))
            .collect::<Vec<_>>(),
        "timed_out": a.timed_out,
        "box_limit_reached": a.box_limit_reached,
        "reason": a.reason,
        "lambda": rules.lambda,
    }))
}
