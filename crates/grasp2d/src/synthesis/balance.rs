//! The torque balance of four frictionless contacts over a box of torques: where force closure
//! is impossible whatever the torques in the box (docs/synthesis.md, "The torque balance"), the
//! box-wide form of paper 000's empty range type (section 3.1: R_fc4 empty). The search drops
//! the edge sets whose whole box fails it before opening any.
//!
//! Force closure of ω_i = (f_i, λτ_i) needs weights β > 0 with Σβ_i ω_i = 0: β in the cone
//! C = {β ≥ 0 : Σβ_i f_i = 0} of the forces' balances, and Σβ_i τ_i = 0. C is spanned by its
//! extreme rays, each with a zero weight: for each i, the balance of the other three forces
//! (weights the 2-D cross products of the other two), when it is non-negative. Over a box
//! τ_i ∈ [lo_i, hi_i] and β ≥ 0, Σβ_i τ_i ranges over [Σβ_i lo_i, Σβ_i hi_i]; if every ray r
//! has Σr_i lo_i > 0 (or every ray Σr_i hi_i < 0), every β ∈ C \ {0} has Σβ_i τ_i ≠ 0 throughout
//! the box, and no grasp in it is force closure: Q = 0 there.

use crate::geometry::point::cross;

/// The extreme rays of the force-balance cone of the four directions `f` (at most four,
/// each with one zero weight), as weights; `n` of them are set.
pub(crate) fn balance_rays(f: &[[f64; 2]; 4]) -> ([[f64; 4]; 4], usize) {
    let mut x = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in i + 1..4 {
            x[i][j] = cross(f[i], f[j]);
            x[j][i] = -x[i][j];
        }
    }
    rays_from_crosses(&x)
}

/// [`balance_rays`] from the cross products `x[i][j]` = f_i × f_j of the four directions
/// (antisymmetric), for callers that share them between edge sets.
pub(crate) fn rays_from_crosses(x: &[[f64; 4]; 4]) -> ([[f64; 4]; 4], usize) {
    let mut rays = [[0.0; 4]; 4];
    let mut n = 0;
    for i in 0..4 {
        let [a, b, c] = [(i + 1) % 4, (i + 2) % 4, (i + 3) % 4];
        let mut r = [0.0; 4];
        r[a] = x[b][c];
        r[b] = x[c][a];
        r[c] = x[a][b];
        let pos = r.iter().all(|&x| x >= 0.0);
        let neg = r.iter().all(|&x| x <= 0.0);
        if r.iter().all(|&x| x == 0.0) || !(pos || neg) {
            continue;
        }
        if neg {
            r = r.map(|x| -x);
        }
        rays[n] = r;
        n += 1;
    }
    (rays, n)
}

/// Whether no grasp with torques in `[lo, hi]` can be force closure, by the torque balance
/// over the rays of [`balance_rays`] (module docs). A relative margin of 10⁻⁹ keeps rounding on
/// the side of "possible".
pub(crate) fn cannot_balance(rays: &[[f64; 4]], lo: &[f64; 4], hi: &[f64; 4]) -> bool {
    if rays.is_empty() {
        return false;
    }
    let sum = |r: &[f64; 4], t: &[f64; 4]| {
        let s: f64 = (0..4).map(|i| r[i] * t[i]).sum();
        let size: f64 = (0..4).map(|i| (r[i] * t[i]).abs()).sum();
        (s, 1e-9 * size)
    };
    let above = rays.iter().all(|r| {
        let (s, e) = sum(r, lo);
        s > e
    });
    let below = rays.iter().all(|r| {
        let (s, e) = sum(r, hi);
        s < -e
    });
    above || below
}

/// [`cannot_balance`] for any number of forces `f` whose torques range over
/// `[tmin_i, tmax_i]` (friction contacts: each primitive's torque is affine in its contact's
/// τ_n). The extreme rays of C = {β ≥ 0 : Σβ_i f_i = 0} have at most rank + 1 = 3 nonzero
/// weights: an opposite pair (weights 1, 1) or a triple of pairwise non-parallel forces
/// (weights the 2-D cross products, all of one sign); both are enumerated, and the test stops
/// at the first ray that neither side excludes.
pub(crate) fn cannot_balance_any(f: &[[f64; 2]], tmin: &[f64], tmax: &[f64]) -> bool {
    let n = f.len();
    let (mut above, mut below, mut rays) = (true, true, 0usize);
    let mut ray = |idx: &[usize], w: &[f64]| {
        let (mut lo, mut hi, mut size_lo, mut size_hi) = (0.0, 0.0, 0.0, 0.0);
        for (&i, &wi) in idx.iter().zip(w) {
            lo += wi * tmin[i];
            hi += wi * tmax[i];
            size_lo += (wi * tmin[i]).abs();
            size_hi += (wi * tmax[i]).abs();
        }
        above &= lo > 1e-9 * size_lo;
        below &= hi < -1e-9 * size_hi;
        rays += 1;
        above || below
    };
    for a in 0..n {
        for b in a + 1..n {
            let (fa, fb) = (f[a], f[b]);
            if cross(fa, fb) == 0.0
                && fa[0] * fb[0] + fa[1] * fb[1] < 0.0
                && !ray(&[a, b], &[1.0, 1.0])
            {
                return false;
            }
            for (c, &fc) in f.iter().enumerate().skip(b + 1) {
                let w = [cross(fb, fc), cross(fc, fa), cross(fa, fb)];
                let sign = if w.iter().all(|&x| x > 0.0) {
                    1.0
                } else if w.iter().all(|&x| x < 0.0) {
                    -1.0
                } else {
                    continue;
                };
                if !ray(&[a, b, c], &w.map(|x| x * sign)) {
                    return false;
                }
            }
        }
    }
    rays > 0 && (above || below)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::wrench::wrench;
    use crate::metrics::quality::tetrahedron_quality;

    fn next(s: &mut u64) -> f64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Where the test says "impossible", no sampled grasp of the box is force closure; and
    /// it does say so on some boxes.
    #[test]
    fn no_force_closure_where_the_balance_fails() {
        let mut s = 0x0123_4567_89ab_cdefu64;
        let mut pruned = 0;
        for _ in 0..4000 {
            let alphas: [f64; 4] = std::array::from_fn(|_| next(&mut s) * std::f64::consts::TAU);
            let f = alphas.map(|a| [a.cos(), a.sin()]);
            let (rays, n) = balance_rays(&f);
            let lo: [f64; 4] = std::array::from_fn(|_| 2.0 * next(&mut s) - 1.0);
            let hi: [f64; 4] = std::array::from_fn(|i| lo[i] + 0.5 * next(&mut s));
            if !cannot_balance(&rays[..n], &lo, &hi) {
                continue;
            }
            pruned += 1;
            for _ in 0..50 {
                let w = std::array::from_fn(|i| {
                    wrench(alphas[i], lo[i] + (hi[i] - lo[i]) * next(&mut s), 1.0)
                });
                assert_eq!(tetrahedron_quality(&w), 0.0, "{alphas:?} {lo:?} {hi:?}");
            }
        }
        assert!(pruned > 200, "only {pruned} boxes pruned");
    }

    /// Any number of forces (friction primitives: pairs 2·atan μ apart): where the test rules
    /// force closure out, no sampled placement is force closure (the general hull's Q); with
    /// four forces it agrees with the four-force test.
    #[test]
    fn any_number_of_forces() {
        use crate::metrics::quality::quality;
        let mut s = 0x0fed_cba9_8765_4321u64;
        let mut pruned = 0;
        for _ in 0..3000 {
            let k = 2 + (next(&mut s) * 3.0) as usize;
            let phi = 0.05 + 0.6 * next(&mut s);
            let theta: Vec<f64> = (0..k)
                .map(|_| next(&mut s) * std::f64::consts::TAU)
                .collect();
            let mut f = Vec::new();
            let mut offset = Vec::new();
            for &t in &theta {
                for side in [-1.0, 1.0] {
                    f.push([(t + side * phi).cos(), (t + side * phi).sin()]);
                    offset.push(side * 0.3 * next(&mut s));
                }
            }
            let lo: Vec<f64> = (0..k).map(|_| 2.0 * next(&mut s) - 1.0).collect();
            let hi: Vec<f64> = (0..k).map(|i| lo[i] + 0.5 * next(&mut s)).collect();
            let a = phi.cos();
            let tmin: Vec<f64> = (0..2 * k).map(|p| a * lo[p / 2] + offset[p]).collect();
            let tmax: Vec<f64> = (0..2 * k).map(|p| a * hi[p / 2] + offset[p]).collect();
            if !cannot_balance_any(&f, &tmin, &tmax) {
                continue;
            }
            pruned += 1;
            for _ in 0..30 {
                let w: Vec<_> = (0..2 * k)
                    .map(|p| {
                        let tau = lo[p / 2] + (hi[p / 2] - lo[p / 2]) * next(&mut s);
                        [f[p][0], f[p][1], a * tau + offset[p]]
                    })
                    .collect();
                // Both primitives of a contact share its τ_n: resample per contact.
                let taus: Vec<f64> = (0..k)
                    .map(|i| lo[i] + (hi[i] - lo[i]) * next(&mut s))
                    .collect();
                let w2: Vec<_> = (0..2 * k)
                    .map(|p| [f[p][0], f[p][1], a * taus[p / 2] + offset[p]])
                    .collect();
                assert_eq!(quality(&w2).unwrap(), 0.0);
                // Even with the primitives' torques independent (a wider set), no closure.
                assert_eq!(quality(&w).unwrap(), 0.0);
            }
        }
        assert!(pruned > 100, "only {pruned} pruned");
        for _ in 0..2000 {
            let f: [[f64; 2]; 4] = std::array::from_fn(|_| {
                let t = next(&mut s) * std::f64::consts::TAU;
                [t.cos(), t.sin()]
            });
            let lo: [f64; 4] = std::array::from_fn(|_| 2.0 * next(&mut s) - 1.0);
            let hi: [f64; 4] = std::array::from_fn(|i| lo[i] + 0.5 * next(&mut s));
            let (rays, n) = balance_rays(&f);
            assert_eq!(
                cannot_balance(&rays[..n], &lo, &hi),
                cannot_balance_any(&f, &lo, &hi)
            );
        }
    }

    /// Four directions 90° apart: the balances weigh opposite forces equally.
    #[test]
    fn rays_of_a_cross() {
        let f = [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]];
        let (rays, n) = balance_rays(&f);
        assert!(n >= 2);
        for r in &rays[..n] {
            let fx: f64 = (0..4).map(|i| r[i] * f[i][0]).sum();
            let fy: f64 = (0..4).map(|i| r[i] * f[i][1]).sum();
            assert!(fx.abs() < 1e-15 && fy.abs() < 1e-15 && r.iter().all(|&x| x >= 0.0));
        }
        // Torques all positive: impossible; spanning zero: possible.
        let rs = &rays[..n];
        assert!(cannot_balance(rs, &[0.1; 4], &[0.2; 4]));
        assert!(!cannot_balance(rs, &[-0.1; 4], &[0.2; 4]));
    }
}
