//! Validation of polygons with many vertices (issue 8, item 4): the sweeps that replaced the
//! double loops accept large simple polygons and name the same pair as before on bad ones.

use grasp2d::{Point, Polygon};
use std::f64::consts::{PI, TAU};

/// A star-shaped polygon: `n` vertices, radii alternating 1 and `inner`, centred at `c`.
fn star(n: usize, inner: f64, c: Point) -> Vec<Point> {
    (0..n)
        .map(|k| {
            let a = TAU * k as f64 / n as f64;
            let r = if k % 2 == 0 { 1.0 } else { inner };
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

#[test]
fn large_simple_polygons_are_accepted() {
    for (inner, c) in [(1.0, [0.0, 0.0]), (0.9, [0.0, 0.0]), (0.5, [1e3, -2e3])] {
        let v = star(20_000, inner, c);
        let p = Polygon::new(v, None).unwrap();
        // The area of the star: n triangles of sides 1 and `inner` at angle 2π/n.
        let area = 20_000.0 * 0.5 * inner * (TAU / 20_000.0).sin();
        assert!((p.area() - area).abs() < 1e-9 * area, "{}", p.area());
        assert!((p.area() - PI * inner).abs() < 1e-3 * PI);
    }
}

#[test]
fn large_polygons_name_the_first_bad_pair() {
    // Vertex n/2 (at angle π) pulled out through the spike at vertex 0 = (1, 0): edge n/2 − 1
    // passes through (0.95, 10⁻⁴), between edges n − 1 and 0, and leaves through edge 0;
    // edge n/2 crosses edge n − 1 lower down. The first pair in index order is (0, n/2 − 1).
    let n = 20_000;
    let mut v = star(n, 0.9, [0.0, 0.0]);
    let from = v[n / 2 - 1];
    let slope = (1e-4 - from[1]) / (0.95 - from[0]);
    v[n / 2] = [3.0, from[1] + slope * (3.0 - from[0])];
    let e = Polygon::new(v, None).unwrap_err().to_string();
    assert_eq!(
        e,
        format!(
            "polygon: is not simple: edge 0 intersects edge {}",
            n / 2 - 1
        )
    );
    // A repeated vertex far from its twin in index order.
    let mut v = star(n, 0.9, [0.0, 0.0]);
    v[n - 2] = v[2];
    let e = Polygon::new(v, None).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!("polygon[{}]: repeats vertex 2", n - 2)),
        "{e}"
    );
}
