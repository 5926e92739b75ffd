//! `check_batch`: the exact force-closure decision, Q and `uncertain` of n grasps of k wrenches
//! each, from an (n, k, 3) float64 array, in Rust with the GIL released and the rows spread over
//! the cores (rayon). No JSON, no LP: the core's [`grasp2d::metrics::exact_small::verdict`] per
//! row (for 4 to 32 wrenches the facet nearest the origin, found on a small polytope with
//! filtered predicates, or the whole small hull; the general exact path otherwise; same
//! answers), and the chosen metrics of [`grasp2d::metrics::check::metrics`] (each raw wrench
//! its own frictionless contact, as in a `{"wrenches": …}` document).
//!
//! Without metrics, a C-contiguous array (the usual case) is read in place by the worker
//! threads, each row taken as its wrenches in place; any other layout, metrics, or a block in
//! which some row fails go through chunks copied under the GIL (16 384 wrenches at a time,
//! so that a chunk is still in the cache when decided), after one pass that names the first
//! non-finite entry. Copying the whole array first (the earlier route) cost about a fifth
//! of the time at k = 16 on one core, and it was serial.

use crate::errors::{invalid, to_py_err};
use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::check::{metrics, Metric};
use grasp2d::metrics::closure::MAX_WRENCHES;
use grasp2d::metrics::exact_small::verdict;
use grasp2d::Error;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use std::ops::Range;

/// The (n, k, 3) argument, borrowed read-only, with n and k (rows are copied a chunk at a
/// time, [`Grasps::copy`]).
struct Grasps<'py> {
    array: PyReadonlyArrayDyn<'py, f64>,
    n: usize,
    k: usize,
}

impl<'py> Grasps<'py> {
    fn new(py: Python<'py>, array: &Bound<'py, PyAny>) -> PyResult<Self> {
        let name = "wrenches";
        let array = array
            .cast::<PyArrayDyn<f64>>()
            .map_err(|_| invalid(py, name, "must be a float64 numpy array of shape (n, k, 3)"))?;
        let shape = array.shape().to_vec();
        if shape.len() != 3 || shape[2] != 3 {
            return Err(invalid(
                py,
                name,
                format!("must have shape (n, k, 3), got {shape:?}"),
            ));
        }
        let (n, k) = (shape[0], shape[1]);
        if k == 0 || k > MAX_WRENCHES {
            return Err(invalid(
                py,
                name,
                format!("must have 1 to {MAX_WRENCHES} wrenches per grasp, got {k}"),
            ));
        }
        let array = array
            .try_readonly()
            .map_err(|e| invalid(py, name, e.to_string()))?;
        Ok(Grasps { array, n, k })
    }

    /// The whole array as one slice of n·k·3 numbers when it is C-contiguous (the usual case).
    fn flat(&self) -> Option<&[f64]> {
        match (self.array.is_c_contiguous(), self.array.as_slice()) {
            (true, Ok(flat)) => Some(flat),
            _ => None,
        }
    }

    /// Every entry finite, else the error naming the first one that is not (read a chunk at
    /// a time).
    fn check_finite(&self, py: Python<'_>) -> PyResult<()> {
        let step = (CHUNK_WRENCHES / self.k).max(1);
        let mut block = Vec::new();
        for start in (0..self.n).step_by(step) {
            self.copy(py, start..(start + step).min(self.n), &mut block)?;
        }
        Ok(())
    }

    /// Rows `range` copied into `out` (cleared first) as a flat run of wrenches, every entry
    /// checked finite. C-contiguous input (the usual case) is read as one slice, any other
    /// layout by index.
    fn copy(&self, py: Python<'_>, range: Range<usize>, out: &mut Vec<Wrench>) -> PyResult<()> {
        let k = self.k;
        out.clear();
        out.try_reserve_exact(range.len() * k).map_err(|_| {
            pyo3::exceptions::PyMemoryError::new_err(format!(
                "wrenches: cannot allocate {} grasps",
                range.len()
            ))
        })?;
        match (self.array.is_c_contiguous(), self.array.as_slice()) {
            (true, Ok(flat)) => out.extend(
                flat[range.start * k * 3..range.end * k * 3]
                    .chunks_exact(3)
                    .map(|w| [w[0], w[1], w[2]]),
            ),
            _ => {
                let view = self.array.as_array();
                for i in range.clone() {
                    for j in 0..k {
                        out.push(std::array::from_fn(|c| view[[i, j, c]]));
                    }
                }
            }
        }
        if let Some(at) = out.iter().position(|w| w.iter().any(|x| !x.is_finite())) {
            let w = out[at];
            let c = w.iter().position(|x| !x.is_finite()).unwrap_or(0);
            let at = range.start * k + at;
            return Err(invalid(
                py,
                format!("wrenches[{}, {}, {c}]", at / k, at % k),
                format!("must be finite, got {}", w[c]),
            ));
        }
        Ok(())
    }
}

/// Grasps read in place between two checks for Ctrl-C (a few milliseconds of work).
const BLOCK: usize = 1 << 15;

/// Wrenches copied and decided per chunk: about 16 384 (384 KiB, so that a chunk copied is
/// still in the cache when it is decided, instead of the whole array copied first), at
/// least one grasp. Ctrl-C is checked between chunks (well under a millisecond of work).
const CHUNK_WRENCHES: usize = 1 << 14;

/// A block's verdicts, or the first row that failed.
type BlockAnswer = Result<Vec<(bool, f64, bool)>, (usize, Error)>;

/// One row's verdict (the fast path of [`verdict`] for 4 to 32 wrenches).
fn solve_row(w: &[Wrench]) -> Result<(bool, f64, bool), Error> {
    let v = verdict(w)?;
    Ok((v.force_closure, v.quality, v.uncertain))
}

/// One row read straight from the (C-contiguous) input: its 3k numbers taken as k wrenches
/// in place (no copy) and decided. `Err` for any problem (a non-finite entry is one:
/// [`verdict`] refuses it); the caller then takes the copying path for the block, which
/// names the first problem.
fn solve_flat(row: &[f64]) -> Result<(bool, f64, bool), ()> {
    let (wrenches, rest) = row.as_chunks::<3>();
    if !rest.is_empty() {
        return Err(());
    }
    solve_row(wrenches).map_err(|_| ())
}

/// One row's chosen metrics (each raw wrench its own frictionless contact).
fn row_metrics(w: &[Wrench], selected: &[Metric], task: Option<Wrench>) -> Result<Vec<f64>, Error> {
    let contacts: Vec<Vec<Wrench>> = w.iter().map(|&x| vec![x]).collect();
    Ok(metrics(&contacts, selected, task)?
        .into_iter()
        .map(|(_, v)| v)
        .collect())
}

/// A row's error as the Python exception, naming the row (a task wrench's or a metric's
/// limit is the same for every row: then the argument).
fn row_error(py: Python<'_>, i: usize, e: Error) -> PyErr {
    match e {
        Error::InvalidInput { field, reason }
            if field.starts_with("task_wrench") || field == "metrics" =>
        {
            invalid(py, field, reason)
        }
        Error::InvalidInput { field, reason } => invalid(py, format!("row {i}: {field}"), reason),
        Error::Solver(r) => to_py_err(py, Error::Solver(format!("row {i}: {r}"))),
        Error::Interrupted => to_py_err(py, Error::Interrupted),
    }
}

/// n grasps of k wrenches: a dict of arrays `force_closure` (bool), `quality`, `uncertain`
/// (bool) and one float64 array per metric asked for (`metrics`, names as in `check`;
/// `task_wrench` for "task").
#[pyfunction]
#[pyo3(signature = (wrenches, metrics = None, task_wrench = None))]
pub(crate) fn check_batch<'py>(
    py: Python<'py>,
    wrenches: &Bound<'py, PyAny>,
    metrics: Option<Vec<String>>,
    task_wrench: Option<Vec<f64>>,
) -> PyResult<Bound<'py, PyDict>> {
    let grasps = Grasps::new(py, wrenches)?;
    let (n, k) = (grasps.n, grasps.k);
    let mut selected = Vec::new();
    for (i, name) in metrics.iter().flatten().enumerate() {
        let m = Metric::from_name(name, &format!("metrics[{i}]")).map_err(|e| to_py_err(py, e))?;
        if selected.contains(&m) {
            return Err(invalid(
                py,
                format!("metrics[{i}]"),
                format!("repeats {name:?}"),
            ));
        }
        selected.push(m);
    }
    let task = match task_wrench {
        None => None,
        Some(t) => match <[f64; 3]>::try_from(t.as_slice()) {
            Ok(t) => Some(t),
            Err(_) => {
                return Err(invalid(
                    py,
                    "task_wrench",
                    format!("must have 3 components, got {}", t.len()),
                ))
            }
        },
    };
    if task.is_some() && !selected.contains(&Metric::Task) {
        return Err(invalid(
            py,
            "task_wrench",
            "is only read with metrics=[\"task\"]",
        ));
    }
    let mut fc: Vec<bool> = Vec::with_capacity(n);
    let mut q: Vec<f64> = Vec::with_capacity(n);
    let mut unc: Vec<bool> = Vec::with_capacity(n);
    let mut values: Vec<Vec<f64>> = vec![Vec::with_capacity(n); selected.len()];
    // A non-finite entry anywhere is the error (named by its index), else a row's own; no
    // partial answer. The rows read in place are checked only when a block fails.
    let flat = grasps.flat().filter(|_| selected.is_empty());
    if flat.is_none() {
        grasps.check_finite(py)?;
    }
    let step = (CHUNK_WRENCHES / k).max(1);
    let mut block = Vec::new();
    // Without metrics and with C-contiguous input, the rows are read in place by the
    // threads (no copy of the array under the GIL: at k = 16 the copy was a fifth of the
    // time on one core, and serial); BLOCK grasps between two checks for Ctrl-C.
    let step = if flat.is_some() { BLOCK } else { step };
    for start in (0..n).step_by(step) {
        let end = (start + step).min(n);
        let chosen = &selected;
        let direct = flat.and_then(|flat| {
            let rows = &flat[start * k * 3..end * k * 3];
            py.detach(|| {
                rows.par_chunks(k * 3)
                    .with_min_len(64)
                    .map(solve_flat)
                    .collect::<Result<Vec<_>, ()>>()
            })
            .ok()
        });
        let answers = match direct {
            Some(answers) => answers,
            None => {
                // Copied (any layout), and the problem named.
                if flat.is_some() {
                    grasps.check_finite(py)?;
                }
                grasps.copy(py, start..end, &mut block)?;
                let block = &block;
                let answers: BlockAnswer = py.detach(|| {
                    block
                        .par_chunks(k)
                        .with_min_len(64)
                        .enumerate()
                        .map(|(i, w)| solve_row(w).map_err(|e| (start + i, e)))
                        .collect()
                });
                answers.map_err(|(i, e)| row_error(py, i, e))?
            }
        };
        fc.extend(answers.iter().map(|a| a.0));
        q.extend(answers.iter().map(|a| a.1));
        unc.extend(answers.iter().map(|a| a.2));
        if !chosen.is_empty() {
            let more: Result<Vec<Vec<f64>>, (usize, Error)> = py.detach(|| {
                block
                    .par_chunks(k)
                    .enumerate()
                    .map(|(i, w)| row_metrics(w, chosen, task).map_err(|e| (start + i, e)))
                    .collect()
            });
            for row in more.map_err(|(i, e)| row_error(py, i, e))? {
                for (column, v) in values.iter_mut().zip(row) {
                    column.push(v);
                }
            }
        }
        // Ctrl-C between chunks: KeyboardInterrupt, no answer.
        py.check_signals()?;
    }
    let out = PyDict::new(py);
    out.set_item("force_closure", PyArray1::from_vec(py, fc))?;
    out.set_item("quality", PyArray1::from_vec(py, q))?;
    out.set_item("uncertain", PyArray1::from_vec(py, unc))?;
    for (m, v) in selected.iter().zip(values) {
        out.set_item(m.name(), PyArray1::from_vec(py, v))?;
    }
    Ok(out)
}
