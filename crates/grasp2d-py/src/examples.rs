//! The papers' data for the demo and the report: paper 000's edge table, object and worked
//! examples, and paper 001's example, as Python dicts and arrays.

use grasp2d::examples::{
    fourth_finger_examples, PAPER_EDGES, PAPER_VERTICES, REGIONS_CONTACTS, REGIONS_EDGES,
    REGIONS_MU, REGIONS_TABLE,
};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The data of the demo: the edge table and object of paper 000 and its five worked examples
/// with the values the paper prints (as docs/conventions.md confirms them).
///
/// Returns a dict with keys `edges` (list of dicts label/alpha/tau_min/tau_max), `vertices`
/// (list of [x, y]; edge i runs from vertex i to i + 1; centre of mass at the origin) and
/// `examples` (list of dicts: name, finger_edges, tau, fourth_edge, case, degenerate,
/// fc_range with None for an infinite end, tau_opt, quality, q_f, internal_bound as
/// (label, value)); and `regions_example`, paper 001's example (mu, contacts with theta,
/// theta_r, theta_l, tau_min, tau_max, tau_t; their edges; the printed 12-row table).
#[pyfunction]
pub(crate) fn paper_examples(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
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

/// The papers' object as an (8, 2) float64 array (edge i from vertex i to i + 1, clockwise).
#[pyfunction]
pub(crate) fn paper_object(py: Python<'_>) -> PyResult<Bound<'_, PyArray2<f64>>> {
    let flat: Vec<f64> = PAPER_VERTICES.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([PAPER_VERTICES.len(), 2])
}
