//! The polygon geometry of the core (`grasp2d::Polygon`) for Python: the figures of
//! `grasp2d.plot` draw the object with the core's inward normals, edge torques and centre
//! of mass instead of a numpy copy of them.

use grasp2d::{Edge, Polygon};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// An (n, 2) float64 array of the points `f(edge)`.
fn points<'py>(
    py: Python<'py>,
    edges: &[Edge],
    f: impl Fn(&Edge) -> [f64; 2],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = edges.iter().flat_map(&f).collect();
    PyArray1::from_vec(py, flat).reshape([edges.len(), 2])
}

/// An (n,) float64 array of `f(edge)`.
fn values<'py>(
    py: Python<'py>,
    edges: &[Edge],
    f: impl Fn(&Edge) -> f64,
) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, edges.iter().map(f).collect())
}

/// The edges of the polygon `vertices` ((n, 2) float64, clockwise or counter-clockwise;
/// edge i runs from vertex i to vertex i + 1) about `center_of_mass` (default: the area
/// centroid), validated as the documents' polygons are.
///
/// Returns a dict of numpy arrays, row i for edge i: `starts`, `ends` (n, 2), `length`,
/// `alpha` (direction of the inward normal, in [0, 2π)), `tau_start`, `tau_end` (torque of
/// the unit inward force at each end, about the centre of mass), `normal` (n, 2: the unit
/// inward normal (cos α, sin α)); and `center_of_mass` (2,) and `counter_clockwise` (bool).
#[pyfunction]
#[pyo3(signature = (vertices, center_of_mass = None))]
pub fn polygon_edges<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    center_of_mass: Option<[f64; 2]>,
) -> PyResult<Bound<'py, PyDict>> {
    let vertices = crate::batch::rows::<2>(py, "vertices", vertices)?;
    let polygon =
        Polygon::new(vertices, center_of_mass).map_err(|e| crate::errors::to_py_err(py, e))?;
    let edges = polygon.edges();
    let out = PyDict::new(py);
    out.set_item("starts", points(py, &edges, |e| e.start)?)?;
    out.set_item("ends", points(py, &edges, |e| e.end)?)?;
    out.set_item("length", values(py, &edges, |e| e.length))?;
    out.set_item("alpha", values(py, &edges, |e| e.alpha))?;
    out.set_item("tau_start", values(py, &edges, |e| e.tau_start))?;
    out.set_item("tau_end", values(py, &edges, |e| e.tau_end))?;
    out.set_item(
        "normal",
        points(py, &edges, |e| [e.alpha.cos(), e.alpha.sin()])?,
    )?;
    out.set_item(
        "center_of_mass",
        PyArray1::from_vec(py, polygon.center_of_mass().to_vec()),
    )?;
    out.set_item("counter_clockwise", polygon.is_counter_clockwise())?;
    Ok(out)
}
