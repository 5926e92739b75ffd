//! Points and vectors of the plane, `[x, y]`, and the few operations on them that the
//! polygon and its validation share (the 2-D counterpart of [`crate::geometry::wrench`]).

/// A point or vector of the plane, `[x, y]`.
pub type Point = [f64; 2];

/// Difference `a − b`.
pub fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1]]
}

/// The scalar cross product a × b = a_x b_y − a_y b_x.
pub fn cross(a: Point, b: Point) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// Euclidean norm.
pub fn norm(a: Point) -> f64 {
    a[0].hypot(a[1])
}
