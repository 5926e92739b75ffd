//! The distance D(τ) from the origin to a face of P₁ as a function of one torque
//! (paper 000, section 2.1, eq. 3–11, with the constants corrected in docs/conventions.md).
//!
//! The face is the plane through ω₁ = (cos α₁, sin α₁, λτ₁), ω₂ = (cos α₂, sin α₂, λτ₂)
//! and ω₃ = (cos α₃, sin α₃, λτ₃), with τ₃ free:
//!
//! D(τ₃) = |k₁ + k₂z| / √((k₃ + k₄z)² + (k₅ + k₆z)² + k₇²),  z = λτ₃   (eq. 3)
//!
//! The numerator k₁ + k₂z is det[ω₁ ω₂ ω₃], the denominator the norm of the face normal
//! (ω₂ − ω₁) × (ω₃ − ω₁). Properties used by the fourth-finger solver: D is continuous,
//! vanishes at z = −k₁/k₂, tends to L = |k₂|/√(k₄² + k₆²) as τ₃ → ±∞ (property 3,
//! Proposition 1) and has a single maximum τ_M (eq. 11).

/// D(τ) for one face; the constants are those of eq. 4–10 (docs/conventions.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceDistance {
    /// k₁ … k₇ of eq. 4–10, in wrench units (torques multiplied by λ).
    pub k: [f64; 7],
    /// The metric factor λ: the free torque enters as z = λτ.
    pub lambda: f64,
}

/// A polynomial a₀ + a₁z + a₂z² + … (lowest degree first).
pub(crate) type Poly = [f64; 5];

impl FaceDistance {
    /// The face through the fixed wrenches (α₁, τ₁), (α₂, τ₂) and the free one of direction α₃.
    pub fn new(alpha1: f64, tau1: f64, alpha2: f64, tau2: f64, alpha3: f64, lambda: f64) -> Self {
        Self::from_unit_forces(
            alpha1.sin_cos(),
            tau1,
            alpha2.sin_cos(),
            tau2,
            alpha3.sin_cos(),
            lambda,
        )
    }

    /// As [`FaceDistance::new`] with each direction given as `(sin α, cos α)`, so a caller
    /// that builds several faces of the same forces computes each sine and cosine once
    /// (sin(a − b) = sin a cos b − cos a sin b).
    pub fn from_unit_forces(
        (s1, c1): (f64, f64),
        tau1: f64,
        (s2, c2): (f64, f64),
        tau2: f64,
        (s3, c3): (f64, f64),
        lambda: f64,
    ) -> Self {
        let (z1, z2) = (lambda * tau1, lambda * tau2);
        let sin_diff = |sa: f64, ca: f64, sb: f64, cb: f64| sa * cb - ca * sb;
        let k = [
            sin_diff(s3, c3, s2, c2) * z1 + sin_diff(s1, c1, s3, c3) * z2, // eq. 4
            sin_diff(s2, c2, s1, c1),                                      // eq. 5
            (s2 - s3) * z1 + (s3 - s1) * z2,                               // eq. 6
            s1 - s2,                                                       // eq. 7
            (c3 - c2) * z1 + (c1 - c3) * z2,                               // eq. 8
            c2 - c1,                                                       // eq. 9
            sin_diff(s2, c2, s3, c3) + sin_diff(s3, c3, s1, c1) + sin_diff(s1, c1, s2, c2), // eq. 10
        ];
        FaceDistance { k, lambda }
    }

    /// Signed numerator k₁ + k₂z = det[ω₁ ω₂ ω₃] at torque `tau`.
    pub fn numerator(&self, tau: f64) -> f64 {
        self.k[0] + self.k[1] * self.lambda * tau
    }

    /// The squared denominator as a quadratic in z: (A, 2B, C) with
    /// A = k₄² + k₆², B = k₃k₄ + k₅k₆, C = k₃² + k₅² + k₇².
    fn quadratic(&self) -> (f64, f64, f64) {
        let k = &self.k;
        (
            k[3] * k[3] + k[5] * k[5],
            k[2] * k[3] + k[4] * k[5],
            k[2] * k[2] + k[4] * k[4] + k[6] * k[6],
        )
    }

    /// D at torque `tau` (eq. 3). Where the face degenerates (two of its wrenches
    /// coincide, possible only when the free force is parallel to a fixed one) the value
    /// is the continuous extension, which is then the constant [`FaceDistance::limit`].
    pub fn eval(&self, tau: f64) -> f64 {
        let z = self.lambda * tau;
        let (a, b, c) = self.quadratic();
        let den2 = (a * z + 2.0 * b) * z + c;
        let num = (self.k[0] + self.k[1] * z).abs();
        if den2 > 1e-28 * (a * z * z + c).max(f64::MIN_POSITIVE) && den2 > 0.0 {
            num / den2.sqrt()
        } else {
            self.limit()
        }
    }

    /// The torque where D vanishes, −k₁/k₂ (property 2); `None` when k₂ = 0.
    pub fn zero(&self) -> Option<f64> {
        if self.k[1] == 0.0 {
            None
        } else {
            Some(-self.k[0] / (self.k[1] * self.lambda))
        }
    }

    /// L = lim_{τ→±∞} D(τ) = |k₂| / √(k₄² + k₆²) (property 3). When k₄ = k₆ = 0 the free
    /// force is parallel to both fixed ones and D is the constant |k₁| / √(k₃² + k₅² + k₇²).
    pub fn limit(&self) -> f64 {
        let (a, _, c) = self.quadratic();
        if a > 0.0 {
            self.k[1].abs() / a.sqrt()
        } else if c > 0.0 {
            self.k[0].abs() / c.sqrt()
        } else {
            0.0
        }
    }

    /// Whether D does not depend on τ: the face plane contains the τ axis direction
    /// (two of its wrenches have the same force), e.g. two fingers on one edge.
    pub fn is_constant(&self) -> bool {
        // D constant ⇔ the numerator and the denominator's square root are proportional:
        // the quadratic is a perfect square A(z − z₀)² whose root z₀ is the numerator's zero,
        // or both the numerator slope and A vanish.
        let (a, b, c) = self.quadratic();
        let scale = a.abs() + b.abs() + c.abs();
        if a <= 1e-24 * scale.max(1.0) {
            return self.k[1].abs() <= 1e-12;
        }
        let disc = b * b - a * c;
        if disc.abs() > 1e-12 * (b * b).max(a * c).max(f64::MIN_POSITIVE) {
            return false;
        }
        let z0 = -b / a;
        (self.k[0] + self.k[1] * z0).abs()
            <= 1e-9 * (self.k[0].abs() + self.k[1].abs() * z0.abs()).max(1e-300)
    }

    /// The torque τ_M of the single maximum of D (eq. 11):
    /// τ_M = [(k₃² + k₇² + k₅²)k₂ − (k₃k₄ + k₅k₆)k₁] / [−k₂(k₃k₄ + k₅k₆) + k₁(k₄² + k₆²)],
    /// `None` when D has no finite maximum (denominator 0: D monotone or constant).
    pub fn maximum(&self) -> Option<f64> {
        let (a, b, c) = self.quadratic();
        let (k1, k2) = (self.k[0], self.k[1]);
        let num = c * k2 - b * k1;
        let den = -k2 * b + k1 * a;
        let scale = (c * k2).abs() + (b * k1).abs() + (k2 * b).abs() + (k1 * a).abs();
        if den.abs() <= 1e-13 * scale || den == 0.0 {
            None
        } else {
            Some(num / den / self.lambda)
        }
    }

    /// The polynomial in u = τ / `unit` whose roots are where D_self = D_other: squaring the
    /// two non-negative sides of eq. 20–22 gives N_a² Den_b − N_b² Den_a = 0, of degree four.
    /// It is built in z = λτ and rescaled so that its roots are of order one when `unit` is
    /// the size of the problem's torques: the coefficients in z spread over (λ·unit)⁴ and
    /// would lose the roots to rounding for λ far from 1 or coordinates of 10⁶. Both faces
    /// must share λ.
    pub(crate) fn crossing_poly(&self, other: &FaceDistance, unit: f64) -> Poly {
        let sq_num = |f: &FaceDistance| [f.k[0] * f.k[0], 2.0 * f.k[0] * f.k[1], f.k[1] * f.k[1]];
        let den = |f: &FaceDistance| {
            let (a, b, c) = f.quadratic();
            [c, 2.0 * b, a]
        };
        let lhs = mul2(sq_num(self), den(other));
        let rhs = mul2(sq_num(other), den(self));
        let mut p = [0.0; 5];
        let mut scale = 1.0;
        for i in 0..5 {
            p[i] = (lhs[i] - rhs[i]) * scale;
            scale *= self.lambda * unit;
        }
        p
    }
}

fn mul2(a: [f64; 3], b: [f64; 3]) -> Poly {
    let mut p = [0.0; 5];
    for i in 0..3 {
        for j in 0..3 {
            p[i + j] += a[i] * b[j];
        }
    }
    p
}

fn poly_eval(p: &Poly, z: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &c in p.iter().rev() {
        d = d * z + v;
        v = v * z + c;
    }
    (v, d)
}

/// The real roots of `p` (degree ≤ 4), in closed form (the `roots` crate), each polished
/// by Newton steps on `p` and kept only if its residual is at rounding level.
///
/// When the leading coefficients are tiny against the others (λ ≪ 1 makes the quartic of
/// eq. 20–22 nearly quadratic, with two roots far away) the closed form loses the small
/// roots to cancellation, so the roots of the truncated polynomials are added as starting
/// points too. An identically zero polynomial has no isolated roots and gives none.
pub(crate) fn real_roots(p: &Poly) -> Roots {
    let mut found = Roots::default();
    let scale = p.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return found;
    }
    let q: Poly = p.map(|c| c / scale);
    let mut deg = 4;
    while deg > 0 && q[deg].abs() < 1e-15 {
        deg -= 1;
    }
    let closed_form = |d: usize| -> roots::Roots<f64> {
        match d {
            1 => roots::find_roots_linear(q[1], q[0]),
            2 => roots::find_roots_quadratic(q[2], q[1], q[0]),
            3 => roots::find_roots_cubic(q[3], q[2], q[1], q[0]),
            4 => roots::find_roots_quartic(q[4], q[3], q[2], q[1], q[0]),
            _ => roots::Roots::No([]),
        }
    };
    let mut accept = |start: f64| {
        if let Some(r) = polish(&q, start) {
            found.push(r);
        }
    };
    for &r in closed_form(deg).as_ref() {
        accept(r);
    }
    for d in 1..deg {
        if q[d + 1..=deg].iter().all(|c| c.abs() < 1e-6) && q[d] != 0.0 {
            for &r in closed_form(d).as_ref() {
                accept(r);
            }
        }
    }
    // The closed form also loses real roots whose size differs much from that of the
    // other roots, with no tiny coefficient to warn (a long edge with small λ: two real
    // roots of order 10⁻⁴ beside a complex pair of order 1, see docs/paper000.md). Every
    // sign change of `q` between its critical points is a root: bisection finds those that
    // no root found so far accounts for.
    // The coefficients dropped above `deg` are dropped here too: the intervals of
    // monotony are those of the polynomial of degree `deg`.
    let mut truncated = q;
    truncated[deg + 1..].fill(0.0);
    complete_roots(&truncated, deg, &mut found);
    found
}

/// Add to `found` the real roots of `q` (degree `deg`, q[deg] ≠ 0, nothing above) that it
/// lacks, by isolation: the critical points (the real roots of q′, see [`exact_roots`])
/// split the line, out to Cauchy's bound, into intervals where `q` is monotone; an
/// interval with a sign change holds exactly one root, and when none of `found` lies in
/// it, safeguarded bisection finds it. A critical point where `q` vanishes to rounding is
/// a root too (a tangency). Independent of the relative size of the roots, unlike the
/// closed form, and cheap when the closed form was complete (no bisection at all).
fn complete_roots(q: &Poly, deg: usize, found: &mut Roots) {
    if deg == 0 || q[deg] == 0.0 {
        return;
    }
    if deg == 1 {
        found.push(-q[0] / q[1]);
        return;
    }
    let mut dq: Poly = [0.0; 5];
    for i in 1..=deg {
        dq[i - 1] = i as f64 * q[i];
    }
    let critical = exact_roots(&dq, deg - 1);
    let mut inner = [0.0; 8];
    let m = critical.as_slice().len();
    inner[..m].copy_from_slice(critical.as_slice());
    // Insertion sort: at most three points, where the library sort's set-up dominates.
    for i in 1..m {
        let mut j = i;
        while j > 0 && inner[j - 1] > inner[j] {
            inner.swap(j - 1, j);
            j -= 1;
        }
    }
    // Cauchy's bound: every root has |u| < 1 + max |q_i / q_deg|.
    let bound = 1.0
        + q[..deg]
            .iter()
            .fold(0.0_f64, |s, c| s.max((c / q[deg]).abs()));
    let mut points = [0.0; 10];
    points[0] = -bound;
    let mut n = 1;
    for &c in inner[..m].iter().filter(|c| c.abs() < bound) {
        points[n] = c;
        n += 1;
    }
    points[n] = bound;
    n += 1;
    let eval = |u: f64| poly_eval(q, u).0;
    for w in points[..n].windows(2) {
        let (a, b) = (w[0], w[1]);
        let (fa, fb) = (eval(a), eval(b));
        if fa == 0.0 {
            found.push(a);
        } else if fa.signum() != fb.signum() && fb != 0.0 {
            let known = found.as_slice().iter().any(|&r| a <= r && r <= b);
            if !known {
                found.push(bisect(q, a, b, fa));
            }
        }
    }
    for &c in &inner[..m] {
        let magnitude = q.iter().rev().fold(0.0, |s, x| s * c.abs() + x.abs());
        if eval(c).abs() <= 1e-12 * magnitude {
            found.push(c);
        }
    }
}

/// The real roots of `q` of exact degree `deg` (q[deg] ≠ 0, nothing above): a quadratic
/// by the cancellation-free formula, a cubic in closed form polished and then completed
/// by [`complete_roots`].
fn exact_roots(q: &Poly, deg: usize) -> Roots {
    let mut out = Roots::default();
    match deg {
        0 => {}
        1 => out.push(-q[0] / q[1]),
        2 => {
            let (a, b, c) = (q[2], q[1], q[0]);
            let disc = b * b - 4.0 * a * c;
            if disc >= 0.0 {
                // t = −(b + sign(b)√disc)/2 gives the larger root t/a and the smaller c/t.
                let t = -0.5 * (b + b.signum() * disc.sqrt());
                if t != 0.0 {
                    out.push(t / a);
                    out.push(c / t);
                } else {
                    out.push(0.0);
                }
            } else {
                // A double root lost to rounding: the vertex, if q vanishes there.
                let v = -b / (2.0 * a);
                let magnitude = a.abs() * v * v + b.abs() * v.abs() + c.abs();
                if poly_eval(q, v).0.abs() <= 1e-12 * magnitude {
                    out.push(v);
                }
            }
        }
        _ => {
            if deg == 3 {
                for &r in roots::find_roots_cubic(q[3], q[2], q[1], q[0]).as_ref() {
                    if let Some(r) = polish(q, r) {
                        out.push(r);
                    }
                }
            }
            complete_roots(q, deg, &mut out);
        }
    }
    out
}

/// The root of `q` in [a, b] where `q` is monotone with q(a) = `fa` and q(b) of the other
/// sign: Newton steps while they stay inside the bracket, otherwise its middle — geometric
/// when both ends have one sign and very different sizes, so that a bracket from Cauchy's
/// bound down to a root of 10⁻⁶ takes a few dozen steps, not a few hundred.
fn bisect(q: &Poly, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    let middle = |a: f64, b: f64| {
        // Ends of one sign, far apart in size: the geometric mean (0 counts as 10⁻³⁰⁰).
        if a >= 0.0 && b > 16.0 * a.max(1e-300) {
            (a.max(1e-300) * b).sqrt()
        } else if b <= 0.0 && a < 16.0 * b.min(-1e-300) {
            -(a * b.min(-1e-300)).sqrt()
        } else {
            0.5 * (a + b)
        }
    };
    let mut x = middle(a, b);
    for _ in 0..400 {
        if !(x > a && x < b) {
            break;
        }
        let (v, d) = poly_eval(q, x);
        if v == 0.0 {
            return x;
        }
        if v.signum() == fa.signum() {
            a = x;
            fa = v;
        } else {
            b = x;
        }
        let newton = x - v / d;
        x = if newton > a && newton < b {
            newton
        } else {
            middle(a, b)
        };
    }
    // The end of the final bracket where |q| is smaller.
    if poly_eval(q, a).0.abs() <= poly_eval(q, b).0.abs() {
        a
    } else {
        b
    }
}

/// Newton steps on `q` from `start`; the root if its residual is at rounding level.
fn polish(q: &Poly, start: f64) -> Option<f64> {
    if !start.is_finite() {
        return None;
    }
    let mut r = start;
    for _ in 0..8 {
        let (v, d) = poly_eval(q, r);
        if d == 0.0 {
            break;
        }
        let step = v / d;
        if !step.is_finite() || step.abs() > 1e-2 * (1.0 + r.abs()) {
            break;
        }
        r -= step;
        if step.abs() <= 1e-15 * (1.0 + r.abs()) {
            break;
        }
    }
    let magnitude = q.iter().rev().fold(0.0, |m, c| m * r.abs() + c.abs());
    let (v, _) = poly_eval(q, r);
    (v.abs() <= 1e-9 * magnitude).then_some(r)
}

/// The distinct real roots found by [`real_roots`], kept inline: a quartic has at most
/// four, and room for eight keeps a true root when two finders return one root a few
/// ulps apart.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Roots {
    values: [f64; 8],
    len: usize,
}

impl Roots {
    fn push(&mut self, r: f64) {
        let duplicate = self
            .as_slice()
            .iter()
            .any(|&x| (x - r).abs() <= 1e-12 * (1.0 + r.abs()));
        if !duplicate && self.len < self.values.len() {
            self.values[self.len] = r;
            self.len += 1;
        }
    }

    /// The roots, in the order found.
    pub(crate) fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }

    /// Keep the roots satisfying `keep`, each mapped by `f` first.
    pub(crate) fn map_filter(&self, f: impl Fn(f64) -> f64, keep: impl Fn(f64) -> bool) -> Roots {
        let mut out = Roots::default();
        for &r in self.as_slice() {
            let x = f(r);
            if keep(x) {
                out.values[out.len] = x;
                out.len += 1;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::{plane_distance, wrench};

    #[test]
    fn matches_the_plane_distance() {
        let f = FaceDistance::new(0.3, -0.4, 2.5, 1.1, 4.4, 1.7);
        for &t in &[-3.0, -0.5, 0.0, 0.7, 5.0] {
            let d = plane_distance(
                wrench(0.3, -0.4, 1.7),
                wrench(2.5, 1.1, 1.7),
                wrench(4.4, t, 1.7),
            )
            .unwrap();
            assert!((f.eval(t) - d).abs() < 1e-12, "{t}: {} vs {d}", f.eval(t));
        }
    }

    #[test]
    fn zero_limit_and_maximum() {
        let f = FaceDistance::new(0.0, -0.2, 2.774, 1.0, 4.112, 1.0);
        let z = f.zero().unwrap();
        assert!(f.eval(z) < 1e-12);
        assert!((f.eval(1e9) - f.limit()).abs() < 1e-6);
        assert!((f.eval(-1e9) - f.limit()).abs() < 1e-6);
        let m = f.maximum().unwrap();
        let dm = f.eval(m);
        for i in -400..400 {
            let t = m + i as f64 * 0.01;
            assert!(f.eval(t) <= dm + 1e-12);
        }
        assert!(dm > f.limit());
    }

    #[test]
    fn two_parallel_fixed_forces_give_a_constant() {
        // Fingers 1 and 3 of the degenerate example share edge L78.
        let f = FaceDistance::new(1.570, -0.4, 1.570, 1.0, 4.957, 1.0);
        assert!(f.is_constant());
        assert!((f.eval(-3.0) - f.eval(2.0)).abs() < 1e-12);
        assert!((f.eval(0.0) - 0.122).abs() < 1e-3);
        assert!(f.maximum().is_none());
    }

    #[test]
    fn free_force_parallel_to_a_fixed_one_is_constant_with_a_removable_point() {
        let f = FaceDistance::new(1.0, 0.5, 3.0, -0.2, 1.0, 1.0);
        assert!(f.is_constant());
        let v = f.eval(2.0);
        assert!(
            (f.eval(0.5) - v).abs() < 1e-9,
            "continuous extension at the coincident wrench"
        );
        assert!((f.eval(-7.0) - v).abs() < 1e-12);
    }

    #[test]
    fn crossing_roots_are_crossings() {
        let a = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 4.112, 1.0);
        let b = FaceDistance::new(0.0, 0.2, 1.570, 0.4, 4.112, 1.0);
        let roots = real_roots(&a.crossing_poly(&b, 1.0));
        assert!(!roots.as_slice().is_empty());
        for &r in roots.as_slice() {
            assert!((a.eval(r) - b.eval(r)).abs() < 1e-9, "{r}");
        }
    }
}
