//! Issue 21's SVG reproducers: the area resvg fills (from the issue), the importer's area.

use grasp2d_svg::{outline, Options, Outline};

fn svg(body: &str, attrs: &str) -> String {
    format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" {attrs}>{body}</svg>"#
    )
}

fn read(text: &str) -> Outline {
    outline(text, &Options::default()).unwrap_or_else(|e| panic!("{e}: {text}"))
}

fn ring_area(r: &[[f64; 2]]) -> f64 {
    let n = r.len();
    ((0..n)
        .map(|i| r[i][0] * r[(i + 1) % n][1] - r[i][1] * r[(i + 1) % n][0])
        .sum::<f64>()
        / 2.0)
        .abs()
}

/// The area of the outline's polygon, from its rings (not the importer's own figure).
fn area(o: &Outline) -> f64 {
    ring_area(&o.exterior) - o.holes.iter().map(|h| ring_area(h)).sum::<f64>()
}

fn close(o: &Outline, want: f64, rel: f64) {
    let a = area(o);
    assert!((a - want).abs() <= rel * want, "area {a}, want {want}");
    assert!((o.area - a).abs() <= 1e-9 * want.max(1.0));
}

const WH: &str = r#"width="200" height="200""#;

#[test]
fn stacked_shapes_are_united() {
    let o = read(&svg(
        r#"<rect width="100" height="100"/><circle cx="50" cy="50" r="20"/>"#,
        WH,
    ));
    close(&o, 10000.0, 1e-9);
    assert!(o.holes.is_empty());
}

#[test]
fn fill_rules() {
    let d = "M0 0 H100 V100 H0 Z M30 30 H70 V70 H30 Z";
    close(
        &read(&svg(&format!(r#"<path fill-rule="nonzero" d="{d}"/>"#), WH)),
        10000.0,
        1e-9,
    );
    let o = read(&svg(&format!(r#"<path fill-rule="evenodd" d="{d}"/>"#), WH));
    close(&o, 8400.0, 1e-9);
    assert_eq!(o.holes.len(), 1);
    // Non-zero with the inner square wound the other way: a hole.
    let o = read(&svg(
        r#"<path d="M0 0 H100 V100 H0 Z M30 30 V70 H70 V30 Z"/>"#,
        WH,
    ));
    close(&o, 8400.0, 1e-9);
}

#[test]
fn clip_path_is_intersected() {
    let o = read(&svg(
        r#"<clipPath id="c"><circle cx="100" cy="100" r="50"/></clipPath><rect width="200" height="200" clip-path="url(#c)"/>"#,
        WH,
    ));
    close(&o, std::f64::consts::PI * 2500.0, 1e-3);
}

#[test]
fn symbols_uses_and_transform_origin() {
    // An unused symbol draws nothing; a used one maps its viewBox onto the use's size.
    let o = read(&svg(
        r#"<symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol><circle cx="100" cy="100" r="30"/>"#,
        WH,
    ));
    close(&o, std::f64::consts::PI * 900.0, 1e-3);
    assert!(o.holes.is_empty());
    let o = read(&svg(
        r##"<defs><symbol id="s" viewBox="0 0 10 10"><rect width="10" height="10"/></symbol></defs><use xlink:href="#s" width="80" height="80"/>"##,
        WH,
    ));
    close(&o, 6400.0, 1e-6);
    let o = read(&svg(
        r#"<rect x="10" width="20" height="10" transform="rotate(90)" transform-origin="10 0"/>"#,
        WH,
    ));
    let xs: Vec<f64> = o.exterior.iter().map(|p| p[0]).collect();
    let ys: Vec<f64> = o.exterior.iter().map(|p| p[1]).collect();
    let (x0, x1) = (
        xs.iter().cloned().fold(f64::MAX, f64::min),
        xs.iter().cloned().fold(f64::MIN, f64::max),
    );
    let (y0, y1) = (
        ys.iter().cloned().fold(f64::MAX, f64::min),
        ys.iter().cloned().fold(f64::MIN, f64::max),
    );
    // rotate(90) about (10, 0): (x, y) -> (10 - y, x - 10): x in [0, 10], y in [0, 20].
    for (got, want) in [(x0, 0.0), (x1, 10.0), (y0, 0.0), (y1, 20.0)] {
        assert!((got - want).abs() < 1e-4, "{got} vs {want}");
    }
}

#[test]
fn strokes_and_invisible_shapes_are_not_the_object() {
    let o = read(&svg(
        r#"<rect width="200" height="200" fill="none" stroke="black"/><path d="M50 50 L150 50 L100 150 Z"/>"#,
        WH,
    ));
    close(&o, 5000.0, 1e-9);
    assert_eq!(o.warnings.len(), 1, "{:?}", o.warnings);
    for hidden in [
        r#"display="none""#,
        r#"visibility="hidden""#,
        r#"opacity="0""#,
        r#"fill-opacity="0""#,
    ] {
        let o = read(&svg(
            &format!(r#"<rect width="200" height="200" {hidden}/><rect width="10" height="10"/>"#),
            WH,
        ));
        close(&o, 100.0, 1e-9);
    }
    let e = outline(
        &svg(
            "<rect width='8' height='1'/>",
            r#"width="20" height="20" display="none""#,
        ),
        &Options::default(),
    );
    assert!(e.unwrap_err().reason.contains("no filled area"));
    // With strokes read: a 1-wide stroke around the 200 square.
    let o = outline(
        &svg(r#"<rect x="10" y="10" width="180" height="180" fill="none" stroke="black" stroke-width="2"/>"#, WH),
        &Options { stroke: true, tolerance: None },
    )
    .unwrap();
    close(&o, 182.0 * 182.0 - 178.0 * 178.0, 1e-6);
}

#[test]
fn units_and_attribute_rules() {
    let o = read(&svg(
        r#"<rect width="8em" height="1ex"/>"#,
        r#"width="200" height="200" font-size="20""#,
    ));
    close(&o, 160.0 * 10.0, 1e-6);
    let o = read(&svg(r#"<rect width="50%" height="10mm"/>"#, WH));
    close(&o, 100.0 * 10.0 * 96.0 / 25.4, 1e-5);
    for bad in [
        r#"<rect width="8"/>"#,
        r#"<rect width="8" height="-3"/>"#,
        r#"<circle r="-2"/>"#,
        r#"<ellipse rx="0" ry="5"/>"#,
    ] {
        let e = outline(
            &svg(&format!("{bad}<rect x='50' width='1' height='1'/>"), WH),
            &Options::default(),
        )
        .unwrap();
        close(&e, 1.0, 1e-9);
    }
    // SVG 2: a missing ry is rx ("auto"), as resvg draws it.
    close(
        &read(&svg(r#"<ellipse cx="50" cy="50" rx="3"/>"#, WH)),
        std::f64::consts::PI * 9.0,
        1e-3,
    );
}

#[test]
fn coordinates_are_user_units() {
    let o = read(&svg(
        r#"<path d="M 0,0 L 1,0 L 1,1 L 0,1 Z"/>"#,
        r#"viewBox="-1 -1 3 3""#,
    ));
    for p in &o.exterior {
        assert!(
            (0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1]),
            "{p:?}"
        );
    }
    assert_eq!(o.viewport_transform, [1.0, 0.0, 0.0, 1.0, 1.0, 1.0]);
    let o = read(&svg(
        r#"<rect width="10" height="10"/>"#,
        r#"width="100mm" height="50mm" viewBox="0 0 100 50""#,
    ));
    close(&o, 100.0, 1e-6);
    let s = 96.0 / 25.4;
    assert!(
        (o.viewport_transform[0] - s).abs() < 1e-5 && (o.viewport_transform[3] - s).abs() < 1e-5
    );
}

#[test]
fn nested_svg_viewports() {
    let o = read(&svg(
        r#"<svg x="10" y="10" width="50" height="50" viewBox="0 0 10 10"><rect width="10" height="10"/></svg>"#,
        WH,
    ));
    close(&o, 2500.0, 1e-6);
}

#[test]
fn bad_and_huge_inputs_are_refused_or_bounded() {
    let refused = |body: &str, options: &Options| -> String {
        outline(&svg(body, WH), options)
            .map(|o| format!("{:?}", o.area))
            .unwrap_err()
            .to_string()
    };
    let d = Options::default();
    assert!(refused(r#"<path d="M 0 0 C 0 0 0 0 0 0 Z"/>"#, &d).contains("no filled area"));
    assert!(refused(r#"<circle r="1e-300"/>"#, &d).contains("no filled area"));
    assert!(refused(r#"<circle r="1e400"/>"#, &d).contains("above the limit of 1e12"));
    let _ = outline(
        &svg(r#"<path d="M 0 0 C 1e308 0 -1e308 0 0 1 Z"/>"#, WH),
        &d,
    );
    let tiny = Options {
        tolerance: Some(1e-300),
        stroke: false,
    };
    assert!(refused(r#"<circle cx="50" cy="50" r="20"/>"#, &tiny).starts_with("tolerance:"));
    let mask = r#"<mask id="m"><rect width="10" height="10" fill="white"/></mask><rect width="100" height="100" mask="url(#m)"/>"#;
    assert!(refused(mask, &d).contains("<mask>"));
    // Nested <use>: ten of the level below at each of 12 levels (10^12 elements expanded).
    let mut body = String::from(r#"<defs><rect id="l0" width="1" height="1"/>"#);
    for k in 1..=12 {
        body.push_str(&format!(r#"<g id="l{k}">"#));
        for _ in 0..10 {
            body.push_str(&format!(r##"<use xlink:href="#l{}"/>"##, k - 1));
        }
        body.push_str("</g>");
    }
    body.push_str(r##"</defs><use xlink:href="#l12"/>"##);
    assert!(refused(&body, &d).contains("MAX_USE_EXPANSION"));
    // A cycle is not an expansion.
    let o = read(&svg(
        r##"<g id="a"><use xlink:href="#a"/><rect width="5" height="5"/></g>"##,
        WH,
    ));
    close(&o, 25.0, 1e-9);
    assert!(outline("<html/>", &d)
        .unwrap_err()
        .reason
        .contains("not <svg>"));
    assert!(outline("<svg", &d).unwrap_err().reason.contains("XML"));
}

#[test]
fn disjoint_parts_keep_the_largest_with_a_warning() {
    let o = read(&svg(
        r#"<rect width="10" height="10"/><rect x="50" width="20" height="20"/>"#,
        WH,
    ));
    close(&o, 400.0, 1e-9);
    assert_eq!(o.parts, 2);
    assert!((o.total_area - 500.0).abs() < 1e-9);
    assert!(o.warnings.iter().any(|w| w.contains("2 disjoint parts")));
}

/// The fuzz target's out-of-memory input (usvg's path parser spun on an arc after a point at
/// 10⁴⁹) and numbers past the limit in other geometry attributes are refused at once, naming
/// the attribute; numbers within it, ids with digits and "1.5.5" path data are not.
#[test]
fn numbers_beyond_the_limit_are_refused() {
    let oom = r#"<svg Xmlns="http:?/www.w1.org/2000/svgth fill-ru00" hehght="200"><g transform="rotate(30 50 50)"><ellipse cx="50" cd="50" rx="83" ry="10" stroke="black" s4roke-width="4"/><path d="M10 10 Q 50 90 90 10999999999999999999999999999999999999999999999999 A 20 30 0 1 1 10 10 z"/></g></svg>"#;
    let d = Options::default();
    let e = outline(oom, &d).unwrap_err();
    assert!(
        e.reason.contains("the d of a <path>") && e.reason.contains("MAX_NUMBER"),
        "{e}"
    );
    for (body, what) in [
        (
            r#"<rect width="1e13" height="1"/>"#,
            "the width of a <rect>",
        ),
        (
            r#"<g transform="scale(2e12)"><rect width="1" height="1"/></g>"#,
            "the transform of a <g>",
        ),
        (
            r#"<polygon points="0,0 1,0 0,5e20"/>"#,
            "the points of a <polygon>",
        ),
    ] {
        let e = outline(&svg(body, ""), &d).unwrap_err();
        assert!(e.reason.contains(what), "{e}");
    }
    let ok = svg(
        r#"<path id="p123456789012345678" d="M0 0 L1e3 0 L1.5.5 Z"/>"#,
        "",
    );
    let o = outline(&ok, &d).unwrap_or_else(|e| panic!("{e}"));
    assert!((area(&o) - 250.0).abs() < 1e-3, "{}", area(&o));
}

/// Nested transforms multiply numbers each within the limit past it (1e11 three times is
/// 1e33, beyond what the boolean operations' integer grid can hold, so a viewport-sized
/// drawing came out as "no filled area"): refused naming the limit, whether or not a viewport
/// would clip it; a product within the limit is read.
#[test]
fn transforms_beyond_the_limit_are_refused() {
    let d = Options::default();
    for (depth, attrs) in [(3, WH), (3, ""), (4, WH), (40, WH)] {
        let open = r#"<g transform="scale(1e11)">"#.repeat(depth);
        let close = "</g>".repeat(depth);
        let text = svg(
            &format!(r#"{open}<rect width="1e11" height="1e11"/>{close}"#),
            attrs,
        );
        let e = outline(&text, &d).unwrap_err();
        assert!(
            e.reason.contains("its transforms place shapes") && e.reason.contains("MAX_NUMBER"),
            "{depth}: {e}"
        );
    }
    let near = svg(
        r#"<g transform="scale(1e5)"><g transform="scale(1e5)"><rect width="10" height="10"/></g></g>"#,
        "",
    );
    close(&read(&near), 1e22, 1e-5);
}
