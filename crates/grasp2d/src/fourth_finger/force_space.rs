//! The force subspace: the polygon P_f, the bound Q_f and the internal bounds
//! (paper 000, section 2.2: eq. 12, Lemma 1, Definition 1).
//!
//! Contact forces are unit vectors, so the vertices of P_f lie on the unit circle and
//! every distance here is that of the origin to a chord: a chord joining directions
//! that are Δ apart lies at |cos(Δ/2)| from the origin.

use std::f64::consts::{PI, TAU};

/// `a` in `[0, 2π)`; the fmod of `rem_euclid` only for angles outside it. The key by which
/// every force direction is ordered ([`angular_order`], [`q_f_sorted`]).
///
/// ```
/// use grasp2d::fourth_finger::force_space::normalized;
/// assert_eq!(normalized(1.0), 1.0);
/// assert!((normalized(-1.0) - (std::f64::consts::TAU - 1.0)).abs() < 1e-15);
/// ```
pub fn normalized(a: f64) -> f64 {
    if (0.0..TAU).contains(&a) {
        a
    } else {
        a.rem_euclid(TAU)
    }
}

/// Distance from the origin to the chord joining the unit forces of directions `a` and `b`.
///
/// ```
/// use grasp2d::fourth_finger::force_space::chord_distance;
/// // Opposite forces: the chord passes through the origin.
/// assert!(chord_distance(0.0, std::f64::consts::PI) < 1e-15);
/// ```
pub fn chord_distance(a: f64, b: f64) -> f64 {
    ((a - b) * 0.5).cos().abs()
}

/// Angular order of the forces: indices sorted by direction in `[0, 2π)`, ties by index.
///
/// ```
/// use grasp2d::fourth_finger::force_space::angular_order;
/// assert_eq!(angular_order(&[3.0, -1.0, 1.0]), vec![2, 0, 1]); // -1 is 2π − 1
/// ```
pub fn angular_order(alphas: &[f64]) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..alphas.len()).collect();
    sort_by_angle(alphas, &mut idx);
    idx
}

fn sort_by_angle(alphas: &[f64], idx: &mut [usize]) {
    // Normalise once: rem_euclid is an fmod, too slow to repeat in every comparison.
    let mut keyed: Vec<(f64, usize)> = idx.iter().map(|&i| (normalized(alphas[i]), i)).collect();
    keyed.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    for (slot, (_, i)) in idx.iter_mut().zip(keyed) {
        *slot = i;
    }
}

/// [`angular_order`] of four forces, without allocating: a sorting network of five
/// compare-exchanges (the order is total, by direction then index, so any correct sort gives
/// this one; the synthesis asks it for every edge multiset).
fn order4(alphas: &[f64; 4]) -> [usize; 4] {
    let key = alphas.map(normalized);
    let mut idx = [0, 1, 2, 3];
    for (a, b) in [(0, 1), (2, 3), (0, 2), (1, 3), (1, 2)] {
        let (i, j) = (idx[a], idx[b]);
        if key[j].total_cmp(&key[i]).then(j.cmp(&i)).is_lt() {
            idx.swap(a, b);
        }
    }
    idx
}

/// The angular gaps between consecutive forces of the angular order (they add up to 2π).
fn gaps(alphas: &[f64], order: &[usize]) -> Vec<f64> {
    let n = order.len();
    (0..n).map(|m| gap(alphas, order, m)).collect()
}

fn gap(alphas: &[f64], order: &[usize], m: usize) -> f64 {
    let n = order.len();
    if n == 1 {
        return TAU;
    }
    let a = normalized(alphas[order[m]]);
    let b = normalized(alphas[order[(m + 1) % n]]);
    let d = b - a;
    // The last gap wraps around the circle: from the largest direction to the smallest, plus
    // 2π — the whole circle when every direction is the same (d = 0 there, not a gap of 0).
    if m + 1 == n {
        d + TAU
    } else {
        d
    }
}

/// Q_f = min over ∂P_f of ‖f‖ (eq. 12): the smallest chord distance of consecutive
/// forces, or 0 when the forces do not positively span the plane (some gap ≥ π, so the
/// origin is not strictly inside P_f). P_f is the projection of P₁ on the force plane, so
/// Q ≤ Q_f for any torques (Lemma 1). Duplicated directions are harmless; fewer than three
/// directions or a non-finite one give 0 (no closure can be certified).
///
/// ```
/// use grasp2d::fourth_finger::force_space::q_f;
/// use std::f64::consts::PI;
/// // Four forces a quarter turn apart: the square P_f, at cos(π/4) from the origin.
/// assert!((q_f(&[0.0, PI / 2.0, PI, 1.5 * PI]) - (PI / 4.0).cos()).abs() < 1e-15);
/// assert_eq!(q_f(&[0.0, 0.5, 1.0, 1.5]), 0.0); // all in a half-plane
/// ```
pub fn q_f(alphas: &[f64]) -> f64 {
    if alphas.len() < 3 || !alphas.iter().all(|a| a.is_finite()) {
        return 0.0;
    }
    of_largest_gap(largest_gap(alphas))
}

/// [`q_f`] of directions already in angular order: `keys` are [`normalized`] angles,
/// non-decreasing (the synthesis sorts them on stack arrays as it lists edge sets). The same
/// gaps of the same keys as [`q_f`], so the same value bit for bit.
///
/// ```
/// use grasp2d::fourth_finger::force_space::{q_f, q_f_sorted};
/// let keys = [0.5, 2.0, 3.5, 5.0];
/// assert_eq!(q_f_sorted(&keys), q_f(&[3.5, 0.5, 5.0, 2.0]));
/// ```
pub fn q_f_sorted(keys: &[f64]) -> f64 {
    let (Some(&first), Some(&last)) = (keys.first(), keys.last()) else {
        return 0.0;
    };
    if keys.len() < 3 || !keys.iter().all(|a| a.is_finite()) {
        return 0.0;
    }
    // The gap that wraps around the circle, then the consecutive ones.
    let largest = keys
        .windows(2)
        .fold(first - last + TAU, |m: f64, w| m.max(w[1] - w[0]));
    of_largest_gap(largest)
}

/// Q_f from the largest angular gap: the chord across it, 0 from a gap of π on.
fn of_largest_gap(largest: f64) -> f64 {
    // The nearest edge of P_f is the chord across the largest gap.
    if largest >= PI {
        0.0
    } else {
        (largest * 0.5).cos()
    }
}

/// The largest angular gap between consecutive force directions (2π for one, 0 for none):
/// the forces positively span the plane iff it is below π. The one implementation of the
/// test, for Q_f here and for paper 001's decomposition.
///
/// ```
/// use grasp2d::fourth_finger::force_space::largest_gap;
/// assert!((largest_gap(&[0.0, 1.0, 2.0]) - (std::f64::consts::TAU - 2.0)).abs() < 1e-15);
/// ```
pub fn largest_gap(alphas: &[f64]) -> f64 {
    if let Ok(four) = <&[f64; 4]>::try_from(alphas) {
        let order = order4(four);
        (0..4).fold(0.0, |m: f64, k| m.max(gap(alphas, &order, k)))
    } else {
        let order = angular_order(alphas);
        gaps(alphas, &order).into_iter().fold(0.0, f64::max)
    }
}

/// The pair of forces that realises Q_f (1-based finger numbers), when Q_f > 0.
///
/// ```
/// use grasp2d::fourth_finger::force_space::q_f_edge;
/// // The largest gap is between forces 1 (α = 0) and 3 (α = 4): fingers (1, 3).
/// assert_eq!(q_f_edge(&[0.0, 2.0, 4.0]), Some((1, 3)));
/// ```
pub fn q_f_edge(alphas: &[f64]) -> Option<(usize, usize)> {
    if q_f(alphas) <= 0.0 {
        return None;
    }
    let order = angular_order(alphas);
    let gaps = gaps(alphas, &order);
    let m = (0..gaps.len()).max_by(|&i, &j| gaps[i].total_cmp(&gaps[j]))?;
    let (a, b) = (order[m] + 1, order[(m + 1) % order.len()] + 1);
    Some((a.min(b), a.max(b)))
}

/// The internal bounds C_ij of four forces (Definition 1): distances from the origin to
/// the two diagonals of P_f, i.e. the segments joining non-consecutive vertices in
/// angular order. With two parallel forces P_f is a triangle and the diagonals become
/// two of its sides, as the paper states. Finger numbers are 1-based.
///
/// ```
/// use grasp2d::fourth_finger::force_space::internal_bounds;
/// use std::f64::consts::PI;
/// // A square P_f: both diagonals pass through the origin.
/// let b = internal_bounds(&[0.0, PI / 2.0, PI, 1.5 * PI]);
/// assert!(b.iter().all(|(_, d)| d.abs() < 1e-15));
/// ```
pub fn internal_bounds(alphas: &[f64; 4]) -> [((usize, usize), f64); 2] {
    let o = order4(alphas);
    let pair = |a: usize, b: usize| {
        let (i, j) = (o[a].min(o[b]), o[a].max(o[b]));
        ((i + 1, j + 1), chord_distance(alphas[i], alphas[j]))
    };
    [pair(0, 2), pair(1, 3)]
}

/// The two fingers (0-based, among the first three) adjacent to the fourth force in
/// angular order, and the remaining one: (i, j, k) of Proposition 3, where C_ij is the
/// internal bound that does not involve f₄.
///
/// ```
/// use grasp2d::fourth_finger::force_space::fourth_neighbours;
/// use std::f64::consts::PI;
/// // f₄ at 3π/2 lies between f₂ (π) and f₁ (0); f₃ (π/2) is opposite it.
/// assert_eq!(fourth_neighbours(&[0.0, PI, PI / 2.0, 1.5 * PI]), (0, 1, 2));
/// ```
pub fn fourth_neighbours(alphas: &[f64; 4]) -> (usize, usize, usize) {
    let o = order4(alphas);
    let p = o.iter().position(|&m| m == 3).unwrap_or(3);
    let before = o[(p + 3) % 4];
    let after = o[(p + 1) % 4];
    let opposite = o[(p + 2) % 4];
    (before.min(after), before.max(after), opposite)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sorting network gives the general sort's order, ties and wrapped angles included.
    #[test]
    fn order4_is_the_angular_order() {
        let mut rng = crate::test_rng::Rng::new(0x2545_f491_4f6c_dd1d);
        let mut next = || rng.next();
        for case in 0..20_000 {
            let mut a: [f64; 4] = std::array::from_fn(|_| (next() - 0.3) * 3.0 * TAU);
            if case % 3 == 0 {
                a[case % 4] = a[(case / 4) % 4];
            }
            if case % 7 == 0 {
                a = [0.5, 0.5, 0.5, 0.5];
            }
            assert_eq!(order4(&a).to_vec(), angular_order(&a), "{a:?}");
        }
    }

    #[test]
    fn coincident_directions_do_not_span() {
        // Four (or three, or many) fingers pushing the same way: the one gap is the whole
        // circle, so Q_f = 0 and the decomposition's spanning test says no.
        for n in [3, 4, 7] {
            let same = vec![1.25; n];
            assert_eq!(largest_gap(&same), TAU, "{n}");
            assert_eq!(q_f(&same), 0.0, "{n}");
            assert!(
                !crate::regions::decomposition::positively_spans(&same),
                "{n}"
            );
        }
    }

    #[test]
    fn paper_case_1_bounds() {
        // Case 1 example: Q_f = 0.183 by f1f3, C23 = 0.461 (docs/conventions.md).
        let a = [0.0, 4.957, 2.774, 4.112];
        assert!((q_f(&a) - 0.183).abs() < 1e-3, "{}", q_f(&a));
        assert_eq!(q_f_edge(&a), Some((1, 3)));
        let (i, j, k) = fourth_neighbours(&a);
        assert_eq!((i, j, k), (1, 2, 0));
        assert!((chord_distance(a[i], a[j]) - 0.461).abs() < 1e-3);
    }

    #[test]
    fn no_positive_span_gives_zero() {
        assert_eq!(q_f(&[0.0, 0.5, 1.0, 1.5]), 0.0);
        assert_eq!(q_f(&[0.0, PI]), 0.0);
    }

    #[test]
    fn square_of_forces() {
        let a = [0.0, PI / 2.0, PI, 1.5 * PI];
        assert!((q_f(&a) - (PI / 4.0).cos()).abs() < 1e-15);
        let ib = internal_bounds(&a);
        assert!(
            ib.iter().all(|(_, v)| v.abs() < 1e-15),
            "diagonals through the origin"
        );
    }

    #[test]
    fn q_f_of_regular_polygons() {
        for n in 3..12 {
            let a: Vec<f64> = (0..n).map(|i| i as f64 * TAU / n as f64 - 1.0).collect();
            let q = q_f(&a);
            assert!((q - (PI / n as f64).cos()).abs() < 1e-12, "{n}: {q}");
        }
        // A half-plane of directions, a gap of exactly π, duplicates, wrap-around.
        assert_eq!(q_f(&[0.0, 1.0, 2.0, 3.0]), 0.0);
        assert_eq!(q_f(&[0.0, PI / 2.0, PI]), 0.0);
        assert_eq!(q_f(&[0.0, 0.0]), 0.0);
        assert_eq!(q_f(&[]), 0.0);
        assert_eq!(q_f(&[0.0, 1.0, f64::NAN]), 0.0);
        let q = q_f(&[0.0, 2.1, 4.2, 4.2, -2.0 * TAU, 2.1 + TAU]);
        assert!((q - 1.05f64.cos()).abs() < 1e-14, "{q}");
    }

    #[test]
    fn q_f_sorted_is_q_f_of_the_sorted_keys() {
        let mut rng = crate::test_rng::Rng::new(7);
        for case in 0..2000 {
            let n = case % 9;
            // Wide angles (wrap-around), and repeats drawn from a few directions.
            let a: Vec<f64> = (0..n)
                .map(|_| {
                    if case % 3 == 0 {
                        (rng.below(4) as f64) * PI / 2.0
                    } else {
                        rng.range(-20.0, 20.0)
                    }
                })
                .collect();
            let mut keys: Vec<f64> = a.iter().map(|&x| normalized(x)).collect();
            keys.sort_by(f64::total_cmp);
            assert_eq!(q_f_sorted(&keys).to_bits(), q_f(&a).to_bits(), "{a:?}");
        }
        assert_eq!(q_f_sorted(&[0.0, 1.0, f64::NAN]), 0.0);
    }
}
