//! The best-first branch and bound over the pair boxes ([`crate::gripper::pair_boxes`]), one
//! loop for both objectives of a two-contact search: the best Q of a jaw grasp
//! ([`crate::gripper::jaw_search`], a bound from above) and the least friction μ*
//! ([`crate::gripper::least_friction`], a bound from below).
//!
//! Every pair of edges starts as one box [0, 1]²; the box of the most promising bound is
//! opened: the grasp at its centre is tried, then it is halved along its longer side (in
//! length units) until narrower than [`Ctx::min_width`]. A box is dropped when it holds no
//! grasp, or none better than the incumbent; set aside (its bound kept for the answer's) when
//! the incumbent is within the tolerance of its bound. The search stops when the best box
//! left is set aside, at the time or box limit, or when cancelled.

use crate::error::Result;
use crate::gripper::pair_boxes::Ctx;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// A box: the parameter interval on each of the pair's two edges.
pub(crate) type PairBox = [[f64; 2]; 2];

/// What a search over pair boxes optimises.
pub(crate) trait Objective {
    /// Larger is better (a maximisation, bounds from above); false: a minimisation.
    const MAXIMISE: bool;
    /// The bound on the objective over box `t` of `pair`, no looser than its parent's bound
    /// `parent` (None at the roots); None when the box holds no grasp.
    fn bound(&self, pair: (usize, usize), t: PairBox, parent: Option<f64>) -> Result<Option<f64>>;
    /// Try the grasp at the centre of box `t` of `pair`, kept if it beats the incumbent.
    fn try_centre(&mut self, pair: (usize, usize), t: PairBox) -> Result<()>;
    /// A box of bound `b` may hold a grasp better than the incumbent.
    fn may_improve(&self, b: f64) -> bool;
    /// The incumbent is within the tolerance of bound `b`: nothing left to gain there.
    fn settled(&self, b: f64) -> bool;
}

/// The limits of a search.
pub(crate) struct Limits {
    pub start: Instant,
    pub time_limit: Option<f64>,
    pub max_boxes: usize,
}

/// What the loop did, beside the incumbent the objective holds.
pub(crate) struct Outcome {
    /// The best bound of the boxes set aside or left (in the objective's sense): the answer's
    /// bound on what the search did not find; None when no box was.
    pub kept: Option<f64>,
    /// Boxes evaluated.
    pub boxes: usize,
    /// Boxes that held no grasp.
    pub infeasible: usize,
    /// The time or box limit stopped the search.
    pub stopped: bool,
}

struct Item {
    /// The bound, oriented so that larger is more promising.
    key: f64,
    pair: usize,
    t: PairBox,
}

impl PartialEq for Item {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        self.key.total_cmp(&o.key)
    }
}

/// `b` oriented so that larger is more promising, and back.
fn oriented<O: Objective>(b: f64) -> f64 {
    if O::MAXIMISE {
        b
    } else {
        -b
    }
}

/// The queue, the best bound set aside (oriented) and the counts.
struct State {
    heap: BinaryHeap<Item>,
    kept: f64,
    out: Outcome,
}

impl State {
    fn keep(&mut self, key: f64) {
        self.kept = self.kept.max(key);
    }

    /// Box `t` of pair `k` evaluated: queued, set aside or dropped.
    fn consider<O: Objective>(
        &mut self,
        objective: &O,
        pairs: &[(usize, usize)],
        k: usize,
        t: PairBox,
        parent: Option<f64>,
    ) -> Result<()> {
        self.out.boxes += 1;
        match objective.bound(pairs[k], t, parent)? {
            None => self.out.infeasible += 1,
            Some(b) if !objective.may_improve(b) => {}
            Some(b) if objective.settled(b) => self.keep(oriented::<O>(b)),
            Some(b) => self.heap.push(Item {
                key: oriented::<O>(b),
                pair: k,
                t,
            }),
        }
        Ok(())
    }
}

/// The search of `objective` over the boxes of `pairs` (module docs).
pub(crate) fn best_first<O: Objective>(
    objective: &mut O,
    ctx: &Ctx,
    pairs: &[(usize, usize)],
    limits: &Limits,
    cancel: &AtomicBool,
) -> Result<Outcome> {
    let mut s = State {
        heap: BinaryHeap::new(),
        kept: f64::NEG_INFINITY,
        out: Outcome {
            kept: None,
            boxes: 0,
            infeasible: 0,
            stopped: false,
        },
    };
    for k in 0..pairs.len() {
        if k % 4096 == 4095 {
            crate::cancel::check(cancel)?;
        }
        s.consider(objective, pairs, k, [[0.0, 1.0]; 2], None)?;
    }
    let min_width = ctx.min_width();
    let mut popped = 0usize;
    while let Some(item) = s.heap.pop() {
        let bound = oriented::<O>(item.key);
        if objective.settled(bound) {
            s.keep(item.key);
            break;
        }
        let late = limits
            .time_limit
            .is_some_and(|l| limits.start.elapsed().as_secs_f64() > l);
        if late || s.out.boxes >= limits.max_boxes {
            s.out.stopped = true;
            s.keep(item.key);
            break;
        }
        popped += 1;
        if popped.is_multiple_of(256) {
            crate::cancel::check(cancel)?;
        }
        let pair = pairs[item.pair];
        objective.try_centre(pair, item.t)?;
        let (k, len) = ctx.split_axis(pair, item.t);
        if len < min_width {
            s.keep(item.key);
            continue;
        }
        let mid = 0.5 * (item.t[k][0] + item.t[k][1]);
        for half in [[item.t[k][0], mid], [mid, item.t[k][1]]] {
            let mut t = item.t;
            t[k] = half;
            s.consider(objective, pairs, item.pair, t, Some(bound))?;
        }
    }
    if let Some(top) = s.heap.peek() {
        let key = top.key;
        s.keep(key);
    }
    let mut out = s.out;
    out.kept = (s.kept > f64::NEG_INFINITY).then(|| oriented::<O>(s.kept));
    Ok(out)
}
