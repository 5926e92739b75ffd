//! The fast path of `check_batch` (`metrics::exact_small`: the small hull with filtered
//! predicates) against the exact rational oracle of `common/mod.rs` and against the general
//! path (`metrics::exact::decide`), on the sets where a floating-point filter is most likely
//! to be wrong: thin sets (δ = 10⁻⁴ … 10⁻¹⁶), the origin within δ of a face, coplanar and
//! lattice sets (many exactly coplanar quadruples, exact zeros), repeated wrenches, and scales
//! far from one. Fixed seeds. Every decision equals the exact one, Q is within 10⁻⁹ of the
//! exact facet distance and within 10⁻¹¹ of the general path's, `uncertain` is the general
//! path's; and the fast path itself (not only its fallback) answers most sets.

use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::closure::cofactor_sign;
use grasp2d::metrics::exact::decide;
use grasp2d::metrics::exact_small::{fast_verdict, verdict, Verdict, SMALL};

mod common;
use common::{comb, frame, oracle, Rng, DELTAS};

/// Check one set; true when the fast path answered it.
fn agree(w: &[Wrench], what: &str) -> bool {
    let exact = oracle(w);
    let d = decide(w).unwrap_or_else(|e| panic!("{what}: {e}"));
    let v = verdict(w).unwrap_or_else(|e| panic!("{what}: {e}"));
    let fast = fast_verdict(w);
    if let Some(f) = fast {
        assert_eq!(f, v, "{what}: the fast answer is the answer");
    }
    assert_eq!(v.force_closure, exact.is_some(), "{what}: {w:?}");
    assert_eq!(v.force_closure, v.quality > 0.0, "{what}");
    assert_eq!(v.uncertain, d.uncertain, "{what}: {w:?}");
    assert!(
        (v.quality - d.quality).abs() <= 1e-11 * d.quality,
        "{what}: Q {} vs general {}: {w:?}",
        v.quality,
        d.quality
    );
    // (The oracle's Q² underflows for wrenches of size 1e-300: the decision is still checked.)
    if let Some(q2) = exact.filter(|q2| q2.is_normal()) {
        let q = q2.sqrt();
        let rel = (v.quality - q).abs() / q;
        assert!(rel < 1e-9, "{what}: Q {} vs exact {q}: {w:?}", v.quality);
    }
    if w.len() == 4 {
        let w4 = [w[0], w[1], w[2], w[3]];
        assert_eq!(
            cofactor_sign(&w4) != 0,
            v.force_closure,
            "{what}: cofactors"
        );
    }
    fast.is_some()
}

#[test]
fn thin_slabs_through_the_origin() {
    let mut rng = Rng(0x5a11_0001);
    let (mut fast, mut fc, mut total) = (0, 0, 0);
    for case in 0..420 {
        let delta = DELTAS[case % DELTAS.len()];
        let f = frame(&mut rng);
        let n = rng.int(4, 16);
        let offset = rng.range(-1.5, 1.5) * delta;
        let w: Vec<Wrench> = (0..n)
            .map(|_| {
                let (a, b) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
                comb(&f, a, b, offset + delta * rng.range(-1.0, 1.0))
            })
            .collect();
        fast += usize::from(agree(&w, &format!("slab {case} δ={delta:e}")));
        fc += usize::from(oracle(&w).is_some());
        total += 1;
    }
    eprintln!("fast path on {fast} of {total}; {fc} force closure");
    assert!(fc > 30 && fc < total - 30, "{fc}");
    // Thin down to 1e-10 of the scale the fast path decides (Q and the distance out are
    // above 2·10⁻¹²); below, most go to the general path by design.
    assert!(fast > total / 3, "{fast} of {total}");
}

#[test]
fn tetrahedra_with_the_origin_within_delta_of_a_face() {
    let mut rng = Rng(0x5a11_0002);
    let mut fast = 0;
    for case in 0..420 {
        let delta = DELTAS[case % DELTAS.len()];
        let f = frame(&mut rng);
        let h = delta * rng.range(-1.0, 1.0);
        let depth = if case % 2 == 0 { delta } else { 1.0 };
        let mut w = vec![
            comb(&f, rng.range(0.5, 1.0), rng.range(-0.2, 0.2), h),
            comb(&f, -0.5, rng.range(0.5, 1.0), h),
            comb(&f, -0.5, -rng.range(0.5, 1.0), h),
            comb(&f, rng.range(-0.1, 0.1), rng.range(-0.1, 0.1), h - depth),
        ];
        // Points on the near face and inside (0 to 8 of them).
        for _ in 0..rng.int(0, 8) {
            let t: [f64; 4] = std::array::from_fn(|_| rng.next());
            let on_face = rng.next() < 0.5;
            let s: f64 = t[..if on_face { 3 } else { 4 }].iter().sum();
            let mut p = [0.0; 3];
            for m in 0..if on_face { 3 } else { 4 } {
                for k in 0..3 {
                    p[k] += t[m] / s * w[m][k];
                }
            }
            w.push(p);
        }
        fast += usize::from(agree(&w, &format!("tetrahedron {case} δ={delta:e}")));
    }
    eprintln!("fast path on {fast} of 420");
    assert!(fast > 100, "{fast}");
}

/// Points of the lattice {−2, …, 2}³ (shifted by a half-integer for some sets, so that the
/// origin is off every lattice plane): exact zeros of every predicate, coplanar faces,
/// collinear triples, the origin exactly on facets.
#[test]
fn lattice_sets_coplanar_faces_and_exact_zeros() {
    let mut rng = Rng(0x5a11_0003);
    let mut fast = 0;
    for case in 0..600 {
        let n = rng.int(4, 20);
        let shift = if case % 3 == 0 { 0.5 } else { 0.0 };
        let w: Vec<Wrench> = (0..n)
            .map(|_| std::array::from_fn(|_| rng.int(0, 4) as f64 - 2.0 + shift))
            .collect();
        fast += usize::from(agree(&w, &format!("lattice {case}")));
    }
    eprintln!("fast path on {fast} of 600");
    assert!(fast > 200, "{fast}");
}

#[test]
fn flat_collinear_and_repeated_sets() {
    let mut rng = Rng(0x5a11_0004);
    for case in 0..300 {
        let f = frame(&mut rng);
        let n = rng.int(4, 16);
        let off = [0.0, 1e-300, 1e-12, 0.5][case % 4];
        let w: Vec<Wrench> = match case % 3 {
            // Coplanar (up to the rounding of comb): a plane through or near the origin.
            0 => (0..n)
                .map(|_| comb(&f, rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), off))
                .collect(),
            // Exactly coplanar: a coordinate plane.
            1 => (0..n)
                .map(|_| [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), off])
                .collect(),
            // Collinear.
            _ => (0..n)
                .map(|_| comb(&f, rng.range(-1.0, 1.0), off, 0.0))
                .collect(),
        };
        agree(&w, &format!("flat {case}"));
    }
    // Repeated wrenches: a random full set with every wrench given two to four times, and
    // a tetrahedron repeated up to 32 wrenches.
    for case in 0..200 {
        let k = rng.int(4, 8);
        let base: Vec<Wrench> = (0..k)
            .map(|_| {
                [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                ]
            })
            .collect();
        let mut w = Vec::new();
        for &b in &base {
            for _ in 0..rng.int(2, 4) {
                w.push(b);
            }
        }
        agree(&w, &format!("repeated {case}"));
    }
    let t = [
        [1.0, 0.0, 0.5],
        [-0.5, 0.8, 0.5],
        [-0.5, -0.8, 0.5],
        [0.0, 0.0, -1.0],
    ];
    let w: Vec<Wrench> = (0..SMALL).map(|i| t[i % 4]).collect();
    assert!(agree(&w, "tetrahedron × 8"));
}

#[test]
fn scales_far_from_one_and_the_size_limit() {
    let mut rng = Rng(0x5a11_0005);
    for case in 0..200 {
        let n = rng.int(4, 12);
        let s = [1e-300, 1e-150, 1e-20, 3.0, 1e11][case % 5];
        let w: Vec<Wrench> = (0..n)
            .map(|_| std::array::from_fn(|_| s * (rng.range(-1.0, 1.0) + 0.2)))
            .collect();
        agree(&w, &format!("scale {case} s={s:e}"));
    }
    // Components below 2⁻¹⁹⁰ of the largest beside ordinary ones: the general path.
    let w = [
        [1.0, 0.0, 1e-70],
        [-0.5, 0.8, 0.5],
        [-0.5, -0.8, 0.5],
        [0.0, 0.0, -1.0],
    ];
    assert!(!agree(&w, "tiny component"));
    // 17 to 32 wrenches on the fast path, 33 on the general one.
    for n in [17, 24, 32, 33] {
        let w: Vec<Wrench> = (0..n)
            .map(|_| {
                [
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                ]
            })
            .collect();
        assert_eq!(agree(&w, &format!("{n} wrenches")), n <= SMALL, "{n}");
    }
}

#[test]
fn the_fast_answer_is_none_or_right_on_bad_input() {
    assert_eq!(fast_verdict(&[[f64::NAN, 0.0, 0.0]; 4]), None);
    assert_eq!(fast_verdict(&[[f64::INFINITY, 0.0, 0.0]; 4]), None);
    assert_eq!(fast_verdict(&[[0.0; 3]; 4]), None);
    assert!(verdict(&[[0.0; 3]; 4]).unwrap().uncertain);
    let v: Verdict = verdict(&[[1.0, 2.0, 3.0]]).unwrap();
    assert!(!v.force_closure && !v.uncertain && v.quality == 0.0);
}

/// The small hull's start and insertion order (`geometry::small_hull`: four axis extremes,
/// then the points farthest first). Sets of 9–20 wrenches whose six axis extremes lie on one
/// plane z = e·x + c while the set does not (the other points are within h ≪ e of it): the
/// start falls back to the argmax choice among all points, and the fast path must still
/// answer. Then shuffled copies of random sets like `bench/check_batch.py`'s: the order
/// the points come in changes neither the decision nor Q (beyond the rounding of a face's
/// base vertex). Every set through `agree` (the exact oracle).
#[test]
fn start_and_insertion_order_of_the_small_hull() {
    let mut rng = Rng(0x5a11_0007);
    // (The fast path is asked to answer where h > 10⁻¹⁰: thinner sets put the origin within
    // 2·10⁻¹² of ∂P1, where the general path answers.)
    let (mut fast, mut thick, mut fc, total) = (0, 0, 0, 1200);
    for case in 0..total {
        let e = rng.range(1e-3, 1e-1) * if case % 2 == 0 { 1.0 } else { -1.0 };
        let h = e.abs() * DELTAS[case % 5];
        let c = [0.0, 0.5 * h, 3.0 * h][case % 3];
        let n = rng.int(9, 20);
        let mut w = vec![
            [1.0, 0.0, e + c],
            [-1.0, 0.0, -e + c],
            [0.0, 1.0, c],
            [0.0, -1.0, c],
        ];
        while w.len() < n {
            let (x, y) = (rng.range(-0.4, 0.4), rng.range(-0.4, 0.4));
            w.push([x, y, e * x + c + rng.range(-h, h)]);
        }
        // The extremes anywhere in the list.
        for i in (1..w.len()).rev() {
            w.swap(i, rng.int(0, i));
        }
        let answered = agree(&w, &format!("coplanar extremes {case}"));
        if h > 1e-10 {
            thick += 1;
            fast += usize::from(answered);
        }
        fc += usize::from(verdict(&w).unwrap().force_closure);
    }
    eprintln!("fast path on {fast} of {thick} (h > 1e-10; {total} sets), {fc} force closure");
    assert!(fast > thick * 9 / 10 && fc > 50, "{fast} {thick} {fc}");
    for case in 0..300 {
        let k = [9, 12, 16, 24, 32][case % 5];
        let (dx, dy) = (rng.range(-0.5, 0.5), rng.range(-0.5, 0.5));
        let mut w: Vec<Wrench> = (0..k)
            .map(|_| {
                [
                    rng.range(-1.0, 1.0) + dx,
                    rng.range(-1.0, 1.0) + dy,
                    rng.range(-1.0, 1.0),
                ]
            })
            .collect();
        agree(&w, &format!("bench-like {case}"));
        let first = verdict(&w).unwrap();
        for _ in 0..4 {
            for i in (1..w.len()).rev() {
                w.swap(i, rng.int(0, i));
            }
            let v = verdict(&w).unwrap();
            assert_eq!(
                (v.force_closure, v.uncertain),
                (first.force_closure, first.uncertain)
            );
            assert!((v.quality - first.quality).abs() <= 1e-13 * first.quality);
        }
    }
}
