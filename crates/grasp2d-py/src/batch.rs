//! Many fourth-finger problems from numpy arrays, validated with the argument and row in every
//! error, solved in Rust with the GIL released. A row the core refuses (an edge too short for
//! the margin, an unordered range) or fails on gets a per-row status and reason; only arguments
//! that are not arrays of finite numbers of the right shape abort the batch.

use crate::errors::{invalid, to_py_err};
use grasp2d::error::{non_negative, ordered};
use grasp2d::fourth_finger::{self, Finger, Problem, Solution};
use grasp2d::geometry::wrench::check_lambda;
use grasp2d::Error;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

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
    // The core's own rules, under the Python names (per row: `row_status`).
    if let Err(Error::InvalidInput { reason, .. }) = check_lambda(lambda) {
        return Err(invalid(py, "lambda_", reason));
    }
    non_negative("margin", margin).map_err(|e| to_py_err(py, e))?;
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

/// A real-number argument (a Python or numpy int or float, not a bool) as f64, or a
/// `Grasp2dError` naming it (a str, a complex, an int too large for a float).
fn real(
    py: Python<'_>,
    name: &str,
    value: Option<&Bound<'_, PyAny>>,
    default: f64,
) -> PyResult<f64> {
    let Some(value) = value else {
        return Ok(default);
    };
    let kind = || {
        value
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string())
    };
    let real = py.import("numbers")?.getattr("Real")?;
    let numpy_bool = py.import("numpy")?.getattr("bool_")?;
    if value.is_instance_of::<PyBool>()
        || value.is_instance(&numpy_bool)?
        || !value.is_instance(&real)?
    {
        return Err(invalid(
            py,
            name,
            format!("must be a number, got {}", kind()),
        ));
    }
    value
        .extract::<f64>()
        .map_err(|_| invalid(py, name, "is too large for a float64"))
}

/// Row status codes of `fourth_finger_batch` (also in python/grasp2d/api.py).
const STATUS_OK: i8 = 0;
const STATUS_INFEASIBLE: i8 = 1;
const STATUS_INVALID: i8 = 2;
const STATUS_SOLVER: i8 = 3;

/// Solve every problem; a row's error is its own answer, not the batch's.
fn solve_all(problems: &[Problem]) -> Vec<Result<Solution, Error>> {
    problems
        .iter()
        .enumerate()
        .map(|(i, p)| {
            ordered(format!("tau4_range[{i}]"), p.tau_range)?;
            fourth_finger::solve(p)
        })
        .collect()
}

/// Solve n fourth-finger problems given as float64 arrays.
///
/// `alpha` (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth edge; `tau` (n, 3):
/// τ1, τ2, τ3; `tau4_range` (n, 2): [τ_min, τ_max] of the fourth edge. Every entry must be finite.
/// Returns a dict of arrays of length n: tau_opt (NaN where infeasible), quality, case (int64),
/// degenerate (bool), feasible (bool), fc_lo and fc_hi (ends of R_fc4, ±inf for infinite ends,
/// NaN when empty), q_f, status (int8: 0 solved, 1 infeasible, 2 invalid row, 3 solver failure)
/// and reason (a list of str, empty unless status is 2 or 3; a refused row has NaN answers and
/// case −1). The GIL is released while the rows are solved.
#[pyfunction]
#[pyo3(signature = (alpha, tau, tau4_range, lambda_ = None, margin = None))]
pub(crate) fn fourth_finger_batch<'py>(
    py: Python<'py>,
    alpha: &Bound<'py, PyAny>,
    tau: &Bound<'py, PyAny>,
    tau4_range: &Bound<'py, PyAny>,
    lambda_: Option<&Bound<'py, PyAny>>,
    margin: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let lambda_ = real(py, "lambda_", lambda_, 1.0)?;
    let margin = real(py, "margin", margin, 0.0)?;
    let problems = batch_problems(py, alpha, tau, tau4_range, lambda_, margin)?;
    let solutions = py.detach(move || solve_all(&problems));
    let n = solutions.len();
    let mut tau_opt = Vec::with_capacity(n);
    let mut quality = Vec::with_capacity(n);
    let mut case = Vec::with_capacity(n);
    let mut degenerate = Vec::with_capacity(n);
    let mut feasible = Vec::with_capacity(n);
    let mut fc_lo = Vec::with_capacity(n);
    let mut fc_hi = Vec::with_capacity(n);
    let mut q_f = Vec::with_capacity(n);
    let mut status = Vec::with_capacity(n);
    let mut reason: Vec<String> = Vec::with_capacity(n);
    for r in &solutions {
        match r {
            Ok(s) => {
                tau_opt.push(s.tau_opt.unwrap_or(f64::NAN));
                quality.push(s.quality);
                case.push(i64::from(s.case));
                degenerate.push(s.degenerate);
                feasible.push(s.feasible);
                let [lo, hi] = s.fc_range.unwrap_or([f64::NAN, f64::NAN]);
                fc_lo.push(lo);
                fc_hi.push(hi);
                q_f.push(s.q_f);
                status.push(if s.feasible {
                    STATUS_OK
                } else {
                    STATUS_INFEASIBLE
                });
                reason.push(String::new());
            }
            Err(e) => {
                tau_opt.push(f64::NAN);
                quality.push(f64::NAN);
                case.push(-1);
                degenerate.push(false);
                feasible.push(false);
                fc_lo.push(f64::NAN);
                fc_hi.push(f64::NAN);
                q_f.push(f64::NAN);
                status.push(match e {
                    Error::InvalidInput { .. } => STATUS_INVALID,
                    Error::Solver(_) => STATUS_SOLVER,
                });
                reason.push(e.to_string());
            }
        }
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
    out.set_item("status", PyArray1::from_vec(py, status))?;
    out.set_item("reason", reason)?;
    Ok(out)
}
