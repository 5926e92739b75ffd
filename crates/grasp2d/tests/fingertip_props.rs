//! Round fingertips (grasp2d::geometry::fingertip) against a brute force written here: the
//! half-stadium a disc of radius r sweeps coming from outside to a contact (the disc at
//! c = p + r·n, and every disc along the ray from c outwards) is sampled on a grid, and each
//! sample is tested for lying inside the polygon (crossing number). Blocked means the swept
//! region enters the object.
//!
//! A finite sample cannot tell a boundary that passes at exactly r, so the two directions are
//! checked with a margin: a sample inside the stadium of radius 0.97 r proves the contact
//! blocked; a contact the library blocks must show an inside sample in the stadium of radius
//! 1.05 r. Contacts within 10⁻² (in t) of the end of a blocked interval are left out. On
//! stars, "C"s, "G"s and combs with random radii; fixed seeds. The library's own search
//! through the reachable parts is then checked: every contact of a synthesis with a fingertip
//! is reachable by it. Obstacle segments are checked the same way, for point fingers and
//! discs: the distance from the ray to points sampled along the segment, with a margin.

use grasp2d::geometry::fingertip::{
    blocked, blocked_among, reachable, reachable_among, reachable_intervals, Fingertip,
};
use grasp2d::geometry::obstacles::Obstacles;
use grasp2d::geometry::reach;
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::{Point, Polygon};
use std::f64::consts::PI;

mod outlines;
use outlines::{c_or_g, comb, inside, star, Rng};

/// Whether the region a disc of radius `r` sweeps to the contact `p` (outward normal `n`)
/// has a sample inside the polygon `v`.
fn sweep_enters(v: &[Point], p: Point, n: Point, r: f64, extent: f64) -> bool {
    let c = [p[0] + r * n[0], p[1] + r * n[1]];
    let side = [-n[1], n[0]];
    // The lower half of the first disc (its upper half lies in the strip), out to its rim but
    // 10⁻⁹ short of it, where it touches the contact's own edge at p.
    let rim = 1.0 - 1e-9;
    for i in 1..=40 {
        let rho = r * rim * i as f64 / 40.0;
        for k in 0..=60 {
            let a = PI + PI * k as f64 / 60.0;
            let (ca, sa) = (a.cos(), a.sin());
            let q = [
                c[0] + rho * (ca * side[0] + sa * n[0]),
                c[1] + rho * (ca * side[1] + sa * n[1]),
            ];
            if inside(v, q) {
                return true;
            }
        }
    }
    // The strip of width 2r along the ray, out to three extents.
    let steps = 1500;
    for k in 0..=steps {
        let s = 3.0 * extent * k as f64 / steps as f64;
        for j in -20..=20 {
            let w = r * rim * j as f64 / 20.0;
            let q = [c[0] + s * n[0] + w * side[0], c[1] + s * n[1] + w * side[1]];
            if inside(v, q) {
                return true;
            }
        }
    }
    false
}

/// The next outline of the rotation star, C, G, comb that is a valid polygon (its vertices
/// too, for the brute force); `shapes` counts every outline drawn.
fn next_polygon(rng: &mut Rng, shapes: &mut usize) -> (Vec<Point>, Polygon) {
    loop {
        let v = match *shapes % 4 {
            0 => star(rng),
            1 => c_or_g(rng, false),
            2 => c_or_g(rng, true),
            _ => comb(rng),
        };
        *shapes += 1;
        if let Ok(poly) = Polygon::new(v.clone(), None) {
            return (v, poly);
        }
    }
}

#[test]
fn reachability_matches_the_swept_disc() {
    let mut rng = Rng(0xf1a9_0001);
    let (mut free, mut shadowed, mut cases, mut shapes) = (0, 0, 0, 0);
    while cases < 400 {
        let (v, poly) = next_polygon(&mut rng, &mut shapes);
        let extent = poly.extent();
        let r = extent * rng.range(0.01, 0.25);
        let tip = Fingertip::new(r).unwrap();
        for _ in 0..6 {
            let i = rng.below(poly.len());
            let t = rng.range(0.0, 1.0);
            let b = blocked(&poly, &tip, i);
            if b.iter()
                .any(|&[lo, hi]| (t - lo).abs() < 1e-2 || (t - hi).abs() < 1e-2)
            {
                continue;
            }
            let e = poly.edge(i);
            let out = [-e.alpha.cos(), -e.alpha.sin()];
            let p = e.point_at(t);
            let lib = reachable(&poly, &tip, i, t);
            if sweep_enters(&v, p, out, 0.97 * r, extent) {
                assert!(!lib, "edge {i}, t {t}, r {r}: the swept disc enters {v:?}");
            }
            if !lib {
                assert!(
                    sweep_enters(&v, p, out, 1.05 * r, extent),
                    "edge {i}, t {t}, r {r}: blocked, but the sweep is free in {v:?}"
                );
            }
            // The intervals are the complement of the blocked set.
            let in_free = reachable_intervals(&poly, &tip, i)
                .iter()
                .any(|&[lo, hi]| lo < t && t < hi);
            assert_eq!(in_free, lib, "edge {i}, t {t}");
            // A disc reaches no contact a point finger cannot.
            if lib {
                assert!(reach::reachable(&poly, i, t), "edge {i}, t {t}");
            }
            cases += 1;
            if lib {
                free += 1;
            } else {
                shadowed += 1;
            }
        }
    }
    assert!(
        free > 100 && shadowed > 100,
        "free {free}, shadowed {shadowed}"
    );
}

#[test]
fn a_synthesis_with_a_fingertip_touches_only_where_it_reaches() {
    let mut rng = Rng(0xf1a9_0002);
    let mut checked = 0;
    let mut shapes = 0;
    while checked < 12 {
        let (_, poly) = next_polygon(&mut rng, &mut shapes);
        let tip = Fingertip::new(poly.extent() * rng.range(0.02, 0.15)).unwrap();
        let rules = Rules {
            fingers: 3,
            mu: 0.5,
            reachable_only: true,
            fingertip: tip,
            time_limit: Some(20.0),
            ..Rules::default()
        };
        let a = synthesize(&poly, &rules).unwrap();
        if let Some(g) = &a.best {
            for c in &g.contacts {
                assert!(c.reachable, "{c:?}");
                assert!(reachable(&poly, &tip, c.edge, c.t), "{c:?}");
            }
        }
        checked += 1;
    }
}

/// The distance from point `q` to the segment from `a` to `b` (written here, apart from the
/// library's).
fn to_segment(q: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let s = (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    (q[0] - a[0] - s * dx).hypot(q[1] - a[1] - s * dy)
}

#[test]
fn obstacles_block_where_the_swept_region_meets_them() {
    let mut rng = Rng(0xf1a9_0003);
    let (mut free, mut shadowed, mut cases, mut shapes) = (0, 0, 0, 0);
    while cases < 1500 {
        let (v, poly) = next_polygon(&mut rng, &mut shapes);
        let extent = poly.extent();
        // Point fingers half the time, discs up to a fifth of the extent otherwise.
        let r = if shapes % 2 == 0 {
            0.0
        } else {
            extent * rng.range(0.01, 0.2)
        };
        let tip = Fingertip::new(r).unwrap();
        // A few segments around the object (they may cross it: only the approach matters).
        let segments: Vec<Vec<Point>> = (0..3)
            .map(|_| {
                let c = [rng.range(-2.0, 2.0) * extent, rng.range(-2.0, 2.0) * extent];
                let a = rng.range(0.0, 2.0 * PI);
                let l = extent * rng.range(0.2, 1.5);
                vec![c, [c[0] + l * a.cos(), c[1] + l * a.sin()]]
            })
            .collect();
        let obstacles = Obstacles::new(segments.clone()).unwrap();
        for _ in 0..10 {
            let i = rng.below(poly.len());
            let t = rng.range(0.0, 1.0);
            if !reachable(&poly, &tip, i, t) {
                // The object's own blocking is the test above's.
                assert!(!reachable_among(&poly, &tip, &obstacles, i, t));
                continue;
            }
            let b = blocked_among(&poly, &tip, &obstacles, i);
            if b.iter()
                .any(|&[lo, hi]| (t - lo).abs() < 1e-3 || (t - hi).abs() < 1e-3)
            {
                continue;
            }
            let e = poly.edge(i);
            let n = [-e.alpha.cos(), -e.alpha.sin()];
            let p = e.point_at(t);
            let c = [p[0] + r * n[0], p[1] + r * n[1]];
            let far = [c[0] + 20.0 * extent * n[0], c[1] + 20.0 * extent * n[1]];
            // The closest sampled point of any obstacle to the ray, and the sampling's step.
            let (mut closest, mut step) = (f64::INFINITY, 0.0f64);
            for seg in &segments {
                let k = 4000;
                let length = (seg[1][0] - seg[0][0]).hypot(seg[1][1] - seg[0][1]);
                step = step.max(length / k as f64);
                for j in 0..=k {
                    let s = j as f64 / k as f64;
                    let q = [
                        seg[0][0] + s * (seg[1][0] - seg[0][0]),
                        seg[0][1] + s * (seg[1][1] - seg[0][1]),
                    ];
                    closest = closest.min(to_segment(q, c, far));
                }
            }
            let lib = reachable_among(&poly, &tip, &obstacles, i, t);
            let slack = step + 1e-6 * extent;
            if closest < r - slack {
                assert!(
                    !lib,
                    "edge {i} t {t} r {r}: obstacle at {closest}, {segments:?} {v:?}"
                );
            } else if closest > r + slack {
                assert!(
                    lib,
                    "edge {i} t {t} r {r}: obstacles {closest} away, {segments:?} {v:?}"
                );
            } else {
                continue;
            }
            cases += 1;
            if lib {
                free += 1;
            } else {
                shadowed += 1;
            }
        }
    }
    assert!(
        free > 300 && shadowed > 150,
        "free {free}, shadowed {shadowed}"
    );
}
