//! The playground's robust lower bound (issue 23, item 5): a `check` document's grasp with each
//! contact anywhere within arc length δ of its place and μ anywhere in [μ − h, μ + h], answered
//! by the same `check` as the CLI's (`"uncertainty": {"contact": δ, "mu": [lo, hi]}`), so the
//! page's number is `grasp2d check`'s `robust.quality_lower` for that document.

use crate::{failure, Failure};
use grasp2d::Error;
use serde_json::{json, Value};

/// The `robust` block of `check` on `document` (a polygon document with `mu` and `contacts`)
/// with contact uncertainty `delta` and μ ∈ [max(0, μ − `mu_half`), μ + `mu_half`] (no μ
/// interval when `mu_half` is 0), as JSON text.
///
/// ```
/// let doc = r#"{"polygon": [[0,0],[2,0],[2,1],[0,1]], "mu": 0.5,
///     "contacts": [{"edge": 0, "t": 0.3}, {"edge": 2, "t": 0.6}, {"edge": 1, "t": 0.5}]}"#;
/// let r = grasp2d_wasm::robust::robust_block(doc, 0.05, 0.1).unwrap();
/// assert!(r.contains("\"quality_lower\""));
/// let bad = grasp2d_wasm::robust::robust_block(doc, -1.0, 0.0).unwrap_err();
/// assert!(bad.line.starts_with("grasp2d: error: uncertainty.contact"));
/// ```
///
/// # Errors
/// The CLI's line for a document (or δ, h) that `check` refuses.
pub fn robust_block(document: &str, delta: f64, mu_half: f64) -> Result<String, Failure> {
    let bad = |field: &str, reason: String| failure(&Error::invalid(field, reason));
    let mut doc: Value =
        serde_json::from_str(document).map_err(|e| bad("document", format!("is not JSON: {e}")))?;
    let Some(map) = doc.as_object_mut() else {
        return Err(bad("document", "must be an object".into()));
    };
    if !mu_half.is_finite() || mu_half < 0.0 {
        return Err(bad(
            "uncertainty.mu",
            format!("the half-width must be finite and non-negative, got {mu_half}"),
        ));
    }
    let mut unc = json!({ "contact": delta });
    if mu_half > 0.0 {
        let mu = map.get("mu").and_then(Value::as_f64).unwrap_or(0.0);
        unc["mu"] = json!([(mu - mu_half).max(0.0), mu + mu_half]);
    }
    map.insert("uncertainty".into(), unc);
    let answer = grasp2d_json::run("check", &doc.to_string()).map_err(|e| failure(&e))?;
    let v: Value = serde_json::from_str(&answer)
        .map_err(|e| failure(&Error::Solver(format!("check's answer is not JSON: {e}"))))?;
    Ok(v["robust"].to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_block_is_checks_own() {
        let doc = r#"{"polygon": [[0,0],[2,0],[2,1],[0,1]], "mu": 0.5,
            "contacts": [{"edge": 0, "t": 0.3}, {"edge": 2, "t": 0.6}, {"edge": 1, "t": 0.5}]}"#;
        let r: Value = serde_json::from_str(&robust_block(doc, 0.05, 0.1).unwrap()).unwrap();
        let mut d: Value = serde_json::from_str(doc).unwrap();
        d["uncertainty"] = json!({"contact": 0.05, "mu": [0.4, 0.6]});
        let full: Value =
            serde_json::from_str(&grasp2d_json::run("check", &d.to_string()).unwrap()).unwrap();
        assert_eq!(r, full["robust"]);
        let q = r["quality_lower"].as_f64().unwrap();
        assert!(q > 0.0 && q <= r["quality_upper"].as_f64().unwrap());
        assert!(robust_block("[1]", 0.1, 0.0).is_err());
        assert!(robust_block(doc, 0.1, f64::NAN)
            .unwrap_err()
            .line
            .contains("uncertainty.mu"));
    }
}
