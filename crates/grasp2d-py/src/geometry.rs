//! The polygon geometry of the core (`grasp2d::Polygon`) for Python: the figures of
//! `grasp2d.plot` draw the object with the core's inward normals, edge torques and centre
//! of mass instead of a numpy copy of them. A polygon may have holes (docs/conventions.md,
//! "Holes"): its edges are numbered exterior first, then hole by hole, each with its `ring`.

use grasp2d::{Edge, Polygon};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The core's polygon of `vertices` ((n, 2) float64, the exterior) and `holes` (a sequence of
/// (m, 2) float64 arrays, or None), validated as the documents' polygons are: the core's
/// errors name `polygon[i]` and `polygon.holes[k]`; an argument that is not an array of the
/// right shape names `holes[k]`.
pub(crate) fn read_polygon(
    py: Python<'_>,
    vertices: &Bound<'_, PyAny>,
    holes: Option<&Bound<'_, PyAny>>,
    center_of_mass: Option<[f64; 2]>,
    name: &str,
) -> PyResult<Polygon> {
    let vertices = crate::batch::rows::<2>(py, name, vertices)?;
    let mut rings = Vec::new();
    if let Some(holes) = holes {
        let items = holes.try_iter().map_err(|_| {
            crate::errors::invalid(
                py,
                "holes",
                "must be a sequence of float64 numpy arrays of shape (m, 2)",
            )
        })?;
        for (k, h) in items.enumerate() {
            rings.push(crate::batch::rows::<2>(py, &format!("holes[{k}]"), &h?)?);
        }
    }
    Polygon::with_holes(vertices, rings, center_of_mass)
        .map_err(|e| crate::errors::to_py_err(py, e))
}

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
/// edge i runs from vertex i to vertex i + 1) with its `holes` (a sequence of (m, 2) float64
/// rings, any orientation; default none) about `center_of_mass` (default: the centroid of
/// the region), validated as the documents' polygons are.
///
/// Returns a dict of numpy arrays, row i for edge i, the exterior's edges first and then
/// each hole's in turn: `starts`, `ends` (N, 2), `length`, `alpha` (direction of the
/// inward normal, into the material, in [0, 2π)), `tau_start`, `tau_end` (torque of the unit
/// inward force at each end, about the centre of mass), `normal` (N, 2: the unit inward
/// normal (cos α, sin α)), `ring` (N, int64: 0 the exterior, k + 1 hole k); and
/// `center_of_mass` (2,), `area` and `counter_clockwise` (bool, the exterior's).
#[pyfunction]
#[pyo3(signature = (vertices, center_of_mass = None, holes = None))]
pub fn polygon_edges<'py>(
    py: Python<'py>,
    vertices: &Bound<'py, PyAny>,
    center_of_mass: Option<[f64; 2]>,
    holes: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let polygon = read_polygon(py, vertices, holes, center_of_mass, "vertices")?;
    edges_dict(py, &polygon)
}

/// The dict of [`polygon_edges`] for `polygon`.
pub(crate) fn edges_dict<'py>(py: Python<'py>, polygon: &Polygon) -> PyResult<Bound<'py, PyDict>> {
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
    out.set_item(
        "ring",
        PyArray1::from_vec(py, edges.iter().map(|e| e.ring as i64).collect()),
    )?;
    out.set_item("area", polygon.area())?;
    out.set_item("counter_clockwise", polygon.is_counter_clockwise())?;
    Ok(out)
}
