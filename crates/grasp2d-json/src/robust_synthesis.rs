//! `grasp2d synthesize` with `"uncertainty"` (issue 23, item 4; docs/robust.md, "Robust
//! synthesis"): the grasp whose worst-case Q is largest ([`grasp2d::robust::synthesis`]).
//!
//! `"uncertainty": {"contact": δ, "mu"?: [lo, hi]}` (one δ for every finger). The answer is the
//! ordinary synthesis answer's shape for the robust objective — `quality` is the proved
//! worst-case Q of `contacts`, `upper_bound` bounds every grasp's worst case, `gap` and
//! `certified` compare the two, `wrenches` are the nominal ones, `grasps` is empty — plus
//! `robust: {quality_lower, quality_upper, upper_bound, gap, certified, nominal_quality,
//! nominal_optimum, nominal_upper_bound, given_up, worst: {contacts, mu}, stop, uncertainty}`.
//! `fingers`, `mu` (nominal), `lambda`, `margin`, `tolerance` and `time_limit` apply; `top`
//! above 1, `certify_top`, `reachable_only`, a `gripper` and the other objectives are refused.

use crate::contacts::{contact_value, trace_value};
use crate::fields::{as_number, object, only_keys, out};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::polygon::Polygon;
use grasp2d::regions::friction::Convention;
use grasp2d::robust::grasp::wrenches;
use grasp2d::robust::synthesis::{robust_synthesize, stop_name, SetUncertainty};
use grasp2d::synthesis::Rules;
use serde_json::{json, Map, Value};
use std::sync::atomic::AtomicBool;

/// The keys check's uncertainty takes that synthesis does not.
const CHECK_ONLY: &[&str] = &[
    "tolerance",
    "max_boxes",
    "time_limit",
    "radius",
    "probability",
    "pose",
    "pose_samples",
    "pose_seed",
];

/// Read `"uncertainty"` for a synthesis.
pub fn read(v: &Value) -> Result<SetUncertainty> {
    let p = "uncertainty";
    let map = object(v, p)?;
    for key in CHECK_ONLY {
        if map.contains_key(*key) {
            return Err(Error::invalid(
                format!("uncertainty.{key}"),
                "is not supported by synthesize (check a grasp with it); synthesize takes contact and mu, and the document's tolerance and time_limit",
            ));
        }
    }
    only_keys(map, &["contact", "mu"], p)?;
    let contact =
        match map.get("contact") {
            None | Some(Value::Null) => 0.0,
            Some(Value::Array(_)) => return Err(Error::invalid(
                "uncertainty.contact",
                "must be one number for synthesize (the fingers are interchangeable), got a list",
            )),
            Some(x) => as_number(x, "uncertainty.contact")?,
        };
    if contact < 0.0 {
        return Err(Error::invalid(
            "uncertainty.contact",
            format!("must be non-negative, got {contact}"),
        ));
    }
    let mu = crate::robust::read_mu_interval(map)?;
    Ok(SetUncertainty { contact, mu })
}

/// The robust synthesis answer (module docs).
pub fn answer(
    poly: &Polygon,
    rules: &Rules,
    uncertainty: &Value,
    cancel: &AtomicBool,
) -> Result<Value> {
    let u = read(uncertainty)?;
    let a = robust_synthesize(poly, rules, &u, cancel)?;
    let contacts: Vec<(usize, f64)> = a.contacts.iter().map(|c| (c.edge, c.t)).collect();
    let nominal_wrenches = if contacts.is_empty() {
        Vec::new()
    } else {
        wrenches(poly, &contacts, rules.mu, rules.lambda, Convention::Exact)?
    };
    let mut robust = Map::new();
    robust.insert("quality_lower".into(), out(a.quality_lower));
    robust.insert("quality_upper".into(), out(a.quality_upper));
    robust.insert("upper_bound".into(), out(a.upper_bound));
    robust.insert("gap".into(), out(a.gap));
    robust.insert("certified".into(), json!(a.certified));
    robust.insert("nominal_quality".into(), out(a.nominal_quality));
    robust.insert("nominal_optimum".into(), out(a.nominal_optimum));
    robust.insert("nominal_upper_bound".into(), out(a.nominal_upper_bound));
    robust.insert("given_up".into(), out(a.given_up));
    robust.insert(
        "worst".into(),
        match &a.worst {
            Some(w) => json!({
                "contacts": w.contacts.iter().map(|&(e, t)| crate::outline::contact_answer(poly, &poly.edge(e), t)).collect::<Vec<_>>(),
                "mu": out(w.mu),
            }),
            None => Value::Null,
        },
    );
    robust.insert(
        "stop".into(),
        a.worst
            .as_ref()
            .map_or(Value::Null, |w| json!(stop_name(w.stop))),
    );
    robust.insert(
        "uncertainty".into(),
        json!({"contact": out(u.contact), "mu": u.mu.map(|m| [out(m[0]), out(m[1])])}),
    );
    Ok(json!({
        "quality": out(a.quality_lower),
        "upper_bound": out(a.upper_bound),
        "gap": out(a.gap),
        "certified": a.certified,
        "contacts": a.contacts.iter().map(contact_value).collect::<Vec<_>>(),
        "wrenches": nominal_wrenches.iter().map(|w| w.map(out).to_vec()).collect::<Vec<_>>(),
        "grasps": [],
        "stats": {
            "edge_sets": a.edge_sets,
            "boxes": a.boxes,
            "seconds": out(a.seconds),
        },
        "trace": trace_value(&a.trace),
        "timed_out": a.timed_out,
        "box_limit_reached": a.box_limit_reached,
        "reason": a.reason,
        "lambda": rules.lambda,
        "robust": Value::Object(robust),
    }))
}
