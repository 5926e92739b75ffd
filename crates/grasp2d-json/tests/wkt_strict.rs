//! Issue 21: WKT read as strictly as GEOS reads it (one geometry, nothing after it; EMPTY as
//! documented in docs/formats.md), the `source` of an imported polygon repeated in the
//! `polygon` answer, and rings that touch: the rule docs/conventions.md states.

use grasp2d_json::run;
use serde_json::{json, Value};

fn polygon(p: Value) -> Result<Value, String> {
    run("polygon", &json!({ "polygon": p }).to_string())
        .map(|t| serde_json::from_str(&t).unwrap())
        .map_err(|e| e.to_string())
}

#[test]
fn text_after_the_geometry_is_refused() {
    for wkt in [
        "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0)),(2 2, 3 2, 3 3, 2 2))",
        "POLYGON ((0 0, 1 0, 1 1, 0 0)) POLYGON ((0 0, 1 0, 1 1, 0 0))",
        "POLYGON ((0 0, 1 0, 1 1, 0 0)) x",
        "POLYGON EMPTY POLYGON EMPTY",
    ] {
        let e = polygon(json!(wkt)).unwrap_err();
        assert!(
            e.contains("text after the end of its WKT geometry"),
            "{wkt}: {e}"
        );
    }
    // Surrounding white space is not text.
    let a = polygon(json!("  POLYGON ((0 0, 1 0, 1 1, 0 0))\n ")).unwrap();
    assert_eq!(a["area"], json!(0.5));
}

#[test]
fn empty_geometries_and_rings() {
    for wkt in ["POLYGON EMPTY", "MULTIPOLYGON EMPTY", "polygon empty"] {
        let e = polygon(json!(wkt)).unwrap_err();
        assert!(e.contains("EMPTY") && e.contains("no object"), "{wkt}: {e}");
    }
    // An EMPTY interior ring is no hole (GEOS: area 100, valid).
    let a = polygon(json!("POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), EMPTY)")).unwrap();
    assert_eq!(a["area"], json!(100.0));
    assert_eq!(a["holes"], json!([]));
    let a = polygon(json!(
        "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0), EMPTY, (2 2, 3 2, 3 3, 2 3, 2 2))"
    ))
    .unwrap();
    assert_eq!(a["area"], json!(99.0));
}

#[test]
fn source_is_repeated_and_checked() {
    let src = json!({"format": "svg", "warnings": ["w"]});
    let a = polygon(json!({"exterior": [[0, 0], [1, 0], [0, 1]], "source": src})).unwrap();
    assert_eq!(a["source"], src);
    let a = polygon(json!({"exterior": [[0, 0], [1, 0], [0, 1]]})).unwrap();
    assert!(a.get("source").is_none());
    let e = polygon(json!({"exterior": [[0, 0], [1, 0], [0, 1]], "source": 3})).unwrap_err();
    assert!(e.starts_with("polygon.source: must be an object"), "{e}");
    // Other commands take the polygon with its source too.
    let doc = json!({"polygon": {"exterior": [[0, 0], [1, 0], [1, 1], [0, 1]], "source": src},
        "contacts": [{"edge": 0, "t": 0.5}, {"edge": 1, "t": 0.5}, {"edge": 2, "t": 0.5}, {"edge": 3, "t": 0.5}]});
    assert!(run("check", &doc.to_string()).is_ok());
}

#[test]
fn touching_rings_follow_the_documented_rule() {
    // docs/conventions.md: rings touch when a vertex of one is within 1e-24 × E² / ℓ of an
    // edge (length ℓ) of another, E the extent: contact up to rounding, as GEOS decides it
    // exactly. A hole whose corner is 1e-9 × E from the exterior's side is apart; one whose
    // corner lies on it touches.
    let ring = |gap: f64| {
        json!({"exterior": [[0, 0], [10, 0], [10, 10], [0, 10]],
               "holes": [[[2, 2], [5, 2], [10.0 - gap, 5], [5, 8]]]})
    };
    assert!(polygon(ring(1e-8)).is_ok());
    // 1e-13 × E: apart too (the old wording, "closer than 1e-12 × E", said touching).
    assert!(polygon(ring(1e-12)).is_ok());
    let e = polygon(ring(0.0)).unwrap_err();
    assert!(e.contains("touches"), "{e}");
}
