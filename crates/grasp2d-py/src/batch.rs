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
use rayon::prelude::*;

/// A shape as Python prints it: `(3,)`, `(5, 4)`.
pub(crate) fn shape_text(shape: &[usize]) -> String {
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
    let mut out = vec_with_capacity(name, shape[0])?;
    if let (true, Ok(flat)) = (array.is_c_contiguous(), readonly.as_slice()) {
        out.extend(flat.chunks_exact(N).map(|row| {
            let mut r = [0.0; N];
            r.copy_from_slice(row);
            r
        }));
        return Ok(out);
    }
    let view = readonly.as_array();
    out.extend((0..shape[0]).map(|i| std::array::from_fn(|j| view[[i, j]])));
    Ok(out)
}

/// An empty Vec with room for `n` items, or `MemoryError` naming the array (issue 8, item 4:
/// n = 10⁷ killed the interpreter). Linux's overcommit accepts most requests it cannot back,
/// so the real guard is to need little: 72 bytes per row of copied input and 59 of output
/// arrays, one chunk of `Solution`s at a time, a reason only for a refused row
/// (`bench/fourth_finger_memory.py`, docs/robustness.md).
pub(crate) fn vec_with_capacity<T>(name: &str, n: usize) -> PyResult<Vec<T>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| {
        pyo3::exceptions::PyMemoryError::new_err(format!(
            "{name}: cannot allocate {n} rows of {} bytes",
            std::mem::size_of::<T>()
        ))
    })?;
    Ok(v)
}

/// Rows solved between two checks for Ctrl-C (`py.check_signals`): about 20 ms of work.
pub(crate) const CHUNK: usize = 4096;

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
) -> PyResult<Rows> {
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
    Ok(Rows {
        alpha,
        tau,
        range,
        lambda,
        margin,
    })
}

/// The validated input of a batch, one problem per row (built when it is solved).
struct Rows {
    alpha: Vec<[f64; 4]>,
    tau: Vec<[f64; 3]>,
    range: Vec<[f64; 2]>,
    lambda: f64,
    margin: f64,
}

impl Rows {
    fn problem(&self, i: usize) -> Problem {
        let (a, t) = (self.alpha[i], self.tau[i]);
        Problem {
            fingers: [0, 1, 2].map(|k| Finger {
                alpha: a[k],
                tau: t[k],
            }),
            alpha4: a[3],
            tau_range: self.range[i],
            lambda: self.lambda,
            margin: self.margin,
        }
    }
}

/// The output arrays, filled row by row; a reason only for the rows refused or failed (a
/// `String` per row cost 24 bytes a row, and one long reason turned numpy's str array into
/// n times its length in UCS-4).
pub(crate) struct Outputs {
    tau_opt: Vec<f64>,
    quality: Vec<f64>,
    case: Vec<i64>,
    degenerate: Vec<bool>,
    feasible: Vec<bool>,
    /// [lo, hi] of R_fc4 per row: the (n, 2) array as it is returned.
    fc_range: Vec<f64>,
    q_f: Vec<f64>,
    status: Vec<i8>,
    reasons: Vec<(i64, String)>,
}

/// One row's answer as the core gives it, dropped once written.
type RowAnswer = Result<Solution, Error>;

impl Outputs {
    pub(crate) fn new(n: usize) -> PyResult<Self> {
        Ok(Outputs {
            tau_opt: vec_with_capacity("tau_opt", n)?,
            quality: vec_with_capacity("quality", n)?,
            case: vec_with_capacity("case", n)?,
            degenerate: vec_with_capacity("degenerate", n)?,
            feasible: vec_with_capacity("feasible", n)?,
            fc_range: vec_with_capacity("fc_range", 2 * n)?,
            q_f: vec_with_capacity("q_f", n)?,
            status: vec_with_capacity("status", n)?,
            reasons: Vec::new(),
        })
    }

    pub(crate) fn push(&mut self, s: &Solution) {
        self.tau_opt.push(s.tau_opt.unwrap_or(f64::NAN));
        self.quality.push(s.quality);
        self.case.push(i64::from(s.case));
        self.degenerate.push(s.degenerate);
        self.feasible.push(s.feasible);
        self.fc_range
            .extend(s.fc_range.unwrap_or([f64::NAN, f64::NAN]));
        self.q_f.push(s.q_f);
        self.status.push(if s.feasible {
            STATUS_OK
        } else {
            STATUS_INFEASIBLE
        });
    }

    /// Row `i`, refused or failed: NaN answers, case −1, its status and reason.
    pub(crate) fn push_error(&mut self, i: usize, e: &Error) {
        self.tau_opt.push(f64::NAN);
        self.quality.push(f64::NAN);
        self.case.push(-1);
        self.degenerate.push(false);
        self.feasible.push(false);
        self.fc_range.extend([f64::NAN, f64::NAN]);
        self.q_f.push(f64::NAN);
        self.status.push(match e {
            Error::Solver(_) => STATUS_SOLVER,
            _ => STATUS_INVALID,
        });
        self.reasons.push((i as i64, e.to_string()));
    }

    /// The dict of arrays `fourth_finger_batch` returns (its docs).
    pub(crate) fn into_dict(self, py: Python<'_>, n: usize) -> PyResult<Bound<'_, PyDict>> {
        let out = self;
        let dict = PyDict::new(py);
        dict.set_item("tau_opt", PyArray1::from_vec(py, out.tau_opt))?;
        dict.set_item("quality", PyArray1::from_vec(py, out.quality))?;
        dict.set_item("case", PyArray1::from_vec(py, out.case))?;
        dict.set_item("degenerate", PyArray1::from_vec(py, out.degenerate))?;
        dict.set_item("feasible", PyArray1::from_vec(py, out.feasible))?;
        dict.set_item(
            "fc_range",
            PyArray1::from_vec(py, out.fc_range).reshape([n, 2])?,
        )?;
        dict.set_item("q_f", PyArray1::from_vec(py, out.q_f))?;
        dict.set_item("status", PyArray1::from_vec(py, out.status))?;
        let (reason_rows, reasons): (Vec<i64>, Vec<String>) = out.reasons.into_iter().unzip();
        dict.set_item("reason_rows", PyArray1::from_vec(py, reason_rows))?;
        dict.set_item("reasons", reasons)?;
        Ok(dict)
    }
}

/// Solve rows `range` over the cores; a row's error is its own answer, not the batch's. At
/// most one chunk of answers is alive at a time (the bounded working set).
fn solve_chunk(rows: &Rows, range: std::ops::Range<usize>) -> Vec<RowAnswer> {
    range
        .into_par_iter()
        .map(|i| {
            let p = rows.problem(i);
            ordered(format!("tau4_range[{i}]"), p.tau_range).and_then(|_| fourth_finger::solve(&p))
        })
        .collect()
}

/// A real-number argument (a Python or numpy int or float, not a bool) as f64, or a
/// `Grasp2dError` naming it (a str, a complex, an int too large for a float).
pub(crate) fn real(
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

/// Solve n fourth-finger problems given as float64 arrays.
///
/// `alpha` (n, 4): α1, α2, α3 of the known fingers and α4 of the fourth edge; `tau` (n, 3):
/// τ1, τ2, τ3; `tau4_range` (n, 2): [τ_min, τ_max] of the fourth edge. Every entry must be finite.
/// Returns a dict of arrays of length n: tau_opt (NaN where infeasible), quality, case (int64),
/// degenerate (bool), feasible (bool), fc_range (n, 2: the ends of R_fc4, ±inf for infinite
/// ends, NaN when empty), q_f, status (int8: 0 solved, 1 infeasible, 2 invalid row, 3 solver
/// failure); and the rows with status 2 or 3, `reason_rows` (int64), with their `reasons` (a
/// list of str; a refused row has NaN answers and case −1). The GIL is released while the rows
/// are solved over the cores, in chunks of [`CHUNK`] rows with a check for Ctrl-C between
/// them; arrays that cannot be allocated raise `MemoryError`.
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
    let rows = batch_problems(py, alpha, tau, tau4_range, lambda_, margin)?;
    let n = rows.alpha.len();
    let mut out = Outputs::new(n)?;
    for start in (0..n).step_by(CHUNK) {
        let chunk = start..(start + CHUNK).min(n);
        let rows_ref = &rows;
        let answers = py.detach(move || solve_chunk(rows_ref, chunk));
        for (i, a) in (start..).zip(&answers) {
            match a {
                Ok(s) => out.push(s),
                Err(e) => out.push_error(i, e),
            }
        }
        // Ctrl-C between chunks (issue 8, item 5): KeyboardInterrupt, no answer.
        py.check_signals()?;
    }
    out.into_dict(py, n)
}
