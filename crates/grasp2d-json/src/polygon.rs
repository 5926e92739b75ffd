//! `grasp2d polygon`: import and clean a polygon only, and say what became of it.
//!
//! Document: `{"polygon": …, "center_of_mass"?: [x, y], "simplify"?: tol}` (`polygon` in any
//! form of [`crate::outline`]). Answer: `{"polygon": the cleaned vertices, "holes": the cleaned
//! hole rings (each in the order given),
//! "center_of_mass", "area", "r_max" (the largest distance from the centre of mass to a vertex),
//! "lambda" (1/r_max, the λ every polygon-form document uses by default, [`crate::units`];
//! null when it falls outside λ's range), "counter_clockwise", "input_vertices": n,
//! "vertex_map": [for each input vertex, the polygon vertex it became, or null when merged or
//! simplified away], "holes_vertex_map": [the same for each hole's input vertices],
//! "source" (the polygon's, when given: what a file importer reported), "edges":
//! [{"index", "ring" (0 the exterior, k + 1 hole k), "from", "to", "length", "normal" (inward,
//! unit: into the material), "alpha" (its direction), "from_vertices" (the input vertices of
//! its ring along the edge, both ends included)}]}`. The edge indices are the ones every other
//! polygon-form document uses: the exterior's, then each hole's (docs/conventions.md, "Holes").

use crate::fields::{object, only_keys};
use crate::outline::{read, Outline, POLYGON_KEYS};
use grasp2d::error::Result;
use grasp2d::geometry::units::{auto_lambda, max_radius};
use serde_json::{json, Value};

/// The cleaned polygon of one `polygon` document, as [`solve_document`] reads it (for the
/// Python bindings' `Polygon.from_document`, which needs the polygon, not the answer).
pub fn read_document(doc: &Value) -> Result<Outline> {
    let map = object(doc, "")?;
    only_keys(map, POLYGON_KEYS, "")?;
    read(map, "")
}

/// Solve one `polygon` document.
pub fn solve_document(doc: &Value) -> Result<Value> {
    let outline = read_document(doc)?;
    let poly = &outline.polygon;
    let mut inputs = outline.cleaned.edge_inputs();
    for h in &outline.holes {
        inputs.extend(h.edge_inputs());
    }
    let edges: Vec<Value> = poly
        .edges()
        .iter()
        .zip(inputs)
        .map(|(e, from)| {
            json!({
                "index": e.index,
                "ring": e.ring,
                "from": e.start,
                "to": e.end,
                "length": e.length,
                "normal": [e.alpha.cos(), e.alpha.sin()],
                "alpha": e.alpha,
                "from_vertices": from,
            })
        })
        .collect();
    let mut answer = json!({
        "polygon": poly.vertices(),
        "holes": poly.holes(),
        "center_of_mass": poly.center_of_mass(),
        "area": poly.area(),
        "r_max": max_radius(poly),
        "lambda": auto_lambda(poly).ok(),
        "counter_clockwise": poly.is_counter_clockwise(),
        "input_vertices": outline.cleaned.input_len,
        "vertex_map": outline.cleaned.vertex_map(),
        "holes_vertex_map": outline.holes.iter().map(|h| h.vertex_map()).collect::<Vec<_>>(),
        "edges": edges,
    });
    if let (Some(src), Some(map)) = (&outline.source, answer.as_object_mut()) {
        map.insert("source".to_string(), src.clone());
    }
    Ok(answer)
}

#[cfg(test)]
mod tests {
    use crate::run;
    use serde_json::{json, Value};

    fn polygon(doc: Value) -> Value {
        serde_json::from_str(&run("polygon", &doc.to_string()).unwrap()).unwrap()
    }

    fn err(doc: Value) -> String {
        run("polygon", &doc.to_string()).unwrap_err().to_string()
    }

    #[test]
    fn every_form_gives_the_same_polygon() {
        let ring = json!([[0, 0], [4, 0], [4, 3], [2, 3], [0, 3], [0, 0]]);
        let forms = [
            ring.clone(),
            json!("POLYGON ((0 0, 4 0, 4 3, 2 3, 0 3, 0 0))"),
            json!("MULTIPOLYGON (((0 0, 4 0, 4 3, 2 3, 0 3, 0 0)))"),
            json!({"type": "Polygon", "coordinates": [ring]}),
            json!({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}}),
            json!({"exterior": ring, "holes": []}),
        ];
        let first = polygon(json!({"polygon": forms[0]}));
        assert_eq!(
            first["polygon"],
            json!([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [0.0, 3.0]])
        );
        assert_eq!(first["vertex_map"], json!([0, 1, 2, null, 3, 0]));
        assert_eq!(first["edges"][2]["from_vertices"], json!([2, 3, 4]));
        let n = &first["edges"][0]["normal"];
        assert!(n[0].as_f64().unwrap().abs() < 1e-15 && n[1] == 1.0, "{n}");
        assert_eq!(first["area"], 12.0);
        assert_eq!(first["center_of_mass"], json!([2.0, 1.5]));
        for f in &forms[1..] {
            assert_eq!(polygon(json!({"polygon": f})), first, "{f}");
        }
    }

    #[test]
    fn holes_and_bad_forms_are_named() {
        // A hole crossing the exterior, in every form: named polygon.holes[0].
        let ring = json!([[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]);
        let bad = json!([[3, 1], [5, 1], [5, 2], [3, 1]]);
        for f in [
            json!("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (3 1, 5 1, 5 2, 3 1))"),
            json!({"exterior": ring, "holes": [bad]}),
            json!({"type": "Polygon", "coordinates": [ring, bad]}),
        ] {
            let e = err(json!({ "polygon": f }));
            assert!(
                e.starts_with("polygon.holes[0]: crosses or touches the exterior"),
                "{e}"
            );
        }
        // Repeats in holes are dropped as in the exterior.
        let v = polygon(
            json!({"polygon": {"exterior": ring, "holes": [[[3, 3], [3.5, 3], [3.5, 3], [3, 3.5]]]}}),
        );
        assert_eq!(v["holes_vertex_map"], json!([[0, 1, 1, 2]]));
        let e = err(
            json!({"polygon": {"exterior": ring, "holes": [[[1, 1], [2, 1], [1.5, 1.5], [2, 1], [1, 2]]]}}),
        );
        assert!(
            e.starts_with("polygon.holes[0][3]: repeats vertex 1"),
            "{e}"
        );
        let e = err(json!({"polygon": {"exterior": ring, "holes": [[[1, 1], [2, "x"], [1, 2]]]}}));
        assert!(
            e.starts_with("polygon.holes[0][1][1]: must be a number"),
            "{e}"
        );
        let e = err(json!({"polygon": {"exterior": ring, "holes": 3}}));
        assert!(
            e.starts_with("polygon.holes: must be an array of rings"),
            "{e}"
        );
        assert!(err(json!({"polygon": "POLYGON ((0 0, 1 0"}))
            .starts_with("polygon: is a string but not valid WKT"));
        let deep = format!(
            "{}{}",
            "GEOMETRYCOLLECTION (".repeat(100_000),
            ")".repeat(100_000)
        );
        assert!(err(json!({"polygon": deep})).starts_with("polygon: is WKT nested more than 8"));
        assert!(err(json!({"polygon": "GEOMETRYCOLLECTION (POINT (0 0))"}))
            .starts_with("polygon: is a WKT GEOMETRYCOLLECTION"));
        assert!(err(json!({"polygon": "LINESTRING (0 0, 1 0, 0 1)"}))
            .starts_with("polygon: is a WKT LINESTRING"));
        assert!(
            err(json!({"polygon": {"type": "Point", "coordinates": [0, 0]}}))
                .starts_with("polygon.type: is the GeoJSON type \"Point\"")
        );
        assert!(err(json!({"polygon": {"file": "x.svg"}}))
            .starts_with("polygon.file: files are read by"));
        assert!(err(json!({"polygon": [[0, 0], [1, 0], [0, "x"]]}))
            .starts_with("polygon[2][1]: must be a number"));
        assert!(err(
            json!({"polygon": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [0, null]]]}})
        )
        .starts_with("polygon.coordinates[0][2][1]"));
        assert!(err(json!({"polygon": 5}))
            .starts_with("polygon: must be an array of [x, y], a WKT string"));
        assert!(
            err(json!({"polygon": [[0, 0], [1, 0], [0, 1]], "simplify": -1}))
                .starts_with("simplify: must be finite and non-negative")
        );
        assert!(
            err(json!({"polygon": [[0, 0], [1, 0], [0, 1]], "snap_tolerance": 1}))
                .starts_with("snap_tolerance: unknown field")
        );
        // Polygon::new's vertex numbers are the input's: vertex 5 repeats vertex 1.
        let e =
            err(json!({"polygon": [[0, 0], [0.5, 0], [1, 0], [1, 1], [0, 1], [1, 0], [0.5, 0.5]]}));
        assert!(e.starts_with("polygon[5]: repeats vertex 2"), "{e}");
    }

    #[test]
    fn holes_in_every_form_give_the_same_polygon() {
        let ring = json!([[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]]);
        let hole = json!([[1, 1], [1, 2], [1.5, 2], [2, 2], [2, 1], [1, 1]]);
        let forms = [
            json!({"exterior": ring, "holes": [hole]}),
            json!("POLYGON ((0 0, 4 0, 4 4, 0 4, 0 0), (1 1, 1 2, 1.5 2, 2 2, 2 1, 1 1))"),
            json!({"type": "Polygon", "coordinates": [ring, hole]}),
            json!({"type": "MultiPolygon", "coordinates": [[ring, hole]]}),
        ];
        let first = polygon(json!({"polygon": forms[0]}));
        assert_eq!(
            first["holes"],
            json!([[[1.0, 1.0], [1.0, 2.0], [2.0, 2.0], [2.0, 1.0]]])
        );
        assert_eq!(first["holes_vertex_map"], json!([[0, 1, null, 2, 3, 0]]));
        assert_eq!(first["area"], 15.0);
        let c = first["center_of_mass"][0].as_f64().unwrap();
        assert!((c - (16.0 * 2.0 - 1.5) / 15.0).abs() < 1e-14, "{c}");
        assert_eq!(first["edges"].as_array().unwrap().len(), 8);
        // Edge 5 is the hole's top (1, 2) → (2, 2), merged: its material is above.
        let e5 = &first["edges"][5];
        assert_eq!(e5["ring"], 1);
        assert_eq!(e5["from_vertices"], json!([1, 2, 3]));
        assert_eq!(e5["normal"][1], 1.0);
        for f in &forms[1..] {
            assert_eq!(polygon(json!({"polygon": f})), first, "{f}");
        }
    }

    #[test]
    fn simplify_drops_vertices_within_the_tolerance() {
        let doc =
            json!({"polygon": [[0, 0], [0.5, -0.01], [1, 0], [1, 1], [0, 1]], "simplify": 0.02});
        let v = polygon(doc);
        assert_eq!(v["polygon"].as_array().unwrap().len(), 4);
        assert_eq!(v["vertex_map"], json!([0, null, 1, 2, 3]));
        assert_eq!(v["edges"][0]["from_vertices"], json!([0, 1, 2]));
        let doc =
            json!({"polygon": [[0, 0], [0.5, -0.01], [1, 0], [1, 1], [0, 1]], "simplify": 100});
        assert!(err(doc).starts_with("simplify: 100 leaves"));
    }
}
