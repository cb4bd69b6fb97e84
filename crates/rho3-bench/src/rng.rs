//! SplitMix64 (Steele, Lea, Flood 2014), as `pascal_ref/t35_points.pas` has it: written out so
//! that the pinned pose set and the soak's inputs never change with a crate's version.

/// The generator state.
#[derive(Clone, Debug)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 2⁻⁵³ resolution.
    pub fn u01(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [a, b).
    pub fn uni(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.u01()
    }

    /// Uniform integer in 0..n (n > 0).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }

    /// Log-uniform in [a, b], 0 < a < b.
    pub fn log_uni(&mut self, a: f64, b: f64) -> f64 {
        self.uni(a.ln(), b.ln()).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_published_splitmix64_stream() {
        // First outputs for seed 0 (the reference implementation's).
        let mut r = SplitMix(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        let x = SplitMix(5).uni(2.0, 3.0);
        assert!((2.0..3.0).contains(&x));
    }
}
