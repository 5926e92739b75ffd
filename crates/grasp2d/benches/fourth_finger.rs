//! Latency of one fourth-finger solve (paper 000, section 3): the five worked examples and
//! a fixed set of random problems (all four cases, edges of length 0.05–3). Goal ≤ 1 µs.

use criterion::{criterion_group, criterion_main, Criterion};
use grasp2d::examples::{fourth_finger_examples, PAPER_EDGES};
use grasp2d::fourth_finger::{solve, Problem};
use std::f64::consts::TAU;
use std::hint::black_box;

fn paper_problems() -> Vec<(&'static str, Problem)> {
    fourth_finger_examples()
        .into_iter()
        .map(|e| {
            let f = |k: usize| (PAPER_EDGES[e.finger_edges[k]].alpha, e.tau[k]);
            let edge = PAPER_EDGES[e.fourth_edge];
            (
                e.name,
                Problem::new([f(0), f(1), f(2)], edge.alpha, [edge.tau_min, edge.tau_max]),
            )
        })
        .collect()
}

/// Deterministic random problems (xorshift), the distribution of the property tests.
fn random_problems(n: usize) -> Vec<Problem> {
    let mut state = 0x2545f4914f6cdd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let a: Vec<f64> = (0..4).map(|_| next() * TAU).collect();
            let t: Vec<f64> = (0..3).map(|_| next() * 4.0 - 2.0).collect();
            let lo = next() * 5.0 - 3.0;
            let len = 0.05 + next() * 2.95;
            Problem::new(
                [(a[0], t[0]), (a[1], t[1]), (a[2], t[2])],
                a[3],
                [lo, lo + len],
            )
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    for (name, p) in paper_problems() {
        c.bench_function(&format!("fourth_finger/paper {name}"), |b| {
            b.iter(|| solve(black_box(&p)))
        });
    }
    let problems = random_problems(1000);
    c.bench_function("fourth_finger/random (per solve, 1000 problems)", |b| {
        b.iter_custom(|iters| {
            let start = std::time::Instant::now();
            for _ in 0..iters {
                for p in &problems {
                    black_box(solve(black_box(p)).ok());
                }
            }
            start.elapsed() / problems.len() as u32
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
