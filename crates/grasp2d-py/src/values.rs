//! Documents and answers as Python values, without JSON text (issue 25, item 3): a dict built
//! by the Python API becomes the front end's `serde_json::Value` here, and the answer `Value`
//! becomes dicts, lists, floats, ints, strs, bools and None, the very objects `json.loads`
//! makes of the answer's text (a float is the same double: the text path writes and reads the
//! shortest round-trip decimal). The front end (`grasp2d_json::run_value`) validates and
//! solves it as it does the text, so the answers and the errors are those of `grasp2d COMMAND`.
//!
//! Only plain values are taken: dicts with str keys, lists, tuples, strs, bools, ints within
//! 64 bits, finite floats, None, and numpy arrays of finite float64, int64 or bool; nested at
//! most `MAX_DEPTH` deep, of a JSON text surely within `MAX_DOCUMENT_BYTES`, with no
//! `"polygon": {"file": …}` to read. Anything else ([`read`] gives `None`) goes the
//! text path of `grasp2d._document.dumps`, whose conversion names the field of a NaN, a lone
//! surrogate, a key that is not a str, … and reads the files: one set of those rules, in
//! Python.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde_json::{Map, Number, Value};
use std::collections::HashMap;

/// As `grasp2d._document.MAX_DEPTH`: deeper values go the text path, which names them.
const MAX_DEPTH: usize = 100;

/// Longest JSON text a float takes in Python's `repr` (`-2.2250738585072014e-308`), an int
/// within 64 bits (`-9223372036854775808`, `18446744073709551615`).
const FLOAT_CHARS: usize = 24;
const INT_CHARS: usize = 20;

/// The document `value` as the front end's value, or `None` when it is not plain (see the
/// module docs).
pub(crate) fn read(value: &Bound<'_, PyAny>) -> PyResult<Option<Value>> {
    let mut reader = Reader { bound: 0 };
    let Some(doc) = reader.value(value, 0)? else {
        return Ok(None);
    };
    if reader.bound > grasp2d_json::MAX_DOCUMENT_BYTES || names_a_file(&doc) {
        return Ok(None);
    }
    Ok(Some(doc))
}

/// Whether a problem of `doc` has a `"polygon": {"file": …}` (read by `grasp2d._polygon_io`).
fn names_a_file(doc: &Value) -> bool {
    let file = |p: &Value| {
        p.get("polygon")
            .and_then(Value::as_object)
            .is_some_and(|o| o.contains_key("file"))
    };
    match doc {
        Value::Array(items) => items.iter().any(file),
        one => file(one),
    }
}

struct Reader {
    /// An upper bound of the length of `json.dumps` of what was read, in bytes.
    bound: usize,
}

impl Reader {
    fn value(&mut self, v: &Bound<'_, PyAny>, depth: usize) -> PyResult<Option<Value>> {
        if v.is_none() {
            self.bound += 4;
            return Ok(Some(Value::Null));
        }
        if let Ok(b) = v.cast::<PyBool>() {
            self.bound += 5;
            return Ok(Some(Value::Bool(b.is_true())));
        }
        if let Ok(f) = v.cast::<PyFloat>() {
            self.bound += FLOAT_CHARS;
            // NaN and infinities: the text path names the field.
            return Ok(Number::from_f64(f.value())
                .filter(|_| f.value().is_finite())
                .map(Value::Number));
        }
        if v.cast::<PyInt>().is_ok() {
            self.bound += INT_CHARS;
            // Beyond 64 bits: the text path writes it as the float it is near, or refuses it.
            if let Ok(i) = v.extract::<i64>() {
                return Ok(Some(Value::from(i)));
            }
            return Ok(v.extract::<u64>().ok().map(Value::from));
        }
        if let Ok(s) = v.cast::<PyString>() {
            // A lone surrogate is not UTF-8: the text path names it.
            let Ok(s) = s.to_str() else { return Ok(None) };
            self.bound += 2 + 6 * s.len();
            return Ok(Some(Value::String(s.to_owned())));
        }
        if depth >= MAX_DEPTH {
            return Ok(None);
        }
        if let Ok(d) = v.cast_exact::<PyDict>() {
            let mut map = Map::new();
            self.bound += 2;
            for (key, item) in d.iter() {
                let Ok(key) = key.cast::<PyString>() else {
                    return Ok(None);
                };
                let Ok(key) = key.to_str() else {
                    return Ok(None);
                };
                self.bound += 6 + 6 * key.len();
                let Some(item) = self.value(&item, depth + 1)? else {
                    return Ok(None);
                };
                map.insert(key.to_owned(), item);
            }
            return Ok(Some(Value::Object(map)));
        }
        if let Ok(l) = v.cast_exact::<PyList>() {
            return self.items(l.iter(), l.len(), depth);
        }
        if let Ok(t) = v.cast_exact::<PyTuple>() {
            return self.items(t.iter(), t.len(), depth);
        }
        self.array(v, depth)
    }

    fn items<'py>(
        &mut self,
        items: impl Iterator<Item = Bound<'py, PyAny>>,
        n: usize,
        depth: usize,
    ) -> PyResult<Option<Value>> {
        self.bound += 2 + 2 * n;
        let mut out = Vec::with_capacity(n);
        for item in items {
            let Some(item) = self.value(&item, depth + 1)? else {
                return Ok(None);
            };
            out.push(item);
        }
        Ok(Some(Value::Array(out)))
    }

    /// A numpy array of float64, int64 or bool as the nested lists of its `tolist()`.
    fn array(&mut self, v: &Bound<'_, PyAny>, depth: usize) -> PyResult<Option<Value>> {
        use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
        // Only an object of numpy's own array type: numpy is then loaded, and asking for its
        // API does not import it.
        let ty = v.get_type();
        if ty.module()?.to_str()? != "numpy" || ty.name()?.to_str()? != "ndarray" {
            return Ok(None);
        }
        let (flat, shape, width): (Vec<Value>, Vec<usize>, usize) =
            if let Ok(a) = v.cast::<PyArrayDyn<f64>>() {
                let a = a.readonly();
                let mut flat = Vec::with_capacity(a.len());
                for &x in a.as_array().iter() {
                    match Number::from_f64(x).filter(|_| x.is_finite()) {
                        Some(n) => flat.push(Value::Number(n)),
                        None => return Ok(None),
                    }
                }
                (flat, a.shape().to_vec(), FLOAT_CHARS)
            } else if let Ok(a) = v.cast::<PyArrayDyn<i64>>() {
                let a = a.readonly();
                let flat = a.as_array().iter().map(|&i| Value::from(i)).collect();
                (flat, a.shape().to_vec(), INT_CHARS)
            } else if let Ok(a) = v.cast::<PyArrayDyn<bool>>() {
                let a = a.readonly();
                let flat = a.as_array().iter().map(|&b| Value::Bool(b)).collect();
                (flat, a.shape().to_vec(), 5)
            } else {
                return Ok(None);
            };
        if depth + shape.len() > MAX_DEPTH {
            return Ok(None);
        }
        // Items and their separators, and the brackets of every row of every dimension.
        let mut rows = 1usize;
        let mut brackets = 0usize;
        for &d in &shape {
            brackets += rows;
            rows = rows.saturating_mul(d);
        }
        self.bound = self
            .bound
            .saturating_add(flat.len().saturating_mul(width + 2))
            .saturating_add(brackets.saturating_mul(4));
        let mut items = flat.into_iter();
        Ok(Some(nest(&mut items, &shape)))
    }
}

/// The nested lists of the C-order items `flat` for `shape` (a scalar for shape ()).
fn nest(flat: &mut impl Iterator<Item = Value>, shape: &[usize]) -> Value {
    match shape.split_first() {
        None => flat.next().unwrap_or(Value::Null),
        Some((&n, rest)) => Value::Array((0..n).map(|_| nest(flat, rest)).collect()),
    }
}

/// The answer `v` as Python objects: what `json.loads` makes of its JSON text. In a large
/// answer, as in `json.loads`, each distinct key is made once and shared by every dict that
/// has it (an answer of thousands of grasps repeats a dozen keys).
///
/// A large answer (more than [`GC_PAUSE_NODES`] values) is built with Python's cyclic garbage
/// collector paused: its objects form a tree, which the collector would otherwise traverse
/// again and again as they are made (half the time of an answer of 2805 grasps). The GIL is
/// held throughout, so no other Python code runs meanwhile; the collector's state is restored
/// whatever happens.
pub(crate) fn write<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    let large = nodes(v, GC_PAUSE_NODES + 1) > GC_PAUSE_NODES;
    let mut writer = Writer {
        py,
        // A small answer's keys are made as they come (a map costs more than it saves).
        keys: large.then(HashMap::new),
    };
    if !large {
        return writer.value(v);
    }
    let gc = py.import("gc")?;
    if !gc.call_method0("isenabled")?.is_truthy()? {
        return writer.value(v);
    }
    gc.call_method0("disable")?;
    let out = writer.value(v);
    gc.call_method0("enable")?;
    out
}

/// Values in an answer above which [`write`] pauses the garbage collector.
const GC_PAUSE_NODES: usize = 20_000;

/// The number of values in `v` (containers included), counted up to `most`.
fn nodes(v: &Value, most: usize) -> usize {
    let inner = |items: &mut dyn Iterator<Item = &Value>| {
        let mut n = 1;
        for item in items {
            if n >= most {
                break;
            }
            n += nodes(item, most - n);
        }
        n
    };
    match v {
        Value::Array(items) => inner(&mut items.iter()),
        Value::Object(map) => inner(&mut map.values()),
        _ => 1,
    }
}

struct Writer<'py, 'a> {
    py: Python<'py>,
    keys: Option<HashMap<&'a str, Bound<'py, PyString>>>,
}

impl<'py, 'a> Writer<'py, 'a> {
    fn value(&mut self, v: &'a Value) -> PyResult<Bound<'py, PyAny>> {
        let py = self.py;
        Ok(match v {
            Value::Null => py.None().into_bound(py),
            Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
            Value::Number(n) => {
                if let Some(i) = n.as_i64() {
                    i.into_pyobject(py)?.into_any()
                } else if let Some(u) = n.as_u64() {
                    u.into_pyobject(py)?.into_any()
                } else {
                    PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any()
                }
            }
            Value::String(s) => PyString::new(py, s).into_any(),
            Value::Array(items) => {
                let items = items
                    .iter()
                    .map(|item| self.value(item))
                    .collect::<PyResult<Vec<_>>>()?;
                PyList::new(py, items)?.into_any()
            }
            Value::Object(map) => {
                let dict = PyDict::new(py);
                for (k, item) in map {
                    let key = match &mut self.keys {
                        Some(keys) => keys
                            .entry(k.as_str())
                            .or_insert_with(|| PyString::new(py, k))
                            .clone(),
                        None => PyString::new(py, k),
                    };
                    dict.set_item(key, self.value(item)?)?;
                }
                dict.into_any()
            }
        })
    }
}
