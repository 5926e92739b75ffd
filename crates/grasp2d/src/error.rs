//! The one error type of grasp2d: every public function returns `Result<_, Error>`.
//!
//! Errors name the input field that is wrong (a JSON-pointer-like path such as
//! `polygon[3]` or `fingers[1].alpha`) and say what is wrong with it, so that a
//! user of the CLI or the Python API can fix the document without reading code.

use std::fmt;

/// What went wrong, with the field it concerns.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Error {
    /// The input is malformed or violates a documented precondition.
    #[error("{field}: {reason}")]
    InvalidInput {
        /// Path of the offending field, e.g. `fingers[2].tau`.
        field: String,
        /// Human-readable description of the problem.
        reason: String,
    },
    /// A numerical routine (LP solver, root finder) failed on valid input.
    #[error("solver failure: {0}")]
    Solver(String),
    /// The caller asked the work to stop ([`crate::cancel`]: Ctrl-C in the CLI or Python);
    /// nothing was answered.
    #[error("interrupted")]
    Interrupted,
}

impl Error {
    /// An [`Error::InvalidInput`] for `field`.
    ///
    /// ```
    /// let e = grasp2d::Error::invalid("mu", "must be non-negative, got -1");
    /// assert_eq!(e.to_string(), "mu: must be non-negative, got -1");
    /// ```
    pub fn invalid(field: impl fmt::Display, reason: impl fmt::Display) -> Self {
        Error::InvalidInput {
            field: field.to_string(),
            reason: reason.to_string(),
        }
    }

    /// Prefix the field path, e.g. `fingers[1]` + `alpha` → `fingers[1].alpha`. The root
    /// name `document` is replaced by the parent (`[3]` rather than `[3].document`).
    ///
    /// ```
    /// let e = grasp2d::Error::invalid("alpha", "is NaN").within("fingers[1]");
    /// assert_eq!(e, grasp2d::Error::invalid("fingers[1].alpha", "is NaN"));
    /// ```
    pub fn within(self, parent: impl fmt::Display) -> Self {
        match self {
            Error::InvalidInput { field, reason } => {
                let field = if field.is_empty() || field == "document" {
                    parent.to_string()
                } else if field.starts_with('[') {
                    format!("{parent}{field}")
                } else {
                    format!("{parent}.{field}")
                };
                Error::InvalidInput { field, reason }
            }
            other => other,
        }
    }
}

/// Shorthand used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Largest magnitude accepted for any input number (coordinates, torques, angles, λ).
///
/// Beyond it the closed-form solvers would square and cube values towards overflow; use
/// smaller units instead (a polygon of 10⁶ m is fine, one of 10¹⁵ m is refused).
pub const MAX_MAGNITUDE: f64 = 1e12;

/// Check that `value` is finite and at most [`MAX_MAGNITUDE`] in magnitude; the error names
/// `field`.
///
/// ```
/// use grasp2d::error::finite;
/// assert_eq!(finite("tau", 0.5), Ok(0.5));
/// assert!(finite("tau", f64::NAN).is_err());
/// assert!(finite("tau", 1e300).is_err()); // beyond MAX_MAGNITUDE
/// ```
pub fn finite(field: impl fmt::Display, value: f64) -> Result<f64> {
    if value.is_finite() && value.abs() <= MAX_MAGNITUDE {
        Ok(value)
    } else if value.is_finite() {
        Err(Error::invalid(
            field,
            // In scientific notation: a plain 1e300 would print 301 digits.
            format!(
                "magnitude {value:e} exceeds the limit of {MAX_MAGNITUDE:e}; use smaller units"
            ),
        ))
    } else {
        Err(Error::invalid(
            field,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// A distance that may be zero but not negative (a margin, a tolerance): [`finite`] and ≥ 0.
///
/// ```
/// use grasp2d::error::non_negative;
/// assert_eq!(non_negative("margin", 0.0), Ok(0.0));
/// assert!(non_negative("margin", -1e-9).is_err());
/// ```
pub fn non_negative(field: impl fmt::Display, value: f64) -> Result<f64> {
    if value.is_finite() && value < 0.0 {
        return Err(Error::invalid(
            field,
            format!("must be finite and non-negative, got {value}"),
        ));
    }
    finite(field, value)
}

/// An interval `[lo, hi]` of finite ends with `lo ≤ hi` (a torque range, an edge).
///
/// ```
/// use grasp2d::error::ordered;
/// assert_eq!(ordered("tau_range", [-1.0, 2.0]), Ok([-1.0, 2.0]));
/// assert!(ordered("tau_range", [2.0, -1.0]).is_err());
/// ```
pub fn ordered(field: impl fmt::Display, [lo, hi]: [f64; 2]) -> Result<[f64; 2]> {
    if lo > hi {
        return Err(Error::invalid(
            field,
            format!("tau_min {lo} is above tau_max {hi}"),
        ));
    }
    Ok([lo, hi])
}

/// [`finite`] with the field name built only on failure (no allocation on the hot path).
///
/// ```
/// use grasp2d::error::finite_lazy;
/// assert_eq!(finite_lazy(|| "x", 3.0), Ok(3.0));
/// assert!(finite_lazy(|| format!("points[{}]", 7), f64::INFINITY).is_err());
/// ```
pub fn finite_lazy<F: fmt::Display>(field: impl FnOnce() -> F, value: f64) -> Result<f64> {
    if value.is_finite() && value.abs() <= MAX_MAGNITUDE {
        Ok(value)
    } else {
        finite(field(), value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn within_builds_paths() {
        let e = Error::invalid("alpha", "bad").within("fingers[1]");
        assert_eq!(e.to_string(), "fingers[1].alpha: bad");
        let e = Error::invalid("[2]", "bad").within("polygon");
        assert_eq!(e.to_string(), "polygon[2]: bad");
    }

    #[test]
    fn finite_rejects_nan_and_inf() {
        assert!(finite("x", f64::NAN).is_err());
        assert!(finite("x", f64::INFINITY).is_err());
        assert_eq!(finite("x", 1.5), Ok(1.5));
        assert!(finite("x", 1e13)
            .unwrap_err()
            .to_string()
            .contains("exceeds the limit"));
        // A huge magnitude in a few characters, not 301 digits.
        assert_eq!(
            finite("x", -1e300).unwrap_err().to_string(),
            "x: magnitude -1e300 exceeds the limit of 1e12; use smaller units"
        );
    }
}
