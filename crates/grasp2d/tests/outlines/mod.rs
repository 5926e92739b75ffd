//! Non-convex outlines for the reachability tests (star-shaped polygons with deep notches,
//! "C"s and "G"s with random proportions, combs) and a crossing-number inside test, all
//! independent of the library.

use grasp2d::Point;
use std::f64::consts::TAU;

#[path = "../../src/test_rng.rs"]
mod rng;
pub(crate) use rng::Rng;

/// Crossing-number point-in-polygon test (even–odd), independent of the library.
pub fn inside(v: &[Point], p: Point) -> bool {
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

pub fn star(rng: &mut Rng) -> Vec<Point> {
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
pub fn c_or_g(rng: &mut Rng, g: bool) -> Vec<Point> {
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
pub fn comb(rng: &mut Rng) -> Vec<Point> {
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
