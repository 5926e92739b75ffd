//! The exact convex hull of a set of wrenches (Quickhull with exact predicates), and the
//! distances from the origin to its facets: the machinery under the Ferrari–Canny quality
//! ([`crate::metrics::quality`], paper 000 eq. 1–2).
//!
//! # How P1 is built, and why this way
//!
//! N reaches a few hundred (the friction primitive wrenches of 200 contacts are 400
//! points), so Q is computed from the convex hull in O(N log N) expected time
//! (Quickhull: each facet keeps the points it sees, the furthest one is added next, the
//! visible region is found by walking from that facet). Every combinatorial decision —
//! "is p strictly above this facet", "is the origin strictly inside" — is an exact sign
//! of a 3×3 determinant (Shewchuk's adaptive predicates from the `robust` crate), so
//! duplicated points, coplanar points and an origin exactly on a facet are decided
//! exactly, not by a tolerance, and the hull is always a closed, consistently oriented
//! triangulated surface. Only the final distances are ordinary floating point.
//!
//! Before any predicate the points are scaled by a power of two (exact) so that the
//! largest coordinate is in [1, 2), which keeps the determinants from overflowing for any
//! finite input, and then rounded to multiples of 2^-250 (≈ 5·10^-76 of the largest
//! coordinate, far below any meaningful precision). The rounding is what makes the
//! predicates exact for *every* finite input: they are exact only while no product of
//! three coordinate differences underflows, and on that grid the smallest such product
//! is 2^-750, a normal number. Without it, inputs spanning 10^200 in magnitude gave
//! inexact signs and an inconsistent hull. The price is an absolute error of at most
//! about 2^-250 · max |coordinate| in Q, nothing for any physical grasp.

use crate::error::{Error, Result};
use crate::geometry::wrench::{cross3 as cross, dot3 as dot, norm3 as norm, sub3 as sub, Wrench};
use robust::{orient2d, orient3d, Coord, Coord3D};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

fn c3(p: Wrench) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// Exact sign (approximate magnitude) of det[a−d, b−d, c−d]: positive when `d` lies below
/// the plane of `a, b, c` (the side from which `a, b, c` appear clockwise).
pub(crate) fn orient(a: Wrench, b: Wrench, c: Wrench, d: Wrench) -> f64 {
    orient3d(c3(a), c3(b), c3(c), c3(d))
}

/// Exact test that three points are collinear (or coincide): all three coordinate-plane
/// projections of the triangle have zero signed area.
pub(crate) fn collinear(a: Wrench, b: Wrench, c: Wrench) -> bool {
    [(0, 1), (1, 2), (0, 2)].iter().all(|&(i, j)| {
        let p = |w: Wrench| Coord { x: w[i], y: w[j] };
        orient2d(p(a), p(b), p(c)) == 0.0
    })
}

/// Distance from the origin to the plane of a non-degenerate triangle.
///
/// The vertices are put in a canonical order first, so the answer does not depend on the
/// order they are given in (this makes `tetrahedron_quality` and `quality` agree
/// exactly). The normal is the cross product of the two edges at the vertex opposite the
/// longest edge: its rounding error relative to |n| = 2·area is ε·|u||v|/|n|, smallest
/// for the two shortest edges.
pub(crate) fn facet_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let mut v = [a, b, c];
    v.sort_by(|x, y| {
        x[0].total_cmp(&y[0])
            .then(x[1].total_cmp(&y[1]))
            .then(x[2].total_cmp(&y[2]))
    });
    let len2 = |i: usize, j: usize| {
        let d = sub(v[i], v[j]);
        dot(d, d)
    };
    let opposite = [len2(1, 2), len2(2, 0), len2(0, 1)];
    let mut k = 0;
    for i in 1..3 {
        if opposite[i] > opposite[k] {
            k = i;
        }
    }
    let o = v[k];
    let n = cross(sub(v[(k + 1) % 3], o), sub(v[(k + 2) % 3], o));
    let nn = norm(n);
    if nn > 0.0 && nn.is_finite() {
        (dot(n, o).abs() / nn).min(norm(o))
    } else {
        // Rounding flattened a nearly degenerate triangle: fall back to its line.
        affine_hull_distance(a, b, c)
    }
}

/// Distance from the origin to the affine hull of three collinear points (a line, or a
/// point when they coincide): the line through the two points furthest apart.
pub(crate) fn affine_hull_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let pairs = [(a, b), (b, c), (c, a)];
    let (p, q) = pairs
        .iter()
        .copied()
        .max_by(|x, y| {
            let dx = sub(x.1, x.0);
            let dy = sub(y.1, y.0);
            dot(dx, dx).total_cmp(&dot(dy, dy))
        })
        .unwrap_or((a, b));
    let d = sub(q, p);
    let dd = norm(d);
    if dd > 0.0 && dd.is_finite() {
        (norm(cross(p, d)) / dd).min(norm(p))
    } else {
        norm(p)
    }
}

/// 2^k for k in the normal exponent range.
fn pow2(k: i32) -> f64 {
    let k = k.clamp(-1022, 1023);
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Multiply by 2^k for any k in [-2044, 2046], in two exact-as-possible steps.
fn times_pow2(x: f64, k: i32) -> f64 {
    let h = k / 2;
    x * pow2(h) * pow2(k - h)
}

/// Exponent of the grid the scaled coordinates are rounded to (see the module docs).
const GRID_BITS: i32 = 250;

/// The points scaled by 2^-e so that the largest |coordinate| is in [1, 2), then rounded
/// to multiples of 2^-GRID_BITS: no predicate product overflows or underflows.
pub(crate) struct Scaled {
    pub(crate) points: Vec<Wrench>,
    exponent: i32,
    pub(crate) max_abs: f64,
}

impl Scaled {
    /// `None` when every coordinate is zero.
    pub(crate) fn new(w: &[Wrench]) -> Option<Self> {
        let max_abs = w.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
        if max_abs == 0.0 || !max_abs.is_finite() {
            return None;
        }
        let exponent = max_abs.log2().floor() as i32;
        let points = w
            .iter()
            .map(|p| p.map(|x| times_pow2(times_pow2(x, GRID_BITS - exponent).round(), -GRID_BITS)))
            .collect();
        Some(Scaled {
            points,
            exponent,
            max_abs,
        })
    }

    /// Back to the input's units.
    pub(crate) fn unscale(&self, d: f64) -> f64 {
        times_pow2(d, self.exponent)
    }

    /// Back to the input's units for a quantity of degree `k` (a volume: 3).
    pub(crate) fn unscale_degree(&self, d: f64, k: u32) -> f64 {
        (0..k).fold(d, |x, _| times_pow2(x, self.exponent))
    }
}

/// A triangle of the hull surface, vertices counter-clockwise seen from outside.
struct Face {
    v: [usize; 3],
    alive: bool,
    /// Points strictly above this face not yet added to the hull.
    outside: Vec<usize>,
}

/// A multiplicative hash for the edge map: the keys are small vertex indices, so
/// SipHash's protection against adversarial keys buys nothing and costs half the time.
#[derive(Default)]
struct EdgeHasher(u64);

impl Hasher for EdgeHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_usize(&mut self, i: usize) {
        self.write_u64(i as u64);
    }
    fn write_u64(&mut self, i: u64) {
        self.0 = (self.0.rotate_left(5) ^ i).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
}

/// The map from a directed edge (s, t) to the face it bounds. Up to [`DENSE_EDGES`] points it
/// is a dense n × n table (no hashing, no allocation per insert: most of the time of a small
/// hull went to the hash map); above, a hash map.
enum EdgeMap {
    Dense {
        n: usize,
        slots: Vec<usize>,
        len: usize,
    },
    Sparse(HashMap<(usize, usize), usize, BuildHasherDefault<EdgeHasher>>),
}

/// Largest point count with the dense edge table (64² slots of 8 bytes: 32 KiB).
const DENSE_EDGES: usize = 64;
const EMPTY: usize = usize::MAX;

impl EdgeMap {
    fn new(n: usize) -> Self {
        if n <= DENSE_EDGES {
            EdgeMap::Dense {
                n,
                slots: vec![EMPTY; n * n],
                len: 0,
            }
        } else {
            EdgeMap::Sparse(HashMap::with_capacity_and_hasher(6 * n, Default::default()))
        }
    }

    fn get(&self, e: &(usize, usize)) -> Option<&usize> {
        match self {
            EdgeMap::Dense { n, slots, .. } => slots.get(e.0 * n + e.1).filter(|&&f| f != EMPTY),
            EdgeMap::Sparse(m) => m.get(e),
        }
    }

    /// Insert; the previous face of the edge, if any.
    fn insert(&mut self, e: (usize, usize), face: usize) -> Option<usize> {
        match self {
            EdgeMap::Dense { n, slots, len } => {
                let slot = slots.get_mut(e.0 * *n + e.1)?;
                let old = std::mem::replace(slot, face);
                if old == EMPTY {
                    *len += 1;
                    None
                } else {
                    Some(old)
                }
            }
            EdgeMap::Sparse(m) => m.insert(e, face),
        }
    }

    fn remove(&mut self, e: &(usize, usize)) {
        match self {
            EdgeMap::Dense { n, slots, len } => {
                if let Some(slot) = slots.get_mut(e.0 * *n + e.1) {
                    if *slot != EMPTY {
                        *slot = EMPTY;
                        *len -= 1;
                    }
                }
            }
            EdgeMap::Sparse(m) => {
                m.remove(e);
            }
        }
    }

    #[cfg(test)]
    fn len(&self) -> usize {
        match self {
            EdgeMap::Dense { len, .. } => *len,
            EdgeMap::Sparse(m) => m.len(),
        }
    }

    #[cfg(test)]
    fn keys(&self) -> Vec<(usize, usize)> {
        match self {
            EdgeMap::Dense { n, slots, .. } => (0..n * n)
                .filter(|&i| slots[i] != EMPTY)
                .map(|i| (i / n, i % n))
                .collect(),
            EdgeMap::Sparse(m) => m.keys().copied().collect(),
        }
    }

    #[cfg(test)]
    fn contains_key(&self, e: &(usize, usize)) -> bool {
        self.get(e).is_some()
    }
}

/// The hull surface: triangles and the map from each directed edge to its triangle.
pub(crate) struct Hull {
    faces: Vec<Face>,
    edges: EdgeMap,
}

fn inconsistent(what: &str) -> Error {
    Error::Solver(format!(
        "convex hull of the wrenches is inconsistent: {what}"
    ))
}

impl Hull {
    /// The hull of `pts`, or `None` when they are coplanar (P1 has no interior).
    pub(crate) fn build(pts: &[Wrench]) -> Result<Option<Hull>> {
        let Some(simplex) = initial_simplex(pts) else {
            return Ok(None);
        };
        let [i0, i1, i2, i3] = simplex;
        let mut hull = Hull {
            faces: Vec::with_capacity(2 * pts.len()),
            edges: EdgeMap::new(pts.len()),
        };
        // Orient each face of the tetrahedron so the opposite vertex is below it.
        for (face, opp) in [
            ([i0, i1, i2], i3),
            ([i0, i1, i3], i2),
            ([i0, i2, i3], i1),
            ([i1, i2, i3], i0),
        ] {
            let [a, b, c] = face;
            let v = if orient(pts[a], pts[b], pts[c], pts[opp]) > 0.0 {
                [a, b, c]
            } else {
                [a, c, b]
            };
            hull.add_face(v)?;
        }
        for (i, &p) in pts.iter().enumerate() {
            if simplex.contains(&i) {
                continue;
            }
            if let Some(f) = (0..4).find(|&f| hull.sees(f, pts, p)) {
                hull.faces[f].outside.push(i);
            }
        }

        let mut pending: Vec<usize> = (0..4).collect();
        // Per-face marks for the visibility walk: (round, visible).
        let mut mark: Vec<(usize, bool)> = Vec::new();
        // Work lists of one step, kept across steps (no allocation per added point).
        let mut visible: Vec<usize> = Vec::new();
        let mut horizon: Vec<(usize, usize)> = Vec::new();
        let mut orphans: Vec<usize> = Vec::new();
        let mut round = 0;
        while let Some(f) = pending.pop() {
            if !hull.faces[f].alive || hull.faces[f].outside.is_empty() {
                continue;
            }
            round += 1;
            // The outside point furthest above f (|orient| ∝ distance for a fixed face).
            let [a, b, c] = hull.faces[f].v;
            let mut best = (0, f64::INFINITY);
            for (slot, &i) in hull.faces[f].outside.iter().enumerate() {
                let o = orient(pts[a], pts[b], pts[c], pts[i]);
                if o < best.1 {
                    best = (slot, o);
                }
            }
            let apex = hull.faces[f].outside.swap_remove(best.0);
            let p = pts[apex];

            // Walk the faces that see the apex; the boundary of that region is the horizon.
            mark.resize(hull.faces.len(), (0, false));
            mark[f] = (round, true);
            visible.clear();
            visible.push(f);
            horizon.clear();
            let mut k = 0;
            while k < visible.len() {
                let g = visible[k];
                k += 1;
                let v = hull.faces[g].v;
                for e in 0..3 {
                    let (s, t) = (v[e], v[(e + 1) % 3]);
                    let nb = *hull
                        .edges
                        .get(&(t, s))
                        .ok_or_else(|| inconsistent("open edge"))?;
                    let seen = if mark[nb].0 == round {
                        mark[nb].1
                    } else {
                        let sees = hull.sees(nb, pts, p);
                        mark[nb] = (round, sees);
                        if sees {
                            visible.push(nb);
                        }
                        sees
                    };
                    if !seen {
                        horizon.push((s, t));
                    }
                }
            }

            // Replace the visible region by the cone from the apex over the horizon.
            orphans.clear();
            for &g in &visible {
                let v = hull.faces[g].v;
                for e in 0..3 {
                    hull.edges.remove(&(v[e], v[(e + 1) % 3]));
                }
                hull.faces[g].alive = false;
                orphans.append(&mut hull.faces[g].outside);
            }
            let first_new = hull.faces.len();
            for &(s, t) in &horizon {
                hull.add_face([s, t, apex])?;
            }
            let new_faces = first_new..hull.faces.len();
            // A point above a removed face is inside the new hull or above a new face.
            for &i in &orphans {
                if let Some(g) = new_faces.clone().find(|&g| hull.sees(g, pts, pts[i])) {
                    hull.faces[g].outside.push(i);
                }
            }
            pending.extend(new_faces);
        }
        Ok(Some(hull))
    }

    fn add_face(&mut self, v: [usize; 3]) -> Result<()> {
        let id = self.faces.len();
        for e in 0..3 {
            if self.edges.insert((v[e], v[(e + 1) % 3]), id).is_some() {
                return Err(inconsistent("edge used twice"));
            }
        }
        self.faces.push(Face {
            v,
            alive: true,
            outside: Vec::new(),
        });
        Ok(())
    }

    /// Whether `p` is strictly above face `f` (exact).
    fn sees(&self, f: usize, pts: &[Wrench], p: Wrench) -> bool {
        let [a, b, c] = self.faces[f].v;
        orient(pts[a], pts[b], pts[c], p) < 0.0
    }

    fn alive_faces(&self) -> impl Iterator<Item = &Face> {
        self.faces.iter().filter(|f| f.alive)
    }

    /// The facets as vertex indices, counter-clockwise seen from outside (a point `p` is
    /// strictly outside the facet's plane exactly when `orient(a, b, c, p) < 0`).
    pub(crate) fn facets(&self) -> Vec<[usize; 3]> {
        self.alive_faces().map(|f| f.v).collect()
    }

    /// Distance from the origin to the nearest facet, `None` unless the origin is
    /// strictly below every face (strictly inside the hull; decided exactly).
    pub(crate) fn origin_distance(&self, pts: &[Wrench]) -> Option<f64> {
        let mut q = f64::INFINITY;
        for face in self.alive_faces() {
            let [a, b, c] = face.v.map(|i| pts[i]);
            if orient(a, b, c, [0.0; 3]) <= 0.0 {
                return None;
            }
            q = q.min(facet_distance(a, b, c));
        }
        q.is_finite().then_some(q)
    }
}

/// Four points spanning a tetrahedron of non-zero volume (decided exactly), chosen far
/// apart so that Quickhull starts with a large hull; `None` when all points are coplanar.
fn initial_simplex(pts: &[Wrench]) -> Option<[usize; 4]> {
    let n = pts.len();
    let lex = |x: &Wrench, y: &Wrench| {
        x[0].total_cmp(&y[0])
            .then(x[1].total_cmp(&y[1]))
            .then(x[2].total_cmp(&y[2]))
    };
    let i0 = (0..n).min_by(|&i, &j| lex(&pts[i], &pts[j]))?;
    let p0 = pts[i0];
    let i1 = (0..n).filter(|&i| pts[i] != p0).max_by(|&i, &j| {
        let di = sub(pts[i], p0);
        let dj = sub(pts[j], p0);
        dot(di, di).total_cmp(&dot(dj, dj))
    })?;
    let p1 = pts[i1];
    let d01 = sub(p1, p0);
    // Each predicate once per point, and never on the chosen points themselves (an exact zero
    // is the adaptive predicates' slowest case).
    let mut i2 = None;
    let mut best = f64::NEG_INFINITY;
    for (i, &p) in pts.iter().enumerate() {
        if i == i0 || i == i1 || collinear(p0, p1, p) {
            continue;
        }
        // `>=`: the last of equal candidates, as `max_by` picked before.
        let c = norm(cross(d01, sub(p, p0)));
        if c >= best || i2.is_none() {
            best = c;
            i2 = Some(i);
        }
    }
    let i2 = i2?;
    let p2 = pts[i2];
    let mut i3 = None;
    let mut best = 0.0;
    for (i, &p) in pts.iter().enumerate() {
        if i == i0 || i == i1 || i == i2 {
            continue;
        }
        let o = orient(p0, p1, p2, p).abs();
        if o > 0.0 && o >= best {
            best = o;
            i3 = Some(i);
        }
    }
    let i3 = i3?;
    Some([i0, i1, i2, i3])
}

/// Check the surface of the hull of `pts` (scaled first): closed (every directed edge has
/// its twin), Euler V − E + F = 2, every point below or on every face.
#[cfg(test)]
pub(crate) fn assert_valid_hull(pts: &[Wrench]) {
    let scaled = Scaled::new(pts).unwrap();
    let p = &scaled.points;
    let hull = Hull::build(p).unwrap().unwrap();
    let faces: Vec<_> = hull.alive_faces().collect();
    assert_eq!(hull.edges.len(), 3 * faces.len());
    for (s, t) in hull.edges.keys() {
        assert!(hull.edges.contains_key(&(t, s)));
    }
    let mut verts: Vec<usize> = faces.iter().flat_map(|f| f.v).collect();
    verts.sort();
    verts.dedup();
    let e = hull.edges.len() / 2;
    assert_eq!(verts.len() as i64 - e as i64 + faces.len() as i64, 2);
    for f in &faces {
        let [a, b, c] = f.v.map(|i| p[i]);
        for &q in p.iter() {
            assert!(orient(a, b, c, q) >= 0.0);
        }
    }
}
