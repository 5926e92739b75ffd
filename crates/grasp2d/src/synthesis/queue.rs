//! The best-first branch and bound shared by both searches (docs/synthesis.md, "The search"):
//! one priority queue of boxes over all edge sets, keyed by upper bound, with the stopping
//! rule, the time and box limits and the history of the bounds.
//!
//! A search says how to evaluate a box (a lower bound recorded as it goes, an upper bound
//! returned) through the `BoxSearch` trait; the queue decides which box to open and when the
//! gap is closed.

use crate::cancel;
use crate::error::Result;
use crate::synthesis::problem::{Rules, TracePoint};
use crate::synthesis::progress::{Progress, Snapshot};
use crate::tolerances::MIN_BOX;
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};
use std::sync::atomic::AtomicBool;
// web_time: std::time natively, performance.now() in WebAssembly (std's Instant panics there).
use web_time::Instant;

/// Most boxes one search evaluates (each keeps about 90 bytes in the queue): past it the search
/// stops as a time limit would, with its honest bound, `certified` false and `box_limit_reached`.
pub const MAX_BOXES: usize = 5_000_000;

/// Most nodes (boxes, unopened edge sets and arc nodes) the queue holds at once: past it the
/// search stops as at [`MAX_BOXES`], with its honest bound and `box_limit_reached` (about
/// 100 bytes each, so the queue stays below about half a gigabyte).
pub const MAX_QUEUE: usize = 2_500_000;

/// Most points of [`crate::synthesis::Synthesis::trace`]: the bounds are looked at when the
/// incumbent improves and every 64 boxes, a point is kept when the incumbent rose or the bound
/// fell by 0.1 %, and the history is thinned past this.
pub const MAX_TRACE: usize = 2000;

/// One box of one edge set, ordered by its upper bound.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Node {
    pub ub: f64,
    pub set: u32,
    pub lo: [f64; 4],
    pub hi: [f64; 4],
    /// A root box not yet evaluated: `ub` is the edge set's Q_f.
    pub fresh: bool,
    /// How many halvings made this box from its root (saturating).
    pub depth: u16,
    /// The Q of the grasp found in the box (0: none, or not evaluated).
    pub lower: f32,
    /// A node of the hierarchical front stage ([`crate::synthesis::hierarchy`]): a tuple of
    /// arcs, `set` its slot in the search's table, `lo` and `hi` unused; `fresh` is true.
    pub arcs: bool,
}

impl PartialEq for Node {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Node {}
impl PartialOrd for Node {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Node {
    fn cmp(&self, other: &Self) -> Ordering {
        // Among equal bounds: unopened sets first, then the box holding the better grasp,
        // then the larger box (breadth first), so that boxes whose bound stays at their
        // set's cap cannot starve the other boxes and sets of that bound (docs/synthesis.md,
        // "The search", step 2: a sliver).
        tie_key(self.ub)
            .cmp(&tie_key(other.ub))
            .then(self.fresh.cmp(&other.fresh))
            .then(self.lower.total_cmp(&other.lower))
            .then(other.depth.cmp(&self.depth))
            .then(other.set.cmp(&self.set))
    }
}

/// Low mantissa bits the queue's order ignores: bounds within about 2⁻⁴⁰ (relative) of each
/// other are ties. Rounding alone separates a plateau's bounds by a few ulps; ordered by
/// those, the boxes of one plateau were taken depth first in an order set by rounding
/// (docs/synthesis.md, "The search", step 2).
const TIE_BITS: u32 = 12;

/// The order key of a bound (≥ 0): its bits without the lowest [`TIE_BITS`]; monotone.
fn tie_key(ub: f64) -> u64 {
    ub.max(0.0).to_bits() >> TIE_BITS
}

/// The largest bound of `ub`'s key: no bound ordered at or below `ub` exceeds it, so it is
/// the upper bound of everything left when `ub` is popped (at most 2⁻⁴⁰ relative above `ub`).
fn key_ceiling(ub: f64) -> f64 {
    f64::from_bits(ub.max(0.0).to_bits() | ((1u64 << TIE_BITS) - 1))
}

/// What a search supplies to the queue.
pub(crate) trait BoxSearch {
    /// How many torques a box has (the fingers).
    fn dims(&self) -> usize;
    /// The edge indices of an edge set (the first [`BoxSearch::dims`] are used).
    fn edge_set(&self, set: u32) -> [u32; 4];
    /// Evaluate a box: record any grasp found in it, return its upper bound, capped by `cap`.
    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<f64>;
    /// The Q of the grasp the last [`BoxSearch::evaluate`] found in its box (0: none).
    fn last_quality(&self) -> f64;
    /// The boxes evaluated next are the halves of a box halved along torque `dim` whose
    /// evaluation found a grasp of Q `lower` (None: what follows is not such a half). A
    /// search may reuse what the halved box's evaluation found.
    fn halves_of(&mut self, _dim: Option<usize>, _lower: f32) {}
    /// Split the arc node `node` ([`Node::arcs`]): push its children (arc nodes, unopened
    /// edge sets, boxes already evaluated) with their bounds on `out`, and return how many
    /// edge sets it opened and boxes it evaluated. A search without arc nodes never gets one.
    fn expand(&mut self, _node: &Node, _out: &mut Vec<Node>) -> Result<(usize, usize)> {
        Ok((0, 0))
    }
    /// How many edge multisets an unopened node holds (1 for an edge set's root).
    fn held(&self, _node: &Node) -> u64 {
        1
    }
    /// The incumbent's Q (0 when none).
    fn best(&self) -> f64;
    /// The Q a box must beat to be kept ([`Incumbents::threshold`]).
    fn threshold(&self) -> f64;
    /// The best grasps found so far.
    fn incumbents(&self) -> &Incumbents;
}

/// How the queue ended.
pub(crate) struct Outcome {
    pub upper_bound: f64,
    /// A limit stopped the search before the best grasp was certified (or with it certified,
    /// during the search on for the others of `certify_top`: then `first_certified` holds).
    pub timed_out: bool,
    pub box_limit: bool,
    /// The stopping rule for the best grasp was met (the gap closed, or no box left).
    pub first_certified: bool,
    /// Edge sets whose root box was evaluated.
    pub opened: usize,
    /// Edge sets left unopened by a time or box limit.
    pub unexplored: usize,
    pub boxes: usize,
    /// Arc nodes split.
    pub nodes: usize,
    pub trace: Vec<TracePoint>,
    /// The boxes left in the queue, and the largest bound of the boxes too small to split,
    /// per edge set: with the incumbents, each set's own upper bound.
    pub left: BinaryHeap<Node>,
    pub closed: HashMap<u32, f64>,
}

impl Outcome {
    /// The upper bound of each of `groups` on its own (given its incumbent's Q): the largest
    /// bound of its sets' boxes left or too small to split (`key` names a set's
    /// group); and the largest such bound of every other group. A box dropped because its
    /// bound did not beat the threshold is below any listed group's incumbent (the
    /// threshold never exceeds the `top`-th best group's Q).
    pub fn group_bounds<K: Copy + Eq + std::hash::Hash>(
        &self,
        groups: &[(K, f64)],
        key: impl Fn(u32) -> K,
    ) -> (Vec<f64>, f64) {
        // Each group's bound in `bounds`, found by a linear scan for a few groups (`top` is
        // most often 1), by a hash beyond.
        let mut bounds: Vec<f64> = groups.iter().map(|g| g.1).collect();
        let index: Option<HashMap<K, usize>> =
            (groups.len() > 8).then(|| groups.iter().enumerate().map(|(i, g)| (g.0, i)).collect());
        let slot = |k: K| match &index {
            Some(ix) => ix.get(&k).copied(),
            None => groups.iter().position(|g| g.0 == k),
        };
        let mut rest = 0.0_f64;
        let add = |bounds: &mut [f64], rest: &mut f64, set: u32, ub: f64| match slot(key(set)) {
            Some(i) => bounds[i] = bounds[i].max(ub),
            None => *rest = rest.max(ub),
        };
        for (set, c) in &self.closed {
            add(&mut bounds, &mut rest, *set, *c);
        }
        // A box at or below every bound so far changes none of them, whatever its group:
        // skipped without looking its group up (most of the queue is left far below).
        let floor = |bounds: &[f64], rest: f64| bounds.iter().fold(rest, |m, &b| m.min(b));
        let mut below = floor(&bounds, rest);
        for node in self.left.iter() {
            if node.ub <= below {
                continue;
            }
            if node.arcs {
                // An arc node may hold any group's edge sets: it bounds every one of them.
                for b in bounds.iter_mut() {
                    *b = b.max(node.ub);
                }
                rest = rest.max(node.ub);
                below = floor(&bounds, rest);
                continue;
            }
            add(&mut bounds, &mut rest, node.set, node.ub);
            below = floor(&bounds, rest);
        }
        (bounds, rest)
    }
}

/// Two fingers on one edge are interchangeable: only boxes with τ_i ≤ τ_{i+1} on equal
/// edges are searched (the mirror boxes hold the same grasps, permuted).
fn mirrored(set: &[u32; 4], dims: usize, lo: &[f64; 4], hi: &[f64; 4]) -> bool {
    (0..dims - 1).any(|i| set[i] == set[i + 1] && lo[i] > hi[i + 1])
}

/// The trace, kept short: a new point when the incumbent rose or the bound fell by 0.1 %.
struct Trace {
    points: Vec<TracePoint>,
}

impl Trace {
    fn push(&mut self, p: TracePoint) {
        if let Some(last) = self.points.last() {
            if p.lower <= last.lower && p.upper >= last.upper * (1.0 - 1e-3) {
                return;
            }
        }
        if self.points.len() >= MAX_TRACE {
            // Keep every other point (the first kept): the history stays spread over the run.
            let mut i = 0;
            self.points.retain(|_| {
                i += 1;
                i % 2 == 1
            });
        }
        self.points.push(p);
    }
}

/// Run the branch and bound from the unopened roots in `heap` until the gap is within
/// `rules.tolerance`, the time limit, or [`MAX_BOXES`]. `scale` is the torque scale of
/// [`MIN_BOX`]. `stop` is polled every 32 boxes ([`crate::cancel`]), and `progress` written
/// then and at the end.
pub(crate) fn run<S: BoxSearch>(
    search: &mut S,
    mut heap: BinaryHeap<Node>,
    rules: &Rules,
    start: Instant,
    scale: f64,
    stop: &AtomicBool,
    progress: &Progress,
) -> Result<Outcome> {
    let tol = rules.tolerance;
    let dims = search.dims();
    let mut opened = 0usize;
    let mut boxes = 0usize;
    let mut nodes = 0usize;
    let mut children: Vec<Node> = Vec::new();
    let mut closed_ub = 0.0_f64;
    let mut timed_out = false;
    let mut box_limit = false;
    let mut pops = 0usize;
    let mut trace = Trace { points: Vec::new() };
    let mut traced_best = 0.0_f64;
    let mut closed: HashMap<u32, f64> = HashMap::new();
    let all_top = rules.certify_top && rules.top > 1;
    let mut first_certified = false;
    let upper_bound;
    loop {
        let Some(node) = heap.pop() else {
            upper_bound = closed_ub.max(search.best());
            first_certified = true;
            break;
        };
        let best = search.best();
        // Every box left is ordered at or below this one: bounded by its key's ceiling.
        let top = key_ceiling(node.ub);
        let now = top.max(closed_ub).max(best);
        if top * (1.0 - tol) <= best || node.ub <= 0.0 {
            first_certified = true;
            // With `certify_top`, on until the `top`-th best edge set's Q (0 while fewer have
            // a grasp) is within the tolerance of everything left (docs/synthesis.md, "Top k").
            if !all_top || top * (1.0 - tol) <= search.threshold() || node.ub <= 0.0 {
                upper_bound = now;
                heap.push(node);
                break;
            }
        }
        pops += 1;
        if pops % 64 == 1 || best > traced_best {
            traced_best = best;
            trace.push(TracePoint {
                seconds: start.elapsed().as_secs_f64(),
                lower: best,
                upper: now,
            });
        }
        if boxes >= MAX_BOXES || heap.len() >= MAX_QUEUE {
            upper_bound = now;
            heap.push(node);
            box_limit = true;
            break;
        }
        if pops.is_multiple_of(32) {
            cancel::check(stop)?;
            progress.record(Snapshot {
                boxes: (boxes + nodes) as u64,
                lower: best,
                upper: now,
                seconds: start.elapsed().as_secs_f64(),
            });
        }
        if let Some(limit) = rules.time_limit {
            if pops.is_multiple_of(32) && start.elapsed().as_secs_f64() > limit {
                upper_bound = now;
                heap.push(node);
                timed_out = true;
                break;
            }
        }
        // Searching on for `certify_top`: a box of a listed edge set within the tolerance
        // of that set's Q needs no halving (it cannot unsettle the set's label, and once the
        // set leaves the list it is below every listed Q): kept as a closed bound.
        if node.arcs {
            nodes += 1;
            children.clear();
            let (o, b) = search.expand(&node, &mut children)?;
            opened += o;
            boxes += b;
            let threshold = search.threshold();
            heap.extend(children.drain(..).filter(|c| c.ub > threshold));
            continue;
        }
        if first_certified
            && search
                .incumbents()
                .listed_quality(node.set)
                .is_some_and(|q| node.ub * (1.0 - tol) <= q)
        {
            let c = closed.entry(node.set).or_insert(0.0);
            *c = c.max(node.ub);
            closed_ub = closed_ub.max(node.ub);
            continue;
        }
        if node.fresh {
            opened += 1;
            boxes += 1;
            let ub = search.evaluate(node.set, node.lo, node.hi, node.ub)?;
            if ub > search.threshold() {
                heap.push(Node {
                    ub,
                    fresh: false,
                    lower: search.last_quality() as f32,
                    ..node
                });
            }
            continue;
        }
        // Halve the widest torque interval; a box narrower than MIN_BOX keeps its bound.
        let dim = (0..dims).fold(0, |m, i| {
            if node.hi[i] - node.lo[i] > node.hi[m] - node.lo[m] {
                i
            } else {
                m
            }
        });
        if node.hi[dim] - node.lo[dim] <= 2.0 * MIN_BOX * scale {
            closed_ub = closed_ub.max(node.ub);
            let c = closed.entry(node.set).or_insert(0.0);
            *c = c.max(node.ub);
            continue;
        }
        let mid = 0.5 * (node.lo[dim] + node.hi[dim]);
        let set = search.edge_set(node.set);
        search.halves_of(Some(dim), node.lower);
        for (lo_d, hi_d) in [(node.lo[dim], mid), (mid, node.hi[dim])] {
            let mut lo = node.lo;
            let mut hi = node.hi;
            lo[dim] = lo_d;
            hi[dim] = hi_d;
            if mirrored(&set, dims, &lo, &hi) {
                continue;
            }
            boxes += 1;
            let ub = search.evaluate(node.set, lo, hi, node.ub)?;
            if ub > search.threshold() {
                heap.push(Node {
                    ub,
                    set: node.set,
                    lo,
                    hi,
                    fresh: false,
                    depth: node.depth.saturating_add(1),
                    lower: search.last_quality() as f32,
                    arcs: false,
                });
            }
        }
        search.halves_of(None, 0.0);
    }
    let unexplored = if timed_out || box_limit {
        let held = heap
            .iter()
            .filter(|x| x.fresh)
            .fold(0u64, |s, x| s.saturating_add(search.held(x)));
        usize::try_from(held).unwrap_or(usize::MAX)
    } else {
        0
    };
    let upper_bound = upper_bound.max(search.best());
    progress.record(Snapshot {
        boxes: (boxes + nodes) as u64,
        lower: search.best(),
        upper: upper_bound,
        seconds: start.elapsed().as_secs_f64(),
    });
    let mut points = trace.points;
    points.push(TracePoint {
        seconds: start.elapsed().as_secs_f64(),
        lower: search.best(),
        upper: upper_bound,
    });
    Ok(Outcome {
        upper_bound,
        timed_out,
        box_limit,
        first_certified,
        opened,
        unexplored,
        boxes,
        nodes,
        trace: points,
        left: heap,
        closed,
    })
}

/// The best grasp found on each edge set and overall, as torques, and the `top` best
/// groups (edge sets of the polygon: with `reachable_only` several searched sets of pieces
/// make one group) whose k-th Q is the search's threshold (docs/synthesis.md, "Top k").
pub(crate) struct Incumbents {
    /// Best (Q, torques) per edge set.
    pub per_set: Vec<Option<(f64, [f64; 4])>>,
    pub best: f64,
    pub best_at: Option<(u32, [f64; 4])>,
    /// The group of each set (None: each set its own group).
    group: Option<Vec<u32>>,
    /// The group of each key, for sets added one by one ([`Incumbents::push_set`]).
    group_ids: HashMap<[usize; 4], u32>,
    /// How many groups must be certified.
    top: usize,
    /// The best Q of the `top` best groups, best first, with their groups.
    leaders: Vec<(f64, u32)>,
}

impl Incumbents {
    pub fn new(sets: usize) -> Self {
        Incumbents {
            per_set: vec![None; sets],
            best: 0.0,
            best_at: None,
            group: None,
            group_ids: HashMap::new(),
            top: 1,
            leaders: Vec::new(),
        }
    }

    /// Add an edge set (the next index), in the group of the sets of the same `key` when the
    /// sets are grouped ([`Incumbents::grouped`]).
    pub fn push_set(&mut self, key: [usize; 4]) {
        self.per_set.push(None);
        if let Some(g) = &mut self.group {
            let next = self.group_ids.len() as u32;
            g.push(*self.group_ids.entry(key).or_insert(next));
        }
    }

    /// Group the sets added by [`Incumbents::push_set`] by their keys (`grouped`), and
    /// certify the `top` best groups.
    pub fn grouped(mut self, grouped: bool, top: usize) -> Self {
        self.group = grouped.then(Vec::new);
        self.top = top.max(1);
        self
    }

    /// Certify the `top` best groups (`group[set]`, None: each set its own) before stopping.
    pub fn ranked(mut self, group: Option<Vec<u32>>, top: usize) -> Self {
        self.group = group;
        self.top = top.max(1);
        self
    }

    /// The Q a box must beat to be kept: the overall best for `top` 1, else the `top`-th
    /// best group's Q (0 while fewer groups have a grasp), so that a box dropped is below
    /// every listed grasp and each listed edge set's own bound can be read from the boxes
    /// left.
    pub fn threshold(&self) -> f64 {
        if self.top == 1 {
            self.best
        } else if self.leaders.len() < self.top {
            0.0
        } else {
            self.leaders[self.top - 1].0
        }
    }

    /// The Q of `set`'s group when it is one of the `top` best groups (`top` > 1).
    pub fn listed_quality(&self, set: u32) -> Option<f64> {
        let g = self.group.as_ref().map_or(set, |g| g[set as usize]);
        self.leaders.iter().find(|(_, h)| *h == g).map(|l| l.0)
    }

    /// Whether a grasp of Q `q` on `set` would be kept ([`Incumbents::record`]).
    pub fn improves(&self, set: u32, q: f64) -> bool {
        self.per_set[set as usize].is_none_or(|(b, _)| q > b)
    }

    /// Keep `tau` if it beats its edge set's best or the overall best.
    pub fn record(&mut self, set: u32, tau: [f64; 4], q: f64) {
        let slot = &mut self.per_set[set as usize];
        if slot.is_none_or(|(b, _)| q > b) {
            *slot = Some((q, tau));
        }
        if q > self.best {
            self.best = q;
            self.best_at = Some((set, tau));
        }
        if self.top > 1 && q > self.threshold() {
            let g = self.group.as_ref().map_or(set, |g| g[set as usize]);
            match self.leaders.iter_mut().find(|(_, h)| *h == g) {
                Some(entry) if entry.0 >= q => return,
                Some(entry) => entry.0 = q,
                None => self.leaders.push((q, g)),
            }
            self.leaders
                .sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
            self.leaders.truncate(self.top);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tie_keys_are_monotone_and_their_ceiling_bounds_them() {
        let mut x = 1e-300_f64;
        while x < 1e300 {
            for y in [x, x * (1.0 + 1e-15), x * (1.0 + 1e-13), x * 1.001] {
                assert!(tie_key(x) <= tie_key(y));
                if tie_key(y) <= tie_key(x) {
                    assert!(y <= key_ceiling(x));
                }
            }
            assert!(key_ceiling(x) >= x && key_ceiling(x) <= x * (1.0 + 2f64.powi(-39)));
            x *= 3.7;
        }
        assert_eq!(tie_key(0.0), 0);
        assert!(key_ceiling(0.0) < 1e-300);
    }
}
