//! The fourth-finger solver (paper 000, Proposition 3) against a dense search (issue 8).
//!
//! The bytes choose a small problem: three fingers and the fourth edge's direction (any
//! angle, with the degenerate shapes of the property tests: two fingers on one edge, the
//! fourth on a known finger's edge, antiparallel forces), torques in [-2, 2], an edge of
//! length 10⁻³…5 (short regime) or up to 10⁴ with λ down to 10⁻⁵ (the long-edge, small-λ
//! regime of issue 8, item 1), λ from 10⁻⁵ to 10 and a margin. Properties, besides no panic
//! and no error on this valid input:
//! - the answer's Q is Q at its τ, computed independently with `tetrahedron_quality`;
//! - τ_opt lies on the edge (inside the margins);
//! - no τ of a dense search over the edge (a linear grid plus an asinh-spaced one, which is
//!   fine near τ = 0 where the optimum of a long edge sits) has a larger Q;
//! - infeasible answers: Q = 0 and the dense search finds no force closure.
//!
//! The tolerance is relative to the wrenches' size, 10⁻⁹ (the problems' `UNCERTAIN`), and
//! answers marked `uncertain` are not held to the feasibility comparison.
#![no_main]

use grasp2d::fourth_finger::problem::{Finger, Problem};
use grasp2d::fourth_finger::procedure::solve;
use grasp2d::metrics::quality::tetrahedron_quality;
use grasp2d::Wrench;
use libfuzzer_sys::fuzz_target;
use std::f64::consts::{PI, TAU};

/// Points of each of the two grids.
const GRID: usize = 500;
/// Relative tolerance of the comparisons.
const TOL: f64 = 1e-9;

/// The bytes as fractions in [0, 1], two bytes each (missing bytes read as 0).
struct Reader<'a>(&'a [u8]);

impl Reader<'_> {
    fn unit(&mut self) -> f64 {
        let (a, b) = (self.byte(), self.byte());
        f64::from(u16::from_le_bytes([a, b])) / f64::from(u16::MAX)
    }
    fn byte(&mut self) -> u8 {
        match self.0.split_first() {
            Some((&b, rest)) => {
                self.0 = rest;
                b
            }
            None => 0,
        }
    }
    /// 10^(lo + (hi − lo)·u).
    fn log(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(lo + (hi - lo) * self.unit())
    }
}

fn problem(data: &[u8]) -> Problem {
    let mut r = Reader(data);
    let shape = r.byte();
    let long = r.byte() & 1 == 1;
    let mut a = [0.0; 4].map(|_: f64| TAU * r.unit());
    match shape % 8 {
        5 => a[2] = a[0],
        6 => a[3] = a[1],
        7 => a[1] = (a[0] + PI).rem_euclid(TAU),
        _ => {}
    }
    let tau = [0.0; 3].map(|_: f64| -2.0 + 4.0 * r.unit());
    let (lo, len, lambda) = if long {
        // A long edge reaching far to one side, λ small: issue 8, item 1.
        let len = r.log(0.0, 4.0);
        let lo = -len * r.unit();
        (lo, len, r.log(-5.0, 0.0))
    } else {
        (-3.0 + 5.0 * r.unit(), r.log(-3.0, 0.7), r.log(-5.0, 1.0))
    };
    let margin = if r.byte() < 32 {
        0.45 * len * r.unit()
    } else {
        0.0
    };
    Problem {
        fingers: [0, 1, 2].map(|i| Finger {
            alpha: a[i],
            tau: tau[i],
        }),
        alpha4: a[3],
        tau_range: [lo, lo + len],
        lambda,
        margin,
    }
}

fn wrenches(p: &Problem, tau4: f64) -> [Wrench; 4] {
    let w = |alpha: f64, tau: f64| [alpha.cos(), alpha.sin(), p.lambda * tau];
    [
        w(p.fingers[0].alpha, p.fingers[0].tau),
        w(p.fingers[1].alpha, p.fingers[1].tau),
        w(p.fingers[2].alpha, p.fingers[2].tau),
        w(p.alpha4, tau4),
    ]
}

/// The τ of the dense search on [lo, hi]: a linear grid and an asinh-spaced one.
fn dense(lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    let (u0, u1) = (lo.asinh(), hi.asinh());
    (0..=GRID).flat_map(move |i| {
        let s = i as f64 / GRID as f64;
        let t = (u0 + (u1 - u0) * s).sinh().clamp(lo, hi);
        [lo + (hi - lo) * s, t]
    })
}

fuzz_target!(|data: &[u8]| {
    let p = problem(data);
    let s = solve(&p).unwrap_or_else(|e| panic!("solver error on valid input {p:?}: {e}"));
    let [lo, hi] = [p.tau_range[0] + p.margin, p.tau_range[1] - p.margin];
    let scale = 1.0 + p.lambda * lo.abs().max(hi.abs()).max(2.0);
    let tol = TOL * scale;
    let best = dense(lo, hi)
        .map(|t| tetrahedron_quality(&wrenches(&p, t)))
        .fold(0.0f64, f64::max);
    assert!(s.quality.is_finite() && s.quality >= 0.0, "Q = {}", s.quality);
    if s.feasible {
        let t = s.tau_opt.expect("a feasible answer has τ_opt");
        assert!(lo <= t && t <= hi, "τ_opt {t} off the edge [{lo}, {hi}] of {p:?}");
        let q = tetrahedron_quality(&wrenches(&p, t));
        assert!(
            (q - s.quality).abs() <= tol,
            "reported Q {} but Q({t}) = {q} for {p:?}",
            s.quality
        );
        assert!(
            best <= s.quality + tol,
            "dense search finds Q {best} > answer {} (τ {t}) for {p:?}",
            s.quality
        );
    } else {
        assert_eq!(s.quality, 0.0);
        assert!(
            s.uncertain || best <= tol,
            "infeasible, but the dense search finds Q {best} for {p:?}"
        );
    }
});
