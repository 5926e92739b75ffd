//! The exact force-closure decision of a set of double-precision wrenches: is the origin
//! strictly inside their convex hull P1? No tolerance and no LP decide it.
//!
//! # How
//!
//! The wrenches are scaled by a power of two (exact) and put on the grid of
//! [`crate::geometry::hull`], and the exact Quickhull is built on them; every combinatorial
//! step is an exact sign (Shewchuk's adaptive predicates, `robust`'s `orient3d`):
//!
//! * full-dimensional P1: force closure iff `orient(a, b, c, 0) > 0` for every facet — the
//!   origin strictly below every facet plane;
//! * flat P1 (all wrenches coplanar, collinear or equal — decided exactly by the same
//!   predicates): P1 has no interior, so never force closure.
//!
//! The decision is exact for the given doubles whenever the grid rounding is lossless, which
//! holds unless some nonzero component is below about 2⁻¹⁹⁷ ≈ 5·10⁻⁶⁰ of the largest one.
//! When it is not, each wrench moved by less than 2⁻²⁵⁰ of the largest component, so the
//! decision can differ from the exact one only with the origin that close to ∂P1, which is
//! far inside the `uncertain` band below (and the answer says `uncertain`).
//!
//! # Q, accurately
//!
//! Q is the distance from the origin to the nearest facet plane, |det[a b c]| / ‖(b−a)×(c−a)‖.
//! Both the determinant and the three components of the normal are computed exactly (error-free
//! products and sums, Shewchuk's expansions) and rounded once, so Q has a relative error of a
//! few units in the last place even for a thin P1 where the origin is 10⁻¹⁶ of the scale from a
//! facet — where the plain floating-point formula has no correct digit.
//!
//! # `uncertain`
//!
//! One meaning: the origin is within [`crate::tolerances::DECISION_PERTURBATION`] × s of the
//! boundary of P1, s the largest wrench norm. Then moving each wrench by less than that fraction
//! of s can change the decision (translate the wrenches towards the nearest boundary point; or,
//! for a flat P1 of at least four wrenches, thicken it around the origin), and conversely a
//! decision with the origin further from ∂P1 survives every such perturbation (the hull moves
//! by at most the largest displacement). For a force-closure grasp that distance is Q; otherwise
//! it is the distance from the origin to P1 (0 on its boundary). Fewer than four wrenches can
//! never be force closure, whatever the perturbation: never uncertain.

use crate::error::Result;
use crate::geometry::hull::{collinear, orient, Hull, Scaled};
use crate::geometry::wrench::{dot3 as dot, norm3 as norm, sub3 as sub, Wrench};
use crate::tolerances::DECISION_PERTURBATION;
use robust::{orient2d, Coord};

/// The exact decision on a set of wrenches (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// The origin is strictly inside the convex hull of the wrenches (exact).
    pub force_closure: bool,
    /// The Ferrari–Canny Q: the distance from the origin to the nearest facet plane when
    /// force closure (accurate to a few ulps; rounded up to the smallest positive double if it
    /// would underflow), else 0. Positive exactly when `force_closure`.
    pub quality: f64,
    /// Distance from the origin to the boundary of P1: Q when force closure, else the distance
    /// from the origin to P1 (0 when on it). Floating point, for `uncertain` only.
    pub boundary_distance: f64,
    /// The decision would change under a relative perturbation of the wrenches of
    /// [`DECISION_PERTURBATION`] (module docs).
    pub uncertain: bool,
}

/// Check a set of wrenches (the one rule, [`crate::metrics::closure::validate`]).
pub use crate::metrics::closure::validate;

/// The exact hull of a validated set of wrenches, on its scaled points: `None` when flat.
pub(crate) struct WrenchHull {
    pub(crate) scaled: Scaled,
    /// Outward-oriented facets (see [`Hull::facets`]); empty when P1 is flat.
    pub(crate) facets: Vec<[usize; 3]>,
}

impl WrenchHull {
    /// `None` when every component is zero.
    pub(crate) fn new(w: &[Wrench]) -> Result<Option<Self>> {
        let Some(scaled) = Scaled::new(w) else {
            return Ok(None);
        };
        let facets = match Hull::build(&scaled.points)? {
            Some(h) => h.facets(),
            None => Vec::new(),
        };
        Ok(Some(WrenchHull { scaled, facets }))
    }

    /// Whether the origin is strictly inside (exact; false for a flat P1).
    pub(crate) fn origin_inside(&self) -> bool {
        let p = &self.scaled.points;
        !self.facets.is_empty()
            && self
                .facets
                .iter()
                .all(|f| orient(p[f[0]], p[f[1]], p[f[2]], [0.0; 3]) > 0.0)
    }

    /// Q in the input's unit, assuming [`Self::origin_inside`].
    pub(crate) fn quality(&self) -> f64 {
        let p = &self.scaled.points;
        let q = self
            .facets
            .iter()
            .map(|f| exact_plane_distance(p[f[0]], p[f[1]], p[f[2]]))
            .fold(f64::INFINITY, f64::min);
        self.scaled.unscale(q).min(self.scaled.max_abs)
    }

    /// Distance from the origin to P1 (floating point), in the input's unit.
    pub(crate) fn outside_distance(&self) -> f64 {
        let p = &self.scaled.points;
        let d = if self.facets.is_empty() {
            flat_distance(p)
        } else {
            self.facets
                .iter()
                .map(|f| triangle_distance(p[f[0]], p[f[1]], p[f[2]]))
                .fold(f64::INFINITY, f64::min)
        };
        self.scaled.unscale(d)
    }
}

/// The exact force-closure decision, Q and `uncertain` of a set of wrenches (module docs).
///
/// ```
/// use grasp2d::metrics::exact::decide;
///
/// // A thin tetrahedron around the origin: 1e-16 thick, still force closure, exactly.
/// let w = [[1.0, 0.0, 1e-16], [-0.5, 0.8, 1e-16], [-0.5, -0.8, 1e-16], [0.0, 0.0, -1e-16]];
/// let d = decide(&w)?;
/// assert!(d.force_closure && d.quality > 0.0 && d.uncertain);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`validate`]'s; an internal inconsistency of the hull (ruled out by the exact predicates)
/// would be [`crate::Error::Solver`].
pub fn decide(w: &[Wrench]) -> Result<Decision> {
    validate(w)?;
    let scale = w.iter().fold(0.0_f64, |m, &x| m.max(norm(x)));
    let Some(hull) = WrenchHull::new(w)? else {
        // Every wrench is zero: P1 is the origin itself.
        return Ok(Decision {
            force_closure: false,
            quality: 0.0,
            boundary_distance: 0.0,
            uncertain: w.len() >= 4,
        });
    };
    let force_closure = hull.origin_inside();
    let (quality, boundary_distance) = if force_closure {
        // Positive whenever force closure: a Q below the smallest positive double (wrenches
        // of subnormal size) is rounded up to it.
        let q = hull.quality().max(f64::from_bits(1));
        (q, q)
    } else {
        (0.0, hull.outside_distance())
    };
    let uncertain = w.len() >= 4 && boundary_distance < DECISION_PERTURBATION * scale;
    Ok(Decision {
        force_closure,
        quality,
        boundary_distance,
        uncertain,
    })
}

// ---------------------------------------------------------------------------------------
// Error-free arithmetic (Dekker, Knuth, Shewchuk). The scaled points are multiples of
// 2⁻²⁵⁰ below 2 in magnitude, so no product or partial sum below over- or underflows.

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s, err)
}

fn split(a: f64) -> (f64, f64) {
    const SPLITTER: f64 = 134_217_729.0; // 2^27 + 1
    let c = SPLITTER * a;
    let hi = c - (c - a);
    (hi, a - hi)
}

fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let err = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
    (p, err)
}

/// A nonoverlapping expansion (components in increasing magnitude, zeros dropped) whose
/// exact sum is the value; at most `N` components.
struct Expansion<const N: usize> {
    c: [f64; N],
    len: usize,
}

impl<const N: usize> Expansion<N> {
    fn new() -> Self {
        Expansion {
            c: [0.0; N],
            len: 0,
        }
    }

    /// Add one double exactly (Shewchuk's GROW-EXPANSION with zero elimination). An
    /// expansion of m doubles has at most m components, so `N` ≥ the number of additions
    /// suffices.
    fn add(&mut self, b: f64) {
        let mut q = b;
        let mut k = 0;
        for i in 0..self.len {
            let (s, err) = two_sum(q, self.c[i]);
            if err != 0.0 {
                self.c[k] = err;
                k += 1;
            }
            q = s;
        }
        if q != 0.0 && k < N {
            self.c[k] = q;
            k += 1;
        }
        self.len = k;
    }

    fn add_product(&mut self, a: f64, b: f64) {
        let (p, e) = two_product(a, b);
        self.add(e);
        self.add(p);
    }

    /// The value rounded (components summed from the smallest: within a few ulps).
    fn estimate(&self) -> f64 {
        self.c[..self.len].iter().sum()
    }
}

/// Exact `a·b − c·d` as an expansion.
fn cross_term(a: f64, b: f64, c: f64, d: f64) -> Expansion<4> {
    let mut e = Expansion::new();
    e.add_product(a, b);
    e.add_product(-c, d);
    e
}

/// Relative size below which a floating-point sum of products is recomputed exactly: with a
/// plain evaluation's error below 8ε times the sum of the products' magnitudes (the permanent
/// P), a result of at least `FAST * P` is within 8ε/FAST ≈ 1.8·10⁻¹² of the exact value —
/// well inside the 10⁻⁹ Q is promised to; anything smaller (a thin facet, cancellation) takes
/// the exact path.
const FAST: f64 = 1e-3;

/// det[a b c], within 2·10⁻¹² relative of the exact value (exact and rounded once whenever
/// the plain evaluation cannot guarantee that); points of the scaled grid.
pub(crate) fn exact_det(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let m = [
        b[1] * c[2] - b[2] * c[1],
        b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0],
    ];
    let det = a[0] * m[0] + a[1] * m[1] + a[2] * m[2];
    let permanent = a[0].abs() * ((b[1] * c[2]).abs() + (b[2] * c[1]).abs())
        + a[1].abs() * ((b[2] * c[0]).abs() + (b[0] * c[2]).abs())
        + a[2].abs() * ((b[0] * c[1]).abs() + (b[1] * c[0]).abs());
    if det.abs() >= FAST * permanent {
        return det;
    }
    // b × c, exactly, component by component.
    let bc = [
        cross_term(b[1], c[2], b[2], c[1]),
        cross_term(b[2], c[0], b[0], c[2]),
        cross_term(b[0], c[1], b[1], c[0]),
    ];
    let mut det: Expansion<24> = Expansion::new();
    for (k, e) in bc.iter().enumerate() {
        for &x in &e.c[..e.len] {
            det.add_product(a[k], x);
        }
    }
    det.estimate()
}

/// The normal (b−a)×(c−a) = a×b + b×c + c×a, each component within 2·10⁻¹² relative of the
/// exact value (exact and rounded once when cancellation could hide it). For a facet of
/// [`Hull::facets`] it points outwards: p is outside exactly when p·n > det[a b c].
pub(crate) fn exact_normal(a: Wrench, b: Wrench, c: Wrench) -> Wrench {
    let mut n = [0.0; 3];
    for (k, nk) in n.iter_mut().enumerate() {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let mut sum = 0.0;
        let mut permanent = 0.0;
        for (p, q) in [(a, b), (b, c), (c, a)] {
            let (x, y) = (p[i] * q[j], p[j] * q[i]);
            sum += x - y;
            permanent += x.abs() + y.abs();
        }
        if sum.abs() >= FAST * permanent {
            *nk = sum;
            continue;
        }
        let mut e: Expansion<12> = Expansion::new();
        for (p, q) in [(a, b), (b, c), (c, a)] {
            e.add_product(p[i], q[j]);
            e.add_product(-p[j], q[i]);
        }
        *nk = e.estimate();
    }
    n
}

/// Distance from the origin to the plane of the triangle `a, b, c` (not collinear), from the
/// exact det[a b c] and the exact normal, each rounded once.
pub(crate) fn exact_plane_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let nn = norm(exact_normal(a, b, c));
    if nn > 0.0 {
        exact_det(a, b, c).abs() / nn
    } else {
        0.0
    }
}

// ---------------------------------------------------------------------------------------
// Floating-point distances from the origin to P1 when it is outside (for `uncertain` only).

/// Distance from the origin to the segment `[a, b]`.
fn segment_distance(a: Wrench, b: Wrench) -> f64 {
    let d = sub(b, a);
    let dd = dot(d, d);
    if dd == 0.0 {
        return norm(a);
    }
    let t = (-dot(a, d) / dd).clamp(0.0, 1.0);
    norm([a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]])
}

/// Distance from the origin to the triangle `a, b, c` (Ericson, Real-Time Collision
/// Detection, 5.1.5; a degenerate triangle falls back to its edges).
fn triangle_distance(a: Wrench, b: Wrench, c: Wrench) -> f64 {
    let p = [0.0; 3];
    let ab = sub(b, a);
    let ac = sub(c, a);
    let ap = sub(p, a);
    let d1 = dot(ab, ap);
    let d2 = dot(ac, ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return norm(a);
    }
    let bp = sub(p, b);
    let d3 = dot(ab, bp);
    let d4 = dot(ac, bp);
    if d3 >= 0.0 && d4 <= d3 {
        return norm(b);
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return segment_distance(a, b);
    }
    let cp = sub(p, c);
    let d5 = dot(ab, cp);
    let d6 = dot(ac, cp);
    if d6 >= 0.0 && d5 <= d6 {
        return norm(c);
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return segment_distance(a, c);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return segment_distance(b, c);
    }
    let s = va + vb + vc;
    if s.is_nan() || s <= 0.0 || !s.is_finite() {
        return segment_distance(a, b)
            .min(segment_distance(b, c))
            .min(segment_distance(a, c));
    }
    let v = vb / s;
    let w = vc / s;
    let q = [
        a[0] + ab[0] * v + ac[0] * w,
        a[1] + ab[1] * v + ac[1] * w,
        a[2] + ab[2] * v + ac[2] * w,
    ];
    norm(q)
}

/// Distance from the origin to the convex hull of coplanar points: a point, a segment
/// between the lexicographic extremes (collinear points are ordered lexicographically along
/// their line), or a convex polygon (exact 2-D hull in the coordinate plane the polygon
/// projects onto without collapsing) split into a fan of triangles.
fn flat_distance(p: &[Wrench]) -> f64 {
    let lex = |x: &Wrench, y: &Wrench| {
        x[0].total_cmp(&y[0])
            .then(x[1].total_cmp(&y[1]))
            .then(x[2].total_cmp(&y[2]))
    };
    let (Some(lo), Some(hi)) = (
        p.iter().min_by(|x, y| lex(x, y)),
        p.iter().max_by(|x, y| lex(x, y)),
    ) else {
        return f64::INFINITY;
    };
    let (lo, hi) = (*lo, *hi);
    let Some(apex) = p.iter().find(|&&x| !collinear(lo, hi, x)) else {
        return segment_distance(lo, hi);
    };
    // A coordinate plane onto which the triangle lo, hi, apex projects with non-zero area:
    // every point then projects injectively (they are coplanar).
    let Some(&(i, j)) = [(0, 1), (1, 2), (0, 2)].iter().find(|&&(i, j)| {
        let q = |w: Wrench| Coord { x: w[i], y: w[j] };
        orient2d(q(lo), q(hi), q(*apex)) != 0.0
    }) else {
        return segment_distance(lo, hi);
    };
    let q = |w: &Wrench| Coord { x: w[i], y: w[j] };
    let mut pts: Vec<Wrench> = p.to_vec();
    pts.sort_by(|x, y| x[i].total_cmp(&y[i]).then(x[j].total_cmp(&y[j])));
    pts.dedup();
    // Andrew's monotone chain with exact orientation.
    let mut hull: Vec<Wrench> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Wrench>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for x in iter {
            while hull.len() >= start + 2 {
                let (a, b) = (hull[hull.len() - 2], hull[hull.len() - 1]);
                if orient2d(q(&a), q(&b), q(x)) <= 0.0 {
                    hull.pop();
                } else {
                    break;
                }
            }
            hull.push(*x);
        }
        hull.pop();
    }
    if hull.len() < 3 {
        return segment_distance(lo, hi);
    }
    let o = hull[0];
    hull.windows(2)
        .skip(1)
        .map(|e| triangle_distance(o, e[0], e[1]))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(shift: Wrench) -> Vec<Wrench> {
        let mut v = Vec::new();
        for x in [-1.0, 1.0] {
            for y in [-1.0, 1.0] {
                for z in [-1.0, 1.0] {
                    v.push([x + shift[0], y + shift[1], z + shift[2]]);
                }
            }
        }
        v
    }

    #[test]
    fn cube_and_shifted_cubes() {
        let d = decide(&cube([0.0; 3])).unwrap();
        assert!(d.force_closure && d.quality == 1.0 && !d.uncertain);
        let d = decide(&cube([1.0, 0.0, 0.0])).unwrap();
        assert!(!d.force_closure && d.quality == 0.0 && d.uncertain);
        let d = decide(&cube([3.0, 0.0, 0.0])).unwrap();
        assert!(!d.force_closure && (d.boundary_distance - 2.0).abs() < 1e-15 && !d.uncertain);
        let d = decide(&cube([2.0, 2.0, 0.0])).unwrap();
        assert!((d.boundary_distance - 2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn flat_sets() {
        // A square in the plane z = 0 around the origin: flat, uncertain.
        let sq = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
        ];
        let d = decide(&sq).unwrap();
        assert!(!d.force_closure && d.uncertain && d.boundary_distance == 0.0);
        // The same square lifted to z = 2: two away.
        let up: Vec<Wrench> = sq.iter().map(|w| [w[0], w[1], 2.0]).collect();
        let d = decide(&up).unwrap();
        assert!(!d.force_closure && !d.uncertain && (d.boundary_distance - 2.0).abs() < 1e-15);
        // Shifted sideways in its plane x = 3: distance 2 from the edge x = 1.
        let side: Vec<Wrench> = sq.iter().map(|w| [w[0] + 3.0, w[1], w[2]]).collect();
        assert!((decide(&side).unwrap().boundary_distance - 2.0).abs() < 1e-15);
        // Collinear and coincident points; three points are never uncertain.
        let line = [
            [1.0, 1.0, 1.0],
            [2.0, 2.0, 2.0],
            [3.0, 3.0, 3.0],
            [4.0, 4.0, 4.0],
        ];
        assert!((decide(&line).unwrap().boundary_distance - 3f64.sqrt()).abs() < 1e-15);
        let zero = [[0.0; 3]; 4];
        assert!(decide(&zero).unwrap().uncertain);
        assert!(!decide(&sq[..3]).unwrap().uncertain);
    }

    #[test]
    fn errors_name_the_wrench() {
        assert!(decide(&[]).is_err());
        let e = decide(&[[0.0, f64::NAN, 0.0]]).unwrap_err().to_string();
        assert!(e.starts_with("wrenches[0][1]"), "{e}");
    }

    #[test]
    fn exact_distance_on_a_thin_tetrahedron() {
        // Face z = 1e-17 of a flat-ish tetrahedron: distance 1e-17 (the float formula loses it).
        let (a, b, c) = ([1.0, 0.0, 1e-17], [-0.5, 0.8, 1e-17], [-0.5, -0.8, 1e-17]);
        let d = exact_plane_distance(a, b, c);
        assert!((d - 1e-17).abs() < 1e-31, "{d}");
    }
}
