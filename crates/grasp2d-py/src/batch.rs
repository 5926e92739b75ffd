//! Many fourth-finger problems from numpy arrays, validated with the argument and row in every
//! error, solved in Rust with the GIL released. A row the core refuses (an edge too short for
//! the margin, an unordered range) or fails on gets a per-row status and reason; only arguments
//! that are not arrays of finite numbers of the right shape abort the batch.

use crate::errors::{invalid, to_py_err};
use grasp2d::error::{non_negative, ordered};
use grasp2d::fourth_finger::{self, Finger, Problem, Solution};
use grasp2d::geometry::wrench::check_lambda;
use grasp2d::Error;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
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

/// A 2-D float64 array argument of shape (n, `N`), borrowed read-only; its rows are copied
/// when asked for, a chunk at a time (so a batch never holds a second copy of its input).
pub(crate) struct Table<'py, const N: usize> {
    name: String,
    array: PyReadonlyArrayDyn<'py, f64>,
    /// The rows.
    pub(crate) n: usize,
}

impl<'py, const N: usize> Table<'py, N> {
    /// The argument checked to be a float64 array of shape (n, `N`).
    pub(crate) fn new(py: Python<'py>, name: &str, array: &Bound<'py, PyAny>) -> PyResult<Self> {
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
        let array = array
            .try_readonly()
            .map_err(|e| invalid(py, name, e.to_string()))?;
        Ok(Table {
            name: name.to_string(),
            array,
            n: shape[0],
        })
    }

    /// Rows `range`, copied. C-contiguous input (the usual case) is read as one slice; any
    /// other layout (strided, Fortran order) by index.
    pub(crate) fn rows(&self, range: std::ops::Range<usize>) -> PyResult<Vec<[f64; N]>> {
        let mut out = vec_with_capacity(&self.name, range.len())?;
        if let (true, Ok(flat)) = (self.array.is_c_contiguous(), self.array.as_slice()) {
            out.extend(
                flat[range.start * N..range.end * N]
                    .chunks_exact(N)
                    .map(|row| {
                        let mut r = [0.0; N];
                        r.copy_from_slice(row);
                        r
                    }),
            );
            return Ok(out);
        }
        let view = self.array.as_array();
        out.extend(range.map(|i| std::array::from_fn(|j| view[[i, j]])));
        Ok(out)
    }

    /// Every entry finite, else the error naming the first one that is not (read a chunk
    /// at a time).
    fn check_finite(&self, py: Python<'_>) -> PyResult<()> {
        for start in (0..self.n).step_by(CHUNK) {
            let rows = self.rows(start..(start + CHUNK).min(self.n))?;
            for (i, row) in (start..).zip(&rows) {
                if let Some(j) = row.iter().position(|v| !v.is_finite()) {
                    return Err(invalid(
                        py,
                        format!("{}[{i}, {j}]", self.name),
                        format!("must be finite, got {}", row[j]),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// A 2-D float64 array argument of shape (n, `N`), copied into rows.
pub(crate) fn rows<const N: usize>(
    py: Python<'_>,
    name: &str,
    array: &Bound<'_, PyAny>,
) -> PyResult<Vec<[f64; N]>> {
    let table = Table::<N>::new(py, name, array)?;
    table.rows(0..table.n)
}

/// An empty Vec with room for `n` items, or `MemoryError` naming the array (issue 8, item 4:
/// n = 10⁷ killed the interpreter). Linux's overcommit accepts most requests it cannot back,
/// so the real guard is to need little: 59 bytes of output arrays per row, one chunk of input
/// rows and `Solution`s at a time, a reason only for a refused row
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

/// The arguments of a batch, validated (everything that names an argument and row).
struct Batch<'py> {
    alpha: Table<'py, 4>,
    tau: Table<'py, 3>,
    range: Table<'py, 2>,
    lambda: f64,
    margin: f64,
}

impl<'py> Batch<'py> {
    fn new(
        py: Python<'py>,
        alpha: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
        tau4_range: &Bound<'py, PyAny>,
        lambda: f64,
        margin: f64,
    ) -> PyResult<Self> {
        let alpha = Table::<4>::new(py, "alpha", alpha)?;
        let tau = Table::<3>::new(py, "tau", tau)?;
        let range = Table::<2>::new(py, "tau4_range", tau4_range)?;
        if tau.n != alpha.n || range.n != alpha.n {
            return Err(invalid(
                py,
                "tau",
                format!(
                    "alpha, tau and tau4_range must have the same number of rows, got {}, {} and {}",
                    alpha.n, tau.n, range.n
                ),
            ));
        }
        // The core's own rules, under the Python names (per row: `row_status`).
        if let Err(Error::InvalidInput { reason, .. }) = check_lambda(lambda) {
            return Err(invalid(py, "lambda_", reason));
        }
        non_negative("margin", margin).map_err(|e| to_py_err(py, e))?;
        Ok(Batch {
            alpha,
            tau,
            range,
            lambda,
            margin,
        })
    }

    /// Every entry finite (after the outputs are allocated: a broadcast array of 2⁴⁰ rows
    /// is a `MemoryError`, not hours of reading).
    fn check_finite(&self, py: Python<'_>) -> PyResult<()> {
        self.alpha.check_finite(py)?;
        self.tau.check_finite(py)?;
        self.range.check_finite(py)
    }

    /// Rows `range` copied for solving.
    fn chunk(&self, range: std::ops::Range<usize>) -> PyResult<Rows> {
        Ok(Rows {
            start: range.start,
            alpha: self.alpha.rows(range.clone())?,
            tau: self.tau.rows(range.clone())?,
            range: self.range.rows(range)?,
            lambda: self.lambda,
            margin: self.margin,
        })
    }
}

/// One chunk of a batch, one problem per row (built when it is solved).
struct Rows {
    /// The batch row of the first.
    start: usize,
    alpha: Vec<[f64; 4]>,
    tau: Vec<[f64; 3]>,
    range: Vec<[f64; 2]>,
    lambda: f64,
    margin: f64,
}

impl Rows {
    /// The problem of chunk row `i`.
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

/// Solve a chunk's rows over the cores; a row's error is its own answer, not the batch's. At
/// most one chunk of input rows and answers is alive at a time (the bounded working set).
fn solve_chunk(rows: &Rows) -> Vec<RowAnswer> {
    (0..rows.alpha.len())
        .into_par_iter()
        .map(|i| {
            let p = rows.problem(i);
            let row = rows.start + i;
            ordered(format!("tau4_range[{row}]"), p.tau_range)
                .and_then(|_| fourth_finger::solve_brief(&p))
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
    let batch = Batch::new(py, alpha, tau, tau4_range, lambda_, margin)?;
    let n = batch.alpha.n;
    let mut out = Outputs::new(n)?;
    batch.check_finite(py)?;
    for start in (0..n).step_by(CHUNK) {
        let rows = batch.chunk(start..(start + CHUNK).min(n))?;
        let answers = py.detach(|| solve_chunk(&rows));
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
