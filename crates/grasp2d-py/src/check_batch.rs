//! `check_batch`: the exact force-closure decision, Q and `uncertain` of n grasps of k wrenches
//! each, from an (n, k, 3) float64 array, in Rust with the GIL released and the rows spread over
//! the cores (rayon). No JSON, no LP: the core's [`grasp2d::metrics::exact::decide`] per row,
//! and the chosen metrics of [`grasp2d::metrics::check::metrics`] (each raw wrench its own
//! frictionless contact, as in a `{"wrenches": …}` document).

use crate::errors::{invalid, to_py_err};
use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::check::{metrics, Metric};
use grasp2d::metrics::closure::MAX_WRENCHES;
use grasp2d::metrics::exact::decide;
use grasp2d::Error;
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

/// The (n, k, 3) argument as n rows of k wrenches, every entry checked finite.
fn grasps(py: Python<'_>, array: &Bound<'_, PyAny>) -> PyResult<Vec<Vec<Wrench>>> {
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
    let readonly = array
        .try_readonly()
        .map_err(|e| invalid(py, name, e.to_string()))?;
    let view = readonly.as_array();
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut row = Vec::with_capacity(k);
        for j in 0..k {
            let w: Wrench = std::array::from_fn(|c| view[[i, j, c]]);
            if let Some(c) = w.iter().position(|x| !x.is_finite()) {
                return Err(invalid(
                    py,
                    format!("{name}[{i}, {j}, {c}]"),
                    format!("must be finite, got {}", w[c]),
                ));
            }
            row.push(w);
        }
        out.push(row);
    }
    Ok(out)
}

/// One row's answers: force closure, Q, uncertain, the metrics' values.
type RowAnswer = (bool, f64, bool, Vec<f64>);

fn solve_row(w: &[Wrench], selected: &[Metric], task: Option<Wrench>) -> Result<RowAnswer, Error> {
    let d = decide(w)?;
    let values = if selected.is_empty() {
        Vec::new()
    } else {
        let contacts: Vec<Vec<Wrench>> = w.iter().map(|&x| vec![x]).collect();
        metrics(&contacts, selected, task)?
            .into_iter()
            .map(|(_, v)| v)
            .collect()
    };
    Ok((d.force_closure, d.quality, d.uncertain, values))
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
    let rows = grasps(py, wrenches)?;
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
    let chosen = selected.clone();
    let answers: Result<Vec<RowAnswer>, (usize, Error)> = py.detach(move || {
        rows.par_iter()
            .enumerate()
            .map(|(i, w)| solve_row(w, &chosen, task).map_err(|e| (i, e)))
            .collect()
    });
    let answers = answers.map_err(|(i, e)| match e {
        // A task wrench or a metric's limit is the same for every row: name the argument.
        Error::InvalidInput { field, reason }
            if field.starts_with("task_wrench") || field == "metrics" =>
        {
            invalid(py, field, reason)
        }
        Error::InvalidInput { field, reason } => invalid(py, format!("row {i}: {field}"), reason),
        Error::Solver(r) => to_py_err(py, Error::Solver(format!("row {i}: {r}"))),
        Error::Interrupted => to_py_err(py, Error::Interrupted),
    })?;
    let out = PyDict::new(py);
    let fc: Vec<bool> = answers.iter().map(|a| a.0).collect();
    let q: Vec<f64> = answers.iter().map(|a| a.1).collect();
    let unc: Vec<bool> = answers.iter().map(|a| a.2).collect();
    out.set_item("force_closure", PyArray1::from_vec(py, fc))?;
    out.set_item("quality", PyArray1::from_vec(py, q))?;
    out.set_item("uncertain", PyArray1::from_vec(py, unc))?;
    for (j, m) in selected.iter().enumerate() {
        let v: Vec<f64> = answers.iter().map(|a| a.3[j]).collect();
        out.set_item(m.name(), PyArray1::from_vec(py, v))?;
    }
    Ok(out)
}
