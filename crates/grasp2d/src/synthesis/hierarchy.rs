//! The hierarchical front stage (docs/synthesis.md, "The search over arcs"): instead of
//! listing every multiset of edges, the best-first queue starts from one node, every finger
//! on the whole boundary, and splits nodes — multisets of arcs of [`crate::synthesis::arcs`]
//! — until their arcs are single edges. A node is bounded over every grasp with one contact
//! per arc ([`ArcTree::bound`]), so most of a long outline is dropped as whole arcs; a node
//! of single edges is an edge set, handed to the per-edge-set search unchanged (its Q_f, the
//! torque balance, then the boxes), in the same queue.
//!
//! Fingers are interchangeable: a node keeps its arcs in order, and splitting an arc held by
//! m fingers into halves L, R gives the m + 1 children L^j R^(m−j), so every edge multiset
//! lies under exactly one node. Each node kept also opens its representative edge set (the
//! middle edge of each arc) at once: good incumbents early.

use crate::error::Result;
use crate::geometry::wrench::Wrench;
use crate::synthesis::arcs::ArcTree;
use crate::synthesis::queue::{BoxSearch, Incumbents, Node};
use std::collections::HashSet;

/// What a search does with an edge set the hierarchy reaches.
pub(crate) enum Leaf {
    /// Its force directions do not positively span the plane (Q_f = 0).
    NoSpan,
    /// The torque balance rules force closure out over its whole box.
    Unbalanced,
    /// Added (the next set index): its unopened root box, keyed by Q_f.
    Root(Node),
}

/// A per-edge-set search the hierarchy feeds.
pub(crate) trait Leaves: BoxSearch {
    /// Fingers (arcs per node).
    fn fingers(&self) -> usize;
    /// λ.
    fn lambda(&self) -> f64;
    /// Add the edge multiset `edges` (searched-edge indices, non-decreasing, padded with
    /// the last) as the next set, when it has a root.
    fn add_set(&mut self, edges: [u32; 4]) -> Result<Leaf>;
    /// Unit directions that bound the whole box of `edges` well (any unit vectors give a
    /// valid bound).
    fn set_normals(&self, edges: [u32; 4], out: &mut Vec<Wrench>) -> Result<()>;
    /// Try the corners of the box of added set `set` as grasps (recorded; a new incumbent
    /// climbed to a local optimum).
    fn try_corners(&mut self, set: u32) -> Result<()>;
    /// Q of the grasp at torques `at` (each in `[0, 1]`: the fraction of its room) on the
    /// edge multiset `edges`, not added (frictionless: the fourth finger solved).
    fn sample(&self, edges: [u32; 4], at: [f64; 4]) -> Result<f64>;
    /// Record the grasp at fractions `at` of added set `set` (a new incumbent climbed).
    fn try_grasp(&mut self, set: u32, at: [f64; 4]) -> Result<()>;
    /// The facet normals of the hull at the incumbent grasp (nothing when none).
    fn best_normals(&self, out: &mut Vec<Wrench>) -> Result<()>;
}

/// The hierarchy over a per-edge-set search `S`.
pub(crate) struct Tiered<S> {
    pub inner: S,
    pub tree: ArcTree,
    /// The arcs of each arc node in the queue (slots reused).
    table: Vec<[u32; 4]>,
    free: Vec<u32>,
    /// Representative edge sets opened ahead of the hierarchy (skipped when it reaches them).
    seen: HashSet<[u32; 4]>,
    /// The incumbent's normals, and the Q they are of.
    best_normals: Vec<Wrench>,
    best_for: f64,
    scratch: Vec<Wrench>,
    /// Edge sets reached that the torque balance ruled out.
    pub unbalanced: usize,
    /// Edge sets (or arc nodes) dropped whose directions do span the plane: the answer's
    /// "no spanning set" reason needs none.
    pub spanning: usize,
    /// Edge sets opened by [`Tiered::seed`].
    pub seeded: usize,
}

impl<S: Leaves> Tiered<S> {
    /// The hierarchy over `tree` for `inner` (which holds no sets yet), and its root node.
    pub fn new(inner: S, tree: ArcTree) -> (Self, Node) {
        let root = tree.root;
        let mut t = Tiered {
            inner,
            tree,
            table: Vec::new(),
            free: Vec::new(),
            seen: HashSet::new(),
            best_normals: Vec::new(),
            best_for: 0.0,
            scratch: Vec::new(),
            unbalanced: 0,
            spanning: 0,
            seeded: 0,
        };
        let arcs = [root; 4];
        let k = t.inner.fingers();
        let ub = t.tree.bound(&arcs[..k], t.inner.lambda(), &[]);
        if ub <= 0.0 && t.tree.largest_gap(&arcs[..k]) < std::f64::consts::PI {
            t.spanning += 1;
        }
        let node = t.arc_node(arcs, ub, 0);
        (t, node)
    }

    fn arc_node(&mut self, arcs: [u32; 4], ub: f64, depth: u16) -> Node {
        let slot = match self.free.pop() {
            Some(s) => {
                self.table[s as usize] = arcs;
                s
            }
            None => {
                self.table.push(arcs);
                (self.table.len() - 1) as u32
            }
        };
        Node {
            ub,
            set: slot,
            lo: [0.0; 4],
            hi: [0.0; 4],
            fresh: true,
            depth,
            lower: 0.0,
            arcs: true,
        }
    }

    /// An edge set reached by the hierarchy (or opened as a representative): its root,
    /// capped by `cap`.
    fn leaf(&mut self, edges: [u32; 4], cap: f64) -> Result<Option<Node>> {
        Ok(match self.inner.add_set(edges)? {
            Leaf::NoSpan => None,
            Leaf::Unbalanced => {
                self.unbalanced += 1;
                self.spanning += 1;
                None
            }
            Leaf::Root(mut n) => {
                self.spanning += 1;
                n.ub = n.ub.min(cap);
                Some(n)
            }
        })
    }
}

/// A node opens its representative edge set only when its bound exceeds the incumbent's Q
/// by this fraction.
const REPRESENTATIVE_GAIN: f64 = 0.02;

/// Rotations of the evenly spread edge sets [`Tiered::seed`] opens.
const SEEDS: usize = 16;

/// Random grasps [`Tiered::seed`] samples, and how many of the best it opens.
const SAMPLES: usize = 2000;
const SAMPLED_SEEDS: usize = 8;

impl<S: Leaves> Tiered<S> {
    /// Open a few edge sets ahead of the hierarchy, for an incumbent from the start: for
    /// [`SEEDS`] rotations θ₀, the edges whose inward normals (`directions`) are nearest
    /// θ₀ + 2πj/k, their box's corners tried as grasps, then evaluated as roots (pushed on
    /// `out`; the hierarchy skips them later).
    pub fn seed(&mut self, directions: &[f64], out: &mut Vec<Node>) -> Result<()> {
        let k = self.inner.fingers();
        let mut sorted: Vec<(f64, u32)> = directions
            .iter()
            .enumerate()
            .map(|(e, a)| (a.rem_euclid(std::f64::consts::TAU), e as u32))
            .collect();
        sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
        let nearest = |x: f64| -> u32 {
            let x = x.rem_euclid(std::f64::consts::TAU);
            let i = sorted.partition_point(|p| p.0 < x);
            let n = sorted.len();
            let (a, b) = (sorted[i % n], sorted[(i + n - 1) % n]);
            let d = |p: (f64, u32)| {
                let d = (p.0 - x).rem_euclid(std::f64::consts::TAU);
                d.min(std::f64::consts::TAU - d)
            };
            if d(a) <= d(b) {
                a.1
            } else {
                b.1
            }
        };
        for r in 0..SEEDS {
            let theta = std::f64::consts::TAU * r as f64 / (SEEDS * k) as f64
                + directions.first().copied().unwrap_or(0.0);
            let mut edges = [0u32; 4];
            for (j, e) in edges.iter_mut().enumerate().take(k) {
                *e = nearest(theta + std::f64::consts::TAU * j as f64 / k as f64);
            }
            edges[..k].sort_unstable();
            for j in k..4 {
                edges[j] = edges[k - 1];
            }
            if !self.seen.insert(edges) {
                continue;
            }
            let Some(root) = self.leaf(edges, f64::INFINITY)? else {
                continue;
            };
            self.inner.try_corners(root.set)?;
            self.open_seed(root, out)?;
        }
        // Random grasps (a fixed xorshift sequence): the best few edge sets are opened from
        // their sampled grasp, climbed when it beats the incumbent.
        let n = directions.len();
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut uniform = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut best: Vec<(f64, [u32; 4], [f64; 4])> = Vec::new();
        for _ in 0..SAMPLES {
            let mut edges = [0u32; 4];
            for e in edges.iter_mut().take(k) {
                *e = ((uniform() * n as f64) as usize).min(n - 1) as u32;
            }
            edges[..k].sort_unstable();
            for j in k..4 {
                edges[j] = edges[k - 1];
            }
            let at: [f64; 4] = std::array::from_fn(|_| uniform());
            let q = self.inner.sample(edges, at)?;
            if q > 0.0 && !best.iter().any(|b| b.1 == edges) {
                best.push((q, edges, at));
                best.sort_by(|a, b| b.0.total_cmp(&a.0));
                best.truncate(SAMPLED_SEEDS);
            }
        }
        for (_, edges, at) in best {
            if !self.seen.insert(edges) {
                continue;
            }
            let Some(root) = self.leaf(edges, f64::INFINITY)? else {
                continue;
            };
            self.inner.try_grasp(root.set, at)?;
            self.open_seed(root, out)?;
        }
        Ok(())
    }

    /// Evaluate a seed's root box and push it, opened.
    fn open_seed(&mut self, root: Node, out: &mut Vec<Node>) -> Result<()> {
        let b = self.inner.evaluate(root.set, root.lo, root.hi, root.ub)?;
        self.seeded += 1;
        out.push(Node {
            ub: b,
            fresh: false,
            lower: self.inner.last_quality() as f32,
            ..root
        });
        Ok(())
    }
}

/// `arcs[..k]` sorted by first edge (equal arcs adjacent), the rest padded with the last.
fn normalised(mut arcs: [u32; 4], k: usize, tree: &ArcTree) -> [u32; 4] {
    arcs[..k].sort_by_key(|&a| (tree.arcs[a as usize].lo, tree.arcs[a as usize].hi));
    for j in k..4 {
        arcs[j] = arcs[k - 1];
    }
    arcs
}

impl<S: Leaves> BoxSearch for Tiered<S> {
    fn dims(&self) -> usize {
        self.inner.dims()
    }
    fn edge_set(&self, set: u32) -> [u32; 4] {
        self.inner.edge_set(set)
    }
    fn evaluate(&mut self, set: u32, lo: [f64; 4], hi: [f64; 4], cap: f64) -> Result<f64> {
        self.inner.evaluate(set, lo, hi, cap)
    }
    fn last_quality(&self) -> f64 {
        self.inner.last_quality()
    }
    fn halves_of(&mut self, dim: Option<usize>, lower: f32) {
        self.inner.halves_of(dim, lower);
    }
    fn best(&self) -> f64 {
        self.inner.best()
    }
    fn threshold(&self) -> f64 {
        self.inner.threshold()
    }
    fn incumbents(&self) -> &Incumbents {
        self.inner.incumbents()
    }

    fn held(&self, node: &Node) -> u64 {
        if node.arcs {
            let k = self.inner.fingers();
            self.tree.multisets(&self.table[node.set as usize][..k])
        } else {
            1
        }
    }

    fn expand(&mut self, node: &Node, out: &mut Vec<Node>) -> Result<(usize, usize)> {
        let k = self.inner.fingers();
        let arcs = self.table[node.set as usize];
        self.free.push(node.set);
        let (mut opened, mut boxes) = (0, 0);
        if self.inner.best() > self.best_for {
            self.best_normals.clear();
            let mut b = std::mem::take(&mut self.best_normals);
            self.inner.best_normals(&mut b)?;
            self.best_normals = b;
            self.best_for = self.inner.best();
        }
        // Split the widest arc (ties: the first), every finger on it at once.
        let widest = (0..k).fold(0, |w, i| {
            if self.tree.arcs[arcs[i] as usize].len() > self.tree.arcs[arcs[w] as usize].len() {
                i
            } else {
                w
            }
        });
        let split = arcs[widest];
        let Some([left, right]) = self.tree.arcs[split as usize].kids else {
            // Every arc a single edge: never queued as an arc node (children are leaves).
            return Ok((0, 0));
        };
        let m = arcs[..k].iter().filter(|&&a| a == split).count();
        let others: Vec<u32> = arcs[..k].iter().copied().filter(|&a| a != split).collect();
        let lambda = self.inner.lambda();
        for j in 0..=m {
            let mut child = [0u32; 4];
            for (c, &a) in child.iter_mut().zip(
                others
                    .iter()
                    .chain(std::iter::repeat_n(&left, j))
                    .chain(std::iter::repeat_n(&right, m - j)),
            ) {
                *c = a;
            }
            let child = normalised(child, k, &self.tree);
            let single = child[..k]
                .iter()
                .all(|&a| self.tree.arcs[a as usize].len() == 1);
            if single {
                let mut edges = child.map(|a| self.tree.edge(a));
                edges[..k].sort_unstable();
                for j in k..4 {
                    edges[j] = edges[k - 1];
                }
                if self.seen.contains(&edges) {
                    continue;
                }
                if let Some(root) = self.leaf(edges, node.ub)? {
                    out.push(root);
                }
                continue;
            }
            // The representative edge set's box normals and the incumbent's.
            let mut rep = child.map(|a| self.tree.middle(a));
            rep[..k].sort_unstable();
            for j in k..4 {
                rep[j] = rep[k - 1];
            }
            let mut normals = std::mem::take(&mut self.scratch);
            normals.clear();
            self.inner.set_normals(rep, &mut normals)?;
            normals.extend_from_slice(&self.best_normals);
            let own = self.tree.bound(&child[..k], lambda, &normals);
            self.scratch = normals;
            let ub = own.min(node.ub);
            if ub <= self.inner.threshold() {
                if self.tree.largest_gap(&child[..k]) < std::f64::consts::PI {
                    self.spanning += 1;
                }
                continue;
            }
            out.push(self.arc_node(child, ub, node.depth.saturating_add(1)));
            // Open the representative now: an incumbent from the node's middle, while the
            // node may hold a grasp well above the incumbent (near it, on a plateau of
            // symmetric optima, the representatives cost more than they find).
            let promising = ub > self.inner.best() * (1.0 + REPRESENTATIVE_GAIN);
            if promising && self.seen.insert(rep) {
                if let Some(root) = self.leaf(rep, ub)? {
                    opened += 1;
                    boxes += 1;
                    let b = self.inner.evaluate(root.set, root.lo, root.hi, root.ub)?;
                    out.push(Node {
                        ub: b,
                        fresh: false,
                        lower: self.inner.last_quality() as f32,
                        ..root
                    });
                }
            }
        }
        Ok((opened, boxes))
    }
}
