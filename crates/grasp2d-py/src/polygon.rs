//! The core's polygon as a Python type, `grasp2d._core.Polygon` (issue 25, item 4): its area,
//! centre of mass and orientation, where points lie (inside, on the boundary, outside:
//! `grasp2d::geometry::ring::locate_in`, exact), its simplification (the documents'
//! `"simplify"`: `grasp2d::geometry::outline::clean` on every ring) and its edges, so the
//! Python package does no polygon geometry of its own. `signed_area` is the shoelace of a
//! bare ring (a traced contour that need not be a valid polygon).

use crate::errors::to_py_err;
use grasp2d::geometry::outline::clean;
use grasp2d::geometry::ring::{self, Location};
use grasp2d::{Point, Polygon as CorePolygon};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A polygon with holes, validated as the documents' polygons are (at least three vertices,
/// simple rings, no repeated vertex, no collinear one, holes strictly inside the exterior and
/// apart; errors name `polygon[i]`, `polygon.holes[k]`). Immutable.
#[pyclass(module = "grasp2d._core", name = "Polygon", frozen)]
pub struct Polygon {
    polygon: CorePolygon,
    /// The centre of mass given, kept by `simplify` (else the region's centroid, recomputed).
    given_center: Option<Point>,
}

/// An (n, 2) float64 array of `points`.
fn array2<'py>(py: Python<'py>, points: &[Point]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = points.iter().flatten().copied().collect();
    PyArray1::from_vec(py, flat).reshape([points.len(), 2])
}

#[pymethods]
impl Polygon {
    /// The polygon of `exterior` ((n, 2) float64) and `holes` (a sequence of (m, 2) float64
    /// arrays), about `center_of_mass` (default the region's centroid).
    #[new]
    #[pyo3(signature = (exterior, holes = None, center_of_mass = None))]
    fn new(
        py: Python<'_>,
        exterior: &Bound<'_, PyAny>,
        holes: Option<&Bound<'_, PyAny>>,
        center_of_mass: Option<[f64; 2]>,
    ) -> PyResult<Self> {
        let polygon =
            crate::geometry::read_polygon(py, exterior, holes, center_of_mass, "exterior")?;
        Ok(Polygon {
            polygon,
            given_center: center_of_mass,
        })
    }

    /// The polygon of a `polygon` document (`{"polygon": …, "center_of_mass"?, "simplify"?}`,
    /// every polygon form: vertices, WKT, GeoJSON, `{"exterior", "holes"}`), read and cleaned
    /// exactly as `grasp2d polygon` reads it (the same errors), without its answer: given as
    /// plain Python values (as `solve` takes them) or as the JSON text. `NotImplemented` for
    /// other values (numpy scalars, shapely objects, `{"file": …}`): pass the text of
    /// `grasp2d._document.dumps` instead.
    #[staticmethod]
    fn from_document<'py>(
        py: Python<'py>,
        document: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let value = if let Ok(text) = document.cast::<pyo3::types::PyString>() {
            let text = text.to_str()?;
            if text.len() > grasp2d_json::MAX_DOCUMENT_BYTES {
                return Err(crate::errors::invalid(
                    py,
                    "document",
                    format!(
                        "is {} bytes, above the limit of {} bytes",
                        text.len(),
                        grasp2d_json::MAX_DOCUMENT_BYTES
                    ),
                ));
            }
            grasp2d_json::parse::document(text).map_err(|e| to_py_err(py, e))?
        } else {
            match crate::values::read(document)? {
                Some(v) => v,
                None => return Ok(py.NotImplemented().into_bound(py)),
            }
        };
        let given_center = value
            .get("center_of_mass")
            .and_then(|c| Some([c.get(0)?.as_f64()?, c.get(1)?.as_f64()?]));
        let outline = py
            .detach(|| grasp2d_json::polygon::read_document(&value))
            .map_err(|e| to_py_err(py, e))?;
        Ok(Bound::new(
            py,
            Polygon {
                polygon: outline.polygon,
                given_center,
            },
        )?
        .into_any())
    }

    /// The metric factor λ = 1/r_max of the documents' `"lambda": "auto"` (r_max the largest
    /// distance from the centre of mass to a vertex), None when outside λ's range.
    #[getter]
    fn auto_lambda(&self) -> Option<f64> {
        grasp2d::geometry::units::auto_lambda(&self.polygon).ok()
    }

    /// The exterior's vertices, (n, 2), in the order given.
    #[getter]
    fn exterior<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array2(py, self.polygon.vertices())
    }

    /// The holes' vertices, a list of (m, 2) arrays.
    #[getter]
    fn holes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let rings = self
            .polygon
            .holes()
            .iter()
            .map(|h| array2(py, h))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, rings)
    }

    /// The area of the region (the exterior's minus the holes').
    #[getter]
    fn area(&self) -> f64 {
        self.polygon.area()
    }

    /// The centre of mass, (2,).
    #[getter]
    fn center_of_mass<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.polygon.center_of_mass().to_vec())
    }

    /// Whether the exterior runs counter-clockwise.
    #[getter]
    fn counter_clockwise(&self) -> bool {
        self.polygon.is_counter_clockwise()
    }

    /// Where each of `points` ((m, 2) float64) lies, decided exactly: an (m,) int8 array of 1
    /// (inside the region), 0 (on the boundary of the exterior or of a hole) and -1 (outside,
    /// or inside a hole). The GIL is released while the core works.
    fn locate<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<i8>>> {
        let points = crate::batch::rows::<2>(py, "points", points)?;
        for (i, p) in points.iter().enumerate() {
            if let Some(j) = p.iter().position(|x| !x.is_finite()) {
                return Err(crate::errors::invalid(
                    py,
                    format!("points[{i}, {j}]"),
                    format!("must be finite, got {}", p[j]),
                ));
            }
        }
        let found: grasp2d::Result<Vec<i8>> = py.detach(|| {
            points
                .iter()
                .map(|&p| {
                    ring::locate_in(&self.polygon, p).map(|at| match at {
                        Location::Inside => 1,
                        Location::Boundary => 0,
                        Location::Outside => -1,
                    })
                })
                .collect()
        });
        Ok(PyArray1::from_vec(py, found.map_err(|e| to_py_err(py, e))?))
    }

    /// Whether each of `points` ((m, 2) float64) is strictly inside the region (not on its
    /// boundary, not in a hole): an (m,) bool array, `locate(points) == 1`.
    fn contains<'py>(
        &self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<bool>>> {
        let at = self.locate(py, points)?;
        let inside: Vec<bool> = at.readonly().as_array().iter().map(|&a| a == 1).collect();
        Ok(PyArray1::from_vec(py, inside))
    }

    /// The polygon simplified as a document's `"simplify": tolerance` simplifies it: on each
    /// ring, closing repeats dropped, collinear vertices merged and Douglas-Peucker within
    /// `tolerance`; the result validated again (an error when the rings come to cross). The
    /// centre of mass given is kept, else the new region's centroid.
    fn simplify(&self, py: Python<'_>, tolerance: f64) -> PyResult<Self> {
        let ext = clean(self.polygon.vertices(), Some(tolerance)).map_err(|e| to_py_err(py, e))?;
        let holes = self
            .polygon
            .holes()
            .iter()
            .map(|h| clean(h, Some(tolerance)).map(|c| c.vertices))
            .collect::<grasp2d::Result<Vec<_>>>()
            .map_err(|e| to_py_err(py, e))?;
        let polygon = CorePolygon::with_holes(ext.vertices, holes, self.given_center)
            .map_err(|e| to_py_err(py, e))?;
        Ok(Polygon {
            polygon,
            given_center: self.given_center,
        })
    }

    /// The core's edges, as `polygon_edges` gives them (a dict of arrays).
    fn edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        crate::geometry::edges_dict(py, &self.polygon)
    }

    fn __repr__(&self) -> String {
        format!(
            "Polygon({} vertices, {} holes, area {})",
            self.polygon.vertices().len(),
            self.polygon.holes().len(),
            self.polygon.area()
        )
    }
}

/// The signed area of the ring `ring` ((n, 2) float64; positive counter-clockwise, 0 for fewer
/// than three points; a closing repeat changes nothing), by the core's shoelace
/// (`grasp2d::geometry::ring::signed_area`). The ring need not be a valid polygon.
#[pyfunction]
pub fn signed_area(py: Python<'_>, ring: &Bound<'_, PyAny>) -> PyResult<f64> {
    let ring = crate::batch::rows::<2>(py, "ring", ring)?;
    ring::signed_area(&ring).map_err(|e| to_py_err(py, e))
}
