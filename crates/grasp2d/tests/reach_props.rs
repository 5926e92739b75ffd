//! Reachability (grasp2d::geometry::reach) against a brute-force ray test written here.
//!
//! For random contacts on non-convex outlines — star-shaped polygons with deep notches, "C"s
//! and "G"s with random proportions, and combs — the ray from the contact along the outward
//! normal is sampled at 15 000 points up to three times the polygon's extent, and each sample is
//! tested for lying inside the polygon (crossing number). The contact is reachable exactly when
//! no sample is inside. Contacts within 10⁻² (in t) of the end of a blocked interval are left
//! out: there the ray grazes a vertex, and a finite sample cannot tell. Fixed seeds.

use grasp2d::geometry::reach::{blocked, reachable, reachable_intervals};
use grasp2d::{Point, Polygon};
use std::f64::consts::TAU;

#[path = "../src/test_rng.rs"]
mod rng;
use rng::Rng;

/// Crossing-number point-in-polygon test (even–odd), independent of the library.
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

fn star(rng: &mut Rng) -> Vec<Point> {
    let n = 5 + rng.below(12);
    (0..n)
        .map(|k| {
            let a = TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = if k % 2 == 0 {
                rng.range(0.7, 1.0)
            } else {
                rng.range(0.15, 0.6)
            };
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// A "C" opening to the right (`g`: with the G's inner bar rising from the lower arm).
fn c_or_g(rng: &mut Rng, g: bool) -> Vec<Point> {
    let (w, h) = (rng.range(2.0, 5.0), rng.range(2.0, 5.0));
    let t = rng.range(0.2, 0.45) * w.min(h);
    let mut v = vec![[0.0, 0.0], [w, 0.0]];
    if g {
        let bar = rng.range(t, h / 2.0 - 0.05);
        let x = rng.range(0.5 * w, w - 0.1);
        v.extend([
            [w, bar + 0.5 * t],
            [x, bar + 0.5 * t],
            [x, bar],
            [w - 0.5 * t, bar],
        ]);
        v.extend([[w - 0.5 * t, t], [t, t]]);
    } else {
        v.extend([[w, t], [t, t]]);
    }
    v.extend([[t, h - t], [w, h - t], [w, h], [0.0, h]]);
    v
}

/// A comb: teeth of random heights on a base.
fn comb(rng: &mut Rng) -> Vec<Point> {
    let k = 2 + rng.below(5);
    let mut v = vec![[0.0, 0.0], [k as f64 * 2.0, 0.0]];
    for i in (0..k).rev() {
        let x = i as f64 * 2.0;
        let top = rng.range(1.5, 4.0);
        v.extend([
            [x + 1.0 + rng.range(0.0, 0.8), 1.0],
            [x + 1.0, top],
            [x, top],
        ]);
        if i > 0 {
            v.push([x, 1.0]);
        }
    }
    v.dedup();
    v
}

fn ray_is_free(v: &[Point], p: Point, n: Point, extent: f64) -> bool {
    let steps = 15_000;
    (1..=steps).all(|k| {
        let s = 3.0 * extent * k as f64 / steps as f64;
        !inside(v, [p[0] + s * n[0], p[1] + s * n[1]])
    })
}

#[test]
fn reachability_matches_ray_sampling() {
    let mut rng = Rng(0x7eac_0001);
    let (mut free, mut shadowed, mut cases) = (0, 0, 0);
    let mut shapes = 0;
    while cases < 1500 {
        let v = match shapes % 4 {
            0 => star(&mut rng),
            1 => c_or_g(&mut rng, false),
            2 => c_or_g(&mut rng, true),
            _ => comb(&mut rng),
        };
        shapes += 1;
        let Ok(poly) = Polygon::new(v.clone(), None) else {
            continue;
        };
        let extent = poly.extent();
        for _ in 0..10 {
            let i = rng.below(poly.len());
            let t = rng.range(0.0, 1.0);
            let b = blocked(&poly, i);
            if b.iter()
                .any(|&[lo, hi]| (t - lo).abs() < 1e-2 || (t - hi).abs() < 1e-2)
            {
                continue;
            }
            let e = poly.edge(i);
            let out = [-e.alpha.cos(), -e.alpha.sin()];
            let brute = ray_is_free(&v, e.point_at(t), out, extent);
            assert_eq!(
                reachable(&poly, i, t),
                brute,
                "edge {i}, t {t}, blocked {b:?}, polygon {v:?}"
            );
            // The intervals are the complement of the blocked set.
            let in_free = reachable_intervals(&poly, i)
                .iter()
                .any(|&[lo, hi]| lo < t && t < hi);
            assert_eq!(in_free, brute, "edge {i}, t {t}");
            cases += 1;
            if brute {
                free += 1;
            } else {
                shadowed += 1;
            }
        }
    }
    assert!(
        free > 300 && shadowed > 300,
        "free {free}, shadowed {shadowed}"
    );
}

#[test]
fn convex_polygons_are_reachable_everywhere() {
    let mut rng = Rng(0x7eac_0002);
    for _ in 0..200 {
        let n = 3 + rng.below(20);
        let mut a: Vec<f64> = (0..n).map(|_| rng.range(0.0, TAU)).collect();
        a.sort_by(f64::total_cmp);
        let v: Vec<Point> = a.iter().map(|&x| [2.0 * x.cos(), x.sin()]).collect();
        let Ok(poly) = Polygon::new(v, None) else {
            continue;
        };
        for i in 0..poly.len() {
            assert!(
                blocked(&poly, i).is_empty(),
                "edge {i}: {:?}",
                blocked(&poly, i)
            );
        }
    }
}
