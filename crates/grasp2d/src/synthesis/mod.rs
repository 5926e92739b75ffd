//! Grasp synthesis with nothing fixed (issue 9): the certified best grasp of a polygon by
//! two to four fingers, frictionless or with friction, objective the Ferrari–Canny Q.
//!
//! * [`problem`] — the rules (fingers, μ, λ, margin, tolerance, top k, time limit) and the
//!   answer;
//! * `antipodal` — two friction contacts: the tetrahedron's face distances, an exact bound
//!   across the ridge of a pinch;
//! * `facets` — three and four friction contacts: the facet bound, planes through three
//!   primitive wrenches whose offsets are affine in the torques, certified by a small LP;
//! * `facet_lp` — that small LP: weights on the triples by a dense primal simplex;
//! * [`mod@best_regions`] — `"objective": "regions"`: the edge set whose independent regions
//!   (paper 001) have the largest L, pruned by a bound on L per edge set;
//! * `arcs` — the tree of arcs of the boundary (contiguous runs of edges) and bounds on Q
//!   over every grasp with one contact per arc;
//! * `hierarchy` — the front stage: the best-first queue starts from one node (every
//!   finger on the whole boundary) and splits tuples of arcs until they are edge sets;
//! * [`bound`] — upper bounds on Q over a box of torques, from support functions;
//! * `edge_sets` — the edge multisets of four frictionless fingers, with Q_f and the torque
//!   balance, in nested loops that share what the first edges fix;
//! * `per_set` — the frictionless and friction box searches, seen alike by the set-up;
//! * `pieces` — the boundary searched: the edges, or their reachable parts
//!   (`reachable_only`, [`crate::geometry::reach`]);
//! * [`progress`] — a live record of a running search (boxes, bounds, seconds) for
//!   progress bars;
//! * [`queue`] — the best-first branch and bound over the boxes of every edge set;
//! * [`search`] — the answer: the edge sets reached through the arcs, each capped by Q_f
//!   (eq. 12, Lemma 1 of paper 000). Four frictionless fingers evaluate a box with the analytic fourth finger
//!   ([`crate::fourth_finger::solve`]); friction contacts (two primitive wrenches each,
//!   [`crate::geometry::contact`]) at the box centre, bounded along the hull's facet normals.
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

mod antipodal;
pub(crate) mod arcs;
mod balance;
pub mod best_regions;
pub mod bound;
mod edge_sets;
mod facet_lp;
mod facets;
mod friction;
mod frictionless;
pub(crate) mod hierarchy;
mod per_set;
mod pieces;
pub mod problem;
pub mod progress;
pub mod queue;
pub mod search;

pub use best_regions::{
    best_regions, best_regions_cancellable, best_regions_observed, RegionRules, RegionSynthesis,
};
pub use problem::{Contact, Grasp, Rules, Stats, Synthesis, TracePoint};
pub use progress::{Progress, Snapshot};
pub use search::{synthesize, synthesize_cancellable, synthesize_observed};
