//! The certified search: the edge multisets of `fingers` edges, each capped by Q_f of its force
//! directions, then the best-first branch and bound of [`crate::synthesis::queue`] over the
//! boxes of all edge sets at once (docs/synthesis.md, "The search").

use crate::error::{Error, Result};
use crate::geometry::polygon::{Edge, Polygon};
use crate::synthesis::arcs::{multichoose, ArcTree};
use crate::synthesis::edge_sets::EdgeSets;
use crate::synthesis::friction::{Friction, FrictionEdge};
use crate::synthesis::frictionless::Frictionless;
use crate::synthesis::hierarchy::{Leaves, Tiered};
use crate::synthesis::per_set::{room, PerSet};
use crate::synthesis::pieces;
use crate::synthesis::problem::{Grasp, Rules, Stats, Synthesis};
use crate::synthesis::progress::Progress;
use crate::synthesis::queue::{run, BoxSearch, Incumbents, Outcome};
use std::collections::{BinaryHeap, HashMap};
use std::sync::atomic::AtomicBool;
// web_time: std::time on native targets; in the browser (wasm32, where std::time::Instant
// panics) the clock of performance.now(), so the time limit works in the playground too.
use web_time::Instant;

pub use crate::synthesis::queue::MAX_BOXES;

/// Most edges (or `reachable_only` pieces) [`synthesize_by_multisets`] accepts: it keeps
/// every multiset of four edges (C(n + 3, 4), about 4.4 million for 100 edges) in memory.
/// [`synthesize`] has no such limit.
pub const MAX_EDGES: usize = 100;

/// How the edge sets reach the queue.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Front {
    /// The hierarchy of arcs ([`crate::synthesis::hierarchy`]).
    Arcs,
    /// Every multiset listed up front (the search before the hierarchy).
    Multisets,
}

/// An answer with no grasp: quality and bound 0, and the reason.
fn empty(start: Instant, edge_sets: usize, reason: String) -> Synthesis {
    Synthesis {
        quality: 0.0,
        upper_bound: 0.0,
        gap: 0.0,
        certified: true,
        best: None,
        grasps: Vec::new(),
        stats: Stats {
            edge_sets,
            pruned_by_bound: edge_sets,
            seconds: start.elapsed().as_secs_f64(),
            ..Stats::default()
        },
        timed_out: false,
        box_limit_reached: false,
        reason: Some(reason),
        trace: Vec::new(),
    }
}

/// The certified best grasp of `polygon` under `rules` (objective the Ferrari–Canny Q):
/// `rules.fingers` contacts anywhere on the boundary, frictionless (`mu` 0) or with friction.
///
/// Returns the best grasp found, an upper bound no grasp under the rules exceeds, and
/// whether the relative gap is within `rules.tolerance` (docs/synthesis.md). A polygon
/// without a force-closure grasp under the rules is an answer (quality 0, a reason); so are
/// two or three frictionless fingers, which never reach force closure in the plane.
///
/// # Errors
/// [`Error::InvalidInput`] naming the field for invalid rules; [`Error::Solver`] if an
/// inner solve fails on valid input.
///
/// ```
/// use grasp2d::synthesis::{synthesize, Rules};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let two = Rules { fingers: 2, mu: 0.5, ..Rules::default() };
/// let a = synthesize(&square, &two)?;
/// assert!(a.certified && a.quality > 0.0 && a.best.unwrap().contacts.len() == 2);
/// // Three frictionless fingers never reach force closure: an answer with its reason.
/// let a = synthesize(&square, &Rules { fingers: 3, ..Rules::default() })?;
/// assert!(a.quality == 0.0 && a.reason.is_some());
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn synthesize(polygon: &Polygon, rules: &Rules) -> Result<Synthesis> {
    synthesize_cancellable(polygon, rules, &crate::cancel::NEVER)
}

/// [`synthesize`], stopping with [`Error::Interrupted`] once `cancel` is set (polled every
/// 32 nodes of the search, arc nodes and boxes alike; [`crate::cancel`]).
///
/// # Errors
/// As [`synthesize`], and [`Error::Interrupted`].
///
/// ```
/// use grasp2d::synthesis::{synthesize_cancellable, Rules};
/// use std::sync::atomic::AtomicBool;
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let r = synthesize_cancellable(&square, &Rules::default(), &AtomicBool::new(true));
/// assert_eq!(r, Err(grasp2d::Error::Interrupted));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn synthesize_cancellable(
    polygon: &Polygon,
    rules: &Rules,
    cancel: &AtomicBool,
) -> Result<Synthesis> {
    synthesize_observed(polygon, rules, cancel, &crate::synthesis::progress::IGNORED)
}

/// [`synthesize_cancellable`], writing the search's state to `progress` every 32 boxes and
/// at the end (for a progress bar read from another thread: [`Progress::snapshot`]). The
/// record is reset first; an answer found without a search (no room, too few frictionless
/// fingers) writes nothing.
///
/// # Errors
/// As [`synthesize_cancellable`].
///
/// ```
/// use grasp2d::synthesis::{synthesize_observed, Progress, Rules};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let progress = Progress::new();
/// let a = synthesize_observed(&square, &Rules::default(), &grasp2d::cancel::NEVER, &progress)?;
/// assert_eq!(progress.snapshot().unwrap().lower, a.quality);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn synthesize_observed(
    polygon: &Polygon,
    rules: &Rules,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Synthesis> {
    search(polygon, rules, cancel, progress, Front::Arcs)
}

/// [`synthesize`] by the search before the hierarchy of arcs: every multiset of edges
/// listed up front, each capped by its Q_f (at most [`MAX_EDGES`] edges). Kept as the
/// tests' cross-check of the hierarchy (the same per-edge-set search below it).
///
/// # Errors
/// As [`synthesize`], and [`Error::InvalidInput`] for more than [`MAX_EDGES`] edges.
#[doc(hidden)]
pub fn synthesize_by_multisets(polygon: &Polygon, rules: &Rules) -> Result<Synthesis> {
    search(
        polygon,
        rules,
        &crate::cancel::NEVER,
        &crate::synthesis::progress::IGNORED,
        Front::Multisets,
    )
}

fn search(
    polygon: &Polygon,
    rules: &Rules,
    cancel: &AtomicBool,
    progress: &Progress,
    front: Front,
) -> Result<Synthesis> {
    progress.reset();
    rules.validate()?;
    let start = Instant::now();
    if front == Front::Multisets && polygon.len() > MAX_EDGES {
        return Err(Error::invalid(
            "polygon",
            format!(
                "has {} edges; the multiset search accepts at most {MAX_EDGES}",
                polygon.len()
            ),
        ));
    }
    let k = rules.fingers;
    if rules.mu == 0.0 && k < 4 {
        return Ok(empty(
            start,
            0,
            format!(
                "{k} frictionless contacts cannot reach force closure in the plane: their {k} wrenches span at most {k} of the 3 dimensions of wrench space, and positively spanning it takes at least 4 (use fingers 4 or mu > 0)"
            ),
        ));
    }
    let edges: Vec<Edge> = pieces::searched(
        polygon,
        &rules.fingertip,
        &rules.obstacles,
        rules.reachable_only,
        rules.margin,
    );
    let n = edges.len();
    if n == 0
        && rules.reachable_only
        && pieces::searched(polygon, &rules.fingertip, &rules.obstacles, true, 0.0).is_empty()
    {
        let by = if rules.fingertip.radius() > 0.0 {
            format!("a round fingertip of radius {}", rules.fingertip.radius())
        } else {
            "a finger".to_string()
        };
        return Ok(empty(
            start,
            0,
            format!("no contact on the outline is reachable by {by} coming from outside along the normal (reachable_only)"),
        ));
    }
    if n == 0 {
        let what = if rules.reachable_only {
            "reachable part of an edge"
        } else {
            "edge"
        };
        return Ok(empty(
            start,
            0,
            format!(
                "margin {} leaves no room for a contact on any {what} (every one is at most twice as long)",
                rules.margin
            ),
        ));
    }
    if front == Front::Multisets && n > MAX_EDGES {
        return Err(Error::invalid(
            "reachable_only",
            format!(
                "the reachable parts of the edges are {n} pieces; the multiset search accepts at most {MAX_EDGES}"
            ),
        ));
    }
    let all_sets = usize::try_from(multichoose(n as u64, k as u64)).unwrap_or(usize::MAX);
    let scale = 1.0
        + edges.iter().fold(0.0_f64, |m, e| {
            m.max(e.tau_start.abs()).max(e.tau_end.abs())
        });
    let setup = Setup {
        polygon,
        edges: &edges,
        rules,
        front,
        start,
        scale,
        all_sets,
    };
    if rules.mu == 0.0 {
        let dirs: Vec<[f64; 2]> = edges
            .iter()
            .map(|e| [e.alpha.cos(), e.alpha.sin()])
            .collect();
        let search = Frictionless {
            found: Incumbents::new(0),
            dirs,
            edges: edges.clone(),
            sets: Vec::new(),
            lambda: rules.lambda,
            margin: rules.margin,
            skip_dominated: rules.top == 1,
            last: 0.0,
            same_solve: None,
            climb: front == Front::Arcs,
        };
        per_set(search, &setup, cancel, progress)
    } else {
        let center = polygon.center_of_mass();
        let fedges = edges
            .iter()
            .map(|e| FrictionEdge::new(*e, center, rules.mu, room(e, rules.margin)))
            .collect::<Result<Vec<_>>>()?;
        let mut search = Friction::new(fedges, Vec::new(), k, rules.lambda);
        search.skip_dominated = rules.top == 1;
        per_set(search, &setup, cancel, progress)
    }
}

/// What the searches of both kinds are set up from.
struct Setup<'a> {
    polygon: &'a Polygon,
    /// The searched edges (the polygon's, or their reachable pieces).
    edges: &'a [Edge],
    rules: &'a Rules,
    front: Front,
    start: Instant,
    /// 1 + the largest |τ| of the searched edges (the queue's scale of the slack).
    scale: f64,
    /// The number of multisets of `fingers` searched edges.
    all_sets: usize,
}

/// The search of every edge set's boxes by `search`, its edge sets reached by `setup.front`,
/// and the answer.
fn per_set<S: PerSet>(
    mut search: S,
    setup: &Setup,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<Synthesis> {
    let &Setup {
        polygon,
        edges,
        rules,
        start,
        scale,
        ..
    } = setup;
    let (search, outcome, spanning, unbalanced) = match setup.front {
        Front::Multisets => {
            let EdgeSets {
                sets,
                heap,
                unbalanced,
            } = search.multisets(cancel)?;
            let spanning = heap.len() + unbalanced;
            let (slot, found) = search.sets_and_found();
            *found = Incumbents::new(sets.len()).ranked(groups(edges, &sets, rules), rules.top);
            *slot = sets;
            let outcome = run(&mut search, heap, rules, start, scale, cancel, progress)?;
            (search, outcome, spanning, unbalanced)
        }
        Front::Arcs => {
            let grouped = rules.reachable_only && rules.top > 1;
            *search.sets_and_found().1 = Incumbents::new(0).grouped(grouped, rules.top);
            let tree = ArcTree::new(&search.families(), rules.lambda);
            let alphas: Vec<f64> = edges.iter().map(|e| e.alpha).collect();
            let (t, outcome) = by_arcs(
                search,
                (tree, &alphas),
                rules,
                start,
                scale,
                cancel,
                progress,
            )?;
            (t.inner, outcome, t.spanning, t.unbalanced)
        }
    };
    let grasp = |set, tau| {
        search
            .grasp_at(set, tau)
            .map(|g| pieces::on_polygon(polygon, &rules.fingertip, &rules.obstacles, g))
    };
    // The polygon edges of a searched set, padded to four with usize::MAX.
    let key = |set: u32| {
        let s = search.edge_set(set);
        std::array::from_fn(|j| {
            if j < rules.fingers {
                edges[s[j] as usize].index
            } else {
                usize::MAX
            }
        })
    };
    let mut a = answer(
        rules,
        start,
        search.incumbents(),
        (spanning, setup.all_sets),
        outcome,
        grasp,
        key,
    )?;
    a.stats.unbalanced = unbalanced;
    Ok(a)
}

/// The queue from the hierarchy's root node over `tree`, seeded along the edges' inward
/// normals `directions`.
fn by_arcs<S: Leaves>(
    inner: S,
    (tree, directions): (ArcTree, &[f64]),
    rules: &Rules,
    start: Instant,
    scale: f64,
    cancel: &AtomicBool,
    progress: &Progress,
) -> Result<(Tiered<S>, Outcome)> {
    let (mut t, root) = Tiered::new(inner, tree);
    let mut heap = Vec::new();
    if root.ub > 0.0 {
        heap.push(root);
        t.seed(directions, &mut heap)?;
    }
    let mut outcome = run(
        &mut t,
        BinaryHeap::from(heap),
        rules,
        start,
        scale,
        cancel,
        progress,
    )?;
    outcome.opened += t.seeded;
    outcome.boxes += t.seeded;
    // The record's last reading counts the seeds too (boxes and arc nodes, as the queue's).
    progress.record(crate::synthesis::progress::Snapshot {
        boxes: (outcome.boxes + outcome.nodes) as u64,
        lower: t.best(),
        upper: outcome.upper_bound,
        seconds: start.elapsed().as_secs_f64(),
    });
    Ok((t, outcome))
}

/// The group of each searched set: the polygon's edge set it lies on, when pieces of one
/// edge are searched apart (`reachable_only` with `top` > 1); None: each set its own.
fn groups(edges: &[Edge], sets: &[[u32; 4]], rules: &Rules) -> Option<Vec<u32>> {
    if !rules.reachable_only || rules.top == 1 {
        return None;
    }
    let mut ids: HashMap<[usize; 4], u32> = HashMap::new();
    Some(
        sets.iter()
            .map(|s| {
                let key = s.map(|i| edges[i as usize].index);
                let next = ids.len() as u32;
                *ids.entry(key).or_insert(next)
            })
            .collect(),
    )
}

/// The polygon edges of a grasp's contacts, padded to four with `usize::MAX`.
fn padded(edges: &[usize]) -> [usize; 4] {
    std::array::from_fn(|i| edges.get(i).copied().unwrap_or(usize::MAX))
}

/// The answer from the incumbents and the queue's outcome; `(spanning, edge_sets)`: the sets
/// with Q_f > 0 and all sets.
fn answer(
    rules: &Rules,
    start: Instant,
    found: &Incumbents,
    (spanning, edge_sets): (usize, usize),
    outcome: Outcome,
    grasp: impl Fn(u32, [f64; 4]) -> Result<Grasp>,
    key: impl Fn(u32) -> [usize; 4],
) -> Result<Synthesis> {
    let mut stats = Stats {
        edge_sets,
        solved: outcome.opened,
        unexplored: outcome.unexplored,
        boxes: outcome.boxes,
        ..Stats::default()
    };
    stats.nodes = outcome.nodes;
    stats.pruned_by_bound = edge_sets
        .saturating_sub(stats.solved)
        .saturating_sub(stats.unexplored);
    let mut ranked: Vec<(f64, u32, [f64; 4])> = found
        .per_set
        .iter()
        .enumerate()
        .filter_map(|(i, x)| x.filter(|(q, _)| *q > 0.0).map(|(q, t)| (q, i as u32, t)))
        .collect();
    ranked.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    // Distinct edge sets of the polygon: with `reachable_only` two pieces of one edge are
    // two searched sets but one edge set, of which the better grasp is kept.
    let mut grasps: Vec<Grasp> = Vec::new();
    let mut chosen: Vec<([usize; 4], f64)> = Vec::new();
    let mut seen: Vec<Vec<usize>> = Vec::new();
    for &(q, set, tau) in &ranked {
        if grasps.len() == rules.top {
            break;
        }
        let g = grasp(set, tau)?;
        let edges: Vec<usize> = g.contacts.iter().map(|c| c.edge).collect();
        if !seen.contains(&edges) {
            chosen.push((padded(&edges), q));
            seen.push(edges);
            grasps.push(g);
        }
    }
    // Each grasp's own bound: the boxes left of every searched set on its polygon edges.
    let (own, rest) = outcome.group_bounds(&chosen, key);
    let best = found
        .best_at
        .map(|(set, tau)| grasp(set, tau))
        .transpose()?;
    let quality = best.as_ref().map_or(0.0, |g| g.quality);
    let upper_bound = outcome.upper_bound.max(quality);
    let gap = if upper_bound > 0.0 {
        (upper_bound - quality) / upper_bound
    } else {
        0.0
    };
    // A limit during the search on for `certify_top` leaves the best certified; the labels
    // read the boxes left, valid whenever the search stopped.
    let finished = outcome.first_certified;
    for (g, b) in grasps.iter_mut().zip(own) {
        g.upper_bound = b.max(g.quality);
        // Within the tolerance of its own bound and of every edge set left out.
        g.certified = finished && g.quality >= (1.0 - rules.tolerance) * g.upper_bound.max(rest);
    }
    let best = best.map(|mut b| {
        b.certified = finished && b.quality >= (1.0 - rules.tolerance) * upper_bound;
        b.upper_bound = match grasps.first() {
            Some(first) if first.contacts == b.contacts => first.upper_bound,
            _ => upper_bound,
        };
        b
    });
    stats.seconds = start.elapsed().as_secs_f64();
    let fingers = rules.fingers;
    let kind = if rules.mu > 0.0 {
        format!("friction contacts (mu {})", rules.mu)
    } else {
        "frictionless contacts".to_string()
    };
    let reason = if quality > 0.0 {
        None
    } else if spanning == 0 {
        Some(format!("no {fingers} edges with room for a contact have force directions ({kind}) that positively span the plane: no force-closure grasp"))
    } else if upper_bound <= 0.0 {
        Some(format!(
            "no placement of {fingers} {kind} under the margin reaches force closure"
        ))
    } else {
        Some("no force-closure grasp found before the search stopped".to_string())
    };
    Ok(Synthesis {
        quality,
        upper_bound,
        gap,
        certified: outcome.first_certified && gap <= rules.tolerance,
        best,
        grasps,
        stats,
        timed_out: outcome.timed_out,
        box_limit_reached: outcome.box_limit,
        reason,
        trace: outcome.trace,
    })
}
