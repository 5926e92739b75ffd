//! The edge multisets of four frictionless contacts and their root boxes (docs/synthesis.md,
//! "The search", step 1): every non-decreasing 4-tuple of edges, its Q_f (eq. 12, Lemma 1 of
//! paper 000) and the torque balance over its whole box ([`crate::synthesis::balance`]).
//!
//! The loops are nested, one per finger, so what depends on the first two or three edges only
//! is done once for all fourth edges: their directions' angular order (the fourth direction is
//! inserted into it, not sorted with the others) and their cross products. The values are the
//! ones [`q_f_cap`](crate::synthesis::bound::q_f_cap) and
//! [`balance_rays`](crate::synthesis::balance::balance_rays) give, bit for bit (a unit test
//! checks both on random polygons).

use crate::cancel;
use crate::error::{Error, Result};
use crate::fourth_finger::force_space::{normalized, q_f_sorted};
use crate::geometry::point::cross;
use crate::synthesis::balance::{cannot_balance, rays_from_crosses};
use crate::synthesis::bound::cap_of_q_f;
use crate::synthesis::friction::{self, FrictionEdge};
use crate::synthesis::queue::Node;

use std::collections::BinaryHeap;

use std::sync::atomic::AtomicBool;

/// The edge multisets and the queue's unopened roots.
pub(crate) struct EdgeSets {
    /// Every multiset, non-decreasing, in lexicographic order (the set's index is its place).
    pub sets: Vec<[u32; 4]>,
    /// The root box of each set with Q_f > 0 that the torque balance does not rule out,
    /// keyed by its Q_f (inflated by [`BOUND_SLACK`](crate::tolerances::BOUND_SLACK)).
    pub heap: BinaryHeap<Node>,
    /// The sets with Q_f > 0 the torque balance rules out.
    pub unbalanced: usize,
}

/// The pair `[a, b]` in order.
fn sorted2(a: f64, b: f64) -> [f64; 2] {
    if b < a {
        [b, a]
    } else {
        [a, b]
    }
}

/// `s` (non-decreasing) with `k` inserted in its place.
fn insert3(s: [f64; 2], k: f64) -> [f64; 3] {
    if k < s[0] {
        [k, s[0], s[1]]
    } else if k < s[1] {
        [s[0], k, s[1]]
    } else {
        [s[0], s[1], k]
    }
}

/// `s` (non-decreasing) with `k` inserted in its place.
fn insert4(s: [f64; 3], k: f64) -> [f64; 4] {
    if k < s[1] {
        if k < s[0] {
            [k, s[0], s[1], s[2]]
        } else {
            [s[0], k, s[1], s[2]]
        }
    } else if k < s[2] {
        [s[0], s[1], k, s[2]]
    } else {
        [s[0], s[1], s[2], k]
    }
}

/// Every multiset of four of the `n` edges of directions `alphas` ((cos, sin): `dirs`) and
/// contact intervals `rooms` (the margin applied), with its root box when it has one.
pub(crate) fn edge_sets(
    alphas: &[f64],
    dirs: &[[f64; 2]],
    rooms: &[[f64; 2]],
    stop: &AtomicBool,
) -> Result<EdgeSets> {
    let n = alphas.len();
    let keys: Vec<f64> = alphas.iter().map(|&a| normalized(a)).collect();
    let mut sets: Vec<[u32; 4]> = Vec::new();
    let mut roots: Vec<Node> = Vec::new();
    let mut unbalanced = 0usize;
    let index = |i: usize| {
        u32::try_from(i).map_err(|_| Error::invalid("polygon", "too many edges to search"))
    };
    // Every edge index below n fits, then.
    index(n)?;
    for a in 0..n {
        for b in a..n {
            let ab = sorted2(keys[a], keys[b]);
            let x_ab = cross(dirs[a], dirs[b]);
            for c in b..n {
                let abc = insert3(ab, keys[c]);
                let (x_ac, x_bc) = (cross(dirs[a], dirs[c]), cross(dirs[b], dirs[c]));
                for d in c..n {
                    if sets.len().is_multiple_of(4096) {
                        cancel::check(stop)?;
                    }
                    let set = sets.len();
                    sets.push([a, b, c, d].map(|i| i as u32));
                    let qf = cap_of_q_f(q_f_sorted(&insert4(abc, keys[d])));
                    if qf <= 0.0 {
                        continue;
                    }
                    let (x_ad, x_bd, x_cd) = (
                        cross(dirs[a], dirs[d]),
                        cross(dirs[b], dirs[d]),
                        cross(dirs[c], dirs[d]),
                    );
                    // x[i][j] = f_i × f_j of the set's four forces.
                    let x = [
                        [0.0, x_ab, x_ac, x_ad],
                        [-x_ab, 0.0, x_bc, x_bd],
                        [-x_ac, -x_bc, 0.0, x_cd],
                        [-x_ad, -x_bd, -x_cd, 0.0],
                    ];
                    let (rays, m) = rays_from_crosses(&x);
                    let lo = [rooms[a][0], rooms[b][0], rooms[c][0], rooms[d][0]];
                    let hi = [rooms[a][1], rooms[b][1], rooms[c][1], rooms[d][1]];
                    if cannot_balance(&rays[..m], &lo, &hi) {
                        unbalanced += 1;
                        continue;
                    }
                    roots.push(Node {
                        ub: qf,
                        set: index(set)?,
                        lo,
                        hi,
                        fresh: true,
                        depth: 0,
                        lower: 0.0,
                        arcs: false,
                    });
                }
            }
        }
    }
    Ok(EdgeSets {
        sets,
        heap: BinaryHeap::from(roots),
        unbalanced,
    })
}

/// Every non-decreasing `k`-tuple of `0..n`, padded to four with its last entry.
fn multisets(n: usize, k: usize, mut each: impl FnMut([u32; 4]) -> Result<()>) -> Result<()> {
    let mut s = [0u32; 4];
    fn rec(
        n: usize,
        k: usize,
        i: usize,
        from: u32,
        s: &mut [u32; 4],
        each: &mut dyn FnMut([u32; 4]) -> Result<()>,
    ) -> Result<()> {
        if i == k {
            let mut t = *s;
            for j in k..4 {
                t[j] = t[k - 1];
            }
            return each(t);
        }
        for e in from..n as u32 {
            s[i] = e;
            rec(n, k, i + 1, e, s, each)?;
        }
        Ok(())
    }
    rec(n, k, 0, 0, &mut s, &mut each)
}

/// Every multiset of `k` friction contacts' edges (padded to four with the last), with its
/// root box when its primitive directions span and the torque balance allows it.
pub(crate) fn friction_sets(
    fedges: &[FrictionEdge],
    k: usize,
    stop: &AtomicBool,
) -> Result<EdgeSets> {
    let n = fedges.len();
    // Every multiset of the fingers' edges, C(n + k − 1, k) of them: room for all at once.
    let count = (0..k).fold(1usize, |c, i| c * (n + i) / (i + 1));
    let mut sets = Vec::with_capacity(count);
    let mut heap = Vec::new();
    let mut unbalanced = 0usize;
    multisets(n, k, |s| {
        if sets.len() % 4096 == 0 {
            cancel::check(stop)?;
        }
        let qf = friction::q_f_cap(fedges, &s[..k]);
        if qf > 0.0 {
            let set = u32::try_from(sets.len())
                .map_err(|_| Error::invalid("polygon", "too many edges to search"))?;
            let node = Node {
                ub: qf,
                set,
                lo: s.map(|i| fedges[i as usize].room[0]),
                hi: s.map(|i| fedges[i as usize].room[1]),
                fresh: true,
                depth: 0,
                lower: 0.0,
                arcs: false,
            };
            if friction::unbalanced(fedges, &s[..k], &node.lo, &node.hi) {
                unbalanced += 1;
            } else {
                heap.push(node);
            }
        }
        sets.push(s);
        Ok(())
    })?;
    Ok(EdgeSets {
        sets,
        heap: BinaryHeap::from(heap),
        unbalanced,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthesis::balance::balance_rays;
    use crate::synthesis::bound::q_f_cap;
    use crate::test_rng::Rng;
    use std::f64::consts::TAU;

    /// The nested loops give every multiset in order, with q_f_cap's Q_f and balance_rays'
    /// verdict bit for bit, on random directions (repeated and wrapped ones included).
    #[test]
    fn same_sets_bounds_and_verdicts_as_the_direct_computation() {
        let mut rng = Rng::new(0x0e06_5e75);
        for case in 0..40 {
            let n = 4 + case % 9;
            let mut alphas: Vec<f64> = (0..n).map(|_| rng.range(-7.0, 13.0)).collect();
            if case % 3 == 0 {
                alphas[1] = alphas[0];
                alphas[n - 1] = alphas[0] + TAU;
            }
            let dirs: Vec<[f64; 2]> = alphas.iter().map(|a| [a.cos(), a.sin()]).collect();
            let rooms: Vec<[f64; 2]> = (0..n)
                .map(|_| {
                    let lo = rng.range(-1.0, 1.0);
                    [lo, lo + rng.range(0.01, 0.5)]
                })
                .collect();
            let got = edge_sets(&alphas, &dirs, &rooms, &crate::cancel::NEVER).unwrap();
            let mut want_sets = Vec::new();
            let mut want_roots = Vec::new();
            let mut want_unbalanced = 0;
            for a in 0..n {
                for b in a..n {
                    for c in b..n {
                        for d in c..n {
                            let s = [a, b, c, d];
                            let set = want_sets.len();
                            want_sets.push(s.map(|i| i as u32));
                            let qf = q_f_cap(&s.map(|i| alphas[i]));
                            if qf <= 0.0 {
                                continue;
                            }
                            let (rays, m) = balance_rays(&s.map(|i| dirs[i]));
                            let lo = s.map(|i| rooms[i][0]);
                            let hi = s.map(|i| rooms[i][1]);
                            if cannot_balance(&rays[..m], &lo, &hi) {
                                want_unbalanced += 1;
                            } else {
                                want_roots.push((set as u32, qf.to_bits(), lo, hi));
                            }
                        }
                    }
                }
            }
            assert_eq!(got.sets, want_sets);
            assert_eq!(got.unbalanced, want_unbalanced);
            let mut roots: Vec<_> = got
                .heap
                .into_vec()
                .into_iter()
                .map(|r| (r.set, r.ub.to_bits(), r.lo, r.hi))
                .collect();
            roots.sort_by_key(|r| r.0);
            assert_eq!(roots, want_roots, "case {case}");
        }
    }
}
