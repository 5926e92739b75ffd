//! Reading fields of a JSON document with errors that name them.
//!
//! Every accessor takes the path of the object it reads from, so an error reads
//! `fingers[1].alpha: must be a number, got "x"`. Unknown keys are rejected (a typo such
//! as `"tau_mni"` must not silently fall back to a default).
//!
//! Keys and values quoted in an error are shown through [`printable`] and [`shown`]: control
//! characters escaped, cut to [`SHOWN_CHARS`] characters, so that a document cannot write
//! escape sequences to a terminal nor make an error line as long as itself.

use grasp2d::error::{Error, Result};
use serde_json::{Map, Value};
use std::fmt::Write as _;
use std::io;

/// Longest key or value, in characters, that an error message quotes; a longer one is cut
/// there and ends in `…` (documented in docs/robustness.md).
pub const SHOWN_CHARS: usize = 64;

/// Whether `c` must not reach a terminal raw: the C0 and C1 control characters, DEL, and the
/// bidirectional controls (which reorder what a terminal shows).
fn unsafe_char(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200e}' | '\u{200f}' | '\u{202a}'..='\u{202e}' | '\u{2066}'..='\u{2069}')
}

/// `text` safe to print: unsafe characters (see above) escaped as in JSON (`\u001b`), and
/// cut after `max` characters with `…`. Reads no further than the cut.
pub fn printable(text: &str, max: usize) -> String {
    let mut out = String::new();
    for (n, c) in text.chars().enumerate() {
        if n == max {
            out.push('…');
            break;
        }
        if unsafe_char(c) {
            let _ = write!(out, "\\u{:04x}", u32::from(c));
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether `text` is already what [`printable`] makes of it (nothing to escape, not too long).
fn is_printable(text: &str, max: usize) -> bool {
    text.len() <= max && !text.chars().any(unsafe_char)
}

/// A writer that keeps the first `cap` bytes and then refuses more.
struct Capped(Vec<u8>, usize);

impl io::Write for Capped {
    fn write(&mut self, bytes: &[u8]) -> io::Result<usize> {
        let room = self.1 - self.0.len();
        if room == 0 {
            return Err(io::ErrorKind::WriteZero.into());
        }
        let n = bytes.len().min(room);
        self.0.extend_from_slice(&bytes[..n]);
        Ok(n)
    }

    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

/// A JSON value as an error message quotes it: its JSON text, at most [`SHOWN_CHARS`]
/// characters (never serialising more than that), made [`printable`].
pub fn shown(v: &Value) -> String {
    let mut w = Capped(Vec::new(), 4 * SHOWN_CHARS + 4);
    // Stopping early is the point: the error only says the text was cut.
    let _ = serde_json::to_writer(&mut w, v);
    printable(&String::from_utf8_lossy(&w.0), SHOWN_CHARS)
}

/// Join a parent path and a key (the key [`printable`], cut to [`SHOWN_CHARS`]).
pub fn join(path: &str, key: &str) -> String {
    let key = if is_printable(key, SHOWN_CHARS) {
        key.to_string()
    } else {
        printable(key, SHOWN_CHARS)
    };
    if path.is_empty() {
        key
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
                format!("must be an integer edge index, got {}", shown(v)),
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
            format!("must be a point [x, y], got {}", shown(v)),
        )),
    }
}

/// A number for output: finite values as numbers, infinite ends as `null`.
pub fn out(x: f64) -> Value {
    if x.is_finite() {
        Value::from(x)
    } else {
        Value::Null
    }
}
