//! One edge of a polygon and the torque along it (paper 000, section 2.1): the unit inward
//! force's torque τ changes by exactly the distance travelled along an edge, so τ is the
//! natural arc coordinate of a contact (docs/conventions.md, "Conventions"); an [`Edge`]
//! converts between its parameter `t ∈ [0, 1]`, the point and τ. Edges are made by
//! [`crate::geometry::polygon::Polygon::edge`].

use crate::error::{finite, Error, Result};
use crate::geometry::point::{cross, sub, Point};

/// One edge of a [`Polygon`](crate::geometry::polygon::Polygon), from vertex `index` to vertex `index + 1` of its ring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Edge {
    /// Index of the edge (and, on the exterior, of its first vertex).
    pub index: usize,
    /// The ring the edge lies on: 0 for the exterior, `k + 1` for hole `k`.
    pub ring: usize,
    /// First vertex.
    pub start: Point,
    /// Second vertex.
    pub end: Point,
    /// Length of the edge.
    pub length: f64,
    /// Direction of the inward normal, in `[0, 2π)`: the force direction of a frictionless contact.
    pub alpha: f64,
    /// Torque of the unit inward force applied at `start`, about the centre of mass.
    pub tau_start: f64,
    /// Torque of the unit inward force applied at `end`.
    pub tau_end: f64,
    /// Distance from the centre of mass to the edge's supporting line.
    pub line_distance: f64,
}

/// Torque about `center` of the unit force of direction `alpha` applied at `p`:
/// τ = (p − c)ₓ·f_y − (p − c)_y·f_x (docs/conventions.md, "Conventions").
///
/// ```
/// use grasp2d::geometry::polygon::torque;
/// // A unit force along +y at (1, 0) about the origin: torque +1 (counter-clockwise).
/// assert!((torque([1.0, 0.0], [0.0, 0.0], std::f64::consts::FRAC_PI_2) - 1.0).abs() < 1e-15);
/// ```
pub fn torque(p: Point, center: Point, alpha: f64) -> f64 {
    cross(sub(p, center), [alpha.cos(), alpha.sin()])
}

impl Edge {
    /// The torque range `[τ_min, τ_max]` of the unit inward force along the edge.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let [lo, hi] = square.edge(0).tau_range();
    /// assert!((lo + 0.5).abs() < 1e-15 && (hi - 0.5).abs() < 1e-15);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn tau_range(&self) -> [f64; 2] {
        [
            self.tau_start.min(self.tau_end),
            self.tau_start.max(self.tau_end),
        ]
    }

    /// The point at parameter `t ∈ [0, 1]` (0 = start vertex, 1 = end vertex).
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.edge(1).point_at(0.5), [1.0, 0.5]);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn point_at(&self, t: f64) -> Point {
        [
            self.start[0] + t * (self.end[0] - self.start[0]),
            self.start[1] + t * (self.end[1] - self.start[1]),
        ]
    }

    /// τ at parameter `t`: τ moves linearly from `tau_start` to `tau_end`.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let e = square.edge(0);
    /// assert!((e.tau_at(0.0) + 0.5).abs() < 1e-15 && e.tau_at(0.5).abs() < 1e-15);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn tau_at(&self, t: f64) -> f64 {
        self.tau_start + t * (self.tau_end - self.tau_start)
    }

    /// The parameter `t` of the contact whose torque is `tau` (may fall outside `[0, 1]`).
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let e = square.edge(0);
    /// assert!((e.t_at_tau(e.tau_at(0.3)) - 0.3).abs() < 1e-15);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn t_at_tau(&self, tau: f64) -> f64 {
        (tau - self.tau_start) / (self.tau_end - self.tau_start)
    }

    /// The point of the edge's line whose torque is `tau`.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// let [x, y] = square.edge(0).point_at_tau(0.0);
    /// assert!((x - 0.5).abs() < 1e-12 && y == 0.0);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn point_at_tau(&self, tau: f64) -> Point {
        self.point_at(self.t_at_tau(tau))
    }

    /// Validate a contact parameter given by the user; the error names `field`.
    ///
    /// ```
    /// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
    /// assert_eq!(square.edge(0).check_t(0.25, "t")?, 0.25);
    /// assert!(square.edge(0).check_t(1.5, "t").is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn check_t(&self, t: f64, field: &str) -> Result<f64> {
        finite(field, t)?;
        if !(0.0..=1.0).contains(&t) {
            return Err(Error::invalid(
                field,
                format!("contact parameter must lie in [0, 1] (0 = vertex {}, 1 = the next vertex), got {t}", self.index),
            ));
        }
        Ok(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::examples::paper_object;

    #[test]
    fn conversions_round_trip() {
        let poly = paper_object();
        for e in poly.edges() {
            for &t in &[0.0, 0.3, 1.0] {
                let tau = e.tau_at(t);
                assert!((e.t_at_tau(tau) - t).abs() < 1e-12);
                let p = e.point_at(t);
                assert!((torque(p, poly.center_of_mass(), e.alpha) - tau).abs() < 1e-12);
            }
        }
    }
}
