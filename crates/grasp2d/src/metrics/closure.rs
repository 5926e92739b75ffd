//! Force-closure tests of a set of wrenches (paper 001, eq. 9 and ref. 7).
//!
//! Two tests, independent of each other and of paper 001's condition sign(δ) ≠ sign(ε)
//! ([`crate::regions::condition`]), so that each can check the others:
//!
//! * [`cofactors`] / [`cofactor_sign`]: four wrenches are force-closure iff their four signed
//!   3×3 cofactors c_m = (−1)^m det(ω without m) share one strict sign (then Σ c_m ω_m = 0 with
//!   all c_m of one sign and rank 3, i.e. the origin is strictly inside the tetrahedron P₁,
//!   eq. 9). Note δ = det(ω_j, ω_k, ω_h)/sin(θ_j − θ_k) and ε likewise: eq. 17 says that two of
//!   the cofactors agree, and the directions guarantee the other two then agree as well.
//! * [`closure_lp`]: any number of wrenches, by linear programming: maximize t subject to
//!   Σ β_i ω_i = 0, Σ β_i = 1, β_i ≥ t. The origin is strictly inside conv{ω_i} (force
//!   closure, ref. 7 of the paper) iff t* > 0 and the wrenches have rank 3; t* is the margin.

use crate::error::{finite, Error, Result, MAX_MAGNITUDE};
use crate::geometry::hull::{orient, Scaled};
use crate::geometry::wrench::{det3, Wrench};
use microlp::{ComparisonOp, OptimizationDirection, Problem as Lp};

/// Largest number of wrenches [`closure_lp`] accepts (the LP has one variable per wrench).
pub const MAX_WRENCHES: usize = 10_000;

pub use crate::tolerances::LP_MARGIN as MARGIN_TOL;

/// The four signed cofactors c_m = (−1)^m det(ω without ω_m) (m = 0..3), so that
/// Σ c_m ω_m = 0. Each is linear in the three torques it involves.
///
/// ```
/// use grasp2d::metrics::closure::cofactors;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let c = cofactors(&w);
/// // Σ c_m ω_m = 0, coordinate by coordinate.
/// assert!((0..3).all(|k| (0..4).map(|m| c[m] * w[m][k]).sum::<f64>().abs() < 1e-12));
/// ```
pub fn cofactors(w: &[Wrench; 4]) -> [f64; 4] {
    [
        det3(w[1], w[2], w[3]),
        -det3(w[0], w[2], w[3]),
        det3(w[0], w[1], w[3]),
        -det3(w[0], w[1], w[2]),
    ]
}

/// +1 or −1 when the four signed cofactors share that strict sign (force closure), else 0.
///
/// Each sign is exact for the given doubles: sign det[a b c] = sign orient3d(a, b, c, 0)
/// (Shewchuk's adaptive predicate) on the wrenches scaled by a power of two onto the grid of
/// [`crate::geometry::hull`], so no tolerance and no choice of unit enters (a torque in other
/// units gives the same answer; components below about 2⁻¹⁹⁷ of the largest are rounded to
/// that grid first). A configuration exactly on ∂P₁ (some cofactor exactly zero)
/// is not force-closure. Non-finite input gives 0.
///
/// ```
/// use grasp2d::metrics::closure::cofactor_sign;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert_ne!(cofactor_sign(&w), 0);
/// let flat = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]];
/// assert_eq!(cofactor_sign(&flat), 0); // no torque: not force closure
/// ```
pub fn cofactor_sign(w: &[Wrench; 4]) -> i8 {
    if w.iter().flatten().any(|x| !x.is_finite()) {
        return 0;
    }
    let Some(scaled) = Scaled::new(w) else {
        return 0; // all zero
    };
    let p = &scaled.points;
    // c_m = (−1)^m det(ω without ω_m), as in [`cofactors`].
    let c = [
        orient(p[1], p[2], p[3], [0.0; 3]),
        -orient(p[0], p[2], p[3], [0.0; 3]),
        orient(p[0], p[1], p[3], [0.0; 3]),
        -orient(p[0], p[1], p[2], [0.0; 3]),
    ];
    if c.iter().all(|&x| x > 0.0) {
        1
    } else if c.iter().all(|&x| x < 0.0) {
        -1
    } else {
        0
    }
}

/// [`cofactor_sign`], the same answer for every input, with a floating-point filter first:
/// each cofactor is evaluated in plain f64 and its sign accepted when it clears a bound on
/// the rounding of that evaluation and on the perturbation of [`cofactor_sign`]'s grid;
/// only a cofactor within the bound (a configuration on or within rounding of ∂P₁) goes to
/// the exact predicate. Used where many boxes' centres are checked (paper 001's regions).
///
/// *Why the signs agree.* Let M be the largest |coordinate| and 2^e ≤ M < 2^{e+1}. For
/// det(a, b, c) = a₀(b₁c₂ − b₂c₁) − a₁(b₀c₂ − b₂c₀) + a₂(b₀c₁ − b₁c₀) evaluated in floating
/// point, each of the six products carries at most five roundings, so the computed value is
/// within (5u + O(u²))·P of the exact one, u = 2⁻⁵³ and P the same sum with every factor in
/// absolute value; 10⁻¹⁴·P bounds it (underflow adds at most 2⁻¹⁰⁷⁴ per operation: 10⁻²⁹⁰).
/// [`cofactor_sign`] decides the exact sign of the determinant of the wrenches scaled by 2^−e
/// (exact) and rounded to multiples of 2⁻²⁵¹·2 (each coordinate moves by at most
/// η = 2⁻²⁵¹); the determinant is trilinear with scaled coordinates below 2, so it moves by
/// less than 6·13η, which is below 10⁻⁷⁰·M³ in the input's units. A computed value beyond
/// the sum of both bounds therefore has the sign of the exact determinant of the input and of
/// the snapped one alike.
///
/// ```
/// use grasp2d::metrics::closure::{cofactor_sign, cofactor_sign_filtered};
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert_eq!(cofactor_sign_filtered(&w), cofactor_sign(&w));
/// ```
pub fn cofactor_sign_filtered(w: &[Wrench; 4]) -> i8 {
    let max_abs = w.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    // Non-finite, all zero, or so large or small that the bounds' products leave the normal
    // range: the exact path decides.
    if !(1e-50..=1e50).contains(&max_abs) {
        return cofactor_sign(w);
    }
    let det_and_bound = |a: Wrench, b: Wrench, c: Wrench| {
        let d = det3(a, b, c);
        let p = a[0].abs() * ((b[1] * c[2]).abs() + (b[2] * c[1]).abs())
            + a[1].abs() * ((b[0] * c[2]).abs() + (b[2] * c[0]).abs())
            + a[2].abs() * ((b[0] * c[1]).abs() + (b[1] * c[0]).abs());
        (d, 1e-14 * p + 1e-70 * max_abs * max_abs * max_abs + 1e-290)
    };
    let c = [
        det_and_bound(w[1], w[2], w[3]),
        det_and_bound(w[0], w[2], w[3]),
        det_and_bound(w[0], w[1], w[3]),
        det_and_bound(w[0], w[1], w[2]),
    ];
    if c.iter().any(|&(d, bound)| d.abs() <= bound) {
        return cofactor_sign(w);
    }
    // c_m = (−1)^m det(ω without ω_m), as in [`cofactors`].
    let signs = [c[0].0 > 0.0, c[1].0 < 0.0, c[2].0 > 0.0, c[3].0 < 0.0];
    if signs.iter().all(|&s| s) {
        1
    } else if signs.iter().all(|&s| !s) {
        -1
    } else {
        0
    }
}

/// Cofactor test for four wrenches; errors on non-finite components.
///
/// ```
/// use grasp2d::metrics::closure::is_force_closure_4;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert!(is_force_closure_4(&w)?);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn is_force_closure_4(w: &[Wrench; 4]) -> Result<bool> {
    for (i, x) in w.iter().enumerate() {
        for (c, v) in x.iter().enumerate() {
            finite(format!("wrenches[{i}][{c}]"), *v)?;
        }
    }
    Ok(cofactor_sign(w) != 0)
}

/// Numerical rank of a set of wrenches (Gaussian elimination with full pivoting, relative
/// tolerance 10⁻⁹ of the largest entry).
///
/// ```
/// use grasp2d::metrics::closure::rank;
/// assert_eq!(rank(&[[1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 1.0, 0.0]]), 2);
/// ```
pub fn rank(w: &[Wrench]) -> usize {
    rank_with_tolerance(w, crate::tolerances::RANK)
}

/// [`rank`] with pivots below `relative` × the largest entry taken as zero. Comparing two
/// tolerances tells whether rounding decides the rank (a nearly flat set of wrenches).
///
/// ```
/// use grasp2d::metrics::closure::rank_with_tolerance;
/// let w = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1e-6]];
/// assert_eq!((rank_with_tolerance(&w, 1e-9), rank_with_tolerance(&w, 1e-3)), (3, 2));
/// ```
pub fn rank_with_tolerance(w: &[Wrench], relative: f64) -> usize {
    let mut rows: Vec<Wrench> = w.to_vec();
    let max = rows.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    if max.is_nan() || max <= 0.0 || !max.is_finite() {
        return 0;
    }
    let tol = relative * max;
    let mut cols = [0usize, 1, 2];
    let mut r = 0;
    while r < 3 && r < rows.len() {
        // Pivot: largest |entry| in the remaining block.
        let mut best = (0.0, r, r);
        for (ri, row) in rows.iter().enumerate().skip(r) {
            for (ci, &c) in cols.iter().enumerate().skip(r) {
                if row[c].abs() > best.0 {
                    best = (row[c].abs(), ri, ci);
                }
            }
        }
        if best.0 <= tol {
            break;
        }
        rows.swap(r, best.1);
        cols.swap(r, best.2);
        let pc = cols[r];
        let pivot = rows[r];
        for row in rows.iter_mut().skip(r + 1) {
            let f = row[pc] / pivot[pc];
            for c in 0..3 {
                row[c] -= f * pivot[c];
            }
        }
        r += 1;
    }
    r
}

/// Result of the LP force-closure test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosureLp {
    /// t* > [`MARGIN_TOL`] and rank 3.
    pub force_closure: bool,
    /// t* = max min_i β_i over Σβ_i ω_i = 0, Σβ_i = 1 (−∞ when the origin is not even in the
    /// affine hull of the wrenches, i.e. the LP is infeasible).
    pub margin: f64,
    /// Rank of the wrenches.
    pub rank: usize,
}

/// Check a set of wrenches: non-empty, at most [`MAX_WRENCHES`], finite components (errors
/// name `wrenches` or `wrenches[i][c]`).
///
/// ```
/// use grasp2d::metrics::closure::validate;
/// assert!(validate(&[[1.0, 0.0, 0.0]]).is_ok());
/// assert!(validate(&[[f64::NAN, 0.0, 0.0]]).is_err());
/// ```
pub fn validate(w: &[Wrench]) -> Result<()> {
    if w.is_empty() {
        return Err(Error::invalid("wrenches", "is empty"));
    }
    if w.len() > MAX_WRENCHES {
        return Err(Error::invalid(
            "wrenches",
            format!(
                "has {} wrenches, above the limit of {MAX_WRENCHES}",
                w.len()
            ),
        ));
    }
    for (i, x) in w.iter().enumerate() {
        for (c, v) in x.iter().enumerate() {
            // The field name is only formatted for the error (it cost a tenth of a small check).
            if !(v.is_finite() && v.abs() <= MAX_MAGNITUDE) {
                finite(format!("wrenches[{i}][{c}]"), *v)?;
            }
        }
    }
    Ok(())
}

/// The general force-closure test by LP, with its margin (module docs).
///
/// ```
/// use grasp2d::metrics::closure::closure_lp;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let lp = closure_lp(&w)?;
/// assert!(lp.force_closure && lp.margin > 0.0 && lp.rank == 3);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn closure_lp(w: &[Wrench]) -> Result<ClosureLp> {
    validate(w)?;
    let rank = rank(w);
    let mut p = Lp::new(OptimizationDirection::Maximize);
    let t = p.add_var(1.0, (f64::NEG_INFINITY, 1.0));
    let beta: Vec<_> = w
        .iter()
        .map(|_| p.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)))
        .collect();
    for c in 0..3 {
        let row: Vec<_> = beta.iter().zip(w).map(|(&b, x)| (b, x[c])).collect();
        p.add_constraint(row.as_slice(), ComparisonOp::Eq, 0.0);
    }
    let ones: Vec<_> = beta.iter().map(|&b| (b, 1.0)).collect();
    p.add_constraint(ones.as_slice(), ComparisonOp::Eq, 1.0);
    for &b in &beta {
        p.add_constraint([(b, 1.0), (t, -1.0)].as_slice(), ComparisonOp::Ge, 0.0);
    }
    let margin = match p.solve() {
        Ok(outcome) => match outcome.solution() {
            Some(sol) => sol.var_value(t),
            None => return Err(Error::Solver("force-closure LP was interrupted".into())),
        },
        Err(microlp::Error::Infeasible) => f64::NEG_INFINITY,
        Err(e) => return Err(Error::Solver(format!("force-closure LP: {e}"))),
    };
    if margin.is_nan() {
        return Err(Error::Solver("force-closure LP returned NaN".into()));
    }
    Ok(ClosureLp {
        force_closure: rank == 3 && margin > MARGIN_TOL,
        margin,
        rank,
    })
}

/// Whether the wrenches are force-closure (origin strictly inside their convex hull).
///
/// ```
/// use grasp2d::metrics::closure::is_force_closure;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert!(is_force_closure(&w)?);
/// assert!(!is_force_closure(&w[..3])?);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn is_force_closure(wrenches: &[Wrench]) -> Result<bool> {
    Ok(closure_lp(wrenches)?.force_closure)
}

/// The LP margin t* of [`closure_lp`] (positive for force closure, −∞ if infeasible).
///
/// ```
/// use grasp2d::metrics::closure::force_closure_margin;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert!(force_closure_margin(&w)? > 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn force_closure_margin(wrenches: &[Wrench]) -> Result<f64> {
    Ok(closure_lp(wrenches)?.margin)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::wrench;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn the_filter_gives_the_exact_sign() {
        let mut rng = crate::test_rng::Rng::new(11);
        let (mut closure, mut not) = (0, 0);
        for case in 0..20_000 {
            let th: [f64; 4] = std::array::from_fn(|_| rng.range(0.0, std::f64::consts::TAU));
            let mut tau: [f64; 4] = std::array::from_fn(|_| rng.range(-2.0, 2.0));
            let scale = [1.0, 1e-9, 1e9, 1e-60, 1e60][case % 5];
            if case % 3 == 0 {
                // The fourth torque within rounding of the boundary δ = 0 of its three others:
                // det(ω₀, ω₁, ω₃) = 0 solved for τ₃, then nudged by a few ulps.
                let w = |m: usize, t: f64| wrench(th[m], t, 1.0);
                let f = |t: f64| det3(w(0, tau[0]), w(1, tau[1]), w(3, t));
                let (f0, f1) = (f(0.0), f(1.0));
                if f1 != f0 {
                    tau[3] = -f0 / (f1 - f0) * (1.0 + (case % 7) as f64 * f64::EPSILON);
                }
            }
            let w: [Wrench; 4] = std::array::from_fn(|m| {
                let [x, y, z] = wrench(th[m], tau[m], 1.0);
                [x * scale, y * scale, z * scale]
            });
            let (a, b) = (cofactor_sign_filtered(&w), cofactor_sign(&w));
            assert_eq!(a, b, "{w:?}");
            if a != 0 {
                closure += 1;
            } else {
                not += 1;
            }
        }
        assert!(closure > 1000 && not > 1000, "{closure} {not}");
        // Non-finite and zero input as the exact test.
        let z = [[0.0; 3]; 4];
        assert_eq!(cofactor_sign_filtered(&z), 0);
        let mut n = z;
        n[0][2] = f64::NAN;
        assert_eq!(cofactor_sign_filtered(&n), 0);
    }

    #[test]
    fn cofactors_give_a_null_vector() {
        let w = [
            wrench(0.1, 0.3, 1.0),
            wrench(2.0, -0.4, 1.0),
            wrench(3.5, 0.9, 1.0),
            wrench(5.0, 0.2, 1.0),
        ];
        let c = cofactors(&w);
        for comp in 0..3 {
            let s: f64 = c.iter().zip(&w).map(|(cm, wm)| cm * wm[comp]).sum();
            assert!(s.abs() < 1e-12);
        }
    }

    #[test]
    fn square_grasp() {
        // Four fingers at the middles of a unit square's edges: force closure? No: all torques 0
        // puts all wrenches in the plane τ = 0 (rank 2).
        let w: Vec<Wrench> = (0..4)
            .map(|m| wrench(m as f64 * std::f64::consts::FRAC_PI_2, 0.0, 1.0))
            .collect();
        assert!(!is_force_closure(&w).unwrap());
        assert_eq!(cofactor_sign(&[w[0], w[1], w[2], w[3]]), 0);
        // Facing pairs (0, 2) and (1, 3): force closure iff (τ0 + τ2)(τ1 + τ3) < 0.
        let w2 = [
            wrench(0.0, 0.2, 1.0),
            wrench(FRAC_PI_2, 0.2, 1.0),
            wrench(PI, 0.2, 1.0),
            wrench(3.0 * FRAC_PI_2, -0.6, 1.0),
        ];
        let w3 = [w2[0], w2[1], w2[2], wrench(3.0 * FRAC_PI_2, 0.1, 1.0)];
        assert!(!is_force_closure(&w3).unwrap());
        assert_eq!(cofactor_sign(&w3), 0);
        assert!(is_force_closure(&w2).unwrap());
        assert_ne!(cofactor_sign(&w2), 0);
    }

    #[test]
    fn lp_margin_and_errors() {
        // A regular grasp of a triangle-like set with friction-free wrenches spanning R³.
        let w = [
            wrench(0.0, 1.0, 1.0),
            wrench(0.0, -1.0, 1.0),
            wrench(2.1, 0.0, 1.0),
            wrench(4.2, 0.0, 1.0),
        ];
        let r = closure_lp(&w).unwrap();
        assert!(r.force_closure && r.margin > 0.0 && r.margin <= 0.25 + 1e-12);
        assert_eq!(r.rank, 3);
        assert!(closure_lp(&[]).is_err());
        assert!(closure_lp(&[[f64::NAN, 0.0, 0.0]]).is_err());
        // One wrench: the origin is not in its affine hull.
        let one = closure_lp(&[[1.0, 0.0, 0.0]]).unwrap();
        assert!(!one.force_closure && one.margin == f64::NEG_INFINITY);
        // Five contacts with no force-closure 4-subset (two collinear opposite forces through the
        // centre of mass): the LP still finds force closure (paper 001's decomposition would not).
        let w5 = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 1.0],
            [0.0, 1.0, -1.0],
            [0.0, -1.0, 0.0],
        ];
        assert!(is_force_closure(&w5).unwrap());
        for skip in 0..5 {
            let four: Vec<Wrench> = (0..5).filter(|&m| m != skip).map(|m| w5[m]).collect();
            assert!(!is_force_closure(&four).unwrap());
        }
    }

    #[test]
    fn rank_counts() {
        assert_eq!(rank(&[[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]), 1);
        assert_eq!(
            rank(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]]),
            2
        );
        assert_eq!(
            rank(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 1e-3]]),
            3
        );
    }
}
