//! The facet bound of a box of friction contacts (docs/synthesis.md, "The facet bound"): for a
//! triple F of primitive wrenches, the plane through them moves with the contacts' torques, and
//! every ⟨N_F(τ), w_j(τ)⟩ is affine in τ (the forces are fixed; a determinant is linear in its
//! torque row). With the normal's length bounded below by its tangent at the box centre and
//! the other primitives' excess over the plane bounded over the box, each triple gives an
//! affine-over-affine bound on Q; a dual certificate (weights on the triples, from a small LP)
//! bounds their minimum over the whole box. Exact to first order in the box's size, so a
//! ridge of equal Q is closed by boxes far wider than the support bound needs.

use crate::geometry::point::cross;
use crate::synthesis::facet_lp::{simplex, Dual, K, MAX_TRIPLES};
use crate::tolerances::FACE_SLACK;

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

/// A triple's plane over the box before the other primitives are looked at: N's force part
/// (affine), its torque part, |N(c)|, the offset numerator ℓ = ⟨N, w_P⟩ (affine) and the
/// tangent lower bound of |N| (affine).
#[derive(Debug, Clone, Copy, Default)]
struct Plane {
    v: [usize; 3],
    nx: Affine,
    ny: Affine,
    nz: f64,
    ell: Affine,
    den: Affine,
}

impl Plane {
    /// ⟨N, w⟩ = N_x f_x + N_y f_y + N_z z, affine in τ.
    fn dot(&self, w: &Prim) -> Affine {
        self.nx
            .comb(w.f[0], self.ny, w.f[1])
            .comb(1.0, Affine::of(w), self.nz)
    }

    /// The LP row of the triple without its excess (see [`dual`]): (ℓ − t0·ν)/ν(c) at the
    /// centre and how far it moves over the box.
    fn row(&self, half: &[f64; K], t0: f64) -> (f64, f64) {
        let a = (self.ell.v - t0 * self.den.v) / self.den.v;
        let r = (0..K)
            .map(|i| (self.ell.g[i] - t0 * self.den.g[i]).abs() * half[i])
            .sum::<f64>()
            / self.den.v;
        (a, r)
    }
}

/// The plane of the triple (p, r, s) over the box, or None when its normal vanishes at the
/// centre.
fn plane(prims: &[Prim], v: [usize; 3]) -> Option<Plane> {
    let [p, r, s] = v;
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
    let norm = (nx.v * nx.v + ny.v * ny.v + nz * nz).sqrt();
    // Zero, NaN or infinite: no usable plane.
    if !norm.is_finite() || norm.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
        return None;
    }
    // |N(τ)| ≥ ⟨N(τ), N(c)⟩/|N(c)| (Cauchy–Schwarz), affine.
    let den = nx.comb(nx.v / norm, ny, ny.v / norm).plus(nz * nz / norm);
    let mut plane = Plane {
        v,
        nx,
        ny,
        nz,
        ell: Affine::default(),
        den,
    };
    plane.ell = plane.dot(wp);
    Some(plane)
}

/// The triple's bound over the box `half`, or None when its normal may vanish in the box.
/// `mag`: a bound on every |z| over the box (plus 1).
fn triple(prims: &[Prim], pl: &Plane, half: &[f64; K], mag: f64) -> Option<Triple> {
    // The other primitives' excess over the plane: ⟨N, w_j − w_P⟩ at most `excess`.
    let mut excess = 0.0_f64;
    for (j, w) in prims.iter().enumerate() {
        if !pl.v.contains(&j) {
            excess = excess.max(pl.dot(w).sub(pl.ell).max(half));
        }
    }
    // Rounding: every term is a product of at most three factors of size `mag` (forces are
    // unit vectors, differences at most 2), a few dozen roundings each.
    let slack = FACE_SLACK * 64.0 * mag * mag * mag;
    let den_slack = FACE_SLACK * 16.0 * mag * mag;
    // The tangent bound must stay positive over the box.
    let den_min = pl.den.v - (0..K).map(|i| pl.den.g[i].abs() * half[i]).sum::<f64>();
    if den_min - den_slack <= 0.0 {
        return None;
    }
    Some(Triple {
        num: pl.ell.plus(excess + slack),
        den: pl.den.plus(-den_slack),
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
        // Not decreasing (or NaN): no root to the right.
        if slope.partial_cmp(&0.0) != Some(std::cmp::Ordering::Less) {
            return f64::INFINITY;
        }
        // Convex and piecewise linear: the tangent's root is at most ψ's (from the left).
        let next = t - (v + 2.0 * err) / slope;
        t = next.max(t) * (1.0 + 4.0 * f64::EPSILON) + f64::MIN_POSITIVE;
    }
    f64::INFINITY
}

/// No grasp of the box `half` (about the centre where `prims` are evaluated) has Q above the
/// result: the facet bound over the triples `faces` (indices into `prims`; past
/// [`MAX_TRIPLES`] left out: fewer triples bound no less), weighted by the dual of the LP
/// linearised at `t0`. Infinity when no certificate is found.
pub(crate) fn facet_bound(prims: &[Prim], half: &[f64; K], faces: &[[u8; 3]], t0: f64) -> f64 {
    let mag = 1.0
        + prims.iter().fold(0.0_f64, |m, p| {
            m.max(p.z.abs() + p.dz.abs() * half[p.contact])
        });
    // The planes first; a triple whose linearised row (below) cannot be the smallest
    // anywhere in the box would get no weight: it is left out before its excess is computed
    // (any subset of triples bounds Q: leaving one out is safe).
    let mut planes = [Plane::default(); MAX_TRIPLES];
    let mut rows = [(0.0, 0.0); MAX_TRIPLES];
    let mut np = 0;
    let mut nearest = f64::INFINITY;
    for f in faces {
        if np == MAX_TRIPLES {
            break;
        }
        if let Some(pl) = plane(prims, f.map(usize::from)) {
            let (a, r) = pl.row(half, t0);
            nearest = nearest.min(a + r);
            planes[np] = pl;
            rows[np] = (a, r);
            np += 1;
        }
    }
    let mut ts = [Triple {
        num: Affine::default(),
        den: Affine::default(),
    }; MAX_TRIPLES];
    let mut n = 0;
    for (pl, &(a, r)) in planes[..np].iter().zip(&rows) {
        if a - r > nearest {
            continue;
        }
        if let Some(t) = triple(prims, pl, half, mag) {
            ts[n] = t;
            n += 1;
        }
    }
    let ts = &ts[..n];
    if ts.is_empty() {
        return f64::INFINITY;
    }
    let mut y = [0.0; MAX_TRIPLES];
    if !dual(ts, half, t0, &mut y[..n]) {
        return f64::INFINITY;
    }
    root(ts, &y[..n], half)
}

/// Weights `y` on the triples from the LP min over y ≥ 0, Σ y = 1, of the box maximum of
/// Σ y_F (num_F − t0·den_F)/den_F(c) ([`simplex`]); any nonnegative weights are a
/// certificate, so the solver's rounding costs only tightness. Triples that are nowhere the
/// smallest over the box get no weight (nor a column). False when the solver gives up.
fn dual(ts: &[Triple], half: &[f64; K], t0: f64, y: &mut [f64]) -> bool {
    let mut rows = [Affine::default(); MAX_TRIPLES];
    for (r, tr) in rows.iter_mut().zip(ts) {
        let a = tr.num.comb(1.0, tr.den, -t0);
        *r = a.comb(1.0 / tr.den.v, a, 0.0);
    }
    let rows = &rows[..ts.len()];
    let reach = |r: &Affine| (0..K).map(|i| r.g[i].abs() * half[i]).sum::<f64>();
    let best = rows
        .iter()
        .map(|r| r.v + reach(r))
        .fold(f64::INFINITY, f64::min);
    let mut cols = [0usize; MAX_TRIPLES];
    let mut m = 0;
    for (f, r) in rows.iter().enumerate() {
        if r.v - reach(r) <= best {
            cols[m] = f;
            m += 1;
        }
    }
    let mut dims = [0usize; K];
    let mut d = 0;
    for (i, &x) in half.iter().enumerate() {
        if x > 0.0 {
            dims[d] = i;
            d += 1;
        }
    }
    let mut lp = Dual {
        m,
        d,
        a: [0.0; MAX_TRIPLES],
        g: [[0.0; MAX_TRIPLES]; K],
        h: [0.0; K],
    };
    // The LP in the box's own scale: each gradient times its half-width (the row's reach
    // along that torque, in units of Q), with unit costs. Every entry is then unit-free and
    // of the size of Q, so the solver's absolute tolerances mean the same for a box of
    // 10⁻⁶ and of 10⁶ in the polygon's unit (with g and h apart, a wide box's tiny
    // gradients fell under the pivot threshold and the solver returned no weight at all).
    for (c, &f) in cols[..m].iter().enumerate() {
        lp.a[c] = rows[f].v;
        for (r, &i) in dims[..d].iter().enumerate() {
            lp.g[r][c] = rows[f].g[i] * half[i];
        }
    }
    lp.h[..d].fill(1.0);
    let Some(w) = simplex(&lp) else {
        return false;
    };
    y.fill(0.0);
    for (c, &f) in cols[..m].iter().enumerate() {
        y[f] = w[c].max(0.0) / ts[f].den.v;
    }
    certificate(y)
}

/// Weights that certify something: finite, nonnegative and not all zero, scaled so that the
/// largest is 1 (an all-zero ψ is ≤ 0 at every t and proves nothing; tiny weights would lose
/// the rounding bound's meaning to underflow). False when no such weights are left.
fn certificate(y: &mut [f64]) -> bool {
    let top = y.iter().fold(0.0_f64, |m, &w| if w > m { w } else { m });
    if !(top.is_finite() && top > 0.0) || y.iter().any(|w| !w.is_finite() || *w < 0.0) {
        return false;
    }
    for w in y.iter_mut() {
        *w /= top;
    }
    true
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
