//! A harness for profiling `exact_small::verdict` under valgrind (callgrind / cachegrind):
//! `n` grasps of `k` wrenches like `bench/check_batch.py`'s (uniform in [-1, 1]³ plus one
//! xy shift in [-0.5, 0.5] per grasp), decided one after the other on one thread.
//!
//!     cargo build --release -p grasp2d --example verdict_profile
//!     valgrind --tool=callgrind target/release/examples/verdict_profile 16 20000
//!
//! Instructions per grasp: the difference of two runs' totals (n grasps decided, and the
//! same n made but not decided: third argument 0) over n.

use grasp2d::geometry::wrench::Wrench;
use grasp2d::metrics::exact_small::verdict;

fn main() {
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap_or(0))
        .collect();
    let k = args.first().copied().unwrap_or(16);
    let n = args.get(1).copied().unwrap_or(10_000);
    // A third argument 0: the grasps only (to subtract their making from the count).
    let decide = args.get(2).copied().unwrap_or(1) != 0;
    // A fourth argument 1: the grasps spread over rayon's threads (RAYON_NUM_THREADS), as
    // `check_batch` does, for the wall time.
    let parallel = args.get(3).copied().unwrap_or(0) != 0;
    let mut s = 0x9e37_79b9_7f4a_7c15_u64 ^ k as u64;
    let mut uniform = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut grasps: Vec<Wrench> = Vec::with_capacity(n * k);
    for _ in 0..n {
        let (dx, dy) = (0.5 * uniform(), 0.5 * uniform());
        for _ in 0..k {
            grasps.push([uniform() + dx, uniform() + dy, uniform()]);
        }
    }
    let (mut closure, mut q) = (0usize, 0.0);
    let start = std::time::Instant::now();
    if parallel {
        use rayon::prelude::*;
        let answers: Vec<(bool, f64)> = grasps
            .par_chunks_exact(k.max(1))
            .with_min_len(64)
            .map(|w| verdict(w).map_or((false, 0.0), |v| (v.force_closure, v.quality)))
            .collect();
        for (fc, quality) in answers {
            closure += usize::from(fc);
            q += quality;
        }
    }
    for w in grasps
        .chunks_exact(k.max(1))
        .filter(|_| decide && !parallel)
    {
        if let Ok(v) = verdict(w) {
            closure += usize::from(v.force_closure);
            q += v.quality;
        }
    }
    let ns = start.elapsed().as_secs_f64() * 1e9 / n.max(1) as f64;
    println!("k = {k}, n = {n}: {closure} force closure, sum of Q {q:.12e}, {ns:.0} ns/grasp");
}
