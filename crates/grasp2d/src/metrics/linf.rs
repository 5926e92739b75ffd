//! The L∞ Ferrari–Canny quality: each finger's force bounded by 1 (instead of their sum).
//!
//! Ferrari and Canny (1992), "Planning optimal grasps", §3: with |f_i| ≤ 1 per contact the
//! wrenches the grasp can apply fill the Minkowski sum P∞ = ⊕_i conv(0, primitives of contact
//! i), and Q∞ is the distance from the origin to the nearest facet of P∞. For a frictionless
//! contact its set is the segment [0, ω_i] (P∞ is a zonotope); with friction it is the triangle
//! conv(0, ω_l, ω_r) of the cone's two edge wrenches (paper 001, eq. 2–7). Q∞ ≥ Q1.
//!
//! Computation: the support function of P∞ is h(n) = Σ_i max(0, max_j n·ω_ij), and the distance
//! from an interior origin to the boundary is min over unit n of h(n), reached at a facet normal.
//! Every facet of a Minkowski sum of polytopes is a sum of faces of the summands, so its normal
//! is the cross product of two edge directions of the summands (two of one triangle, or one each
//! of two summands); Q∞ is the minimum of h(n)/|n| over all those cross products (the other
//! candidates only give larger values). Force closure — the origin strictly inside P∞, which is
//! the origin strictly inside P1, the same positive span — is decided exactly first
//! ([`crate::metrics::exact`]); Q∞ = 0 otherwise. O(E² N) for E edge directions: at most
//! [`MAX_LINF_WRENCHES`] primitive wrenches.

use crate::error::{Error, Result};
use crate::geometry::wrench::{cross3, dot3, norm3, sub3, Wrench};
use crate::metrics::exact::{decide, validate};

/// Most primitive wrenches [`linf_quality`] takes (its cost grows as the cube).
pub const MAX_LINF_WRENCHES: usize = 256;

/// Q∞ of a grasp given by each contact's primitive wrenches (one for a frictionless contact,
/// the two cone edges with friction; any number per contact is accepted).
///
/// ```
/// use grasp2d::metrics::linf::linf_quality;
/// // The six unit axes as six frictionless contacts: P∞ is the cube [-1, 1]³.
/// let axes: Vec<Vec<[f64; 3]>> = (0..6)
///     .map(|i| { let mut w = [0.0; 3]; w[i / 2] = if i % 2 == 0 { 1.0 } else { -1.0 }; vec![w] })
///     .collect();
/// assert!((linf_quality(&axes)? - 1.0).abs() < 1e-15);
/// # Ok::<(), grasp2d::Error>(())
/// ```
///
/// # Errors
/// [`crate::metrics::exact::validate`]'s on all the wrenches together, and more than
/// [`MAX_LINF_WRENCHES`] of them (field `metrics`).
pub fn linf_quality(contacts: &[Vec<Wrench>]) -> Result<f64> {
    let all: Vec<Wrench> = contacts.iter().flatten().copied().collect();
    validate(&all)?;
    if all.len() > MAX_LINF_WRENCHES {
        return Err(Error::invalid(
            "metrics",
            format!(
                "linf takes at most {MAX_LINF_WRENCHES} primitive wrenches, got {}",
                all.len()
            ),
        ));
    }
    if !decide(&all)?.force_closure {
        return Ok(0.0);
    }
    // Scale so the largest component is 1 (the answer scales linearly).
    let m = all.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    let groups: Vec<Vec<Wrench>> = contacts
        .iter()
        .map(|g| g.iter().map(|w| w.map(|x| x / m)).collect())
        .collect();
    // Edge directions of each summand conv(0, ω_i1, …): all differences of its points.
    let mut edges: Vec<Wrench> = Vec::new();
    for g in &groups {
        let mut pts = vec![[0.0; 3]];
        pts.extend(g.iter().copied());
        for i in 0..pts.len() {
            for j in i + 1..pts.len() {
                edges.push(sub3(pts[j], pts[i]));
            }
        }
    }
    let support = |n: Wrench| -> f64 {
        groups
            .iter()
            .map(|g| g.iter().fold(0.0_f64, |s, &w| s.max(dot3(n, w))))
            .sum()
    };
    let mut q = f64::INFINITY;
    for i in 0..edges.len() {
        for j in i + 1..edges.len() {
            let n = cross3(edges[i], edges[j]);
            let nn = norm3(n);
            // Parallel edges span no facet; a cross product at rounding level is one too.
            if nn.is_nan() || nn <= 1e-12 * norm3(edges[i]) * norm3(edges[j]) {
                continue;
            }
            let u = n.map(|x| x / nn);
            q = q.min(support(u)).min(support(u.map(|x| -x)));
        }
    }
    Ok(if q.is_finite() { q * m } else { 0.0 })
}
