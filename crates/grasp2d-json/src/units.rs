//! `lambda`, the one reader every command shares (docs/conventions.md, "Units").
//!
//! `"lambda"` is a number or `"auto"` (λ = 1/r_max, [`grasp2d::geometry::units::auto_lambda`]).
//! Absent or null, it is `"auto"` in a polygon-form document and 1 in a wrench-level one;
//! `"auto"` in a wrench-level document is an error (a list of torques has no length scale).
//! Every answer that used λ reports it as `"lambda"`.

use crate::fields::{as_number, shown};
use grasp2d::error::{Error, Result};
use grasp2d::geometry::units::Lambda;
use grasp2d::Polygon;
use serde_json::{Map, Value};

/// How the document asks for λ: `None` when `lambda` is absent or null.
pub fn lambda_field(map: &Map<String, Value>) -> Result<Option<Lambda>> {
    match map.get("lambda") {
        None | Some(Value::Null) => Ok(None),
        Some(Value::String(s)) if s == "auto" => Ok(Some(Lambda::Auto)),
        Some(v @ Value::Number(_)) => Ok(Some(Lambda::Value(as_number(v, "lambda")?))),
        Some(v) => Err(Error::invalid(
            "lambda",
            format!("must be a number or \"auto\" (1/r_max), got {}", shown(v)),
        )),
    }
}

/// λ of a document: of `polygon` (default `"auto"`), or wrench-level when `polygon` is `None`
/// (default 1), checked.
pub fn read_lambda(map: &Map<String, Value>, polygon: Option<&Polygon>) -> Result<f64> {
    let default = if polygon.is_some() {
        Lambda::Auto
    } else {
        Lambda::Value(1.0)
    };
    lambda_field(map)?.unwrap_or(default).resolve(polygon)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    fn map(v: Value) -> Map<String, Value> {
        v.as_object().unwrap().clone()
    }

    #[test]
    fn defaults_and_forms() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None).unwrap();
        let auto = 0.5f64.sqrt();
        assert_eq!(read_lambda(&map(json!({})), None), Ok(1.0));
        assert!((read_lambda(&map(json!({})), Some(&sq)).unwrap() - auto).abs() < 1e-15);
        let doc = map(json!({"lambda": "auto"}));
        assert!((read_lambda(&doc, Some(&sq)).unwrap() - auto).abs() < 1e-15);
        assert_eq!(read_lambda(&map(json!({"lambda": 2})), Some(&sq)), Ok(2.0));
        assert_eq!(read_lambda(&map(json!({"lambda": null})), None), Ok(1.0));
        let err = |v: Value, p: Option<&Polygon>| read_lambda(&map(v), p).unwrap_err().to_string();
        assert!(
            err(json!({"lambda": "auto"}), None).starts_with("lambda: \"auto\" needs a polygon")
        );
        assert!(err(json!({"lambda": "Auto"}), Some(&sq))
            .starts_with("lambda: must be a number or \"auto\" (1/r_max), got \"Auto\""));
        assert!(err(json!({"lambda": [1]}), Some(&sq)).starts_with("lambda: must be a number"));
        assert!(err(json!({"lambda": 0}), Some(&sq)).starts_with("lambda: must lie in"));
    }
}
