//! Paper 001, *Computation of force-closure independent regions through grasp decomposition*.
//!
//! * [`nominal`] — nominal ranges and their types (Definition 2, Proposition 1, eq. 10–16);
//! * [`condition`] — the force-closure condition sign(δ) ≠ sign(ε) (eq. 17–19);
//! * [`friction`] — friction contacts as primitive wrenches (eq. 2–7, 21–22);
//! * [`decomposition`] — the non-redundant grasps of an N-contact grasp (section 4);
//! * [`independent`] — the maximal independent regions (section 3.4, Proposition 2, eq. 23–29).

pub mod condition;
pub mod decomposition;
pub mod friction;
pub mod independent;
pub mod nominal;

pub use independent::{
    max_min_box, milp_max_min_length, solve, solve_grasp, Branch, GraspRegions, RegionProblem,
    Regions, MAX_CONTACTS,
};
