//! The exact force-closure decision (`metrics::exact`, `metrics::check`) against an exact
//! rational oracle (`common/mod.rs`), independent of the production path: every f64 is an integer
//! times a power of two, so after one common shift each wrench is an integer vector
//! (`num-bigint`), and "origin strictly inside the hull" is decided by brute force over all
//! supporting planes through three of the points (every facet plane is one of them), with the
//! exact squared distance of the nearest facet plane (n·p)²/|n|² beside it.
//!
//! Sets: random (4–16 wrenches), thin (thickness δ = 10⁻⁴ … 10⁻¹⁶ in a random plane through or
//! near the origin), thin tetrahedra with the origin within δ of a face, and the four
//! frictionless wrenches with torques within δ of a plane through the origin on which the
//! force-closure LP once failed (issue 11). Fixed seeds. Every decision must equal the exact
//! one; Q must be within 10⁻⁹ (relative) of the exact facet distance. The fast path of
//! `check_batch` (`metrics::exact_small::verdict`) is held to the same on every set.

use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::check::check;
use grasp2d::metrics::closure::{closure_lp, cofactor_sign};
use grasp2d::metrics::exact::decide;
use grasp2d::metrics::exact_small::verdict;

mod common;
use common::{comb, frame, oracle, Rng, DELTAS};

/// Compare the production answers with the oracle on one set.
fn agree(w: &[Wrench], what: &str) {
    let exact = oracle(w);
    let d = decide(w).unwrap_or_else(|e| panic!("{what}: {e} on {w:?}"));
    let c = check(w).unwrap_or_else(|e| panic!("{what}: {e} on {w:?}"));
    assert_eq!(d.force_closure, exact.is_some(), "{what}: {w:?}");
    assert_eq!(c.force_closure, d.force_closure, "{what}");
    assert_eq!(c.force_closure, c.quality > 0.0, "{what}: {w:?}");
    let v = verdict(w).unwrap_or_else(|e| panic!("{what}: {e} on {w:?}"));
    assert_eq!(v.force_closure, d.force_closure, "{what}: verdict {w:?}");
    assert_eq!(v.uncertain, d.uncertain, "{what}: verdict {w:?}");
    assert!(
        (v.quality - d.quality).abs() <= 1e-11 * d.quality,
        "{what}: verdict Q {} vs {}: {w:?}",
        v.quality,
        d.quality
    );
    match exact {
        Some(q2) => {
            let q = q2.sqrt();
            let rel = (c.quality - q).abs() / q;
            assert!(
                rel < 1e-9,
                "{what}: Q {} vs exact {q} ({rel:e}): {w:?}",
                c.quality
            );
            let rel = (v.quality - q).abs() / q;
            assert!(rel < 1e-9, "{what}: verdict Q {} vs {q}: {w:?}", v.quality);
        }
        None => assert_eq!(c.quality, 0.0, "{what}"),
    }
    if w.len() == 4 {
        let w4: [Wrench; 4] = [w[0], w[1], w[2], w[3]];
        assert_eq!(
            cofactor_sign(&w4) != 0,
            exact.is_some(),
            "{what}: cofactors {w:?}"
        );
    }
}

#[test]
fn random_sets_agree_with_the_oracle() {
    let mut rng = Rng(0x5eed_0001);
    let (mut fc, mut not) = (0, 0);
    for case in 0..300 {
        let n = rng.int(4, 16);
        let shift = rng.range(-0.6, 0.6);
        let w: Vec<Wrench> = (0..n)
            .map(|_| {
                [
                    rng.range(-1.0, 1.0) + shift,
                    rng.range(-1.0, 1.0),
                    rng.range(-3.0, 3.0),
                ]
            })
            .collect();
        agree(&w, &format!("random {case}"));
        if oracle(&w).is_some() {
            fc += 1;
        } else {
            not += 1;
        }
    }
    assert!(fc > 50 && not > 50, "{fc} {not}");
}

#[test]
fn thin_sets_agree_with_the_oracle() {
    let mut rng = Rng(0x5eed_0002);
    let (mut fc, mut not) = (0, 0);
    for case in 0..280 {
        let delta = DELTAS[case % DELTAS.len()];
        let f = frame(&mut rng);
        let n = rng.int(4, 16);
        // The origin within δ of the two big faces, on either side of the slab's middle.
        let offset = rng.range(-1.5, 1.5) * delta;
        let w: Vec<Wrench> = (0..n)
            .map(|_| {
                comb(
                    &f,
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    offset + delta * rng.range(-1.0, 1.0),
                )
            })
            .collect();
        agree(&w, &format!("thin {case} δ={delta:e}"));
        if oracle(&w).is_some() {
            fc += 1;
        } else {
            not += 1;
        }
    }
    eprintln!("{fc} force closure, {not} not");
    assert!(fc > 20 && not > 20, "{fc} {not}");
}

#[test]
fn thin_tetrahedra_with_the_origin_near_a_face() {
    let mut rng = Rng(0x5eed_0003);
    let (mut fc, mut not) = (0, 0);
    for case in 0..350 {
        let delta = DELTAS[case % DELTAS.len()];
        let f = frame(&mut rng);
        // A face at height h = ±δ·u over the origin, the apex below it at depth ~δ or ~1.
        let h = delta * rng.range(-1.0, 1.0);
        let depth = if case % 2 == 0 { delta } else { 1.0 };
        let mut w = vec![
            comb(&f, rng.range(0.5, 1.0), rng.range(-0.2, 0.2), h),
            comb(&f, -0.5, rng.range(0.5, 1.0), h),
            comb(&f, -0.5, -rng.range(0.5, 1.0), h),
            comb(&f, rng.range(-0.1, 0.1), rng.range(-0.1, 0.1), h - depth),
        ];
        // Extra points inside for some of them.
        let extra = rng.int(0, 3);
        for _ in 0..extra {
            let t: [f64; 4] = std::array::from_fn(|_| rng.next());
            let s: f64 = t.iter().sum();
            let mut p = [0.0; 3];
            for (m, tm) in t.iter().enumerate() {
                for k in 0..3 {
                    p[k] += tm / s * w[m][k];
                }
            }
            w.push(p);
        }
        agree(&w, &format!("tetrahedron {case} δ={delta:e}"));
        if oracle(&w).is_some() {
            fc += 1;
        } else {
            not += 1;
        }
    }
    eprintln!("{fc} force closure, {not} not");
    assert!(fc > 20 && not > 20, "{fc} {not}");
}

/// Ten sets of four frictionless wrenches (cos θ, sin θ, τ), θ near the four quarter turns,
/// on which the force-closure LP fails ("dual simplex: no var can repair row …"): one torque
/// within δ = 10⁻³⁰ … 10⁻³⁰⁰ of the plane τ = 0 beside torques of order one. (Found with a
/// fixed seed; the issue's own ten sets were not published, and its description — every torque
/// within δ of a plane through the origin — gave no LP failure here, see
/// `sets_near_a_plane_through_the_origin`.)
const LP_FAILURES: [[Wrench; 4]; 10] = [
    [
        [0.9826200358668873, 0.18562829825475735, 0.5511266517539379],
        [
            0.5771452704884079,
            0.8166414983044044,
            -5.9679184081397505e-62,
        ],
        [-0.9169436607005952, 0.3990166952659897, 0.263902282139576],
        [
            0.08970732464857564,
            -0.9959681701261316,
            0.15306485895781052,
        ],
    ],
    [
        [0.9690312677926158, 0.24693805304212574, 0.2267550303331376],
        [
            0.46515578700148263,
            0.8852288369789088,
            6.292874761232064e-101,
        ],
        [
            -0.8876860763984019,
            0.46044916089445803,
            -0.0029851381249756948,
        ],
        [
            -0.14434171315234465,
            -0.9895279025091946,
            0.44040975781916614,
        ],
    ],
    [
        [
            0.9812764529369266,
            -0.19260457655913493,
            -0.03338749334446511,
        ],
        [
            0.629800443844004,
            0.7767569767526362,
            3.386526664107355e-151,
        ],
        [
            -0.9802789477015363,
            -0.19761878628604246,
            -0.16137183896197538,
        ],
        [
            0.37873108446483783,
            -0.9255067615420688,
            0.34125726191334427,
        ],
    ],
    [
        [0.9647798446930266, -0.2630586460736456, 0.4632390179333765],
        [
            0.49990976018599687,
            0.8660774974970653,
            3.252437091650698e-201,
        ],
        [
            -0.8202918319022495,
            -0.5719451988735036,
            -0.5174485252848653,
        ],
        [0.5146827899992803, -0.8573806772248583, 0.9894562804593383],
    ],
    [
        [
            0.9892478437051709,
            -0.14624877341253023,
            0.33220069240283223,
        ],
        [
            -0.24590991511026522,
            0.969292687298559,
            9.240327871522421e-301,
        ],
        [-0.919126802078586, -0.39396182772039195, 0.8622607713302428],
        [
            -0.5061406066850365,
            -0.8624509761514003,
            -0.6865598094275143,
        ],
    ],
    [
        [0.7687086814403097, 0.6395990643194378, 0.29633987311337795],
        [-0.3683548819850088, 0.92968525906234, 8.024489181656879e-32],
        [
            -0.9995991876358589,
            0.028310140899171773,
            -0.8835194918144949,
        ],
        [
            -0.32080377894398815,
            -0.9471456780322955,
            0.5027243903167078,
        ],
    ],
    [
        [
            0.9590375303241515,
            -0.28327904163519085,
            -0.6046050919806567,
        ],
        [
            -0.5390351903684181,
            0.8422832442501057,
            -5.979802042757284e-301,
        ],
        [
            -0.9786196493781621,
            0.20567834560537207,
            -0.5603997334454991,
        ],
        [
            -0.27522584384851734,
            -0.961379599782454,
            -0.19084984782357406,
        ],
    ],
    [
        [0.8848893674674492, 0.46580125305011555, 0.5608385278896499],
        [
            0.6072135776743058,
            0.7945386529854729,
            -2.1705672242271997e-31,
        ],
        [
            -0.9999557171704199,
            0.009410828772814463,
            0.3515266477055907,
        ],
        [
            -0.21149266428998886,
            -0.9773795848857915,
            0.1364948255806666,
        ],
    ],
    [
        [
            0.9968043562510233,
            -0.07988163342710905,
            -0.9873811276710245,
        ],
        [
            0.5758288602272237,
            0.8175702561428079,
            6.631018551417267e-61,
        ],
        [
            -0.9984144178382752,
            -0.056290765252018614,
            0.5220590784867636,
        ],
        [-0.6190751171069158, -0.785331776626324, 0.18488685404563765],
    ],
    [
        [0.9324671929490835, 0.3612546665077929, 0.20226935505167054],
        [
            0.4472164370877758,
            0.8944257702003646,
            5.3037937623439524e-101,
        ],
        [
            -0.9172545009950263,
            -0.3983016198866952,
            -0.8883154066091801,
        ],
        [0.3707425905502464, -0.9287356629052705, 0.33600767693716516],
    ],
];

#[test]
fn the_lp_failures_are_answered_exactly() {
    for (i, w) in LP_FAILURES.iter().enumerate() {
        agree(w, &format!("LP failure {i}"));
        let c = check(w).unwrap();
        assert_eq!(c.uncertain, c.quality < 1e-12 && c.force_closure, "{i}");
    }
    let fc = LP_FAILURES
        .iter()
        .filter(|w| oracle(&w[..]).is_some())
        .count();
    assert!(fc > 0 && fc < 10, "{fc}");
}

/// Four frictionless wrenches (cos θ, sin θ, τ) with τ within δ of the plane τ = a f_x + b f_y
/// through the origin: the family where the force-closure LP failed (issue 11).
fn near_plane(rng: &mut Rng, delta: f64) -> Vec<Wrench> {
    let (a, b) = (rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
    (0..4)
        .map(|m| {
            let th = std::f64::consts::FRAC_PI_2 * m as f64 + rng.range(-0.7, 0.7);
            let (fx, fy) = (th.cos(), th.sin());
            [fx, fy, a * fx + b * fy + delta * rng.range(-1.0, 1.0)]
        })
        .collect()
}

#[test]
fn sets_near_a_plane_through_the_origin() {
    let mut rng = Rng(0x5eed_0004);
    let mut lp_failures = 0;
    for case in 0..2000 {
        let delta = DELTAS[case % DELTAS.len()];
        let w = near_plane(&mut rng, delta);
        if closure_lp(&w).is_err() {
            lp_failures += 1;
        }
        agree(&w, &format!("near plane {case} δ={delta:e}"));
    }
    eprintln!("the LP failed on {lp_failures} of 2000 sets; check answered them all");
}
