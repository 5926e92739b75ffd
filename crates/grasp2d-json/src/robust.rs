//! `check`'s `"uncertainty"` field on polygon documents (issue 23, `docs/robust.md`): the
//! certified worst case of the grasp when each contact may land anywhere within an arc length
//! of its nominal point and μ anywhere in an interval, and on request the tolerance radius.
//!
//! `"uncertainty": {"contact": δ or [δ_0, …], "mu": [lo, hi], "tolerance": 1e-3,
//! "max_boxes": 1000000, "time_limit": s, "radius": true or {"q_min": q}}`, every field
//! optional. The answer gains `"robust": {"quality_lower", "quality_upper", "certified",
//! "stop", "worst": {"contacts": [{"edge", "t", "point", "reachable"}], "mu"}, "boxes",
//! "radius"?}`; `quality_upper` is the worst grasp's Q recomputed by the ordinary check.

use crate::contacts::polygon_primitives;
use crate::fields::{as_number, object, only_keys, optional_number, out};
use crate::outline::{contact_answer, Outline};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::contact::Convention;
use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::check::check;
use grasp2d::robust::grasp::{Contact, Grasp};
use grasp2d::robust::pose_worst::{worst_pose, Hand};
use grasp2d::robust::radius::{radius, Radius};
use grasp2d::robust::sampling::{estimate, samples_for, Distribution};
use grasp2d::robust::worst::{worst_case, Goal, Limits, Stop, Uncertainty};
use serde_json::{json, Map, Value};

const KEYS: &[&str] = &[
    "contact",
    "mu",
    "tolerance",
    "max_boxes",
    "time_limit",
    "radius",
    "probability",
    "pose",
    "pose_samples",
    "pose_seed",
    "pose_max_boxes",
];

const PROBABILITY_KEYS: &[&str] = &[
    "distribution",
    "sigma",
    "mu_sigma",
    "samples",
    "width",
    "confidence",
    "seed",
];

/// Most contacts a document with `"uncertainty"` may have: the products of pieces grow as
/// 2^k or more, each box costs a hull of 2k wrenches.
pub const MAX_UNCERTAIN_CONTACTS: usize = 32;

/// Relative width of the tolerance radius' bracket.
const RADIUS_REL: f64 = 1e-6;

/// What `"uncertainty"` asks.
struct Request {
    unc: Uncertainty,
    lim: Limits,
    /// `None`: no radius; `Some(None)`: force closure only; `Some(Some(q))`: also Q ≥ q.
    radius: Option<Option<f64>>,
}

fn read(v: &Value, k: usize) -> Result<Request> {
    let p = "uncertainty";
    let map = object(v, p)?;
    only_keys(map, KEYS, p)?;
    let contact = match map.get("contact") {
        None | Some(Value::Null) => vec![0.0; k],
        Some(Value::Array(a)) => {
            if a.len() != k {
                return Err(Error::invalid(
                    "uncertainty.contact",
                    format!("has {} radii for {k} contacts", a.len()),
                ));
            }
            a.iter()
                .enumerate()
                .map(|(i, x)| as_number(x, &format!("uncertainty.contact[{i}]")))
                .collect::<Result<_>>()?
        }
        Some(x) => vec![as_number(x, "uncertainty.contact")?; k],
    };
    for (i, &d) in contact.iter().enumerate() {
        if d < 0.0 {
            let f = if matches!(map.get("contact"), Some(Value::Array(_))) {
                format!("uncertainty.contact[{i}]")
            } else {
                "uncertainty.contact".into()
            };
            return Err(Error::invalid(f, format!("must be non-negative, got {d}")));
        }
    }
    let mu = read_mu_interval(map)?;
    let mut lim = Limits::default();
    if let Some(t) = optional_number(map, "tolerance", p)? {
        lim.tolerance = t;
    }
    if let Some(b) = optional_number(map, "max_boxes", p)? {
        if !(b >= 1.0 && b.fract() == 0.0) {
            return Err(Error::invalid(
                "uncertainty.max_boxes",
                format!("must be a positive integer, got {b}"),
            ));
        }
        lim.max_boxes = b.min(1e15) as usize;
    }
    lim.time_limit = optional_number(map, "time_limit", p)?;
    let radius = match map.get("radius") {
        None | Some(Value::Null) | Some(Value::Bool(false)) => None,
        Some(Value::Bool(true)) => Some(None),
        Some(Value::Object(r)) => {
            only_keys(r, &["q_min"], "uncertainty.radius")?;
            Some(optional_number(r, "q_min", "uncertainty.radius")?)
        }
        Some(x) => {
            return Err(Error::invalid(
                "uncertainty.radius",
                format!("must be true or {{\"q_min\": q}}, got {x}"),
            ))
        }
    };
    Ok(Request {
        unc: Uncertainty { contact, mu },
        lim,
        radius,
    })
}

fn stop_name(s: Stop) -> &'static str {
    match s {
        Stop::Done => "done",
        Stop::Boxes => "max_boxes",
        Stop::Time => "time_limit",
        Stop::Resolution => "resolution",
    }
}

fn radius_answer(r: &Radius) -> Value {
    json!({
        "proved": out(r.proved),
        "refuted": r.refuted.map_or(Value::Null, out),
        "unbounded": r.unbounded,
        "undecided": r.undecided,
    })
}

/// A non-negative integer field (an exact double up to 2⁵³).
fn count(map: &Map<String, Value>, key: &str, path: &str) -> Result<Option<u64>> {
    match optional_number(map, key, path)? {
        None => Ok(None),
        Some(x) if x >= 0.0 && x.fract() == 0.0 && x <= 9.007_199_254_740_992e15 => {
            Ok(Some(x as u64))
        }
        Some(x) => Err(Error::invalid(
            format!("{path}.{key}"),
            format!("must be a non-negative integer, got {x}"),
        )),
    }
}

/// The `probability` request and its answer: sampled estimates beside the worst case.
fn probability(outline: &Outline, v: &Value, g: &Grasp, unc: &Uncertainty) -> Result<Value> {
    let p = "uncertainty.probability";
    let map = object(v, p)?;
    only_keys(map, PROBABILITY_KEYS, p)?;
    let k = g.contacts.len();
    let name = match map.get("distribution") {
        None | Some(Value::Null) => "uniform",
        Some(Value::String(s)) if s == "uniform" || s == "normal" => s.as_str(),
        Some(x) => {
            return Err(Error::invalid(
                format!("{p}.distribution"),
                format!("must be \"uniform\" or \"normal\", got {x}"),
            ))
        }
    };
    let dist = if name == "uniform" {
        for key in ["sigma", "mu_sigma"] {
            if map.contains_key(key) {
                return Err(Error::invalid(
                    format!("{p}.{key}"),
                    "is read only with \"distribution\": \"normal\" (uniform samples the uncertainty set)",
                ));
            }
        }
        Distribution::Uniform {
            contact: unc.contact.clone(),
            mu: unc.mu.unwrap_or([g.mu, g.mu]),
        }
    } else {
        let sigma = match map.get("sigma") {
            None | Some(Value::Null) => vec![0.0; k],
            Some(Value::Array(a)) if a.len() == k => a
                .iter()
                .enumerate()
                .map(|(i, x)| as_number(x, &format!("{p}.sigma[{i}]")))
                .collect::<Result<_>>()?,
            Some(Value::Array(a)) => {
                return Err(Error::invalid(
                    format!("{p}.sigma"),
                    format!("has {} values for {k} contacts", a.len()),
                ))
            }
            Some(x) => vec![as_number(x, &format!("{p}.sigma"))?; k],
        };
        if sigma.iter().any(|&x| x < 0.0) {
            return Err(Error::invalid(format!("{p}.sigma"), "must be non-negative"));
        }
        let mu = optional_number(map, "mu_sigma", p)?.unwrap_or(0.0);
        if mu < 0.0 {
            return Err(Error::invalid(
                format!("{p}.mu_sigma"),
                "must be non-negative",
            ));
        }
        Distribution::Normal { contact: sigma, mu }
    };
    let confidence = optional_number(map, "confidence", p)?.unwrap_or(0.95);
    let width = optional_number(map, "width", p)?;
    let samples = match (count(map, "samples", p)?, width) {
        (Some(_), Some(_)) => {
            return Err(Error::invalid(
                format!("{p}.width"),
                "give samples or width, not both",
            ))
        }
        (Some(n), None) => n.min(u64::from(u32::MAX)) as usize,
        (None, w) => {
            samples_for(0.5 * w.unwrap_or(0.02), confidence).map_err(|e| e.within("uncertainty"))?
        }
    };
    let seed = count(map, "seed", p)?.unwrap_or(0);
    let e = estimate(&outline.polygon, g, &dist, samples, confidence, seed)
        .map_err(|e| e.within("uncertainty"))?;
    Ok(json!({
        "distribution": name,
        "samples": e.samples,
        "confidence": out(e.confidence),
        "seed": seed,
        "force_closure": {"fraction": out(e.p_force_closure), "interval": [out(e.p_interval[0]), out(e.p_interval[1])], "method": "clopper-pearson"},
        "mean_quality": {"value": out(e.mean_quality), "interval": [out(e.mean_interval[0]), out(e.mean_interval[1])], "method": "hoeffding, Q in [0, 1]"},
        "min_quality": out(e.min_quality),
    }))
}

/// Default most boxes of the pose search: its boxes are three- or four-dimensional and their
/// bound loses the coupling of the contacts, so certifying 10⁻³ can take 10⁵–10⁶ boxes.
pub const POSE_MAX_BOXES: u64 = 20_000;

/// `uncertainty.pose`: the proved worst case over the pose box (`grasp2d::robust::pose_worst`),
/// with the sampled estimates.
fn pose(
    outline: &Outline,
    v: &Value,
    umap: &Map<String, Value>,
    g: &Grasp,
    unc: &Uncertainty,
    lim: &Limits,
    hand: &Hand,
) -> Result<Value> {
    let p = "uncertainty.pose";
    let half = match v.as_array() {
        Some(a) if a.len() == 3 => [
            as_number(&a[0], &format!("{p}[0]"))?,
            as_number(&a[1], &format!("{p}[1]"))?,
            as_number(&a[2], &format!("{p}[2]"))?,
        ],
        _ => {
            return Err(Error::invalid(
                p,
                format!("must be [dx, dy, dtheta], got {v}"),
            ))
        }
    };
    let n = count(umap, "pose_samples", "uncertainty")?.unwrap_or(1000);
    let seed = count(umap, "pose_seed", "uncertainty")?.unwrap_or(0);
    let boxes = match count(umap, "pose_max_boxes", "uncertainty")? {
        Some(0) => {
            return Err(Error::invalid(
                "uncertainty.pose_max_boxes",
                "must be at least 1",
            ))
        }
        Some(b) => b,
        None => POSE_MAX_BOXES,
    };
    let lim = Limits {
        max_boxes: boxes.min(1 << 40) as usize,
        ..*lim
    };
    let poly = &outline.polygon;
    let e = worst_pose(
        poly,
        hand,
        g,
        half,
        unc.mu,
        &lim,
        n.min(u64::from(u32::MAX)) as usize,
        seed,
    )?;
    // quality_upper as the ordinary check answers the worst pose's grasp, to the last bit.
    let upper = match (&e.jaw, &e.contacts, hand) {
        (Some(jp), _, Hand::Jaw { gripper, .. }) => {
            let jg = grasp2d::gripper::jaw_grasp(poly, gripper, jp, e.mu, g.lambda)?;
            if jg.quality == 0.0 {
                0.0
            } else {
                check(&jg.wrenches)?.quality
            }
        }
        (_, Some(cs), _) => checked_quality(outline, cs, e.mu, g.lambda, g.convention)?,
        _ => e.quality_upper,
    };
    let lower = e.quality_lower.min(upper);
    let mut worst = Map::new();
    worst.insert(
        "contacts".into(),
        e.contacts.map_or(Value::Null, |cs| {
            cs.iter()
                .map(|&(i, t)| contact_answer(poly, &poly.edge(i), t))
                .collect()
        }),
    );
    worst.insert("mu".into(), out(e.mu));
    worst.insert(
        "pose".into(),
        json!([out(e.pose[0]), out(e.pose[1]), out(e.pose[2])]),
    );
    if let Some(j) = e.jaw {
        worst.insert(
            "jaw".into(),
            json!({"angle": out(j.angle), "offset": out(j.offset)}),
        );
    }
    Ok(json!({
        "proved": true,
        "method": "branch and bound over boxes of poses: each contact enclosed in pieces of edges, the corner bound over their products (docs/robust.md)",
        "quality_lower": out(lower),
        "quality_upper": out(upper),
        "certified": e.certified,
        "stop": stop_name(e.stop),
        "boxes": e.boxes,
        "max_boxes": boxes,
        "samples": e.samples,
        "seed": seed,
        "min_quality": out(e.sampled_min),
        "mean_quality": out(e.sampled_mean),
        "misses": e.misses,
        "worst": Value::Object(worst),
    }))
}

/// The Q of contacts at friction μ by the ordinary check's path (`check.rs`'s `solve_polygon`).
fn checked_quality(
    outline: &Outline,
    contacts: &[Contact],
    mu: f64,
    lambda: f64,
    convention: Convention,
) -> Result<f64> {
    let poly = &outline.polygon;
    let mut w: Vec<Wrench> = Vec::new();
    for (c, &(e, t)) in contacts.iter().enumerate() {
        let edge = poly.edge(e);
        for p in polygon_primitives(&edge, c, poly.center_of_mass(), mu, convention)? {
            w.push(p.wrench(edge.tau_at(t), lambda));
        }
    }
    Ok(check(&w)?.quality)
}

/// The `robust` answer of a polygon grasp with contacts `contacts`, nominal μ, λ and
/// convention, held by `hand` (fingers on the contacts, or a jaw pose whose contacts they are;
/// empty when the jaw line misses the object).
pub fn answer(
    outline: &Outline,
    value: &Value,
    contacts: Vec<Contact>,
    (mu, lambda, convention): (f64, f64, Convention),
    hand: &Hand,
) -> Result<Value> {
    let poly = &outline.polygon;
    if contacts.len() > MAX_UNCERTAIN_CONTACTS {
        return Err(Error::invalid(
            "uncertainty",
            format!(
                "takes at most {MAX_UNCERTAIN_CONTACTS} contacts, the document has {}",
                contacts.len()
            ),
        ));
    }
    let req = read(value, contacts.len())?;
    let umap = object(value, "uncertainty")?;
    let g = Grasp {
        contacts,
        mu,
        lambda,
        convention,
    };
    if g.contacts.is_empty() {
        // A jaw line that misses the object: no contacts to perturb; the pose may still bring
        // the object onto the line.
        let mut m = Map::new();
        m.insert("quality_lower".into(), json!(0.0));
        m.insert("quality_upper".into(), json!(0.0));
        m.insert("certified".into(), json!(true));
        m.insert("stop".into(), json!("done"));
        m.insert("reason".into(), json!("the closing line misses the object"));
        for key in ["radius", "probability"] {
            if umap
                .get(key)
                .is_some_and(|v| !v.is_null() && *v != json!(false))
            {
                return Err(Error::invalid(
                    format!("uncertainty.{key}"),
                    "needs contacts: the closing line misses the object",
                ));
            }
        }
        if let Some(p) = umap.get("pose") {
            m.insert(
                "pose".into(),
                pose(outline, p, umap, &g, &req.unc, &req.lim, hand)?,
            );
        }
        return Ok(Value::Object(m));
    }
    let w = worst_case(poly, &g, &req.unc, &req.lim, Goal::Worst)?;
    let q = checked_quality(outline, &w.contacts, w.mu, lambda, convention)?;
    let mut m = Map::new();
    m.insert("quality_lower".into(), out(w.quality_lower));
    m.insert("quality_upper".into(), out(q));
    m.insert("certified".into(), json!(w.certified));
    m.insert("stop".into(), json!(stop_name(w.stop)));
    m.insert(
        "worst".into(),
        json!({
            "contacts": w.contacts.iter().map(|&(e, t)| contact_answer(poly, &poly.edge(e), t)).collect::<Vec<_>>(),
            "mu": out(w.mu),
        }),
    );
    m.insert("boxes".into(), json!(w.boxes));
    m.insert("tolerance".into(), out(req.lim.tolerance));
    if let Some(q_min) = req.radius {
        let all: Vec<usize> = (0..g.contacts.len()).collect();
        let one = |which: &[usize], q: Option<f64>| {
            radius(poly, &g, which, req.unc.mu, q, RADIUS_REL, &req.lim).map(|r| radius_answer(&r))
        };
        let mut r = Map::new();
        r.insert("force_closure".into(), one(&all, None)?);
        if let Some(q) = q_min {
            r.insert("quality".into(), one(&all, Some(q))?);
            r.insert("q_min".into(), out(q));
        }
        let mut fingers = Vec::new();
        for i in 0..g.contacts.len() {
            let mut f = Map::new();
            f.insert("force_closure".into(), one(&[i], None)?);
            if let Some(q) = q_min {
                f.insert("quality".into(), one(&[i], Some(q))?);
            }
            fingers.push(Value::Object(f));
        }
        r.insert("fingers".into(), Value::Array(fingers));
        m.insert("radius".into(), Value::Object(r));
    }
    if let Some(p) = umap.get("probability") {
        m.insert("probability".into(), probability(outline, p, &g, &req.unc)?);
    }
    if let Some(p) = umap.get("pose") {
        m.insert(
            "pose".into(),
            pose(outline, p, umap, &g, &req.unc, &req.lim, hand)?,
        );
    }
    Ok(Value::Object(m))
}

/// The optional `uncertainty.mu`: an interval `[lo, hi]` with 0 ≤ lo ≤ hi (check's and robust
/// synthesis' alike).
pub(crate) fn read_mu_interval(map: &Map<String, Value>) -> Result<Option<[f64; 2]>> {
    Ok(match map.get("mu") {
        None | Some(Value::Null) => None,
        Some(Value::Array(a)) if a.len() == 2 => {
            let lo = as_number(&a[0], "uncertainty.mu[0]")?;
            let hi = as_number(&a[1], "uncertainty.mu[1]")?;
            if !(lo >= 0.0 && lo <= hi) {
                return Err(Error::invalid(
                    "uncertainty.mu",
                    format!("must be [lo, hi] with 0 <= lo <= hi, got [{lo}, {hi}]"),
                ));
            }
            Some([lo, hi])
        }
        Some(x) => {
            return Err(Error::invalid(
                "uncertainty.mu",
                format!("must be an interval [lo, hi], got {x}"),
            ))
        }
    })
}
