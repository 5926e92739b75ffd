//! The property tests' random numbers: xorshift64 (Marsaglia's 13/7/17 shifts), written here
//! so a fixed seed gives the same cases on every machine and with every dependency version.
//! Shared by the tests of this crate (`mod rng;`) and of grasp2d-json (`#[path]`).

#![allow(dead_code)]

/// xorshift64; the seed must not be 0.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1), on the 2⁻⁵³ grid.
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }

    /// Uniform in 0..n (n ≥ 1).
    pub fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }

    /// Log-uniform in [a, b] (a, b > 0).
    pub fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.next()).exp()
    }
}
