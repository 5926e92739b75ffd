//! A certified bound is a proof, so it cannot depend on the unit of length (issue 20, item 0).
//! With λ = 1/r_max the optimum Q of an outline is the same at every scale (τ scales with the
//! length, λ with its inverse), so every certified upper bound of every scaled copy must be at
//! least the best grasp found at any scale. Two certificates of the facet bound broke this
//! (their LP was solved in the polygon's unit and returned no weight for boxes far from unit
//! width); both outlines are here, with random outlines at scales 10⁻⁴ … 10⁴.

use grasp2d::geometry::units::auto_lambda;
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::Polygon;

mod brute;
use brute::{next, random_star};

const SCALES: [f64; 5] = [1e-4, 1e-2, 1.0, 1e2, 1e4];

/// Every certified bound over the scaled copies is at least the best Q found over them all,
/// and every certified answer is within its tolerance of that best. Returns the best Q.
/// None when some scaled copy is not a valid polygon (the generator's rare near-collinear
/// stars), so that every case compares the same outline at every scale.
fn check_scales(outline: &[[f64; 2]], rules: Rules, what: &str) -> Option<f64> {
    let mut polys = Vec::new();
    for s in SCALES {
        let scaled: Vec<[f64; 2]> = outline.iter().map(|p| [p[0] * s, p[1] * s]).collect();
        polys.push((s, Polygon::new(scaled, None).ok()?));
    }
    let mut answers = Vec::new();
    for (s, poly) in polys {
        let lambda = auto_lambda(&poly).expect("lambda");
        let a = synthesize(
            &poly,
            &Rules {
                lambda,
                ..rules.clone()
            },
        )
        .expect("synthesis");
        answers.push((s, a));
    }
    let best = answers.iter().map(|(_, a)| a.quality).fold(0.0, f64::max);
    for (s, a) in &answers {
        // Rounding makes the copies differ by a few ulps of their terms, never by 10⁻⁹.
        assert!(
            a.upper_bound >= best * (1.0 - 1e-9),
            "{what}, scale {s}: certified={} bound {} below a grasp of Q {best} at another \
             scale ({outline:?})",
            a.certified,
            a.upper_bound
        );
        if a.certified {
            assert!(
                a.quality >= best * (1.0 - rules.tolerance) * (1.0 - 1e-9),
                "{what}, scale {s}: certified Q {} but Q {best} exists ({outline:?})",
                a.quality
            );
        }
    }
    Some(best)
}

/// The two outlines of the issue: four fingers with μ 0.2 (the certificate said 0.364458, a
/// grasp of 0.403651 exists) and three fingers with μ 2 (0.255460 against 0.415561).
#[test]
fn the_issues_false_certificates() {
    let pentagon = [
        [-825.2940361495249, -816.3886422682376],
        [241.45814223132493, -136.67108689295623],
        [-118.2485128679035, 421.1743628929728],
        [-1279.543608250327, -311.6939307512157],
        [-855.3376781673677, -82.15668099994733],
    ];
    let rules = Rules {
        fingers: 4,
        mu: 0.2,
        ..Rules::default()
    };
    let best = check_scales(&pentagon, rules, "pentagon, 4 fingers, μ 0.2").unwrap();
    assert!(best > 0.4036, "{best}");
    let triangle = [
        [6.34765625e-05, 0.00017822265625],
        [-7.8125e-05, 6.103515625e-05],
        [0.00026123046875, -0.00023193359375],
    ];
    let rules = Rules {
        fingers: 3,
        mu: 2.0,
        ..Rules::default()
    };
    let best = check_scales(&triangle, rules, "triangle, 3 fingers, μ 2").unwrap();
    assert!(best > 0.4155, "{best}");
}

/// Random star-shaped outlines of 3–6 vertices, with friction (2–4 fingers, μ from 0.1 to 2)
/// and frictionless (4 fingers), each at the five scales.
#[test]
fn certified_bounds_do_not_depend_on_the_unit() {
    let mut s = 0x5ca1_e0ff_u64;
    let mus = [0.1, 0.2, 0.5, 1.0, 2.0];
    let mut checked = 0;
    // GRASP2D_SCALE_CASES=N runs a longer sweep (the default keeps the debug build's test short).
    let cases = std::env::var("GRASP2D_SCALE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200);
    for case in 0..cases {
        let n = 3 + (next(&mut s) * 4.0) as usize;
        let outline = random_star(&mut s, n);
        let (fingers, mu) = if case % 6 == 5 {
            (4, 0.0)
        } else {
            (2 + case % 3, mus[(next(&mut s) * 5.0) as usize % 5])
        };
        let rules = Rules {
            fingers,
            mu,
            ..Rules::default()
        };
        let what = format!("case {case}: {fingers} fingers, μ {mu}");
        if check_scales(&outline, rules, &what).is_some() {
            checked += 1;
        }
    }
    assert!(
        checked * 10 >= cases * 9,
        "only {checked} of {cases} outlines valid at every scale"
    );
}
