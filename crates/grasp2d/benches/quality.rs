//! Timing of the Ferrari–Canny quality (paper 000, eq. 1–2) for N = 4, 20, 100, 400
//! wrenches: the friction primitive wrenches of up to 200 contacts on a polygon.
//!
//! The wrench sets are deterministic: N/2 contacts spread around a regular 12-gon, each
//! giving its two friction-cone edge wrenches (μ = 0.3), so most points are hull vertices.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use grasp2d::metrics::quality::{quality, tetrahedron_quality};
use grasp2d::Wrench;
use std::f64::consts::TAU;
use std::hint::black_box;

/// `n` wrenches (n even): the two cone-edge wrenches of n/2 contacts on a regular 12-gon
/// of circumradius 1 centred at the centre of mass.
fn primitive_wrenches(n: usize) -> Vec<Wrench> {
    let phi = 0.3f64.atan();
    let sides = 12;
    let contacts = n / 2;
    let mut out = Vec::with_capacity(n);
    for k in 0..contacts {
        let side = k % sides;
        let t = ((k / sides) as f64 + 0.5) / contacts.div_ceil(sides) as f64;
        let a0 = TAU * side as f64 / sides as f64;
        let a1 = TAU * (side + 1) as f64 / sides as f64;
        let p = [
            a0.cos() + t * (a1.cos() - a0.cos()),
            a0.sin() + t * (a1.sin() - a0.sin()),
        ];
        // Inward normal of the side.
        let mid = (a0 + a1) / 2.0;
        let normal = mid + std::f64::consts::PI;
        for theta in [normal - phi, normal + phi] {
            let f = [theta.cos(), theta.sin()];
            out.push([f[0], f[1], p[0] * f[1] - p[1] * f[0]]);
        }
    }
    out
}

fn bench_quality(c: &mut Criterion) {
    let mut group = c.benchmark_group("quality");
    for n in [4usize, 20, 100, 400] {
        let w = primitive_wrenches(n);
        eprintln!("N = {n}: Q = {:?}", quality(&w));
        group.bench_with_input(BenchmarkId::from_parameter(n), &w, |b, w| {
            b.iter(|| quality(black_box(w)))
        });
    }
    let t: [Wrench; 4] = [
        [1.0, 0.0, -0.2],
        [0.245, -0.970, 0.5],
        [-0.934, 0.358, 1.0],
        [-0.570, -0.822, -2.0],
    ];
    group.bench_function("tetrahedron_quality", |b| {
        b.iter(|| tetrahedron_quality(black_box(&t)))
    });
    group.finish();
}

criterion_group!(benches, bench_quality);
criterion_main!(benches);
