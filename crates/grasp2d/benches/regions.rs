//! Timing of the maximal independent regions (paper 001, section 3.4 and section 4).
//!
//! * the paper's example (three friction contacts, μ = 0.3, 12 non-redundant grasps) solved end
//!   to end (goal: under 1 ms);
//! * N = 8, 12, 20 frictionless contacts (deterministic pseudo-random directions and edges);
//! * the shipped formulation (two exact LPs per grasp, section 3.4 module docs of
//!   `grasp2d::regions`) against the paper's big-M MILP (eq. 24–29) on the same solver
//!   (microlp) and the same grasps: stage one (max L) only, since the MILP has no growth step.
//!   The ratio MILP / two-LP is printed to stderr.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grasp2d::examples::{REGIONS_CONTACTS, REGIONS_MU};
use grasp2d::regions::decomposition::{decompose, Grasp};
use grasp2d::regions::friction::Convention;
use grasp2d::regions::{max_min_box, milp_max_min_length, solve, Branch, RegionProblem};
use std::hint::black_box;
use std::time::Instant;

fn paper() -> RegionProblem {
    let c: Vec<(f64, [f64; 2], f64)> = REGIONS_CONTACTS
        .iter()
        .map(|r| (r.theta, [r.tau_min, r.tau_max], r.tau_t))
        .collect();
    RegionProblem::with_friction(&c, REGIONS_MU, Convention::Paper).expect("paper example")
}

/// `n` frictionless contacts: directions spread around the circle with jitter, edges of
/// length 0.5–1.5 around torques in [−1, 1] (xorshift, fixed seed).
fn frictionless(n: usize) -> RegionProblem {
    let mut s = 0x9e37_79b9_7f4a_7c15u64 ^ n as u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let c: Vec<(f64, [f64; 2])> = (0..n)
        .map(|k| {
            let theta = std::f64::consts::TAU * (k as f64 + 0.8 * next()) / n as f64;
            let lo = -1.0 + next();
            (theta, [lo, lo + 0.5 + next()])
        })
        .collect();
    RegionProblem::frictionless(&c).expect("frictionless problem")
}

fn two_lps(p: &RegionProblem, grasps: &[Grasp]) -> f64 {
    let mut best = 0.0f64;
    for g in grasps {
        for b in [Branch::DeltaPositive, Branch::DeltaNegative] {
            if let Ok(Some((l, _))) = max_min_box(p, g, b) {
                best = best.max(l);
            }
        }
    }
    best
}

fn milp(p: &RegionProblem, grasps: &[Grasp]) -> f64 {
    let mut best = 0.0f64;
    for g in grasps {
        if let Ok(Some((l, _))) = milp_max_min_length(p, g) {
            best = best.max(l);
        }
    }
    best
}

fn bench_regions(c: &mut Criterion) {
    let p = paper();
    c.bench_function("regions/paper example (solve)", |b| {
        b.iter(|| solve(black_box(&p)).expect("solve"))
    });
    let mut group = c.benchmark_group("regions/frictionless (solve)");
    group.sample_size(10);
    for n in [8usize, 12, 20] {
        let p = frictionless(n);
        let grasps = decompose(p.primitives(), n).expect("decompose").len();
        eprintln!("N = {n}: {grasps} non-redundant grasps");
        group.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| solve(black_box(p)).expect("solve"))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("regions/max L: two LPs vs big-M MILP");
    group.sample_size(10);
    for (name, p) in [
        ("paper", paper()),
        ("N=8", frictionless(8)),
        ("N=12", frictionless(12)),
    ] {
        let n = p.ranges().len();
        let grasps = decompose(p.primitives(), n).expect("decompose");
        group.bench_with_input(BenchmarkId::new("two LPs", name), &grasps, |b, g| {
            b.iter(|| two_lps(black_box(&p), g))
        });
        group.bench_with_input(BenchmarkId::new("big-M MILP", name), &grasps, |b, g| {
            b.iter(|| milp(black_box(&p), g))
        });
        // A direct ratio on the same problems (criterion prints the absolute times above).
        let reps = 5;
        let t0 = Instant::now();
        let mut a = 0.0;
        for _ in 0..reps {
            a = two_lps(&p, &grasps);
        }
        let t_lp = t0.elapsed().as_secs_f64() / reps as f64;
        let t0 = Instant::now();
        let mut m = 0.0;
        for _ in 0..reps {
            m = milp(&p, &grasps);
        }
        let t_milp = t0.elapsed().as_secs_f64() / reps as f64;
        eprintln!(
            "{name}: {} grasps, best L two-LP {a:.6} vs MILP {m:.6}; time two-LP {:.3} ms, MILP {:.3} ms, ratio MILP/two-LP = {:.2}",
            grasps.len(),
            t_lp * 1e3,
            t_milp * 1e3,
            t_milp / t_lp
        );
    }
    group.finish();
}

criterion_group!(benches, bench_regions);
criterion_main!(benches);
