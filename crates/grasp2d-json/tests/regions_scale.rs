//! Scale invariance of the independent regions (issue 8, item 2).
//!
//! Force closure does not depend on the unit of length: multiplying every torque of a problem
//! (its τ_n ranges and τ_t, or the polygon's coordinates) by s > 0 must give the same
//! non-redundant grasps, the same force-closure grasps (matched by name: grasps whose L agree to
//! the last bits may swap places in the ranking) with the same branch, the same best L, and
//! regions s times as long. Checked for s = 10^k, k = −9..=9, on the paper's example and on
//! random problems (fixed seeds) at wrench level and in polygon form, frictionless and with
//! friction, plus the three reproducers of the issue; and, more loosely, for six factors that are
//! not powers of ten.
//!
//! Tolerance: lengths and end points, divided by s, agree with the unscaled answer within 10⁻⁹
//! times the problem's characteristic length (its largest |τ|). Relative to each length would be
//! meaningless for L near 0. The LPs are solved in a power-of-ten unit, so between decimal scales
//! only the rounding of the input differs: on these seeds every such check also passes at 10⁻¹³;
//! 10⁻⁹ leaves margin.

use grasp2d::examples::{PAPER_VERTICES, REGIONS_CONTACTS, REGIONS_EDGES, REGIONS_MU};
use grasp2d::geometry::contact::{Convention, Primitive};
use grasp2d::regions::decomposition::decompose;
use grasp2d::regions::{solve, RegionProblem};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use serde_json::{json, Value};
use std::f64::consts::TAU;

const REL: f64 = 1e-9;

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

fn scales() -> impl Iterator<Item = (String, f64)> {
    (-9..=9).map(|k| (format!("×10^{k}"), 10f64.powi(k)))
}

/// Changes of unit that are not powers of ten (inch, foot, mile, and three arbitrary factors).
const OTHER_FACTORS: [f64; 6] = [0.0254, 0.3048, 1609.344, 2.54e-7, 3.7e8, 0.5];

/// With a factor that is not a power of ten the internal problem is the original one scaled by
/// a factor in [0.32, 3.2] (module docs of `grasp2d::regions`), so the answers agree to the
/// solver's tolerances rather than to rounding: L within 10⁻⁹ of the unit (the floors of the
/// growth are relaxed by that much), the ends of grown regions within 10⁻⁷ (the growth's own
/// tolerance), times the 3.2 of the ratio and a margin of 3.
const REL_OTHER: f64 = 1e-6;

/// Every torque of `p` multiplied by `s`.
fn scaled(p: &RegionProblem, s: f64) -> RegionProblem {
    RegionProblem::new(
        p.ranges().iter().map(|r| [r[0] * s, r[1] * s]).collect(),
        p.primitives()
            .iter()
            .map(|q| Primitive {
                offset: q.offset * s,
                ..*q
            })
            .collect(),
    )
    .expect("a scaled valid problem is valid")
}

/// The characteristic length: the largest |τ| of an edge end or τ_t.
fn size(p: &RegionProblem) -> f64 {
    p.ranges()
        .iter()
        .flatten()
        .chain(p.primitives().iter().map(|q| &q.offset))
        .fold(0.0_f64, |m, x| m.max(x.abs()))
        .max(f64::MIN_POSITIVE)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// The answer for `p` scaled by every 10^k equals the answer for `p`, scaled.
fn check_wrench_level(p: &RegionProblem) -> Result<(), TestCaseError> {
    check_wrench_level_at(p, scales(), REL)
}

/// The answer for `p` scaled by each factor equals the answer for `p`, scaled, within `rel` of
/// the problem's size.
fn check_wrench_level_at(
    p: &RegionProblem,
    factors: impl Iterator<Item = (String, f64)>,
    rel: f64,
) -> Result<(), TestCaseError> {
    let n = p.ranges().len();
    let base = solve(p).map_err(|e| TestCaseError::fail(e.to_string()))?;
    let base_grasps = decompose(p.primitives(), n).unwrap().len();
    let tol = rel * size(p);
    for (k, s) in factors {
        let q = scaled(p, s);
        let r = solve(&q).map_err(|e| TestCaseError::fail(format!("{k}: {e}")))?;
        prop_assert_eq!(
            decompose(q.primitives(), n).unwrap().len(),
            base_grasps,
            "{}",
            k
        );
        prop_assert_eq!(
            r.grasps.len(),
            base.grasps.len(),
            "{}: force-closure grasps",
            k
        );
        prop_assert_eq!(&r.reason, &base.reason, "{}", k);
        prop_assert_eq!(r.best.is_some(), base.best.is_some(), "{}", k);
        if let (Some(a), Some(b)) = (&base.best, &r.best) {
            // The same best L; the best grasp itself only differs between grasps tied in L.
            prop_assert!(close(b.min_length / s, a.min_length, tol), "{}: best", k);
        }
        // The ranking is by L; grasps tied in L up to rounding may swap, so match them by name.
        for a in &base.grasps {
            let b = r.grasps.iter().find(|b| b.labels == a.labels);
            let Some(b) = b else {
                return Err(TestCaseError::fail(format!("{k}: {:?} lost", a.labels)));
            };
            prop_assert_eq!(a.branch, b.branch, "{}: {:?}", k, a.labels);
            prop_assert!(
                close(b.min_length / s, a.min_length, tol),
                "{}: {:?} L/s = {} vs {}",
                k,
                a.labels,
                b.min_length / s,
                a.min_length
            );
            for (ra, rb) in a.regions.iter().zip(&b.regions) {
                prop_assert!(
                    close(rb[0] / s, ra[0], tol) && close(rb[1] / s, ra[1], tol),
                    "{}: {:?} region/s {:?} vs {:?}",
                    k,
                    a.labels,
                    rb.map(|x| x / s),
                    ra
                );
            }
            for (ca, cb) in a.grasp.delta.coef.iter().zip(&b.grasp.delta.coef) {
                prop_assert!(close(*ca, *cb, 1e-12 * (1.0 + ca.abs())));
            }
            prop_assert!(close(
                b.grasp.delta.constant / s,
                a.grasp.delta.constant,
                1e-12 * (1.0 + a.grasp.delta.constant.abs())
            ));
        }
    }
    Ok(())
}

fn paper(convention: Convention) -> RegionProblem {
    let c: Vec<(f64, [f64; 2], f64)> = REGIONS_CONTACTS
        .iter()
        .map(|c| (c.theta, [c.tau_min, c.tau_max], c.tau_t))
        .collect();
    RegionProblem::with_friction(&c, REGIONS_MU, convention).unwrap()
}

#[test]
fn paper_example_is_scale_invariant() {
    for convention in [Convention::Paper, Convention::Exact] {
        check_wrench_level(&paper(convention)).unwrap();
    }
}

fn other_factors() -> impl Iterator<Item = (String, f64)> {
    OTHER_FACTORS.into_iter().map(|s| (format!("×{s:e}"), s))
}

#[test]
fn paper_example_other_units_agree_to_the_tolerances() {
    for convention in [Convention::Paper, Convention::Exact] {
        check_wrench_level_at(&paper(convention), other_factors(), REL_OTHER).unwrap();
    }
}

/// Reproducer 1: every torque ×10⁶ found 1 grasp and L/s = 0.338.
#[test]
fn paper_example_times_1e6_keeps_its_12_grasps() {
    let s = 1e6;
    let r = solve(&scaled(&paper(Convention::Paper), s)).unwrap();
    assert_eq!(r.grasps.len(), 12);
    let best = r.best.unwrap();
    assert_eq!(best.labels, ["1r", "1l", "2l", "3r"]);
    assert!(
        (best.min_length / s - 1.172).abs() < 3e-3,
        "{}",
        best.min_length
    );
}

/// Reproducer 2: every torque ×10⁹ found no grasp.
#[test]
fn paper_example_times_1e9_keeps_its_12_grasps() {
    let s = 1e9;
    let r = solve(&scaled(&paper(Convention::Paper), s)).unwrap();
    assert_eq!(r.grasps.len(), 12);
    let best = r.best.unwrap();
    assert_eq!(best.labels, ["1r", "1l", "2l", "3r"]);
    assert!(
        (best.min_length / s - 1.172).abs() < 3e-3,
        "{}",
        best.min_length
    );
}

/// An irregular heptagon (vertices clockwise, radius `r[i]` at angle −2πi/7), scaled by `s`.
fn heptagon(s: f64) -> Vec<[f64; 2]> {
    let r = [1.0, 0.8, 1.2, 0.9, 1.1, 0.7, 1.3];
    (0..7)
        .map(|i| {
            let a = -(i as f64) * TAU / 7.0;
            [s * r[i] * a.cos(), s * r[i] * a.sin()]
        })
        .collect()
}

fn run(doc: &Value) -> Value {
    serde_json::from_str(&grasp2d_json::run("regions", &doc.to_string()).unwrap()).unwrap()
}

/// Reproducer 3: a 7-gon scaled by 10⁶ lost force-closure grasps (before the fix: 1 → 0 grasps
/// on edges 1 and 4 with μ = 0.2, 12 → 9 on edges 0, 2, 5, 24 → 22 frictionless on all edges,
/// and none at all at 10⁹).
#[test]
fn heptagon_times_1e6_keeps_its_grasps() {
    for (edges, mu, count) in [
        (vec![1, 4], 0.2, 1),
        (vec![0, 2, 5], 0.2, 12),
        ((0..7).collect::<Vec<_>>(), 0.0, 24),
    ] {
        let base = run(&json!({"polygon": heptagon(1.0), "edges": edges, "mu": mu}));
        assert_eq!(base["grasps"].as_array().unwrap().len(), count, "{edges:?}");
        for s in [1e6, 1e9] {
            let r = run(&json!({"polygon": heptagon(s), "edges": edges, "mu": mu}));
            assert_eq!(
                r["grasps"].as_array().unwrap().len(),
                count,
                "{edges:?} ×{s}"
            );
            let (a, b) = (&base["best"]["min_length"], &r["best"]["min_length"]);
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!((b / s - a).abs() < 1e-9, "{edges:?} ×{s}: {} vs {a}", b / s);
        }
    }
}

/// Compare two JSON values, the second one scaled by s: numbers under `t` (edge parameters) and
/// `coef` (δ, ε coefficients) are dimensionless and compared as they are, every other number
/// (regions, points, L, δ/ε constants) is divided by s first.
fn compare_json(a: &Value, b: &Value, s: f64, tol: f64, path: &str) -> Result<(), String> {
    let key = path.rsplit('.').next().unwrap_or("");
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            // Edge parameters t and the coefficients of δ, ε are dimensionless.
            let dimensionless = key == "t" || key == "coef";
            let (y, tol) = if dimensionless {
                (y, 1e-9)
            } else {
                (y / s, tol)
            };
            if (x - y).abs() <= tol {
                Ok(())
            } else {
                Err(format!("{path}: {x} vs {y} (scaled back)"))
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            if x.len() != y.len() {
                return Err(format!("{path}: {} vs {} items", x.len(), y.len()));
            }
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                // Array items inherit the key of their array (regions, points, t, coef).
                compare_json(p, q, s, tol, &format!("{path}[{i}].{key}"))?;
            }
            Ok(())
        }
        (Value::Object(x), Value::Object(y)) => {
            if x.len() != y.len() {
                return Err(format!("{path}: keys differ"));
            }
            for (k, p) in x {
                let q = y.get(k).ok_or_else(|| format!("{path}.{k} missing"))?;
                compare_json(p, q, s, tol, &format!("{path}.{k}"))?;
            }
            Ok(())
        }
        _ if a == b => Ok(()),
        _ => Err(format!("{path}: {a} vs {b}")),
    }
}

/// Two answers to one document up to scale: the same best L, and the same grasps (matched by
/// name: grasps tied in L up to rounding may swap places) with the same fields, scaled.
fn compare_answers(a: &Value, b: &Value, s: f64, tol: f64) -> Result<(), String> {
    compare_json(&a["reason"], &b["reason"], s, tol, ".reason")?;
    compare_json(&a["convention"], &b["convention"], s, tol, ".convention")?;
    let l = |v: &Value| v["best"]["min_length"].as_f64();
    match (l(a), l(b)) {
        (Some(x), Some(y)) if (x - y / s).abs() <= tol => {}
        (None, None) => {}
        (x, y) => return Err(format!("best L {x:?} vs {y:?}")),
    }
    let (ga, gb) = (a["grasps"].as_array(), b["grasps"].as_array());
    let (Some(ga), Some(gb)) = (ga, gb) else {
        return Err("no grasps array".into());
    };
    if ga.len() != gb.len() {
        return Err(format!("{} vs {} grasps", ga.len(), gb.len()));
    }
    for x in ga {
        let y = gb
            .iter()
            .find(|y| y["grasp"] == x["grasp"])
            .ok_or_else(|| format!("grasp {} lost", x["grasp"]))?;
        compare_json(x, y, s, tol, &format!(".grasps[{}]", x["grasp"]))?;
    }
    Ok(())
}

/// A polygon document and all its 10^k scalings give the same answer, scaled.
fn check_polygon(vertices: &[[f64; 2]], edges: &[usize], mu: f64, convention: &str) {
    let doc = |s: f64| {
        let v: Vec<[f64; 2]> = vertices.iter().map(|p| [p[0] * s, p[1] * s]).collect();
        json!({"polygon": v, "edges": edges, "mu": mu, "convention": convention})
    };
    let Ok(base) = grasp2d_json::run("regions", &doc(1.0).to_string()) else {
        return;
    };
    let base: Value = serde_json::from_str(&base).unwrap();
    let size = vertices
        .iter()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    // Torques are up to twice the polygon's extent from the centre of mass.
    let tol = REL * 2.0 * size;
    for (k, s) in scales() {
        let r = grasp2d_json::run("regions", &doc(s).to_string())
            .unwrap_or_else(|e| panic!("{k}: {e} ({vertices:?}, {edges:?}, μ {mu})"));
        let r: Value = serde_json::from_str(&r).unwrap();
        if let Err(e) = compare_answers(&base, &r, s, tol) {
            panic!("{k}: {e} ({vertices:?}, {edges:?}, μ {mu}, {convention})");
        }
    }
}

#[test]
fn paper_object_documents_are_scale_invariant() {
    check_polygon(&PAPER_VERTICES, &REGIONS_EDGES, REGIONS_MU, "exact");
    check_polygon(&PAPER_VERTICES, &REGIONS_EDGES, REGIONS_MU, "paper");
    check_polygon(&PAPER_VERTICES, &[0, 1, 2, 3, 4, 5, 6, 7], 0.0, "exact");
}

fn frictionless_problem() -> impl Strategy<Value = RegionProblem> {
    prop::collection::vec((0.0..TAU, -2.0..1.0f64, 0.2..2.5f64), 4..=7).prop_map(|cs| {
        let c: Vec<(f64, [f64; 2])> = cs.iter().map(|&(t, lo, len)| (t, [lo, lo + len])).collect();
        RegionProblem::frictionless(&c).unwrap()
    })
}

fn friction_problem() -> impl Strategy<Value = RegionProblem> {
    (
        prop::collection::vec((0.0..TAU, -2.0..1.0f64, 0.2..2.5f64, -0.6..0.6f64), 2..=4),
        0.1..0.8f64,
        any::<bool>(),
    )
        .prop_map(|(cs, mu, exact)| {
            let c: Vec<(f64, [f64; 2], f64)> = cs
                .iter()
                .map(|&(t, lo, len, tt)| (t, [lo, lo + len], tt))
                .collect();
            let conv = if exact {
                Convention::Exact
            } else {
                Convention::Paper
            };
            RegionProblem::with_friction(&c, mu, conv).unwrap()
        })
}

/// A star-shaped polygon around the origin (simple by construction), clockwise or not.
fn star_polygon() -> impl Strategy<Value = Vec<[f64; 2]>> {
    (
        prop::collection::vec((0.3..1.0f64, 0.4..1.6f64), 5..=9),
        0.0..TAU,
        any::<bool>(),
    )
        .prop_map(|(steps, phase, ccw)| {
            let total: f64 = steps.iter().map(|s| s.0).sum();
            let mut a = phase;
            let mut v = Vec::with_capacity(steps.len());
            for &(step, r) in &steps {
                v.push([r * a.cos(), r * a.sin()]);
                a += if ccw { 1.0 } else { -1.0 } * step / total * TAU;
            }
            v
        })
}

proptest! {
    #![proptest_config(config(8, 0x5ca1_0001))]
    #[test]
    fn frictionless_problems_are_scale_invariant(p in frictionless_problem()) {
        check_wrench_level(&p)?;
    }
}

proptest! {
    #![proptest_config(config(8, 0x5ca1_0004))]
    #[test]
    fn other_units_agree_to_the_tolerances(p in frictionless_problem(), q in friction_problem()) {
        check_wrench_level_at(&p, other_factors(), REL_OTHER)?;
        check_wrench_level_at(&q, other_factors(), REL_OTHER)?;
    }
}

proptest! {
    #![proptest_config(config(8, 0x5ca1_0002))]
    #[test]
    fn friction_problems_are_scale_invariant(p in friction_problem()) {
        check_wrench_level(&p)?;
    }
}

proptest! {
    #![proptest_config(config(8, 0x5ca1_0003))]
    #[test]
    fn polygon_documents_are_scale_invariant(
        v in star_polygon(),
        picks in prop::collection::vec(0usize..9, 2..=4),
        mu in prop_oneof![Just(0.0), 0.1..0.8f64],
        exact in any::<bool>(),
    ) {
        let edges: Vec<usize> = picks.iter().map(|&e| e % v.len()).collect();
        let edges = if mu == 0.0 && edges.len() < 4 {
            (0..v.len()).collect()
        } else {
            edges
        };
        check_polygon(&v, &edges, mu, if exact { "exact" } else { "paper" });
    }
}
