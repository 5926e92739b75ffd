//! A tiny deterministic generator (xorshift64) for the tests: fixed seeds, no dependency, the
//! same cases on every machine. The unit tests use it as `crate::test_rng`; the integration
//! tests of this crate and of grasp2d-json include this file by `#[path]`.

#![allow(dead_code)]

/// xorshift64; `next` gives a uniform f64 in [0, 1).
pub(crate) struct Rng(pub(crate) u64);

impl Rng {
    /// A generator from `seed` (0, a fixed point of xorshift, is taken as 1).
    pub(crate) fn new(seed: u64) -> Self {
        Rng(seed.max(1))
    }

    pub(crate) fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub(crate) fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }

    /// Uniform in 0..n (n ≥ 1).
    pub(crate) fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }

    /// Log-uniform in [a, b] (a, b > 0).
    pub(crate) fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.next()).exp()
    }
}

/// Uniform numbers in [−1, 1) from a fixed seed, as a closure (for tests that draw
/// coordinates inline).
pub(crate) fn symmetric(seed: u64) -> impl FnMut() -> f64 {
    let mut rng = Rng::new(seed);
    move || rng.range(-1.0, 1.0)
}
