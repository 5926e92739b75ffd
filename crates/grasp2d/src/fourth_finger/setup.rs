//! The geometry of one fourth-finger problem (paper 000, sections 2–3): the known wrenches,
//! the three faces D_ρ(τ₄) through ω₄ (eq. 3–11), the fixed face D₀, Q(τ₄) and the crossings
//! D_a = D_b, computed once and shared by the procedure of section 3.4 and its fallbacks
//! ([`crate::fourth_finger::procedure`]).

use crate::fourth_finger::face_distance::FaceDistance;
use crate::fourth_finger::fc_range::FcRange;
use crate::fourth_finger::problem::Problem;
use crate::geometry::roots::{real_roots, Roots};
use crate::geometry::wrench::{plane_distance, Wrench};
use crate::tolerances::PARALLEL;
use std::cell::OnceCell;

/// Labels of the crossing equations, by the pair of faces (0-based ρ).
pub(crate) fn crossing_label(a: usize, b: usize) -> &'static str {
    match (a.min(b), a.max(b)) {
        (0, 1) => "D1=D2 (eq. 20-22)",
        (0, 2) => "D1=D3 (eq. 20-22)",
        _ => "D2=D3 (eq. 20-22)",
    }
}

/// The six pairs of the four forces, in the order the direction tests visit them.
const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// The geometry of one problem: wrenches, the three moving faces, the fixed face.
pub(crate) struct Setup {
    pub(crate) alphas: [f64; 4],
    /// (sin α, cos α) of the four forces, computed once.
    pub(crate) sin_cos: [(f64, f64); 4],
    pub(crate) known: [Wrench; 3],
    /// D_ρ(τ₄), ρ = 0..3: the face through ω₄ and the two known fingers other than ρ.
    pub(crate) faces: [FaceDistance; 3],
    /// Which faces do not depend on τ₄.
    pub(crate) constant: [bool; 3],
    /// Distance to the fixed face {ω₁, ω₂, ω₃} (does not depend on τ₄).
    pub(crate) d0: f64,
    /// The size of the problem's torques, the unit the crossing quartics are solved in.
    pub(crate) unit: f64,
    /// Roots of D_a = D_b inside R_fc4 per pair (0,1), (0,2), (1,2), once computed.
    pub(crate) crossing_cache: [OnceCell<Roots>; 3],
}

impl Setup {
    pub(crate) fn new(p: &Problem) -> Self {
        let f = p.fingers;
        let sc = [f[0].alpha, f[1].alpha, f[2].alpha, p.alpha4].map(f64::sin_cos);
        let known = [0, 1, 2].map(|m| [sc[m].1, sc[m].0, p.lambda * f[m].tau]);
        let faces = [0usize, 1, 2].map(|rho| {
            let (nu, sigma) = match rho {
                0 => (1, 2),
                1 => (0, 2),
                _ => (0, 1),
            };
            FaceDistance::from_unit_forces(
                sc[nu],
                f[nu].tau,
                sc[sigma],
                f[sigma].tau,
                sc[3],
                p.lambda,
            )
        });
        Setup {
            alphas: [f[0].alpha, f[1].alpha, f[2].alpha, p.alpha4],
            sin_cos: sc,
            known,
            faces,
            constant: faces.map(|x| x.is_constant()),
            d0: plane_distance(known[0], known[1], known[2]).unwrap_or(0.0),
            unit: [f[0].tau, f[1].tau, f[2].tau, p.tau_range[0], p.tau_range[1]]
                .iter()
                .fold(0.0_f64, |m, t| m.max(t.abs()))
                .max(f64::MIN_POSITIVE.sqrt()),
            crossing_cache: Default::default(),
        }
    }

    /// Whether some pair of forces a, b is parallel (|sin(α_a − α_b)| < [`PARALLEL`]) with
    /// cos(α_a − α_b) of the sign `same` asks for (positive: the same direction, negative:
    /// opposite). The answer is that of sin and cos of the difference; the sine is evaluated
    /// only where sin α_a cos α_b − cos α_a sin α_b, from the sines and cosines at hand, is
    /// not clearly above the tolerance: its rounding error (a few 10⁻¹⁶) and that of the
    /// difference α_a − α_b (half an ulp of the larger angle) are below `slack`.
    pub(crate) fn parallel_pair(&self, same: bool) -> bool {
        PAIRS.iter().any(|&(a, b)| {
            let ((sa, ca), (sb, cb)) = (self.sin_cos[a], self.sin_cos[b]);
            let (x, y) = (self.alphas[a], self.alphas[b]);
            let slack = 1e-15 + f64::EPSILON * (x.abs() + y.abs());
            if (sa * cb - ca * sb).abs() > PARALLEL + slack {
                return false;
            }
            let d = x - y;
            d.sin().abs() < PARALLEL && (if same { d.cos() > 0.0 } else { d.cos() < 0.0 })
        })
    }

    /// min of the moving faces that depend on τ₄ (the function the optimum maximises).
    pub(crate) fn moving(&self, tau: f64) -> f64 {
        (0..3)
            .filter(|&r| !self.constant[r])
            .map(|r| self.faces[r].eval(tau))
            .fold(f64::INFINITY, f64::min)
    }

    /// Q(τ₄): the smallest distance to the four faces, 0 outside R_fc4.
    pub(crate) fn quality(&self, range: &FcRange, tau: f64) -> f64 {
        if !range.contains(tau) {
            return 0.0;
        }
        self.faces
            .iter()
            .map(|f| f.eval(tau))
            .fold(self.d0, f64::min)
    }

    /// Roots of D_a = D_b inside R_fc4, solved once per pair (the tie-break reuses them).
    pub(crate) fn crossings(&self, a: usize, b: usize, range: &FcRange) -> Roots {
        let pair = a + b - 1; // (0,1) → 0, (0,2) → 1, (1,2) → 2
        *self.crossing_cache[pair].get_or_init(|| {
            real_roots(&self.faces[a].crossing_poly(&self.faces[b], self.unit)).map_filter(
                |u| self.polish(a, b, range, u * self.unit),
                |t| range.contains(t),
            )
        })
    }

    /// A root of D_a = D_b refined on the faces themselves: the quartic's coefficients lose
    /// the root when the torques are large next to their differences (a centre of mass 10⁶
    /// away from a unit triangle put τ' 2·10⁻⁹ off, relative, and Q 3 % below the best,
    /// issue 20), while D_a − D_b itself is evaluated to about the rounding of the wrenches.
    /// The root is bracketed by steps doubling away from it (kept inside R_fc4 when it lies
    /// there) and bisected; without a sign change nearby it is kept as it is.
    fn polish(&self, a: usize, b: usize, range: &FcRange, root: f64) -> f64 {
        let g = |t: f64| self.faces[a].eval(t) - self.faces[b].eval(t);
        let g0 = g(root);
        if !root.is_finite() || g0 == 0.0 || !g0.is_finite() {
            return root;
        }
        let inside = range.contains(root);
        let mut step = f64::EPSILON * root.abs().max(self.unit);
        let mut bracket = None;
        for _ in 0..64 {
            for t in [root - step, root + step] {
                if inside && !range.contains(t) {
                    continue;
                }
                let gt = g(t);
                if gt.is_finite() && (gt == 0.0 || (gt > 0.0) != (g0 > 0.0)) {
                    bracket = Some(if t < root { (t, root) } else { (root, t) });
                    break;
                }
            }
            if bracket.is_some() {
                break;
            }
            step *= 2.0;
        }
        let Some((mut lo, mut hi)) = bracket else {
            return root;
        };
        let lo_positive = g(lo) > 0.0;
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            let gm = g(mid);
            if gm == 0.0 {
                return mid;
            }
            if (gm > 0.0) == lo_positive {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The crossing of faces a and b inside R_fc4 where the moving faces are largest.
    pub(crate) fn best_crossing(&self, a: usize, b: usize, range: &FcRange) -> Option<f64> {
        self.crossings(a, b, range)
            .as_slice()
            .iter()
            .copied()
            .max_by(|x, y| self.moving(*x).total_cmp(&self.moving(*y)))
    }

    /// lim of the moving faces at an open end of R_fc4 (Proposition 1).
    pub(crate) fn moving_limit(&self) -> f64 {
        (0..3)
            .filter(|&r| !self.constant[r])
            .map(|r| self.faces[r].limit())
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fourth_finger::problem::Problem;
    use crate::test_rng::Rng;
    use std::f64::consts::PI;

    /// The direct test the filter stands in for: the sine and cosine of each difference.
    fn direct(alphas: [f64; 4], same: bool) -> bool {
        (0..4).any(|a| {
            (a + 1..4).any(|b| {
                let d = alphas[a] - alphas[b];
                d.sin().abs() < PARALLEL && if same { d.cos() > 0.0 } else { d.cos() < 0.0 }
            })
        })
    }

    #[test]
    fn the_parallel_filter_gives_the_direct_answer() {
        // Pairs at multiples of π plus offsets around the tolerance (1e-7 … 1e-12), angles up
        // to 10⁶ (where the difference itself rounds), and random directions.
        let mut rng = Rng::new(0x9a2a_11e1);
        let (mut hits, mut total) = ([0usize; 2], 0);
        for case in 0..200_000 {
            let big = [1.0, 10.0, 1e3, 1e6][case % 4];
            let mut alphas: [f64; 4] = std::array::from_fn(|_| rng.range(-big, big));
            if case % 3 != 0 {
                let (a, b) = (case % 4, (case / 4 + 1 + case % 4) % 4);
                let eps = rng.range(-1.0, 1.0) * 10f64.powi(-7 - (case % 6) as i32);
                let turns = [0.0, 1.0, 2.0, -3.0][(case / 7) % 4];
                if a != b {
                    alphas[b] = alphas[a] + turns * PI + eps;
                }
            }
            let p = Problem::new(
                [(alphas[0], 0.1), (alphas[1], -0.3), (alphas[2], 0.7)],
                alphas[3],
                [-1.0, 1.0],
            );
            let s = Setup::new(&p);
            for (i, same) in [true, false].into_iter().enumerate() {
                let want = direct(alphas, same);
                assert_eq!(s.parallel_pair(same), want, "{alphas:?} same={same}");
                hits[i] += usize::from(want);
            }
            total += 1;
        }
        // Both answers occur often: the cases straddle the tolerance.
        assert!(hits.iter().all(|&h| h > total / 50), "{hits:?} of {total}");
    }
}
