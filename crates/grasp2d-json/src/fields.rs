//! Reading fields of a JSON document with errors that name them.
//!
//! Every accessor takes the path of the object it reads from, so an error reads
//! `fingers[1].alpha: must be a number, got "x"`. Unknown keys are rejected (a typo such
//! as `"tau_mni"` must not silently fall back to a default).

use grasp2d::error::{Error, Result};
use serde_json::{Map, Value};

/// Join a parent path and a key.
pub fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

/// The value as an object.
pub fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>> {
    v.as_object().ok_or_else(|| {
        Error::invalid(
            if path.is_empty() { "document" } else { path },
            format!("must be an object, got {}", kind(v)),
        )
    })
}

/// Reject keys outside `allowed`.
pub fn only_keys(map: &Map<String, Value>, allowed: &[&str], path: &str) -> Result<()> {
    for key in map.keys() {
        if !allowed.contains(&key.as_str()) {
            return Err(Error::invalid(
                join(path, key),
                format!("unknown field; expected one of {allowed:?}"),
            ));
        }
    }
    Ok(())
}

/// The value as a finite number of magnitude at most [`grasp2d::error::MAX_MAGNITUDE`].
pub fn as_number(v: &Value, path: &str) -> Result<f64> {
    match v.as_f64() {
        Some(x) => grasp2d::error::finite(path, x),
        None => Err(Error::invalid(
            path,
            format!("must be a number, got {}", kind(v)),
        )),
    }
}

/// A required finite number.
pub fn number(map: &Map<String, Value>, key: &str, path: &str) -> Result<f64> {
    match map.get(key) {
        Some(v) => as_number(v, &join(path, key)),
        None => Err(Error::invalid(join(path, key), "is missing")),
    }
}

/// An optional finite number (absent or null gives `None`).
pub fn optional_number(map: &Map<String, Value>, key: &str, path: &str) -> Result<Option<f64>> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => as_number(v, &join(path, key)).map(Some),
    }
}

/// A required non-negative integer index.
pub fn index(map: &Map<String, Value>, key: &str, path: &str) -> Result<i64> {
    let p = join(path, key);
    match map.get(key) {
        None => Err(Error::invalid(p, "is missing")),
        Some(v) => match v.as_i64() {
            Some(i) => Ok(i),
            None => Err(Error::invalid(
                p,
                format!("must be an integer edge index, got {v}"),
            )),
        },
    }
}

/// A required array.
pub fn array<'a>(map: &'a Map<String, Value>, key: &str, path: &str) -> Result<&'a Vec<Value>> {
    let p = join(path, key);
    match map.get(key) {
        None => Err(Error::invalid(p, "is missing")),
        Some(Value::Array(a)) => Ok(a),
        Some(v) => Err(Error::invalid(
            p,
            format!("must be an array, got {}", kind(v)),
        )),
    }
}

/// A point `[x, y]`.
pub fn point(v: &Value, path: &str) -> Result<[f64; 2]> {
    match v.as_array() {
        Some(a) if a.len() == 2 => Ok([
            as_number(&a[0], &format!("{path}[0]"))?,
            as_number(&a[1], &format!("{path}[1]"))?,
        ]),
        _ => Err(Error::invalid(
            path,
            format!("must be a point [x, y], got {v}"),
        )),
    }
}

/// The polygon of a document: `polygon` and the optional `center_of_mass`.
pub fn polygon(map: &Map<String, Value>, path: &str) -> Result<grasp2d::Polygon> {
    let p = join(path, "polygon");
    let vertices = array(map, "polygon", path)?
        .iter()
        .enumerate()
        .map(|(i, v)| point(v, &format!("{p}[{i}]")))
        .collect::<Result<Vec<_>>>()?;
    let com = match map.get("center_of_mass") {
        None | Some(Value::Null) => None,
        Some(v) => Some(point(v, &join(path, "center_of_mass"))?),
    };
    grasp2d::Polygon::new(vertices, com)
}

/// A number for output: finite values as numbers, infinite ends as `null`.
pub fn out(x: f64) -> Value {
    if x.is_finite() {
        Value::from(x)
    } else {
        Value::Null
    }
}
