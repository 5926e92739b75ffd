//! A few wrenches stored by coordinate, for the small hull's passes over every point: the
//! survey that checks and starts it (magnitude, finiteness, axis extremes), the scaling and the support
//! query of [`crate::geometry::nearest_facet`]. Each pass goes four points at a time through
//! the `wide` crate's `f64x4` (SSE2 or AVX, NEON, WebAssembly SIMD, else plain arrays), with
//! four running maxima; written point by point, with a branch or a select chain per point,
//! the compiler left these passes scalar, and they were a third of the time of
//! `check_batch` at k = 16.
//!
//! The slots past the points repeat the first point, so no pass needs to know where the
//! points end: a repeat changes no maximum, and an index that a key names past the points is
//! the first point's ([`Columns::index`]).

use crate::geometry::wrench::{cross3 as cross, dot3 as dot, sub3 as sub, Wrench};
use wide::bytemuck::cast;
use wide::{f64x4, u64x4};

/// Entries `4g .. 4g + 4` of a column (`N` is a multiple of four).
#[inline]
fn quad<const N: usize>(column: &[f64; N], g: usize) -> f64x4 {
    f64x4::new([
        column[4 * g],
        column[4 * g + 1],
        column[4 * g + 2],
        column[4 * g + 3],
    ])
}

/// [`tagged`] four at a time: the keys of entries `4g .. 4g + 4`.
#[inline]
fn tagged4(s: f64x4, g: usize) -> f64x4 {
    let j = 4 * g as u64;
    let index = u64x4::new([j, j + 1, j + 2, j + 3]);
    cast((cast::<f64x4, u64x4>(s) & u64x4::splat(!63)) | index)
}

/// The points' three coordinates, `N` of each, and what one pass over them found.
pub(crate) struct Columns<const N: usize> {
    x: [f64; N],
    y: [f64; N],
    z: [f64; N],
    len: usize,
    survey: Survey,
}

/// What one pass over the coordinates found: what a caller checks before it scales the
/// points, and the extremes that start the small hull.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Survey {
    /// The largest |coordinate|.
    pub(crate) max_abs: f64,
    /// Every coordinate finite (the rest of the survey means nothing otherwise).
    pub(crate) finite: bool,
    /// Per coordinate, the keys ([`tagged`]) of the largest value and of the largest
    /// negated value: their indices are the extremes, their sum the extent.
    high: [f64; 3],
    low: [f64; 3],
}

/// The result of [`Columns::farthest`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Farthest {
    /// A point of largest n·p − off (up to ties within about 2⁻⁴⁷, [`tagged`]).
    pub(crate) at: usize,
    /// Its key: its n·p − off to within 2⁻⁴⁶ of it, relative (the six low bits are the
    /// index; near zero, within 64 of the smallest subnormal), taken as it is so that the
    /// answer waits for no second computation.
    pub(crate) key: f64,
    /// How many points have n·p − off ≥ −`floor`.
    pub(crate) near: usize,
}

/// `x` with its six lowest bits replaced by the index `j` (< 64): a key whose largest among
/// distinct indices names its entry, with no search afterwards. The keys order as the values
/// except between values within about 2⁻⁴⁷ of each other (relative), which the callers do
/// not mind: a key only chooses, and each choice is then checked on the value itself. A
/// tagged infinity is NaN, which no maximum picks.
#[inline]
pub(crate) fn tagged(x: f64, j: usize) -> f64 {
    f64::from_bits((x.to_bits() & !63) | (j as u64 & 63))
}

/// The index a [`tagged`] key carries.
#[inline]
pub(crate) fn tag(key: f64) -> usize {
    (key.to_bits() & 63) as usize
}

/// The larger of two numbers, as a select (no NaN rule: a NaN `x` is never picked).
#[inline]
fn larger(x: f64, m: f64) -> f64 {
    if x > m {
        x
    } else {
        m
    }
}

/// The largest of four running maxima.
#[inline]
fn max4(m: [f64; 4]) -> f64 {
    larger(larger(m[1], m[0]), larger(m[3], m[2]))
}

/// The largest of some keys (four running maxima, so that the loop is not one chain of
/// dependent comparisons); −∞ for none.
#[inline]
pub(crate) fn max_of(s: &[f64]) -> f64 {
    let mut m = [f64::NEG_INFINITY; 4];
    let chunks = s.chunks_exact(4);
    for (m, &x) in m.iter_mut().zip(chunks.remainder()) {
        *m = x;
    }
    for chunk in chunks {
        for l in 0..4 {
            m[l] = larger(chunk[l], m[l]);
        }
    }
    max4(m)
}

/// The survey of the three coordinates, four entries at a time: the largest |x| and whether
/// all are finite (|x| ≤ MAX is false exactly for ±∞ and NaN), in accumulators shared by the
/// three, and per coordinate the keys of the largest x and of the largest −x.
#[inline]
fn survey<const N: usize>(columns: [&[f64; N]; 3]) -> Survey {
    let minus_infinity = f64x4::splat(f64::NEG_INFINITY);
    let mut abs = f64x4::ZERO;
    // A mask with every lane set (a comparison that holds).
    let mut finite = f64x4::ONE.simd_ge(f64x4::ZERO);
    let (mut high, mut low) = ([0.0; 3], [0.0; 3]);
    for (axis, column) in columns.into_iter().enumerate() {
        let (mut up, mut down) = (minus_infinity, minus_infinity);
        for g in 0..N / 4 {
            let x = quad(column, g);
            let a = x.abs();
            abs = a.fast_max(abs);
            finite &= a.simd_le(f64x4::splat(f64::MAX));
            up = tagged4(x, g).fast_max(up);
            down = tagged4(-x, g).fast_max(down);
        }
        (high[axis], low[axis]) = (max4(up.to_array()), max4(down.to_array()));
    }
    Survey {
        max_abs: max4(abs.to_array()),
        finite: finite.all(),
        high,
        low,
    }
}

impl<const N: usize> Columns<N> {
    /// The columns of 1 to `N` points, and their survey; `None` for more (or none).
    #[cfg(test)]
    pub(crate) fn of(pts: &[Wrench]) -> Option<Self> {
        let mut c = Self::new();
        c.fill(pts).map(|()| c)
    }

    /// No points (to be filled in place: a caller on a hot path keeps its columns where they
    /// are made, instead of a copy of them moved).
    #[inline]
    pub(crate) fn new() -> Self {
        Columns {
            x: [0.0; N],
            y: [0.0; N],
            z: [0.0; N],
            len: 0,
            survey: Survey {
                max_abs: 0.0,
                finite: true,
                high: [0.0; 3],
                low: [0.0; 3],
            },
        }
    }

    /// The columns of 1 to `N` points in place, and their survey; `None` for more (or none).
    #[inline]
    pub(crate) fn fill(&mut self, pts: &[Wrench]) -> Option<()> {
        let len = pts.len();
        let &first = pts.first()?;
        if len > N || N > 32 || !N.is_multiple_of(4) {
            return None;
        }
        self.len = len;
        let slots = self.x.iter_mut().zip(&mut self.y).zip(&mut self.z);
        for (j, ((x, y), z)) in slots.enumerate() {
            let p = pts.get(j).unwrap_or(&first);
            (*x, *y, *z) = (p[0], p[1], p[2]);
        }
        self.survey = survey([&self.x, &self.y, &self.z]);
        Some(())
    }

    /// The survey of the points as given (before [`Self::scale`]).
    pub(crate) fn survey(&self) -> &Survey {
        &self.survey
    }

    /// The number of points.
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// The point an index of a key names: past the points, a repeat of the first.
    #[inline]
    fn index(&self, key: f64) -> usize {
        let j = tag(key);
        if j < self.len {
            j
        } else {
            0
        }
    }

    /// Point `i`.
    #[inline]
    fn point(&self, i: usize) -> Wrench {
        [self.x[i], self.y[i], self.z[i]]
    }

    /// Every coordinate multiplied by `factor` (a power of two, so that the survey's choices
    /// stay right); true when some nonzero coordinate lands below `floor` in magnitude (or
    /// underflows to zero).
    pub(crate) fn scale(&mut self, factor: f64, floor: f64) -> bool {
        let (f, below) = (f64x4::splat(factor), f64x4::splat(floor));
        // A mask with no lane set (all bits zero).
        let mut tiny = f64x4::ZERO;
        for column in [&mut self.x, &mut self.y, &mut self.z] {
            for g in 0..N / 4 {
                let x = quad(column, g);
                let v = x * f;
                tiny |= v.abs().simd_lt(below) & x.simd_ne(f64x4::ZERO);
                column[4 * g..4 * g + 4].copy_from_slice(&v.to_array());
            }
        }
        tiny.any()
    }

    /// The largest squared norm of a point.
    pub(crate) fn largest_norm2(&self) -> f64 {
        let mut m = f64x4::ZERO;
        for g in 0..N / 4 {
            let (x, y, z) = (quad(&self.x, g), quad(&self.y, g), quad(&self.z, g));
            m = (x * x + y * y + z * z).fast_max(m);
        }
        max4(m.to_array())
    }

    /// The support query of a plane `n`, `off`: a point of largest n·p − off, that value,
    /// and how many points have n·p − off ≥ −`floor` (one pass, four points at a time).
    #[inline]
    pub(crate) fn farthest(&self, n: Wrench, off: f64, floor: f64) -> Farthest {
        let [nx, ny, nz, o] = [n[0], n[1], n[2], off].map(f64x4::splat);
        let below = f64x4::splat(-floor);
        let mut best = f64x4::splat(f64::NEG_INFINITY);
        let mut near = f64x4::ZERO;
        for g in 0..N / 4 {
            let s = nx * quad(&self.x, g) + ny * quad(&self.y, g) + nz * quad(&self.z, g) - o;
            best = tagged4(s, g).fast_max(best);
            near += s.simd_ge(below) & f64x4::ONE;
        }
        let key = max4(best.to_array());
        // The repeats past the points are copies of the first: take their count back.
        let repeats = match N - self.len {
            0 => 0,
            r => usize::from(dot(n, self.point(0)) - off >= -floor) * r,
        };
        let near = (near.reduce_add() as usize).saturating_sub(repeats);
        Farthest {
            at: self.index(key),
            key,
            near,
        }
    }

    /// Four of the six axis-extreme points, far apart in floating point: the cheap start of
    /// the small hull (the choice only affects speed; the hull decides exactly whether they
    /// span). The two extremes of the coordinate with the largest extent, the candidate
    /// farthest from their line, the candidate farthest from the plane of the three. `None`
    /// when two of them coincide.
    pub(crate) fn axis_extremes(&self) -> Option<[u8; 4]> {
        let Survey { high, low, .. } = self.survey;
        let extent = [0, 1, 2].map(|j| high[j] + low[j]);
        let axis = if extent[0] >= extent[1] && extent[0] >= extent[2] {
            0
        } else if extent[1] >= extent[2] {
            1
        } else {
            2
        };
        let (lo, hi) = (low.map(|k| self.index(k)), high.map(|k| self.index(k)));
        let (i0, i1) = (lo[axis], hi[axis]);
        let candidates = [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]];
        let p0 = self.point(i0);
        let d01 = sub(self.point(i1), p0);
        let farthest = |f: &dyn Fn(Wrench) -> f64| {
            let mut best = (candidates[0], f64::NEG_INFINITY);
            for i in candidates {
                let x = f(sub(self.point(i), p0));
                if x > best.1 {
                    best = (i, x);
                }
            }
            best.0
        };
        let i2 = farthest(&|d| {
            let c = cross(d01, d);
            dot(c, c)
        });
        let n = cross(d01, sub(self.point(i2), p0));
        let i3 = farthest(&|d| dot(n, d).abs());
        let s = [i0, i1, i2, i3];
        let distinct = (0..4).all(|i| (i + 1..4).all(|j| s[i] != s[j]));
        distinct.then_some(s.map(|i| i as u8))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_rng::symmetric as rng;

    /// The survey and the support query against plain loops over the points, for every
    /// number of points up to `N` (the repeats past them must change nothing).
    #[test]
    fn passes_match_plain_loops() {
        let mut next = rng(0x2545_f491_4f6c_dd1d);
        for k in 1..=16 {
            for case in 0..300 {
                // Some sets on a coarse grid: ties, zeros, repeated points.
                let grid = case % 3 == 0;
                let mut v = || if grid { (next() * 2.0).round() } else { next() };
                let pts: Vec<Wrench> = (0..k).map(|_| [v(), v(), v()]).collect();
                let c = Columns::<16>::of(&pts).unwrap();
                let all = pts.iter().flatten();
                let s = c.survey();
                assert_eq!(s.max_abs, all.clone().fold(0.0, |m, x| x.abs().max(m)));
                assert!(s.finite);
                for j in 0..3 {
                    let hi = pts.iter().map(|p| p[j]).fold(f64::NEG_INFINITY, f64::max);
                    let lo = pts.iter().map(|p| p[j]).fold(f64::INFINITY, f64::min);
                    assert_eq!(pts[c.index(s.high[j])][j], hi);
                    assert_eq!(pts[c.index(s.low[j])][j], lo);
                }
                let (n, off, floor) = ([v(), v(), v()], v(), 0.25);
                let f = c.farthest(n, off, floor);
                let values: Vec<f64> = pts.iter().map(|&p| dot(n, p) - off).collect();
                let top = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                assert!(f.at < k);
                // 64 of the smallest subnormal (powi(-1068) would underflow on the way).
                let slack = 2f64.powi(-46) * values[f.at].abs() + f64::from_bits(64);
                assert!((f.key - values[f.at]).abs() <= slack);
                assert!(values[f.at] >= top - 1e-12 * top.abs().max(1.0));
                assert_eq!(f.near, values.iter().filter(|&&s| s >= -floor).count());
                let norm2 = pts.iter().map(|&p| dot(p, p)).fold(0.0, f64::max);
                assert_eq!(c.largest_norm2(), norm2);
                if let Some(s) = c.axis_extremes() {
                    assert!(s.iter().all(|&i| usize::from(i) < k));
                }
                // Scaling: every coordinate times the factor, and "some nonzero coordinate
                // lands below the floor" exactly when the smallest nonzero one does.
                let nz = all
                    .filter(|x| **x != 0.0)
                    .fold(f64::INFINITY, |m, x| x.abs().min(m));
                let (factor, floor) = (0.25, 0.25 * [0.3, 0.1, 1e-3][case % 3]);
                let mut scaled = Columns::<16>::of(&pts).unwrap();
                assert_eq!(scaled.scale(factor, floor), nz * factor < floor);
                for (j, p) in pts.iter().enumerate() {
                    assert_eq!(scaled.point(j), p.map(|x| x * factor));
                }
            }
        }
    }

    #[test]
    fn not_finite_and_too_many() {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let pts = [[0.0, 1.0, 2.0], [1.0, bad, 0.0]];
            assert!(!Columns::<4>::of(&pts).unwrap().survey().finite);
        }
        assert!(Columns::<4>::of(&[[0.0; 3]; 5]).is_none());
        assert!(Columns::<4>::of(&[]).is_none());
        let mut zeros = Columns::<4>::of(&[[0.0; 3]; 2]).unwrap();
        assert_eq!(zeros.survey().max_abs, 0.0);
        // Zeros stay zero: none is a nonzero coordinate lost below the floor.
        assert!(!zeros.scale(2f64.powi(-100), 1.0));
        // A tiny one underflows: reported.
        let mut tiny = Columns::<4>::of(&[[1.0, 0.0, 1e-300]]).unwrap();
        assert!(tiny.scale(1e-100, 1e-320));
    }
}
