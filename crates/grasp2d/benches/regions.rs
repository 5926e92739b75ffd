//! Timing of the maximal independent regions (paper 001, section 3.4 and section 4).
//!
//! * the paper's example (three friction contacts, μ = 0.3, 12 non-redundant grasps) solved end
//!   to end (goal: under 1 ms);
//! * N = 8, 12, 20 frictionless contacts (deterministic pseudo-random directions and edges);
//! * the shipped closed-form box solve (`BoxSolver::Exact`, docs/paper001.md "Dedicated box
//!   solve"), the earlier two exact LPs per grasp (`BoxSolver::Lp`, microlp) and the paper's
//!   big-M MILP (eq. 24–29, microlp's branch and bound) on the same grasps: stage one (max L),
//!   since the MILP has no growth step; and the whole `solve` by both box solvers. The table of
//!   ratios, with the machine, is printed to stderr (`ratios`): each time is the fastest of five
//!   interleaved rounds (every method once per round), so that other jobs on a shared machine
//!   slow neither side of a ratio alone.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grasp2d::examples::{REGIONS_CONTACTS, REGIONS_MU};
use grasp2d::geometry::contact::Convention;
use grasp2d::regions::decomposition::{decompose, Grasp};
use grasp2d::regions::{
    max_min_box_with, milp_max_min_length, solve, solve_with, BoxSolver, Branch, RegionProblem,
};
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

fn stage_one(p: &RegionProblem, grasps: &[Grasp], solver: BoxSolver) -> f64 {
    let mut best = 0.0f64;
    for g in grasps {
        for b in [Branch::DeltaPositive, Branch::DeltaNegative] {
            if let Ok(Some((l, _))) = max_min_box_with(p, g, b, solver) {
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

    let mut group = c.benchmark_group("regions/max L: closed form vs two LPs vs big-M MILP");
    group.sample_size(10);
    for (name, p) in [
        ("paper", paper()),
        ("N=8", frictionless(8)),
        ("N=12", frictionless(12)),
    ] {
        let n = p.ranges().len();
        let grasps = decompose(p.primitives(), n).expect("decompose");
        group.bench_with_input(BenchmarkId::new("closed form", name), &grasps, |b, g| {
            b.iter(|| stage_one(black_box(&p), g, BoxSolver::Exact))
        });
        group.bench_with_input(BenchmarkId::new("two LPs", name), &grasps, |b, g| {
            b.iter(|| stage_one(black_box(&p), g, BoxSolver::Lp))
        });
        group.bench_with_input(BenchmarkId::new("big-M MILP", name), &grasps, |b, g| {
            b.iter(|| milp(black_box(&p), g))
        });
    }
    group.finish();
    ratios();
}

/// Mean seconds per call of `f` over at least `min_s` seconds (and 3 calls).
fn time<T>(min_s: f64, mut f: impl FnMut() -> T) -> (f64, T) {
    let t0 = Instant::now();
    let mut reps = 0u32;
    let mut out = f();
    reps += 1;
    while reps < 3 || t0.elapsed().as_secs_f64() < min_s {
        out = black_box(f());
        reps += 1;
    }
    (t0.elapsed().as_secs_f64() / f64::from(reps), out)
}

/// Rounds of [`time`] per method, interleaved (every method once per round), the fastest
/// round kept: on a machine shared with other jobs a round slowed by them does not count, and
/// both sides of a ratio see the same conditions.
const ROUNDS: usize = 5;

/// The fastest of [`ROUNDS`] interleaved rounds of each closure (seconds per call), and the
/// value of its last call.
fn time_rounds<T>(min_s: f64, fs: &mut [&mut dyn FnMut() -> T]) -> Vec<(f64, T)> {
    let mut best: Vec<Option<(f64, T)>> = fs.iter().map(|_| None).collect();
    for _ in 0..ROUNDS {
        for (f, slot) in fs.iter_mut().zip(best.iter_mut()) {
            let (t, v) = time(min_s, &mut **f);
            if slot.as_ref().is_none_or(|(b, _)| t < *b) {
                *slot = Some((t, v));
            }
        }
    }
    best.into_iter().flatten().collect()
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!(
        "{cpu}, {cores} threads available, {}",
        std::env::consts::ARCH
    )
}

/// The ratios, side by side in one run on the same problems and grasps: stage one (max L, both
/// branches of every non-redundant grasp) by the closed form, the two-LP path and the big-M MILP
/// (the paper's formulation, microlp's branch and bound), and the whole `solve` (growth
/// included, all grasps) by the closed form and the two-LP path.
fn ratios() {
    eprintln!("\nregions speed on {}", machine());
    eprintln!(
        "{:<6} {:>6} | {:>12} {:>12} {:>12} | {:>9} {:>9} | {:>12} {:>12} {:>9} {:>11}",
        "case",
        "grasps",
        "closed µs",
        "two-LP µs",
        "MILP µs",
        "MILP/cf",
        "LP/cf",
        "solve cf µs",
        "solve LP µs",
        "LP/cf",
        "MILP/solve"
    );
    for (name, p) in [
        ("paper", paper()),
        ("N=8", frictionless(8)),
        ("N=12", frictionless(12)),
        ("N=20", frictionless(20)),
    ] {
        let n = p.ranges().len();
        let grasps = decompose(p.primitives(), n).expect("decompose");
        let mut stage = [
            &mut || stage_one(&p, &grasps, BoxSolver::Exact),
            &mut || stage_one(&p, &grasps, BoxSolver::Lp),
            &mut || milp(&p, &grasps),
        ] as [&mut dyn FnMut() -> f64; 3];
        let t = time_rounds(0.1, &mut stage);
        let ((t_cf, l_cf), (t_lp, l_lp), (t_milp, l_milp)) = (t[0], t[1], t[2]);
        let mut whole = [
            &mut || solve_with(&p, BoxSolver::Exact).expect("solve"),
            &mut || solve_with(&p, BoxSolver::Lp).expect("solve"),
        ] as [&mut dyn FnMut() -> grasp2d::regions::Regions; 2];
        let mut w = time_rounds(0.1, &mut whole).into_iter();
        let (Some((s_cf, r_cf)), Some((s_lp, r_lp))) = (w.next(), w.next()) else {
            return;
        };
        let best = |r: &grasp2d::regions::Regions| r.best.as_ref().map_or(0.0, |b| b.min_length);
        eprintln!(
            "{name:<6} {:>6} | {:>12.1} {:>12.1} {:>12.1} | {:>9.0} {:>9.1} | {:>12.1} {:>12.1} {:>9.1} {:>11.0}",
            grasps.len(),
            t_cf * 1e6,
            t_lp * 1e6,
            t_milp * 1e6,
            t_milp / t_cf,
            t_lp / t_cf,
            s_cf * 1e6,
            s_lp * 1e6,
            s_lp / s_cf,
            t_milp / s_cf,
        );
        eprintln!(
            "       best L: closed form {l_cf:.9}, two-LP {l_lp:.9}, MILP {l_milp:.9}; solve: closed form {:.9}, two-LP {:.9}",
            best(&r_cf),
            best(&r_lp)
        );
    }
}

criterion_group!(benches, bench_regions);
criterion_main!(benches);
