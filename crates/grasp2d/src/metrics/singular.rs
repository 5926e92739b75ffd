//! The singular values of the grasp matrix G = [ω_1 … ω_N] (3 × N): the smallest one, σ_min,
//! measures how close the grasp is to losing a direction of wrench space (Li and Sastry 1988),
//! and the isotropy index σ_min / σ_max how evenly it resists all directions (Kim, Oh, Kwon and
//! Hong 2001; Roa and Suárez 2015, §3.1, "Q_MSV" and "Q_IN").
//!
//! The singular values are the square roots of the eigenvalues of the symmetric 3×3 matrix
//! G Gᵀ = Σ ω_i ω_iᵀ, found by cyclic Jacobi rotations (accurate to rounding relative to σ_max;
//! a σ_min below about 10⁻⁸ σ_max loses relative accuracy, as squaring G does). One module for
//! both metrics: they share the decomposition.

use crate::error::Result;
use crate::geometry::wrench::Wrench;
use crate::metrics::exact::validate;

/// The three singular values of G, largest first (a set of rank r < 3 has 3 − r zeros, to
/// rounding).
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s.
///
/// ```
/// use grasp2d::metrics::singular::singular_values;
/// let s = singular_values(&[[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]])?;
/// let mut s = s.to_vec();
/// s.sort_by(f64::total_cmp);
/// assert!((s[0] - 1.0).abs() < 1e-12 && (s[2] - 3.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn singular_values(wrenches: &[Wrench]) -> Result<[f64; 3]> {
    validate(wrenches)?;
    // Scale by the largest |component| so that squares neither overflow nor underflow.
    let m = wrenches
        .iter()
        .flatten()
        .fold(0.0_f64, |m, x| m.max(x.abs()));
    if m == 0.0 {
        return Ok([0.0; 3]);
    }
    let mut a = [[0.0_f64; 3]; 3];
    for w in wrenches {
        let v = w.map(|x| x / m);
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += v[i] * v[j];
            }
        }
    }
    let mut e = jacobi_eigenvalues(a).map(|x| x.max(0.0).sqrt() * m);
    e.sort_by(|x, y| y.total_cmp(x));
    Ok(e)
}

/// σ_min of the grasp matrix.
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s.
///
/// ```
/// use grasp2d::metrics::singular::min_singular;
/// let w = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]];
/// assert!((min_singular(&w)? - 1.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn min_singular(wrenches: &[Wrench]) -> Result<f64> {
    Ok(singular_values(wrenches)?[2])
}

/// The isotropy index σ_min / σ_max (0 for all-zero wrenches).
///
/// ```
/// use grasp2d::metrics::singular::isotropy;
/// let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -1.0, -1.0]];
/// assert!((isotropy(&axes)? - 0.5).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s.
///
/// ```
/// use grasp2d::metrics::singular::isotropy;
/// let e = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert!((isotropy(&e)? - 1.0).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn isotropy(wrenches: &[Wrench]) -> Result<f64> {
    let s = singular_values(wrenches)?;
    Ok(if s[0] > 0.0 { s[2] / s[0] } else { 0.0 })
}

/// Eigenvalues of a symmetric 3×3 matrix by cyclic Jacobi rotations.
fn jacobi_eigenvalues(mut a: [[f64; 3]; 3]) -> [f64; 3] {
    for _sweep in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diag = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= f64::EPSILON * 1e-3 * diag || off == 0.0 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // A ← Jᵀ A J with the rotation in the (p, q) plane.
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            for k in 0..3 {
                a[p][k] = c * rp[k] - s * rq[k];
                a[q][k] = s * rp[k] + c * rq[k];
            }
        }
    }
    [a[0][0], a[1][1], a[2][2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonal_and_rank_deficient() {
        let w = [[2.0, 0.0, 0.0], [0.0, 3.0, 0.0], [0.0, 0.0, 0.5]];
        let s = singular_values(&w).unwrap();
        assert!((s[0] - 3.0).abs() < 1e-15 && (s[1] - 2.0).abs() < 1e-15);
        assert!((s[2] - 0.5).abs() < 1e-15);
        let flat = [[1.0, 1.0, 0.0], [1.0, -1.0, 0.0]];
        assert!(min_singular(&flat).unwrap() < 1e-7);
        assert_eq!(isotropy(&[[0.0; 3]]).unwrap(), 0.0);
        assert!(singular_values(&[]).is_err());
    }
}
