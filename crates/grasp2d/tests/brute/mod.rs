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
