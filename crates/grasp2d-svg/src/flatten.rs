//! Curves to polygons: each subpath of a usvg path (lines, quadratic and cubic Béziers; usvg
//! has already turned arcs and shapes into these) mapped to user units and cut into straight
//! steps so that every point of the curve is within the tolerance of the polygon.
//!
//! A Bézier curve of degree d with control points P is cut into n equal parameter steps with
//! n ≥ sqrt(d(d−1)·max‖Pᵢ − 2Pᵢ₊₁ + Pᵢ₊₂‖ / (8·tol)) (Wang's bound: the chord of a step of
//! length h is within h²·max‖c''‖/8 of the curve, and ‖c''‖ ≤ d(d−1)·max‖ΔΔP‖). The count is
//! checked against the vertex budget before any vertex is made.

use crate::viewport::Affine;
use crate::Refusal;

/// The number of equal parameter steps that keep a Bézier curve with control points `ctrl`
/// within `tol` of its chords (Wang's bound; 1 for a line or a curve of no curvature). As a
/// float, so that an absurd count is seen before it is allocated.
pub fn bezier_steps(ctrl: &[[f64; 2]], tol: f64) -> f64 {
    let d = ctrl.len().saturating_sub(1);
    if d < 2 {
        return 1.0;
    }
    let m = ctrl
        .windows(3)
        .map(|w| (w[0][0] - 2.0 * w[1][0] + w[2][0]).hypot(w[0][1] - 2.0 * w[1][1] + w[2][1]))
        .fold(0.0, f64::max);
    let n = ((d * (d - 1)) as f64 * m / (8.0 * tol)).sqrt().ceil();
    if n.is_nan() {
        f64::INFINITY
    } else {
        n.max(1.0)
    }
}

/// The point at parameter `t` of the Bézier curve `ctrl` (de Casteljau).
pub fn bezier_point(ctrl: &[[f64; 2]], t: f64) -> [f64; 2] {
    let mut p: Vec<[f64; 2]> = ctrl.to_vec();
    for k in (1..p.len()).rev() {
        for i in 0..k {
            p[i] = [
                p[i][0] + t * (p[i + 1][0] - p[i][0]),
                p[i][1] + t * (p[i + 1][1] - p[i][1]),
            ];
        }
    }
    p.first().copied().unwrap_or([0.0, 0.0])
}

/// The closed rings of `path` (every subpath, closed or not: a fill closes it) under `map`,
/// flattened within `tol`; `budget` is the number of vertices still allowed, decreased.
pub(crate) fn rings(
    path: &usvg::tiny_skia_path::Path,
    map: &Affine,
    tol: f64,
    budget: &mut usize,
) -> Result<Vec<Vec<[f64; 2]>>, Refusal> {
    use usvg::tiny_skia_path::PathSegment;
    let pt = |p: usvg::tiny_skia_path::Point| map.apply([f64::from(p.x), f64::from(p.y)]);
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut ring: Vec<[f64; 2]> = Vec::new();
    let mut start = [0.0, 0.0];
    let finish = |ring: &mut Vec<[f64; 2]>, out: &mut Vec<Vec<[f64; 2]>>| {
        if ring.len() >= 3 {
            out.push(std::mem::take(ring));
        } else {
            ring.clear();
        }
    };
    for seg in path.segments() {
        let ctrl: Vec<[f64; 2]> = match seg {
            PathSegment::MoveTo(p) => {
                finish(&mut ring, &mut out);
                start = pt(p);
                spend(budget, 1.0, tol)?;
                ring.push(start);
                continue;
            }
            PathSegment::Close => {
                finish(&mut ring, &mut out);
                continue;
            }
            PathSegment::LineTo(p) => vec![pt(p)],
            PathSegment::QuadTo(c, p) => vec![pt(c), pt(p)],
            PathSegment::CubicTo(c1, c2, p) => vec![pt(c1), pt(c2), pt(p)],
        };
        if ring.is_empty() {
            // Drawing on after a close starts at the last subpath's start.
            ring.push(start);
        }
        let mut full = vec![*ring.last().unwrap_or(&start)];
        full.extend(&ctrl);
        if full.iter().flatten().any(|v| !v.is_finite()) {
            return Err(Refusal::file(
                "a coordinate is not finite once its transforms are applied",
            ));
        }
        let n = bezier_steps(&full, tol);
        spend(budget, n, tol)?;
        if n <= 1.0 {
            ring.push(full[full.len() - 1]);
        } else {
            let n = n as usize;
            ring.extend((1..=n).map(|k| bezier_point(&full, k as f64 / n as f64)));
        }
    }
    finish(&mut ring, &mut out);
    Ok(out)
}

fn spend(budget: &mut usize, n: f64, tol: f64) -> Result<(), Refusal> {
    if n > *budget as f64 {
        return Err(Refusal::file(format!(
            "its curves flatten to more than {} vertices at tolerance {tol:.3e} (the limit \
             MAX_VERTICES); give a larger \"tolerance\"",
            crate::MAX_VERTICES
        )));
    }
    *budget -= n as usize;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The distance from `p` to the segment `a`–`b`.
    fn to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len2 = dx * dx + dy * dy;
        let t = if len2 > 0.0 {
            (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
    }

    #[test]
    fn steps_keep_every_point_within_the_tolerance() {
        // Random quadratics and cubics (a fixed xorshift), each sampled densely: every sample
        // within tol of the step's chord (the bound holds per step).
        let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 * 200.0 - 100.0
        };
        for case in 0..300 {
            let degree = 2 + case % 2;
            let ctrl: Vec<[f64; 2]> = (0..=degree).map(|_| [next(), next()]).collect();
            let tol = [1e-3, 0.05, 1.0][case % 3];
            let n = bezier_steps(&ctrl, tol) as usize;
            let mut worst: f64 = 0.0;
            for k in 0..n {
                let (t0, t1) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
                let (a, b) = (bezier_point(&ctrl, t0), bezier_point(&ctrl, t1));
                for j in 0..=64 {
                    let t = t0 + (t1 - t0) * f64::from(j) / 64.0;
                    worst = worst.max(to_segment(bezier_point(&ctrl, t), a, b));
                }
            }
            assert!(worst <= tol * (1.0 + 1e-9), "case {case}: {worst} > {tol}");
        }
    }

    #[test]
    fn absurd_counts_are_refused_before_allocation() {
        let ctrl = [[0.0, 0.0], [1e30, 0.0], [0.0, 1e30], [1.0, 1.0]];
        assert!(bezier_steps(&ctrl, 1e-300).is_infinite());
        let mut budget = 10;
        assert!(spend(&mut budget, bezier_steps(&ctrl, 1e-300), 1e-300).is_err());
        assert_eq!(
            bezier_steps(&[[0.0, 0.0], [0.0, 0.0], [0.0, 0.0]], 1e-9),
            1.0
        );
    }
}
