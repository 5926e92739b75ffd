//! Wrenches of point contacts (paper 000, section 2.1; paper 001, eq. 1–7).
//!
//! A frictionless contact pushes with a unit force along the edge's inward normal,
//! direction α; its wrench is ω = (cos α, sin α, λτ) with τ = (p − c) × f the torque
//! about the centre of mass and λ the metric factor of section 2.1 (λ = 1 in every
//! example of both papers). The torque is kept in physical units everywhere in the
//! API; λ only scales the third coordinate of the wrench.

use crate::error::{finite, Error, Result};

/// A point of wrench space, `(f_x, f_y, λτ)`.
pub type Wrench = [f64; 3];

/// The wrench of a unit force of direction `alpha` producing torque `tau`: (cos α, sin α, λτ).
///
/// ```
/// // A unit force along +y whose torque is 0.5, λ = 2: (0, 1, λτ).
/// let w = grasp2d::geometry::wrench::wrench(std::f64::consts::FRAC_PI_2, 0.5, 2.0);
/// assert!(w[0].abs() < 1e-15 && w[1] == 1.0 && w[2] == 1.0);
/// ```
pub fn wrench(alpha: f64, tau: f64, lambda: f64) -> Wrench {
    [alpha.cos(), alpha.sin(), lambda * tau]
}

/// Smallest and largest metric factor λ accepted: λ scales torques in the wrench, and
/// outside this range the torque coordinate underflows or dominates the forces completely.
pub const LAMBDA_RANGE: [f64; 2] = [1e-9, 1e9];

/// Validate the metric factor λ of section 2.1 (finite, within [`LAMBDA_RANGE`]).
///
/// ```
/// use grasp2d::geometry::wrench::check_lambda;
/// assert_eq!(check_lambda(1.0), Ok(1.0));
/// assert!(check_lambda(0.0).is_err());
/// ```
pub fn check_lambda(lambda: f64) -> Result<f64> {
    finite("lambda", lambda)?;
    let [lo, hi] = LAMBDA_RANGE;
    if !(lo..=hi).contains(&lambda) {
        return Err(Error::invalid(
            "lambda",
            format!("must lie in [{lo:e}, {hi:e}], got {lambda}"),
        ));
    }
    Ok(lambda)
}

/// 3×3 determinant det[a b c] = a · (b × c).
///
/// ```
/// let e = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(grasp2d::geometry::wrench::det3(e[0], e[1], e[2]), 1.0);
/// ```
pub fn det3(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

/// Cross product of two wrench-space vectors.
///
/// ```
/// let z = grasp2d::geometry::wrench::cross3([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
/// assert_eq!(z, [0.0, 0.0, 1.0]);
/// ```
pub fn cross3(a: Wrench, b: Wrench) -> Wrench {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Difference `a − b`.
///
/// ```
/// assert_eq!(grasp2d::geometry::wrench::sub3([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]), [0.0, 1.0, 2.0]);
/// ```
pub fn sub3(a: Wrench, b: Wrench) -> Wrench {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Dot product.
///
/// ```
/// assert_eq!(grasp2d::geometry::wrench::dot3([1.0, 2.0, 3.0], [4.0, 5.0, 6.0]), 32.0);
/// ```
pub fn dot3(a: Wrench, b: Wrench) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Euclidean norm.
///
/// ```
/// assert_eq!(grasp2d::geometry::wrench::norm3([2.0, 3.0, 6.0]), 7.0);
/// ```
pub fn norm3(a: Wrench) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Distance from the origin to the plane through `a`, `b`, `c` (`None` if they are collinear).
///
/// ```
/// use grasp2d::geometry::wrench::plane_distance;
/// // The plane x + y + z = 1 lies at 1/√3 from the origin.
/// let d = plane_distance([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
/// assert!((d - 3f64.sqrt().recip()).abs() < 1e-15);
/// assert_eq!(plane_distance([1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [3.0, 0.0, 0.0]), None);
/// ```
pub fn plane_distance(a: Wrench, b: Wrench, c: Wrench) -> Option<f64> {
    let n = cross3(sub3(b, a), sub3(c, a));
    let nn = norm3(n);
    let scale = norm3(sub3(b, a)) * norm3(sub3(c, a));
    if nn <= 1e-14 * scale || nn == 0.0 {
        None
    } else {
        Some(det3(a, b, c).abs() / nn)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrench_components() {
        let w = wrench(0.0, 0.5, 2.0);
        assert_eq!(w, [1.0, 0.0, 1.0]);
    }

    #[test]
    fn lambda_checked() {
        assert!(check_lambda(0.0).is_err());
        assert!(check_lambda(f64::NAN).is_err());
        assert_eq!(check_lambda(1.0), Ok(1.0));
    }

    #[test]
    fn plane_distance_of_unit_plane() {
        let d = plane_distance([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
        assert!((d - 1.0 / 3f64.sqrt()).abs() < 1e-15);
        assert!(plane_distance([1.0, 0.0, 0.0], [2.0, 0.0, 0.0], [3.0, 0.0, 0.0]).is_none());
    }
}
