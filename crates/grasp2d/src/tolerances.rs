//! Every numerical tolerance of grasp2d, named once, with what it decides.
//!
//! Exact predicates decide the convex hull, Q's "origin strictly inside" and the force-closure
//! decision of `check` ([`crate::geometry::hull`], [`crate::metrics::exact`]) and the cofactor
//! signs of paper 001 ([`crate::metrics::closure::cofactor_sign`]); the tolerances below are for
//! the tests that are not exact (yet): parallel directions, cone membership, the rank, the LP
//! margin, and when an answer is flagged `uncertain`. They are relative to the natural scale of
//! what they compare.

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

/// `check`'s one meaning of `uncertain` ([`crate::metrics::exact`]): the origin is within this
/// fraction of the largest wrench norm s of the boundary of P1 (Q < 10⁻¹² s for a force-closure
/// grasp, else the distance from the origin to P1 below 10⁻¹² s), so that moving each wrench by
/// less than 10⁻¹² s can change the (exact) decision. It never decides `force_closure`.
pub const DECISION_PERTURBATION: f64 = 1e-12;

/// The LP margin t* of the force-closure LP must exceed this for force closure (the weights
/// sum to 1, so t* ≤ 1/N).
pub const LP_MARGIN: f64 = 1e-9;

/// Pivots below this fraction of the largest entry count as zero in the numerical rank.
pub const RANK: f64 = 1e-9;

/// Polygon validation, relative to the polygon's extent E (its bounding box's larger side):
/// vertices closer than `VERTEX * E` are repeated, twice the area below `VERTEX * E²` is zero.
pub const VERTEX: f64 = 1e-12;

/// A corner whose edge vectors a, b have |a × b| ≤ `COLLINEAR`·|a||b| is straight or folded back
/// (its sine is below this).
pub const COLLINEAR: f64 = 1e-12;

/// Two edges touch (self-intersection, rings meeting) when a vertex of one lies within
/// `TOUCH`·E²/ℓ of the other (length ℓ): the cross product of the edge with the vertex is at
/// most `TOUCH`·E², contact up to rounding (docs/conventions.md, "Validation").
pub const TOUCH: f64 = 1e-24;

/// Region LPs (paper 001), on problems in the internal unit (|τ| ≤ 3.2): a held region length
/// is relaxed by this (relative, plus absolute) before it constrains the next LP, two branches
/// whose L differ by less than this times the problem's scale tie, and an exact vertex test
/// rejects a branch only when δ or ε is below −`REGION_LP`·(1 + magnitude).
pub const REGION_LP: f64 = 1e-9;

/// A region counts as grown only by more than this times the problem's scale (the lexicographic
/// growth stops below it).
pub const REGION_GROWTH: f64 = 1e-7;

/// Cleaning an outline ([`crate::geometry::outline::clean`]): a vertex where the boundary
/// goes straight on, |sin(turn)| at most this, is merged away (its two edges become one). Above
/// [`COLLINEAR`], under which [`crate::Polygon::new`] refuses a collinear vertex, so that what
/// cleaning keeps is never refused as collinear; small enough that a merge moves the
/// boundary by at most 1e-9 × the longer edge.
pub const COLLINEAR_MERGE: f64 = 1e-9;

/// Contacts given as points ([`crate::Polygon::nearest_edge`]): the default largest
/// distance from a point to the nearest edge it is snapped to, as a fraction of the
/// polygon's extent (the larger side of its bounding box). A document may set its own
/// (`snap_tolerance`, in length units).
pub const SNAP: f64 = 1e-6;

/// Relative inflation of every upper bound of the synthesis search
/// ([`crate::synthesis`]): the bounds are sums and products of a few rounded terms, and this
/// covers their rounding many times over, so a reported `upper_bound` is never below the true
/// optimum by rounding.
pub const BOUND_SLACK: f64 = 1e-12;

/// Rounding slack of the two-contact face bound ([`crate::synthesis`], docs/synthesis.md, "Two
/// friction contacts"), relative to the magnitudes of its terms: the face numerators are
/// sums of three products of a cross product of unit forces and a torque coordinate, the
/// denominators norms of a few such products, about 25 roundings of those magnitudes
/// (2.8·10⁻¹⁵), covered more than three times. Relative to the terms, not to the bound: a sliver's Q is
/// 10⁻⁹ of its terms, where [`BOUND_SLACK`] alone would exceed the default tolerance.
pub const FACE_SLACK: f64 = 1e-14;

/// A box of the synthesis search whose half-widths are all below this fraction of the torque
/// scale is not split further: its bound is kept in the reported `upper_bound` as it is.
pub const MIN_BOX: f64 = 1e-10;

/// Reachability ([`crate::geometry::reach`]): a part of another edge blocks the approach of a
/// finger only where it lies more than `REACH` × the polygon's extent in front of the contact's
/// edge, so that the edges meeting a contact at a vertex (in front of it by rounding only) do
/// not block it.
pub const REACH: f64 = 1e-9;
