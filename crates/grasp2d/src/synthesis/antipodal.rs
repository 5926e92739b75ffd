//! Two friction contacts, an antipodal grasp (docs/synthesis.md, "Two friction contacts"):
//! their four primitive wrenches are a tetrahedron whose four signed face distances are
//! σ·ℓ_f(τ₁, τ₂)/|N_f(δ)|, with ℓ_f affine in the two normal torques, |N_f| a function of
//! δ = τ₂ − τ₁ only and σ the tetrahedron's orientation. Over a box of (τ₁, τ₂), replacing
//! each |N_f| by its minimum over the box's δ range leaves a linear program in two variables,
//! solved exactly: its dual gives an upper bound on Q over the box (any dual point does), its
//! primal a grasp in the box to evaluate. Exact in the direction across the ridge of a pinch,
//! so a sliver's long ridge τ₁ + τ₂ ≈ const needs no boxes as thin as the sliver.

use crate::geometry::contact::Primitive;
use crate::geometry::point::cross;
use crate::tolerances::FACE_SLACK;

/// The contact (0 or 1) of each of the four primitive wrenches w₀…w₃.
const CONTACT: [usize; 4] = [0, 0, 1, 1];

/// The faces (P, R, S) of the tetrahedron w₀…w₃, each ordered so that
/// N·(V − P) = det[w₁ − w₀, w₂ − w₀, w₃ − w₀] for N = (R − P) × (S − P) and V the vertex
/// left out (opposite w₀, w₁, w₂, w₃ in turn).
const FACES: [[usize; 3]; 4] = [[1, 3, 2], [0, 2, 3], [0, 3, 1], [0, 1, 2]];

/// The four primitive wrenches of a contact on each of two edges: wᵢ = (fᵢ, λ(a·τ + bᵢ)), τ
/// the normal torque of wᵢ's contact.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Pair {
    /// Force directions (cos θ, sin θ): contact 0's two primitives, then contact 1's.
    pub f: [[f64; 2]; 4],
    /// Torque offsets b (τ_t with its sign).
    pub b: [f64; 4],
    /// The common slope a = cos φ of the torques in τ.
    pub a: f64,
    /// λ.
    pub lambda: f64,
}

/// The bound over one box, and where its relaxation is largest.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FaceBound {
    /// No grasp of the box has a larger Q (≥ 0, inflated for rounding); infinite when no
    /// face is usable (a face degenerate somewhere in the box).
    pub bound: f64,
    /// A point of the box where the relaxed face distances' minimum is largest, when that
    /// minimum is positive (then the grasp there is force closure).
    pub argmax: Option<[f64; 2]>,
}

/// One face over the box: the signed numerator ℓ at the box centre, its gradient in
/// (τ₁, τ₂), its rounding slack and the smallest |N| over the box (less its slack).
#[derive(Debug, Clone, Copy, Default)]
struct Face {
    ell: f64,
    grad: [f64; 2],
    slack: f64,
    norm_min: f64,
}

/// min over δ ∈ [lo, hi] of |g0 + δ·g1| (a point to a segment, robust when the segment
/// passes near the origin).
fn segment_min(g0: [f64; 2], g1: [f64; 2], lo: f64, hi: f64) -> f64 {
    let at = |d: f64| (g0[0] + d * g1[0]).hypot(g0[1] + d * g1[1]);
    let gg = g1[0] * g1[0] + g1[1] * g1[1];
    if gg == 0.0 {
        return at(lo);
    }
    let d = -(g0[0] * g1[0] + g0[1] * g1[1]) / gg;
    if d > lo && d < hi {
        cross(g0, g1).abs() / gg.sqrt()
    } else {
        at(lo).min(at(hi))
    }
}

impl Pair {
    /// From the two contacts' primitives ([`crate::geometry::contact`], one slope a) and
    /// their force directions.
    pub fn new(prims: [&[Primitive; 2]; 2], dirs: [&[[f64; 2]; 2]; 2], lambda: f64) -> Self {
        Pair {
            f: [dirs[0][0], dirs[0][1], dirs[1][0], dirs[1][1]],
            b: [
                prims[0][0].offset,
                prims[0][1].offset,
                prims[1][0].offset,
                prims[1][1].offset,
            ],
            a: prims[0][0].scale,
            lambda,
        }
    }

    /// The torque coordinate λ(a·τ + b) of wᵢ (as [`Primitive::wrench`] computes it).
    fn z(&self, i: usize, tau: f64) -> f64 {
        self.lambda * (self.a * tau + self.b[i])
    }

    /// The four faces over the box `centre ± half`.
    fn faces(&self, centre: [f64; 2], half: [f64; 2]) -> [Face; 4] {
        let (l, a) = (self.lambda, self.a);
        let z: [f64; 4] = std::array::from_fn(|i| self.z(i, centre[CONTACT[i]]));
        let zmax: [f64; 4] = std::array::from_fn(|i| {
            l * (a * (centre[CONTACT[i]].abs() + half[CONTACT[i]]) + self.b[i].abs())
        });
        // δ = τ₂ − τ₁ over the box.
        let (dlo, dhi) = (
            centre[1] - half[1] - (centre[0] + half[0]),
            centre[1] + half[1] - (centre[0] - half[0]),
        );
        FACES.map(|[p, r, s]| {
            let f = &self.f;
            // ℓ = −det[w_P, w_R, w_S] = −Σ z_X·(cross of the other two forces, in turn).
            let c = [cross(f[r], f[s]), cross(f[s], f[p]), cross(f[p], f[r])];
            let ell = -(c[0] * z[p] + c[1] * z[r] + c[2] * z[s]);
            let mut grad = [0.0; 2];
            for (x, cx) in [p, r, s].into_iter().zip(c) {
                grad[CONTACT[x]] -= l * a * cx;
            }
            let mag = zmax[p] + zmax[r] + zmax[s];
            // N = (R − P) × (S − P) with R − P = (u, A), S − P = (v, B): N's force part is
            // A·v − B·u, affine in δ, and its torque part u × v is constant.
            let u = [f[r][0] - f[p][0], f[r][1] - f[p][1]];
            let v = [f[s][0] - f[p][0], f[s][1] - f[p][1]];
            let (a0, sa) = (
                l * (self.b[r] - self.b[p]),
                CONTACT[r] as f64 - CONTACT[p] as f64,
            );
            let (b0, sb) = (
                l * (self.b[s] - self.b[p]),
                CONTACT[s] as f64 - CONTACT[p] as f64,
            );
            let g0 = [a0 * v[0] - b0 * u[0], a0 * v[1] - b0 * u[1]];
            let g1 = [
                l * a * (sa * v[0] - sb * u[0]),
                l * a * (sa * v[1] - sb * u[1]),
            ];
            let gmin = segment_min(g0, g1, dlo, dhi);
            let norm_min = gmin.hypot(cross(u, v)) - 4.0 * FACE_SLACK * (1.0 + mag);
            Face {
                ell,
                grad,
                slack: FACE_SLACK * mag,
                norm_min,
            }
        })
    }

    /// The bound over the box τ ∈ [lo, hi] (docs/synthesis.md, "Two friction contacts").
    pub fn bound(&self, lo: [f64; 2], hi: [f64; 2]) -> FaceBound {
        let centre = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
        let half = [0.5 * (hi[0] - lo[0]), 0.5 * (hi[1] - lo[1])];
        let faces = self.faces(centre, half);
        let usable: Vec<&Face> = faces.iter().filter(|f| f.norm_min > 0.0).collect();
        if usable.is_empty() {
            return FaceBound {
                bound: f64::INFINITY,
                argmax: None,
            };
        }
        let mut bound = 0.0_f64;
        let mut best: Option<(f64, [f64; 2])> = None;
        for sigma in [1.0, -1.0] {
            // g_f(x) = value + grad·x over x = τ − centre ∈ [−half, half].
            let g: Vec<([f64; 2], f64, f64)> = usable
                .iter()
                .map(|f| {
                    let m = f.norm_min;
                    (
                        [sigma * f.grad[0] / m, sigma * f.grad[1] / m],
                        sigma * f.ell / m,
                        (sigma * f.ell + f.slack) / m,
                    )
                })
                .collect();
            bound = bound.max(dual_min(&g, half));
            if let Some((v, x)) = primal_max(&g, half) {
                if v > 0.0 && best.is_none_or(|(b, _)| v > b) {
                    best = Some((v, x));
                }
            }
        }
        FaceBound {
            bound: bound * (1.0 + FACE_SLACK),
            argmax: best.map(|(_, x)| {
                [
                    (centre[0] + x[0]).clamp(lo[0], hi[0]),
                    (centre[1] + x[1]).clamp(lo[1], hi[1]),
                ]
            }),
        }
    }
}

/// min over the dual candidates y (weights on the faces, summing to 1) of
/// max over the box of Σ y_f·g_f: each is an upper bound on max_x min_f g_f (min ≤ any
/// average), and the least of them is its value (the vertices of the dual's arrangement:
/// one face, two faces whose gradients cancel in one coordinate, three in both). Uses the
/// slack-inflated values.
fn dual_min(g: &[([f64; 2], f64, f64)], half: [f64; 2]) -> f64 {
    let eval = |y: &[(usize, f64)]| -> f64 {
        let total: f64 = y.iter().map(|(_, w)| w).sum();
        if total <= 0.0 || !total.is_finite() {
            return f64::INFINITY;
        }
        let mut v = 0.0;
        let mut d = [0.0; 2];
        for &(i, w) in y {
            v += w * g[i].2;
            d[0] += w * g[i].0[0];
            d[1] += w * g[i].0[1];
        }
        (v + d[0].abs() * half[0] + d[1].abs() * half[1]) / total
    };
    let n = g.len();
    let mut m = f64::INFINITY;
    for i in 0..n {
        m = m.min(eval(&[(i, 1.0)]));
        for j in i + 1..n {
            for k in 0..2 {
                let (p, q) = (g[i].0[k], g[j].0[k]);
                if p * q < 0.0 {
                    m = m.min(eval(&[(i, q.abs()), (j, p.abs())]));
                }
            }
            for l in j + 1..n {
                // y ∝ (row 0) × (row 1): both gradient coordinates cancel.
                let r0 = [g[i].0[0], g[j].0[0], g[l].0[0]];
                let r1 = [g[i].0[1], g[j].0[1], g[l].0[1]];
                let y = [
                    r0[1] * r1[2] - r0[2] * r1[1],
                    r0[2] * r1[0] - r0[0] * r1[2],
                    r0[0] * r1[1] - r0[1] * r1[0],
                ];
                let s = if y.iter().all(|&w| w >= 0.0) {
                    1.0
                } else if y.iter().all(|&w| w <= 0.0) {
                    -1.0
                } else {
                    continue;
                };
                m = m.min(eval(&[(i, s * y[0]), (j, s * y[1]), (l, s * y[2])]));
            }
        }
    }
    m
}

/// max over the box of min_f g_f (without slack), from the vertices of the pieces: the
/// corners, where two faces are equal on a side of the box, where three are equal inside.
fn primal_max(g: &[([f64; 2], f64, f64)], half: [f64; 2]) -> Option<(f64, [f64; 2])> {
    let value = |x: [f64; 2]| -> f64 {
        g.iter()
            .map(|(d, v, _)| v + d[0] * x[0] + d[1] * x[1])
            .fold(f64::INFINITY, f64::min)
    };
    let inside = |x: [f64; 2]| x[0].abs() <= half[0] && x[1].abs() <= half[1];
    let mut best: Option<(f64, [f64; 2])> = None;
    let mut consider = |x: [f64; 2]| {
        if !x[0].is_finite() || !x[1].is_finite() {
            return;
        }
        let x = [x[0].clamp(-half[0], half[0]), x[1].clamp(-half[1], half[1])];
        let v = value(x);
        if best.is_none_or(|(b, _)| v > b) {
            best = Some((v, x));
        }
    };
    for s0 in [-1.0, 1.0] {
        for s1 in [-1.0, 1.0] {
            consider([s0 * half[0], s1 * half[1]]);
        }
    }
    let n = g.len();
    // g_i − g_j = e + p·x: the line where faces i and j are equal.
    let diff = |i: usize, j: usize| {
        (
            [g[i].0[0] - g[j].0[0], g[i].0[1] - g[j].0[1]],
            g[i].1 - g[j].1,
        )
    };
    for i in 0..n {
        for j in i + 1..n {
            let (p, e) = diff(i, j);
            for s in [-1.0, 1.0] {
                if p[1] != 0.0 {
                    let x0 = s * half[0];
                    consider([x0, -(e + p[0] * x0) / p[1]]);
                }
                if p[0] != 0.0 {
                    let x1 = s * half[1];
                    consider([-(e + p[1] * x1) / p[0], x1]);
                }
            }
            for l in j + 1..n {
                let (q, e2) = diff(i, l);
                let det = p[0] * q[1] - p[1] * q[0];
                if det != 0.0 {
                    let x = [(-e * q[1] + e2 * p[1]) / det, (-p[0] * e2 + q[0] * e) / det];
                    if inside(x) {
                        consider(x);
                    }
                }
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::Wrench;
    use crate::metrics::quality::quality;
    use crate::test_rng::Rng;

    fn random_pair(rng: &mut Rng) -> Pair {
        let phi = 0.05 + 0.6 * rng.next();
        let th = [rng.next() * 6.3, rng.next() * 6.3];
        let tt = [rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)];
        Pair {
            f: [
                [(th[0] - phi).cos(), (th[0] - phi).sin()],
                [(th[0] + phi).cos(), (th[0] + phi).sin()],
                [(th[1] - phi).cos(), (th[1] - phi).sin()],
                [(th[1] + phi).cos(), (th[1] + phi).sin()],
            ],
            b: [tt[0], -tt[0], tt[1], -tt[1]],
            a: phi.cos(),
            lambda: 0.3 + rng.next(),
        }
    }

    fn wrenches(p: &Pair, tau: [f64; 2]) -> Vec<Wrench> {
        (0..4)
            .map(|i| [p.f[i][0], p.f[i][1], p.z(i, tau[CONTACT[i]])])
            .collect()
    }

    #[test]
    fn face_orders_share_one_determinant() {
        let mut rng = Rng::new(17);
        for _ in 0..200 {
            let p = random_pair(&mut rng);
            let w = wrenches(&p, [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)]);
            let d = |a: Wrench, b: Wrench, c: Wrench| {
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            };
            let s = |a: Wrench, b: Wrench| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
            let det = d(s(w[1], w[0]), s(w[2], w[0]), s(w[3], w[0]));
            for (k, [pp, r, ss]) in FACES.iter().copied().enumerate() {
                let v = k;
                let here = d(s(w[r], w[pp]), s(w[ss], w[pp]), s(w[v], w[pp]));
                assert!((here - det).abs() <= 1e-12 * (1.0 + det.abs()), "{k}");
            }
        }
    }

    /// On random pairs and boxes, the bound is above Q at 400 points of the box, and the
    /// argmax is a grasp of the box whose Q is positive; boxes without force closure are
    /// bounded to 0, and those with some often close to the samples' best.
    #[test]
    fn bound_holds_over_random_boxes() {
        let mut rng = Rng::new(99);
        let (mut tight, mut closing, mut empty) = (0, 0, 0);
        for _ in 0..3000 {
            let p = random_pair(&mut rng);
            let c = [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)];
            let h = [rng.log_range(1e-4, 2.0), rng.log_range(1e-4, 2.0)];
            let (lo, hi) = ([c[0] - h[0], c[1] - h[1]], [c[0] + h[0], c[1] + h[1]]);
            let fb = p.bound(lo, hi);
            let mut most = 0.0_f64;
            for _ in 0..400 {
                let t = [rng.range(lo[0], hi[0]), rng.range(lo[1], hi[1])];
                let q = quality(&wrenches(&p, t)).unwrap();
                most = most.max(q);
                assert!(q <= fb.bound, "Q {q} above the bound {} at {t:?}", fb.bound);
            }
            if let Some(t) = fb.argmax {
                assert!(t[0] >= lo[0] && t[0] <= hi[0] && t[1] >= lo[1] && t[1] <= hi[1]);
                let q = quality(&wrenches(&p, t)).unwrap();
                assert!(q > 0.0 || fb.bound < 1e-9, "argmax not force closure");
                assert!(q <= fb.bound);
                most = most.max(q);
            }
            if most > 0.0 {
                closing += 1;
                if fb.bound <= most * 1.01 {
                    tight += 1;
                }
            } else if fb.bound == 0.0 {
                empty += 1;
            }
        }
        // The relaxation is exact across the ridge: boxes without force closure are
        // proved empty (2 784 of the 2 789 here), and of the 211 with some, 87 are bounded
        // within 1 % of the best of 400 samples.
        assert!(closing > 150, "{closing}");
        assert!(3 * tight > closing, "{tight} of {closing}");
        assert!(100 * empty > 99 * (3000 - closing), "{empty}");
    }

    /// As a box shrinks about a force-closure point, the bound tends to Q there.
    #[test]
    fn bound_is_tight_on_small_boxes() {
        let mut rng = Rng::new(5);
        let mut seen = 0;
        while seen < 300 {
            let p = random_pair(&mut rng);
            let t = [rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)];
            let q = quality(&wrenches(&p, t)).unwrap();
            if q <= 1e-3 {
                continue;
            }
            seen += 1;
            let h = 1e-7;
            let fb = p.bound([t[0] - h, t[1] - h], [t[0] + h, t[1] + h]);
            assert!(fb.bound >= q && fb.bound <= q + 1e-5, "{} vs {q}", fb.bound);
        }
    }
}
