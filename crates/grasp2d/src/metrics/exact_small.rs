//! The exact decision, Q and `uncertain` of [`crate::metrics::exact::decide`] for a small set
//! of wrenches (4 to [`SMALL`]), fast: the per-grasp path of `check_batch`.
//!
//! Same answers as `decide` (module docs of [`crate::metrics::exact`]): the decision is the
//! exact one, Q is within a few 10⁻¹² (relative) of the exact facet distance, `uncertain` has
//! the same meaning. What changes is the route:
//!
//! * the wrenches are scaled by a power of two (exact) so that the largest component is in
//!   [1, 2); when a nonzero component is below 2⁻¹⁹⁰ of the largest, the general path's grid
//!   rounding could matter and the set goes to `decide`;
//! * for 5 to [`SMALL`] wrenches (and no normals asked), the hull's facet nearest the origin
//!   alone, found by `geometry::nearest_facet` on a polytope grown from the first
//!   tetrahedron toward it (about 3 points added for 16 wrenches): it is a facet with the
//!   origin on or above (not force closure) or the nearest facet (Q); when that search cannot
//!   tell (a near tie for the nearest face, the origin near the boundary, flat starts), and
//!   for 4 wrenches or when the faces' normals are asked, the whole hull;
//! * the hull is [`crate::geometry::small_hull`]: stack arrays, a floating-point plane per
//!   face with a static error bound for all faces, then the face's own semi-static one, and
//!   `robust::orient3d` only when neither can decide; the points farthest out first;
//! * force closure is "the origin strictly below every face", each sign filtered the same way;
//! * Q, the short way (no branch per face, one P̂): every face's offset above the static
//!   bound, the face of least float distance accurate to `Q_ACCEPT`, and every other face
//!   certainly no nearer (its distance bounded below with the static bounds); else the long
//!   way: each face's distance det/|n| from the face's float plane when its error bound
//!   shows it within `Q_ACCEPT` (relative), else the exact plane distance of `decide`
//!   (error-free expansions);
//! * `uncertain` is certain to be false when Q (force closure) or a certified lower bound on
//!   the distance from the origin to P1 (not force closure: the origin above a face's plane)
//!   exceeds twice the threshold; otherwise — the origin within about 2·10⁻¹² of the scale from
//!   ∂P1 — and for flat sets, fewer than four or more than [`SMALL`] wrenches, the answer is
//!   `decide`'s own.

use crate::error::{Result, MAX_MAGNITUDE};
use crate::geometry::columns::{Columns, Survey};
use crate::geometry::nearest_facet::{nearest_facet, Nearest};
pub use crate::geometry::small_hull::SMALL;
use crate::geometry::small_hull::{Face, SmallHull, FILTER, PERMANENT_MAX, STATIC};
use crate::geometry::wrench::{dot3 as dot, norm3 as norm, Wrench};
use crate::metrics::exact::{decide, exact_plane_distance, validate};
use crate::tolerances::DECISION_PERTURBATION;
use wide::f64x4;

/// A face's float distance is taken when its relative error bound is below this (then Q is
/// within about 2·10⁻¹² of the exact distance, far inside the 10⁻⁹ promised).
const Q_ACCEPT: f64 = 1e-12;

/// The answer `check_batch` reports: [`crate::metrics::exact::Decision`] without the
/// floating-point boundary distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// The origin is strictly inside the convex hull of the wrenches (exact).
    pub force_closure: bool,
    /// The Ferrari–Canny Q when force closure (positive), else 0.
    pub quality: f64,
    /// The origin is within [`DECISION_PERTURBATION`] of the largest wrench norm from ∂P1.
    pub uncertain: bool,
}

/// [`decide`]'s verdict, on the fast path when the set allows it (module docs).
///
/// ```
/// use grasp2d::metrics::exact::decide;
/// use grasp2d::metrics::exact_small::verdict;
///
/// let w = [[1.0, 0.0, 0.5], [-0.5, 0.8, 0.5], [-0.5, -0.8, 0.5], [0.0, 0.0, -1.0]];
/// let v = verdict(&w)?;
/// assert!(v.force_closure && !v.uncertain);
/// // decide's Q to within 10⁻¹² (relative); the tetrahedron's nearest face is a side.
/// let q = decide(&w)?.quality;
/// assert!((v.quality - q).abs() < 1e-12 * q && q < 0.5);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`validate`]'s (an empty set, too many wrenches, a component not finite or above
/// [`crate::error::MAX_MAGNITUDE`]), naming the wrench.
pub fn verdict(w: &[Wrench]) -> Result<Verdict> {
    // The fast path refuses every set `validate` would (a component not finite or above
    // MAX_MAGNITUDE, fewer than four or more than SMALL wrenches), so its answers need no
    // separate validation; `decide` validates the rest and names the field.
    if let Some(v) = fast_verdict(w) {
        return Ok(v);
    }
    validate(w)?;
    let d = decide(w)?;
    Ok(Verdict {
        force_closure: d.force_closure,
        quality: d.quality,
        uncertain: d.uncertain,
    })
}

/// 2^k for k in the normal exponent range.
fn pow2(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// The fast path alone: `None` when the set must go to [`decide`]
/// (a component not finite, flat, fewer than 4 or more than [`SMALL`] wrenches, a component below 2⁻¹⁹⁰ of the
/// largest, the origin within about 2·10⁻¹² of the scale from ∂P1). For tests and for
/// measuring how often it answers; [`verdict`] is the function to call.
///
/// ```
/// use grasp2d::metrics::exact_small::{fast_verdict, verdict};
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let v = fast_verdict(&w).unwrap();
/// assert_eq!(v.force_closure, verdict(&w)?.force_closure);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn fast_verdict(w: &[Wrench]) -> Option<Verdict> {
    fast_dispatch(w, None)
}

/// [`fast_verdict`], and when it answers, the outward unit normals of the hull's faces
/// pushed on `normals` (nothing pushed when it does not). The synthesis with friction takes
/// them as support directions (docs/synthesis.md, "With friction").
///
/// ```
/// use grasp2d::metrics::exact_small::fast_verdict_and_normals;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let mut normals = Vec::new();
/// let v = fast_verdict_and_normals(&w, &mut normals).unwrap();
/// assert!(v.force_closure && !normals.is_empty());
/// ```
pub fn fast_verdict_and_normals(w: &[Wrench], normals: &mut Vec<Wrench>) -> Option<Verdict> {
    fast_dispatch(w, Some((normals, None)))
}

/// [`fast_verdict_and_normals`], and the faces' vertex triples (indices into `w`, counter-
/// clockwise seen from outside) pushed on `faces`, one per normal, in the same order.
///
/// ```
/// use grasp2d::metrics::exact_small::fast_verdict_normals_and_faces;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let (mut normals, mut faces) = (Vec::new(), Vec::new());
/// let v = fast_verdict_normals_and_faces(&w, &mut normals, &mut faces).unwrap();
/// assert!(v.force_closure && faces.len() == normals.len());
/// ```
pub fn fast_verdict_normals_and_faces(
    w: &[Wrench],
    normals: &mut Vec<Wrench>,
    faces: &mut Vec<[u8; 3]>,
) -> Option<Verdict> {
    fast_dispatch(w, Some((normals, Some(faces))))
}

/// Where the hull's faces go: their unit normals, and optionally their vertex triples.
type Out<'a> = Option<(&'a mut Vec<Wrench>, Option<&'a mut Vec<[u8; 3]>>)>;

fn fast_dispatch(w: &[Wrench], normals: Out<'_>) -> Option<Verdict> {
    // Arrays sized for the set: a triangulated sphere on k vertices has 2k − 4 faces. The
    // search toward the nearest facet lives in fewer (20 faces, 12 vertices, for up to 16
    // wrenches: on the bench's grasps the whole hull is then needed for 1.3 % of them, about
    // as often as with room for all 28; 28 for up to 32).
    match w.len() {
        4 => fast::<4, 4, 4>(w, normals),
        5..=8 => fast::<8, 12, 12>(w, normals),
        9..=16 => fast::<16, 28, 20>(w, normals),
        17..=SMALL => fast::<SMALL, { 2 * SMALL - 4 }, 28>(w, normals),
        _ => None,
    }
}

/// The faces' outward unit normals (n̂ points outwards; a power-of-two scaling does not
/// turn it).
fn push_normals<const CAP: usize>(hull: &SmallHull<CAP>, out: Out<'_>) {
    if let Some((out, mut faces)) = out {
        for f in hull.faces() {
            let nn = norm(f.n);
            if nn.is_finite() && nn > 0.0 {
                out.push(f.n.map(|x| x / nn));
                if let Some(faces) = faces.as_mut() {
                    faces.push(f.v);
                }
            }
        }
    }
}

/// The float distance det/|n| of a face is accurate to Q_ACCEPT when its bounds (the
/// filter's FILTER · P̂ on det, 3ε · P̂ on |n|, for P̂ = `permanent`) are small enough.
fn accurate(det: f64, nn2: f64, permanent: f64) -> bool {
    let slack = 3.0 * f64::EPSILON * permanent;
    FILTER * permanent < 0.5 * Q_ACCEPT * det && slack * slack < 0.25 * Q_ACCEPT * Q_ACCEPT * nn2
}

/// Force closure and Q² the short way, `None` when it cannot tell (then
/// [`closure_and_q2`]): every face's ô above the static bound (the origin certainly below
/// every face: force closure), the face f* of least float distance² d̂² = ô²/|n̂|², accurate
/// to Q_ACCEPT, and every other face certainly no nearer than d̂*: its distance is at least
/// (ô − E)/(|n̂| + δ) with E = FILTER · 96 and δ = 3ε · 96 (the bounds with P̂ at its largest;
/// |n̂| ≤ max(1, |n̂|²) spares the root), compared squared with a margin for the rounding.
/// Then Q ∈ [d̂*(1 − Q_ACCEPT), d̂*(1 + Q_ACCEPT)] as on the long way, with one P̂ computed
/// instead of one per face, and no branch per face.
/// Also returns f*'s index.
fn nearest_face<const CAP: usize>(hull: &SmallHull<CAP>, pts: &[Wrench]) -> Option<(f64, usize)> {
    let off = hull.planes()[3];
    // d̂² = ô²/|n̂|², kept by the hull for each face (ô|ô|/|n̂|², the same when ô > 0).
    let (mut certain, mut best) = (true, f64::INFINITY);
    for (&det, &d2) in off.iter().zip(hull.distances2()) {
        certain &= det > STATIC;
        best = if d2 < best { d2 } else { best };
    }
    if !certain {
        return None;
    }
    // The faces that may be nearer than d̂*: f* itself always is ((ô − E)² < ô² = d̂*² |n̂|²
    // up to rounding, far inside the margin), so exactly one means f* alone. Counted, and
    // f* found, without a branch per face.
    // Four faces at a time: bit f set when face f may be nearer; the old planes past the
    // last face masked off.
    let (e, delta) = (FILTER * PERMANENT_MAX, 3.0 * f64::EPSILON * PERMANENT_MAX);
    let ([nx, ny, nz, off], n) = hull.plane_arrays();
    let [e4, delta4, delta2, one, best4, margin] = [
        e,
        2.0 * delta,
        delta * delta,
        1.0,
        best,
        1.0 + 16.0 * f64::EPSILON,
    ]
    .map(f64x4::splat);
    let mut nearer = 0u64;
    for q in 0..n.div_ceil(4) {
        let at = |a: &[f64; CAP]| f64x4::new([a[4 * q], a[4 * q + 1], a[4 * q + 2], a[4 * q + 3]]);
        let (x, y, z) = (at(nx), at(ny), at(nz));
        let lower = at(off) - e4;
        let nn2 = x * x + y * y + z * z;
        let big = nn2.fast_max(one);
        let reach = best4 * (nn2 + delta4 * big + delta2) * margin;
        nearer |= u64::from((lower * lower).simd_lt(reach).to_bitmask()) << (4 * q);
    }
    nearer &= (1u64 << n) - 1;
    let (near, at) = (
        nearer.count_ones(),
        63usize.saturating_sub(nearer.leading_zeros() as usize),
    );
    let face = hull.face(at);
    (near == 1
        && accurate(
            face.origin_det(pts),
            dot(face.n, face.n),
            face.permanent(pts),
        ))
    .then_some((best, at))
}

/// Force closure (the origin strictly below every face, each sign exact) and, when it is,
/// Q² = min det²/|n|² over the faces, a face's float value taken when its error bounds make
/// it accurate to Q_ACCEPT, else its exact plane distance.
#[inline]
fn closure_and_q2<const CAP: usize>(hull: &SmallHull<CAP>, pts: &[Wrench]) -> (bool, f64) {
    let mut q2 = f64::INFINITY;
    for f in hull.faces() {
        let det = f.origin_det(pts);
        if det <= 0.0 {
            return (false, q2);
        }
        let nn2 = dot(f.n, f.n);
        let d2 = if accurate(det, nn2, f.permanent(pts)) {
            det * det / nn2
        } else {
            let [a, b, c] = f.v.map(|i| pts[i as usize]);
            let d = exact_plane_distance(a, b, c);
            d * d
        };
        q2 = q2.min(d2);
    }
    (true, q2)
}

/// [`fast_verdict`] with room for `N` points and `CAP` faces.
fn fast<const N: usize, const CAP: usize, const NEAR: usize>(
    w: &[Wrench],
    normals: Out<'_>,
) -> Option<Verdict> {
    // One pass over each coordinate (Columns::fill): the largest magnitude, whether any is
    // not finite or above MAX_MAGNITUDE (`validate`'s rule: then
    // `decide` names it), and the axis extremes that start the hull.
    let mut columns = Columns::<N>::new();
    columns.fill(w)?;
    let &Survey {
        max_abs, finite, ..
    } = columns.survey();
    let accepted = finite && max_abs <= MAX_MAGNITUDE;
    if !accepted || !max_abs.is_normal() {
        return None;
    }
    // max_abs = m · 2^e with m in [1, 2): the exponent field.
    let e = ((max_abs.to_bits() >> 52) & 0x7ff) as i32 - 1023;
    // Exact (a power of two) except for components that land below 2⁻¹⁹⁰ (or underflow to
    // zero), which send the set to the general path.
    let down = pow2(-e);
    if columns.scale(down, pow2(-190)) {
        return None;
    }
    let mut pts = [[0.0; 3]; N];
    for (p, x) in pts.iter_mut().zip(w) {
        *p = x.map(|c| c * down);
    }
    let pts = &pts[..w.len()];
    // The threshold 2·DECISION_PERTURBATION·(largest norm), squared: compared with squares,
    // no root waits on it.
    let threshold2 = (2.0 * DECISION_PERTURBATION).powi(2) * columns.largest_norm2();
    let to_verdict = |q2: f64| {
        let q = q2.sqrt();
        (q2 >= threshold2).then(|| Verdict {
            force_closure: true,
            quality: (q * pow2(e)).min(max_abs),
            uncertain: false,
        })
    };
    // (Four points are their own first tetrahedron: nothing to grow.)
    if normals.is_none() && pts.len() > 4 {
        let near = nearest_facet_verdict::<N, NEAR>(pts, &columns, threshold2, &to_verdict);
        if near.is_some() {
            return near;
        }
        // Near ties, flat starts, a polytope outgrowing NEAR faces: the whole hull decides
        // (below); near the boundary it too gives way to the general path.
    }
    let mut hull = SmallHull::<CAP>::new();
    hull.build(pts, &columns)?;
    let (inside, q2) = match nearest_face(&hull, pts) {
        Some((q2, _)) => (true, q2),
        None => closure_and_q2(&hull, pts),
    };
    if inside {
        let v = to_verdict(q2)?;
        push_normals(&hull, normals);
        return Some(v);
    }
    // The origin is on or above some face.
    let certified = hull.faces().any(|f| certainly_away(&f, pts, threshold2));
    if certified {
        push_normals(&hull, normals);
    }
    certified.then_some(NOT_FORCE_CLOSURE)
}

/// The verdict from the hull's facet nearest the origin alone
/// ([`crate::geometry::nearest_facet`]), on a polytope of at most `CAP` faces (a few more
/// than it usually needs: when it needs more, the whole hull decides); `None` when it cannot
/// tell (a near tie for the nearest face, the origin near the boundary, flat sets).
fn nearest_facet_verdict<const N: usize, const CAP: usize>(
    pts: &[Wrench],
    columns: &Columns<N>,
    threshold2: f64,
    to_verdict: &dyn Fn(f64) -> Option<Verdict>,
) -> Option<Verdict> {
    let mut hull = SmallHull::<CAP>::new();
    match nearest_facet(&mut hull, pts, columns)? {
        // f is a facet of P; Q is its distance when it is certainly the nearest face of the
        // polytope built (nearest_facet's module docs).
        Nearest::Inside(f) => nearest_face(&hull, pts)
            .filter(|&(_, at)| at == f)
            .and_then(|(q2, _)| to_verdict(q2)),
        Nearest::Outside(f) => {
            certainly_away(&hull.face(f), pts, threshold2).then_some(NOT_FORCE_CLOSURE)
        }
    }
}

/// The answer when the origin is certainly farther than the threshold from P1.
const NOT_FORCE_CLOSURE: Verdict = Verdict {
    force_closure: false,
    quality: 0.0,
    uncertain: false,
};

/// The origin is above the plane of `f` (a facet of P1) by more than the threshold
/// (`threshold2` its square): its distance to P1 is at least its distance to that plane,
/// bounded below by (ô' − E)/(|n̂| + δ) with the float plane's errors E = FILTER · P̂ on the
/// offset and δ = 3ε · P̂ on the normal (P̂ at its largest, then the face's own). Compared
/// squared, with |n̂| ≤ max(1, |n̂|²) and a margin for the rounding as in [`nearest_face`]:
/// no root and no division (this is most of a not-force-closure answer's time).
#[inline]
fn certainly_away(f: &Face, pts: &[Wrench], threshold2: f64) -> bool {
    let above = -f.origin_det(pts);
    let nn2 = dot(f.n, f.n);
    let big = if nn2 > 1.0 { nn2 } else { 1.0 };
    let away = |permanent: f64| {
        let (e, delta) = (FILTER * permanent, 3.0 * f64::EPSILON * permanent);
        let lower = above - e;
        let reach =
            threshold2 * (nn2 + 2.0 * delta * big + delta * delta) * (1.0 + 16.0 * f64::EPSILON);
        lower > 0.0 && lower * lower > reach
    };
    away(PERMANENT_MAX) || away(f.permanent(pts))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn general(w: &[Wrench]) -> Verdict {
        let d = decide(w).unwrap();
        Verdict {
            force_closure: d.force_closure,
            quality: d.quality,
            uncertain: d.uncertain,
        }
    }

    #[test]
    fn fast_path_on_a_tetrahedron_and_a_cube() {
        let w = [
            [1.0, 0.0, 0.5],
            [-0.5, 0.8, 0.5],
            [-0.5, -0.8, 0.5],
            [0.0, 0.0, -1.0],
        ];
        assert!(fast_verdict(&w).is_some());
        let v = verdict(&w).unwrap();
        let g = general(&w);
        assert_eq!(v.force_closure, g.force_closure);
        assert!((v.quality - g.quality).abs() < 1e-14);
        let mut cube = Vec::new();
        for x in [-3.0, 1.0] {
            for y in [-1.0, 1.0] {
                for z in [-1.0, 1.0] {
                    cube.push([x, y, z]);
                }
            }
        }
        assert_eq!(verdict(&cube).unwrap(), general(&cube));
        // Shifted out: not force closure, far from P1.
        let out: Vec<Wrench> = cube.iter().map(|p| [p[0] + 5.0, p[1], p[2]]).collect();
        assert!(fast_verdict(&out).is_some());
        assert_eq!(verdict(&out).unwrap(), general(&out));
    }

    #[test]
    fn near_the_boundary_and_flat_sets_take_the_general_path() {
        // The origin on a face: not force closure, uncertain.
        let on = [
            [1.0, 0.0, 0.0],
            [-0.5, 0.8, 0.0],
            [-0.5, -0.8, 0.0],
            [0.0, 0.0, -1.0],
        ];
        assert!(fast_verdict(&on).is_none());
        assert_eq!(verdict(&on).unwrap(), general(&on));
        assert!(verdict(&on).unwrap().uncertain);
        let flat = [
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
        ];
        assert!(fast_verdict(&flat).is_none());
        assert_eq!(verdict(&flat).unwrap(), general(&flat));
        // A component 2⁻²⁰⁰ of the largest: the grid of the general path could round it.
        let tiny = [
            [1.0, 0.0, 1e-61],
            [-0.5, 0.8, 0.5],
            [-0.5, -0.8, 0.5],
            [0.0, 0.0, -1.0],
        ];
        assert!(fast_verdict(&tiny).is_none());
        assert_eq!(verdict(&tiny).unwrap(), general(&tiny));
    }

    #[test]
    fn normals_are_the_general_hulls() {
        use crate::metrics::quality::quality_and_normals;
        let mut next = crate::test_rng::symmetric(0x9e37_79b9_7f4a_7c15);
        let mut answered = 0;
        for k in [4, 6, 8, 12] {
            for _ in 0..200 {
                let w: Vec<Wrench> = (0..k).map(|_| [next(), next(), next() + 0.3]).collect();
                let mut fast = Vec::new();
                let Some(v) = fast_verdict_and_normals(&w, &mut fast) else {
                    assert!(fast.is_empty());
                    continue;
                };
                answered += 1;
                let mut general = Vec::new();
                let q = quality_and_normals(&w, &mut general).unwrap();
                assert!((v.quality - q).abs() <= 1e-11 * q.max(1.0));
                // The same planes: every unit normal of one hull is one of the other's.
                let near = |a: &Wrench, b: &Wrench| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-9);
                for n in &fast {
                    assert!((dot(*n, *n) - 1.0).abs() < 1e-12);
                    assert!(
                        general.iter().any(|g| near(n, g)),
                        "{n:?} not in {general:?}"
                    );
                }
                for g in &general {
                    assert!(fast.iter().any(|n| near(n, g)), "{g:?} not in {fast:?}");
                }
            }
        }
        assert!(answered > 500, "the fast path answered {answered} of 800");
    }

    #[test]
    fn errors_are_the_general_paths() {
        assert!(verdict(&[]).is_err());
        let e = verdict(&[[0.0, 0.0, 0.0], [1.0, f64::INFINITY, 0.0]])
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("wrenches[1][1]"), "{e}");
    }
}
