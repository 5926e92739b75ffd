//! Arcs of the boundary and bounds on Q over every grasp with one contact per arc
//! (docs/synthesis.md, "Arcs"): the tree of contiguous runs of searched edges (a whole ring,
//! its halves, … down to single edges) that the hierarchical search of
//! [`crate::synthesis::hierarchy`] branches over before any edge set is formed.
//!
//! Each arc keeps a cover of its contacts' wrenches: an angular interval holding every force
//! direction of its edges (frictionless: the inward normals; with friction: both primitive
//! directions θ ∓ φ), and the interval of their torques (frictionless: each edge's contact
//! interval with the margin kept; with friction: the primitives' torques a·τ_n ± b over it).
//! Every bound here is a support bound over those covers (the support bound of
//! docs/synthesis.md holds for any superset of a grasp's wrenches).

use crate::geometry::wrench::Wrench;
use crate::tolerances::BOUND_SLACK;
use std::f64::consts::{PI, TAU};

/// Another order of a group is taken over the order along the boundary only when its larger
/// half is smaller by this factor (contiguous arcs keep directions and torques correlated,
/// which the covers cannot see).
const CONTIGUITY: f64 = 0.5;

/// One arc: searched edges `lo..hi` and the cover of their wrenches.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Arc {
    /// First edge (index into the searched edges).
    pub lo: u32,
    /// One past the last edge.
    pub hi: u32,
    /// The force directions lie in `[start, start + width]` (radians, `start` in [0, 2π));
    /// `width` ≥ 2π: any direction.
    pub start: f64,
    pub width: f64,
    /// Every torque (physical units, before λ) of a contact wrench of the arc.
    pub tau: [f64; 2],
    /// The two halves (None: a single edge).
    pub kids: Option<[u32; 2]>,
}

impl Arc {
    /// Edges in the arc.
    pub fn len(&self) -> u32 {
        self.hi - self.lo
    }

    /// The middle edge.
    pub fn middle(&self) -> u32 {
        self.lo + (self.hi - self.lo - 1) / 2
    }

    /// max over the arc's directions α of cos(φ − α): 1 inside the interval, else the cosine
    /// of the angular distance to its nearer end (closed form).
    pub fn max_cos(&self, phi: f64) -> f64 {
        if self.width >= TAU {
            return 1.0;
        }
        let d = (phi - self.start).rem_euclid(TAU);
        if d <= self.width {
            return 1.0;
        }
        // Beyond the interval's end by d − width, before its start by 2π − d.
        let off = (d - self.width).min(TAU - d);
        if off >= PI {
            -1.0
        } else {
            off.cos()
        }
    }
}

/// The smallest interval `[start, start + width]` of the circle holding every angle of `a`
/// (the complement of their largest gap); width 2π when `a` is empty of gaps ≥ … (never:
/// a finite set has a gap).
fn cover(a: &mut [f64]) -> (f64, f64) {
    for x in a.iter_mut() {
        *x = x.rem_euclid(TAU);
    }
    a.sort_by(f64::total_cmp);
    let n = a.len();
    // The gap after a[n−1] wraps round to a[0].
    let mut best = (a[0] + TAU - a[n - 1], 0usize);
    for i in 1..n {
        let g = a[i] - a[i - 1];
        if g > best.0 {
            best = (g, i);
        }
    }
    let start = a[best.1];
    let width = TAU - best.0;
    (start, width.max(0.0))
}

/// The arc tree over the searched edges.
#[derive(Debug, Clone)]
pub(crate) struct ArcTree {
    pub arcs: Vec<Arc>,
    pub root: u32,
    /// The searched edges in the tree's order: arc `a` holds `order[a.lo..a.hi]`.
    pub order: Vec<u32>,
}

impl ArcTree {
    /// The tree over edges `0..n`: `angles[e]` the force directions of a contact on edge e
    /// (one or two), `tau[e]` the interval of its wrenches' torques. A group is split in
    /// two at the median of its directions (taken round the circle from its cover's start)
    /// when its cover is wider, in radians, than λ times the spread of its torques, else at
    /// the median of its torques: the halves' covers shrink fastest where the bounds lose
    /// most. On a smooth outline the groups are its contiguous arcs; on a toothed or
    /// pixel-traced one, edges of one direction are grouped across the teeth.
    pub fn new(angles: &[Vec<f64>], tau: &[[f64; 2]], lambda: f64) -> Self {
        let n = tau.len();
        let mut tree = ArcTree {
            arcs: Vec::with_capacity(2 * n),
            root: 0,
            order: (0..n as u32).collect(),
        };
        let mut order = std::mem::take(&mut tree.order);
        tree.root = tree.build(&mut order, 0, angles, tau, lambda);
        tree.order = order;
        tree
    }

    /// The edge of a single-edge arc.
    pub fn edge(&self, arc: u32) -> u32 {
        self.order[self.arcs[arc as usize].lo as usize]
    }

    /// The middle edge of an arc (in the tree's order).
    pub fn middle(&self, arc: u32) -> u32 {
        self.order[self.arcs[arc as usize].middle() as usize]
    }

    fn build(
        &mut self,
        group: &mut [u32],
        lo: u32,
        angles: &[Vec<f64>],
        tau: &[[f64; 2]],
        lambda: f64,
    ) -> u32 {
        let hi = lo + group.len() as u32;
        let mut a: Vec<f64> = group
            .iter()
            .flat_map(|&e| angles[e as usize].iter().copied())
            .collect();
        let (start, width) = cover(&mut a);
        let t = group
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |m, &e| {
                let t = tau[e as usize];
                [m[0].min(t[0]), m[1].max(t[1])]
            });
        let kids = (group.len() > 1).then(|| {
            let mid_tau = |e: u32| 0.5 * (tau[e as usize][0] + tau[e as usize][1]);
            // Each edge's direction key: its first direction, measured from the cover's start.
            let key = |e: u32| (angles[e as usize][0] - start).rem_euclid(TAU);
            // The size of a group: its cover's width plus λ times its torque span (both
            // move a support bound by up to that much).
            let size = |g: &[u32]| {
                let mut a: Vec<f64> = g
                    .iter()
                    .flat_map(|&e| angles[e as usize].iter().copied())
                    .collect();
                let (_, w) = cover(&mut a);
                let (l, h) = g.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |m, &e| {
                    (m.0.min(tau[e as usize][0]), m.1.max(tau[e as usize][1]))
                });
                w + lambda * (h - l)
            };
            let m = group.len() / 2;
            // Three orders tried (along the boundary, by direction, by torque): the one
            // whose larger half is smallest.
            let mut best: Option<(f64, Vec<u32>)> = None;
            for way in 0..3 {
                let mut g = group.to_vec();
                match way {
                    0 => g.sort_unstable(),
                    1 => g.sort_by(|&x, &y| key(x).total_cmp(&key(y)).then(x.cmp(&y))),
                    _ => g.sort_by(|&x, &y| mid_tau(x).total_cmp(&mid_tau(y)).then(x.cmp(&y))),
                }
                let mut s = size(&g[..m]).max(size(&g[m..]));
                if way > 0 {
                    s /= CONTIGUITY;
                }
                if best.as_ref().is_none_or(|b| s < b.0) {
                    best = Some((s, g));
                }
            }
            if let Some((_, g)) = best {
                group.copy_from_slice(&g);
            }
            let (left, right) = group.split_at_mut(m);
            [
                self.build(left, lo, angles, tau, lambda),
                self.build(right, lo + m as u32, angles, tau, lambda),
            ]
        });
        self.arcs.push(Arc {
            lo,
            hi,
            start,
            width,
            tau: t,
            kids,
        });
        (self.arcs.len() - 1) as u32
    }

    /// Upper bound (inflated by [`BOUND_SLACK`]) on Q of every grasp with one contact in each
    /// of `arcs` (their directions and torques in the covers), from the largest angular gap
    /// of the union of the direction intervals (the arcs' Q_f bound) and the support bound
    /// along each of `normals` (unit vectors) and ±the torque axis; 0 when the directions
    /// cannot positively span the plane.
    pub fn bound(&self, arcs: &[u32], lambda: f64, normals: &[Wrench]) -> f64 {
        let gap = self.largest_gap(arcs);
        if gap >= PI {
            return 0.0;
        }
        let mut b = (0.5 * gap).cos();
        let mut scale = 0.0_f64;
        let mut top = f64::NEG_INFINITY;
        let mut bottom = f64::INFINITY;
        for &i in arcs {
            let t = self.arcs[i as usize].tau;
            top = top.max(t[1]);
            bottom = bottom.min(t[0]);
            scale = scale.max(t[0].abs()).max(t[1].abs());
        }
        // u = ±(0, 0, 1): the largest torque either way.
        b = b.min((lambda * top).max(-lambda * bottom));
        for u in normals {
            let r = u[0].hypot(u[1]);
            let phi = u[1].atan2(u[0]);
            let mut m = f64::NEG_INFINITY;
            for &i in arcs {
                let a = &self.arcs[i as usize];
                let z = if u[2] >= 0.0 { a.tau[1] } else { a.tau[0] };
                m = m.max(r * a.max_cos(phi) + lambda * u[2] * z);
            }
            b = b.min(m);
        }
        // The angles' rounding (cos and atan2 of unit vectors) is far below 1e-12.
        b.max(0.0) + BOUND_SLACK * (1.0 + lambda * scale) * 4.0
    }

    /// The largest angular gap of the union of the arcs' direction intervals (2π when none).
    pub fn largest_gap(&self, arcs: &[u32]) -> f64 {
        let mut iv: [(f64, f64); 8] = [(0.0, 0.0); 8];
        let mut n = 0;
        for &i in arcs {
            let a = &self.arcs[i as usize];
            if a.width >= TAU {
                return 0.0;
            }
            iv[n] = (a.start, a.width);
            n += 1;
        }
        let iv = &mut iv[..n];
        iv.sort_by(|x, y| x.0.total_cmp(&y.0));
        // Walk round the circle from the first start; `reach` is the covered end so far.
        let mut largest = 0.0_f64;
        let mut reach = iv[0].0 + iv[0].1;
        for &(s, w) in iv.iter().skip(1) {
            if s > reach {
                largest = largest.max(s - reach);
            }
            reach = reach.max(s + w);
        }
        // The wrap-round gap, back to the first start.
        let wrap = iv[0].0 + TAU - reach;
        if wrap > 0.0 {
            largest = largest.max(wrap);
        } else {
            // Covered past the first start: the gaps inside the first turn may be covered
            // by the overlap too.
            let over = reach - TAU;
            let mut covered_to = over;
            largest = 0.0;
            for &(s, w) in iv.iter() {
                if s > covered_to {
                    largest = largest.max(s - covered_to);
                }
                covered_to = covered_to.max(s + w);
            }
        }
        largest
    }

    /// How many edge multisets a node of arcs `arcs` (non-decreasing, equal or disjoint)
    /// holds: the product over its distinct arcs of C(len + m − 1, m), m the arc's
    /// multiplicity (saturating).
    pub fn multisets(&self, arcs: &[u32]) -> u64 {
        let mut total = 1u64;
        let mut i = 0;
        while i < arcs.len() {
            let mut m = 1;
            while i + m < arcs.len() && arcs[i + m] == arcs[i] {
                m += 1;
            }
            let len = u64::from(self.arcs[arcs[i] as usize].len());
            total = total.saturating_mul(multichoose(len, m as u64));
            i += m;
        }
        total
    }
}

/// C(n + m − 1, m), saturating.
pub(crate) fn multichoose(n: u64, m: u64) -> u64 {
    let mut c = 1u128;
    for i in 0..m {
        c = c * u128::from(n + i) / u128::from(i + 1);
    }
    u64::try_from(c).unwrap_or(u64::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    /// Brute force: the largest gap of a fine sampling of the union (sampled every 1e-4 rad)
    /// is at most the computed one plus the step, and the computed gap is really uncovered.
    #[test]
    fn largest_gap_against_sampling() {
        let mut rng = Rng::new(0xa5c5_0001);
        for _ in 0..300 {
            let k = 1 + (rng.range(0.0, 4.0) as usize).min(3);
            let angles: Vec<Vec<f64>> = (0..k)
                .map(|_| {
                    let s = rng.range(-7.0, 7.0);
                    vec![s, s + rng.range(0.0, 2.5)]
                })
                .collect();
            let tau = vec![[0.0, 1.0]; k];
            let tree = ArcTree::new(&angles, &tau, 1.0);
            // The leaves are arcs of one edge each: find them.
            let leaves: Vec<u32> = (0..tree.arcs.len() as u32)
                .filter(|&i| tree.arcs[i as usize].kids.is_none())
                .collect();
            let g = tree.largest_gap(&leaves);
            let inside = |x: f64| {
                leaves.iter().any(|&i| {
                    let a = &tree.arcs[i as usize];
                    (x - a.start).rem_euclid(TAU) <= a.width + 1e-12
                })
            };
            let steps = 62_832;
            let mut run = 0usize;
            let mut best = 0usize;
            // Twice round so that a gap across 0 is one run.
            for s in 0..2 * steps {
                let x = s as f64 * TAU / steps as f64;
                if inside(x) {
                    run = 0;
                } else {
                    run += 1;
                    best = best.max(run.min(steps));
                }
            }
            let sampled = best as f64 * TAU / steps as f64;
            assert!(sampled <= g + 2e-4, "sampled gap {sampled} above {g}");
            assert!(g <= sampled + 2e-4, "gap {g} above the sampled {sampled}");
            // Every direction of every leaf's edge is inside its cover.
            for (e, a) in angles.iter().enumerate() {
                for &x in a {
                    assert!(inside(x), "edge {e} direction {x} outside");
                }
            }
        }
    }

    #[test]
    fn max_cos_against_sampling() {
        let mut rng = Rng::new(0xa5c5_0002);
        for _ in 0..500 {
            let start = rng.range(0.0, TAU);
            let width = rng.range(0.0, 4.0);
            let arc = Arc {
                lo: 0,
                hi: 1,
                start,
                width,
                tau: [0.0, 0.0],
                kids: None,
            };
            let phi = rng.range(-10.0, 10.0);
            let sampled = (0..=2000)
                .map(|i| (phi - start - width * i as f64 / 2000.0).cos())
                .fold(f64::NEG_INFINITY, f64::max);
            let got = arc.max_cos(phi);
            assert!(got >= sampled - 1e-12, "{got} below the sampled {sampled}");
            assert!(got <= sampled + 1e-5, "{got} above the sampled {sampled}");
        }
    }

    #[test]
    fn multiset_counts() {
        assert_eq!(multichoose(100, 4), 4_421_275);
        assert_eq!(multichoose(5, 1), 5);
        assert_eq!(multichoose(1, 3), 1);
    }
}
