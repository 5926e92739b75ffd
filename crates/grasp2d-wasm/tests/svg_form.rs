//! `svg_polygon` (the page's SVG import) is the reader's outline as the `polygon` form the
//! JSON front end reads back, `source` kept; refusals are the CLI's lines (the browser test,
//! web/test/, compares both with `grasp2d polygon FILE`).
use grasp2d_wasm::svg::svg_polygon;
use serde_json::Value;

const PLATE: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
    <path fill-rule="evenodd" d="M0 0 H40 V40 H0 Z M10 10 V30 H30 V10 Z"/>
    <circle cx="80" cy="80" r="5"/></svg>"#;

#[test]
fn the_form_is_the_readers_outline_and_reads_back() {
    let form: Value =
        serde_json::from_str(&svg_polygon(PLATE, "plate.svg", None, false).unwrap()).unwrap();
    let o = grasp2d_svg::outline(PLATE, &grasp2d_svg::Options::default()).unwrap();
    assert_eq!(form["exterior"], serde_json::json!(o.exterior));
    assert_eq!(form["holes"], serde_json::json!(o.holes));
    let source = &form["source"];
    assert_eq!(source["format"], "svg");
    assert_eq!(source["file"], "plate.svg");
    assert_eq!(source["units"], grasp2d_svg::UNITS);
    assert_eq!(source["parts"], 2);
    assert_eq!(source["area"], 1200.0);
    assert_eq!(
        source["warnings"].as_array().unwrap().len(),
        o.warnings.len()
    );
    // The JSON front end takes it as a polygon with its hole and repeats the source.
    let doc = serde_json::json!({ "polygon": form }).to_string();
    let answer: Value = serde_json::from_str(&grasp2d_json::run("polygon", &doc).unwrap()).unwrap();
    assert_eq!(answer["area"], 1200.0);
    assert_eq!(answer["source"], form["source"]);
}

#[test]
fn refusals_are_the_cli_lines() {
    let none = svg_polygon(
        r#"<svg xmlns="http://www.w3.org/2000/svg"/>"#,
        "empty.svg",
        None,
        false,
    )
    .unwrap_err();
    assert!(
        none.line
            .starts_with("grasp2d: error: polygon.file: empty.svg: draws no filled area"),
        "{}",
        none.line
    );
    assert_eq!((none.field.as_str(), none.status), ("polygon.file", 2));
    let tol = svg_polygon(PLATE, "plate.svg", Some(-1.0), false).unwrap_err();
    assert!(
        tol.line
            .starts_with("grasp2d: error: polygon.tolerance: must be a positive number"),
        "{}",
        tol.line
    );
    assert_eq!(tol.field, "polygon.tolerance");
    let xml = svg_polygon("<svg", "bad.svg", None, false).unwrap_err();
    assert!(
        xml.line
            .starts_with("grasp2d: error: polygon.file: bad.svg: is not well-formed XML"),
        "{}",
        xml.line
    );
}
