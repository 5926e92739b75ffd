//! Python bindings: the module `grasp2d._core`. The user-facing API is the Python package
//! `grasp2d` (python/grasp2d), which wraps these functions.
//!
//! * [`run`] — the JSON front end of the core (`grasp2d::json::run`), shared with the CLI;
//! * [`fourth_finger_batch`] — many fourth-finger problems from numpy arrays, solved in Rust
//!   with the GIL released;
//! * [`paper_examples`] — the worked examples of paper 000 and the papers' object, for the demo.
//!
//! Errors: `grasp2d::Error::InvalidInput` becomes `grasp2d.Grasp2dError` (a `ValueError`) whose
//! message starts with the field; `grasp2d::Error::Solver` becomes `grasp2d.SolverError`
//! (a `RuntimeError`). Both carry the attributes `field` and `reason`.

mod geometry;

use grasp2d::examples::{
    fourth_finger_examples, PAPER_EDGES, PAPER_VERTICES, REGIONS_CONTACTS, REGIONS_EDGES,
    REGIONS_MU, REGIONS_TABLE,
};
use grasp2d::fourth_finger::{self, Finger, Problem, Solution};
use grasp2d::Error;
use numpy::{PyArray1, PyArray2, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

pyo3::create_exception!(
    grasp2d,
    Grasp2dError,
    PyValueError,
    "Invalid input: the message starts with the offending field, e.g. `fingers[1].alpha: ...`."
);
pyo3::create_exception!(
    grasp2d,
    SolverError,
    PyRuntimeError,
    "A numerical routine failed on valid input (please report it with the input)."
);

/// Build the Python exception for `err`, with `field` and `reason` attributes.
pub(crate) fn to_py_err(py: Python<'_>, err: Error) -> PyErr {
    let message = err.to_string();
    let (pyerr, field, reason) = match err {
        Error::InvalidInput { field, reason } => (Grasp2dError::new_err(message), field, reason),
        Error::Solver(reason) => (SolverError::new_err(message), String::new(), reason),
    };
    let value = pyerr.value(py);
    // Attributes are a convenience; failing to set them must not hide the error itself.
    let _ = value.setattr("field", field);
    let _ = value.setattr("reason", reason);
    pyerr
}

fn invalid(py: Python<'_>, field: impl Into<String>, reason: impl Into<String>) -> PyErr {
    to_py_err(
        py,
        Error::InvalidInput {
            field: field.into(),
            reason: reason.into(),
        },
    )
}

/// Run `command` ("fourth-finger", "regions" or "check") on the JSON text `document` and
/// return the pretty-printed JSON answer. A document may be one problem or an array of
/// problems. The GIL is released while the core works.
#[pyfunction]
fn run(py: Python<'_>, command: &str, document: &str) -> PyResult<String> {
    let command = command.to_owned();
    let document = document.to_owned();
    py.detach(move || grasp2d::json::run(&command, &document))
        .map_err(|e| to_py_err(py, e))
}

/// The data of the demo: the edge table and object of paper 000 and its five worked examples
/// with the values the paper prints (as NOTES.md confirms them).
///
/// Returns a dict with keys `edges` (list of dicts label/alpha/tau_min/tau_max), `vertices`
/// (list of [x, y]; edge i runs from vertex i to i + 1; centre of mass at the origin) and
/// `examples` (list of dicts: name, finger_edges, tau, fourth_edge, case, degenerate,
/// fc_range with None for an infinite end, tau_opt, quality, q_f, internal_bound as
/// (label, value)); and `regions_example`, paper 001's example (mu, contacts with theta,
/// theta_r, theta_l, tau_min, tau_max, tau_t; their edges; the printed 12-row table).
#[pyfunction]
fn paper_examples(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let edges = PyList::empty(py);
    for row in PAPER_EDGES.iter() {
        let d = PyDict::new(py);
        d.set_item("label", row.label)?;
        d.set_item("alpha", row.alpha)?;
        d.set_item("tau_min", row.tau_min)?;
        d.set_item("tau_max", row.tau_max)?;
        edges.append(d)?;
    }
    let vertices = PyList::empty(py);
    for v in PAPER_VERTICES.iter() {
        vertices.append(v.to_vec())?;
    }
    let examples = PyList::empty(py);
    for ex in fourth_finger_examples() {
        let d = PyDict::new(py);
        d.set_item("name", ex.name)?;
        d.set_item("finger_edges", ex.finger_edges.to_vec())?;
        d.set_item("tau", ex.tau.to_vec())?;
        d.set_item("fourth_edge", ex.fourth_edge)?;
        d.set_item("case", ex.case)?;
        d.set_item("degenerate", ex.degenerate)?;
        d.set_item("fc_range", ex.fc_range.to_vec())?;
        d.set_item("tau_opt", ex.tau_opt)?;
        d.set_item("quality", ex.quality)?;
        d.set_item("q_f", ex.q_f)?;
        d.set_item("internal_bound", ex.internal_bound)?;
        examples.append(d)?;
    }
    let out = PyDict::new(py);
    out.set_item("edges", edges)?;
    out.set_item("vertices", vertices)?;
    out.set_item("center_of_mass", vec![0.0, 0.0])?;
    out.set_item("examples", examples)?;
    out.set_item("regions_example", regions_example(py)?)?;
    Ok(out)
}

/// Paper 001's example: μ, the three contacts as printed, their edges and the 12-row table.
fn regions_example(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let contacts = PyList::empty(py);
    for c in REGIONS_CONTACTS.iter() {
        let d = PyDict::new(py);
        d.set_item("theta", c.theta)?;
        d.set_item("theta_r", c.theta_r)?;
        d.set_item("theta_l", c.theta_l)?;
        d.set_item("tau_min", c.tau_min)?;
        d.set_item("tau_max", c.tau_max)?;
        d.set_item("tau_t", c.tau_t)?;
        contacts.append(d)?;
    }
    let table = PyList::empty(py);
    for row in REGIONS_TABLE.iter() {
        let d = PyDict::new(py);
        d.set_item("combination", row.combination)?;
        d.set_item("wrenches", row.wrenches.to_vec())?;
        d.set_item("min_length", row.min_length)?;
        d.set_item(
            "regions",
            row.regions.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
        )?;
        table.append(d)?;
    }
    let out = PyDict::new(py);
    out.set_item("mu", REGIONS_MU)?;
    out.set_item("contacts", contacts)?;
    out.set_item("edges", REGIONS_EDGES.to_vec())?;
    out.set_item("table", table)?;
    Ok(out)
}

/// A shape as Python prints it: `(3,)`, `(5, 4)`.
fn shape_text(shape: &[usize]) -> String {
    match shape {
        [one] => format!("({one},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// A 2-D float64 array argument of shape (n, `cols`), copied into rows.
pub(crate) fn rows<const N: usize>(
    py: Python<'_>,
    name: &str,
    array: &Bound<'_, PyAny>,
) -> PyResult<Vec<[f64; N]>> {
    let array = array.cast::<PyArrayDyn<f64>>().map_err(|_| {
        invalid(
            py,
            name,
            format!("must be a float64 numpy array of shape (n, {N})"),
        )
    })?;
    let shape = array.shape().to_vec();
    if shape.len() != 2 || shape[1] != N {
        return Err(invalid(
            py,
            name,
            format!("must have shape (n, {N}), got {}", shape_text(&shape)),
        ));
    }
    let readonly = array
        .try_readonly()
        .map_err(|e| invalid(py, name, e.to_string()))?;
    // C-contiguous input (the usual case) is read as one slice; any other layout (strided,
    // Fortran order: `as_slice` accepts both contiguous orders) by index.
    if let (true, Ok(flat)) = (array.is_c_contiguous(), readonly.as_slice()) {
        return Ok(flat
            .chunks_exact(N)
            .map(|row| {
                let mut r = [0.0; N];
                r.copy_from_slice(row);
                r
            })
            .collect());
    }
    let view = readonly.as_array();
    Ok((0..shape[0])
        .map(|i| std::array::from_fn(|j| view[[i, j]]))
        .collect())
}

fn check_finite(py: Python<'_>, name: &str, rows: &[impl AsRef<[f64]>]) -> PyResult<()> {
    for (i, row) in rows.iter().enumerate() {
        for (j, value) in row.as_ref().iter().enumerate() {
            if !value.is_finite() {
                return Err(invalid(
                    py,
                    format!("{name}[{i}, {j}]"),
                    format!("must be finite, got {value}"),
                ));
            }
        }
    }
    Ok(())
}

/// Build the problems of a batch, validating everything that names an argument and row.
fn batch_problems(
    py: Python<'_>,
    alpha: &Bound<'_, PyAny>,
    tau: &Bound<'_, PyAny>,
    tau4_range: &Bound<'_, PyAny>,
    lambda: f64,
    margin: f64,
) -> PyResult<Vec<Problem>> {
    let alpha = rows::<4>(py, "alpha", alpha)?;
    let tau = rows::<3>(py, "tau", tau)?;
    let range = rows::<2>(py, "tau4_range", tau4_range)?;
    if tau.len() != alpha.len() || range.len() != alpha.len() {
        return Err(invalid(
            py,
            "tau",
            format!(
                "alpha, tau and tau4_range must have the same number of rows, got {}, {} and {}",
                alpha.len(),
                tau.len(),
                range.len()
            ),
        ));
    }
    check_finite(py, "alpha", &alpha)?;
    check_finite(py, "tau", &tau)?;
    check_finite(py, "tau4_range", &range)?;
    for (i, [lo, hi]) in range.iter().copied().enumerate() {
        if lo > hi {
            return Err(invalid(
                py,
                format!("tau4_range[{i}]"),
                format!("tau_min {lo} is above tau_max {hi}"),
            ));
        }
    }
    // The core's own rule for λ (finite, within LAMBDA_RANGE), under the Python name.
    if let Err(Error::InvalidInput { reason, .. }) = grasp2d::wrench::check_lambda(lambda) {
        return Err(invalid(py, "lambda_", reason));
    }
    if !margin.is_finite() || margin < 0.0 {
        return Err(invalid(
            py,
            "margin",
            format!("must be finite and non-negative, got {margin}"),
        ));
    }
    Ok(alpha
        .iter()
        .zip(&tau)
        .zip(&range)
        .map(|((a, t), r)| Problem {
            fingers: [
                Finger {
                    alpha: a[0],
                    tau: t[0],
                },
                Finger {
                    alpha: a[1],
                    tau: t[1],
                },
                Finger {
                    alpha: a[2],
                    tau: t[2],
                },
            ],
            alpha4: a[3],
            tau_range: *r,
            lambda,
            margin,
        })
        .collect())
}

/// Solve every problem; the first failing row is reported with its index.
fn solve_all(problems: &[Problem]) -> Result<Vec<Solution>, (usize, Error)> {
    problems
        .iter()
        .enumerate()
        .map(|(i, p)| fourth_finger::solve(p).map_err(|e| (i, e)))
        .collect()
}

/// Solve n fourth-finger problems given as float64 arrays.
///
/// `alpha` (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth edge; `tau` (n, 3):
/// τ1, τ2, τ3; `tau4_range` (n, 2): [τ_min, τ_max] of the fourth edge. Every entry must be finite.
/// Returns a dict of arrays of length n: tau_opt (NaN where infeasible), quality, case (int64),
/// degenerate (bool), feasible (bool), fc_lo and fc_hi (ends of R_fc4, ±inf for infinite ends,
/// NaN when empty) and q_f. The GIL is released while the rows are solved.
#[pyfunction]
#[pyo3(signature = (alpha, tau, tau4_range, lambda_ = 1.0, margin = 0.0))]
fn fourth_finger_batch<'py>(
    py: Python<'py>,
    alpha: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    tau4_range: &Bound<'py, PyAny>,
    lambda_: f64,
    margin: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let problems = batch_problems(py, alpha, tau, tau4_range, lambda_, margin)?;
    let solutions = py.detach(move || solve_all(&problems)).map_err(|(i, e)| {
        let reason = e.to_string();
        match e {
            Error::InvalidInput { .. } => invalid(py, format!("row {i}"), reason),
            Error::Solver(_) => to_py_err(py, Error::Solver(format!("row {i}: {reason}"))),
        }
    })?;
    let n = solutions.len();
    let mut tau_opt = Vec::with_capacity(n);
    let mut quality = Vec::with_capacity(n);
    let mut case = Vec::with_capacity(n);
    let mut degenerate = Vec::with_capacity(n);
    let mut feasible = Vec::with_capacity(n);
    let mut fc_lo = Vec::with_capacity(n);
    let mut fc_hi = Vec::with_capacity(n);
    let mut q_f = Vec::with_capacity(n);
    for s in &solutions {
        tau_opt.push(s.tau_opt.unwrap_or(f64::NAN));
        quality.push(s.quality);
        case.push(i64::from(s.case));
        degenerate.push(s.degenerate);
        feasible.push(s.feasible);
        let [lo, hi] = s.fc_range.unwrap_or([f64::NAN, f64::NAN]);
        fc_lo.push(lo);
        fc_hi.push(hi);
        q_f.push(s.q_f);
    }
    let out = PyDict::new(py);
    out.set_item("tau_opt", PyArray1::from_vec(py, tau_opt))?;
    out.set_item("quality", PyArray1::from_vec(py, quality))?;
    out.set_item("case", PyArray1::from_vec(py, case))?;
    out.set_item("degenerate", PyArray1::from_vec(py, degenerate))?;
    out.set_item("feasible", PyArray1::from_vec(py, feasible))?;
    out.set_item("fc_lo", PyArray1::from_vec(py, fc_lo))?;
    out.set_item("fc_hi", PyArray1::from_vec(py, fc_hi))?;
    out.set_item("q_f", PyArray1::from_vec(py, q_f))?;
    Ok(out)
}

/// The papers' object as an (8, 2) float64 array (edge i from vertex i to i + 1, clockwise).
#[pyfunction]
fn paper_object(py: Python<'_>) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let flat: Vec<f64> = PAPER_VERTICES.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([PAPER_VERTICES.len(), 2])
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("MAX_DOCUMENT_BYTES", grasp2d::json::MAX_DOCUMENT_BYTES)?;
    m.add("COMMANDS", grasp2d::json::COMMANDS.to_vec())?;
    m.add("Grasp2dError", py.get_type::<Grasp2dError>())?;
    m.add("SolverError", py.get_type::<SolverError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(paper_examples, m)?)?;
    m.add_function(wrap_pyfunction!(paper_object, m)?)?;
    m.add_function(wrap_pyfunction!(fourth_finger_batch, m)?)?;
    m.add_function(wrap_pyfunction!(geometry::polygon_edges, m)?)?;
    Ok(())
}
