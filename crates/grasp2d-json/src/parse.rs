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

/// The value at one place of the document; with `build` false the text is only checked
/// (syntax, duplicate keys) and every value is read as `Null`, so no tree is kept.
#[derive(Clone, Copy)]
struct Node<'a> {
    trail: &'a Trail,
    build: bool,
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
        Ok(if self.build {
            Value::String(v.to_owned())
        } else {
            Value::Null
        })
    }

    fn visit_string<E>(self, v: String) -> std::result::Result<Value, E> {
        Ok(if self.build {
            Value::String(v)
        } else {
            Value::Null
        })
    }

    fn visit_unit<E>(self) -> std::result::Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> std::result::Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<Value, A::Error> {
        // Unbuilt, an array keeps one `Null` (no heap) per item, for its index in errors.
        let mut items = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(4096));
        loop {
            match seq.next_element_seed(self) {
                Ok(Some(v)) if self.build => items.push(v),
                Ok(Some(_)) => items.push(Value::Null),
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
                    out.insert(key, if self.build { v } else { Value::Null });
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
    parse(input, true)
}

fn parse(input: &str, build: bool) -> Result<Value> {
    let input = input.strip_prefix('\u{feff}').unwrap_or(input);
    let trail: Trail = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(input);
    let parsed = Node {
        trail: &trail,
        build,
    }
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

/// The problems of a document, one at a time (issue 8, item 4: the tree of a 64 MiB array
/// of 450 000 problems took 1.7 GB). The whole text is first checked without building it
/// ([`document`]'s errors, in the same order); then each problem is built, given to `each`
/// (with its index when the document is an array) and dropped before the next is read.
/// Returns the number of problems (0 for an empty array); the first error of `each` stops
/// the reading and is returned.
pub fn each_problem(
    input: &str,
    mut each: impl FnMut(Option<usize>, Value) -> Result<()>,
) -> Result<usize> {
    parse(input, false)?;
    let text = input.strip_prefix('\u{feff}').unwrap_or(input);
    if !text.trim_start().starts_with('[') {
        each(None, document(input)?)?;
        return Ok(1);
    }
    let trail: Trail = RefCell::new(None);
    let stopped: RefCell<Option<Error>> = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    let read = Problems {
        node: Node {
            trail: &trail,
            build: true,
        },
        each: &mut each,
        stopped: &stopped,
    }
    .deserialize(&mut de);
    if let Some(e) = stopped.into_inner() {
        return Err(e);
    }
    read.map_err(|e| Error::Solver(format!("document: checked, then not read again: {e}")))
}

/// The items of a top-level array, each built by `node` and handed to `each`.
struct Problems<'a, F> {
    node: Node<'a>,
    each: &'a mut F,
    stopped: &'a RefCell<Option<Error>>,
}

impl<'de, F: FnMut(Option<usize>, Value) -> Result<()>> DeserializeSeed<'de> for Problems<'_, F> {
    type Value = usize;

    fn deserialize<D: de::Deserializer<'de>>(self, d: D) -> std::result::Result<usize, D::Error> {
        d.deserialize_seq(self)
    }
}

impl<'de, F: FnMut(Option<usize>, Value) -> Result<()>> Visitor<'de> for Problems<'_, F> {
    type Value = usize;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("an array of problems")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> std::result::Result<usize, A::Error> {
        let mut n = 0;
        while let Some(v) = seq.next_element_seed(self.node)? {
            if let Err(e) = (self.each)(Some(n), v) {
                *self.stopped.borrow_mut() = Some(e);
                return Err(de::Error::custom("stopped"));
            }
            n += 1;
        }
        Ok(n)
    }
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
