//! Grasp synthesis with nothing fixed (issue 9): the certified best four-finger
//! frictionless grasp of a polygon, objective the Ferrari–Canny Q.
//!
//! * [`problem`] — the rules (λ, margin, tolerance, top k, time limit) and the answer;
//! * [`bound`] — upper bounds on Q over a box of torques, from support functions;
//! * [`search`] — the search: edge multisets pruned by Q_f (eq. 12, Lemma 1 of paper 000),
//!   then a best-first branch and bound over torque boxes with the analytic fourth finger
//!   ([`crate::fourth_finger::solve`]) as the inner solve.
//!
//! The algorithm and the proofs of its bounds are in docs/synthesis.md.
//!
//! ```
//! use grasp2d::synthesis::{synthesize, Rules};
//! use grasp2d::Polygon;
//!
//! let square = Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
//! let answer = synthesize(&square, &Rules::default())?;
//! assert!(answer.certified);
//! assert!(answer.quality >= (1.0 - 1e-3) * answer.upper_bound);
//! # Ok::<(), grasp2d::Error>(())
//! ```

pub mod bound;
pub mod problem;
pub mod search;

pub use problem::{Contact, Grasp, Rules, Stats, Synthesis};
pub use search::synthesize;
