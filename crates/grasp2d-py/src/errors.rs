//! Errors across the boundary: `grasp2d::Error::InvalidInput` becomes `grasp2d.Grasp2dError` (a
//! `ValueError`) whose message starts with the field; `grasp2d::Error::Solver` becomes
//! `grasp2d.SolverError` (a `RuntimeError`). Both carry the attributes `field` and `reason`.

use grasp2d::Error;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};
use pyo3::prelude::*;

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
        // Only a set cancellation flag gives this (crate::interrupt): Ctrl-C.
        Error::Interrupted => return PyKeyboardInterrupt::new_err(message),
    };
    let value = pyerr.value(py);
    // Attributes are a convenience; failing to set them must not hide the error itself.
    let _ = value.setattr("field", field);
    let _ = value.setattr("reason", reason);
    pyerr
}

pub(crate) fn invalid(
    py: Python<'_>,
    field: impl Into<String>,
    reason: impl Into<String>,
) -> PyErr {
    to_py_err(
        py,
        Error::InvalidInput {
            field: field.into(),
            reason: reason.into(),
        },
    )
}
