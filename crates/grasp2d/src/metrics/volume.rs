//! The volume of the grasp's wrench polytope P1 = ConvexHull(ω_i): a grasp-quality measure
//! that grows with the whole set of wrenches the grasp can apply (Li and Sastry 1988; Roa and
//! Suárez 2015, "Grasp quality measures: review and performance", §3.2, "volume of the GWS").
//!
//! V = Σ_facets det[a b c] / 6 over the outward-oriented facets of the exact hull
//! ([`crate::geometry::hull`]), each determinant exact and rounded once; 0 for a flat P1.
//! It is a volume in wrench space, so its unit is force² × (λ·torque).

use crate::error::Result;
use crate::geometry::wrench::Wrench;
use crate::metrics::exact::{exact_det, validate, WrenchHull};

/// The volume of the convex hull of the wrenches (0 when they are coplanar).
///
/// ```
/// use grasp2d::metrics::volume::volume;
/// let cube: Vec<[f64; 3]> = (0..8)
///     .map(|i| [(i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2 & 1) as f64])
///     .collect();
/// assert!((volume(&cube)? - 1.0).abs() < 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s (empty, too many, non-finite, naming the wrench).
pub fn volume(wrenches: &[Wrench]) -> Result<f64> {
    validate(wrenches)?;
    let Some(hull) = WrenchHull::new(wrenches)? else {
        return Ok(0.0);
    };
    let p = &hull.scaled.points;
    // Orient: interior points are below each facet, det[a b c] = orient(a, b, c, 0) > 0 when
    // the origin is inside; the signed tetrahedra from the origin sum to the volume anyway.
    let six_v: f64 = hull
        .facets
        .iter()
        .map(|f| exact_det(p[f[0]], p[f[1]], p[f[2]]))
        .sum();
    Ok(hull.scaled.unscale_degree(six_v.max(0.0) / 6.0, 3))
}
