//! The unit of length and the metric factor λ (issue 10, "Units"; docs/conventions.md, "Units").
//!
//! A wrench is ω = (cos α, sin α, λτ) (paper 000, section 2.1): the force is unit, the torque τ
//! is a length. With a fixed λ, scaling the object by s scales every τ by s and so changes Q and
//! even the optimal contact positions: the answer depends on the unit the outline was drawn in.
//! λ = 1/r_max, with r_max the largest distance from the centre of mass to a vertex (GraspIt!'s
//! convention), makes λτ a pure number in [−1, 1]: the answers of a polygon-form document are
//! then the same in millimetres and in metres, and under rotation and translation of the object
//! with its contacts. This is [`Lambda::Auto`], the default of every polygon-form document; the
//! papers' examples use λ = 1 ([`Lambda::Value`]`(1.0)`), which wrench-level documents keep as
//! their default, since a list of (α, τ) has no length scale.

use crate::error::{Error, Result};
use crate::geometry::point::{norm, sub};
use crate::geometry::polygon::Polygon;
use crate::geometry::wrench::{check_lambda, LAMBDA_RANGE};

/// How λ is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lambda {
    /// λ = 1/r_max of the polygon ([`auto_lambda`]).
    Auto,
    /// The value given, checked by [`check_lambda`].
    Value(f64),
}

/// r_max: the largest distance from the polygon's centre of mass to one of its vertices, the
/// holes' included (the torque of a unit force about the centre of mass never exceeds it).
///
/// ```
/// use grasp2d::{geometry::units::max_radius, Polygon};
/// let square = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None)?;
/// assert!((max_radius(&square) - 2f64.sqrt()).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn max_radius(poly: &Polygon) -> f64 {
    let c = poly.center_of_mass();
    poly.vertices()
        .iter()
        .chain(poly.holes().iter().flatten())
        .map(|&v| norm(sub(v, c)))
        .fold(0.0, f64::max)
}

/// λ = 1/r_max ([`max_radius`]); an error naming `lambda` when r_max is 0 or when 1/r_max
/// falls outside [`LAMBDA_RANGE`] (an object more than 10⁹ or less than 10⁻⁹ units across:
/// give λ explicitly, or change the unit).
///
/// ```
/// use grasp2d::{geometry::units::auto_lambda, Polygon};
/// let square = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None)?;
/// assert!((auto_lambda(&square)? - 2f64.sqrt().recip()).abs() < 1e-12);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn auto_lambda(poly: &Polygon) -> Result<f64> {
    let r = max_radius(poly);
    let lambda = 1.0 / r;
    let [lo, hi] = LAMBDA_RANGE;
    if r <= 0.0 || !(lo..=hi).contains(&lambda) {
        return Err(Error::invalid(
            "lambda",
            format!(
                "\"auto\" is 1/r_max = {lambda:e} (r_max = {r:e}, the largest distance from \
                 the centre of mass to a vertex), outside [{lo:e}, {hi:e}]; give lambda as a \
                 number or change the unit of length"
            ),
        ));
    }
    Ok(lambda)
}

impl Lambda {
    /// The value of λ for `polygon` (`None`: a wrench-level problem, which has no length
    /// scale, so [`Lambda::Auto`] is an error there).
    ///
    /// ```
    /// use grasp2d::geometry::units::Lambda;
    /// assert_eq!(Lambda::Value(2.0).resolve(None)?, 2.0);
    /// assert!(Lambda::Auto.resolve(None).is_err()); // "auto" needs the polygon
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn resolve(self, polygon: Option<&Polygon>) -> Result<f64> {
        match (self, polygon) {
            (Lambda::Value(l), _) => check_lambda(l),
            (Lambda::Auto, Some(p)) => auto_lambda(p),
            (Lambda::Auto, None) => Err(Error::invalid(
                "lambda",
                "\"auto\" needs a polygon (1/r_max); a wrench-level document has no length \
                 scale: give lambda as a number (default 1)",
            )),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn auto_is_one_over_the_farthest_vertex() {
        let sq = Polygon::new(vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], None).unwrap();
        assert!((max_radius(&sq) - 2f64.sqrt()).abs() < 1e-15);
        assert!((auto_lambda(&sq).unwrap() - 0.5f64.sqrt()).abs() < 1e-15);
        // The centre of mass given: the distance is measured from it.
        let off = Polygon::new(sq.vertices().to_vec(), Some([0.0, 0.0])).unwrap();
        assert!((max_radius(&off) - 8f64.sqrt()).abs() < 1e-15);
        assert_eq!(Lambda::Value(1.0).resolve(Some(&sq)), Ok(1.0));
        assert_eq!(Lambda::Auto.resolve(Some(&sq)), auto_lambda(&sq));
    }

    #[test]
    fn out_of_range_and_wrench_level_are_errors() {
        let big = Polygon::new(vec![[0.0, 0.0], [1e10, 0.0], [0.0, 1e10]], None).unwrap();
        let e = auto_lambda(&big).unwrap_err().to_string();
        assert!(e.starts_with("lambda: \"auto\" is 1/r_max"), "{e}");
        let e = Lambda::Auto.resolve(None).unwrap_err().to_string();
        assert!(e.starts_with("lambda: \"auto\" needs a polygon"), "{e}");
        assert!(Lambda::Value(0.0).resolve(None).is_err());
    }
}
