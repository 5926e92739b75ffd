//! The sweep against the brute force written here: every pair of edges of different rings in
//! the order of the errors (the later ring, then the earlier one), then each hole's first vertex
//! by winding number, on thousands of random ring sets (crossing, touching at grid points,
//! nested, outside) with fixed seeds; and a timing of adversarial outlines (run with
//! `cargo test -p grasp2d --release --lib sweep_timing -- --ignored --nocapture`; no time is
//! asserted).

use crate::error::Result;
use crate::geometry::holes::check_holes;
use crate::geometry::point::Point;
use crate::geometry::simplicity::check_ring;
use crate::geometry::simplicity::segments_intersect;
use crate::test_rng::Rng;
use crate::tolerances::TOUCH;
use crate::Error;

fn extent_of(v: &[Point]) -> (f64, Point) {
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in v {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    ((hi[0] - lo[0]).max(hi[1] - lo[1]), lo)
}

/// Winding number of ring `v` about `p` (Sunday's crossing rule, an orientation test).
fn winding(v: &[Point], p: Point) -> i32 {
    let n = v.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (v[i], v[(i + 1) % n]);
        let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
        if a[1] <= p[1] && b[1] > p[1] && side > 0.0 {
            w += 1;
        } else if a[1] > p[1] && b[1] <= p[1] && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// What check_holes must answer, by brute force over all pairs.
fn brute(exterior: &[Point], holes: &[Vec<Point>], extent: f64) -> Result<()> {
    let eps = extent * extent * TOUCH;
    let mut rings: Vec<&[Point]> = vec![exterior];
    rings.extend(holes.iter().map(Vec::as_slice));
    let meet = |r: &[Point], s: &[Point]| {
        (0..r.len()).any(|i| {
            (0..s.len()).any(|j| {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                let (c, d) = (s[j], s[(j + 1) % s.len()]);
                segments_intersect(a, b, c, d, eps)
            })
        })
    };
    for b in 1..rings.len() {
        for a in 0..b {
            if meet(rings[a], rings[b]) {
                let other = if a == 0 {
                    "the exterior".to_string()
                } else {
                    format!("polygon.holes[{}]", a - 1)
                };
                return Err(Error::invalid(
                    format!("polygon.holes[{}]", b - 1),
                    format!("crosses or touches {other} (holes must lie strictly inside the exterior, apart from each other)"),
                ));
            }
        }
    }
    for (k, h) in holes.iter().enumerate() {
        if winding(exterior, h[0]) == 0 {
            return Err(Error::invalid(
                format!("polygon.holes[{k}]"),
                "lies outside the exterior",
            ));
        }
        for (l, g) in holes.iter().enumerate() {
            if l != k && winding(g, h[0]) != 0 {
                return Err(Error::invalid(
                    format!("polygon.holes[{k}]"),
                    format!("lies inside polygon.holes[{l}] (holes must be disjoint)"),
                ));
            }
        }
    }
    Ok(())
}

/// A star-shaped ring about `c` (simple), either orientation, optionally on a grid of `grid`.
fn star(rng: &mut Rng, c: Point, r_lo: f64, r_hi: f64, grid: Option<f64>) -> Vec<Point> {
    let n = 3 + (rng.next() * 12.0) as usize;
    let mut v: Vec<Point> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * (k as f64 + rng.range(-0.3, 0.3)) / n as f64;
            let r = rng.range(r_lo, r_hi);
            let p = [c[0] + r * a.cos(), c[1] + r * a.sin()];
            grid.map_or(p, |g| [(p[0] / g).round() * g, (p[1] / g).round() * g])
        })
        .collect();
    if rng.next() < 0.5 {
        v.reverse();
    }
    v
}

/// An axis-aligned rectangle on the integer grid: exact touches and collinear overlaps.
fn rect(rng: &mut Rng, size: f64) -> Vec<Point> {
    let x0 = (rng.next() * size).floor();
    let y0 = (rng.next() * size).floor();
    let w = 1.0 + (rng.next() * size / 3.0).floor();
    let h = 1.0 + (rng.next() * size / 3.0).floor();
    let v = vec![[x0, y0], [x0 + w, y0], [x0 + w, y0 + h], [x0, y0 + h]];
    if rng.next() < 0.5 {
        v.into_iter().rev().collect()
    } else {
        v
    }
}

#[test]
fn sweep_answers_as_the_brute_force() {
    const CASES: usize = 4000;
    let mut rng = Rng::new(10);
    let (mut ok, mut meet, mut outside, mut nested, mut checked) = (0, 0, 0, 0, 0);
    for case in 0..CASES {
        let mode = case % 4;
        let (exterior, holes): (Vec<Point>, Vec<Vec<Point>>) = if mode == 3 {
            // Holes in and around a big hole: nested, crossing it, apart.
            let ext = star(&mut rng, [0.0, 0.0], 8.0, 10.0, None);
            let c = [rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)];
            let mut holes = vec![star(&mut rng, c, 3.0, 4.0, None)];
            for _ in 0..(1 + (rng.next() * 4.0) as usize) {
                let d = [c[0] + rng.range(-4.0, 4.0), c[1] + rng.range(-4.0, 4.0)];
                let small = star(&mut rng, d, 0.2, 0.8, None);
                let at = (rng.next() * (holes.len() + 1) as f64) as usize;
                holes.insert(at.min(holes.len()), small);
            }
            (ext, holes)
        } else if mode == 2 {
            let ext = vec![[0.0, 0.0], [12.0, 0.0], [12.0, 12.0], [0.0, 12.0]];
            let k = (rng.next() * 6.0) as usize;
            (ext, (0..k).map(|_| rect(&mut rng, 12.0)).collect())
        } else {
            let grid = (mode == 1).then_some(0.5);
            let ext = star(&mut rng, [0.0, 0.0], 6.0, 10.0, grid);
            let k = (rng.next() * 7.0) as usize;
            let holes = (0..k)
                .map(|_| {
                    let c = [rng.range(-11.0, 11.0), rng.range(-11.0, 11.0)];
                    let r = rng.range(0.5, 4.0);
                    star(&mut rng, c, 0.4 * r, r, grid)
                })
                .collect();
            (ext, holes)
        };
        let (extent, min) = extent_of(&exterior);
        if check_ring(&exterior, "polygon", extent, min).is_err()
            || holes
                .iter()
                .any(|h| check_ring(h, "polygon.holes[0]", extent, min).is_err())
        {
            continue;
        }
        checked += 1;
        let want = brute(&exterior, &holes, extent);
        let got = check_holes(&exterior, &holes, extent);
        assert_eq!(got, want, "case {case}: {exterior:?} {holes:?}");
        match want {
            Ok(()) => ok += 1,
            Err(e) if e.to_string().contains("crosses") => meet += 1,
            Err(e) if e.to_string().contains("outside") => outside += 1,
            Err(_) => nested += 1,
        }
    }
    // Every answer is exercised often.
    println!("{checked} checked: {ok} ok, {meet} meet, {outside} outside, {nested} nested");
    let enough = checked / 50;
    assert!(
        ok > enough && meet > enough && outside > enough && nested > enough,
        "{checked} checked: {ok} ok, {meet} meet, {outside} outside, {nested} nested"
    );
}

/// Adversarial for the sweep over x-intervals it replaced: `slots` long thin holes stacked in
/// a rectangle, every edge spanning almost the whole width (4 + 4·slots vertices).
fn slots(slots: usize) -> (Vec<Point>, Vec<Vec<Point>>) {
    let height = 4.0 * slots as f64 + 4.0;
    let exterior = vec![[0.0, 0.0], [100.0, 0.0], [100.0, height], [0.0, height]];
    let holes = (0..slots)
        .map(|i| {
            let y = 4.0 * i as f64 + 2.0;
            vec![[1.0, y], [1.0, y + 1.0], [99.0, y + 1.0], [99.0, y]]
        })
        .collect();
    (exterior, holes)
}

#[test]
fn slots_are_apart_and_a_crossing_slot_is_named() {
    let (ext, mut holes) = slots(300);
    let (extent, _) = extent_of(&ext);
    assert_eq!(check_holes(&ext, &holes, extent), Ok(()));
    holes[217][2][0] = 100.5; // crosses the exterior's right side
    holes[217][3][0] = 100.5;
    let e = check_holes(&ext, &holes, extent).unwrap_err().to_string();
    assert!(
        e.starts_with("polygon.holes[217]: crosses or touches the exterior"),
        "{e}"
    );
    assert_eq!(
        check_holes(&ext, &holes, extent),
        brute(&ext, &holes, extent)
    );
    let (ext, mut holes) = slots(300);
    let triangle = vec![[2.0, 162.2], [3.0, 162.2], [3.0, 162.8]]; // inside slot 40
    holes.push(triangle.clone());
    let e = check_holes(&ext, &holes, extent).unwrap_err().to_string();
    assert!(
        e.starts_with("polygon.holes[300]: lies inside polygon.holes[40]"),
        "{e}"
    );
    holes.pop();
    holes.insert(0, triangle);
    let e = check_holes(&ext, &holes, extent).unwrap_err().to_string();
    assert!(
        e.starts_with("polygon.holes[0]: lies inside polygon.holes[41]"),
        "{e}"
    );
    assert_eq!(
        check_holes(&ext, &holes, extent),
        brute(&ext, &holes, extent)
    );
    holes[0] = vec![[20.0, -5.0], [21.0, -5.0], [21.0, -4.0]]; // below the exterior
    let e = check_holes(&ext, &holes, extent).unwrap_err().to_string();
    assert!(e.starts_with("polygon.holes[0]: lies outside"), "{e}");
}

/// The check before the sweep, for the timing: the x-interval sweep and the even–odd loops
/// over every pair of rings.
fn interval_check(exterior: &[Point], holes: &[Vec<Point>], extent: f64) -> bool {
    let mut rings: Vec<&[Point]> = vec![exterior];
    rings.extend(holes.iter().map(Vec::as_slice));
    let eps = extent * extent * TOUCH;
    if crate::geometry::holes::first_meeting_rings(&rings, eps, extent * 1e-10).is_some() {
        return false;
    }
    holes.iter().enumerate().all(|(k, h)| {
        winding(exterior, h[0]) != 0
            && holes
                .iter()
                .enumerate()
                .all(|(l, g)| l == k || winding(g, h[0]) == 0)
    })
}

#[test]
#[ignore = "a timing, not a test: run with --release --ignored --nocapture"]
fn sweep_timing() {
    use std::time::Instant;
    for n in [2_500, 5_000, 25_000, 250_000] {
        let (ext, holes) = slots(n);
        let (extent, _) = extent_of(&ext);
        let vertices = 4 + 4 * n;
        let t = Instant::now();
        let ok = check_holes(&ext, &holes, extent).is_ok();
        let sweep = t.elapsed().as_secs_f64();
        let mut crossing = holes.clone();
        crossing[n - 1][2][0] = 100.5;
        crossing[n - 1][3][0] = 100.5;
        let t = Instant::now();
        let bad = check_holes(&ext, &crossing, extent).is_err();
        let error = t.elapsed().as_secs_f64();
        let old = if n <= 25_000 {
            let t = Instant::now();
            assert!(interval_check(&ext, &holes, extent));
            format!("{:.3} s", t.elapsed().as_secs_f64())
        } else {
            "not run (quadratic)".to_string()
        };
        assert!(ok && bad);
        println!(
            "{vertices} vertices ({n} slots): sweep {sweep:.3} s, with a crossing {error:.3} s; \
             x-interval sweep + even-odd loops {old}"
        );
    }
}
