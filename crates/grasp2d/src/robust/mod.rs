//! Robust grasps (issue 23, `docs/robust.md`): the certified worst-case quality of a polygon
//! grasp when each contact may land anywhere within an arc length of its nominal point and the
//! friction anywhere in an interval, the tolerance radius of a grasp and of each finger, and
//! sampled estimates under a stated distribution.
//!
//! * [`arc`] — the uncertainty set of one contact: pieces of edges along its ring;
//! * [`grasp`] — the grasp and its Q, built exactly as `check` builds them;
//! * [`bound`] — the exact corner bound over pieces and the Lipschitz bound in friction;
//! * [`worst`] — the branch and bound: quality_lower (proved) and quality_upper (found);
//! * [`pose`] — object pose uncertainty after Dex-Net (approach lines kept): the model, sampled;
//! * [`sweep`] — where a contact can be over a box of poses: pieces of edges (an enclosure);
//! * [`pose_worst`] — the certified worst case over poses, for fingers and for parallel jaws;
//! * [`radius`] — the tolerance radius: the largest δ keeping force closure or a Q floor;
//! * [`sampling`] — Monte Carlo under a stated distribution, with exact confidence intervals;
//! * [`mod@synthesis`] — robust synthesis: the grasp of largest certified worst-case Q.

pub mod arc;
pub mod bound;
pub mod grasp;
pub mod pose;
pub mod pose_worst;
pub mod radius;
pub mod sampling;
pub mod sweep;
pub mod synthesis;
pub mod worst;
