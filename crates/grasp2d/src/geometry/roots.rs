//! Real roots of polynomials of degree ≤ 4, as the fourth-finger solver needs them: the
//! crossings D_a = D_b (paper 000, eq. 20–22, squared into quartics) and the maxima of D
//! (eq. 11).
//!
//! The closed forms of the `roots` crate are fast but lose roots whose sizes differ by
//! orders of magnitude from the others (a long edge with a small λ puts the real crossings
//! at 10⁻⁴ of a complex pair). So every closed-form root is polished by Newton steps and
//! kept only at rounding-level residual, and then the real line is cut at the critical
//! points into monotone pieces: a piece whose ends differ in sign holds exactly one root,
//! and one the closed form missed is found by safeguarded bisection
//! (`docs/paper000.md`, "Long edges with small λ").

/// A polynomial a₀ + a₁z + a₂z² + … (lowest degree first).
pub(crate) type Poly = [f64; 5];

fn poly_eval(p: &Poly, z: f64) -> (f64, f64) {
    let mut v = 0.0;
    let mut d = 0.0;
    for &c in p.iter().rev() {
        d = d * z + v;
        v = v * z + c;
    }
    (v, d)
}

/// The real roots of `p` (degree ≤ 4), in closed form (the `roots` crate), each polished
/// by Newton steps on `p` and kept only if its residual is at rounding level.
///
/// When the leading coefficients are tiny against the others (λ ≪ 1 makes the quartic of
/// eq. 20–22 nearly quadratic, with two roots far away) the closed form loses the small
/// roots to cancellation, so the roots of the truncated polynomials are added as starting
/// points too. An identically zero polynomial has no isolated roots and gives none.
pub(crate) fn real_roots(p: &Poly) -> Roots {
    let mut found = Roots::default();
    let scale = p.iter().fold(0.0_f64, |m, c| m.max(c.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return found;
    }
    let q: Poly = p.map(|c| c / scale);
    let mut deg = 4;
    while deg > 0 && q[deg].abs() < 1e-15 {
        deg -= 1;
    }
    let closed_form = |d: usize| -> roots::Roots<f64> {
        match d {
            1 => roots::find_roots_linear(q[1], q[0]),
            2 => roots::find_roots_quadratic(q[2], q[1], q[0]),
            3 => roots::find_roots_cubic(q[3], q[2], q[1], q[0]),
            4 => roots::find_roots_quartic(q[4], q[3], q[2], q[1], q[0]),
            _ => roots::Roots::No([]),
        }
    };
    let mut accept = |start: f64| {
        if let Some(r) = polish(&q, start) {
            found.push(r);
        }
    };
    for &r in closed_form(deg).as_ref() {
        accept(r);
    }
    for d in 1..deg {
        if q[d + 1..=deg].iter().all(|c| c.abs() < 1e-6) && q[d] != 0.0 {
            for &r in closed_form(d).as_ref() {
                accept(r);
            }
        }
    }
    // The closed form also loses real roots whose size differs much from that of the
    // other roots, with no tiny coefficient to warn (a long edge with small λ: two real
    // roots of order 10⁻⁴ beside a complex pair of order 1, see docs/paper000.md). Every
    // sign change of `q` between its critical points is a root: bisection finds those that
    // no root found so far accounts for.
    // The coefficients dropped above `deg` are dropped here too: the intervals of
    // monotony are those of the polynomial of degree `deg`.
    let mut truncated = q;
    truncated[deg + 1..].fill(0.0);
    complete_roots(&truncated, deg, &mut found);
    found
}

/// Add to `found` the real roots of `q` (degree `deg`, q[deg] ≠ 0, nothing above) that it
/// lacks, by isolation: the critical points (the real roots of q′, see [`exact_roots`])
/// split the line, out to Cauchy's bound, into intervals where `q` is monotone; an
/// interval with a sign change holds exactly one root, and when none of `found` lies in
/// it, safeguarded bisection finds it. A critical point where `q` vanishes to rounding is
/// a root too (a tangency). Independent of the relative size of the roots, unlike the
/// closed form, and cheap when the closed form was complete (no bisection at all).
fn complete_roots(q: &Poly, deg: usize, found: &mut Roots) {
    if deg == 0 || q[deg] == 0.0 {
        return;
    }
    if deg == 1 {
        found.push(-q[0] / q[1]);
        return;
    }
    let mut dq: Poly = [0.0; 5];
    for i in 1..=deg {
        dq[i - 1] = i as f64 * q[i];
    }
    let critical = exact_roots(&dq, deg - 1);
    let mut inner = [0.0; 8];
    let m = critical.as_slice().len();
    inner[..m].copy_from_slice(critical.as_slice());
    // Insertion sort: at most three points, where the library sort's set-up dominates.
    for i in 1..m {
        let mut j = i;
        while j > 0 && inner[j - 1] > inner[j] {
            inner.swap(j - 1, j);
            j -= 1;
        }
    }
    // Cauchy's bound: every root has |u| < 1 + max |q_i / q_deg|.
    let bound = 1.0
        + q[..deg]
            .iter()
            .fold(0.0_f64, |s, c| s.max((c / q[deg]).abs()));
    let mut points = [0.0; 10];
    points[0] = -bound;
    let mut n = 1;
    for &c in inner[..m].iter().filter(|c| c.abs() < bound) {
        points[n] = c;
        n += 1;
    }
    points[n] = bound;
    n += 1;
    let eval = |u: f64| poly_eval(q, u).0;
    for w in points[..n].windows(2) {
        let (a, b) = (w[0], w[1]);
        let (fa, fb) = (eval(a), eval(b));
        if fa == 0.0 {
            found.push(a);
        } else if fa.signum() != fb.signum() && fb != 0.0 {
            let known = found.as_slice().iter().any(|&r| a <= r && r <= b);
            if !known {
                found.push(bisect(q, a, b, fa));
            }
        }
    }
    for &c in &inner[..m] {
        let magnitude = q.iter().rev().fold(0.0, |s, x| s * c.abs() + x.abs());
        if eval(c).abs() <= 1e-12 * magnitude {
            found.push(c);
        }
    }
}

/// The real roots of `q` of exact degree `deg` (q[deg] ≠ 0, nothing above): a quadratic
/// by the cancellation-free formula, a cubic in closed form polished and then completed
/// by [`complete_roots`].
fn exact_roots(q: &Poly, deg: usize) -> Roots {
    let mut out = Roots::default();
    match deg {
        0 => {}
        1 => out.push(-q[0] / q[1]),
        2 => {
            let (a, b, c) = (q[2], q[1], q[0]);
            let disc = b * b - 4.0 * a * c;
            if disc >= 0.0 {
                // t = −(b + sign(b)√disc)/2 gives the larger root t/a and the smaller c/t.
                let t = -0.5 * (b + b.signum() * disc.sqrt());
                if t != 0.0 {
                    out.push(t / a);
                    out.push(c / t);
                } else {
                    out.push(0.0);
                }
            } else {
                // A double root lost to rounding: the vertex, if q vanishes there.
                let v = -b / (2.0 * a);
                let magnitude = a.abs() * v * v + b.abs() * v.abs() + c.abs();
                if poly_eval(q, v).0.abs() <= 1e-12 * magnitude {
                    out.push(v);
                }
            }
        }
        _ => {
            if deg == 3 {
                for &r in roots::find_roots_cubic(q[3], q[2], q[1], q[0]).as_ref() {
                    if let Some(r) = polish(q, r) {
                        out.push(r);
                    }
                }
            }
            complete_roots(q, deg, &mut out);
        }
    }
    out
}

/// The root of `q` in [a, b] where `q` is monotone with q(a) = `fa` and q(b) of the other
/// sign: Newton steps while they stay inside the bracket, otherwise its middle — geometric
/// when both ends have one sign and very different sizes, so that a bracket from Cauchy's
/// bound down to a root of 10⁻⁶ takes a few dozen steps, not a few hundred.
fn bisect(q: &Poly, mut a: f64, mut b: f64, mut fa: f64) -> f64 {
    let middle = |a: f64, b: f64| {
        // Ends of one sign, far apart in size: the geometric mean (0 counts as 10⁻³⁰⁰).
        if a >= 0.0 && b > 16.0 * a.max(1e-300) {
            (a.max(1e-300) * b).sqrt()
        } else if b <= 0.0 && a < 16.0 * b.min(-1e-300) {
            -(a * b.min(-1e-300)).sqrt()
        } else {
            0.5 * (a + b)
        }
    };
    let mut x = middle(a, b);
    for _ in 0..400 {
        if !(x > a && x < b) {
            break;
        }
        let (v, d) = poly_eval(q, x);
        if v == 0.0 {
            return x;
        }
        if v.signum() == fa.signum() {
            a = x;
            fa = v;
        } else {
            b = x;
        }
        let newton = x - v / d;
        x = if newton > a && newton < b {
            newton
        } else {
            middle(a, b)
        };
    }
    // The end of the final bracket where |q| is smaller.
    if poly_eval(q, a).0.abs() <= poly_eval(q, b).0.abs() {
        a
    } else {
        b
    }
}

/// Newton steps on `q` from `start`; the root if its residual is at rounding level.
fn polish(q: &Poly, start: f64) -> Option<f64> {
    if !start.is_finite() {
        return None;
    }
    let mut r = start;
    for _ in 0..8 {
        let (v, d) = poly_eval(q, r);
        if d == 0.0 {
            break;
        }
        let step = v / d;
        if !step.is_finite() || step.abs() > 1e-2 * (1.0 + r.abs()) {
            break;
        }
        r -= step;
        if step.abs() <= 1e-15 * (1.0 + r.abs()) {
            break;
        }
    }
    let magnitude = q.iter().rev().fold(0.0, |m, c| m * r.abs() + c.abs());
    let (v, _) = poly_eval(q, r);
    (v.abs() <= 1e-9 * magnitude).then_some(r)
}

/// The distinct real roots found by [`real_roots`], kept inline: a quartic has at most
/// four, and room for eight keeps a true root when two finders return one root a few
/// ulps apart.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Roots {
    values: [f64; 8],
    len: usize,
}

impl Roots {
    fn push(&mut self, r: f64) {
        let duplicate = self
            .as_slice()
            .iter()
            .any(|&x| (x - r).abs() <= 1e-12 * (1.0 + r.abs()));
        if !duplicate && self.len < self.values.len() {
            self.values[self.len] = r;
            self.len += 1;
        }
    }

    /// The roots, in the order found.
    pub(crate) fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }

    /// Keep the roots satisfying `keep`, each mapped by `f` first.
    pub(crate) fn map_filter(&self, f: impl Fn(f64) -> f64, keep: impl Fn(f64) -> bool) -> Roots {
        let mut out = Roots::default();
        for &r in self.as_slice() {
            let x = f(r);
            if keep(x) {
                out.values[out.len] = x;
                out.len += 1;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Roots of ∏(z − r) · (z² + c²) (lowest degree first).
    fn with_complex_pair(r: [f64; 2], c: f64) -> Poly {
        let quad = [r[0] * r[1], -(r[0] + r[1]), 1.0];
        let pair = [c * c, 0.0, 1.0];
        let mut p = [0.0; 5];
        for i in 0..3 {
            for j in 0..3 {
                p[i + j] += quad[i] * pair[j];
            }
        }
        p
    }

    #[test]
    fn small_real_roots_beside_a_large_complex_pair() {
        // The shape that lost the optimum on long edges (issue 8): real roots near 1e-4,
        // a complex pair of size 1.
        for r in [[-1.3e-4, 6.2e-5], [2e-6, 3e-6], [-0.5, 0.25]] {
            let found = real_roots(&with_complex_pair(r, 1.0));
            for want in r {
                assert!(
                    found
                        .as_slice()
                        .iter()
                        .any(|&x| (x - want).abs() <= 1e-9 * want.abs()),
                    "{want} not in {:?}",
                    found.as_slice()
                );
            }
            assert_eq!(found.as_slice().len(), 2, "{:?}", found.as_slice());
        }
    }

    #[test]
    fn zero_polynomial_has_no_isolated_roots() {
        assert!(real_roots(&[0.0; 5]).as_slice().is_empty());
    }
}
