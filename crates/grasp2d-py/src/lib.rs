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
//! * `svg::svg_outline` — an SVG drawing's filled area as resvg draws it (crates/grasp2d-svg), for
//!   the file importer of `grasp2d.io`.
//!
//! One module per job: `errors` (the exception types), `batch` (numpy batches),
//! `check_batch`, `polygon_batch`, `geometry`, `examples` (the papers' data), `interrupt`
//! (Ctrl-C while the core works); this file registers them. Their signatures are stubbed in
//! python/grasp2d/_core.pyi (tests/test_stubs.py compares the two).

mod batch;
mod check_batch;
mod errors;
mod examples;
mod geometry;
mod interrupt;
mod polygon_batch;
mod svg;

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
    let record = grasp2d::synthesis::Progress::new();
    let record = &record;
    let mut last = None;
    interrupt::run(
        py,
        |cancel| grasp2d_json::run_observed(&command, &document, cancel, record),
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
    )?
    .map_err(|e| to_py_err(py, e))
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
    Ok(())
}
