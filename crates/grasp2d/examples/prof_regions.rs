use grasp2d::regions::decomposition::decompose;
use grasp2d::regions::{solve, RegionProblem};
use std::time::Instant;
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
    RegionProblem::frictionless(&c).unwrap()
}
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(20);
    let reps: usize = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(100);
    let p = if n == 0 { paper() } else { frictionless(n) };
    let n = p.ranges().len();
    let t = Instant::now();
    if std::env::var("DEC").is_ok() {
        for _ in 0..reps {
            std::hint::black_box(decompose(p.primitives(), n).unwrap());
        }
    }
    eprintln!(
        "decompose {:.1} us",
        t.elapsed().as_secs_f64() / reps as f64 * 1e6
    );
    if std::env::args().nth(3).is_some() {
        return;
    }
    let t = Instant::now();
    let mut l = 0.0;
    for _ in 0..reps {
        l = solve(&p).unwrap().best.unwrap().min_length;
    }
    eprintln!(
        "solve {:.1} us L {l}",
        t.elapsed().as_secs_f64() / reps as f64 * 1e6
    );
}
#[allow(dead_code)]
fn calls() {}

fn paper() -> RegionProblem {
    use grasp2d::examples::{REGIONS_CONTACTS, REGIONS_MU};
    let c: Vec<(f64, [f64; 2], f64)> = REGIONS_CONTACTS
        .iter()
        .map(|r| (r.theta, [r.tau_min, r.tau_max], r.tau_t))
        .collect();
    RegionProblem::with_friction(
        &c,
        REGIONS_MU,
        grasp2d::regions::friction::Convention::Paper,
    )
    .unwrap()
}
