//! The certified search: edge multisets pruned by Q_f, then a best-first branch and bound
//! over the torque boxes of all edge sets at once, with the analytic fourth finger as the
//! inner solve (docs/synthesis.md, "The search").

use crate::error::{Error, Result};
use crate::fourth_finger::{solve, Finger, Problem};
use crate::geometry::polygon::{Edge, Polygon};
use crate::geometry::wrench::{wrench, Wrench};
use crate::metrics::quality::tetrahedron_quality;
use crate::synthesis::bound::{face_normals, q_f_cap, TorqueBox};
use crate::synthesis::problem::{Contact, Grasp, Rules, Stats, Synthesis};
use crate::tolerances::MIN_BOX;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
// web_time: std::time on native targets; in the browser (wasm32, where std::time::Instant
// panics) the clock of performance.now(), so the time limit works in the playground too.
use web_time::Instant;

/// One box of one edge set, ordered by its upper bound.
#[derive(Debug, Clone, Copy)]
struct Node {
    ub: f64,
    set: u32,
    lo: [f64; 4],
    hi: [f64; 4],
    /// A root box not yet evaluated: `ub` is the edge set's Q_f.
    fresh: bool,
    /// The torque to halve next.
    dim: u8,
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
        // Fresh roots after evaluated boxes of the same bound: opening an edge set costs more.
        self.ub
            .total_cmp(&other.ub)
            .then(other.fresh.cmp(&self.fresh))
            .then(other.set.cmp(&self.set))
    }
}

/// The usable edges and the search's state.
struct Search<'a> {
    edges: Vec<Edge>,
    /// Edge indices (into `edges`) of each multiset, non-decreasing.
    sets: Vec<[u32; 4]>,
    rules: &'a Rules,
    /// Best (Q, torques) per edge set.
    per_set: Vec<Option<(f64, [f64; 4])>>,
    best: f64,
    best_at: Option<(u32, [f64; 4])>,
    boxes: usize,
}

/// The contact-torque interval of an edge with the margin applied.
fn room(e: &Edge, margin: f64) -> [f64; 2] {
    let [lo, hi] = e.tau_range();
    [lo + margin, hi - margin]
}

impl Search<'_> {
    fn forces(&self, set: u32) -> [[f64; 2]; 4] {
        self.sets[set as usize].map(|e| {
            let a = self.edges[e as usize].alpha;
            [a.cos(), a.sin()]
        })
    }

    fn wrenches(&self, set: u32, tau: &[f64; 4]) -> [Wrench; 4] {
        let s = self.sets[set as usize];
        std::array::from_fn(|i| wrench(self.edges[s[i] as usize].alpha, tau[i], self.rules.lambda))
    }

    fn record(&mut self, set: u32, tau: [f64; 4], q: f64) {
        let slot = &mut self.per_set[set as usize];
        if slot.is_none_or(|(b, _)| q > b) {
            *slot = Some((q, tau));
        }
        if q > self.best {
            self.best = q;
            self.best_at = Some((set, tau));
        }
    }

    /// Evaluate a box: the fourth-finger solve at the centre of the first three torques (the
    /// lower bound), then the support bound with the normals at the centre and at that grasp.
    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<(f64, u8)> {
        self.boxes += 1;
        let s = self.sets[set as usize];
        let centre: [f64; 4] = std::array::from_fn(|i| 0.5 * (lo[i] + hi[i]));
        let half: [f64; 4] = std::array::from_fn(|i| 0.5 * (hi[i] - lo[i]));
        let e4 = &self.edges[s[3] as usize];
        let problem = Problem {
            fingers: std::array::from_fn(|i| Finger {
                alpha: self.edges[s[i] as usize].alpha,
                tau: centre[i],
            }),
            alpha4: e4.alpha,
            tau_range: e4.tau_range(),
            lambda: self.rules.lambda,
            margin: self.rules.margin,
        };
        let mut normals: Vec<Wrench> = Vec::with_capacity(8);
        face_normals(&self.wrenches(set, &centre), &mut normals);
        let solution = solve(&problem)?;
        if let Some(t4) = solution.tau_opt {
            let tau = [centre[0], centre[1], centre[2], t4];
            let w = self.wrenches(set, &tau);
            let q = tetrahedron_quality(&w);
            self.record(set, tau, q);
            face_normals(&w, &mut normals);
        }
        let tbox = TorqueBox {
            forces: self.forces(set),
            centre,
            half,
            lambda: self.rules.lambda,
        };
        Ok((tbox.bound(&normals, cap), tbox.split_dimension() as u8))
    }

    fn grasp(&self, set: u32, tau: [f64; 4]) -> Grasp {
        let s = self.sets[set as usize];
        let contacts = std::array::from_fn(|i| {
            let e = &self.edges[s[i] as usize];
            let t = e.t_at_tau(tau[i]).clamp(0.0, 1.0);
            Contact {
                edge: e.index,
                t,
                tau: tau[i],
                point: e.point_at(t),
            }
        });
        let wrenches = self.wrenches(set, &tau);
        Grasp {
            quality: tetrahedron_quality(&wrenches),
            contacts,
            wrenches,
        }
    }
}

/// Two fingers on one edge are interchangeable: only boxes with τ_i ≤ τ_{i+1} on equal
/// edges are searched (the mirror boxes hold the same grasps, permuted).
fn mirrored(set: &[u32; 4], lo: &[f64; 4], hi: &[f64; 4]) -> bool {
    (0..3).any(|i| set[i] == set[i + 1] && lo[i] > hi[i + 1])
}

/// Most edges [`synthesize`] accepts: it keeps every multiset of four edges (C(n + 3, 4), about
/// 4.4 million for 100 edges) in memory.
pub const MAX_EDGES: usize = 100;

/// Most boxes one search evaluates (each keeps about 90 bytes in the queue): past it the search
/// stops as a time limit would, with its honest bound, `certified` false and `box_limit_reached`.
pub const MAX_BOXES: usize = 5_000_000;

/// The certified best four-finger frictionless grasp of `polygon` (objective Q).
///
/// Returns the best grasp found, an upper bound no grasp under the rules exceeds, and
/// whether the relative gap is within `rules.tolerance` (docs/synthesis.md). A polygon
/// without a force-closure grasp under the rules is an answer (quality 0, a reason).
///
/// # Errors
/// [`Error::InvalidInput`] naming the field for invalid rules; [`Error::Solver`] if the
/// inner solve fails on valid input.
pub fn synthesize(polygon: &Polygon, rules: &Rules) -> Result<Synthesis> {
    rules.validate()?;
    let start = Instant::now();
    let edges: Vec<Edge> = polygon
        .edges()
        .into_iter()
        .filter(|e| 2.0 * rules.margin < e.length)
        .collect();
    let n = edges.len();
    if polygon.len() > MAX_EDGES {
        return Err(Error::invalid(
            "polygon",
            format!(
                "has {} edges; synthesis searches every multiset of four edges and accepts at most {MAX_EDGES}",
                polygon.len()
            ),
        ));
    }
    let mut stats = Stats::default();
    let empty = |stats: Stats, reason: String| Synthesis {
        quality: 0.0,
        upper_bound: 0.0,
        gap: 0.0,
        certified: true,
        best: None,
        grasps: Vec::new(),
        stats,
        timed_out: false,
        box_limit_reached: false,
        reason: Some(reason),
    };
    if n == 0 {
        stats.seconds = start.elapsed().as_secs_f64();
        return Ok(empty(
            stats,
            format!(
                "margin {} leaves no room for a contact on any edge (every edge is at most twice as long)",
                rules.margin
            ),
        ));
    }
    let mut sets = Vec::new();
    let mut heap = BinaryHeap::new();
    let mut spanning = 0usize;
    for a in 0..n {
        for b in a..n {
            for c in b..n {
                for d in c..n {
                    let s = [a, b, c, d].map(|i| i as u32);
                    let alphas = s.map(|i| edges[i as usize].alpha);
                    let qf = q_f_cap(&alphas);
                    if qf > 0.0 {
                        let set = u32::try_from(sets.len())
                            .map_err(|_| Error::invalid("polygon", "too many edges to search"))?;
                        let lo = s.map(|i| room(&edges[i as usize], rules.margin)[0]);
                        let hi = s.map(|i| room(&edges[i as usize], rules.margin)[1]);
                        heap.push(Node {
                            ub: qf,
                            set,
                            lo,
                            hi,
                            fresh: true,
                            dim: 0,
                        });
                        spanning += 1;
                    }
                    sets.push(s);
                }
            }
        }
    }
    stats.edge_sets = sets.len();
    let scale = 1.0
        + edges.iter().fold(0.0_f64, |m, e| {
            m.max(e.tau_start.abs()).max(e.tau_end.abs())
        });
    let mut search = Search {
        per_set: vec![None; sets.len()],
        edges,
        sets,
        rules,
        best: 0.0,
        best_at: None,
        boxes: 0,
    };
    let tol = rules.tolerance;
    let mut opened = vec![false; search.sets.len()];
    let mut closed_ub = 0.0_f64;
    let mut timed_out = false;
    let mut box_limit = false;
    let mut pops = 0usize;
    let upper_bound;
    loop {
        let Some(node) = heap.pop() else {
            upper_bound = closed_ub.max(search.best);
            break;
        };
        if node.ub * (1.0 - tol) <= search.best || node.ub <= 0.0 {
            upper_bound = node.ub.max(closed_ub).max(search.best);
            heap.push(node);
            break;
        }
        pops += 1;
        if search.boxes >= MAX_BOXES {
            upper_bound = node.ub.max(closed_ub).max(search.best);
            heap.push(node);
            box_limit = true;
            break;
        }
        if let Some(limit) = rules.time_limit {
            if pops % 32 == 0 && start.elapsed().as_secs_f64() > limit {
                upper_bound = node.ub.max(closed_ub).max(search.best);
                heap.push(node);
                timed_out = true;
                break;
            }
        }
        if node.fresh {
            opened[node.set as usize] = true;
            let (ub, dim) = search.evaluate(node.set, node.lo, node.hi, node.ub)?;
            if ub > search.best {
                heap.push(Node {
                    ub,
                    fresh: false,
                    dim,
                    ..node
                });
            }
            continue;
        }
        // Halve the torque the bound points at (the widest when it is already tiny).
        let width = (0..4).fold(0.0_f64, |m, i| m.max(node.hi[i] - node.lo[i]));
        let mut dim = node.dim as usize;
        if node.hi[dim] - node.lo[dim] <= 2.0 * MIN_BOX * scale {
            dim = (0..4).fold(0, |m, i| {
                if node.hi[i] - node.lo[i] > node.hi[m] - node.lo[m] {
                    i
                } else {
                    m
                }
            });
        }
        if width <= 2.0 * MIN_BOX * scale {
            closed_ub = closed_ub.max(node.ub);
            continue;
        }
        let mid = 0.5 * (node.lo[dim] + node.hi[dim]);
        let set = search.sets[node.set as usize];
        for (lo_d, hi_d) in [(node.lo[dim], mid), (mid, node.hi[dim])] {
            let mut lo = node.lo;
            let mut hi = node.hi;
            lo[dim] = lo_d;
            hi[dim] = hi_d;
            if mirrored(&set, &lo, &hi) {
                continue;
            }
            let (ub, dim) = search.evaluate(node.set, lo, hi, node.ub)?;
            if ub > search.best {
                heap.push(Node {
                    ub,
                    set: node.set,
                    lo,
                    hi,
                    fresh: false,
                    dim,
                });
            }
        }
    }
    stats.solved = opened.iter().filter(|&&o| o).count();
    if timed_out || box_limit {
        stats.unexplored = heap.iter().filter(|x| x.fresh).count();
    }
    stats.pruned_by_bound = stats.edge_sets - stats.solved - stats.unexplored;
    stats.boxes = search.boxes;
    let mut ranked: Vec<(f64, u32, [f64; 4])> = search
        .per_set
        .iter()
        .enumerate()
        .filter_map(|(i, x)| x.filter(|(q, _)| *q > 0.0).map(|(q, t)| (q, i as u32, t)))
        .collect();
    ranked.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    let grasps: Vec<Grasp> = ranked
        .iter()
        .take(rules.top)
        .map(|&(_, set, tau)| search.grasp(set, tau))
        .collect();
    let best = search.best_at.map(|(set, tau)| search.grasp(set, tau));
    let quality = best.as_ref().map_or(0.0, |g| g.quality);
    let upper_bound = upper_bound.max(quality);
    let gap = if upper_bound > 0.0 {
        (upper_bound - quality) / upper_bound
    } else {
        0.0
    };
    stats.seconds = start.elapsed().as_secs_f64();
    let reason = if quality > 0.0 {
        None
    } else if spanning == 0 {
        Some("no four edges with room for a contact have inward normals that positively span the plane: no force-closure grasp".to_string())
    } else if upper_bound <= 0.0 {
        Some(
            "no placement of four frictionless contacts under the margin reaches force closure"
                .to_string(),
        )
    } else {
        Some("no force-closure grasp found before the search stopped".to_string())
    };
    Ok(Synthesis {
        quality,
        upper_bound,
        gap,
        certified: !timed_out && !box_limit && gap <= tol,
        best,
        grasps,
        stats,
        timed_out,
        box_limit_reached: box_limit,
        reason,
    })
}
