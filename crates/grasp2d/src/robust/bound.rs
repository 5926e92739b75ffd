//! The two bounds of the worst-case search (`docs/robust.md`, "The bounds").
//!
//! * **Corners.** Over a box whose contacts each range over one piece of one edge (μ fixed),
//!   the least Q is exactly min(Q(every contact at its piece's lower-torque end), Q(every
//!   contact at its higher-torque end)): the two corners [`corners`] returns. Proof: Q(W) =
//!   max(0, min over unit u of max_j ⟨u, w_j⟩); for a fixed u every primitive of contact i has
//!   ⟨u, w⟩ affine in its normal torque with the one slope λ·a·u_z (a = cos φ or 1), so the
//!   least over the box of max_j ⟨u, w_j⟩, the contacts varying independently, is its value at
//!   the low corner when u_z ≥ 0 and at the high corner when u_z ≤ 0; exchanging the two
//!   minima, the least Q over the box is at least min(Q(low), Q(high)), and both corners are in
//!   the box.
//! * **Friction (Hausdorff).** |Q(W) − Q(W′)| ≤ max_j |w_j − w′_j| for any two sets matched
//!   wrench to wrench ([`friction_slack`] bounds that displacement when φ = atan μ moves).

use crate::error::Result;
use crate::geometry::contact::Convention;
use crate::geometry::point::{norm, sub};
use crate::geometry::polygon::Polygon;
use crate::robust::arc::Piece;
use crate::robust::grasp::{quality, Contact};

/// The two corners of a product of pieces (one per contact): every contact at its piece's end
/// of lower normal torque, and every one at its end of higher torque.
///
/// ```
/// use grasp2d::robust::{arc::Piece, bound::corners};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let [low, high] = corners(&square, &[Piece { edge: 0, t0: 0.2, t1: 0.4 }]);
/// // On the bottom side the torque rises with t: the low corner is at t0.
/// assert_eq!((low[0], high[0]), ((0, 0.2), (0, 0.4)));
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn corners(poly: &Polygon, product: &[Piece]) -> [Vec<Contact>; 2] {
    let mut low = Vec::with_capacity(product.len());
    let mut high = Vec::with_capacity(product.len());
    for p in product {
        let e = poly.edge(p.edge);
        if e.tau_end >= e.tau_start {
            low.push((p.edge, p.t0));
            high.push((p.edge, p.t1));
        } else {
            low.push((p.edge, p.t1));
            high.push((p.edge, p.t0));
        }
    }
    [low, high]
}

/// The least Q over a product of pieces at friction μ (exact, [`corners`]), with the corner
/// that has it.
///
/// # Errors
/// As [`quality`].
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{arc::Piece, bound::corner_minimum, grasp::quality};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let product = [Piece { edge: 3, t0: 0.4, t1: 0.6 }, Piece { edge: 1, t0: 0.4, t1: 0.6 }];
/// let (q, at) = corner_minimum(&square, &product, 0.5, 1.0, Convention::Exact)?;
/// assert_eq!(q, quality(&square, &at, 0.5, 1.0, Convention::Exact)?);
/// // The least: no worse than the middle of the box.
/// assert!(q <= quality(&square, &[(3, 0.5), (1, 0.5)], 0.5, 1.0, Convention::Exact)?);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn corner_minimum(
    poly: &Polygon,
    product: &[Piece],
    mu: f64,
    lambda: f64,
    convention: Convention,
) -> Result<(f64, Vec<Contact>)> {
    let [low, high] = corners(poly, product);
    let ql = quality(poly, &low, mu, lambda, convention)?;
    let qh = quality(poly, &high, mu, lambda, convention)?;
    Ok(if ql <= qh { (ql, low) } else { (qh, high) })
}

/// The largest distance from the centre of mass to a contact of the product (at a piece's end:
/// the distance is convex along a segment).
///
/// ```
/// use grasp2d::robust::{arc::Piece, bound::max_radius};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let r = max_radius(&square, &[Piece { edge: 0, t0: 0.0, t1: 0.5 }]);
/// assert!((r - 0.5f64.hypot(0.5)).abs() < 1e-12); // at the corner (0, 0)
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn max_radius(poly: &Polygon, product: &[Piece]) -> f64 {
    let c = poly.center_of_mass();
    product
        .iter()
        .map(|p| {
            let e = poly.edge(p.edge);
            norm(sub(e.point_at(p.t0), c)).max(norm(sub(e.point_at(p.t1), c)))
        })
        .fold(0.0, f64::max)
}

/// A bound on how far any primitive wrench moves when φ = atan μ moves by at most `dphi`, its
/// contact at distance at most `r` from the centre of mass, the contact point fixed: the force
/// turns by |Δφ| (a chord ≤ its arc) and the torque, (p − c) × u (exact convention) or
/// τ_n ± sin φ·d (paper; |d| ≤ |p − c|), by at most r·|Δφ|, so |Δw| ≤ |Δφ|·√(1 + λ²r²).
///
/// ```
/// use grasp2d::robust::bound::friction_slack;
/// assert!((friction_slack(0.1, 1.0, 1.0) - 0.1 * 2f64.sqrt()).abs() < 1e-15);
/// assert_eq!(friction_slack(0.0, 1.0, 1.0), 0.0);
/// ```
pub fn friction_slack(dphi: f64, r: f64, lambda: f64) -> f64 {
    dphi * (1.0 + (lambda * r).powi(2)).sqrt()
}

/// The bound of one box: the pieces `product` × μ ∈ `mu`. Returns `(bound, q, worst)`: every
/// grasp of the box has Q ≥ `bound` (≥ 0), and `worst` at the interval's centre μ_c is a grasp
/// of the box with Q = `q`: the least corner Q at μ_c ([`corner_minimum`]) less
/// [`friction_slack`] of the larger half of the interval in φ (a few ulps added for the
/// rounding of atan) and `slack`, the allowance for the rounding of Q.
///
/// # Errors
/// As [`quality`].
///
/// ```
/// use grasp2d::geometry::contact::Convention;
/// use grasp2d::robust::{arc::Piece, bound::box_bound};
/// let square = grasp2d::Polygon::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], None)?;
/// let product = [Piece { edge: 3, t0: 0.4, t1: 0.6 }, Piece { edge: 1, t0: 0.4, t1: 0.6 }];
/// let (bound, q, _) = box_bound(&square, &product, [0.4, 0.6], 1.0, Convention::Exact, 0.0)?;
/// assert!(0.0 <= bound && bound <= q);
/// # Ok::<(), grasp2d::Error>(())
/// ```
pub fn box_bound(
    poly: &Polygon,
    product: &[Piece],
    mu: [f64; 2],
    lambda: f64,
    convention: Convention,
    slack: f64,
) -> Result<(f64, f64, Vec<Contact>)> {
    let mc = 0.5 * (mu[0] + mu[1]);
    let (q, c) = corner_minimum(poly, product, mc, lambda, convention)?;
    let dphi = (mu[1].atan() - mc.atan()).max(mc.atan() - mu[0].atan());
    let eps = if dphi > 0.0 {
        friction_slack(dphi + 4.0 * f64::EPSILON, max_radius(poly, product), lambda)
    } else {
        0.0
    };
    // Q ≥ 0 always.
    Ok(((q - eps - slack).max(0.0), q, c))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::Rng;

    fn star(rng: &mut Rng, n: usize) -> Polygon {
        let v: Vec<_> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * (i as f64 + rng.range(0.0, 0.6)) / n as f64;
                let r = rng.range(0.5, 1.5);
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        Polygon::new(v, None).unwrap()
    }

    /// The corner theorem against sampling of the box (the tests' own uniform points).
    #[test]
    fn corners_are_the_least_q_of_a_box() {
        let mut rng = Rng::new(23);
        let mut positive = 0;
        for case in 0..300 {
            let poly = star(&mut rng, 5 + case % 6);
            let k = 2 + case % 3;
            let mu = if case.is_multiple_of(2) {
                0.0
            } else {
                rng.range(0.1, 0.8)
            };
            let k = if mu == 0.0 { 4 } else { k };
            // A box around a force-closure grasp when one turns up in 50 tries.
            let mut product = Vec::new();
            for _ in 0..50 {
                product = (0..k)
                    .map(|_| {
                        let a = rng.next();
                        let b = (a + rng.range(0.0, 0.3)).min(1.0);
                        Piece {
                            edge: rng.below(poly.len()),
                            t0: a,
                            t1: b,
                        }
                    })
                    .collect();
                let mid: Vec<Contact> = product
                    .iter()
                    .map(|p| (p.edge, 0.5 * (p.t0 + p.t1)))
                    .collect();
                if quality(&poly, &mid, mu, 1.0, Convention::Exact).unwrap() > 0.0 {
                    break;
                }
            }
            let conv = Convention::Exact;
            let (q, worst) = corner_minimum(&poly, &product, mu, 1.0, conv).unwrap();
            assert_eq!(q, quality(&poly, &worst, mu, 1.0, conv).unwrap());
            if q > 0.0 {
                positive += 1;
            }
            for _ in 0..60 {
                let c: Vec<Contact> = product
                    .iter()
                    .map(|p| (p.edge, rng.range(p.t0, p.t1)))
                    .collect();
                let qs = quality(&poly, &c, mu, 1.0, conv).unwrap();
                assert!(qs >= q - 1e-12, "case {case}: sample {qs} below corner {q}");
            }
        }
        assert!(positive > 100, "{positive}");
    }

    /// The box bound with a friction interval against sampling of contacts and μ.
    #[test]
    fn box_bound_is_below_the_sampled_box() {
        let mut rng = Rng::new(41);
        let (mut tight, mut positive) = (0, 0);
        for case in 0..300 {
            let poly = star(&mut rng, 5 + case % 6);
            let k = 2 + case % 3;
            let lo = rng.range(0.0, 0.6);
            let mu = [lo, lo + rng.range(0.0, 0.3)];
            let mut product = Vec::new();
            for _ in 0..50 {
                product = (0..k)
                    .map(|_| {
                        let a = rng.next();
                        let b = (a + rng.range(0.0, 0.2)).min(1.0);
                        Piece {
                            edge: rng.below(poly.len()),
                            t0: a,
                            t1: b,
                        }
                    })
                    .collect::<Vec<_>>();
                let mid: Vec<Contact> = product
                    .iter()
                    .map(|p| (p.edge, 0.5 * (p.t0 + p.t1)))
                    .collect();
                if quality(&poly, &mid, mu[1], 1.0, Convention::Exact).unwrap() > 0.0 {
                    break;
                }
            }
            let conv = if case.is_multiple_of(4) {
                Convention::Paper
            } else {
                Convention::Exact
            };
            let (b, q, worst) = box_bound(&poly, &product, mu, 1.0, conv, 0.0).unwrap();
            let mc = 0.5 * (mu[0] + mu[1]);
            assert_eq!(q, quality(&poly, &worst, mc, 1.0, conv).unwrap());
            assert!(b <= q);
            let mut least = f64::INFINITY;
            for _ in 0..80 {
                let c: Vec<Contact> = product
                    .iter()
                    .map(|p| (p.edge, rng.range(p.t0, p.t1)))
                    .collect();
                for m in [mu[0], mu[1], rng.range(mu[0], mu[1])] {
                    let qs = quality(&poly, &c, m, 1.0, conv).unwrap();
                    least = least.min(qs);
                    assert!(qs >= b - 1e-12, "case {case}: sample {qs} below bound {b}");
                }
            }
            if b > 0.0 {
                positive += 1;
                if b > 0.9 * least {
                    tight += 1;
                }
            }
        }
        assert!(positive > 80 && tight > 10, "{positive} {tight}");
    }
}
