//! Python bindings: the module `grasp2d._core`. The user-facing API is the Python package
//! `grasp2d` (python/grasp2d), which wraps these functions.
//!
//! * `run` — the JSON front end of the core (`grasp2d_json::run`), shared with the CLI;
//! * `batch::fourth_finger_batch` — many fourth-finger problems from numpy arrays, solved in Rust
//!   with the GIL released;
//! * `check_batch::check_batch` — the exact force-closure decision, Q and metrics of n grasps
//!   of k raw wrenches from an (n, k, 3) array, GIL released, rows over the cores;
//! * `geometry::polygon_edges` — the core's edges, normals and torques of a polygon, for the figures;
//! * `examples::paper_examples` — the worked examples of paper 000 and the papers' object, for the demo.
//!
//! One module per job: `errors` (the exception types), `batch` (numpy batches),
//! `examples` (the papers' data); this file registers them.

mod batch;
mod check_batch;
mod errors;
mod examples;
mod geometry;

pub(crate) use errors::{to_py_err, Grasp2dError, SolverError};
use pyo3::prelude::*;

/// Run `command` ("fourth-finger", "regions" or "check") on the JSON text `document` and
/// return the pretty-printed JSON answer. A document may be one problem or an array of
/// problems. The GIL is released while the core works.
#[pyfunction]
fn run(py: Python<'_>, command: &str, document: &str) -> PyResult<String> {
    let command = command.to_owned();
    let document = document.to_owned();
    py.detach(move || grasp2d_json::run(&command, &document))
        .map_err(|e| to_py_err(py, e))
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
    Ok(())
}
