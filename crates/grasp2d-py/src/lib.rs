//! Python bindings: the module `grasp2d._core`. The user-facing API is the Python package
//! `grasp2d` (python/grasp2d), which wraps these functions.
//!
//! * `run` — the JSON front end of the core (`grasp2d_json::run`), shared with the CLI;
//! * `batch::fourth_finger_batch` — many fourth-finger problems from numpy arrays, solved in Rust
//!   with the GIL released;
//! * `check_batch::check_batch` — the exact force-closure decision, Q and metrics of n grasps
//!   of k raw wrenches from an (n, k, 3) array, GIL released, rows over the cores;
//! * `polygon_batch::check_polygon_batch`, `polygon_batch::fourth_finger_polygon_batch` — n
//!   grasps or fourth-finger problems on one polygon, contacts as arrays;
//! * `geometry::polygon_edges` — the core's edges, normals and torques of a polygon, for the figures;
//! * `examples::paper_examples` — the worked examples of paper 000 and the papers' object, for the demo.
//! * `polygon::Polygon` — the core's polygon: area, centre of mass, where points lie (exact),
//!   simplification, edges; `polygon::signed_area` — the shoelace of a bare ring;
//! * `solve` — `run` with the document and the answer as Python values, no JSON text
//!   (`values`);
//! * `svg::svg_outline` — an SVG drawing's filled area as resvg draws it (crates/grasp2d-svg), for
//!   the file importer of `grasp2d.io`.
//!
//! One module per job: `errors` (the exception types), `batch` (numpy batches),
//! `check_batch`, `polygon_batch`, `geometry`, `polygon`, `values`, `examples` (the papers' data), `interrupt`
//! (Ctrl-C while the core works); this file registers them. Their signatures are stubbed in
//! python/grasp2d/_core.pyi (tests/test_stubs.py compares the two).

mod batch;
mod check_batch;
mod errors;
mod examples;
mod geometry;
mod interrupt;
mod polygon;
mod polygon_batch;
mod svg;
mod values;

pub(crate) use errors::{to_py_err, Grasp2dError, SolverError};
use pyo3::prelude::*;
use pyo3::types::PyString;

/// Run `command` (one of `COMMANDS`: "fourth-finger", "regions", "check", "polygon",
/// "synthesize") on the JSON text `document` and
/// return the pretty-printed JSON answer. A document may be one problem or an array of
/// problems. The GIL is released while the core works on a worker thread, and Ctrl-C
/// (`KeyboardInterrupt`) stops it between problems and grasps (`interrupt`). An argument that
/// is not a str, or a
/// str that is not valid Unicode (a lone surrogate), is a `Grasp2dError` naming it.
///
/// `progress`, when given, is called about every 50 ms while a `synthesize` search runs, with
/// four arguments: boxes evaluated (int), the best Q found, the upper bound and the seconds
/// elapsed (floats); an exception it raises stops the search and is raised here.
#[pyfunction]
#[pyo3(signature = (command, document, progress=None))]
fn run(
    py: Python<'_>,
    command: &Bound<'_, PyAny>,
    document: &Bound<'_, PyAny>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<String> {
    let command = text_argument(py, "command", command)?;
    let document = text_argument(py, "document", document)?;
    observed(py, progress, |cancel, record| {
        grasp2d_json::run_observed(&command, &document, cancel, record)
    })?
    .map_err(|e| to_py_err(py, e))
}

/// Run `command` on `document` and return the answer as Python objects (dicts, lists,
/// numbers, strs, bools, None: what `json.loads` makes of `run`'s answer text, equal to it bit
/// for bit). `document` is a dict (one problem) or a list of dicts, plain values only
/// (`values`), or the JSON text itself (read as `run` reads it). For a document of other
/// values (numpy scalars, shapely objects, NaN, `{"file": …}` polygons, …) it returns
/// `NotImplemented`: the caller converts it with `grasp2d._document.dumps`, whose errors name
/// the field, and passes the text. `progress` is as in `run`.
///
/// A short problem (`quick`) is solved on the calling thread with the GIL released (a thread
/// costs more than the solve: 15-120 µs against 2-50 µs); a Ctrl-C then arrives as soon as it
/// returns. Any other runs as `run` does, on a worker thread that Ctrl-C stops.
#[pyfunction]
#[pyo3(signature = (command, document, progress=None))]
fn solve<'py>(
    py: Python<'py>,
    command: &Bound<'py, PyAny>,
    document: &Bound<'py, PyAny>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let command = text_argument(py, "command", command)?;
    let answer = if document.cast::<PyString>().is_ok() {
        let text = text_argument(py, "document", document)?;
        observed(py, progress, |cancel, record| {
            grasp2d_json::run_text_value(&command, &text, cancel, record)
        })?
    } else {
        let Some(value) = values::read(document)? else {
            return Ok(py.NotImplemented().into_bound(py));
        };
        if progress.is_none() && quick(&command, &value) {
            py.detach(|| {
                grasp2d_json::run_value(
                    &command,
                    value,
                    &grasp2d::cancel::NEVER,
                    &grasp2d::synthesis::progress::IGNORED,
                )
            })
        } else {
            observed(py, progress, |cancel, record| {
                grasp2d_json::run_value(&command, value, cancel, record)
            })?
        }
    };
    let answer = answer.map_err(|e| to_py_err(py, e))?;
    values::write(py, &answer)
}

/// Most contacts of a `regions` problem solved on the calling thread: with friction 12
/// primitive wrenches, a few milliseconds (paper 001's example: 3 contacts, 13 µs; 8 friction
/// contacts took up to 30 ms on a loaded machine, so they go to the worker).
const QUICK_REGION_CONTACTS: usize = 6;

/// Most values (numbers, strings, …) in a problem solved on the calling thread: a polygon of
/// 2000 vertices is cleaned in about 15 ms on a loaded machine (5000 in 37 ms).
const QUICK_VALUES: usize = 4_000;

/// Whether one problem of `command` is surely short (well under the 50 ms in which a Ctrl-C
/// is answered): not an array of problems, not a synthesis nor a robust check (searches), a
/// `regions` problem of at most [`QUICK_REGION_CONTACTS`] contacts, a fourth finger without
/// samples, at most [`QUICK_VALUES`] values in all. Scheduling only: the answer is the same.
fn quick(command: &str, doc: &serde_json::Value) -> bool {
    let Some(map) = doc.as_object() else {
        return false;
    };
    let count = |v: &serde_json::Value| v.as_array().map_or(0, Vec::len);
    let fits = match command {
        "regions" => {
            count(map.get("contacts").unwrap_or(&serde_json::Value::Null))
                + count(map.get("edges").unwrap_or(&serde_json::Value::Null))
                <= QUICK_REGION_CONTACTS
        }
        "check" => !map.contains_key("uncertainty"),
        "fourth-finger" => !map.contains_key("samples"),
        "polygon" => true,
        _ => false,
    };
    fits && leaves(doc, QUICK_VALUES + 1) <= QUICK_VALUES
}

/// The number of scalar values in `v`, counted up to `most`.
fn leaves(v: &serde_json::Value, most: usize) -> usize {
    match v {
        serde_json::Value::Array(items) => items.iter().fold(0, |n, item| {
            if n >= most {
                n
            } else {
                n + leaves(item, most - n)
            }
        }),
        serde_json::Value::Object(map) => map.values().fold(0, |n, item| {
            if n >= most {
                n
            } else {
                n + leaves(item, most - n)
            }
        }),
        _ => 1,
    }
}

/// `work` on a worker thread that Ctrl-C stops, `progress` called with the state of a
/// `synthesize` search about every 50 ms (as in `run`).
fn observed<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&std::sync::atomic::AtomicBool, &grasp2d::synthesis::Progress) -> T + Send,
) -> PyResult<T> {
    let record = grasp2d::synthesis::Progress::new();
    let record = &record;
    let mut last = None;
    interrupt::run(
        py,
        |cancel| work(cancel, record),
        |_| {
            let (Some(callback), Some(s)) = (progress, record.snapshot()) else {
                return Ok(());
            };
            if last == Some(s) {
                return Ok(());
            }
            last = Some(s);
            callback.call1((s.boxes, s.lower, s.upper, s.seconds))?;
            Ok(())
        },
    )
}

/// Seconds per solve of the one problem in the JSON text `document` by the front end and the
/// core alone (`grasp2d_json::solve_problem` on the parsed document: no text, no Python), the
/// fastest of `rounds` rounds of `repeat` solves; for bench/python_boundary.py, which sets it
/// against the Python API's time for the same problem.
#[pyfunction]
#[pyo3(signature = (command, document, repeat = 100, rounds = 5))]
fn _time_solve(
    py: Python<'_>,
    command: &str,
    document: &str,
    repeat: usize,
    rounds: usize,
) -> PyResult<f64> {
    let problem = grasp2d_json::parse::document(document).map_err(|e| to_py_err(py, e))?;
    let mut best = f64::INFINITY;
    for _ in 0..rounds.max(1) {
        let start = std::time::Instant::now();
        for _ in 0..repeat.max(1) {
            let answer =
                grasp2d_json::solve_problem(command, &problem).map_err(|e| to_py_err(py, e))?;
            drop(std::hint::black_box(answer));
        }
        best = best.min(start.elapsed().as_secs_f64() / repeat.max(1) as f64);
    }
    Ok(best)
}

/// A str argument as UTF-8, or a `Grasp2dError` naming it.
fn text_argument(py: Python<'_>, name: &str, value: &Bound<'_, PyAny>) -> PyResult<String> {
    let Ok(text) = value.cast::<PyString>() else {
        let kind = value
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        return Err(errors::invalid(
            py,
            name,
            format!("must be a str, got {kind}"),
        ));
    };
    match text.to_str() {
        Ok(s) => Ok(s.to_owned()),
        Err(_) => Err(errors::invalid(
            py,
            name,
            "is not valid Unicode text (it holds a lone surrogate)",
        )),
    }
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_DOCUMENT_BYTES", grasp2d_json::MAX_DOCUMENT_BYTES)?;
    m.add("COMMANDS", grasp2d_json::COMMANDS.to_vec())?;
    m.add("Grasp2dError", py.get_type::<Grasp2dError>())?;
    m.add("SolverError", py.get_type::<SolverError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(solve, m)?)?;
    m.add_function(wrap_pyfunction!(_time_solve, m)?)?;
    m.add_function(wrap_pyfunction!(examples::paper_examples, m)?)?;
    m.add_function(wrap_pyfunction!(examples::paper_object, m)?)?;
    m.add_function(wrap_pyfunction!(batch::fourth_finger_batch, m)?)?;
    m.add_function(wrap_pyfunction!(check_batch::check_batch, m)?)?;
    m.add_function(wrap_pyfunction!(geometry::polygon_edges, m)?)?;
    m.add_function(wrap_pyfunction!(polygon_batch::check_polygon_batch, m)?)?;
    m.add_function(wrap_pyfunction!(
        polygon_batch::fourth_finger_polygon_batch,
        m
    )?)?;
    m.add_function(wrap_pyfunction!(svg::svg_outline, m)?)?;
    m.add_class::<polygon::Polygon>()?;
    m.add_function(wrap_pyfunction!(polygon::signed_area, m)?)?;
    Ok(())
}
