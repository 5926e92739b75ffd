//! Paper 001, *Computation of force-closure independent regions through grasp decomposition*.
//!
//! * [`nominal`] — nominal ranges and their types (Definition 2, Proposition 1, eq. 10–16);
//! * [`condition`] — the force-closure condition sign(δ) ≠ sign(ε) (eq. 17–19);
//! * [`decomposition`] — the non-redundant grasps of an N-contact grasp (section 4);
//! * [`problem`] — region problems, their answers and the internal unit (scale invariance);
//! * [`box_exact`] — the box of one grasp in closed form, the default (Proposition 2, eq. 23);
//! * [`box_lp`] — the box of one grasp as two exact LPs (the cross-check);
//! * `growth` — the lexicographic growth of the regions after L;
//! * [`milp`] — the paper's big-M formulation (eq. 24–29), the cross-check;
//! * [`independent`] — the maximal independent regions of every grasp, ranked (section 3.4);
//! * [`reachable`] — the regions held to the parts of the edges a finger can reach.
//!
//! Friction contacts as primitive wrenches (eq. 2–7) are the contact model of every paper's
//! code, [`crate::geometry::contact`].

pub mod box_exact;
pub mod box_lp;
pub mod condition;
pub mod decomposition;
/// The contact model's path before it moved to [`crate::geometry::contact`], kept so that code
/// written against it still builds; new code imports `geometry::contact`.
#[doc(hidden)]
pub use crate::geometry::contact as friction;
pub(crate) mod growth;
pub mod independent;
pub mod milp;
pub mod nominal;
pub mod problem;
pub mod reachable;

pub use box_lp::BoxSolver;
pub use independent::{
    max_min_box, max_min_box_with, solve, solve_cancellable, solve_grasp, solve_grasp_with,
    solve_with,
};
pub use milp::milp_max_min_length;
pub use problem::{Branch, GraspRegions, RegionProblem, Regions, MAX_CONTACTS, MAX_GRASPS};
