//! The SVG importer (crates/grasp2d-svg) for `grasp2d.io`: the drawing's filled
//! area as the renderer draws it, with what the reading left out.

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The filled area of the SVG document `text` (see crates/grasp2d-svg): a dict with
/// `exterior` (a list of [x, y]), `holes` (a list of rings), `units` (what the coordinates
/// are), `viewport_transform` ([a, b, c,
/// d, e, f]: user units to the renderer's pixels), `tolerance`, `parts`, `area`,
/// `total_area`, `others` (the other parts, `(exterior, holes)` each) and `warnings` (a list
/// of sentences). A refusal raises `Grasp2dError` whose
/// `field` is `"tolerance"` when the tolerance is at fault, else empty.
#[pyfunction]
#[pyo3(signature = (text, tolerance = None, stroke = false))]
pub fn svg_outline<'py>(
    py: Python<'py>,
    text: &str,
    tolerance: Option<f64>,
    stroke: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let options = grasp2d_svg::Options { tolerance, stroke };
    let o = py
        .detach(|| grasp2d_svg::outline(text, &options))
        .map_err(|e| crate::errors::invalid(py, e.field.unwrap_or(""), e.reason))?;
    let out = PyDict::new(py);
    out.set_item("exterior", o.exterior)?;
    out.set_item("holes", o.holes)?;
    out.set_item("units", grasp2d_svg::UNITS)?;
    out.set_item("viewport_transform", o.viewport_transform)?;
    out.set_item("tolerance", o.tolerance)?;
    out.set_item("parts", o.parts)?;
    out.set_item("area", o.area)?;
    out.set_item("total_area", o.total_area)?;
    out.set_item("others", o.others)?;
    out.set_item("warnings", o.warnings)?;
    Ok(out)
}
