//! Shared by the synthesis property tests: 3-vectors and an independent Q of four wrenches,
//! written here from the definition (barycentric sides and face distances), not the production
//! path's `metrics` module.

#![allow(dead_code)]

pub type V3 = [f64; 3];

pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Q of four wrenches: the origin strictly inside their tetrahedron (the same side of every
/// face as the fourth vertex), then the distance to the nearest face plane.
pub fn q_indep(w: &[V3; 4]) -> f64 {
    let vol = dot(sub(w[1], w[0]), cross(sub(w[2], w[0]), sub(w[3], w[0])));
    if vol.abs() < 1e-14 {
        return 0.0;
    }
    let mut q = f64::INFINITY;
    for i in 0..4 {
        let f: Vec<V3> = (0..4).filter(|&j| j != i).map(|j| w[j]).collect();
        let n = cross(sub(f[1], f[0]), sub(f[2], f[0]));
        if -dot(n, f[0]) * dot(n, sub(w[i], f[0])) <= 0.0 {
            return 0.0;
        }
        q = q.min(dot(n, f[0]).abs() / dot(n, n).sqrt());
    }
    q
}

/// xorshift64 on a bare state, uniform in [0, 1): the synthesis tests' fixed-seed cases.
pub fn next(s: &mut u64) -> f64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    (*s >> 11) as f64 / (1u64 << 53) as f64
}

/// A random star-shaped outline of `n` vertices: sorted angles, radii in [0.4, 1.4).
pub fn random_star(s: &mut u64, n: usize) -> Vec<[f64; 2]> {
    let mut angles: Vec<f64> = (0..n).map(|_| next(s) * std::f64::consts::TAU).collect();
    angles.sort_by(f64::total_cmp);
    angles
        .iter()
        .map(|a| {
            let r = 0.4 + next(s);
            [r * a.cos(), r * a.sin()]
        })
        .collect()
}

/// A random sliver: 3 to 6 vertices of a star stretched by an aspect ratio of 10³ to 10⁸
/// along x, then rotated; `(n, aspect, vertices)`.
pub fn random_sliver(s: &mut u64) -> (usize, f64, Vec<[f64; 2]>) {
    let n = 3 + (next(s) * 4.0) as usize;
    let aspect = 10f64.powf(3.0 + 5.0 * next(s));
    let mut angles: Vec<f64> = (0..n).map(|_| next(s) * std::f64::consts::TAU).collect();
    angles.sort_by(f64::total_cmp);
    let (c, sn) = (next(s) * 3.0).sin_cos();
    let v = angles
        .iter()
        .map(|a| {
            let r = 0.3 + 0.7 * next(s);
            let (x, y) = (aspect * r * a.cos(), r * a.sin());
            [c * x - sn * y, sn * x + c * y]
        })
        .collect();
    (n, aspect, v)
}

/// Coordinate ascent from `(t, q)`: each parameter in turn moved by ±`step`, a move kept when
/// it raises Q, the step halved when no move does, until it is below `min_step`. `moved(t, i,
/// delta)` gives the moved parameters (clamped to their range) and their Q, or None when the
/// move is not allowed. The brute forces' local refinement, shared by the synthesis tests.
pub fn ascend(
    mut t: Vec<f64>,
    mut q: f64,
    mut step: f64,
    min_step: f64,
    mut moved: impl FnMut(&[f64], usize, f64) -> Option<(Vec<f64>, f64)>,
) -> (Vec<f64>, f64) {
    while step > min_step {
        let mut improved = false;
        for i in 0..t.len() {
            for dir in [-1.0, 1.0] {
                if let Some((tt, qq)) = moved(&t, i, dir * step) {
                    if qq > q {
                        q = qq;
                        t = tt;
                        improved = true;
                    }
                }
            }
        }
        if !improved {
            step *= 0.5;
        }
    }
    (t, q)
}

/// The best of four per-edge sample lists `(t, wrench)` by [`q_indep`]: `(Q, [t; 4])`, Q 0
/// and zeros when no combination is force closure.
pub fn best_on_grid(samples: [&[(f64, V3)]; 4]) -> (f64, [f64; 4]) {
    let mut best = (0.0, [0.0; 4]);
    for x in samples[0] {
        for y in samples[1] {
            for z in samples[2] {
                for u in samples[3] {
                    let q = q_indep(&[x.1, y.1, z.1, u.1]);
                    if q > best.0 {
                        best = (q, [x.0, y.0, z.0, u.0]);
                    }
                }
            }
        }
    }
    best
}

/// A "C" opening to the right: outer 0..4 × 0..4, cavity 1..4 × 1..3.
pub fn c_shape() -> Vec<[f64; 2]> {
    vec![
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 1.0],
        [1.0, 1.0],
        [1.0, 3.0],
        [4.0, 3.0],
        [4.0, 4.0],
        [0.0, 4.0],
    ]
}
