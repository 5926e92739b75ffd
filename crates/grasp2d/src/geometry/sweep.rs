//! A Shamos–Hoey sweep over the edges of several rings (issue 10, "Holes"): do two rings meet,
//! and if not, which ring directly encloses each one. O(n log n) for n edges in all.
//!
//! The status (the edges under the sweep line, ordered from below) is a treap with random
//! priorities, so inserting, deleting and finding a neighbour are O(log n) expected, however
//! the edges are laid out (many long edges under the line at once cost nothing more). Edges are
//! ordered with exact orientations (`robust::orient2d`). Until two edges of different rings
//! meet, the leftmost meeting pair are neighbours in the status at some event (Shamos & Hoey,
//! 1976), so rings that are apart sweep through with nothing flagged; each ring is simple
//! already ([`crate::Polygon::with_holes`] checks it), so only pairs of different rings are
//! tested. The sweep also answers "meets" when its order turns out inconsistent (a crossing it
//! passed): the caller then finds the pair by other means.
//!
//! Nesting: at the leftmost vertex p of a ring, the edge directly below p (the status's last edge
//! with p above it) decides: no edge, the ring lies in no other; an edge of ring q with q's
//! inside above it, the ring lies in q; else it lies where q lies. (No vertical edge of another
//! ring can be under the line at p: it would end below p, before p's event, or pass through p.)

use crate::geometry::point::Point;
use crate::geometry::simplicity::segments_intersect;
use robust::{orient2d, Coord};
use std::cmp::Ordering;

/// No node.
const NIL: usize = usize::MAX;

/// One edge, from its lexicographically smaller end `a` to its larger end `b`.
#[derive(Clone, Copy)]
struct Seg {
    a: Point,
    b: Point,
    ring: usize,
    /// Whether the ring runs from `a` to `b` (else from `b` to `a`).
    forward: bool,
}

/// What the sweep found.
pub(crate) enum Sweep {
    /// Two edges of different rings meet (as [`segments_intersect`] says): `Some((r, s))` the
    /// rings of the pair flagged, `r < s`; `None` when the sweep could not decide (its order
    /// turned out inconsistent, or a ring has a zero-length edge).
    Meets(Option<(usize, usize)>),
    /// No two rings meet; `parent[r]` is the ring that directly encloses ring `r` (`None`: none).
    Apart { parent: Vec<Option<usize>> },
}

fn lex(p: Point, q: Point) -> Ordering {
    p[0].total_cmp(&q[0]).then(p[1].total_cmp(&q[1]))
}

fn coord(p: Point) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

fn orient(s: &Seg, p: Point) -> f64 {
    orient2d(coord(s.a), coord(s.b), coord(p))
}

/// Whether edge `t` lies above edge `s` where both are under the sweep line (the order of the
/// status; `ts`, `ss` their indices, a fixed order for collinear edges).
fn above(s: &Seg, ss: usize, t: &Seg, ts: usize) -> bool {
    let (o1, o2) = (orient(s, t.a), orient(s, t.b));
    if o1 >= 0.0 && o2 >= 0.0 && (o1 > 0.0 || o2 > 0.0) {
        return true;
    }
    if o1 <= 0.0 && o2 <= 0.0 && (o1 < 0.0 || o2 < 0.0) {
        return false;
    }
    if o1 == 0.0 && o2 == 0.0 {
        return ts > ss; // collinear: any fixed order (they overlap, and are flagged)
    }
    // `t` straddles the line of `s`: decide by the side of `s` relative to the line of `t`.
    let (o3, o4) = (orient(t, s.a), orient(t, s.b));
    if o3 <= 0.0 && o4 <= 0.0 {
        return true;
    }
    if o3 >= 0.0 && o4 >= 0.0 {
        return false;
    }
    o1 > 0.0 // a crossing: flagged by its neighbours' test, any answer will do
}

/// The status: a treap over the edges (node `i` is edge `i`), in order from below.
struct Status {
    left: Vec<usize>,
    right: Vec<usize>,
    priority: Vec<u64>,
    root: usize,
}

impl Status {
    fn new(n: usize) -> Self {
        // splitmix64: fixed priorities, so that a run is reproducible.
        let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
        let priority = (0..n)
            .map(|_| {
                state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
                let mut z = state;
                z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
                z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
                z ^ (z >> 31)
            })
            .collect();
        Status {
            left: vec![NIL; n],
            right: vec![NIL; n],
            priority,
            root: NIL,
        }
    }

    /// Split `t` into the nodes for which `goes_left` holds (a prefix of the order) and the rest.
    /// Iterative (as are the other operations), so that a deep treap, which input crafted
    /// against the fixed priorities could make, costs time but never the stack.
    fn split(&mut self, t: usize, goes_left: &impl Fn(usize) -> bool) -> (usize, usize) {
        let (mut l_root, mut r_root, mut l_last, mut r_last) = (NIL, NIL, NIL, NIL);
        let mut t = t;
        while t != NIL {
            if goes_left(t) {
                // t and its left subtree go left; what follows it is in its right subtree.
                if l_last == NIL {
                    l_root = t;
                } else {
                    self.right[l_last] = t;
                }
                l_last = t;
                t = self.right[t];
            } else {
                if r_last == NIL {
                    r_root = t;
                } else {
                    self.left[r_last] = t;
                }
                r_last = t;
                t = self.left[t];
            }
        }
        if l_last != NIL {
            self.right[l_last] = NIL;
        }
        if r_last != NIL {
            self.left[r_last] = NIL;
        }
        (l_root, r_root)
    }

    /// The treap of `a`'s nodes followed by `b`'s.
    fn merge(&mut self, a: usize, b: usize) -> usize {
        let (mut a, mut b) = (a, b);
        let (mut root, mut parent, mut on_right) = (NIL, NIL, false);
        loop {
            let (node, done) = if a == NIL || b == NIL {
                (if a == NIL { b } else { a }, true)
            } else if self.priority[a] > self.priority[b] {
                (a, false)
            } else {
                (b, false)
            };
            if parent == NIL {
                root = node;
            } else if on_right {
                self.right[parent] = node;
            } else {
                self.left[parent] = node;
            }
            if done {
                return root;
            }
            parent = node;
            if node == a {
                // a stays on top; its right subtree is merged with b below it.
                on_right = true;
                a = self.right[a];
            } else {
                on_right = false;
                b = self.left[b];
            }
        }
    }

    fn first(&self, mut t: usize) -> usize {
        while t != NIL && self.left[t] != NIL {
            t = self.left[t];
        }
        t
    }

    fn last(&self, mut t: usize) -> usize {
        while t != NIL && self.right[t] != NIL {
            t = self.right[t];
        }
        t
    }

    /// `t` without its first node.
    fn without_first(&mut self, t: usize) -> usize {
        if t == NIL {
            return NIL;
        }
        if self.left[t] == NIL {
            return self.right[t];
        }
        let mut p = t;
        while self.left[self.left[p]] != NIL {
            p = self.left[p];
        }
        let first = self.left[p];
        self.left[p] = self.right[first];
        t
    }
}

/// Sweep the rings (each simple, at least 3 vertices, no zero-length edge); pairs of edges are
/// tested with [`segments_intersect`] at tolerance `eps`.
pub(crate) fn sweep_rings(rings: &[&[Point]], eps: f64) -> Sweep {
    let mut segs: Vec<Seg> = Vec::new();
    let mut ccw: Vec<bool> = Vec::with_capacity(rings.len());
    for (r, ring) in rings.iter().enumerate() {
        let n = ring.len();
        let o = ring[0];
        let mut twice_area = 0.0;
        for i in 0..n {
            let (u, v) = (ring[i], ring[(i + 1) % n]);
            twice_area += (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0]);
            match lex(u, v) {
                Ordering::Less => segs.push(Seg {
                    a: u,
                    b: v,
                    ring: r,
                    forward: true,
                }),
                Ordering::Greater => segs.push(Seg {
                    a: v,
                    b: u,
                    ring: r,
                    forward: false,
                }),
                Ordering::Equal => return Sweep::Meets(None), // not a ring the sweep can take
            }
        }
        ccw.push(twice_area > 0.0);
    }
    let flagged = |i: usize, j: usize| {
        let (s, t) = (&segs[i], &segs[j]);
        s.ring != t.ring && segments_intersect(s.a, s.b, t.a, t.b, eps)
    };
    let meets = |i: usize, j: usize| {
        let (r, s) = (segs[i].ring, segs[j].ring);
        Sweep::Meets(Some((r.min(s), r.max(s))))
    };
    // Events: (point, 0 = delete / 1 = insert, edge); deletes first at a common point, so
    // that an edge ending there is never compared with one starting there (a vertical edge and
    // the next edge of its ring would compare inconsistently). Edges of different rings with an
    // end at one point meet there: they are tested as they come, below.
    let mut events: Vec<(Point, u8, usize)> = Vec::with_capacity(2 * segs.len());
    for (k, s) in segs.iter().enumerate() {
        events.push((s.a, 1, k));
        events.push((s.b, 0, k));
    }
    events.sort_by(|x, y| lex(x.0, y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut status = Status::new(segs.len());
    let mut parent: Vec<Option<usize>> = vec![None; rings.len()];
    let mut started = vec![false; rings.len()];
    // The first edge with an end at the current event point.
    let mut here: Option<(Point, usize)> = None;
    for &(p, kind, k) in &events {
        let ring = segs[k].ring;
        match here {
            Some((q, first)) if q == p => {
                if segs[first].ring != ring && flagged(first, k) {
                    return meets(first, k);
                }
            }
            _ => here = Some((p, k)),
        }
        if kind == 1 {
            if !started[ring] {
                started[ring] = true;
                // The edge directly below p: the last one with p strictly above it.
                let (mut t, mut below) = (status.root, NIL);
                while t != NIL {
                    if orient(&segs[t], p) > 0.0 {
                        below = t;
                        t = status.right[t];
                    } else {
                        t = status.left[t];
                    }
                }
                if below != NIL {
                    let s = &segs[below];
                    let inside_above = ccw[s.ring] == s.forward;
                    parent[ring] = if inside_above {
                        Some(s.ring)
                    } else {
                        parent[s.ring]
                    };
                }
            }
            let root = status.root;
            let (l, r) = status.split(root, &|a| above(&segs[a], a, &segs[k], k));
            let (lo, hi) = (status.last(l), status.first(r));
            let l = status.merge(l, k);
            status.root = status.merge(l, r);
            if lo != NIL && flagged(lo, k) {
                return meets(lo, k);
            }
            if hi != NIL && flagged(k, hi) {
                return meets(k, hi);
            }
        } else {
            let root = status.root;
            let (l, r) = status.split(root, &|a| a != k && above(&segs[a], a, &segs[k], k));
            if status.first(r) != k {
                return Sweep::Meets(None); // the order is inconsistent: an unflagged crossing
            }
            let r = status.without_first(r);
            status.left[k] = NIL;
            status.right[k] = NIL;
            let (lo, hi) = (status.last(l), status.first(r));
            status.root = status.merge(l, r);
            if lo != NIL && hi != NIL && flagged(lo, hi) {
                return meets(lo, hi);
            }
        }
    }
    Sweep::Apart { parent }
}

#[cfg(test)]
#[path = "sweep_tests.rs"]
mod tests;
