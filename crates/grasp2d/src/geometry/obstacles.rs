//! Obstacles around the object — the neighbouring parts, bin walls, a table — and the test a
//! jaw's approach must pass: coming from outside along the closing line to its contact, it
//! may not meet any of them. Fingers coming along a contact's normal pass the same kind of
//! test in [`crate::geometry::fingertip`], over [`Obstacles::segments`].
//!
//! An obstacle is a closed ring of at least two points (two: one segment, such as a finite
//! table line); only its boundary is used (a jaw coming from outside that would end inside an
//! obstacle crosses its boundary on the way). With point pads a jaw's approach is the ray from
//! its contact outward along the closing line: jaw 1's p₁ − s·u, jaw 2's p₂ + s·u, s ≥ 0. It
//! is blocked when it meets an obstacle's edge anywhere, touching included (within 10⁻⁹ of the
//! scene's extent: rounding errs towards "blocked", so a grasp reported free is free).

use crate::error::{finite, Error, Result};
use crate::geometry::point::{cross, sub};
use crate::geometry::polygon::Point;

/// The obstacles of a scene (none by default).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Obstacles {
    rings: Vec<Vec<Point>>,
}

impl Obstacles {
    /// No obstacles.
    ///
    /// ```
    /// let o = grasp2d::gripper::Obstacles::none();
    /// assert!(o.is_empty() && o.rings().is_empty());
    /// ```
    pub fn none() -> Self {
        Obstacles::default()
    }

    /// Obstacles from rings of points (each at least two, finite); errors name
    /// `obstacles[k]` or `obstacles[k][j]`.
    ///
    /// ```
    /// use grasp2d::gripper::Obstacles;
    /// let table = Obstacles::new(vec![vec![[-5.0, -1.0], [5.0, -1.0]]])?;
    /// assert_eq!(table.rings().len(), 1);
    /// assert!(Obstacles::new(vec![vec![[f64::NAN, 0.0]]]).is_err());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn new(rings: Vec<Vec<Point>>) -> Result<Self> {
        for (k, r) in rings.iter().enumerate() {
            if r.len() < 2 {
                return Err(Error::invalid(
                    format!("obstacles[{k}]"),
                    format!("needs at least 2 points (a segment), got {}", r.len()),
                ));
            }
            for (j, p) in r.iter().enumerate() {
                finite(format!("obstacles[{k}][{j}][0]"), p[0])?;
                finite(format!("obstacles[{k}][{j}][1]"), p[1])?;
            }
        }
        Ok(Obstacles { rings })
    }

    /// The rings.
    ///
    /// ```
    /// use grasp2d::gripper::Obstacles;
    /// let o = Obstacles::new(vec![vec![[0.0, -2.0], [1.0, -2.0], [0.5, -3.0]]])?;
    /// assert_eq!(o.rings()[0].len(), 3);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn rings(&self) -> &[Vec<Point>] {
        &self.rings
    }

    /// No obstacle at all.
    ///
    /// ```
    /// use grasp2d::gripper::Obstacles;
    /// assert!(Obstacles::none().is_empty());
    /// assert!(!Obstacles::new(vec![vec![[0.0, -2.0], [1.0, -2.0]]])?.is_empty());
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn is_empty(&self) -> bool {
        self.rings.is_empty()
    }

    /// Every edge of every ring as a segment `(a, b)` (a ring of two points is one segment,
    /// a longer ring is closed).
    ///
    /// ```
    /// use grasp2d::gripper::Obstacles;
    /// let table = vec![[0.0, -1.0], [1.0, -1.0]];
    /// let triangle = vec![[0.0, 2.0], [1.0, 2.0], [0.5, 3.0]];
    /// assert_eq!(Obstacles::new(vec![table, triangle])?.segments().count(), 1 + 3);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn segments(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        self.rings.iter().flat_map(|r| {
            let n = r.len();
            let edges = if n == 2 { 1 } else { n };
            (0..edges).map(move |i| (r[i], r[(i + 1) % n]))
        })
    }

    /// The first obstacle the ray p + s·d (s ≥ 0) meets, if any; `scale` sets the slack
    /// (10⁻⁹ of it), which counts near misses as hits.
    ///
    /// ```
    /// use grasp2d::gripper::Obstacles;
    /// let table = Obstacles::new(vec![vec![[-5.0, -1.0], [5.0, -1.0]]])?;
    /// assert_eq!(table.ray_meets([0.0, 0.0], [0.0, -1.0], 1.0), Some(0));
    /// assert_eq!(table.ray_meets([0.0, 0.0], [0.0, 1.0], 1.0), None);
    /// # Ok::<(), grasp2d::Error>(())
    /// ```
    pub fn ray_meets(&self, p: Point, d: Point, scale: f64) -> Option<usize> {
        let slack = 1e-9 * scale;
        for (k, r) in self.rings.iter().enumerate() {
            let n = r.len();
            let edges = if n == 2 { 1 } else { n };
            for i in 0..edges {
                if ray_meets_segment(p, d, r[i], r[(i + 1) % n], slack) {
                    return Some(k);
                }
            }
        }
        None
    }
}

/// Does the ray p + s·d, s ≥ 0, come within `slack` of the segment [a, b]? Conservative: the
/// distance from the segment to the ray, computed through its end points and the crossing.
fn ray_meets_segment(p: Point, d: Point, a: Point, b: Point, slack: f64) -> bool {
    let nd = d[0].hypot(d[1]);
    if nd == 0.0 {
        return false;
    }
    let u = [d[0] / nd, d[1] / nd];
    // Distance from a point to the ray.
    let to_ray = |q: Point| {
        let w = sub(q, p);
        let s = w[0] * u[0] + w[1] * u[1];
        if s <= 0.0 {
            w[0].hypot(w[1])
        } else {
            cross(u, w).abs()
        }
    };
    if to_ray(a) <= slack || to_ray(b) <= slack {
        return true;
    }
    // A proper crossing: a and b on opposite sides of the ray's line, the crossing ahead.
    let (ha, hb) = (cross(u, sub(a, p)), cross(u, sub(b, p)));
    if (ha < 0.0) == (hb < 0.0) {
        return false;
    }
    let t = ha / (ha - hb);
    let q = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    let s = (q[0] - p[0]) * u[0] + (q[1] - p[1]) * u[1];
    s >= -slack
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_and_segments() {
        let o = Obstacles::new(vec![vec![[-1.0, -1.0], [3.0, -1.0]]]).unwrap();
        assert_eq!(o.ray_meets([0.0, 0.0], [0.0, -1.0], 1.0), Some(0));
        assert_eq!(o.ray_meets([0.0, 0.0], [0.0, 1.0], 1.0), None);
        assert_eq!(o.ray_meets([0.0, 0.0], [1.0, 0.0], 1.0), None);
        // Through an end point: a hit.
        assert_eq!(o.ray_meets([3.0, 0.0], [0.0, -1.0], 1.0), Some(0));
        assert_eq!(o.ray_meets([3.1, 0.0], [0.0, -1.0], 1.0), None);
        assert!(Obstacles::new(vec![vec![[0.0, 0.0]]]).is_err());
        assert!(Obstacles::new(vec![vec![[0.0, 0.0], [f64::NAN, 1.0]]]).is_err());
    }
}
