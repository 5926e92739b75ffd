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
//! P1 is built by the exact hull of [`crate::geometry::hull`]: every combinatorial decision
//! ("is the origin strictly inside") is an exact sign, only the distances are rounded.

use crate::error::{Error, Result};
use crate::geometry::hull::{
    affine_hull_distance, collinear, facet_distance, orient, Hull, Scaled,
};
use crate::geometry::wrench::Wrench;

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
///
/// ```
/// use grasp2d::metrics::quality::quality;
/// // A regular tetrahedron about the origin: Q is its inradius, 1/√3.
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert!((quality(&w)? - 3f64.sqrt().recip()).abs() < 1e-12);
/// assert_eq!(quality(&w[..3])?, 0.0);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn quality(wrenches: &[Wrench]) -> Result<f64> {
    quality_inner(wrenches, None)
}

/// [`quality`], bit for bit, and the outward unit normals of the hull's facets pushed on
/// `normals` (facets too flat for a normal are skipped; none when the hull is flat). The
/// synthesis bound takes them as support directions (docs/synthesis.md, "The bounds").
///
/// # Errors
/// As [`quality`].
///
/// ```
/// use grasp2d::metrics::quality::{quality, quality_and_normals};
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let mut normals = Vec::new();
/// assert_eq!(quality_and_normals(&w, &mut normals)?, quality(&w)?);
/// assert_eq!(normals.len(), 4);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn quality_and_normals(wrenches: &[Wrench], normals: &mut Vec<Wrench>) -> Result<f64> {
    quality_inner(wrenches, Some(normals))
}

fn quality_inner(wrenches: &[Wrench], normals: Option<&mut Vec<Wrench>>) -> Result<f64> {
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
    if let Some(normals) = normals {
        push_facet_normals(pts, &hull.facets(), normals);
    }
    // A ball centred at the origin inside P1 ⊂ [−M, M]³ has radius ≤ M: the clamp only
    // guards the last rounding against overflow.
    Ok(hull
        .origin_distance(pts)
        .map_or(0.0, |q| scaled.unscale(q).min(scaled.max_abs)))
}

/// The outward unit normals of `facets` of the hull of `pts`: outward is away from the mean
/// of the points, which a full-dimensional hull holds strictly inside.
fn push_facet_normals(pts: &[Wrench], facets: &[[usize; 3]], out: &mut Vec<Wrench>) {
    use crate::geometry::wrench::{cross3, dot3, norm3, sub3};
    let k = pts.len() as f64;
    let mean = pts.iter().fold([0.0; 3], |m, p| {
        [m[0] + p[0] / k, m[1] + p[1] / k, m[2] + p[2] / k]
    });
    for f in facets {
        let [a, b, c] = f.map(|i| pts[i]);
        let n = cross3(sub3(b, a), sub3(c, a));
        let nn = norm3(n);
        if !(nn.is_finite() && nn > 0.0) {
            continue;
        }
        let s = if dot3(n, sub3(mean, a)) > 0.0 {
            -1.0 / nn
        } else {
            1.0 / nn
        };
        out.push(n.map(|x| x * s));
    }
}

/// Distances from the origin to the planes of the four faces of the tetrahedron
/// conv{w_0, …, w_3}; entry `i` is the face opposite vertex `w[i]`.
///
/// These are the face distances D of eq. 3 (unsigned, as there). A degenerate face
/// (three collinear or coincident points, no plane) gets the distance to the line or
/// point they span instead, so every input finite gives a finite answer; a non-finite
/// component gives NaN entries.
///
/// ```
/// use grasp2d::metrics::quality::tetrahedron_faces;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert!(tetrahedron_faces(&w).iter().all(|d| (d - 3f64.sqrt().recip()).abs() < 1e-12));
/// ```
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
///
/// ```
/// use grasp2d::metrics::quality::{quality, tetrahedron_quality};
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// assert_eq!(tetrahedron_quality(&w), quality(&w)?);
/// # Ok::<(), grasp2d::Error>(())
/// ```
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

/// The face of a tetrahedron opposite vertex `i`.
fn opposite_face(i: usize) -> [usize; 3] {
    match i {
        0 => [1, 2, 3],
        1 => [0, 2, 3],
        2 => [0, 1, 3],
        _ => [0, 1, 2],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::{fourth_finger_examples, PAPER_EDGES};
    use crate::geometry::hull::assert_valid_hull;
    use crate::geometry::wrench::wrench;
    use std::f64::consts::PI;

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
        assert_valid_hull(&c);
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
        assert_valid_hull(&more);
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
        assert_valid_hull(&stretched);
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
            let qf = crate::fourth_finger::force_space::q_f(&alphas);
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
        assert_valid_hull(&pts);
        let q = quality(&pts).unwrap();
        assert!(q > 0.98 && q < 1.0, "{q}");
    }
}
