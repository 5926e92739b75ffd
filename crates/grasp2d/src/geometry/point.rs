//! Points and vectors of the plane, `[x, y]`, and the few operations on them that the
//! polygon and its validation share (the 2-D counterpart of [`crate::geometry::wrench`]).

/// A point or vector of the plane, `[x, y]`.
pub type Point = [f64; 2];

/// Difference `a − b`.
///
/// ```
/// assert_eq!(grasp2d::geometry::point::sub([3.0, 1.0], [1.0, 1.0]), [2.0, 0.0]);
/// ```
pub fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1]]
}

/// The scalar cross product a × b = a_x b_y − a_y b_x.
///
/// ```
/// use grasp2d::geometry::point::cross;
/// assert_eq!(cross([1.0, 0.0], [0.0, 1.0]), 1.0); // counter-clockwise: positive
/// assert_eq!(cross([0.0, 1.0], [1.0, 0.0]), -1.0);
/// ```
pub fn cross(a: Point, b: Point) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Euclidean norm.
///
/// ```
/// assert_eq!(grasp2d::geometry::point::norm([3.0, 4.0]), 5.0);
/// ```
pub fn norm(a: Point) -> f64 {
    a[0].hypot(a[1])
}
