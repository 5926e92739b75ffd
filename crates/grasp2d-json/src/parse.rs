//! Parsing a document: JSON text to a [`Value`], refusing duplicate keys.
//!
//! serde_json's own `Value` keeps the last of two equal keys, so `{"lambda": 1, "lambda": 5}`
//! would silently mean λ = 5. [`document`] builds the same `Value` through a visitor that
//! refuses a key seen before in the same object, and names it with its path
//! (`[2].fourth.tau_min: is a duplicate key …`). The path is assembled only on that error,
//! as it travels back up, so a valid document costs no more than `serde_json::from_str`.

use crate::fields::join;
use grasp2d::error::{Error, Result};
use serde::de::{self, DeserializeSeed, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};
use std::cell::RefCell;
use std::fmt;

/// The path segments of a duplicate key, innermost first (`.key` or `[i]`); `None` while the
/// document has none.
type Trail = RefCell<Option<Vec<Segment>>>;

enum Segment {
    Key(String),
    Index(usize),
}

/// The value at one place of the document.
#[derive(Clone, Copy)]
struct Node<'a> {
    trail: &'a Trail,
}

impl Node<'_> {
    fn push(&self, segment: Segment) {
        if let Some(segments) = self.trail.borrow_mut().as_mut() {
            segments.push(segment);
        }
    }
}

impl<'de> DeserializeSeed<'de> for Node<'_> {
    type Value = Value;

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> std::result::Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Node<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_bool<E>(self, v: bool) -> std::result::Result<Value, E> {
        Ok(Value::Bool(v))
    }

    fn visit_i64<E>(self, v: i64) -> std::result::Result<Value, E> {
        Ok(Value::Number(v.into()))
    }

    fn visit_u64<E>(self, v: u64) -> std::result::Result<Value, E> {
        Ok(Value::Number(v.into()))
    }

    fn visit_f64<E>(self, v: f64) -> std::result::Result<Value, E> {
        Ok(Number::from_f64(v).map_or(Value::Null, Value::Number))
    }

    fn visit_str<E>(self, v: &str) -> std::result::Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }

    fn visit_string<E>(self, v: String) -> std::result::Result<Value, E> {
        Ok(Value::String(v))
    }

    fn visit_unit<E>(self) -> std::result::Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> std::result::Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Value, A::Error> {
        let mut items = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(4096));
        loop {
            match seq.next_element_seed(self) {
                Ok(Some(v)) => items.push(v),
                Ok(None) => return Ok(Value::Array(items)),
                Err(e) => {
                    self.push(Segment::Index(items.len()));
                    return Err(e);
                }
            }
        }
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> std::result::Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if out.contains_key(&key) {
                *self.trail.borrow_mut() = Some(vec![Segment::Key(key)]);
                return Err(de::Error::custom("duplicate key"));
            }
            match map.next_value_seed(self) {
                Ok(v) => {
                    out.insert(key, v);
                }
                Err(e) => {
                    self.push(Segment::Key(key));
                    return Err(e);
                }
            }
        }
        Ok(Value::Object(out))
    }
}

/// The path of the segments, outermost first, as the field readers write it.
fn path(segments: &[Segment]) -> String {
    let mut out = String::new();
    for segment in segments.iter().rev() {
        match segment {
            Segment::Key(key) => out = join(&out, key),
            Segment::Index(i) => out = format!("{out}[{i}]"),
        }
    }
    out
}

/// The document of the JSON text `input` (a leading UTF-8 byte order mark is skipped):
/// malformed JSON is `document: is not valid JSON: …`, a repeated key in an object is an
/// error naming that key's path.
pub fn document(input: &str) -> Result<Value> {
    let input = input.strip_prefix('\u{feff}').unwrap_or(input);
    let trail: Trail = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(input);
    let parsed = Node { trail: &trail }
        .deserialize(&mut de)
        .and_then(|v| de.end().map(|()| v));
    parsed.map_err(|e| match trail.borrow().as_deref() {
        Some(segments) => Error::invalid(
            path(segments),
            format!(
                "is a duplicate key (line {}, column {}); a key may appear only once in an object",
                e.line(),
                e.column()
            ),
        ),
        None => Error::invalid("document", format!("is not valid JSON: {e}")),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_value_as_serde_json() {
        let text = r#"{"a": [1, -2, 3.5, 1e300, null, true, "x\u001b"], "b": {"c": {}}, "d": []}"#;
        assert_eq!(
            document(text),
            Ok(serde_json::from_str::<Value>(text).unwrap())
        );
    }

    #[test]
    fn duplicate_keys_are_named_with_their_path() {
        let e = document(r#"[{}, {"fourth": {"tau_min": 1, "tau_min": 2}}]"#).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("[1].fourth.tau_min: is a duplicate key (line 1, column"),
            "{e}"
        );
        let e = document(r#"{"lambda": 1, "lambda": 5}"#).unwrap_err();
        assert!(
            e.to_string().starts_with("lambda: is a duplicate key"),
            "{e}"
        );
    }

    #[test]
    fn a_bom_is_skipped_and_trailing_text_refused() {
        assert_eq!(document("\u{feff}{}"), Ok(Value::Object(Map::new())));
        assert!(document("{} x").is_err());
        assert!(document("{}\u{feff}").is_err());
    }
}
