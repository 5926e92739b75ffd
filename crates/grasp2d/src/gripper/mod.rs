//! Real hands (issue 22): the exact least friction of a two-contact grasp, and parallel-jaw
//! grippers — the contacts of a closing line, and the certified best jaw grasp of a polygon.
//!
//! * [`mod@min_mu`] — μ* of two point contacts, exact (Nguyen's two-finger condition), and its
//!   lower bound over two segments of contact positions;
//! * [`jaw`] — the gripper's description, a jaw pose (angle, offset), where its jaws touch
//!   the object (the extreme crossings of the closing line), and the grasp there;
//! * [`pads`] — finite pads: the extreme points within the pad's span, line contacts;
//! * [`obstacles`] — the scene around the object (in `geometry`, shared with the fingers);
//! * [`jaw_search`] — the certified best jaw grasp of a polygon: a branch and bound over
//!   pairs of exterior edges and boxes of contact positions (docs/gripper.md);
//! * `pair_boxes` — those boxes: their segments, the tests that drop a box holding no jaw
//!   grasp (opening, squeeze, friction, blocked), and their bounds;
//! * `best_first` — the branch and bound over those boxes, one loop for both objectives;
//! * [`least_friction`] — `"objective": "min_mu"`: the certified least μ* over the boxes.

mod best_first;
pub mod jaw;
pub mod jaw_search;
pub mod least_friction;
pub mod min_mu;
pub mod pads;
mod pair_boxes;

pub use crate::geometry::obstacles;
pub use jaw::{jaw_grasp, jaw_grasp_among, JawGrasp, JawPose, ParallelJaw};
pub use obstacles::Obstacles;

pub use jaw_search::{synthesize_jaw, synthesize_jaw_cancellable, JawRules, JawSynthesis};
pub use min_mu::{min_mu, min_mu_on_edges};
