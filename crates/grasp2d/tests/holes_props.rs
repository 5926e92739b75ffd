//! Polygons with holes (grasp2d::geometry::holes) against computations written here.
//!
//! Random star-shaped exteriors with 0–4 random star-shaped holes, on integer coordinates, each
//! ring in a random orientation and shifted by up to 10⁹: the region's area and centroid are
//! compared with the shoelace sums done exactly in i128 (integer coordinates make twice the
//! area and the moments integers); the edge numbering and the normals with the ring layout;
//! holes outside, crossing or touching are refused naming them; hole contacts are reachable
//! from inside the hole exactly when a point just in front of them lies in the hole. Fixed seeds.

use grasp2d::geometry::reach::reachable;
use grasp2d::{Point, Polygon};
use std::f64::consts::TAU;

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

/// A star-shaped ring round `c` with radii in [r_lo, r_hi], rounded to integers.
fn star(rng: &mut Rng, c: [i64; 2], r_lo: f64, r_hi: f64, n_min: usize) -> Vec<[i64; 2]> {
    let n = n_min + rng.below(10);
    let mut v: Vec<[i64; 2]> = (0..n)
        .map(|k| {
            let a = TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = rng.range(r_lo, r_hi);
            [
                c[0] + (r * a.cos()).round() as i64,
                c[1] + (r * a.sin()).round() as i64,
            ]
        })
        .collect();
    if rng.next() < 0.5 {
        v.reverse();
    }
    v
}

/// Twice the signed area and the moments Σ (p + q)(p × q) of a ring, exactly.
fn exact(v: &[[i64; 2]]) -> (i128, [i128; 2]) {
    let n = v.len();
    let (mut a, mut mx, mut my) = (0i128, 0i128, 0i128);
    for i in 0..n {
        let (p, q) = (v[i], v[(i + 1) % n]);
        let w = p[0] as i128 * q[1] as i128 - p[1] as i128 * q[0] as i128;
        a += w;
        mx += (p[0] + q[0]) as i128 * w;
        my += (p[1] + q[1]) as i128 * w;
    }
    (a, [mx, my])
}

fn to_f(v: &[[i64; 2]], shift: [f64; 2]) -> Vec<Point> {
    v.iter()
        .map(|p| [p[0] as f64 + shift[0], p[1] as f64 + shift[1]])
        .collect()
}

/// Even–odd point in ring.
fn inside(v: &[Point], p: Point) -> bool {
    let n = v.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if p[0] < x {
                c = !c;
            }
        }
    }
    c
}

/// An exterior of radius 800–1000 with at least 8 vertices (so the disc of radius 640 lies
/// inside it) and holes of radius ≤ 150 within 450 of the centre, apart.
fn region(rng: &mut Rng) -> (Vec<[i64; 2]>, Vec<Vec<[i64; 2]>>) {
    let ext = star(rng, [0, 0], 800.0, 1000.0, 8);
    let mut holes: Vec<(Vec<[i64; 2]>, [i64; 2], f64)> = Vec::new();
    for _ in 0..rng.below(5) {
        let r = rng.range(20.0, 150.0);
        let (a, d) = (rng.range(0.0, TAU), rng.range(0.0, 450.0));
        let c = [(d * a.cos()) as i64, (d * a.sin()) as i64];
        let apart = holes.iter().all(|(_, c2, r2)| {
            (((c[0] - c2[0]).pow(2) + (c[1] - c2[1]).pow(2)) as f64).sqrt() > r + r2 + 5.0
        });
        if apart {
            holes.push((star(rng, c, 0.4 * r, r, 3), c, r));
        }
    }
    (ext, holes.into_iter().map(|h| h.0).collect())
}

#[test]
fn area_and_centroid_match_exact_shoelace_sums() {
    let mut rng = Rng(0x5eed_0010);
    let mut with_holes = 0;
    for case in 0..3000 {
        let (ext, holes) = region(&mut rng);
        let shift = if case % 3 == 0 {
            [rng.range(-1e9, 1e9).round(), rng.range(-1e9, 1e9).round()]
        } else {
            [0.0, 0.0]
        };
        let p = match Polygon::with_holes(
            to_f(&ext, shift),
            holes.iter().map(|h| to_f(h, shift)).collect(),
            None,
        ) {
            Ok(p) => p,
            // A rounded star may fold (a repeated or collinear vertex): none of our business.
            Err(e) => {
                let s = e.to_string();
                assert!(
                    s.contains("collinear") || s.contains("repeats") || s.contains("not simple"),
                    "case {case}: {s}"
                );
                continue;
            }
        };
        with_holes += usize::from(!holes.is_empty());
        let (a, m) = exact(&ext);
        let (mut area2, mut mom) = (a.abs(), [a.signum() * m[0], a.signum() * m[1]]);
        for h in &holes {
            let (a, m) = exact(h);
            area2 -= a.abs();
            mom[0] -= a.signum() * m[0];
            mom[1] -= a.signum() * m[1];
        }
        let area = area2 as f64 / 2.0;
        assert!(
            (p.area() - area).abs() <= 1e-12 * area,
            "case {case}: {} vs {area}",
            p.area()
        );
        let c = p.center_of_mass();
        for k in 0..2 {
            let want = mom[k] as f64 / (3.0 * area2 as f64) + shift[k];
            // The shift's rounding (coordinates up to 1e9) bounds the error.
            let tol = 1e-9 * 1000.0 + 4.0 * f64::EPSILON * shift[k].abs();
            assert!(
                (c[k] - want).abs() <= tol,
                "case {case}: {c:?}[{k}] vs {want}"
            );
        }
        // Edge numbering: the exterior's, then each hole's; normals into the material.
        assert_eq!(
            p.len(),
            ext.len() + holes.iter().map(Vec::len).sum::<usize>()
        );
        let mut first = ext.len();
        for (k, h) in holes.iter().enumerate() {
            let hf = to_f(h, shift);
            for i in 0..h.len() {
                let e = p.edge(first + i);
                assert_eq!(
                    (e.ring, e.start, e.end),
                    (k + 1, hf[i], hf[(i + 1) % h.len()])
                );
                // Just behind the middle of the edge (against the force) lies the hole.
                let m = e.point_at(0.5);
                let s = 1e-3 * e.length;
                let behind = [m[0] - s * e.alpha.cos(), m[1] - s * e.alpha.sin()];
                assert!(inside(&hf, behind), "case {case}: hole {k} edge {i}");
            }
            first += h.len();
        }
    }
    assert!(with_holes > 1500, "{with_holes}");
}

#[test]
fn bad_holes_are_refused_naming_them() {
    let mut rng = Rng(0x5eed_0011);
    for case in 0..500 {
        let ext = to_f(&star(&mut rng, [0, 0], 800.0, 1000.0, 8), [0.0, 0.0]);
        let good = to_f(&star(&mut rng, [0, 0], 50.0, 100.0, 3), [0.0, 0.0]);
        let k = rng.below(3);
        // Outside: far away. Crossing the exterior: straddling a vertex. Crossing hole 0:
        // a copy of it shifted by a few units.
        let v0 = ext[0];
        let bad: Vec<Point> = match k {
            0 => good.iter().map(|p| [p[0] + 5000.0, p[1]]).collect(),
            1 => good.iter().map(|p| [p[0] + v0[0], p[1] + v0[1]]).collect(),
            _ => good.iter().map(|p| [p[0] + 7.0, p[1] + 3.0]).collect(),
        };
        let e = Polygon::with_holes(ext.clone(), vec![good.clone(), bad], None)
            .unwrap_err()
            .to_string();
        let want = [
            "polygon.holes[1]: lies outside the exterior",
            "polygon.holes[1]: crosses or touches the exterior",
            "polygon.holes[1]: crosses or touches polygon.holes[0]",
        ][k];
        assert!(e.starts_with(want), "case {case}: {e}");
    }
    // Touching: a hole sharing a vertex with the exterior, and two holes sharing an edge.
    let sq =
        |x0: f64, y0: f64, s: f64| vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]];
    let ext = sq(0.0, 0.0, 10.0);
    let e = Polygon::with_holes(
        ext.clone(),
        vec![vec![[0.0, 0.0], [2.0, 1.0], [1.0, 2.0]]],
        None,
    );
    assert!(e
        .unwrap_err()
        .to_string()
        .starts_with("polygon.holes[0]: crosses or touches the exterior"));
    let e = Polygon::with_holes(ext, vec![sq(1.0, 1.0, 2.0), sq(3.0, 1.0, 2.0)], None);
    assert!(e
        .unwrap_err()
        .to_string()
        .starts_with("polygon.holes[1]: crosses or touches polygon.holes[0]"));
}

#[test]
fn hole_contacts_are_reachable_when_the_hole_lies_in_front() {
    let mut rng = Rng(0x5eed_0012);
    let mut checked = 0;
    for _ in 0..400 {
        let (ext, holes) = region(&mut rng);
        let Ok(p) = Polygon::with_holes(
            to_f(&ext, [0.0, 0.0]),
            holes.iter().map(|h| to_f(h, [0.0, 0.0])).collect(),
            None,
        ) else {
            continue;
        };
        for r in 1..=holes.len() {
            let ring = p.ring(r).to_vec();
            for i in p.ring_edges(r) {
                let e = p.edge(i);
                for _ in 0..5 {
                    let t = rng.range(0.01, 0.99);
                    let q = e.point_at(t);
                    // A point 10⁻⁶ of the extent in front (against the force) of the contact.
                    let s = 1e-6 * 2000.0;
                    let front = [q[0] - s * e.alpha.cos(), q[1] - s * e.alpha.sin()];
                    assert_eq!(reachable(&p, i, t), inside(&ring, front), "edge {i} t {t}");
                    checked += 1;
                }
            }
        }
        // The exterior's contacts: a finger from far away meets nothing else, the holes
        // included (sampled along the ray: never inside the exterior or a hole boundary).
        for i in p.ring_edges(0) {
            let e = p.edge(i);
            let t = rng.range(0.01, 0.99);
            let q = e.point_at(t);
            let hit = (1..3000).any(|k| {
                let s = k as f64 * 2.0;
                let x = [q[0] - s * e.alpha.cos(), q[1] - s * e.alpha.sin()];
                inside(p.vertices(), x)
            });
            // Grazing a vertex is left out (a sample cannot tell).
            if !hit || !reachable(&p, i, t) {
                assert_eq!(reachable(&p, i, t), !hit, "exterior edge {i} t {t}");
            }
        }
    }
    assert!(checked > 5000, "{checked}");
}
