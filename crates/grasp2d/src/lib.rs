//! # grasp2d
//!
//! Force-closure grasps of planar polygonal objects, after Cornellà & Suárez.
//!
//! Paper 000, *On 2D 4-finger frictionless optimal grasps* (one module per section):
//! * [`wrench`] — wrenches ω = (cos α, sin α, λτ) (section 2.1);
//! * [`quality`] — the Ferrari–Canny quality Q (eq. 1–2);
//! * [`face_distance`] — the face distance D(τ), its zero, limit and maximum (eq. 3–11);
//! * [`force_space`] — Q_f and the internal bounds C_ij (eq. 12, Definition 1, Lemma 1);
//! * [`fc_range`] — the force-closure range R_fc4 and its type (eq. 13–19, Proposition 2);
//! * [`fourth_finger`] — the optimal fourth finger (Proposition 3, sections 3.3–3.4).
//!
//! Paper 001, *Computation of force-closure independent regions through grasp decomposition*:
//! * [`nominal`] — nominal ranges and their types (Definition 2, Proposition 1, eq. 10–16);
//! * [`closure`] — force-closure tests: sign(δ) ≠ sign(ε) (eq. 17–19) and an LP test for N contacts;
//! * [`friction`] — friction contacts as primitive wrenches (eq. 2–7, 21–22);
//! * [`decomposition`] — non-redundant grasps of an N-contact grasp (section 4);
//! * [`regions`] — maximal independent regions (section 3.4, Proposition 2, eq. 23–29).
//!
//! [`json`] is the document front end shared by the CLI and the Python bindings, and
//! [`polygon`] the object model. Every public function returns [`Result`]; no input makes
//! grasp2d panic.

pub mod closure;
pub mod decomposition;
pub mod error;
pub mod examples;
pub mod face_distance;
pub mod fc_range;
pub mod force_space;
pub mod fourth_finger;
pub mod friction;
pub mod json;
pub mod nominal;
pub mod polygon;
pub mod quality;
pub mod regions;
#[cfg(test)]
mod test_rng;
pub mod wrench;

pub use error::{Error, Result};
pub use polygon::{Edge, Point, Polygon};
pub use wrench::Wrench;
