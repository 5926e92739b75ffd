//! Upper bounds on Q over a box of torques, from support functions (docs/synthesis.md,
//! "The bounds").
//!
//! For any unit vector u of wrench space and any four wrenches W, Q(W) ≤ max(0, max_i ⟨u, ω_i⟩):
//! when the origin is strictly inside conv W, the ball of radius Q about it lies in conv W, so
//! Q·u ∈ conv W and Q = ⟨u, Q·u⟩ ≤ max_i ⟨u, ω_i⟩; otherwise Q = 0. Over a box of torques
//! τ_i ∈ [c_i − h_i, c_i + h_i] the right-hand side is maximised exactly, since ⟨u, ω_i⟩ is
//! affine in τ_i with slope λu_z: max_i (⟨u, ω_i(c)⟩ + λ|u_z|h_i). Any set of directions gives a
//! valid bound (its minimum); the face normals of the tetrahedron at a point of the box make it
//! tight as the box shrinks, and the horizontal directions give Q_f (Lemma 1).

use crate::geometry::wrench::{cross3, dot3, norm3, sub3, Wrench};
use crate::tolerances::BOUND_SLACK;

/// The four faces' outward unit normals of the tetrahedron `w` (outward: away from the
/// opposite vertex); faces too flat to have a normal are skipped.
///
/// ```
/// use grasp2d::synthesis::bound::face_normals;
/// let w = [[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
/// let mut out = Vec::new();
/// face_normals(&w, &mut out);
/// assert_eq!(out.len(), 4);
/// ```
pub fn face_normals(w: &[Wrench; 4], out: &mut Vec<Wrench>) {
    const FACES: [[usize; 4]; 4] = [[1, 2, 3, 0], [0, 2, 3, 1], [0, 1, 3, 2], [0, 1, 2, 3]];
    for [a, b, c, opp] in FACES {
        let e1 = sub3(w[b], w[a]);
        let e2 = sub3(w[c], w[a]);
        let n = cross3(e1, e2);
        let nn = norm3(n);
        if !nn.is_finite() || nn <= 1e-14 * norm3(e1) * norm3(e2) {
            continue;
        }
        let s = if dot3(n, sub3(w[opp], w[a])) > 0.0 {
            -1.0 / nn
        } else {
            1.0 / nn
        };
        out.push([n[0] * s, n[1] * s, n[2] * s]);
    }
}

/// The box of four frictionless contacts: force directions (cos α, sin α), centre torques
/// and half-widths (physical units), and λ.
#[derive(Debug, Clone, Copy)]
pub struct TorqueBox {
    /// (cos α_i, sin α_i).
    pub forces: [[f64; 2]; 4],
    /// Centre torques c_i.
    pub centre: [f64; 4],
    /// Half-widths h_i ≥ 0.
    pub half: [f64; 4],
    /// λ.
    pub lambda: f64,
}

impl TorqueBox {
    /// max over the box of ⟨u, ω_i⟩, for each finger i (exact for the box).
    ///
    /// ```
    /// use grasp2d::synthesis::bound::TorqueBox;
    /// let b = TorqueBox { forces: [[1.0, 0.0]; 4], centre: [0.0; 4], half: [0.5; 4], lambda: 1.0 };
    /// // Along (0, 0, 1) the highest torque of each interval: 0.5.
    /// assert_eq!(b.supports([0.0, 0.0, 1.0]), [0.5; 4]);
    /// ```
    pub fn supports(&self, u: Wrench) -> [f64; 4] {
        std::array::from_fn(|i| {
            let [fx, fy] = self.forces[i];
            u[0] * fx
                + u[1] * fy
                + self.lambda * (u[2] * self.centre[i] + u[2].abs() * self.half[i])
        })
    }

    /// The unit normals of the planes through three fingers' highest wrenches (torques at
    /// the top of their intervals), pointing up, and through three fingers' lowest, pointing
    /// down: with Q_f, every facet of the hull of the four segments the box sweeps, so that
    /// [`TorqueBox::bound`] with them is the least support bound of the box
    /// (docs/synthesis.md, "Over a box"). Vertical or degenerate planes are skipped.
    ///
    /// ```
    /// use grasp2d::synthesis::bound::TorqueBox;
    /// let b = TorqueBox { forces: [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]], centre: [0.0; 4], half: [0.1; 4], lambda: 1.0 };
    /// let (normals, n) = b.hull_normals();
    /// // Unit normals, pointing up (torque component ≥ 0) or down.
    /// assert!(normals[..n].iter().all(|u| (grasp2d::geometry::wrench::norm3(*u) - 1.0).abs() < 1e-12));
    /// ```
    pub fn hull_normals(&self) -> ([Wrench; 8], usize) {
        const TRIANGLES: [[usize; 3]; 4] = [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]];
        let mut out = [[0.0; 3]; 8];
        let mut n_out = 0;
        let top: [f64; 4] = std::array::from_fn(|i| self.lambda * (self.centre[i] + self.half[i]));
        let bottom: [f64; 4] =
            std::array::from_fn(|i| self.lambda * (self.centre[i] - self.half[i]));
        for [a, b, c] in TRIANGLES {
            // The force parts of the edges, and so the normal's torque part, are those of
            // both sides: cross3(T_b − T_a, T_c − T_a) computed once for them.
            let (fa, fb, fc) = (self.forces[a], self.forces[b], self.forces[c]);
            let (ux, uy) = (fb[0] - fa[0], fb[1] - fa[1]);
            let (vx, vy) = (fc[0] - fa[0], fc[1] - fa[1]);
            let nz = ux * vy - uy * vx;
            if nz == 0.0 {
                continue;
            }
            for (z, side) in [(&top, 1.0), (&bottom, -1.0)] {
                let (uz, vz) = (z[b] - z[a], z[c] - z[a]);
                let n = [uy * vz - uz * vy, uz * vx - ux * vz, nz];
                let nn = norm3(n);
                if !(nn.is_finite() && nn > 0.0) {
                    continue;
                }
                let s = if nz * side > 0.0 { 1.0 / nn } else { -1.0 / nn };
                out[n_out] = [n[0] * s, n[1] * s, n[2] * s];
                n_out += 1;
            }
        }
        (out, n_out)
    }

    /// max over the box of max_i ⟨u, ω_i⟩ (exact for the box).
    ///
    /// ```
    /// use grasp2d::synthesis::bound::TorqueBox;
    /// let b = TorqueBox { forces: [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]], centre: [0.0; 4], half: [0.0; 4], lambda: 1.0 };
    /// assert_eq!(b.support([1.0, 0.0, 0.0]), 1.0);
    /// ```
    pub fn support(&self, u: Wrench) -> f64 {
        self.supports(u)
            .into_iter()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Upper bound on Q over the box: min over `normals` of [`TorqueBox::support`], never
    /// below 0, inflated by [`BOUND_SLACK`], then capped by `cap` (Q_f or the bound of a box
    /// containing this one, already inflated).
    ///
    /// ```
    /// use grasp2d::metrics::quality::tetrahedron_quality;
    /// use grasp2d::synthesis::bound::TorqueBox;
    /// // A box of width 0 is one grasp: its bound is at least the grasp's Q.
    /// let forces = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];
    /// let centre = [0.3, -0.2, 0.3, -0.2];
    /// let b = TorqueBox { forces, centre, half: [0.0; 4], lambda: 1.0 };
    /// let (normals, n) = b.hull_normals();
    /// let w: [[f64; 3]; 4] = std::array::from_fn(|i| [forces[i][0], forces[i][1], centre[i]]);
    /// assert!(b.bound(&normals[..n], f64::INFINITY) >= tetrahedron_quality(&w));
    /// ```
    pub fn bound(&self, normals: &[Wrench], cap: f64) -> f64 {
        let b = normals
            .iter()
            .map(|&u| self.support(u))
            .fold(f64::INFINITY, f64::min)
            .max(0.0);
        let scale = 1.0
            + self
                .centre
                .iter()
                .zip(self.half)
                .fold(0.0_f64, |m, (c, h)| m.max(c.abs() + h))
                * self.lambda;
        (b + BOUND_SLACK * scale).min(cap)
    }
}

/// Q_f of four force directions (eq. 12), inflated by [`BOUND_SLACK`]: the cap of every
/// box of an edge set. Four equal directions span a ray, not the plane: 0.
///
/// ```
/// use grasp2d::synthesis::bound::q_f_cap;
/// use std::f64::consts::PI;
/// assert!(q_f_cap(&[0.0, PI / 2.0, PI, 1.5 * PI]) > (PI / 4.0).cos());
/// assert_eq!(q_f_cap(&[1.0; 4]), 0.0);
/// ```
pub fn q_f_cap(alphas: &[f64; 4]) -> f64 {
    cap_of_q_f(crate::fourth_finger::force_space::q_f(alphas))
}

/// A Q_f as the cap of an edge set's boxes: inflated by [`BOUND_SLACK`], and 0 (no positive
/// span) kept 0, so that the set is pruned.
pub(crate) fn cap_of_q_f(q_f: f64) -> f64 {
    if q_f > 0.0 {
        q_f + BOUND_SLACK
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::wrench;
    use crate::metrics::quality::tetrahedron_quality;

    /// A small deterministic generator (the tests' own, xorshift).
    fn next(s: &mut u64) -> f64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn bound_holds_on_random_boxes() {
        let mut s = 0x9e3779b97f4a7c15u64;
        for _ in 0..3000 {
            let alphas: [f64; 4] = std::array::from_fn(|_| next(&mut s) * std::f64::consts::TAU);
            let centre: [f64; 4] = std::array::from_fn(|_| next(&mut s) * 2.0 - 1.0);
            let half: [f64; 4] = std::array::from_fn(|_| next(&mut s) * 0.3);
            let lambda = 0.5 + next(&mut s);
            let b = TorqueBox {
                forces: alphas.map(|a| [a.cos(), a.sin()]),
                centre,
                half,
                lambda,
            };
            let wc: [Wrench; 4] = std::array::from_fn(|i| wrench(alphas[i], centre[i], lambda));
            let mut normals = Vec::new();
            face_normals(&wc, &mut normals);
            let ub = b.bound(&normals, f64::INFINITY);
            assert!(ub + 1e-12 >= tetrahedron_quality(&wc));
            for _ in 0..20 {
                let w: [Wrench; 4] = std::array::from_fn(|i| {
                    let t = centre[i] + half[i] * (2.0 * next(&mut s) - 1.0);
                    wrench(alphas[i], t, lambda)
                });
                let q = tetrahedron_quality(&w);
                assert!(q <= ub, "Q {q} above the box bound {ub}");
                // The corollary: 1-Lipschitz in the largest displacement.
                let qc = tetrahedron_quality(&wc);
                let hmax = half.iter().fold(0.0_f64, |m, &h| m.max(h));
                assert!(q <= qc + lambda * hmax + 1e-12);
            }
        }
    }

    /// The bound along the hull normals is the Q of the hull of the box's eight extreme
    /// wrenches (every fingers' lowest and highest torque), computed by the general hull,
    /// never above the bound along the centre's face normals, and above Q at sampled grasps.
    #[test]
    fn hull_normals_give_the_least_support_bound() {
        use crate::metrics::quality::quality;
        let mut s = 0x5eed_1234_abcd_0987u64;
        let mut inside = 0;
        for case in 0..3000 {
            let mut alphas: [f64; 4] =
                std::array::from_fn(|_| next(&mut s) * std::f64::consts::TAU);
            if case % 5 == 0 {
                // Two fingers on one edge: a repeated direction.
                alphas[1] = alphas[0];
            }
            let centre: [f64; 4] = std::array::from_fn(|_| next(&mut s) * 2.0 - 1.0);
            let half: [f64; 4] = std::array::from_fn(|_| next(&mut s) * 0.3);
            let lambda = 0.5 + next(&mut s);
            let b = TorqueBox {
                forces: alphas.map(|a| [a.cos(), a.sin()]),
                centre,
                half,
                lambda,
            };
            let (hull, n_hull) = b.hull_normals();
            let cap = q_f_cap(&alphas);
            let ub = b.bound(&hull[..n_hull], cap);
            let ends: Vec<Wrench> = (0..8)
                .map(|k| {
                    let i = k % 4;
                    let side = if k < 4 { -1.0 } else { 1.0 };
                    wrench(alphas[i], centre[i] + side * half[i], lambda)
                })
                .collect();
            let q_hull = quality(&ends).unwrap();
            inside += usize::from(q_hull > 0.0);
            assert!(
                (ub - q_hull).abs() < 1e-9,
                "{ub} against the hull's {q_hull}"
            );
            let wc: [Wrench; 4] = std::array::from_fn(|i| wrench(alphas[i], centre[i], lambda));
            let mut normals = Vec::new();
            face_normals(&wc, &mut normals);
            assert!(ub <= b.bound(&normals, cap) + 1e-12);
            for _ in 0..20 {
                let w: [Wrench; 4] = std::array::from_fn(|i| {
                    let t = centre[i] + half[i] * (2.0 * next(&mut s) - 1.0);
                    wrench(alphas[i], t, lambda)
                });
                assert!(tetrahedron_quality(&w) <= ub);
            }
        }
        assert!(inside > 300, "only {inside} boxes hold the origin");
    }

    #[test]
    fn a_point_box_is_tight() {
        let alphas = [0.0, 1.7, 3.3, 4.8];
        let centre = [0.3, -0.2, 0.4, -0.1];
        let wc: [Wrench; 4] = std::array::from_fn(|i| wrench(alphas[i], centre[i], 1.0));
        let mut normals = Vec::new();
        face_normals(&wc, &mut normals);
        let b = TorqueBox {
            forces: alphas.map(|a| [a.cos(), a.sin()]),
            centre,
            half: [0.0; 4],
            lambda: 1.0,
        };
        let q = tetrahedron_quality(&wc);
        assert!(q > 0.0);
        assert!((b.bound(&normals, f64::INFINITY) - q).abs() < 1e-9);
    }
}
