//! Every numerical tolerance of grasp2d, named once, with what it decides.
//!
//! Exact predicates decide the convex hull and Q's "origin strictly inside"
//! ([`crate::geometry::hull`]); the tolerances below are for the tests that are not exact
//! (yet): parallel directions, cone membership, the rank, the LP margin, and when an answer
//! is flagged `uncertain`. They are relative to the natural scale of what they compare.

/// Below this |sin(θ_a − θ_b)| two force directions count as parallel or antiparallel:
/// the plane through {ω_a, ω_b, 0} is vertical, eq. 12–13 of paper 001 are undefined and
/// paper 000's face distances through both become constant (the degenerate case).
pub const PARALLEL: f64 = 1e-9;

/// Slack of the sign tests β ≤ 0 of paper 001 (on sines, radians for small angles), and of
/// "the largest angular gap is below π". Inclusive, so that exactly parallel edges, which sit
/// on the boundary of a cone, are never lost to rounding (Proposition 1's parallel cases).
pub const CONE: f64 = 1e-11;

/// Relative size below which a force-closure decision is reported as `uncertain`: Q, the LP
/// margin, the gap between an edge and R_fc4, or det[ω₁ ω₂ ω₃] within this fraction of the
/// wrench scale, where a rounding-level change of the input could flip the answer.
pub const UNCERTAIN: f64 = 1e-9;

/// The LP margin t* of the force-closure LP must exceed this for force closure (the weights
/// sum to 1, so t* ≤ 1/N).
pub const LP_MARGIN: f64 = 1e-9;

/// Pivots below this fraction of the largest entry count as zero in the numerical rank.
pub const RANK: f64 = 1e-9;

/// A second, stricter rank tolerance: a set of wrenches flat under [`RANK`] but of rank 3
/// under this one is flat only by tolerance, which makes the answer `uncertain`.
pub const RANK_STRICT: f64 = 1e-15;

/// A signed cofactor of four wrenches counts as nonzero only above this fraction of the
/// largest value a 3×3 determinant of them can take (the product of their norms).
pub const COFACTOR: f64 = 1e-12;

/// Relative inflation of every upper bound of the synthesis search
/// ([`crate::synthesis`]): the bounds are sums and products of a few rounded terms, and this
/// covers their rounding many times over, so a reported `upper_bound` is never below the true
/// optimum by rounding.
pub const BOUND_SLACK: f64 = 1e-12;

/// A box of the synthesis search whose half-widths are all below this fraction of the torque
/// scale is not split further: its bound is kept in the reported `upper_bound` as it is.
pub const MIN_BOX: f64 = 1e-10;
