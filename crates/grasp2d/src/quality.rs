//! The Ferrari–Canny quality Q (paper 000, section 2, eq. 1–2) and its force-subspace
//! bound Q_f (eq. 12, Lemma 1).
//!
//! With the total applied force bounded (Σβ_i ≤ 1), the wrenches a grasp can apply fill
//! the polytope P1 = ConvexHull(ω_1, …, ω_N) (eq. 1), and the quality is the norm of the
//! smallest wrench on its boundary, Q = min_{ω ∈ ∂P1} ‖ω‖ (eq. 2): the radius of the
//! largest ball centred at the origin inside P1, i.e. the distance from the origin to
//! the nearest facet. It is only meaningful for a force-closure grasp (origin strictly
//! inside P1); otherwise Q = 0 here.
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
use crate::wrench::Wrench;
use robust::{orient2d, orient3d, Coord, Coord3D};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

/// The Ferrari–Canny quality Q of a grasp with contact wrenches `wrenches` (eq. 1–2).
///
/// Q is the distance from the origin to the nearest facet of P1 = ConvexHull(ω_i) when
/// the origin is strictly inside P1 (the grasp is force-closure), and 0 otherwise. Fewer
/// than four wrenches, or wrenches that are all coplanar (P1 flat), give 0; so does an
/// origin exactly on a facet (decided exactly). Duplicated wrenches are harmless.
///
/// The wrenches are `(f_x, f_y, λτ)`: the caller applies λ (section 2.1).
///
/// # Errors
/// A non-finite component gives [`Error::InvalidInput`] naming `wrenches[i]`. An
/// internal inconsistency of the hull (which exact predicates rule out) would give
/// [`Error::Solver`] rather than a panic.
pub fn quality(wrenches: &[Wrench]) -> Result<f64> {
    for (i, w) in wrenches.iter().enumerate() {
        if !w.iter().all(|x| x.is_finite()) {
            return Err(Error::invalid(
                format!("wrenches[{i}]"),
                format!("must have finite components, got {w:?}"),
            ));
        }
    }
    if wrenches.len() < 4 {
        return Ok(0.0);
    }
    let Some(scaled) = Scaled::new(wrenches) else {
        return Ok(0.0); // all zero
    };
    let pts = &scaled.points;
    let Some(hull) = Hull::build(pts)? else {
        return Ok(0.0); // flat P1 cannot contain the origin strictly
    };
    // A ball centred at the origin inside P1 ⊂ [−M, M]³ has radius ≤ M: the clamp only
    // guards the last rounding against overflow.
    Ok(hull
        .origin_distance(pts)
        .map_or(0.0, |q| scaled.unscale(q).min(scaled.max_abs)))
}

/// Distances from the origin to the planes of the four faces of the tetrahedron
/// conv{w_0, …, w_3}; entry `i` is the face opposite vertex `w[i]`.
///
/// These are the face distances D of eq. 3 (unsigned, as there). A degenerate face
/// (three collinear or coincident points, no plane) gets the distance to the line or
/// point they span instead, so every input finite gives a finite answer; a non-finite
/// component gives NaN entries.
pub fn tetrahedron_faces(w: &[Wrench; 4]) -> [f64; 4] {
    if !w.iter().flatten().all(|x| x.is_finite()) {
        return [f64::NAN; 4];
    }
    let Some(scaled) = Scaled::new(w) else {
        return [0.0; 4];
    };
    let p = &scaled.points;
    let mut out = [0.0; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let [a, b, c] = opposite_face(i);
        let d = if collinear(p[a], p[b], p[c]) {
            affine_hull_distance(p[a], p[b], p[c])
        } else {
            facet_distance(p[a], p[b], p[c])
        };
        *o = scaled.unscale(d);
    }
    out
}

/// The Ferrari–Canny quality of four wrenches (eq. 2 for N = 4, the case of paper 000):
/// the smallest of the four [`tetrahedron_faces`] distances when the origin is strictly
/// inside the tetrahedron (decided exactly), 0 otherwise (flat tetrahedron, origin
/// outside or on its boundary, or a non-finite component). Equal to [`quality`] on the
/// same four wrenches, bit for bit.
pub fn tetrahedron_quality(w: &[Wrench; 4]) -> f64 {
    if !w.iter().flatten().all(|x| x.is_finite()) {
        return 0.0;
    }
    let Some(scaled) = Scaled::new(w) else {
        return 0.0;
    };
    let p = &scaled.points;
    let volume = orient(p[0], p[1], p[2], p[3]);
    if volume == 0.0 {
        return 0.0;
    }
    let mut q = f64::INFINITY;
    for i in 0..4 {
        let [a, b, c] = opposite_face(i);
        // The origin must be strictly on the same side of each face as the opposite vertex.
        let side_vertex = orient(p[a], p[b], p[c], p[i]);
        let side_origin = orient(p[a], p[b], p[c], [0.0; 3]);
        if side_origin == 0.0 || (side_origin > 0.0) != (side_vertex > 0.0) {
            return 0.0;
        }
        q = q.min(facet_distance(p[a], p[b], p[c]));
    }
    scaled.unscale(q).min(scaled.max_abs)
}

// ---------------------------------------------------------------------------------------
// Geometry helpers
// ---------------------------------------------------------------------------------------

/// The face of a tetrahedron opposite vertex `i`.
fn opposite_face(i: usize) -> [usize; 3] {
    match i {
        0 => [1, 2, 3],
        1 => [0, 2, 3],
        2 => [0, 1, 3],
        _ => [0, 1, 2],
    }
}

fn c3(p: Wrench) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

/// Exact sign (approximate magnitude) of det[a−d, b−d, c−d]: positive when `d` lies below
/// the plane of `a, b, c` (the side from which `a, b, c` appear clockwise).
fn orient(a: Wrench, b: Wrench, c: Wrench, d: Wrench) -> f64 {
    orient3d(c3(a), c3(b), c3(c), c3(d))
}

/// Exact test that three points are collinear (or coincide): all three coordinate-plane
/// projections of the triangle have zero signed area.
fn collinear(a: Wrench, b: Wrench, c: Wrench) -> bool {
    [(0, 1), (1, 2), (0, 2)].iter().all(|&(i, j)| {
        let p = |w: Wrench| Coord { x: w[i], y: w[j] };
        orient2d(p(a), p(b), p(c)) == 0.0
    })
}

fn sub(a: Wrench, b: Wrench) -> Wrench {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: Wrench, b: Wrench) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: Wrench, b: Wrench) -> Wrench {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: Wrench) -> f64 {
    dot(a, a).sqrt()
}

/// Distance from the origin to the plane of a non-degenerate triangle.
///
/// The vertices are put in a canonical order first, so the answer does not depend on the
/// order they are given in (this makes [`tetrahedron_quality`] and [`quality`] agree
/// exactly). The normal is the cross product of the two edges at the vertex opposite the
/// longest edge: its rounding error relative to |n| = 2·area is ε·|u||v|/|n|, smallest
/// for the two shortest edges.
fn facet_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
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
fn affine_hull_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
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
struct Scaled {
    points: Vec<Wrench>,
    exponent: i32,
    max_abs: f64,
}

impl Scaled {
    /// `None` when every coordinate is zero.
    fn new(w: &[Wrench]) -> Option<Self> {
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
    fn unscale(&self, d: f64) -> f64 {
        times_pow2(d, self.exponent)
    }
}

// ---------------------------------------------------------------------------------------
// The convex hull (Quickhull with exact predicates)
// ---------------------------------------------------------------------------------------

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

type EdgeMap = HashMap<(usize, usize), usize, BuildHasherDefault<EdgeHasher>>;

/// The hull surface: triangles and the map from each directed edge to its triangle.
struct Hull {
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
    fn build(pts: &[Wrench]) -> Result<Option<Hull>> {
        let Some(simplex) = initial_simplex(pts) else {
            return Ok(None);
        };
        let [i0, i1, i2, i3] = simplex;
        let mut hull = Hull {
            faces: Vec::with_capacity(2 * pts.len()),
            edges: EdgeMap::with_capacity_and_hasher(6 * pts.len(), Default::default()),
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
            let mut visible = vec![f];
            let mut horizon: Vec<(usize, usize)> = Vec::new();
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
            let mut orphans: Vec<usize> = Vec::new();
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
            for i in orphans {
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

    /// Distance from the origin to the nearest facet, `None` unless the origin is
    /// strictly below every face (strictly inside the hull; decided exactly).
    fn origin_distance(&self, pts: &[Wrench]) -> Option<f64> {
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
    let i2 = (0..n)
        .filter(|&i| !collinear(p0, p1, pts[i]))
        .max_by(|&i, &j| {
            let ci = norm(cross(d01, sub(pts[i], p0)));
            let cj = norm(cross(d01, sub(pts[j], p0)));
            ci.total_cmp(&cj)
        })?;
    let p2 = pts[i2];
    let i3 = (0..n)
        .filter(|&i| orient(p0, p1, p2, pts[i]) != 0.0)
        .max_by(|&i, &j| {
            let oi = orient(p0, p1, p2, pts[i]).abs();
            let oj = orient(p0, p1, p2, pts[j]).abs();
            oi.total_cmp(&oj)
        })?;
    Some([i0, i1, i2, i3])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{fourth_finger_examples, PAPER_EDGES};
    use crate::wrench::wrench;
    use std::f64::consts::PI;

    /// Check the surface: closed (every directed edge has its twin), Euler V − E + F = 2,
    /// every input point below or on every face.
    fn check_hull(pts: &[Wrench]) {
        let scaled = Scaled::new(pts).unwrap();
        let p = &scaled.points;
        let hull = Hull::build(p).unwrap().unwrap();
        let faces: Vec<_> = hull.alive_faces().collect();
        assert_eq!(hull.edges.len(), 3 * faces.len());
        for &(s, t) in hull.edges.keys() {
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

    fn cube() -> Vec<Wrench> {
        let mut v = Vec::new();
        for x in [-1.0, 1.0] {
            for y in [-1.0, 1.0] {
                for z in [-1.0, 1.0] {
                    v.push([x, y, z]);
                }
            }
        }
        v
    }

    #[test]
    fn cube_has_quality_one() {
        let c = cube();
        assert_eq!(quality(&c).unwrap(), 1.0);
        check_hull(&c);
        // Extra points inside, on faces, on edges and duplicated change nothing.
        let mut more = c.clone();
        more.extend([
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.5, -1.0, 0.25],
        ]);
        more.extend(c.iter().copied());
        assert_eq!(quality(&more).unwrap(), 1.0);
        check_hull(&more);
    }

    #[test]
    fn regular_octahedron() {
        let o = [
            [1.0, 0.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, 1.0],
            [0.0, 0.0, -1.0],
        ];
        let q = quality(&o).unwrap();
        assert!((q - 1.0 / 3f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn shifted_cube_and_origin_on_face() {
        // Origin on the face x = −1 of the cube shifted by +1 in x: Q = 0 exactly.
        let shifted: Vec<Wrench> = cube().iter().map(|p| [p[0] + 1.0, p[1], p[2]]).collect();
        assert_eq!(quality(&shifted).unwrap(), 0.0);
        // Shifted by 0.5: the nearest face is at 0.5.
        let half: Vec<Wrench> = cube().iter().map(|p| [p[0] + 0.5, p[1], p[2]]).collect();
        assert_eq!(quality(&half).unwrap(), 0.5);
        // Origin on an edge and at a vertex.
        let edge: Vec<Wrench> = cube()
            .iter()
            .map(|p| [p[0] + 1.0, p[1] + 1.0, p[2]])
            .collect();
        assert_eq!(quality(&edge).unwrap(), 0.0);
        let vertex: Vec<Wrench> = cube()
            .iter()
            .map(|p| [p[0] + 1.0, p[1] + 1.0, p[2] + 1.0])
            .collect();
        assert_eq!(quality(&vertex).unwrap(), 0.0);
    }

    #[test]
    fn degenerate_inputs_give_zero() {
        assert_eq!(quality(&[]).unwrap(), 0.0);
        assert_eq!(quality(&[[1.0, 0.0, 0.0]; 3]).unwrap(), 0.0);
        assert_eq!(quality(&[[0.0; 3]; 10]).unwrap(), 0.0);
        assert_eq!(quality(&[[1.0, 2.0, 3.0]; 10]).unwrap(), 0.0);
        // Collinear, and coplanar through the origin.
        let line: Vec<Wrench> = (0..10).map(|i| [i as f64 - 5.0, 0.0, 0.0]).collect();
        assert_eq!(quality(&line).unwrap(), 0.0);
        let plane: Vec<Wrench> = (0..20)
            .map(|i| {
                let t = i as f64;
                [t.cos(), t.sin(), 0.0]
            })
            .collect();
        assert_eq!(quality(&plane).unwrap(), 0.0);
    }

    #[test]
    fn non_finite_is_an_error_naming_the_wrench() {
        let mut w = cube();
        w[5][2] = f64::NAN;
        let e = quality(&w).unwrap_err();
        assert!(e.to_string().starts_with("wrenches[5]"), "{e}");
        w[5][2] = 0.0;
        w[2][0] = f64::NEG_INFINITY;
        assert!(quality(&w)
            .unwrap_err()
            .to_string()
            .starts_with("wrenches[2]"));
    }

    #[test]
    fn extreme_magnitudes_do_not_overflow() {
        for s in [1e-300, 1e-150, 1e150, 1e300, f64::MAX / 2.0] {
            let w: Vec<Wrench> = cube().iter().map(|p| p.map(|x| x * s)).collect();
            let q = quality(&w).unwrap();
            assert!((q / s - 1.0).abs() < 1e-12, "{s}: {q}");
            let t: [Wrench; 4] = [[s, 0.0, -s], [-s, s, -s], [-s, -s, -s], [0.0, 0.0, s]];
            assert_eq!(tetrahedron_quality(&t), quality(&t).unwrap());
            assert!(tetrahedron_quality(&t) > 0.0);
        }
        let huge = [
            [f64::MAX, 0.0, 0.0],
            [-f64::MAX, f64::MAX, 0.0],
            [-f64::MAX, -f64::MAX, f64::MAX],
            [0.0, 0.0, -f64::MAX],
        ];
        let q = quality(&huge).unwrap();
        assert!(q.is_finite() && q > 0.0);
    }

    /// Found by the property tests: 10^92 next to 10^287 made the unrounded predicates
    /// inexact and the hull inconsistent.
    #[test]
    fn wide_dynamic_range_regression() {
        let w = [
            [3.015937980458761e113, -2.3132803330904456e201, 0.0],
            [-4.472448790734096e157, 0.0, 2.1644855542398e287],
            [9.640264082879842e91, 0.0, 0.0],
            [0.0, 0.0, -3.093494709665387e210],
            [0.0, 0.0, 2.1876920232466493e176],
            [0.0, 2.113422596005628e269, 0.0],
        ];
        // On the 2^-250 grid the x extent (≤ 10^158 against 10^287) vanishes: P1 is flat
        // and Q = 0, within the documented absolute error of 2^-250 · max |coordinate|.
        assert_eq!(quality(&w).unwrap(), 0.0);
        let stretched: Vec<Wrench> = w.iter().map(|p| [p[0] * 1e125, p[1], p[2]]).collect();
        let q = quality(&stretched).unwrap();
        assert!(q.is_finite() && q >= 0.0);
        check_hull(&stretched);
    }

    #[test]
    fn tetrahedron_faces_and_quality() {
        // The corner tetrahedron shifted so the origin is inside.
        let w = [
            [-0.25, -0.25, -0.25],
            [0.75, -0.25, -0.25],
            [-0.25, 0.75, -0.25],
            [-0.25, -0.25, 0.75],
        ];
        let f = tetrahedron_faces(&w);
        let slanted = (0.75 - 0.5) / 3f64.sqrt();
        assert!((f[0] - slanted).abs() < 1e-15);
        for d in &f[1..] {
            assert!((d - 0.25).abs() < 1e-15);
        }
        let q = tetrahedron_quality(&w);
        assert!((q - slanted).abs() < 1e-15);
        assert_eq!(q, quality(&w).unwrap());
        // Origin outside: faces still defined, quality 0.
        let out = w.map(|p| [p[0] + 1.0, p[1], p[2]]);
        assert_eq!(tetrahedron_quality(&out), 0.0);
        assert!(tetrahedron_faces(&out).iter().all(|d| d.is_finite()));
        // Degenerate: collinear face → distance to its line; all equal → that point.
        let flat = [
            [1.0, 1.0, 0.0],
            [2.0, 1.0, 0.0],
            [3.0, 1.0, 0.0],
            [0.0, 0.0, 5.0],
        ];
        assert_eq!(tetrahedron_faces(&flat)[3], 1.0);
        assert_eq!(tetrahedron_quality(&flat), 0.0);
        let same = [[3.0, 4.0, 0.0]; 4];
        assert_eq!(tetrahedron_faces(&same), [5.0; 4]);
        assert_eq!(tetrahedron_quality(&same), 0.0);
        let nan = [
            [f64::NAN, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        assert_eq!(tetrahedron_quality(&nan), 0.0);
        assert!(tetrahedron_faces(&nan).iter().all(|d| d.is_nan()));
    }

    /// Paper 000, section 4: Q at the printed optimum, and Lemma 1 (Q ≤ Q_f) with the printed Q_f.
    #[test]
    fn paper_examples() {
        for ex in fourth_finger_examples() {
            let mut w = [[0.0; 3]; 4];
            let mut alphas = [0.0; 4];
            for k in 0..3 {
                alphas[k] = PAPER_EDGES[ex.finger_edges[k]].alpha;
                w[k] = wrench(alphas[k], ex.tau[k], 1.0);
            }
            alphas[3] = PAPER_EDGES[ex.fourth_edge].alpha;
            w[3] = wrench(alphas[3], ex.tau_opt, 1.0);
            let q = quality(&w).unwrap();
            assert_eq!(q, tetrahedron_quality(&w));
            assert!(
                (q - ex.quality).abs() < 2e-3,
                "{}: Q = {q}, printed {}",
                ex.name,
                ex.quality
            );
            let qf = crate::force_space::q_f(&alphas);
            assert!(q <= qf);
            if !ex.degenerate {
                assert!(
                    (qf - ex.q_f).abs() < 2e-3,
                    "{}: Q_f = {qf}, printed {}",
                    ex.name,
                    ex.q_f
                );
            }
        }
    }

    #[test]
    fn many_points_on_a_sphere() {
        // A Fibonacci sphere: every point is a hull vertex; Q → 1 as N grows.
        let n = 400;
        let pts: Vec<Wrench> = (0..n)
            .map(|i| {
                let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
                let r = (1.0 - z * z).sqrt();
                let t = i as f64 * PI * (3.0 - 5f64.sqrt());
                [r * t.cos(), r * t.sin(), z]
            })
            .collect();
        check_hull(&pts);
        let q = quality(&pts).unwrap();
        assert!(q > 0.98 && q < 1.0, "{q}");
    }
}
