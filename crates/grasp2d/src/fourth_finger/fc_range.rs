//! The force-closure range R_fc4 of the fourth torque and its type
//! (paper 000, section 3.1: eq. 13–14, Proposition 2 with eq. 15–19).
//!
//! With ω₁, ω₂, ω₃ known and ω₄ = (cos α₄, sin α₄, λτ₄), the origin lies strictly inside
//! the tetrahedron iff the four signed cofactors d_m of [ω₁ ω₂ ω₃ ω₄] (Σ d_m ω_m = 0)
//! share one strict sign. d₄ = −det[ω₁ ω₂ ω₃] does not depend on τ₄ and each other d_m
//! is affine in τ₄, vanishing exactly where the plane {ω_ν, ω_σ, 0} meets the line
//! x = f_x4, y = f_y4 — the candidates τ₄ⱼ of eq. 13. Requiring the sign of d₄ is the
//! β ≤ 0 test of eq. 14, so R_fc4 is the intersection of three half-lines: an open
//! interval, bounded (Limited), half-infinite (Infinite) or empty.

use crate::geometry::wrench::{det3, Wrench};

/// Type of a force-closure range: R_fc4 of paper 000 (section 3.1, Proposition 2) and the
/// nominal ranges of paper 001 (section 3.1, which restates it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeType {
    /// One finite end: (−∞, a) or (a, ∞).
    Infinite,
    /// Two finite ends: (a, b).
    Limited,
    /// No τ4 gives force closure.
    Empty,
}

/// R_fc4 with the face that vanishes at each finite end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FcRange {
    /// Lower end (−∞ when unbounded below).
    pub lo: f64,
    /// Upper end (+∞ when unbounded above).
    pub hi: f64,
    /// The finger ρ (0-based, among 0..3) whose face D_ρ vanishes at `lo`, if finite.
    pub lo_face: Option<usize>,
    /// The finger ρ whose face D_ρ vanishes at `hi`, if finite.
    pub hi_face: Option<usize>,
}

impl FcRange {
    /// The type of the range.
    ///
    /// ```
    /// use grasp2d::fourth_finger::fc_range::{fc_range, RangeType};
    /// use grasp2d::geometry::wrench::wrench;
    /// let w = [wrench(0.0, 0.2, 1.0), wrench(2.774, 1.0, 1.0), wrench(1.5708, 0.4, 1.0)];
    /// assert_eq!(fc_range(&w, 4.112, 1.0).unwrap().range_type(), RangeType::Limited);
    /// ```
    pub fn range_type(&self) -> RangeType {
        if self.lo >= self.hi || self.lo.is_nan() || self.hi.is_nan() {
            RangeType::Empty
        } else if self.lo.is_finite() && self.hi.is_finite() {
            RangeType::Limited
        } else {
            RangeType::Infinite
        }
    }

    /// Whether τ lies strictly inside R_fc4 (force closure).
    ///
    /// ```
    /// use grasp2d::fourth_finger::fc_range::fc_range;
    /// use grasp2d::geometry::wrench::wrench;
    /// // Paper 000, example 3: the optimum τ₄ = -0.938 lies inside R_fc4.
    /// let w = [wrench(0.0, 0.2, 1.0), wrench(2.774, 1.0, 1.0), wrench(1.5708, 0.4, 1.0)];
    /// assert!(fc_range(&w, 4.112, 1.0).unwrap().contains(-0.938));
    /// ```
    pub fn contains(&self, tau: f64) -> bool {
        self.lo < tau && tau < self.hi
    }
}

/// R_fc4 for the known wrenches `w` and the fourth direction `alpha4` (eq. 13–14).
/// `lambda` converts the wrench coordinate z = λτ back to torque. `None` when empty.
///
/// ```
/// use grasp2d::fourth_finger::fc_range::fc_range;
/// use grasp2d::geometry::wrench::wrench;
/// let w = [wrench(0.0, 0.2, 1.0), wrench(2.774, 1.0, 1.0), wrench(1.5708, 0.4, 1.0)];
/// let r = fc_range(&w, 4.112, 1.0).unwrap();
/// assert!(r.lo < r.hi);
/// ```
pub fn fc_range(w: &[Wrench; 3], alpha4: f64, lambda: f64) -> Option<FcRange> {
    fc_range_unit(w, alpha4.sin_cos(), lambda)
}

/// [`fc_range`] with the fourth direction given as `(sin α₄, cos α₄)` (the solver has them).
pub(crate) fn fc_range_unit(w: &[Wrench; 3], (s4, c4): (f64, f64), lambda: f64) -> Option<FcRange> {
    let f4: Wrench = [c4, s4, 0.0];
    let e3: Wrench = [0.0, 0.0, 1.0];
    // d4 = −det[ω1 ω2 ω3]; d_m = ±det of the other three with ω4 in its slot.
    let d4 = -det3(w[0], w[1], w[2]);
    let scale = 1.0 + w.iter().map(|x| x[2].abs()).sum::<f64>();
    if d4.abs() <= 1e-14 * scale {
        return None;
    }
    let s = d4.signum();
    let mut lo = f64::NEG_INFINITY;
    let mut hi = f64::INFINITY;
    let (mut lo_face, mut hi_face) = (None, None);
    for m in 0..3 {
        // Columns in order with ω4 last; the sign (−1)^m makes Σ d_m ω_m = 0.
        let others = match m {
            0 => [w[1], w[2]],
            1 => [w[0], w[2]],
            _ => [w[0], w[1]],
        };
        let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
        let a = sign * det3(others[0], others[1], f4);
        let b = sign * det3(others[0], others[1], e3);
        // Need s·(a + b z) > 0.
        let (a, b) = (s * a, s * b);
        if b.abs() <= 1e-15 {
            if a <= 0.0 {
                return None;
            }
            continue;
        }
        let root = -a / b / lambda;
        if b > 0.0 {
            if root > lo {
                lo = root;
                lo_face = Some(m);
            }
        } else if root < hi {
            hi = root;
            hi_face = Some(m);
        }
    }
    if lo < hi {
        Some(FcRange {
            lo,
            hi,
            lo_face,
            hi_face,
        })
    } else {
        None
    }
}

/// The type of R_fc4 from the force directions alone (Proposition 2).
///
/// Each candidate τ₄ⱼ comes from two fixed wrenches ω_ν, ω_σ; it is an end of R_fc4 iff
/// f₄ = β_ν f_ν + β_σ f_σ with β_ν ≤ 0 and β_σ ≤ 0 (eq. 15–17). By Cramer's rule
/// β_σ = sin(α₄ − α_ν)/sin(α_σ − α_ν) (eq. 18) and β_ν = sin(α_σ − α₄)/sin(α_σ − α_ν),
/// which equals eq. 19 but stays defined when cos α_ν = 0. Parallel f_ν, f_σ give no
/// candidate. One valid candidate: Infinite; two: Limited; none: no force closure.
///
/// `None` when two of the four forces are antiparallel: eq. 15–16 then have no solution
/// for that pair although the plane {ω_ν, ω_σ, 0} still bounds R_fc4 through the τ of
/// the fingers, so the directions alone do not decide (found by the property tests; the
/// paper's proof assumes it away). [`fc_range`] is exact in every case.
///
/// ```
/// use grasp2d::fourth_finger::fc_range::{range_type_from_directions, RangeType};
/// let t = range_type_from_directions([0.0, 2.774, 1.5708], 4.112);
/// assert_eq!(t, Some(RangeType::Limited));
/// ```
pub fn range_type_from_directions(alphas: [f64; 3], alpha4: f64) -> Option<RangeType> {
    let all = [alphas[0], alphas[1], alphas[2], alpha4];
    let antiparallel =
        |a: f64, b: f64| (a - b).sin().abs() < crate::tolerances::PARALLEL && (a - b).cos() < 0.0;
    if (0..4).any(|a| (a + 1..4).any(|b| antiparallel(all[a], all[b]))) {
        return None;
    }
    let mut valid = 0;
    for m in 0..3 {
        let (nu, sigma) = match m {
            0 => (1, 2),
            1 => (0, 2),
            _ => (0, 1),
        };
        let den = (alphas[sigma] - alphas[nu]).sin();
        if den.abs() <= 1e-12 {
            continue;
        }
        let beta_sigma = (alpha4 - alphas[nu]).sin() / den;
        let beta_nu = (alphas[sigma] - alpha4).sin() / den;
        if beta_sigma <= 0.0 && beta_nu <= 0.0 {
            valid += 1;
        }
    }
    Some(match valid {
        0 => RangeType::Empty,
        1 => RangeType::Infinite,
        _ => RangeType::Limited,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::wrench;

    fn ws(f: [(f64, f64); 3]) -> [Wrench; 3] {
        [
            wrench(f[0].0, f[0].1, 1.0),
            wrench(f[1].0, f[1].1, 1.0),
            wrench(f[2].0, f[2].1, 1.0),
        ]
    }

    /// The paper's α are printed to 3 decimals; the range ends move by up to 0.0025 with
    /// that rounding (computed −1.7545 for the printed −1.756, −2.8375 for −2.840).
    const TOL: f64 = 3e-3;

    #[test]
    fn paper_ranges() {
        let r = fc_range(&ws([(0.0, -0.2), (4.957, 0.5), (2.774, 1.0)]), 4.112, 1.0).unwrap();
        assert!(
            r.lo == f64::NEG_INFINITY && (r.hi + 1.756).abs() < TOL,
            "{r:?}"
        );
        let r = fc_range(&ws([(0.0, -0.1), (3.700, 1.0), (4.112, -2.0)]), 0.785, 1.0).unwrap();
        assert!(
            (r.lo + 1.291).abs() < TOL && (r.hi - 0.662).abs() < TOL,
            "{r:?}"
        );
        let r = fc_range(&ws([(0.0, 0.2), (2.774, 1.0), (1.570, 0.4)]), 4.112, 1.0).unwrap();
        assert!(
            (r.lo + 2.840).abs() < TOL && (r.hi + 0.443).abs() < TOL,
            "{r:?}"
        );
        let r = fc_range(
            &ws([(5.916, -1.0), (3.700, 1.0), (0.785, -0.3)]),
            1.570,
            1.0,
        )
        .unwrap();
        assert!(
            r.lo == f64::NEG_INFINITY && (r.hi + 0.106).abs() < TOL,
            "{r:?}"
        );
        let r = fc_range(
            &ws([(1.570, -0.4), (4.112, -1.0), (1.570, 1.0)]),
            4.957,
            1.0,
        )
        .unwrap();
        assert!(
            (r.lo + 0.895).abs() < TOL && (r.hi - 0.959).abs() < TOL,
            "{r:?}"
        );
    }

    #[test]
    fn type_from_directions_matches_the_range() {
        let cases = [
            ([0.0, 4.957, 2.774], 4.112, RangeType::Infinite),
            ([0.0, 3.700, 4.112], 0.785, RangeType::Limited),
            ([0.0, 2.774, 1.570], 4.112, RangeType::Limited),
            ([5.916, 3.700, 0.785], 1.570, RangeType::Infinite),
            ([1.570, 4.112, 1.570], 4.957, RangeType::Limited),
        ];
        for (a, a4, t) in cases {
            assert_eq!(range_type_from_directions(a, a4), Some(t), "{a:?} {a4}");
        }
    }

    #[test]
    fn coplanar_known_wrenches_give_no_range() {
        // ω3 = −(ω1 + ω2)/‖…‖ style: three wrenches in a plane through the origin.
        let w = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-0.6, -0.8, 0.0]];
        assert!(fc_range(&w, 2.0, 1.0).is_none());
    }
}
