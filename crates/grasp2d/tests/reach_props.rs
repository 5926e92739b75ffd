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

mod outlines;
use outlines::{c_or_g, comb, inside, star, Rng};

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
