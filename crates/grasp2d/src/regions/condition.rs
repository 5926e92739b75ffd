//! The force-closure condition of four frictionless contacts (paper 001, section 3.2,
//! eq. 17–19): sign(δ) ≠ sign(ε), with δ = β_{j,h}τ_j + β_{k,h}τ_k − τ_h (eq. 18) and
//! ε = β_{j,i}τ_j + β_{k,i}τ_k − τ_i (eq. 19), τ_j, τ_k the Limited and τ_h, τ_i the Infinite
//! torques of [`crate::regions::nominal::split`]. δ and ε are linear forms in the four torques
//! whose coefficients depend on the directions only; with friction (eq. 21–22) they become
//! affine in the normal torques ([`crate::regions::decomposition`]).
//!
//! δ is det(ω_j, ω_k, ω_h)/sin(θ_j − θ_k), and ε likewise: eq. 17 says that two of the
//! cofactors of [`crate::metrics::closure::cofactors`] agree, and the directions guarantee the
//! other two then agree as well. The tests below check the three tests against each other.

use crate::error::Result;
use crate::regions::nominal::{self, Split};

/// The condition of eq. 17–19 for four frictionless contacts of directions θ₀..θ₃.
///
/// `delta` and `epsilon` are the coefficients of δ (eq. 18) and ε (eq. 19) on the four torques
/// (in the order given): δ = Σ `delta[m]`·τ_m. The contacts are force-closure iff δ·ε < 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// The Limited pair (j, k) and the Infinite pair (h, i).
    pub split: Split,
    /// Coefficients of δ: β_{j,h} at j, β_{k,h} at k, −1 at h, 0 at i.
    pub delta: [f64; 4],
    /// Coefficients of ε: β_{j,i} at j, β_{k,i} at k, −1 at i, 0 at h.
    pub epsilon: [f64; 4],
}

impl Condition {
    /// Build the condition from the directions; `Ok(None)` when the forces do not positively
    /// span the plane (no torques give force closure).
    ///
    /// ```
    /// use grasp2d::regions::condition::Condition;
    /// use std::f64::consts::PI;
    /// let c = Condition::new(&[0.0, PI / 2.0, PI, 1.5 * PI])?.unwrap();
    /// // The four normals of a square at its sides' middles: no torque, on the boundary.
    /// assert!(!c.holds(&[0.0; 4]));
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(thetas: &[f64; 4]) -> Result<Option<Self>> {
        let Some(split) = nominal::split(thetas)? else {
            return Ok(None);
        };
        let [j, k] = split.limited;
        let [h, i] = split.infinite;
        let form = |target: usize| -> Result<[f64; 4]> {
            let [bj, bk] = nominal::beta(thetas[target], thetas[j], thetas[k])?;
            let mut f = [0.0; 4];
            f[j] = bj;
            f[k] = bk;
            f[target] = -1.0;
            Ok(f)
        };
        Ok(Some(Condition {
            split,
            delta: form(h)?,
            epsilon: form(i)?,
        }))
    }

    /// δ at the torques `tau` (eq. 18).
    ///
    /// ```
    /// use grasp2d::regions::condition::Condition;
    /// use std::f64::consts::PI;
    /// let c = Condition::new(&[0.0, PI / 2.0, PI, 1.5 * PI])?.unwrap();
    /// let (a, b) = ([0.1, 0.0, 0.0, 0.0], [0.2, 0.0, 0.0, 0.0]);
    /// assert!((2.0 * c.delta_at(&a) - c.delta_at(&b)).abs() < 1e-12); // linear in the torques
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn delta_at(&self, tau: &[f64; 4]) -> f64 {
        dot4(&self.delta, tau)
    }

    /// ε at the torques `tau` (eq. 19).
    ///
    /// ```
    /// use grasp2d::regions::condition::Condition;
    /// use std::f64::consts::PI;
    /// let c = Condition::new(&[0.0, PI / 2.0, PI, 1.5 * PI])?.unwrap();
    /// assert_eq!(c.epsilon_at(&[0.0; 4]), 0.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn epsilon_at(&self, tau: &[f64; 4]) -> f64 {
        dot4(&self.epsilon, tau)
    }

    /// sign(δ) ≠ sign(ε) with both nonzero (eq. 17): force closure.
    ///
    /// ```
    /// use grasp2d::regions::condition::Condition;
    /// use std::f64::consts::PI;
    /// let c = Condition::new(&[0.0, PI / 2.0, PI, 1.5 * PI])?.unwrap();
    /// // sign(δ) ≠ sign(ε) is the test, δ and ε linear in the torques.
    /// let tau = [0.1, -0.2, 0.3, 0.05];
    /// assert_eq!(c.holds(&tau), c.delta_at(&tau).signum() * c.epsilon_at(&tau).signum() < 0.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn holds(&self, tau: &[f64; 4]) -> bool {
        self.delta_at(tau) * self.epsilon_at(tau) < 0.0
    }
}

fn dot4(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::{det3, wrench, Wrench};
    use crate::metrics::closure::{cofactor_sign, is_force_closure};
    use crate::test_rng::Rng;

    #[test]
    fn three_tests_agree_on_random_quadruples() {
        let mut rng = Rng::new(7);
        let (mut fc, mut not) = (0, 0);
        for _ in 0..400 {
            let th: [f64; 4] = std::array::from_fn(|_| rng.range(0.0, std::f64::consts::TAU));
            let tau: [f64; 4] = std::array::from_fn(|_| rng.range(-2.0, 2.0));
            let w: [Wrench; 4] = std::array::from_fn(|m| wrench(th[m], tau[m], 1.0));
            let cof = cofactor_sign(&w) != 0;
            let lp = is_force_closure(&w).unwrap();
            assert_eq!(cof, lp, "{th:?} {tau:?}");
            match Condition::new(&th).unwrap() {
                Some(c) => assert_eq!(c.holds(&tau), cof, "{th:?} {tau:?}"),
                None => assert!(!cof),
            }
            if cof {
                fc += 1
            } else {
                not += 1
            }
        }
        assert!(fc > 30 && not > 30, "{fc} {not}");
    }

    #[test]
    fn delta_is_a_scaled_cofactor() {
        let th = [
            0.0,
            100f64.to_radians(),
            190f64.to_radians(),
            270f64.to_radians(),
        ];
        let c = Condition::new(&th).unwrap().unwrap();
        let [j, k] = c.split.limited;
        let [h, _] = c.split.infinite;
        let tau = [0.3, -0.7, 1.1, 0.4];
        let w: [Wrench; 4] = std::array::from_fn(|m| wrench(th[m], tau[m], 1.0));
        let d = det3(w[j], w[k], w[h]) / (th[j] - th[k]).sin();
        assert!((c.delta_at(&tau) - d).abs() < 1e-12);
    }
}
