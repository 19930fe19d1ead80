//! Seeded random numbers for tests (xorshift64*), so that a failure repeats. The engine's,
//! the models' and the runtime's tests include this one file.

#![allow(dead_code)]

/// xorshift64* from a seed (any but 0).
pub struct Xorshift(pub u64);

impl Xorshift {
    /// The next 53 random bits.
    pub fn bits(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.bits() as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [-1, 1).
    pub fn signed(&mut self) -> f64 {
        self.bits() as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// `len` numbers uniform in [-scale, scale).
    pub fn signed_vec(&mut self, len: usize, scale: f64) -> Vec<f64> {
        (0..len).map(|_| scale * self.signed()).collect()
    }

    /// Uniform in (0, 1): never 0, so that its logarithm is finite.
    pub fn open(&mut self) -> f64 {
        (self.bits() as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// Standard normal, by Box-Muller.
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.open(), self.open());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
}
