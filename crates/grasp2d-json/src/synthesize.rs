//! `grasp2d synthesize`: documents for [`grasp2d::synthesis`].
//!
//! `{"polygon": [[x, y], …], "center_of_mass"?: [x, y], "simplify"?: tol, "fingers": 2|3|4 (4), "mu": 0,
//! "lambda"?: 1, "margin": 0, "tolerance": 1e-3, "top": 1, "certify_top": false,
//! "time_limit"?: seconds, "reachable_only": false, "finger"?: {"radius": r}}` (true: only the
//! reachable parts of the edges are searched, the default with a round `finger`, whose disc
//! reaches fewer contacts: [`grasp2d::geometry::fingertip`]; `certify_top` true: search on until every one of the `top` grasps is
//! certified, not only the best). With
//! `mu` > 0 each contact gives two primitive wrenches (the physical convention); two or three
//! frictionless fingers are an answer with quality 0 and the reason.
//! The answer: `quality`, `upper_bound`, `gap`, `certified`, `contacts` (`edge`, `t`, `point`,
//! `tau`, `reachable`), `wrenches`, `grasps` (the `top` best on distinct edge sets, each
//! with `edges`, `quality`, `upper_bound` (its edge set's own), `certified`, `contacts`,
//! `wrenches`), `stats`, `trace` (`[seconds, lower, upper]` rows: the bounds against time),
//! and `reason` when the quality is 0.
//!
//! `"objective": "regions"` (default `"quality"`) asks instead for paper 001's independent
//! regions over every choice of edges: the answer of `grasp2d regions` for the edge multiset
//! whose regions have the largest minimum length L (`fingers`, `mu`, `margin`,
//! `reachable_only`, `top` and `time_limit` apply; `tolerance` is refused), plus
//! `objective`, `edges`, `min_length`, `upper_bound`, `gap`, `certified`, `timed_out`, `top`
//! and `stats` (docs/synthesis.md).
//!
//! `"uncertainty": {"contact": δ, "mu"?: [lo, hi]}` asks for robust synthesis instead: the
//! grasp of largest certified worst-case Q ([`crate::robust_synthesis`], docs/robust.md).

use crate::contacts::{contact_value as contact, read_mu, trace_value};
use crate::fields::{only_keys, optional_number, out, shown};
use crate::units::lambda_field;
use crate::units::read_lambda;
use grasp2d::error::{Error, Result};
use grasp2d::geometry::contact::Convention;
use grasp2d::geometry::polygon::{Edge, Polygon};
use grasp2d::geometry::units::auto_lambda;
use grasp2d::regions::Regions;
use grasp2d::synthesis::best_regions::best_regions_observed;
use grasp2d::synthesis::progress::{Progress, IGNORED};
use grasp2d::synthesis::{synthesize_observed, Grasp, RegionRules, Rules};
use serde_json::{json, Map, Value};
use std::sync::atomic::AtomicBool;

const KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "simplify",
    "fingers",
    "mu",
    "lambda",
    "margin",
    "tolerance",
    "top",
    "certify_top",
    "time_limit",
    "reachable_only",
    "objective",
    "gripper",
    "obstacles",
    "finger",
    "uncertainty",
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
    let gripper = crate::gripper::read_gripper(map)?;
    // Obstacles: for the jaws' approach, or the fingers' (quality objective) along the normal.
    let obstacles = crate::gripper::read_obstacles(map)?;
    let tip = crate::gripper::read_fingertip(map)?;
    let objective = map.get("objective").filter(|v| !v.is_null());
    if gripper.is_none()
        && !obstacles.is_empty()
        && objective.is_some_and(|o| o.as_str() != Some("quality"))
    {
        return Err(Error::invalid(
            "obstacles",
            "are read with a gripper, or with fingers for the quality objective (the regions and min_mu searches of fingers do not take them)",
        ));
    }
    if tip.is_some() && objective.is_some_and(|o| o.as_str() != Some("quality")) {
        return Err(Error::invalid(
            "finger",
            "is read with the quality objective only (the regions and min_mu searches take point fingers)",
        ));
    }
    let uncertainty = map.get("uncertainty").filter(|v| !v.is_null());
    if uncertainty.is_some() {
        let objective = map.get("objective").and_then(Value::as_str);
        if gripper.is_some() || objective.is_some_and(|o| o != "quality") {
            return Err(Error::invalid(
                "uncertainty",
                "robust synthesis is for the Q objective with fingers: not with a gripper, \"regions\" or \"min_mu\"",
            ));
        }
    }
    if map.get("objective").and_then(Value::as_str) == Some("min_mu") {
        return least_friction(map, &poly, gripper, obstacles, cancel);
    }
    if let Some(gripper) = gripper {
        return jaw_synthesis(map, &poly, gripper, obstacles, cancel);
    }
    match map.get("objective") {
        None | Some(Value::Null) => {}
        Some(Value::String(s)) if s == "quality" => {}
        Some(Value::String(s)) if s == "regions" => {
            return best_regions(map, &poly, cancel, progress)
        }
        Some(v) => {
            return Err(Error::invalid(
                "objective",
                format!(
                    "must be \"quality\", \"regions\" or \"min_mu\", got {}",
                    shown(v)
                ),
            ))
        }
    }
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
    rules.certify_top = crate::regions::read_bool(map, "certify_top")?;
    rules.time_limit = optional_number(map, "time_limit", "")?;
    // A round fingertip, or obstacles, search only what the fingers reach unless told
    // otherwise (issue 22).
    rules.reachable_only = match map.get("reachable_only") {
        None | Some(Value::Null) if tip.is_some() || !obstacles.is_empty() => true,
        _ => crate::regions::read_bool(map, "reachable_only")?,
    };
    rules.fingertip = tip.unwrap_or_default();
    if let Some(u) = uncertainty {
        if tip.is_some() || !obstacles.is_empty() {
            let field = if tip.is_some() { "finger" } else { "obstacles" };
            return Err(Error::invalid(
                field,
                "robust synthesis (uncertainty) takes point fingers with no obstacles for now",
            ));
        }
        return crate::robust_synthesis::answer(&poly, &rules, u, cancel);
    }
    rules.obstacles = obstacles;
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
            "nodes": s.nodes,
            "unbalanced": s.unbalanced,
            "seconds": out(s.seconds),
        },
        "trace": trace_value(&a.trace),
        "timed_out": a.timed_out,
        "box_limit_reached": a.box_limit_reached,
        "reason": a.reason,
        "lambda": rules.lambda,
    }))
}

/// `"gripper"` (and `"obstacles"`, which the jaws' approach must not meet): the certified best
/// parallel-jaw grasp ([`grasp2d::gripper::synthesize_jaw`]):
/// `quality`, `upper_bound`, `gap`, `certified`, `contacts` (2), `wrenches`, `jaw` (`angle`,
/// `offset`, `opening`, `min_mu`), `stats` (`edge_pairs`, `boxes`, `infeasible`, `seconds`),
/// `timed_out`, `reason`, `lambda`. `mu`, `lambda`, `tolerance` and `time_limit` apply; the
/// finger fields are refused.
fn jaw_synthesis(
    map: &Map<String, Value>,
    poly: &Polygon,
    gripper: grasp2d::gripper::ParallelJaw,
    obstacles: grasp2d::gripper::Obstacles,
    cancel: &AtomicBool,
) -> Result<Value> {
    for key in ["fingers", "margin", "top", "certify_top", "reachable_only"] {
        if map.get(key).is_some_and(|v| !v.is_null()) {
            return Err(Error::invalid(
                key,
                "is not used with a gripper (two jaws, point pads, anywhere their closing line puts them)",
            ));
        }
    }
    match map.get("objective") {
        None | Some(Value::Null) => {}
        Some(Value::String(s)) if s == "quality" => {}
        Some(v) => {
            return Err(Error::invalid(
                "objective",
                format!("must be \"quality\" with a gripper, got {}", shown(v)),
            ))
        }
    }
    let mut rules = grasp2d::gripper::JawRules::new(gripper, read_mu(map)?);
    rules.obstacles = obstacles;
    rules.lambda = read_lambda(map, Some(poly))?;
    if let Some(t) = optional_number(map, "tolerance", "")? {
        rules.tolerance = t;
    }
    rules.time_limit = optional_number(map, "time_limit", "")?;
    let a = grasp2d::gripper::synthesize_jaw_cancellable(poly, &rules, cancel)?;
    let (contacts, wrenches, jaw) = match &a.best {
        Some(g) => (
            g.contacts.iter().map(contact).collect::<Vec<_>>(),
            g.wrenches
                .iter()
                .map(|w| Value::from(w.map(out).to_vec()))
                .collect::<Vec<_>>(),
            crate::gripper::jaw_value(g),
        ),
        None => (Vec::new(), Vec::new(), Value::Null),
    };
    Ok(json!({
        "quality": out(a.quality),
        "upper_bound": out(a.upper_bound),
        "gap": out(a.gap),
        "certified": a.certified,
        "contacts": contacts,
        "wrenches": wrenches,
        "jaw": jaw,
        "stats": {
            "edge_pairs": a.edge_pairs,
            "boxes": a.boxes,
            "infeasible": a.infeasible,
            "seconds": out(a.seconds),
        },
        "timed_out": a.stopped,
        "reason": a.reason,
        "lambda": rules.lambda,
    }))
}

/// `"objective": "min_mu"`: the two-finger (or, with a `gripper`, jaw) grasp needing the least
/// friction ([`grasp2d::gripper::least_friction`]): `objective`, `min_mu` (`null` when no grasp
/// is force closure for any friction), `lower_bound` (no grasp needs less), `gap`,
/// `certified`, `contacts`, `jaw` (with a gripper), `quality` (Q of the contacts at `mu`, 0
/// when `mu` ≤ μ*), `stats` (`boxes`, `seconds`), `timed_out`, `reason`, `lambda`.
fn least_friction(
    map: &Map<String, Value>,
    poly: &Polygon,
    gripper: Option<grasp2d::gripper::ParallelJaw>,
    obstacles: grasp2d::gripper::Obstacles,
    cancel: &AtomicBool,
) -> Result<Value> {
    for key in ["margin", "top", "certify_top", "reachable_only"] {
        if map.get(key).is_some_and(|v| !v.is_null()) {
            return Err(Error::invalid(
                key,
                "is not used with \"objective\": \"min_mu\"",
            ));
        }
    }
    if integer(map, "fingers", 2, 4)?.is_some_and(|k| k != 2)
        || (gripper.is_some() && map.get("fingers").is_some_and(|v| !v.is_null()))
    {
        return Err(Error::invalid(
            "fingers",
            "\"objective\": \"min_mu\" is for two contacts: fingers 2, or a gripper without fingers",
        ));
    }
    let mut rules = grasp2d::gripper::least_friction::LeastFrictionRules {
        gripper,
        obstacles,
        mu: read_mu(map)?,
        lambda: read_lambda(map, Some(poly))?,
        tolerance: 1e-3,
        time_limit: optional_number(map, "time_limit", "")?,
    };
    if let Some(t) = optional_number(map, "tolerance", "")? {
        rules.tolerance = t;
    }
    let a = grasp2d::gripper::least_friction::least_friction(poly, &rules, cancel)?;
    let wrenches: Vec<Value> = match &a.jaw {
        Some(g) => g
            .wrenches
            .iter()
            .map(|w| Value::from(w.map(out).to_vec()))
            .collect(),
        None => Vec::new(),
    };
    Ok(json!({
        "objective": "min_mu",
        "min_mu": crate::gripper::min_mu_value(a.min_mu),
        "lower_bound": out(a.lower_bound),
        "gap": out(a.gap),
        "certified": a.certified,
        "contacts": a.contacts.iter().map(contact).collect::<Vec<_>>(),
        "jaw": a.jaw.as_ref().map_or(Value::Null, crate::gripper::jaw_value),
        "wrenches": wrenches,
        "quality": out(a.quality),
        "stats": {"boxes": a.boxes, "seconds": out(a.seconds)},
        "timed_out": a.stopped,
        "reason": a.reason,
        "lambda": rules.lambda,
    }))
}

/// `"objective": "regions"`: the edge set of `poly` with the longest independent regions
/// ([`grasp2d::synthesis::best_regions`]), answered as `grasp2d regions` answers for those
/// edges, plus `objective`, `edges`, `min_length`, `top` (`[{"edges", "min_length"}]`, best
/// first) and `stats`.
fn best_regions(
    map: &Map<String, Value>,
    poly: &Polygon,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Value> {
    for key in ["tolerance", "certify_top"] {
        if map.get(key).is_some_and(|v| !v.is_null()) {
            return Err(Error::invalid(
                key,
                "is not used with \"objective\": \"regions\" (the search is exact unless a time_limit stops it)",
            ));
        }
    }
    let mut rules = RegionRules {
        mu: read_mu(map)?,
        ..RegionRules::default()
    };
    if let Some(k) = integer(map, "fingers", 2, 4)? {
        rules.fingers = k as usize;
    }
    if let Some(m) = optional_number(map, "margin", "")? {
        rules.margin = m;
    }
    if let Some(k) = integer(map, "top", 1, MAX_TOP)? {
        rules.top = k as usize;
    }
    rules.reachable_only = crate::regions::read_bool(map, "reachable_only")?;
    rules.time_limit = optional_number(map, "time_limit", "")?;
    // λ does not enter the regions; reported as the regions command reports it.
    let lambda = match lambda_field(map)? {
        None => auto_lambda(poly).ok(),
        Some(l) => Some(l.resolve(Some(poly))?),
    };
    let a = best_regions_observed(poly, &rules, cancel, progress)?;
    let name = crate::regions::convention_name(rules.mu, Convention::Exact);
    let mut v = match a.choices.first() {
        Some(c) => {
            let edges: Vec<Edge> = c.edges.iter().map(|&i| poly.edge(i)).collect();
            let mut v = crate::regions::write_answer(&c.regions, Some(&edges), name, lambda);
            if let Some(r) = &c.reachable_ranges {
                crate::regions::reachable_fields(&mut v, r, &edges);
            }
            v
        }
        None => {
            let none = Regions {
                best: None,
                grasps: Vec::new(),
                reason: a.reason.clone(),
                unsolved: 0,
            };
            crate::regions::write_answer(&none, None, name, lambda)
        }
    };
    let s = a.stats;
    v["objective"] = json!("regions");
    v["edges"] = json!(a.choices.first().map(|c| c.edges.clone()));
    v["min_length"] = json!(out(a.min_length()));
    v["top"] = Value::Array(
        a.choices
            .iter()
            .map(|c| json!({"edges": c.edges, "min_length": out(c.min_length())}))
            .collect(),
    );
    v["upper_bound"] = json!(out(a.upper_bound));
    v["gap"] = json!(out(a.gap()));
    v["certified"] = json!(a.certified());
    v["timed_out"] = json!(a.timed_out);
    v["stats"] = json!({
        "edge_sets": s.edge_sets,
        "no_closure": s.no_closure,
        "pruned_by_bound": s.pruned_by_bound,
        "solved": s.solved,
        "unexplored": s.unexplored,
        "seconds": out(a.seconds),
    });
    if let Some(r) = &a.reason {
        v["reason"] = json!(r);
    }
    Ok(v)
}
