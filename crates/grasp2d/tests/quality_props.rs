//! Properties of the Ferrari–Canny quality (paper 000, eq. 1–2 and 12, Lemma 1).
//!
//! The hull-based `quality` is checked against an independent O(N⁴) brute force: every
//! triple of wrenches whose plane has all the others on one side is a facet plane of P1,
//! and Q is the smallest such distance when the origin is strictly inside all of them.
//! Sets are small (N = 4..12) and include integer-grid points, which make duplicates,
//! coplanar subsets and an origin exactly on a face common. Seeds are fixed.

use grasp2d::fourth_finger::force_space::q_f;
use grasp2d::geometry::wrench::wrench;
use grasp2d::metrics::quality::{quality, tetrahedron_faces, tetrahedron_quality};
use grasp2d::Wrench;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use robust::{orient2d, orient3d, Coord, Coord3D};
use std::f64::consts::PI;

fn config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

fn c3(p: Wrench) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

fn collinear(a: Wrench, b: Wrench, c: Wrench) -> bool {
    [(0, 1), (1, 2), (0, 2)].iter().all(|&(i, j)| {
        let p = |w: Wrench| Coord { x: w[i], y: w[j] };
        orient2d(p(a), p(b), p(c)) == 0.0
    })
}

/// |det(a, b, c)| / |(b − a) × (c − a)|: the textbook plane distance.
fn plane_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    (n[0] * a[0] + n[1] * a[1] + n[2] * a[2]).abs()
        / (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

/// Q by enumerating all candidate facet planes (O(N⁴)), with exact sides.
fn brute_quality(p: &[Wrench]) -> f64 {
    let n = p.len();
    let mut full = false;
    let mut q = f64::INFINITY;
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                if collinear(p[i], p[j], p[k]) {
                    continue;
                }
                let (mut pos, mut neg) = (0, 0);
                for &r in p {
                    let o = orient3d(c3(p[i]), c3(p[j]), c3(p[k]), c3(r));
                    if o > 0.0 {
                        pos += 1;
                    } else if o < 0.0 {
                        neg += 1;
                    }
                }
                if (pos > 0 && neg > 0) || pos + neg == 0 {
                    continue; // not supporting, or every point on this plane
                }
                full = true;
                let o = orient3d(c3(p[i]), c3(p[j]), c3(p[k]), c3([0.0; 3]));
                let inside = if pos > 0 { o > 0.0 } else { o < 0.0 };
                if !inside {
                    return 0.0;
                }
                q = q.min(plane_distance(p[i], p[j], p[k]));
            }
        }
    }
    if full {
        q
    } else {
        0.0
    }
}

/// Q_f by brute force in the force plane: chords of the unit-circle points with all the
/// others on one side.
fn brute_force_space(alphas: &[f64]) -> f64 {
    let f: Vec<[f64; 2]> = alphas.iter().map(|a| [a.cos(), a.sin()]).collect();
    let c = |p: [f64; 2]| Coord { x: p[0], y: p[1] };
    let mut q = f64::INFINITY;
    let mut any = false;
    for i in 0..f.len() {
        for j in 0..f.len() {
            if f[i] == f[j] {
                continue;
            }
            if f.iter().any(|&r| orient2d(c(f[i]), c(f[j]), c(r)) < 0.0) {
                continue;
            }
            any = true;
            if orient2d(c(f[i]), c(f[j]), c([0.0, 0.0])) <= 0.0 {
                return 0.0;
            }
            let d = [f[j][0] - f[i][0], f[j][1] - f[i][1]];
            let dist = (f[i][0] * d[1] - f[i][1] * d[0]).abs() / d[0].hypot(d[1]);
            q = q.min(dist);
        }
    }
    if any {
        q
    } else {
        0.0
    }
}

fn close(a: f64, b: f64) -> bool {
    (a == 0.0) == (b == 0.0) && (a - b).abs() <= 1e-10 * (1.0 + a.abs().max(b.abs()))
}

/// Points in a box around the origin, offset so the origin is inside about half the time.
fn float_set() -> impl Strategy<Value = Vec<Wrench>> {
    (
        prop::collection::vec(prop::array::uniform3(-1.0..1.0f64), 4..=12),
        prop::array::uniform3(-0.5..0.5f64),
    )
        .prop_map(|(v, off)| {
            v.into_iter()
                .map(|p| [p[0] + off[0], p[1] + off[1], p[2] + off[2]])
                .collect()
        })
}

/// Integer points of {−2..2}³ (scaled by 1/2 or 3): duplicates, coplanar and collinear
/// subsets, and the origin on faces, edges and vertices are all frequent.
fn grid_set() -> impl Strategy<Value = Vec<Wrench>> {
    (
        prop::collection::vec(prop::array::uniform3(-2i32..=2), 4..=12),
        prop::sample::select(vec![0.5, 1.0, 3.0]),
    )
        .prop_map(|(v, s)| v.into_iter().map(|p| p.map(|x| x as f64 * s)).collect())
}

/// Points on a few planes (z ∈ {−1, 0.25, 1}) and a few vertical lines: coplanar subsets
/// with general coordinates.
fn layered_set() -> impl Strategy<Value = Vec<Wrench>> {
    prop::collection::vec(
        (
            -1.0..1.0f64,
            -1.0..1.0f64,
            prop::sample::select(vec![-1.0, 0.25, 1.0]),
            any::<bool>(),
        ),
        4..=12,
    )
    .prop_map(|v| {
        v.into_iter()
            .map(|(x, y, z, snap)| {
                if snap {
                    [(x * 2.0).round() / 2.0, (y * 2.0).round() / 2.0, z]
                } else {
                    [x, y, z]
                }
            })
            .collect()
    })
}

/// A triangle through the origin (its centroid) and points on one side of its plane:
/// the origin is on the boundary of P1, Q = 0.
fn origin_on_face() -> impl Strategy<Value = Vec<Wrench>> {
    (
        prop::array::uniform3(-3i32..=3),
        prop::array::uniform3(-3i32..=3),
        prop::collection::vec(prop::array::uniform3(-3i32..=3), 1..=9),
    )
        .prop_map(|(a, b, rest)| {
            let a = a.map(f64::from);
            let b = b.map(f64::from);
            let c = [-a[0] - b[0], -a[1] - b[1], -a[2] - b[2]];
            let n = [
                (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
                (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
                (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]),
            ];
            (a, b, c, n, rest)
        })
        .prop_filter("the triangle must span a plane", |t| t.3 != [0.0; 3])
        .prop_map(|(a, b, c, n, rest)| {
            let mut v = vec![a, b, c];
            for r in rest {
                let r = r.map(f64::from);
                let side = n[0] * r[0] + n[1] * r[1] + n[2] * r[2];
                v.push(if side > 0.0 { r.map(|x| -x) } else { r });
            }
            v
        })
}

fn any_set() -> impl Strategy<Value = Vec<Wrench>> {
    prop_oneof![float_set(), grid_set(), layered_set(), origin_on_face()]
}

proptest! {
    #![proptest_config(config(3000, 0x5eed_0001))]

    #[test]
    fn quality_matches_brute_force_on_floats(p in float_set()) {
        let q = quality(&p).unwrap();
        let b = brute_quality(&p);
        prop_assert!(close(q, b), "hull {q} brute {b} for {p:?}");
    }

    #[test]
    fn quality_matches_brute_force_on_grids(p in grid_set()) {
        let q = quality(&p).unwrap();
        let b = brute_quality(&p);
        prop_assert!(close(q, b), "hull {q} brute {b} for {p:?}");
    }

    #[test]
    fn quality_matches_brute_force_on_layers(p in layered_set()) {
        let q = quality(&p).unwrap();
        let b = brute_quality(&p);
        prop_assert!(close(q, b), "hull {q} brute {b} for {p:?}");
    }
}

proptest! {
    #![proptest_config(config(2000, 0x5eed_0002))]

    #[test]
    fn origin_on_a_face_gives_zero(p in origin_on_face()) {
        prop_assert_eq!(quality(&p).unwrap(), 0.0);
        prop_assert_eq!(brute_quality(&p), 0.0);
    }

    #[test]
    fn tetrahedron_quality_equals_quality(
        p in prop_oneof![
            prop::array::uniform4(prop::array::uniform3(-1.0..1.0f64)),
            prop::array::uniform4(prop::array::uniform3(-1i32..=1)).prop_map(|a| a.map(|p| p.map(f64::from))),
        ]
    ) {
        let t = tetrahedron_quality(&p);
        prop_assert_eq!(t, quality(&p).unwrap());
        let f = tetrahedron_faces(&p);
        prop_assert!(f.iter().all(|d| d.is_finite() && *d >= 0.0));
        if t > 0.0 {
            let m = f.iter().copied().fold(f64::INFINITY, f64::min);
            prop_assert_eq!(t, m);
        }
    }

    #[test]
    fn lemma_1_q_at_most_q_f(
        fingers in prop::collection::vec((0.0..2.0 * PI, -3.0..3.0f64), 3..=10),
        lambda in prop::sample::select(vec![0.5, 1.0, 2.0]),
    ) {
        let alphas: Vec<f64> = fingers.iter().map(|f| f.0).collect();
        let w: Vec<Wrench> = fingers.iter().map(|&(a, t)| wrench(a, t, lambda)).collect();
        let q = quality(&w).unwrap();
        let qf = q_f(&alphas);
        prop_assert!(q <= qf + 1e-12, "Q {q} > Q_f {qf}");
        let b = brute_force_space(&alphas);
        prop_assert!((qf - b).abs() <= 1e-12 || (qf == 0.0 && b < 1e-12), "Q_f {qf} brute {b}");
    }

    #[test]
    fn permutation_invariant(
        (p, perm) in any_set().prop_flat_map(|p| {
            let n = p.len();
            (Just(p), Just((0..n).collect::<Vec<_>>()).prop_shuffle())
        })
    ) {
        let shuffled: Vec<Wrench> = perm.iter().map(|&i| p[i]).collect();
        let a = quality(&p).unwrap();
        let b = quality(&shuffled).unwrap();
        prop_assert!(close(a, b), "{a} vs {b}");
    }

    #[test]
    fn power_of_two_scaling_is_exact(p in any_set(), k in -600i32..600) {
        let s = 2f64.powi(k);
        let scaled: Vec<Wrench> = p.iter().map(|w| w.map(|x| x * s)).collect();
        prop_assert_eq!(quality(&scaled).unwrap(), quality(&p).unwrap() * s);
    }

    #[test]
    fn arbitrary_floats_never_panic(
        p in prop::collection::vec(prop::array::uniform3(any::<f64>()), 0..=16)
    ) {
        let finite = p.iter().flatten().all(|x| x.is_finite());
        match quality(&p) {
            Ok(q) => prop_assert!(finite && q.is_finite() && q >= 0.0),
            Err(e) => prop_assert!(!finite && e.to_string().starts_with("wrenches[")),
        }
    }
}

proptest! {
    #![proptest_config(config(3000, 0x5eed_0003))]

    /// Coordinates spanning 10^-300..10^300 (and zeros): the hull must stay consistent
    /// (an inconsistent hull would surface as `Err(Solver)`), and Q ≤ max |coordinate|.
    #[test]
    fn wide_dynamic_range_is_handled(
        p in prop::collection::vec(
            prop::array::uniform3(prop_oneof![
                Just(0.0),
                (-1.0..1.0f64, -300i32..300).prop_map(|(m, e)| m * 10f64.powi(e)),
            ]),
            4..=16,
        )
    ) {
        let q = quality(&p).unwrap();
        let m = p.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
        prop_assert!(q.is_finite() && q >= 0.0 && q <= m);
    }
}

/// Large N: duplicates of a hull with many coplanar points still match the brute force
/// of its distinct extreme set (cube grid: only the 6 faces at distance 1 matter).
#[test]
fn dense_grid_cube() {
    let mut p = Vec::new();
    for x in -3..=3 {
        for y in -3..=3 {
            for z in -3..=3 {
                p.push([x as f64 / 3.0, y as f64 / 3.0, z as f64 / 3.0]);
            }
        }
    }
    p.extend(p.clone());
    assert_eq!(quality(&p).unwrap(), 1.0);
}
