//! The robust tests' own oracle (issue 23): arc-length walking over each ring (cumulative
//! lengths), its own inward normals (from each ring's shoelace sign), torques (p − c) × f,
//! friction cone edges rotated by ∓atan μ, and Q from every supporting plane of every triple
//! of wrenches. Shared by `robust_props.rs` and `robust_synthesis_props.rs`.

#![allow(dead_code)]
pub type P = [f64; 2];
pub type W = [f64; 3];

pub fn cross3(a: W, b: W) -> W {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
pub fn dot3(a: W, b: W) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub fn sub3(a: W, b: W) -> W {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Q by brute force: the least distance to a supporting plane of a triple, 0 unless the origin
/// is strictly inside every one (and some exist).
pub fn brute_q(w: &[W]) -> f64 {
    let n = w.len();
    let mut q = f64::INFINITY;
    let mut any = false;
    for a in 0..n {
        for b in a + 1..n {
            for c in b + 1..n {
                let nrm = cross3(sub3(w[b], w[a]), sub3(w[c], w[a]));
                let len = dot3(nrm, nrm).sqrt();
                if len < 1e-9 {
                    continue;
                }
                let s: Vec<f64> = w.iter().map(|x| dot3(nrm, sub3(*x, w[a])) / len).collect();
                let (mn, mx) = s
                    .iter()
                    .fold((0.0f64, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
                if mx <= 1e-12 && mn >= -1e-12 {
                    // Every wrench on one plane: a flat hull holds no ball, Q = 0.
                    return 0.0;
                }
                let sign = if mx <= 1e-12 {
                    1.0
                } else if mn >= -1e-12 {
                    -1.0
                } else {
                    continue;
                };
                any = true;
                // Outward normal sign·nrm; the origin's distance inside: sign·nrm·a / len.
                let d = sign * dot3(nrm, w[a]) / len;
                q = q.min(d);
            }
        }
    }
    if !any || q <= 0.0 {
        0.0
    } else {
        q
    }
}

pub struct Ring {
    pub pts: Vec<P>,
    /// +1: the material is on the left of the ring's direction.
    pub left: bool,
    pub first_edge: usize,
}

pub fn rings(v: &[P], holes: &[Vec<P>]) -> Vec<Ring> {
    let area = |r: &[P]| {
        (0..r.len())
            .map(|i| {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
    };
    let mut out = vec![Ring {
        pts: v.to_vec(),
        left: area(v) > 0.0,
        first_edge: 0,
    }];
    let mut k = v.len();
    for h in holes {
        out.push(Ring {
            pts: h.clone(),
            left: area(h) < 0.0,
            first_edge: k,
        });
        k += h.len();
    }
    out
}

/// (ring, position on the ring) of edge e.
pub fn locate(rs: &[Ring], e: usize) -> (usize, usize) {
    for (r, ring) in rs.iter().enumerate() {
        if e < ring.first_edge + ring.pts.len() {
            return (r, e - ring.first_edge);
        }
    }
    unreachable!()
}

pub fn seg(ring: &Ring, k: usize) -> (P, P, f64) {
    let a = ring.pts[k];
    let b = ring.pts[(k + 1) % ring.pts.len()];
    (a, b, ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt())
}

/// Arc position of (edge, t) on its ring, and the ring's perimeter.
pub fn arc_of(rs: &[Ring], e: usize, t: f64) -> (usize, f64, f64) {
    let (r, k) = locate(rs, e);
    let ring = &rs[r];
    let mut s = 0.0;
    let mut per = 0.0;
    for j in 0..ring.pts.len() {
        let (_, _, l) = seg(ring, j);
        if j < k {
            s += l;
        }
        if j == k {
            s += t * l;
        }
        per += l;
    }
    (r, s, per)
}

/// The contact at arc position s (mod the perimeter) of ring r: (point, inward normal angle).
pub fn at_arc(rs: &[Ring], r: usize, s: f64) -> (P, f64) {
    let ring = &rs[r];
    let per: f64 = (0..ring.pts.len()).map(|j| seg(ring, j).2).sum();
    let mut s = s.rem_euclid(per);
    for j in 0..ring.pts.len() {
        let (a, b, l) = seg(ring, j);
        if s <= l || j + 1 == ring.pts.len() {
            let t = (s / l).clamp(0.0, 1.0);
            let p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
            let d = [(b[0] - a[0]) / l, (b[1] - a[1]) / l];
            let n = if ring.left {
                [-d[1], d[0]]
            } else {
                [d[1], -d[0]]
            };
            return (p, n[1].atan2(n[0]));
        }
        s -= l;
    }
    unreachable!()
}

pub fn wrenches(contacts: &[(P, f64)], c: P, mu: f64, lambda: f64) -> Vec<W> {
    let mut w = Vec::new();
    for &(p, alpha) in contacts {
        let dirs: Vec<f64> = if mu == 0.0 {
            vec![alpha]
        } else {
            let phi = mu.atan();
            vec![alpha - phi, alpha + phi]
        };
        for a in dirs {
            let f = [a.cos(), a.sin()];
            let tau = (p[0] - c[0]) * f[1] - (p[1] - c[1]) * f[0];
            w.push([f[0], f[1], lambda * tau]);
        }
    }
    w
}
