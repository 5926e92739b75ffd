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

use crate::geometry::roots::Poly;

/// D(τ) for one face; the constants are those of eq. 4–10 (docs/conventions.md).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceDistance {
    /// k₁ … k₇ of eq. 4–10, in wrench units (torques multiplied by λ).
    pub k: [f64; 7],
    /// The metric factor λ: the free torque enters as z = λτ.
    pub lambda: f64,
}

impl FaceDistance {
    /// The face through the fixed wrenches (α₁, τ₁), (α₂, τ₂) and the free one of direction α₃.
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// assert!(d.eval(-0.9).is_finite());
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let (a1, a2, a3) = (0.0_f64, 2.774_f64, 1.5708_f64);
    /// let d = FaceDistance::from_unit_forces(a1.sin_cos(), 0.2, a2.sin_cos(), 1.0, a3.sin_cos(), 1.0);
    /// let e = FaceDistance::new(a1, 0.2, a2, 1.0, a3, 1.0);
    /// assert!((d.eval(0.3) - e.eval(0.3)).abs() < 1e-12);
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// // |numerator| / √(denominator) is the distance; both vanish together only on degenerate faces.
    /// assert!(d.numerator(0.1).abs() >= d.eval(0.1) * 1e-3);
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// assert!(d.eval(0.0) >= 0.0);
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// let z = d.zero().unwrap();
    /// assert!(d.eval(z) < 1e-9);
    /// ```
    pub fn zero(&self) -> Option<f64> {
        if self.k[1] == 0.0 {
            None
        } else {
            Some(-self.k[0] / (self.k[1] * self.lambda))
        }
    }

    /// L = lim_{τ→±∞} D(τ) = |k₂| / √(k₄² + k₆²) (property 3). When k₄ = k₆ = 0 the free
    /// force is parallel to both fixed ones and D is the constant |k₁| / √(k₃² + k₅² + k₇²).
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// assert!((d.eval(1e9) - d.limit()).abs() < 1e-6);
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// assert!(!FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0).is_constant());
    /// ```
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
    ///
    /// ```
    /// use grasp2d::fourth_finger::face_distance::FaceDistance;
    /// let d = FaceDistance::new(0.0, 0.2, 2.774, 1.0, 1.5708, 1.0);
    /// let m = d.maximum().unwrap();
    /// assert!(d.eval(m) + 1e-12 >= d.eval(m + 0.1) && d.eval(m) + 1e-12 >= d.eval(m - 0.1));
    /// ```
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::roots::real_roots;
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
