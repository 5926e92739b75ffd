//! Paper 000, *On 2D 4-finger frictionless optimal grasps*.
//!
//! * [`face_distance`] — the face distance D(τ), its zero, limit and maximum (eq. 3–11);
//! * [`force_space`] — Q_f and the internal bounds C_ij (eq. 12, Definition 1, Lemma 1);
//! * [`fc_range`] — the force-closure range R_fc4 and its type (eq. 13–19, Proposition 2);
//! * [`problem`] — the problem and its solution, as data;
//! * `setup` — the faces, Q(τ₄) and the crossings of one problem (shared by the procedure);
//! * [`procedure`] — the optimal fourth finger (Proposition 3, sections 3.3–3.4).
//!
//! The solver's types and entry points are re-exported here: `fourth_finger::solve`.

pub mod face_distance;
pub mod fc_range;
pub mod force_space;
pub mod problem;
pub mod procedure;
mod setup;

pub use fc_range::RangeType;
pub use problem::{
    Candidate, Finger, InternalBound, Problem, Solution, METHOD_DEGENERATE, METHOD_FALLBACK,
    METHOD_PAPER, UNCERTAIN,
};
pub use procedure::{face_profiles, quality_profile, solve, solve_brief};
