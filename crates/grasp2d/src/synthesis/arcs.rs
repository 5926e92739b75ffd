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

/// The wrench families of a contact on one edge: per family, a force direction and the
/// interval of its torques.
pub(crate) type Families = Vec<(f64, [f64; 2])>;

/// The cover of one family of wrenches of an arc (frictionless: the contacts' wrenches; with
/// friction: the right, or the left, primitives): their force directions lie in
/// `[start, start + width]` (radians, `start` in [0, 2π); `width` ≥ 2π: any direction) and
/// their torques (physical units, before λ) in `tau`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cover {
    pub start: f64,
    pub width: f64,
    pub tau: [f64; 2],
}

impl Cover {
    /// max over the cover's directions α of cos(φ − α): 1 inside the interval, else the
    /// cosine of the angular distance to its nearer end (closed form).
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

/// One arc: the searched edges `order[lo..hi]` of its tree and the covers of their wrenches.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Arc {
    /// First place in the tree's order.
    pub lo: u32,
    /// One past the last.
    pub hi: u32,
    /// One cover per family (the first `families` are set).
    pub covers: [Cover; 2],
    pub families: usize,
    /// The two halves (None: a single edge).
    pub kids: Option<[u32; 2]>,
}

impl Arc {
    /// Edges in the arc.
    pub fn len(&self) -> u32 {
        self.hi - self.lo
    }

    /// The middle place.
    pub fn middle(&self) -> u32 {
        self.lo + (self.hi - self.lo - 1) / 2
    }

    /// The covers set.
    pub fn covers(&self) -> &[Cover] {
        &self.covers[..self.families]
    }
}

/// The smallest interval `[start, start + width]` of the circle holding every angle of `a`
/// (non-empty): the complement of their largest gap (a lone angle: width 0).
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

/// The covers of the wrenches of `group`'s edges, family by family, and how many families.
fn covers_of(group: &[u32], prims: &[Families]) -> ([Cover; 2], usize) {
    let families = prims[group[0] as usize].len().min(2);
    let mut out = [Cover {
        start: 0.0,
        width: 0.0,
        tau: [0.0, 0.0],
    }; 2];
    for (j, c) in out.iter_mut().enumerate().take(families) {
        let mut a: Vec<f64> = group.iter().map(|&e| prims[e as usize][j].0).collect();
        let (start, width) = cover(&mut a);
        let tau = group
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |m, &e| {
                let t = prims[e as usize][j].1;
                [m[0].min(t[0]), m[1].max(t[1])]
            });
        *c = Cover { start, width, tau };
    }
    (out, families)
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
    /// The tree over edges `0..n`: `prims[e]` the wrenches of a contact on edge e, per
    /// family (one frictionless, two with friction): a force direction and the interval of
    /// its torques. A group is split in two halves of the order along the boundary (the
    /// searched edges' order), unless ordering it by direction (round the circle from its
    /// cover's start) or by torque shrinks its larger half by [`CONTIGUITY`]: the size of a
    /// group is its covers' largest width plus λ times torque span. On a smooth outline the
    /// groups are its contiguous arcs; on a toothed or pixel-traced one, edges of one
    /// direction are grouped across the teeth.
    pub fn new(prims: &[Families], lambda: f64) -> Self {
        let n = prims.len();
        let mut tree = ArcTree {
            arcs: Vec::with_capacity(2 * n),
            root: 0,
            order: (0..n as u32).collect(),
        };
        let mut order = std::mem::take(&mut tree.order);
        tree.root = tree.build(&mut order, 0, prims, lambda);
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

    fn build(&mut self, group: &mut [u32], lo: u32, prims: &[Families], lambda: f64) -> u32 {
        let hi = lo + group.len() as u32;
        let (covers, families) = covers_of(group, prims);
        let kids = (group.len() > 1).then(|| {
            let start = covers[0].start;
            let mid_tau = |e: u32| {
                let t = prims[e as usize][0].1;
                0.5 * (t[0] + t[1])
            };
            // Each edge's direction key: its first direction, from the first cover's start.
            let key = |e: u32| (prims[e as usize][0].0 - start).rem_euclid(TAU);
            let size = |g: &[u32]| {
                let (c, f) = covers_of(g, prims);
                c[..f]
                    .iter()
                    .map(|c| c.width + lambda * (c.tau[1] - c.tau[0]))
                    .fold(0.0, f64::max)
            };
            let m = group.len() / 2;
            // Three orders tried (along the boundary, by direction, by torque).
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
                self.build(left, lo, prims, lambda),
                self.build(right, lo + m as u32, prims, lambda),
            ]
        });
        self.arcs.push(Arc {
            lo,
            hi,
            covers,
            families,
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
            for c in self.arcs[i as usize].covers() {
                let t = c.tau;
                top = top.max(t[1]);
                bottom = bottom.min(t[0]);
                scale = scale.max(t[0].abs()).max(t[1].abs());
            }
        }
        // u = ±(0, 0, 1): the largest torque either way.
        b = b.min((lambda * top).max(-lambda * bottom));
        for u in normals {
            let r = u[0].hypot(u[1]);
            let phi = u[1].atan2(u[0]);
            let mut m = f64::NEG_INFINITY;
            for &i in arcs {
                for c in self.arcs[i as usize].covers() {
                    let z = if u[2] >= 0.0 { c.tau[1] } else { c.tau[0] };
                    m = m.max(r * c.max_cos(phi) + lambda * u[2] * z);
                }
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
            for c in self.arcs[i as usize].covers() {
                if c.width >= TAU {
                    return 0.0;
                }
                iv[n] = (c.start, c.width);
                n += 1;
            }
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

    /// A tree over `n` random edges (one family: direction and torque interval).
    fn random_tree(rng: &mut Rng, n: usize) -> (ArcTree, Vec<Families>) {
        // Torques from 10⁻² to 1 of the forces: Q limited by the torques or by Q_f.
        let scale = rng.log_range(0.01, 1.0);
        let prims: Vec<Families> = (0..n)
            .map(|_| {
                let t = scale * rng.range(-1.0, 1.0);
                vec![(rng.range(-7.0, 7.0), [t, t + scale * rng.range(0.0, 0.05)])]
            })
            .collect();
        (ArcTree::new(&prims, 1.0), prims)
    }

    /// Every edge's direction and torque lie in the covers of every arc holding it, and the
    /// largest gap of a union of covers is the sampled one (every 10⁻⁴ rad, twice round).
    #[test]
    fn covers_hold_their_edges_and_gaps_match_sampling() {
        let mut rng = Rng::new(0xa5c5_0001);
        for case in 0..120 {
            let (tree, prims) = random_tree(&mut rng, 2 + case % 9);
            for a in &tree.arcs {
                for &e in &tree.order[a.lo as usize..a.hi as usize] {
                    let (x, t) = prims[e as usize][0];
                    let c = a.covers[0];
                    assert!((x - c.start).rem_euclid(TAU) <= c.width + 1e-12);
                    assert!(c.tau[0] <= t[0] && t[1] <= c.tau[1]);
                }
            }
            let k = 1 + rng.below(4);
            let arcs: Vec<u32> = (0..k).map(|_| rng.below(tree.arcs.len()) as u32).collect();
            let g = tree.largest_gap(&arcs);
            let steps = 62_832;
            let h = TAU / steps as f64;
            // Within a step of a cover (a cover may be a single direction).
            let inside = |x: f64| {
                arcs.iter().any(|&i| {
                    let c = tree.arcs[i as usize].covers[0];
                    let d = (x - c.start).rem_euclid(TAU);
                    d <= c.width + h || d >= TAU - h
                })
            };
            let (mut run, mut best) = (0usize, 0usize);
            for s in 0..2 * steps {
                if inside(s as f64 * TAU / steps as f64) {
                    run = 0;
                } else {
                    run += 1;
                    best = best.max(run.min(steps));
                }
            }
            let sampled = best as f64 * TAU / steps as f64;
            assert!(
                sampled <= g + 3.0 * h,
                "case {case}: sampled gap {sampled} above {g}"
            );
            assert!(
                g <= sampled + 3.0 * h,
                "case {case}: gap {g} above the sampled {sampled}"
            );
        }
    }

    /// The node bound is above Q of random frictionless grasps with one contact per arc
    /// (the contacts' own wrenches, Q by the general hull), along the facet normals of one
    /// of those grasps (tight when the arcs are small) and random unit directions.
    #[test]
    fn node_bound_above_sampled_grasps() {
        use crate::metrics::quality::{quality, quality_and_normals};
        let mut rng = Rng::new(0xa5c5_0003);
        let mut positive = 0;
        for case in 0..600 {
            let (tree, prims) = random_tree(&mut rng, 4 + case % 13);
            // Small arcs most often: leaves and their parents.
            let pick = |rng: &mut Rng| loop {
                let i = rng.below(tree.arcs.len());
                if tree.arcs[i].len() <= 2 || rng.next() < 0.2 {
                    return i as u32;
                }
            };
            let arcs: Vec<u32> = (0..4).map(|_| pick(&mut rng)).collect();
            let lambda = rng.range(0.3, 2.0);
            let sample = |rng: &mut Rng| -> Vec<Wrench> {
                arcs.iter()
                    .map(|&i| {
                        let a = tree.arcs[i as usize];
                        let e = tree.order[(a.lo + rng.below(a.len() as usize) as u32) as usize];
                        let (x, t) = prims[e as usize][0];
                        [x.cos(), x.sin(), lambda * rng.range(t[0], t[1])]
                    })
                    .collect()
            };
            let w0 = sample(&mut rng);
            let mut normals = Vec::new();
            let q0 = quality_and_normals(&w0, &mut normals).unwrap();
            if case % 2 == 0 {
                normals.push([0.6, 0.0, 0.8]);
            }
            let b = tree.bound(&arcs, lambda, &normals);
            assert!(q0 <= b, "case {case}: Q {q0} above the node bound {b}");
            for _ in 0..30 {
                let q = quality(&sample(&mut rng)).unwrap();
                positive += usize::from(q > 0.0);
                assert!(q <= b, "case {case}: Q {q} above the node bound {b}");
            }
        }
        assert!(positive > 300, "only {positive} force-closure samples");
    }

    /// Four single edges with one torque each: along the grasp's own facet normals the node
    /// bound is its Q (the support bound is tight at a point).
    #[test]
    fn node_bound_of_single_edges_is_their_q() {
        use crate::metrics::quality::quality_and_normals;
        let mut rng = Rng::new(0xa5c5_0004);
        let mut checked = 0;
        for _ in 0..1000 {
            let scale = rng.log_range(0.01, 1.0);
            let prims: Vec<Families> = (0..4)
                .map(|_| {
                    let t = scale * rng.range(-1.0, 1.0);
                    vec![(rng.range(-7.0, 7.0), [t, t])]
                })
                .collect();
            let tree = ArcTree::new(&prims, 1.0);
            let arcs: Vec<u32> = (0..tree.arcs.len() as u32)
                .filter(|&i| tree.arcs[i as usize].len() == 1)
                .collect();
            let w: Vec<Wrench> = prims
                .iter()
                .map(|p| [p[0].0.cos(), p[0].0.sin(), p[0].1[0]])
                .collect();
            let mut normals = Vec::new();
            let q = quality_and_normals(&w, &mut normals).unwrap();
            let b = tree.bound(&arcs, 1.0, &normals);
            assert!(q <= b);
            if q > 0.0 {
                checked += 1;
                assert!(b - q < 1e-9, "bound {b} above Q {q}");
            }
        }
        assert!(checked > 40, "only {checked} force-closure cases");
    }

    #[test]
    fn max_cos_against_sampling() {
        let mut rng = Rng::new(0xa5c5_0002);
        for _ in 0..500 {
            let start = rng.range(0.0, TAU);
            let width = rng.range(0.0, 4.0);
            let c = Cover {
                start,
                width,
                tau: [0.0, 0.0],
            };
            let phi = rng.range(-10.0, 10.0);
            let sampled = (0..=2000)
                .map(|i| (phi - start - width * i as f64 / 2000.0).cos())
                .fold(f64::NEG_INFINITY, f64::max);
            let got = c.max_cos(phi);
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
