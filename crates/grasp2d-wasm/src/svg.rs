//! SVG files on the page, read by the CLI's own reader: [`grasp2d_svg::outline`] (usvg, the
//! tree resvg renders from, and i_overlay for the fill), so a file dropped on the playground
//! is the object `grasp2d polygon FILE` answers for, vertex for vertex.
//!
//! The answer is the `polygon` form the Python package builds for an SVG file
//! (`read_svg` of `python/grasp2d/io/svg.py`): `{"exterior", "holes", "source"}`, `source`
//! saying what the reading did (units, the transform to the renderer's pixels, the
//! tolerance, the parts and the warnings). A refusal is the CLI's error line for
//! `polygon.file` (or `polygon.tolerance`).

use grasp2d::Error;
use serde_json::json;

use crate::{failure, Failure};

/// The `polygon` form of the SVG document `text`, named `file` (its base name, as the CLI
/// reports it), as JSON text; `tolerance` and `stroke` are the `{"file": …}` options.
///
/// ```
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">
///     <rect width="100" height="100"/><circle cx="50" cy="50" r="20"/></svg>"#;
/// let form = grasp2d_wasm::svg::svg_polygon(svg, "stacked.svg", None, false).unwrap();
/// let v: serde_json::Value = serde_json::from_str(&form).unwrap();
/// assert_eq!(v["source"]["area"], 10000.0);
/// let bad = grasp2d_wasm::svg::svg_polygon("<svg/>", "empty.svg", None, false).unwrap_err();
/// assert!(bad.line.starts_with("grasp2d: error: polygon.file: empty.svg: "));
/// assert_eq!(bad.status, 2);
/// ```
pub fn svg_polygon(
    text: &str,
    file: &str,
    tolerance: Option<f64>,
    stroke: bool,
) -> Result<String, Failure> {
    let options = grasp2d_svg::Options { tolerance, stroke };
    let o = grasp2d_svg::outline(text, &options).map_err(|e| {
        failure(&match e.field {
            Some(field) => Error::invalid(format!("polygon.{field}"), e.reason),
            None => Error::invalid("polygon.file", format!("{file}: {}", e.reason)),
        })
    })?;
    let form = json!({
        "exterior": o.exterior,
        "holes": o.holes,
        "source": {
            "format": "svg",
            "file": file,
            "units": grasp2d_svg::UNITS,
            "viewport_transform": o.viewport_transform,
            "tolerance": o.tolerance,
            "stroke": stroke,
            "parts": o.parts,
            "area": o.area,
            "total_area": o.total_area,
            "warnings": o.warnings,
        },
    });
    Ok(form.to_string())
}

/// The JavaScript export (built for `wasm32` only).
#[cfg(target_arch = "wasm32")]
pub mod wasm {
    use wasm_bindgen::prelude::*;

    /// `svgPolygon(text, fileName, tolerance?, stroke?)`: the `polygon` form's JSON text;
    /// throws the `Error` of [`crate::wasm::run`] for a file the reader refuses.
    #[wasm_bindgen(js_name = svgPolygon)]
    pub fn svg_polygon(
        text: &str,
        file: &str,
        tolerance: Option<f64>,
        stroke: Option<bool>,
    ) -> Result<String, JsValue> {
        super::svg_polygon(text, file, tolerance, stroke.unwrap_or(false))
            .map_err(crate::wasm::js_error)
    }
}
