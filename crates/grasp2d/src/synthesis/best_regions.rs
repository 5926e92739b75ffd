//! Paper 001 over every choice of edges (issue 9, `"objective": "regions"`): the edge multiset
//! whose maximal independent regions ([`crate::regions::solve`]) have the largest minimum
//! length L, pruned by an upper bound on L per edge set (docs/synthesis.md, "Objective:
//! regions").
//!
//! **The bound.** Let ℓ_e be the room of edge e: its length less twice the margin (with
//! `reachable_only`, the longest reachable part less twice the margin). Every region of a
//! contact on e lies in that room, so no region is longer than ℓ_e. A non-redundant grasp is
//! four primitive wrenches; L of a grasp is its shortest region over the contacts it involves.
//! Frictionless, each contact gives one primitive wrench, so a grasp of four fingers involves
//! all four and L ≤ min_e ℓ_e. With friction a contact gives two, so a grasp involves at least
//! two contacts and L ≤ the second largest ℓ_e of the set (for two fingers, the smaller). And
//! when the primitive force directions of the set do not positively span the plane, no four of
//! them do, so the set has no non-redundant grasp (section 4) and L = 0. The search visits the
//! sets by decreasing bound and stops at the first whose bound is below the k-th best L found:
//! every set left has a bound, hence an L, below it.
//!
//! A `time_limit` stops the search between two sets: the answer is the best found so far,
//! with an upper bound on L of max(best L, the next set's bound), which bounds every set not
//! solved (they come by decreasing bound), and `certified` false. The search writes its state
//! ([`crate::synthesis::progress`]: sets solved as `boxes`, best L, that bound, seconds) after
//! every set.

use crate::cancel;
use crate::error::{Error, Result};
use crate::geometry::contact::{edge_primitives, Convention, Primitive};
use crate::geometry::polygon::{Edge, Polygon};
use crate::regions::decomposition::positively_spans;
use crate::regions::reachable::{reachable_tau_ranges, solve_reachable};
use crate::regions::{solve_cancellable, RegionProblem, Regions};
use crate::synthesis::problem;
use crate::synthesis::progress::{Progress, Snapshot};
use std::sync::atomic::AtomicBool;
// web_time: std::time natively, performance.now() in WebAssembly.
use web_time::Instant;

/// Most edges searched: the edge multisets grow as C(n + k − 1, k) (52 360 for 32 edges and
/// four fingers), each a regions problem in the worst case (tens of microseconds; seconds in
/// all when no set is pruned).
pub const MAX_EDGES: usize = 32;

/// Most edge multisets listed (C(35, 4) = 52 360 for [`MAX_EDGES`] and four fingers).
pub const MAX_EDGE_SETS: usize = 100_000;

/// The rules of the search.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionRules {
    /// Fingers, 2–4 (frictionless: only 4 can give force closure).
    pub fingers: usize,
    /// Friction coefficient (0: frictionless); the primitive wrenches are the physical ones
    /// ([`Convention::Exact`]).
    pub mu: f64,
    /// Clearance of every region from its edge's ends (or its reachable part's).
    pub margin: f64,
    /// Contacts only on the parts of the edges a finger along the normal reaches.
    pub reachable_only: bool,
    /// How many edge sets to list, best first.
    pub top: usize,
    /// Stop after this many seconds (finite, > 0; checked between two edge sets, the first
    /// set always solved), with the best found and an honest upper bound on L.
    pub time_limit: Option<f64>,
}

impl RegionRules {
    /// Check every field; errors name it (`fingers`, `mu`, `margin`, `top`, `time_limit`), as
    /// [`crate::synthesis::Rules::validate`] does for the fields they share.
    ///
    /// ```
    /// use grasp2d::synthesis::RegionRules;
    /// assert!(RegionRules::default().validate().is_ok());
    /// assert!(RegionRules { fingers: 5, ..RegionRules::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        problem::check_fingers(self.fingers)?;
        crate::geometry::contact::half_angle(self.mu)?;
        crate::error::non_negative("margin", self.margin)?;
        problem::check_top(self.top)?;
        problem::check_time_limit(self.time_limit)
    }
}

impl Default for RegionRules {
    fn default() -> Self {
        RegionRules {
            fingers: 4,
            mu: 0.0,
            margin: 0.0,
            reachable_only: false,
            top: 1,
            time_limit: None,
        }
    }
}

/// One edge set and its regions.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionChoice {
    /// The edge of each contact (polygon edge indices, ascending, may repeat).
    pub edges: Vec<usize>,
    /// Its regions, as [`crate::regions::solve`] answers for contacts on these edges.
    pub regions: Regions,
    /// With `reachable_only`: the torque range each contact was held to.
    pub reachable_ranges: Option<Vec<[f64; 2]>>,
}

impl RegionChoice {
    /// L of its best grasp (0 when none).
    ///
    /// ```
    /// use grasp2d::synthesis::{best_regions, RegionRules};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let a = best_regions(&square, &RegionRules::default())?;
    /// assert_eq!(a.choices[0].min_length(), a.min_length());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn min_length(&self) -> f64 {
        self.regions.best.as_ref().map_or(0.0, |b| b.min_length)
    }
}

/// Counts of the search.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RegionStats {
    /// Edge multisets of edges with room.
    pub edge_sets: usize,
    /// Dropped before solving: directions not positively spanning the plane.
    pub no_closure: usize,
    /// Never solved: their bound was below the k-th best L.
    pub pruned_by_bound: usize,
    /// Solved (a regions problem each).
    pub solved: usize,
    /// Neither solved nor pruned: left when the time limit stopped the search.
    pub unexplored: usize,
}

/// The answer: the best edge sets by L, best first (at most `top`, only sets with L > 0).
#[derive(Debug, Clone, PartialEq)]
pub struct RegionSynthesis {
    /// The edge sets, best first.
    pub choices: Vec<RegionChoice>,
    /// Why `choices` is empty.
    pub reason: Option<String>,
    /// Counts.
    pub stats: RegionStats,
    /// No edge set under the rules has a larger L: the best L when the search finished,
    /// else also the largest bound of the sets not solved.
    pub upper_bound: f64,
    /// The time limit stopped the search before it was exhaustive.
    pub timed_out: bool,
    /// Seconds the search took.
    pub seconds: f64,
}

impl RegionSynthesis {
    /// L of the best edge set (0 when none).
    ///
    /// ```
    /// use grasp2d::synthesis::{best_regions, RegionRules};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let a = best_regions(&square, &RegionRules::default())?;
    /// assert_eq!(a.choices[0].min_length(), a.min_length());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn min_length(&self) -> f64 {
        self.choices.first().map_or(0.0, RegionChoice::min_length)
    }

    /// The answer is the exhaustive one (the search was not stopped by the time limit).
    ///
    /// ```
    /// use grasp2d::synthesis::{best_regions, RegionRules};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let a = best_regions(&square, &RegionRules::default())?;
    /// assert!(a.certified() && a.gap() <= 1e-12);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn certified(&self) -> bool {
        !self.timed_out
    }

    /// (upper_bound − L) / upper_bound, 0 when the bound is 0.
    ///
    /// ```
    /// use grasp2d::synthesis::{best_regions, RegionRules};
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let a = best_regions(&square, &RegionRules::default())?;
    /// assert!(a.gap() >= 0.0 && a.upper_bound >= a.min_length());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn gap(&self) -> f64 {
        if self.upper_bound > 0.0 {
            (self.upper_bound - self.min_length()) / self.upper_bound
        } else {
            0.0
        }
    }
}

/// Every multiset of `k` of `0..n` (ascending), in lexicographic order.
fn multisets(n: usize, k: usize, out: &mut Vec<Vec<usize>>, cur: &mut Vec<usize>, from: usize) {
    if cur.len() == k {
        out.push(cur.clone());
        return;
    }
    for e in from..n {
        cur.push(e);
        multisets(n, k, out, cur, e);
        cur.pop();
    }
}

/// The largest room of each reachable part of `edge` (its τ range less twice the margin).
fn room(poly: &Polygon, edge: &Edge, rules: &RegionRules) -> f64 {
    let ranges = if rules.reachable_only {
        reachable_tau_ranges(poly, edge)
    } else {
        vec![edge.tau_range()]
    };
    ranges
        .iter()
        .map(|r| r[1] - r[0] - 2.0 * rules.margin)
        .fold(0.0, f64::max)
}

/// The regions of contacts on `edges` (with their edge data `e`).
fn solve_set(
    poly: &Polygon,
    e: &[Edge],
    rules: &RegionRules,
    cancel: &AtomicBool,
) -> Result<(Regions, Option<Vec<[f64; 2]>>)> {
    let mut prims: Vec<Primitive> = Vec::new();
    for (c, edge) in e.iter().enumerate() {
        prims.extend(edge_primitives(
            c,
            edge,
            poly.center_of_mass(),
            rules.mu,
            Convention::Exact,
        )?);
    }
    if rules.reachable_only {
        let (r, ranges) = solve_reachable(poly, e, prims, rules.margin, cancel)?;
        return Ok((r, Some(ranges)));
    }
    let ranges = e.iter().map(Edge::tau_range).collect();
    let problem = RegionProblem::new(ranges, prims)?.with_margin(rules.margin)?;
    Ok((solve_cancellable(&problem, cancel)?, None))
}

/// The edge sets of `poly` with the longest independent regions under `rules` (module docs).
///
/// ```
/// use grasp2d::synthesis::{best_regions, RegionRules};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let a = best_regions(&square, &RegionRules::default())?;
/// // One finger per side: the regions are at most the sides' length.
/// let l = a.choices[0].regions.best.as_ref().unwrap().min_length;
/// assert!(l > 0.0 && l <= 1.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn best_regions(poly: &Polygon, rules: &RegionRules) -> Result<RegionSynthesis> {
    best_regions_cancellable(poly, rules, &cancel::NEVER)
}

/// [`best_regions`], stopping with [`crate::Error::Interrupted`] once `cancel` is set (polled
/// before each edge set is solved and inside each solve).
///
/// ```
/// use grasp2d::synthesis::{best_regions_cancellable, RegionRules};
/// use std::sync::atomic::AtomicBool;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let r = best_regions_cancellable(&square, &RegionRules::default(), &AtomicBool::new(true));
/// assert_eq!(r, Err(grasp2d::Error::Interrupted));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn best_regions_cancellable(
    poly: &Polygon,
    rules: &RegionRules,
    cancel: &AtomicBool,
) -> Result<RegionSynthesis> {
    best_regions_observed(poly, rules, cancel, &crate::synthesis::progress::IGNORED)
}

/// [`best_regions_cancellable`], writing the search's state to `progress` after every edge set
/// solved (`boxes`: the sets solved; `lower`: the best L; `upper`: the bound on L). The record
/// is reset first; an answer found without a search writes nothing.
///
/// ```
/// use grasp2d::synthesis::{best_regions_observed, Progress, RegionRules};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let progress = Progress::new();
/// let a = best_regions_observed(&square, &RegionRules::default(), &grasp2d::cancel::NEVER, &progress)?;
/// assert_eq!(progress.snapshot().unwrap().lower, a.min_length());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn best_regions_observed(
    poly: &Polygon,
    rules: &RegionRules,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<RegionSynthesis> {
    progress.reset();
    let start = Instant::now();
    rules.validate()?;
    let none = |reason: String, stats: RegionStats| RegionSynthesis {
        choices: Vec::new(),
        reason: Some(reason),
        stats,
        upper_bound: 0.0,
        timed_out: false,
        seconds: start.elapsed().as_secs_f64(),
    };
    if rules.mu == 0.0 && rules.fingers < 4 {
        return Ok(none(
            format!(
                "{} frictionless fingers cannot give force closure: their wrenches span at most \
                 {} dimensions of the 3 of wrench space, and positively spanning it needs 4",
                rules.fingers, rules.fingers
            ),
            RegionStats::default(),
        ));
    }
    let edges = poly.edges();
    let usable: Vec<(usize, f64)> = edges
        .iter()
        .map(|e| (e.index, room(poly, e, rules)))
        .filter(|&(_, r)| r > 0.0)
        .collect();
    if usable.len() > MAX_EDGES {
        return Err(Error::invalid(
            "polygon",
            format!(
                "has {} edges with room for a region, above the {MAX_EDGES} the regions \
                 objective searches",
                usable.len()
            ),
        ));
    }
    if usable.is_empty() {
        return Ok(none(
            format!(
                "no edge has room for a region {} from its ends",
                rules.margin
            ),
            RegionStats::default(),
        ));
    }
    let mut sets = Vec::new();
    multisets(usable.len(), rules.fingers, &mut sets, &mut Vec::new(), 0);
    if sets.len() > MAX_EDGE_SETS {
        return Err(Error::invalid(
            "polygon",
            format!(
                "gives {} edge sets, above the limit of {MAX_EDGE_SETS}",
                sets.len()
            ),
        ));
    }
    let mut stats = RegionStats {
        edge_sets: sets.len(),
        ..RegionStats::default()
    };
    let phi = rules.mu.atan();
    // (bound, set) for the sets whose directions positively span the plane.
    let mut queue: Vec<(f64, Vec<usize>)> = Vec::with_capacity(sets.len());
    for set in sets {
        let thetas: Vec<f64> = set
            .iter()
            .flat_map(|&i| {
                let a = edges[usable[i].0].alpha;
                if rules.mu == 0.0 {
                    vec![a]
                } else {
                    vec![a - phi, a + phi]
                }
            })
            .collect();
        if !positively_spans(&thetas) {
            stats.no_closure += 1;
            continue;
        }
        let mut rooms: Vec<f64> = set.iter().map(|&i| usable[i].1).collect();
        rooms.sort_by(|a, b| b.total_cmp(a));
        let bound = if rules.mu == 0.0 {
            rooms[rooms.len() - 1]
        } else {
            rooms[1.min(rooms.len() - 1)]
        };
        queue.push((bound, set.iter().map(|&i| usable[i].0).collect()));
    }
    // By bound descending, ties in lexicographic order of the edges.
    queue.sort_by(|a, b| b.0.total_cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
    let mut best: Vec<RegionChoice> = Vec::new();
    let best_l = |best: &[RegionChoice]| best.first().map_or(0.0, RegionChoice::min_length);
    // The bound on L of every set not solved yet: the next one's (they come by bound).
    let mut left_bound = 0.0_f64;
    let mut timed_out = false;
    for (i, (bound, set)) in queue.iter().enumerate() {
        if best.len() == rules.top && *bound < best[rules.top - 1].min_length() {
            stats.pruned_by_bound += queue.len() - i;
            break;
        }
        if i > 0
            && rules
                .time_limit
                .is_some_and(|t| start.elapsed().as_secs_f64() > t)
        {
            stats.unexplored = queue.len() - i;
            left_bound = *bound;
            timed_out = true;
            break;
        }
        cancel::check(cancel)?;
        let e: Vec<Edge> = set.iter().map(|&k| edges[k]).collect();
        let (regions, reachable_ranges) = solve_set(poly, &e, rules, cancel)?;
        stats.solved += 1;
        let choice = RegionChoice {
            edges: set.clone(),
            regions,
            reachable_ranges,
        };
        let l = choice.min_length();
        if l <= 0.0 {
            continue;
        }
        // Insert by L descending, ties by edges (lexicographic), keep `top`.
        let at = best
            .iter()
            .position(|c| {
                let m = c.min_length();
                l > m || (l == m && choice.edges < c.edges)
            })
            .unwrap_or(best.len());
        if at < rules.top {
            best.insert(at, choice);
            best.truncate(rules.top);
        }
        let next = queue.get(i + 1).map_or(0.0, |q| q.0);
        progress.record(Snapshot {
            boxes: stats.solved as u64,
            lower: best_l(&best),
            upper: best_l(&best).max(next),
            seconds: start.elapsed().as_secs_f64(),
        });
    }
    let upper_bound = best_l(&best).max(left_bound);
    progress.record(Snapshot {
        boxes: stats.solved as u64,
        lower: best_l(&best),
        upper: upper_bound,
        seconds: start.elapsed().as_secs_f64(),
    });
    let reason = if best.is_empty() && timed_out {
        Some(format!(
            "the time limit stopped the search after {} of {} edge sets, none with a \
             force-closure grasp",
            stats.solved, stats.edge_sets
        ))
    } else if best.is_empty() {
        Some(format!(
            "none of the {} edge sets of {} edges with room gives a force-closure grasp{}",
            stats.edge_sets,
            usable.len(),
            if stats.no_closure == stats.edge_sets {
                " (no set's force directions positively span the plane)"
            } else {
                ""
            }
        ))
    } else {
        None
    };
    Ok(RegionSynthesis {
        choices: best,
        reason,
        stats,
        upper_bound,
        timed_out,
        seconds: start.elapsed().as_secs_f64(),
    })
}
