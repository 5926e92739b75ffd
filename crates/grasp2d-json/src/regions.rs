//! `grasp2d regions`: documents for [`grasp2d::regions`] (paper 001).
//!
//! Wrench-level input (the paper's table; torques in the [`Convention::Paper`] convention unless
//! `"convention": "exact"`):
//! `{"mu": 0.3, "contacts": [{"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
//! …], "lambda": 1}`. With `mu` 0 or absent the contacts are frictionless and `tau_t` is not needed.
//!
//! Polygon input (physically exact primitive wrenches, [`Convention::Exact`], unless
//! `"convention": "paper"`): `{"polygon": [[x, y], …], "center_of_mass": [x, y], "mu": 0.3,
//! "edges": [i, j, k]}`; edge i runs from vertex i to vertex i + 1 (0-based) and may repeat; an
//! edge may be given as `{"point": [x, y]}` on it instead (snapped within `snap_tolerance`).
//!
//! Answer: `{"best": {"grasp": ["1r", …], "min_length": L, "regions": [[lo, hi], …]} | null,
//! "reason": "…" (only when best is null), "grasps": [every non-redundant grasp with a
//! force-closure box, by min_length descending], "convention": …}`, plus `"unsolved_grasps": n`
//! when the LP solver failed on n grasps (left out; an answer, never an error). Regions are in τ_n, one per
//! contact (a contact the grasp does not use gets its whole edge). Each grasp also carries its
//! condition `"delta"`/`"epsilon"` (`{"coef": [one per contact], "constant": c}`, eq. 21–22) and,
//! for polygon input, `"points"` (the end points [[x, y], [x, y]] of each region) and `"t"` (their
//! edge parameters). At most [`MAX_CONTACTS`] contacts. With `"reachable_only": true` (polygon
//! input) every contact is held to a part of its edge that a finger along the normal can reach
//! ([`grasp2d::regions::reachable`]); the answer adds `reachable_ranges` (τ) and `reachable_t`,
//! the part each contact was held to. `"margin": m` (τ units = length, default 0) keeps every
//! region m from the ends of its edge (or of its reachable part); an edge no longer than 2m is
//! an error naming `margin`. `"lambda"` (read by [`crate::units`])
//! does not change the regions, since force closure is the same for every λ > 0; the answer
//! reports it (the default 1/r_max of a polygon as null when outside λ's range, never an error).

use crate::contacts::{
    contact_list, polygon_primitives, read_convention, read_mu, wrench_level_primitives,
};
use crate::fields::{join, number, object, only_keys, out};
use crate::units::{lambda_field, read_lambda};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::contact::Convention;
use grasp2d::geometry::polygon::Edge;
use grasp2d::geometry::units::auto_lambda;
use grasp2d::regions::decomposition::Affine;
use grasp2d::regions::{solve_cancellable, GraspRegions, RegionProblem, MAX_CONTACTS};
use serde_json::{json, Map, Value};
use std::sync::atomic::AtomicBool;

const WRENCH_KEYS: &[&str] = &["mu", "contacts", "lambda", "convention", "margin"];
const POLYGON_KEYS: &[&str] = &[
    "polygon",
    "center_of_mass",
    "simplify",
    "mu",
    "edges",
    "lambda",
    "convention",
    "reachable_only",
    "margin",
    "snap_tolerance",
];

fn affine(a: &Affine) -> Value {
    json!({"coef": a.coef.iter().map(|&x| out(x)).collect::<Vec<_>>(), "constant": out(a.constant)})
}

fn grasp_value(g: &GraspRegions, edges: Option<&[Edge]>) -> Value {
    let mut m = Map::new();
    m.insert("grasp".into(), json!(g.labels));
    m.insert("min_length".into(), out(g.min_length));
    m.insert(
        "regions".into(),
        Value::Array(
            g.regions
                .iter()
                .map(|r| json!([out(r[0]), out(r[1])]))
                .collect(),
        ),
    );
    m.insert(
        "branch".into(),
        json!(match g.branch {
            grasp2d::regions::Branch::DeltaPositive => "delta>=0,epsilon<=0",
            grasp2d::regions::Branch::DeltaNegative => "delta<=0,epsilon>=0",
        }),
    );
    m.insert("delta".into(), affine(&g.grasp.delta));
    m.insert("epsilon".into(), affine(&g.grasp.epsilon));
    if let Some(edges) = edges {
        let pts: Vec<Value> = g
            .regions
            .iter()
            .zip(edges)
            .map(|(r, e)| {
                let (a, b) = (e.point_at_tau(r[0]), e.point_at_tau(r[1]));
                json!([[out(a[0]), out(a[1])], [out(b[0]), out(b[1])]])
            })
            .collect();
        let ts: Vec<Value> = g
            .regions
            .iter()
            .zip(edges)
            .map(|(r, e)| json!([out(e.t_at_tau(r[0])), out(e.t_at_tau(r[1]))]))
            .collect();
        m.insert("points".into(), Value::Array(pts));
        m.insert("t".into(), Value::Array(ts));
    }
    Value::Object(m)
}

fn answer(
    problem: &RegionProblem,
    edges: Option<&[Edge]>,
    convention: &str,
    lambda: Option<f64>,
    cancel: &AtomicBool,
) -> Result<Value> {
    let r = solve_cancellable(problem, cancel)?;
    Ok(write_answer(&r, edges, convention, lambda))
}

/// `margin` (absent: 0), the clearance of every region from its edge's ends, in τ units.
fn read_margin(map: &Map<String, Value>) -> Result<f64> {
    crate::fields::optional_number(map, "margin", "").map(|m| m.unwrap_or(0.0))
}

/// `reachable_only` (absent: false).
pub(crate) fn read_bool(map: &Map<String, Value>, key: &str) -> Result<bool> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(false),
        Some(Value::Bool(b)) => Ok(*b),
        Some(v) => Err(Error::invalid(
            key,
            format!("must be true or false, got {}", crate::fields::shown(v)),
        )),
    }
}

pub(crate) fn write_answer(
    r: &grasp2d::regions::Regions,
    edges: Option<&[Edge]>,
    convention: &str,
    lambda: Option<f64>,
) -> Value {
    let mut m = Map::new();
    m.insert(
        "best".into(),
        r.best
            .as_ref()
            .map_or(Value::Null, |g| grasp_value(g, edges)),
    );
    if let Some(reason) = &r.reason {
        m.insert("reason".into(), json!(reason));
    }
    if r.unsolved > 0 {
        m.insert("unsolved_grasps".into(), json!(r.unsolved));
    }
    m.insert(
        "grasps".into(),
        Value::Array(r.grasps.iter().map(|g| grasp_value(g, edges)).collect()),
    );
    m.insert("convention".into(), json!(convention));
    // Force closure does not depend on λ > 0: the regions are the same for every λ.
    m.insert("lambda".into(), json!(lambda));
    Value::Object(m)
}

/// `reachable_ranges` (τ) and `reachable_t`: the part of its edge each contact was held to.
pub(crate) fn reachable_fields(v: &mut Value, ranges: &[[f64; 2]], edges: &[Edge]) {
    let t: Vec<Value> = ranges
        .iter()
        .zip(edges)
        .map(|(r, e)| {
            let (a, b) = (e.t_at_tau(r[0]), e.t_at_tau(r[1]));
            json!([out(a.min(b)), out(a.max(b))])
        })
        .collect();
    v["reachable_ranges"] = json!(ranges
        .iter()
        .map(|r| json!([out(r[0]), out(r[1])]))
        .collect::<Vec<_>>());
    v["reachable_t"] = Value::Array(t);
}

pub(crate) fn convention_name(mu: f64, c: Convention) -> &'static str {
    if mu == 0.0 {
        "frictionless"
    } else {
        c.name()
    }
}

/// Solve one `regions` document.
pub fn solve_document(doc: &Value) -> Result<Value> {
    solve_document_cancellable(doc, &grasp2d::cancel::NEVER)
}

/// [`solve_document`], stopping with `Error::Interrupted` once `cancel` is set (polled
/// between grasps: [`grasp2d::regions::solve_cancellable`]).
pub fn solve_document_cancellable(doc: &Value, cancel: &AtomicBool) -> Result<Value> {
    let map = object(doc, "")?;
    if map.contains_key("polygon") {
        return solve_polygon(map, cancel);
    }
    only_keys(map, WRENCH_KEYS, "")?;
    let mu = read_mu(map)?;
    let lambda = Some(read_lambda(map, None)?);
    let convention = read_convention(map, Convention::Paper)?;
    let list = contact_list(map, "contacts", MAX_CONTACTS)?;
    let mut ranges = Vec::with_capacity(list.len());
    let mut prims = Vec::with_capacity(2 * list.len());
    for (c, item) in list.iter().enumerate() {
        let path = format!("contacts[{c}]");
        let cm = object(item, &path)?;
        only_keys(cm, &["theta", "tau_min", "tau_max", "tau_t"], &path)?;
        let theta = number(cm, "theta", &path)?;
        let lo = number(cm, "tau_min", &path)?;
        let hi = number(cm, "tau_max", &path)?;
        if lo > hi {
            return Err(Error::invalid(
                join(&path, "tau_min"),
                format!("is {lo} but tau_max is {hi} (tau_min must not exceed tau_max)"),
            ));
        }
        ranges.push([lo, hi]);
        prims.extend(wrench_level_primitives(
            cm, c, theta, mu, convention, &path,
        )?);
    }
    let problem = RegionProblem::new(ranges, prims)?.with_margin(read_margin(map)?)?;
    answer(
        &problem,
        None,
        convention_name(mu, convention),
        lambda,
        cancel,
    )
}

fn solve_polygon(map: &Map<String, Value>, cancel: &AtomicBool) -> Result<Value> {
    only_keys(map, POLYGON_KEYS, "")?;
    let outline = crate::outline::read(map, "")?;
    let poly = &outline.polygon;
    let mu = read_mu(map)?;
    // λ does not enter the regions (force closure is the same for every λ > 0), so the
    // default 1/r_max is reported, or null when it is outside λ's range, never an error; a
    // lambda given is checked as everywhere.
    let lambda = match lambda_field(map)? {
        None => auto_lambda(poly).ok(),
        Some(l) => Some(l.resolve(Some(poly))?),
    };
    let convention = read_convention(map, Convention::Exact)?;
    let list = contact_list(map, "edges", MAX_CONTACTS)?;
    let mut edges = Vec::with_capacity(list.len());
    let mut prims = Vec::new();
    for (c, item) in list.iter().enumerate() {
        // An index, or {"point": [x, y]} on the edge.
        let e = crate::outline::edge_ref(&outline, item, &format!("edges[{c}]"))?;
        prims.extend(polygon_primitives(
            &e,
            c,
            poly.center_of_mass(),
            mu,
            convention,
        )?);
        edges.push(e);
    }
    let name = convention_name(mu, convention);
    if read_bool(map, "reachable_only")? {
        let (r, ranges) = grasp2d::regions::reachable::solve_reachable(
            poly,
            &edges,
            prims,
            read_margin(map)?,
            cancel,
        )?;
        let mut v = write_answer(&r, Some(&edges), name, lambda);
        reachable_fields(&mut v, &ranges, &edges);
        return Ok(v);
    }
    let ranges = edges.iter().map(|e| e.tau_range()).collect();
    let problem = RegionProblem::new(ranges, prims)?.with_margin(read_margin(map)?)?;
    answer(&problem, Some(&edges), name, lambda, cancel)
}

#[cfg(test)]
mod tests {
    use crate::run;
    use serde_json::Value;

    const PAPER: &str = r#"{"mu": 0.3, "contacts": [
        {"theta": 1.570, "tau_min": -0.603, "tau_max": 2.196, "tau_t": 0.331},
        {"theta": 4.112, "tau_min": -2.463, "tau_max": -0.160, "tau_t": 0.083},
        {"theta": 4.957, "tau_min": 0.032, "tau_max": 1.204, "tau_t": 0.278}]}"#;

    #[test]
    fn paper_document() {
        let v: Value = serde_json::from_str(&run("regions", PAPER).unwrap()).unwrap();
        let best = &v["best"];
        assert!((best["min_length"].as_f64().unwrap() - 1.172).abs() < 3e-3);
        assert_eq!(best["grasp"], serde_json::json!(["1r", "1l", "2l", "3r"]));
        assert_eq!(best["regions"].as_array().unwrap().len(), 3);
        let grasps = v["grasps"].as_array().unwrap();
        assert_eq!(grasps.len(), 12);
        let ls: Vec<f64> = grasps
            .iter()
            .map(|g| g["min_length"].as_f64().unwrap())
            .collect();
        assert!(ls.windows(2).all(|w| w[0] >= w[1]));
        assert_eq!(v["convention"], "paper");
    }

    #[test]
    fn polygon_document() {
        let doc = r#"{"polygon": [[-1.403, -0.352], [-1.402, 0.647], [-0.276, 0.975], [0.296, 2.247],
            [0.797, 1.447], [0.295, 0.148], [2.195, -1.154], [-0.604, -1.151]],
            "center_of_mass": [0, 0], "mu": 0.3, "edges": [6, 5, 1]}"#;
        let v: Value = serde_json::from_str(&run("regions", doc).unwrap()).unwrap();
        let best = &v["best"];
        assert!(best["min_length"].as_f64().unwrap() > 0.5);
        let pts = best["points"].as_array().unwrap();
        assert_eq!(pts.len(), 3);
        // End points lie on their edges, at the region's τ_n (τ is the arc coordinate).
        let poly = grasp2d::examples::paper_object();
        for (c, &edge) in [6usize, 5, 1].iter().enumerate() {
            let e = poly.edge(edge);
            let t = best["t"][c].as_array().unwrap();
            let r = best["regions"][c].as_array().unwrap();
            for end in 0..2 {
                let tt = t[end].as_f64().unwrap();
                assert!((-1e-9..=1.0 + 1e-9).contains(&tt));
                let p = [
                    pts[c][end][0].as_f64().unwrap(),
                    pts[c][end][1].as_f64().unwrap(),
                ];
                let tau = grasp2d::geometry::polygon::torque(p, poly.center_of_mass(), e.alpha);
                assert!((tau - r[end].as_f64().unwrap()).abs() < 1e-9);
            }
        }
        assert_eq!(v["convention"], "exact");
        // Frictionless, one edge repeated: an answer either way.
        let doc = r#"{"polygon": [[0,0],[1,0],[1,1],[0,1]], "edges": [0, 1, 2, 3, 3]}"#;
        let v: Value = serde_json::from_str(&run("regions", doc).unwrap()).unwrap();
        assert!(v["best"].is_object(), "{v}");
        // Four edges whose normals lie in a half-plane: no force closure is an answer.
        let doc = r#"{"polygon": [[0,0],[1,0],[1,1],[0,1]], "edges": [0, 0, 1, 1]}"#;
        let v: Value = serde_json::from_str(&run("regions", doc).unwrap()).unwrap();
        assert!(v["best"].is_null() && v["reason"].is_string());
    }

    #[test]
    fn errors_name_the_field() {
        let err = |doc: &str| run("regions", doc).unwrap_err().to_string();
        assert!(err(r#"{"contacts": []}"#).starts_with("contacts"));
        assert!(
            err(r#"{"mu": -1, "contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}]}"#)
                .starts_with("mu")
        );
        assert!(
            err(r#"{"mu": 0.3, "contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}]}"#)
                .starts_with("contacts[0].tau_t")
        );
        assert!(err(r#"{"contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}, {"theta": 1, "tau_min": 2, "tau_max": 1}]}"#).starts_with("contacts[1].tau_min"));
        assert!(
            err(r#"{"contacts": [{"theta": "x", "tau_min": 0, "tau_max": 1}]}"#)
                .starts_with("contacts[0].theta")
        );
        assert!(
            err(r#"{"contacts": [{"theta": 0, "tau_max": 1}]}"#).starts_with("contacts[0].tau_min")
        );
        assert!(err(r#"{"polygon": [[0,0],[1,0],[1,1]], "edges": [3]}"#).starts_with("edges[0]"));
        assert!(err(r#"{"polygon": [[0,0],[1,0],[1,1]], "edges": [0.5]}"#).starts_with("edges[0]"));
        assert!(err(r#"{"polygon": [[0,0],[1,0],[1,1]], "edges": []}"#).starts_with("edges"));
        assert!(
            err(r#"{"contacts": [{"theta": 0, "tau_min": 0, "tau_max": 1}], "lambda": 0}"#)
                .starts_with("lambda")
        );
        let many: Vec<String> = (0..65)
            .map(|i| format!(r#"{{"theta": {i}, "tau_min": 0, "tau_max": 1}}"#))
            .collect();
        assert!(err(&format!(r#"{{"contacts": [{}]}}"#, many.join(","))).starts_with("contacts"));
        assert!(!err(r#"{"contacts": [{"theta": 1e999, "tau_min": 0, "tau_max": 1}]}"#).is_empty());
    }
}
