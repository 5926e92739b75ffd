//! Nominal ranges and their types, from the force directions alone (paper 001, section 3.1–3.2:
//! Definition 2, eq. 10–16, Proposition 1 and Lemma 1).
//!
//! The *nominal range* R_fc_i of a torque τ_i is the set of τ_i that allows force closure when
//! edge i is taken as infinitely long (Definition 2). Its ends are the torques that put the
//! origin on the boundary of P₁ = conv{ω₁..ω₄}: with two other wrenches ω_j, ω_k the plane
//! through {ω_j, ω_k, 0} meets the line (cos θ_i, sin θ_i, ·) at
//!
//! τ_i = β_j τ_j + β_k τ_k (eq. 11), with f_i = β_j f_j + β_k f_k in the force plane (eq. 10),
//!
//! β_j = sin(θ_i − θ_k) / sin(θ_j − θ_k) (eq. 12) and β_k = sin(θ_j − θ_i) / sin(θ_j − θ_k).
//! Eq. 13 prints β_k as [cos θ_i sin(θ_j − θ_k) − cos θ_j sin(θ_i − θ_k)] / [cos θ_k sin(θ_j − θ_k)];
//! its numerator is cos θ_k · sin(θ_j − θ_i), so both forms agree and the simplified one has no
//! removable singularity at cos θ_k = 0. The candidate is a true extreme iff β_j, β_k ≤ 0, i.e.
//! f_i lies in the closed cone spanned by −f_j and −f_k ([`cone_position`]).
//!
//! Because the β depend on directions only, the *type* of each nominal range (Limited: two
//! finite ends, Infinite: one) is known before any contact point is chosen (Proposition 1,
//! [`range_types`]). The split into two Limited torques τ_j, τ_k and two Infinite torques τ_h,
//! τ_i ([`split`]) is what the force-closure condition of eq. 17–19 and the decomposition of
//! section 4 are built on.

use crate::error::{finite, Error, Result};
pub use crate::fourth_finger::fc_range::RangeType;

use crate::tolerances::{CONE as CONE_TOL, PARALLEL as PARALLEL_TOL};

/// The coefficients (β_j, β_k) of eq. 12–13: f_i = β_j f_j + β_k f_k.
///
/// Errors if a direction is not finite or if f_j and f_k are parallel (then no plane through
/// {ω_j, ω_k, 0} meets the line of ω_i in one point).
///
/// ```
/// use grasp2d::regions::nominal::beta;
/// use std::f64::consts::PI;
/// // f_i = (1, 1)/√2 = β_j (1, 0) + β_k (0, 1).
/// let [bj, bk] = beta(PI / 4.0, 0.0, PI / 2.0)?;
/// assert!((bj - 0.5f64.sqrt()).abs() < 1e-12 && (bk - 0.5f64.sqrt()).abs() < 1e-12);
/// assert!(beta(1.0, 0.0, PI).is_err()); // f_j ∥ f_k
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn beta(theta_i: f64, theta_j: f64, theta_k: f64) -> Result<[f64; 2]> {
    finite("theta_i", theta_i)?;
    finite("theta_j", theta_j)?;
    finite("theta_k", theta_k)?;
    beta_from_sines(
        (theta_i - theta_k).sin(),
        (theta_j - theta_i).sin(),
        (theta_j - theta_k).sin(),
    )
    .map_err(|_| {
        Error::invalid(
            "theta_k",
            format!("forces j ({theta_j}) and k ({theta_k}) are parallel: eq. 12-13 are undefined"),
        )
    })
}

/// [`beta`] from the sines sin(θ_i − θ_k), sin(θ_j − θ_i) and sin(θ_j − θ_k) (the
/// decomposition computes each sine of a pair of directions once); the same arithmetic.
pub(crate) fn beta_from_sines(s_ik: f64, s_ji: f64, s_jk: f64) -> Result<[f64; 2]> {
    if s_jk.abs() <= PARALLEL_TOL {
        return Err(Error::invalid(
            "theta_k",
            "forces j and k are parallel: eq. 12-13 are undefined",
        ));
    }
    Ok([s_ik / s_jk, s_ji / s_jk])
}

/// Where f_h lies with respect to the closed cone spanned by −f_j and −f_k.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ConePosition {
    /// Strictly inside: β_j < 0 and β_k < 0.
    Inside,
    /// On the ray of −f_j (f_h anti-parallel to f_j: β_k = 0, parallel edges facing each other).
    OnMinusJ,
    /// On the ray of −f_k (β_j = 0).
    OnMinusK,
}

/// Whether f_h lies in the closed cone of −f_j and −f_k (β_j, β_k ≤ 0 of eq. 12–13), and where.
///
/// `None` when it lies outside or when f_j ∥ f_k. This is the paper's test "β_{j,i_m},
/// β_{k,i_m} ≤ 0" and, read the other way, the test of section 3.2 / Fig. 2 that f_h "lies
/// between the negated other two".
///
/// ```
/// use grasp2d::regions::nominal::{cone_position, ConePosition};
/// use std::f64::consts::PI;
/// // f_h = (-1, -1)/√2 lies between -f_j = (-1, 0) and -f_k = (0, -1).
/// assert_eq!(cone_position(1.25 * PI, 0.0, PI / 2.0), Some(ConePosition::Inside));
/// assert_eq!(cone_position(PI / 4.0, 0.0, PI / 2.0), None);
/// ```
pub fn cone_position(theta_h: f64, theta_j: f64, theta_k: f64) -> Option<ConePosition> {
    cone_position_from_sines(
        (theta_h - theta_k).sin(),
        (theta_j - theta_h).sin(),
        (theta_j - theta_k).sin(),
    )
}

/// [`cone_position`] from the sines sin(θ_h − θ_k), sin(θ_j − θ_h) and sin(θ_j − θ_k); the same
/// arithmetic.
pub(crate) fn cone_position_from_sines(s_hk: f64, s_jh: f64, s: f64) -> Option<ConePosition> {
    if !s.is_finite() || s.abs() <= PARALLEL_TOL {
        return None;
    }
    let sign = s.signum();
    // β_j·|s| and β_k·|s|: same signs as β_j, β_k.
    let a = s_hk * sign;
    let b = s_jh * sign;
    if !(a.is_finite() && b.is_finite()) || a > CONE_TOL || b > CONE_TOL {
        return None;
    }
    match (a.abs() <= CONE_TOL, b.abs() <= CONE_TOL) {
        (false, false) => Some(ConePosition::Inside),
        (true, false) => Some(ConePosition::OnMinusK),
        (false, true) => Some(ConePosition::OnMinusJ),
        (true, true) => None,
    }
}

/// A candidate extreme of a nominal range (eq. 10–11).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extreme {
    /// τ_{i_m} = β_j τ_j + β_k τ_k (eq. 11).
    pub tau: f64,
    /// (β_j, β_k) of eq. 12–13.
    pub beta: [f64; 2],
    /// Whether it is a true extreme: β_j, β_k ≤ 0 (eq. 10 test).
    pub valid: bool,
}

/// The candidate extreme of τ_i from the plane through {ω_j, ω_k, 0} (eq. 11), with its validity.
///
/// ```
/// use grasp2d::regions::nominal::{candidate, nominal_range};
/// // Paper 000's example 3: each end of the range is a candidate of one pair of fingers.
/// let r = nominal_range([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112)?.unwrap();
/// let (lo, hi) = (r.lo.unwrap(), r.hi.unwrap());
/// let c: Vec<f64> = [((2.774, 1.0), (1.5708, 0.4)), ((0.0, 0.2), (1.5708, 0.4)), ((0.0, 0.2), (2.774, 1.0))]
///     .iter()
///     .filter_map(|&(j, k)| candidate(4.112, j, k).ok().map(|x| x.tau))
///     .collect();
/// assert!(c.iter().any(|x| (x - lo).abs() < 1e-9) && c.iter().any(|x| (x - hi).abs() < 1e-9));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn candidate(
    theta_i: f64,
    (theta_j, tau_j): (f64, f64),
    (theta_k, tau_k): (f64, f64),
) -> Result<Extreme> {
    finite("tau_j", tau_j)?;
    finite("tau_k", tau_k)?;
    let b = beta(theta_i, theta_j, theta_k)?;
    Ok(Extreme {
        tau: b[0] * tau_j + b[1] * tau_k,
        beta: b,
        valid: cone_position(theta_i, theta_j, theta_k).is_some(),
    })
}

/// A nominal range R_fc: the open interval of τ that gives force closure (ends excluded, since
/// an end puts the origin on ∂P₁). `None` marks an infinite end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NominalRange {
    /// Lower end, `None` for −∞.
    pub lo: Option<f64>,
    /// Upper end, `None` for +∞.
    pub hi: Option<f64>,
}

impl NominalRange {
    /// Its type: Limited when both ends are finite.
    ///
    /// ```
    /// use grasp2d::fourth_finger::fc_range::RangeType;
    /// use grasp2d::regions::nominal::nominal_range;
    /// let r = nominal_range([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112)?.unwrap();
    /// assert_eq!(r.kind(), RangeType::Limited); // paper 000's example 3: a limited range
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn kind(&self) -> RangeType {
        if self.lo.is_some() && self.hi.is_some() {
            RangeType::Limited
        } else {
            RangeType::Infinite
        }
    }

    /// Whether `tau` lies strictly inside.
    ///
    /// ```
    /// use grasp2d::regions::nominal::nominal_range;
    /// let r = nominal_range([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112)?.unwrap();
    /// assert!(r.contains(-0.938) && !r.contains(100.0));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn contains(&self, tau: f64) -> bool {
        self.lo.is_none_or(|lo| tau > lo) && self.hi.is_none_or(|hi| tau < hi)
    }
}

/// The nominal range of τ₄ given three known wrenches (θ, τ) and the direction θ₄ (section 3.1,
/// the two steps around eq. 10).
///
/// Section 3.1 of paper 001 restates section 3.1 of paper 000, so there is one implementation:
/// [`crate::fourth_finger::fc_range::fc_range`], exact in every case (the candidates of eq. 10 with the β ≤ 0
/// test are the zeros and sign conditions of the tetrahedron's signed cofactors, parallel and
/// antiparallel forces included; see [`candidate`] for a single candidate). `Ok(None)` when no
/// τ₄ gives force closure.
///
/// ```
/// use grasp2d::regions::nominal::nominal_range;
/// // Paper 000's example 3, read as paper 001 does: the optimum τ₄ = −0.938 is in the range.
/// let r = nominal_range([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112)?.unwrap();
/// assert!(r.contains(-0.938));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn nominal_range(known: [(f64, f64); 3], theta4: f64) -> Result<Option<NominalRange>> {
    for (i, &(t, tau)) in known.iter().enumerate() {
        finite(format!("known[{i}].theta"), t)?;
        finite(format!("known[{i}].tau"), tau)?;
    }
    finite("theta4", theta4)?;
    let w = known.map(|(t, tau)| crate::geometry::wrench::wrench(t, tau, 1.0));
    Ok(
        crate::fourth_finger::fc_range::fc_range(&w, theta4, 1.0).map(|r| NominalRange {
            lo: r.lo.is_finite().then_some(r.lo),
            hi: r.hi.is_finite().then_some(r.hi),
        }),
    )
}

/// The torque-plane equation det(ω_a, ω_b, ω_c) = 0 of a triple, as coefficients over the four
/// torques (τ_a sin(θ_c − θ_b) + τ_b sin(θ_a − θ_c) + τ_c sin(θ_b − θ_a)), normalised.
fn triple_equation(thetas: &[f64; 4], t: [usize; 3]) -> [f64; 4] {
    let [a, b, c] = t;
    let mut e = [0.0; 4];
    e[a] = (thetas[c] - thetas[b]).sin();
    e[b] = (thetas[a] - thetas[c]).sin();
    e[c] = (thetas[b] - thetas[a]).sin();
    for x in e.iter_mut() {
        if x.abs() <= PARALLEL_TOL {
            *x = 0.0;
        }
    }
    let m = e.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let first = e.iter().copied().find(|x| *x != 0.0).unwrap_or(1.0);
    if m > 0.0 {
        let s = first.signum() / m;
        for x in e.iter_mut() {
            *x *= s;
        }
    }
    e
}

/// The types of the four nominal ranges from the directions alone (Proposition 1).
///
/// Each triple {i, j, k} whose forces balance (β ≤ 0) gives the equation det(ω_i, ω_j, ω_k) = 0,
/// which is an extreme of every member whose two partners are not parallel. A torque with two
/// distinct extremes has a Limited range, one with one an Infinite range. Generic directions give
/// two of each; one pair of parallel (facing) edges makes the two triples through that pair give
/// the same equation τ_a + τ_b = 0 (one coefficient of eq. 11 vanishes), so there are five
/// extremes: three Infinite and one Limited; two pairs give four extremes: all Infinite.
/// `Ok(None)` when the forces do not positively span the plane (no force closure possible).
///
/// ```
/// use grasp2d::regions::nominal::range_types;
/// use std::f64::consts::PI;
/// let t = range_types(&[0.0, PI / 2.0, PI, 1.5 * PI])?;
/// assert!(t.is_some());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn range_types(thetas: &[f64; 4]) -> Result<Option<[RangeType; 4]>> {
    for (i, t) in thetas.iter().enumerate() {
        finite(format!("theta[{i}]"), *t)?;
    }
    let mut equations: Vec<([f64; 4], [bool; 4])> = Vec::new();
    for omit in 0..4 {
        let t: Vec<usize> = (0..4).filter(|&x| x != omit).collect();
        let triple = [t[0], t[1], t[2]];
        let mut members = [false; 4];
        for (pos, &i) in triple.iter().enumerate() {
            let j = triple[(pos + 1) % 3];
            let k = triple[(pos + 2) % 3];
            if cone_position(thetas[i], thetas[j], thetas[k]).is_some() {
                members[i] = true;
            }
        }
        if !members.iter().any(|&m| m) {
            continue;
        }
        let eq = triple_equation(thetas, triple);
        if let Some(existing) = equations
            .iter_mut()
            .find(|(e, _)| e.iter().zip(eq.iter()).all(|(x, y)| (x - y).abs() <= 1e-9))
        {
            for (have, new) in existing.1.iter_mut().zip(members) {
                *have |= new;
            }
        } else {
            equations.push((eq, members));
        }
    }
    let mut out = [RangeType::Infinite; 4];
    for (m, slot) in out.iter_mut().enumerate() {
        match equations.iter().filter(|(_, mem)| mem[m]).count() {
            1 => *slot = RangeType::Infinite,
            2 => *slot = RangeType::Limited,
            _ => return Ok(None),
        }
    }
    Ok(Some(out))
}

/// The split of four wrenches used by eq. 17–19: τ_j, τ_k (`limited`) and τ_h, τ_i (`infinite`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Split {
    /// Indices j, k (into the four), j < k: the pair the other two lie "between the negated" of.
    pub limited: [usize; 2],
    /// Indices h, i, h < i: the torques of δ (eq. 18) and ε (eq. 19).
    pub infinite: [usize; 2],
}

/// Whether (h, i) may be the Infinite pair of (j, k): both in the closed cone of −f_j, −f_k and
/// not both on the same boundary ray (then the forces would not positively span the plane).
///
/// With this test sign(δ) ≠ sign(ε) is necessary and sufficient (eq. 17): δε < 0 makes the
/// signed cofactors of h and i agree, and then c_j f_j + c_k f_k = −(c_h f_h + c_i f_i) lies
/// strictly inside cone(f_j, f_k), so c_j and c_k agree too.
///
/// ```
/// use grasp2d::regions::nominal::{is_infinite_pair, split};
/// use std::f64::consts::PI;
/// let t = [0.1, PI / 2.0 + 0.2, PI - 0.1, 1.5 * PI + 0.3];
/// let s = split(&t)?.unwrap();
/// let [h, i] = s.infinite;
/// let [j, k] = s.limited;
/// assert!(is_infinite_pair(t[h], t[i], t[j], t[k]));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn is_infinite_pair(theta_h: f64, theta_i: f64, theta_j: f64, theta_k: f64) -> bool {
    match (
        cone_position(theta_h, theta_j, theta_k),
        cone_position(theta_i, theta_j, theta_k),
    ) {
        (Some(a), Some(b)) => !(a == b && a != ConePosition::Inside),
        _ => false,
    }
}

/// Split four directions into the Limited pair (j, k) and the Infinite pair (h, i) of eq. 17–19
/// (section 3.2: "the two applied forces that lie between the negated other two").
///
/// Generic directions have exactly one such split and it matches [`range_types`]. With parallel
/// edges several pairs qualify (all giving equivalent conditions) and the first in lexicographic
/// order of (j, k) is returned; then one of j, k may have an Infinite nominal range. `Ok(None)`
/// when the forces do not positively span the plane.
///
/// ```
/// use grasp2d::regions::nominal::split;
/// use std::f64::consts::PI;
/// let s = split(&[0.1, PI / 2.0 + 0.2, PI - 0.1, 1.5 * PI + 0.3])?.unwrap();
/// let mut all = [s.limited, s.infinite].concat();
/// all.sort();
/// assert_eq!(all, [0, 1, 2, 3]);
/// assert_eq!(split(&[0.0, 0.1, 0.2, 0.3])?, None); // no positive span
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn split(thetas: &[f64; 4]) -> Result<Option<Split>> {
    for (i, t) in thetas.iter().enumerate() {
        finite(format!("theta[{i}]"), *t)?;
    }
    for j in 0..4 {
        for k in (j + 1)..4 {
            let rest: Vec<usize> = (0..4).filter(|&x| x != j && x != k).collect();
            let (h, i) = (rest[0], rest[1]);
            if is_infinite_pair(thetas[h], thetas[i], thetas[j], thetas[k]) {
                return Ok(Some(Split {
                    limited: [j, k],
                    infinite: [h, i],
                }));
            }
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn deg(d: f64) -> f64 {
        d.to_radians()
    }

    #[test]
    fn beta_matches_eq_13_and_reconstructs_the_force() {
        for &(ti, tj, tk) in &[(0.3, 2.0, 4.0), (1.0, -2.5, 0.7), (5.0, 1.2, 3.3)] {
            let [bj, bk] = beta(ti, tj, tk).unwrap();
            let eq13 = (f64::cos(ti) * (tj - tk).sin() - f64::cos(tj) * (ti - tk).sin())
                / (f64::cos(tk) * (tj - tk).sin());
            assert!((bk - eq13).abs() < 1e-12);
            assert!((bj * tj.cos() + bk * tk.cos() - ti.cos()).abs() < 1e-12);
            assert!((bj * tj.sin() + bk * tk.sin() - ti.sin()).abs() < 1e-12);
        }
        assert!(beta(0.1, 1.0, 1.0 + PI).is_err());
        assert!(beta(f64::NAN, 1.0, 2.0).is_err());
    }

    #[test]
    fn proposition_1_generic_two_limited_two_infinite() {
        // 0°, 100° are Limited; 190°, 270° lie between −f(0°) and −f(100°).
        let t = [deg(0.0), deg(100.0), deg(190.0), deg(270.0)];
        let types = range_types(&t).unwrap().unwrap();
        use RangeType::*;
        assert_eq!(types, [Limited, Limited, Infinite, Infinite]);
        let s = split(&t).unwrap().unwrap();
        assert_eq!(s.limited, [0, 1]);
        assert_eq!(s.infinite, [2, 3]);
    }

    #[test]
    fn proposition_1_one_pair_of_parallel_edges() {
        // 0° and 180° face each other: three Infinite, one Limited.
        let t = [deg(0.0), deg(100.0), deg(180.0), deg(270.0)];
        let types = range_types(&t).unwrap().unwrap();
        let limited = types.iter().filter(|&&x| x == RangeType::Limited).count();
        assert_eq!(limited, 1);
        assert_eq!(types[0], RangeType::Limited);
        assert!(split(&t).unwrap().is_some());
    }

    #[test]
    fn proposition_1_two_pairs_of_parallel_edges() {
        let t = [0.0, PI / 2.0, PI, 1.5 * PI];
        let types = range_types(&t).unwrap().unwrap();
        assert!(types.iter().all(|&x| x == RangeType::Infinite));
        assert!(split(&t).unwrap().is_some());
    }

    #[test]
    fn not_spanning_is_none() {
        let t = [0.0, 0.5, 1.0, 1.5];
        assert_eq!(range_types(&t).unwrap(), None);
        assert_eq!(split(&t).unwrap(), None);
        // Two on one ray, one opposite: all in a closed half-plane.
        let t = [0.0, 0.7, PI, PI];
        assert_eq!(split(&t).unwrap(), None);
    }

    #[test]
    fn two_fingers_on_one_edge() {
        let t = [0.0, 0.0, deg(120.0), deg(240.0)];
        let s = split(&t).unwrap().unwrap();
        assert_eq!(s.limited, [2, 3]);
        assert_eq!(s.infinite, [0, 1]);
        let types = range_types(&t).unwrap().unwrap();
        use RangeType::*;
        assert_eq!(types, [Infinite, Infinite, Limited, Limited]);
    }

    #[test]
    fn nominal_range_types_follow_proposition_1_and_lemma_1() {
        // Generic directions: h, i Infinite with opposite directions once j, k are fixed (Lemma 1).
        let t = [deg(0.0), deg(100.0), deg(190.0), deg(270.0)];
        let tau = [0.3, -0.2, 0.5, 0.1];
        let w: [crate::geometry::wrench::Wrench; 4] =
            std::array::from_fn(|m| crate::geometry::wrench::wrench(t[m], tau[m], 1.0));
        // Lemma 1 is about a force-closure configuration.
        assert_ne!(crate::metrics::closure::cofactor_sign(&w), 0);
        let known = |skip: usize| {
            let v: Vec<(f64, f64)> = (0..4)
                .filter(|&m| m != skip)
                .map(|m| (t[m], tau[m]))
                .collect();
            [v[0], v[1], v[2]]
        };
        let rj = nominal_range(known(0), t[0]).unwrap().unwrap();
        let rk = nominal_range(known(1), t[1]).unwrap().unwrap();
        let rh = nominal_range(known(2), t[2]).unwrap().unwrap();
        let ri = nominal_range(known(3), t[3]).unwrap().unwrap();
        assert_eq!(rj.kind(), RangeType::Limited);
        assert_eq!(rk.kind(), RangeType::Limited);
        assert_eq!(rh.kind(), RangeType::Infinite);
        assert_eq!(ri.kind(), RangeType::Infinite);
        // Lemma 1: one is bounded above, the other below.
        assert_ne!(rh.lo.is_some(), ri.lo.is_some());
    }

    #[test]
    fn nominal_range_matches_a_dense_cofactor_scan() {
        let mut rng = crate::test_rng::Rng(0x2545f4914f6cdd1d);
        let mut next = move || rng.next();
        let mut checked = 0;
        for _ in 0..200 {
            let th: [f64; 4] = std::array::from_fn(|_| next() * std::f64::consts::TAU);
            let tau: [f64; 3] = std::array::from_fn(|_| 2.0 * next() - 1.0);
            let known = [(th[0], tau[0]), (th[1], tau[1]), (th[2], tau[2])];
            let r = nominal_range(known, th[3]).unwrap();
            for s in 0..=400 {
                let t4 = -6.0 + 12.0 * s as f64 / 400.0;
                let w = [
                    crate::geometry::wrench::wrench(th[0], tau[0], 1.0),
                    crate::geometry::wrench::wrench(th[1], tau[1], 1.0),
                    crate::geometry::wrench::wrench(th[2], tau[2], 1.0),
                    crate::geometry::wrench::wrench(th[3], t4, 1.0),
                ];
                let fc = crate::metrics::closure::cofactor_sign(&w) != 0;
                let near_end = r.is_some_and(|r| {
                    r.lo.is_some_and(|x| (x - t4).abs() < 1e-6)
                        || r.hi.is_some_and(|x| (x - t4).abs() < 1e-6)
                });
                if near_end {
                    continue;
                }
                assert_eq!(
                    fc,
                    r.is_some_and(|r| r.contains(t4)),
                    "{th:?} {tau:?} {t4} {r:?}"
                );
                checked += fc as usize;
            }
        }
        assert!(checked > 100);
    }
}
