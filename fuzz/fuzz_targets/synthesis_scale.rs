//! Certified synthesis bounds do not depend on the unit of length (issue 20, item 0).
//!
//! The bytes give the rules (fingers 2–4, μ from a table with 0 among it), a scale 10^k for
//! k in −6 … 6, and 3–8 vertices on a grid of [−1000, 1000]². When the outline is a valid
//! polygon at both scales, synthesize runs on it and on its scaled copy (λ = 1/r_max, so the
//! optimum Q is the same), each with a time limit. Properties: no panic; each answer's
//! upper bound, certified or not, is at least the Q found at the other scale (a bound is a
//! proof); a certified answer is within its tolerance of the other scale's Q.
#![no_main]

use grasp2d::geometry::units::auto_lambda;
use grasp2d::synthesis::{synthesize, Rules};
use grasp2d::Polygon;
use libfuzzer_sys::fuzz_target;

const MUS: [f64; 8] = [0.0, 0.1, 0.2, 0.3, 0.5, 1.0, 2.0, 0.05];

fuzz_target!(|data: &[u8]| {
    if data.len() < 3 + 3 * 4 {
        return;
    }
    let fingers = 2 + usize::from(data[0] % 3);
    let mu = MUS[usize::from(data[1] % 8)];
    let scale = 10f64.powi(i32::from(data[2] % 13) - 6);
    let outline: Vec<[f64; 2]> = data[3..]
        .chunks_exact(4)
        .take(8)
        .map(|c| {
            let x = i16::from_le_bytes([c[0], c[1]]);
            let y = i16::from_le_bytes([c[2], c[3]]);
            [f64::from(x) / 32.768, f64::from(y) / 32.768]
        })
        .collect();
    let scaled: Vec<[f64; 2]> = outline.iter().map(|p| [p[0] * scale, p[1] * scale]).collect();
    let (Ok(a), Ok(b)) = (Polygon::new(outline, None), Polygon::new(scaled, None)) else {
        return;
    };
    let mut answers = Vec::new();
    for poly in [&a, &b] {
        let Ok(lambda) = auto_lambda(poly) else {
            return;
        };
        let rules = Rules {
            fingers,
            mu,
            lambda,
            time_limit: Some(2.0),
            ..Rules::default()
        };
        match synthesize(poly, &rules) {
            Ok(s) => answers.push(s),
            Err(e) => panic!("synthesize failed on a valid polygon: {e}"),
        }
    }
    let best = answers.iter().map(|s| s.quality).fold(0.0, f64::max);
    for s in &answers {
        assert!(
            s.upper_bound >= best * (1.0 - 1e-9),
            "bound {} (certified {}) below a grasp of Q {best} at the other scale",
            s.upper_bound,
            s.certified
        );
        if s.certified {
            assert!(
                s.quality >= best * (1.0 - 1e-3) * (1.0 - 1e-9),
                "certified Q {} but Q {best} exists",
                s.quality
            );
        }
    }
});
