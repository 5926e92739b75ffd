//! Shared by the exact-decision tests: a fixed-seed generator, the exact rational oracle
//! (independent of the production path: every f64 is an integer times a power of two, so after
//! one common shift each wrench is an integer vector, and "origin strictly inside the hull" is
//! decided by brute force over all supporting planes through three of the points), and the
//! random frames and thicknesses of the thin sets.

#![allow(dead_code)]

use grasp2d::geometry::wrench::Wrench;
use num_bigint::BigInt;
use num_traits::{Signed, ToPrimitive, Zero};

/// xorshift64*: a fixed-seed generator, so every run tests the same sets.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    pub fn int(&mut self, lo: usize, hi: usize) -> usize {
        lo + (self.next() * (hi - lo + 1) as f64) as usize % (hi - lo + 1)
    }
}

/// Mantissa and exponent: x = m · 2^e exactly.
fn decompose(x: f64) -> (i64, i32) {
    if x == 0.0 {
        return (0, 0);
    }
    let bits = x.to_bits();
    let sign = if bits >> 63 == 1 { -1 } else { 1 };
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (m, e) = if exp == 0 {
        (frac, -1074)
    } else {
        (frac | (1i64 << 52), exp - 1075)
    };
    (sign * m, e)
}

type IVec = [BigInt; 3];

/// The wrenches as integer vectors after multiplying by 2^-e_min, and e_min.
fn integers(w: &[Wrench]) -> (Vec<IVec>, i32) {
    let emin = w
        .iter()
        .flatten()
        .filter(|x| **x != 0.0)
        .map(|&x| decompose(x).1)
        .min()
        .unwrap_or(0);
    let pts = w
        .iter()
        .map(|p| {
            p.map(|x| {
                let (m, e) = decompose(x);
                BigInt::from(m) << ((e - emin) as usize)
            })
        })
        .collect();
    (pts, emin)
}

fn isub(a: &IVec, b: &IVec) -> IVec {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}
fn icross(a: &IVec, b: &IVec) -> IVec {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}
fn idot(a: &IVec, b: &IVec) -> BigInt {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// a / b · 2^e as f64 (a, b positive), relative error ~1e-16.
fn ratio(a: &BigInt, b: &BigInt, e: i32) -> f64 {
    let (ba, bb) = (a.bits() as i64, b.bits() as i64);
    let sa = (ba - 60).max(0);
    let sb = (bb - 60).max(0);
    let fa = (a >> (sa as usize)).to_f64().unwrap();
    let fb = (b >> (sb as usize)).to_f64().unwrap();
    let k = (sa - sb) as i32 + e;
    fa / fb * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
}

/// Exact answer: `Some(Q²)` (in the input's unit squared) when the origin is strictly inside
/// the convex hull, `None` otherwise.
pub fn oracle(w: &[Wrench]) -> Option<f64> {
    let (p, emin) = integers(w);
    let n = p.len();
    let mut full = false;
    let mut best: Option<(BigInt, BigInt)> = None; // (num, den) of Q² = num/den
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let nrm = icross(&isub(&p[j], &p[i]), &isub(&p[k], &p[i]));
                if nrm.iter().all(|c| c.is_zero()) {
                    continue;
                }
                let off = idot(&nrm, &p[i]);
                let (mut pos, mut neg) = (false, false);
                for q in &p {
                    let s = idot(&nrm, q) - &off;
                    pos |= s.is_positive();
                    neg |= s.is_negative();
                }
                if pos && neg {
                    continue; // not a supporting plane
                }
                if !pos && !neg {
                    continue; // every point on this plane (flat so far)
                }
                full = true;
                // Inner side: sign of the points; origin value is −off.
                let origin = -off.clone();
                let inside = if pos {
                    origin.is_positive()
                } else {
                    origin.is_negative()
                };
                if !inside {
                    return None;
                }
                let num = &off * &off;
                let den = idot(&nrm, &nrm);
                let better = match &best {
                    None => true,
                    Some((bn, bd)) => &num * bd < bn * &den,
                };
                if better {
                    best = Some((num, den));
                }
            }
        }
    }
    if !full {
        return None;
    }
    let (num, den) = best?;
    Some(ratio(&num, &den, 2 * emin))
}

pub fn frame(rng: &mut Rng) -> [Wrench; 3] {
    // A random orthonormal frame (Gram–Schmidt on random vectors).
    let mut v: Vec<Wrench> = Vec::new();
    while v.len() < 3 {
        let mut x = [
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        ];
        for u in &v {
            let d = x[0] * u[0] + x[1] * u[1] + x[2] * u[2];
            x = [x[0] - d * u[0], x[1] - d * u[1], x[2] - d * u[2]];
        }
        let n = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt();
        if n > 0.1 {
            v.push([x[0] / n, x[1] / n, x[2] / n]);
        }
    }
    [v[0], v[1], v[2]]
}

pub fn comb(f: &[Wrench; 3], a: f64, b: f64, c: f64) -> Wrench {
    std::array::from_fn(|k| a * f[0][k] + b * f[1][k] + c * f[2][k])
}

pub const DELTAS: [f64; 7] = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14, 1e-16];
