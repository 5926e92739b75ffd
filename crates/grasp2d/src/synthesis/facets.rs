//! The facet bound of a box of friction contacts (docs/synthesis.md, "The facet bound"): for a
//! triple F of primitive wrenches, the plane through them moves with the contacts' torques, and
//! every ⟨N_F(τ), w_j(τ)⟩ is affine in τ (the forces are fixed; a determinant is linear in its
//! torque row). With the normal's length bounded below by its tangent at the box centre and
//! the other primitives' excess over the plane bounded over the box, each triple gives an
//! affine-over-affine bound on Q; a dual certificate (weights on the triples, from a small LP)
//! bounds their minimum over the whole box. Exact to first order in the box's size, so a
//! ridge of equal Q is closed by boxes far wider than the support bound needs.

use crate::tolerances::FACE_SLACK;

/// Most contacts of a box.
const K: usize = 4;

/// A primitive wrench over a box: force direction, torque coordinate at the box centre, its
/// slope in its contact's normal torque and the contact.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Prim {
    pub f: [f64; 2],
    pub z: f64,
    pub dz: f64,
    pub contact: usize,
}

/// An affine function of the offsets x = τ − centre: value at the centre and gradient.
#[derive(Debug, Clone, Copy, Default)]
struct Affine {
    v: f64,
    g: [f64; K],
}

impl Affine {
    fn of(p: &Prim) -> Affine {
        let mut g = [0.0; K];
        g[p.contact] = p.dz;
        Affine { v: p.z, g }
    }
    fn sub(self, o: Affine) -> Affine {
        Affine {
            v: self.v - o.v,
            g: std::array::from_fn(|i| self.g[i] - o.g[i]),
        }
    }
    /// a·self + b·o.
    fn comb(self, a: f64, o: Affine, b: f64) -> Affine {
        Affine {
            v: a * self.v + b * o.v,
            g: std::array::from_fn(|i| a * self.g[i] + b * o.g[i]),
        }
    }
    fn plus(self, c: f64) -> Affine {
        Affine {
            v: self.v + c,
            ..self
        }
    }
    /// Its maximum over the box |x_i| ≤ h_i.
    fn max(&self, h: &[f64; K]) -> f64 {
        self.v + (0..K).map(|i| self.g[i].abs() * h[i]).sum::<f64>()
    }
}

/// One triple's bound Q(τ) ≤ max(0, num(τ)/den(τ)) over the box, den > 0 there.
#[derive(Debug, Clone, Copy)]
struct Triple {
    num: Affine,
    den: Affine,
}

fn cross(p: [f64; 2], q: [f64; 2]) -> f64 {
    p[0] * q[1] - p[1] * q[0]
}

/// The triple (p, r, s) over the box `half`, or None when its normal may vanish in the box.
/// `mag`: a bound on every |z| over the box (plus 1).
fn triple(prims: &[Prim], [p, r, s]: [usize; 3], half: &[f64; K], mag: f64) -> Option<Triple> {
    let (wp, wr, ws) = (&prims[p], &prims[r], &prims[s]);
    let du = [wr.f[0] - wp.f[0], wr.f[1] - wp.f[1]];
    let dv = [ws.f[0] - wp.f[0], ws.f[1] - wp.f[1]];
    let zp = Affine::of(wp);
    let a = Affine::of(wr).sub(zp);
    let b = Affine::of(ws).sub(zp);
    // N = (R − P) × (S − P): force part A·(−v_y, v_x) − B·(−u_y, u_x), torque part u × v.
    let nx = a.comb(-dv[1], b, du[1]);
    let ny = a.comb(dv[0], b, -du[0]);
    let nz = cross(du, dv);
    let norm = nx.v.hypot(ny.v).hypot(nz);
    if !(norm > 0.0) || !norm.is_finite() {
        return None;
    }
    // ⟨N, w_j⟩ = N_x f_x + N_y f_y + N_z z_j, affine in τ.
    let dot = |w: &Prim| nx.comb(w.f[0], ny, w.f[1]).comb(1.0, Affine::of(w), nz);
    let ell = dot(wp);
    // The other primitives' excess over the plane: ⟨N, w_j − w_P⟩ at most `excess`.
    let mut excess = 0.0_f64;
    for (j, w) in prims.iter().enumerate() {
        if j != p && j != r && j != s {
            excess = excess.max(dot(w).sub(ell).max(half));
        }
    }
    // |N(τ)| ≥ ⟨N(τ), N(c)⟩/|N(c)| (Cauchy–Schwarz), affine; positive over the box or unusable.
    let den = nx.comb(nx.v / norm, ny, ny.v / norm).plus(nz * nz / norm);
    // Rounding: every term is a product of at most three factors of size `mag` (forces are
    // unit vectors, differences at most 2), a few dozen roundings each.
    let slack = FACE_SLACK * 64.0 * mag * mag * mag;
    let den_min = den.v - (0..K).map(|i| den.g[i].abs() * half[i]).sum::<f64>();
    let den = den.plus(-FACE_SLACK * 16.0 * mag * mag);
    if den_min - FACE_SLACK * 16.0 * mag * mag <= 0.0 {
        return None;
    }
    Some(Triple {
        num: ell.plus(excess + slack),
        den,
    })
}

/// ψ(t) = max over the box of Σ y_F (num_F − t·den_F), and its rounding bound.
fn psi(ts: &[Triple], y: &[f64], half: &[f64; K], t: f64) -> (f64, f64, f64) {
    let mut v = 0.0;
    let mut mag = 0.0;
    let mut slope_v = 0.0;
    let mut p = [0.0; K];
    let mut q = [0.0; K];
    for (tr, &w) in ts.iter().zip(y) {
        v += w * (tr.num.v - t * tr.den.v);
        mag += w * (tr.num.v.abs() + t * tr.den.v.abs());
        slope_v -= w * tr.den.v;
        for i in 0..K {
            p[i] += w * tr.num.g[i];
            q[i] += w * tr.den.g[i];
        }
    }
    let mut slope = slope_v;
    for i in 0..K {
        let d = p[i] - t * q[i];
        v += half[i] * d.abs();
        mag += half[i] * (p[i].abs() + t * q[i].abs());
        // Right derivative of h|p − t q| in t.
        slope += half[i]
            * if d > 0.0 || (d == 0.0 && q[i] < 0.0) {
                -q[i]
            } else {
                q[i]
            };
    }
    (v, slope, mag)
}

/// The smallest t ≥ 0 certified by the weights y: ψ(t) ≤ 0 (with its rounding), or infinity.
fn root(ts: &[Triple], y: &[f64], half: &[f64; K]) -> f64 {
    let mut t = 0.0_f64;
    for _ in 0..12 {
        let (v, slope, mag) = psi(ts, y, half, t);
        let err = 8.0 * f64::EPSILON * mag;
        if v + err <= 0.0 {
            return t;
        }
        if !(slope < 0.0) {
            return f64::INFINITY;
        }
        // Convex and piecewise linear: the tangent's root is at most ψ's (from the left).
        let next = t - (v + 2.0 * err) / slope;
        t = next.max(t) * (1.0 + 4.0 * f64::EPSILON) + f64::MIN_POSITIVE;
    }
    f64::INFINITY
}

/// No grasp of the box `half` (about the centre where `prims` are evaluated) has Q above the
/// result: the facet bound over the triples `faces` (indices into `prims`), weighted by the
/// dual of the LP linearised at `t0`. Infinity when no certificate is found.
pub(crate) fn facet_bound(prims: &[Prim], half: &[f64; K], faces: &[[u8; 3]], t0: f64) -> f64 {
    let mag = 1.0
        + prims.iter().fold(0.0_f64, |m, p| {
            m.max(p.z.abs() + p.dz.abs() * half[p.contact])
        });
    let ts: Vec<Triple> = faces
        .iter()
        .filter_map(|f| triple(prims, f.map(usize::from), half, mag))
        .collect();
    if ts.is_empty() {
        return f64::INFINITY;
    }
    let Some(y) = dual(&ts, half, t0) else {
        return f64::INFINITY;
    };
    root(&ts, &y, half)
}

/// Weights on the triples from the LP min over y ≥ 0, Σ y = 1, of the box maximum of
/// Σ y_F (num_F − t0·den_F)/den_F(c) ([`simplex`]); any nonnegative weights are a
/// certificate, so the solver's rounding costs only tightness. Triples that are nowhere the
/// smallest over the box get no weight (nor a column).
fn dual(ts: &[Triple], half: &[f64; K], t0: f64) -> Option<Vec<f64>> {
    let rows: Vec<Affine> = ts
        .iter()
        .map(|tr| {
            let a = tr.num.comb(1.0, tr.den, -t0);
            a.comb(1.0 / tr.den.v, a, 0.0)
        })
        .collect();
    let reach = |r: &Affine| (0..K).map(|i| r.g[i].abs() * half[i]).sum::<f64>();
    let best = rows
        .iter()
        .map(|r| r.v + reach(r))
        .fold(f64::INFINITY, f64::min);
    let cols: Vec<usize> = (0..rows.len())
        .filter(|&f| rows[f].v - reach(&rows[f]) <= best)
        .collect();
    let dims: Vec<usize> = (0..K).filter(|&i| half[i] > 0.0).collect();
    let a: Vec<f64> = cols.iter().map(|&f| rows[f].v).collect();
    let g: Vec<Vec<f64>> = dims
        .iter()
        .map(|&i| cols.iter().map(|&f| rows[f].g[i]).collect())
        .collect();
    let h: Vec<f64> = dims.iter().map(|&i| half[i]).collect();
    let w = simplex(&a, &g, &h)?;
    let mut y = vec![0.0; ts.len()];
    for (&f, wf) in cols.iter().zip(w) {
        y[f] = wf.max(0.0) / ts[f].den.v;
    }
    Some(y)
}

/// min over y ≥ 0 with Σ y = 1 of a·y + Σ_i h_i |g_i·y| (m weights, d ≤ 4 rows g_i), by the
/// primal simplex on a dense tableau: variables y, s_i ≥ |g_i·y| and the surplus p_i, n_i of
/// s_i − g_i·y ≥ 0, s_i + g_i·y ≥ 0; Bland's rule, from the basis of the single best weight.
fn simplex(a: &[f64], g: &[Vec<f64>], h: &[f64]) -> Option<Vec<f64>> {
    let (m, d) = (a.len(), g.len());
    if m == 0 {
        return None;
    }
    let (rows, cols) = (1 + 2 * d, m + 3 * d);
    // Columns: y (m), s (d), p (d), n (d); the right-hand side last.
    let width = cols + 1;
    let mut t = vec![0.0; rows * width];
    let mut cost = vec![0.0; cols];
    cost[..m].copy_from_slice(a);
    cost[m..m + d].copy_from_slice(h);
    for j in 0..m {
        t[j] = 1.0;
    }
    t[cols] = 1.0;
    for i in 0..d {
        let (rp, rn) = ((1 + i) * width, (1 + d + i) * width);
        for j in 0..m {
            t[rp + j] = -g[i][j];
            t[rn + j] = g[i][j];
        }
        t[rp + m + i] = 1.0;
        t[rn + m + i] = 1.0;
        t[rp + m + d + i] = -1.0;
        t[rn + m + 2 * d + i] = -1.0;
    }
    // The start: the weight of least a + Σ h|g|, each s_i at |g_i|, the surplus that is not 0.
    let start = (0..m)
        .min_by(|&x, &y| {
            let v = |j: usize| a[j] + (0..d).map(|i| h[i] * g[i][j].abs()).sum::<f64>();
            v(x).total_cmp(&v(y))
        })
        .unwrap_or(0);
    let mut basis = vec![0usize; rows];
    basis[0] = start;
    for i in 0..d {
        basis[1 + i] = m + i;
        basis[1 + d + i] = if g[i][start] >= 0.0 {
            m + 2 * d + i
        } else {
            m + d + i
        };
    }
    let pivot = |t: &mut [f64], r: usize, c: usize| -> bool {
        let p = t[r * width + c];
        if p.abs() < 1e-300 || !p.is_finite() {
            return false;
        }
        for x in &mut t[r * width..(r + 1) * width] {
            *x /= p;
        }
        for q in 0..rows {
            if q != r {
                let f = t[q * width + c];
                if f != 0.0 {
                    for x in 0..width {
                        t[q * width + x] -= f * t[r * width + x];
                    }
                }
            }
        }
        true
    };
    // Bring the starting basis in: its rows are independent (module docs), pivot on each
    // basic column in a row not yet used.
    let mut used = vec![false; rows];
    for &c in &basis.clone() {
        let r = (0..rows)
            .filter(|&r| !used[r])
            .max_by(|&x, &y| t[x * width + c].abs().total_cmp(&t[y * width + c].abs()))?;
        if !pivot(&mut t, r, c) {
            return None;
        }
        used[r] = true;
        basis[r] = c;
    }
    for _ in 0..64 {
        // Reduced costs; Bland: the first improving column.
        let entering = (0..cols).find(|&j| {
            if basis.contains(&j) {
                return false;
            }
            let r: f64 = cost[j]
                - (0..rows)
                    .map(|q| cost[basis[q]] * t[q * width + j])
                    .sum::<f64>();
            r < -1e-13 * (1.0 + cost[j].abs())
        });
        let Some(c) = entering else { break };
        // Ratio test (Bland: the first basic index among ties).
        let mut leave: Option<(usize, f64)> = None;
        for q in 0..rows {
            let x = t[q * width + c];
            if x > 1e-13 {
                let ratio = t[q * width + cols].max(0.0) / x;
                if leave.is_none_or(|(l, b)| ratio < b || (ratio == b && basis[q] < basis[l])) {
                    leave = Some((q, ratio));
                }
            }
        }
        let (r, _) = leave?;
        if !pivot(&mut t, r, c) {
            return None;
        }
        basis[r] = c;
    }
    let mut y = vec![0.0; m];
    for q in 0..rows {
        if basis[q] < m {
            y[basis[q]] = t[q * width + cols];
        }
    }
    Some(y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::Wrench;
    use crate::metrics::exact_small::fast_verdict_normals_and_faces;
    use crate::metrics::quality::quality;
    use crate::test_rng::Rng;

    /// k contacts: per contact a normal direction, a tangential torque; one φ and λ.
    struct Case {
        theta: Vec<f64>,
        tt: Vec<f64>,
        phi: f64,
        lambda: f64,
    }

    impl Case {
        fn random(rng: &mut Rng, k: usize) -> Case {
            Case {
                theta: (0..k).map(|_| rng.next() * 6.3).collect(),
                tt: (0..k).map(|_| rng.range(-1.0, 1.0)).collect(),
                phi: 0.05 + 0.6 * rng.next(),
                lambda: 0.3 + rng.next(),
            }
        }

        /// The primitive wrenches at normal torques `tau` (contact-major, right then left).
        fn prims(&self, tau: &[f64]) -> Vec<Prim> {
            let a = self.phi.cos();
            let mut out = Vec::new();
            for (i, &t) in tau.iter().enumerate() {
                for side in [-1.0, 1.0] {
                    let th = self.theta[i] + side * self.phi;
                    out.push(Prim {
                        f: [th.cos(), th.sin()],
                        z: self.lambda * (a * t - side * self.tt[i]),
                        dz: self.lambda * a,
                        contact: i,
                    });
                }
            }
            out
        }

        fn wrenches(&self, tau: &[f64]) -> Vec<Wrench> {
            self.prims(tau)
                .iter()
                .map(|p| [p.f[0], p.f[1], p.z])
                .collect()
        }

        /// The facet bound over `c ± h`, with the faces of the hull at `c`.
        fn bound(&self, c: &[f64], h: &[f64; K]) -> Option<(f64, f64)> {
            let w = self.wrenches(c);
            let (mut normals, mut faces) = (Vec::new(), Vec::new());
            let v = fast_verdict_normals_and_faces(&w, &mut normals, &mut faces)?;
            assert_eq!(normals.len(), faces.len());
            Some((facet_bound(&self.prims(c), h, &faces, v.quality), v.quality))
        }
    }

    /// On random sets of three and four contacts and random boxes, the bound is above Q at
    /// 300 points of the box and at its corners; it is finite on most boxes.
    #[test]
    fn bound_holds_over_random_boxes() {
        let mut rng = Rng::new(41);
        let (mut finite, mut closing, mut tried) = (0, 0, 0);
        for n in 0..3000 {
            let k = 3 + n % 2;
            let case = Case::random(&mut rng, k);
            let c: Vec<f64> = (0..k).map(|_| rng.range(-1.5, 1.5)).collect();
            let mut h = [0.0; K];
            for x in h.iter_mut().take(k) {
                *x = rng.log_range(1e-4, 1.0);
            }
            let Some((b, q0)) = case.bound(&c, &h) else {
                continue;
            };
            tried += 1;
            if b.is_finite() {
                finite += 1;
            }
            if q0 > 0.0 {
                closing += 1;
            }
            let check = |tau: Vec<f64>| {
                let q = quality(&case.wrenches(&tau)).unwrap();
                assert!(
                    q <= b,
                    "Q {q} above the bound {b} at {tau:?} (centre {c:?}, half {h:?})"
                );
            };
            for _ in 0..300 {
                check(
                    (0..k)
                        .map(|i| rng.range(c[i] - h[i], c[i] + h[i]))
                        .collect(),
                );
            }
            for corner in 0..1usize << k {
                check(
                    (0..k)
                        .map(|i| c[i] + if corner >> i & 1 == 1 { h[i] } else { -h[i] })
                        .collect(),
                );
            }
        }
        assert!(tried > 2500 && closing > 300, "{tried} {closing}");
        assert!(2 * finite > tried, "finite on {finite} of {tried}");
    }

    /// On small boxes about a force-closure grasp the bound is within second order of the
    /// largest Q at the box's corners (the support bound is first order above it: λ·h).
    #[test]
    fn bound_is_second_order_on_small_boxes() {
        let mut rng = Rng::new(7);
        let mut seen = 0;
        while seen < 300 {
            let k = 3 + seen % 2;
            let case = Case::random(&mut rng, k);
            let c: Vec<f64> = (0..k).map(|_| rng.range(-1.5, 1.5)).collect();
            let mut h = [0.0; K];
            for x in h.iter_mut().take(k) {
                *x = 1e-4;
            }
            let Some((b, q)) = case.bound(&c, &h) else {
                continue;
            };
            if q <= 1e-2 {
                continue;
            }
            let most = (0..1usize << k)
                .map(|corner| {
                    let tau: Vec<f64> = (0..k)
                        .map(|i| c[i] + if corner >> i & 1 == 1 { h[i] } else { -h[i] })
                        .collect();
                    quality(&case.wrenches(&tau)).unwrap()
                })
                .fold(q, f64::max);
            seen += 1;
            assert!(b >= most && b <= most + 1e-9, "{b} vs {most}");
        }
    }
}
