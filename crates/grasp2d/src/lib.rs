//! # grasp2d
//!
//! Force-closure grasps of planar polygonal objects, after Cornellà & Suárez.
//!
//! The crate is laid out like the two papers, over shared machinery:
//!
//! * [`geometry`] — the plain data and the machinery every paper shares: [`Polygon`] and its
//!   [`Edge`]s (with holes, [`geometry::holes`]), outline cleaning ([`geometry::outline`]:
//!   closing repeats, collinear merging, Douglas–Peucker), [`Wrench`] and the 3-vector
//!   helpers, the contact model (friction cones as primitive wrenches, [`geometry::contact`]),
//!   λ ([`geometry::units`]), reachable contacts ([`geometry::reach`]), the exact convex hull
//!   and the small hull on stack arrays, the ring sweep and the root finder;
//! * [`metrics`] — what is measured on a set of wrenches: the Ferrari–Canny quality Q
//!   (paper 000, eq. 1–2), the exact force-closure decision ([`metrics::exact`]), the
//!   force-closure tests (cofactors, rank, LP), the other metrics (l1, l∞, volume, singular
//!   values, task) and [`metrics::check`], which reports them;
//! * [`fourth_finger`] — paper 000, *On 2D 4-finger frictionless optimal grasps*: the face
//!   distances (eq. 3–11), Q_f and the internal bounds (eq. 12, Lemma 1), the force-closure
//!   range R_fc4 (eq. 13–19, Proposition 2) and the optimal fourth finger (Proposition 3,
//!   sections 3.3–3.4);
//! * [`regions`] — paper 001, *Computation of force-closure independent regions through
//!   grasp decomposition*: nominal ranges (Definition 2, eq. 10–16), the force-closure
//!   condition sign(δ) ≠ sign(ε) (eq. 17–19), the decomposition (section 4) and the maximal
//!   independent regions (section 3.4, eq. 23–29);
//! * [`synthesis`] — the certified best grasp of a polygon with nothing fixed: two to four
//!   fingers, frictionless or with friction, by branch and bound over edge sets and boxes of
//!   contact positions (docs/synthesis.md), and paper 001's regions over every choice of edges;
//! * [`robust`] — the certified worst case of a grasp under contact and friction
//!   uncertainty, its tolerance radius, Monte Carlo estimates and the object's pose
//!   (docs/robust.md);
//! * [`gripper`] — real hands: the parallel jaw, its certified best grasp and the grasp
//!   needing least friction (docs/gripper.md);
//! * [`examples`] — the papers' worked examples, as data;
//! * [`tolerances`] — every numerical tolerance, named once;
//! * [`cancel`] — the cancellation hook (an `AtomicBool` polled between problems), so that
//!   long work stops when its caller asks.
//!
//! The core knows no JSON and no Python: the document front end is the `grasp2d-json`
//! crate and the bindings are `grasp2d-py`. Every public function returns [`Result`]; no
//! input makes grasp2d panic.
//!
//! ```
//! use grasp2d::fourth_finger::{solve, Problem};
//!
//! // Paper 000, example 3: three fingers (α, τ) and the fourth finger's edge.
//! let problem = Problem::new([(0.0, 0.2), (2.774, 1.0), (1.5708, 0.4)], 4.112, [-2.463, -0.160]);
//! let best = solve(&problem)?;
//! assert!((best.tau_opt.unwrap() - (-0.938)).abs() < 1e-3);
//! assert!((best.quality - 0.167).abs() < 1e-3);
//! # Ok::<(), grasp2d::Error>(())
//! ```

pub mod cancel;
pub mod error;
pub mod examples;
pub mod fourth_finger;
pub mod geometry;
pub mod gripper;
pub mod metrics;
pub mod regions;
pub mod robust;
pub mod synthesis;
#[cfg(test)]
mod test_rng;
pub mod tolerances;

pub use error::{Error, Result};
pub use geometry::polygon::{Edge, Point, Polygon};
pub use geometry::wrench::Wrench;
