//! A small deterministic pseudo-random generator for seeded graph families
//! (`kind = "erdos_renyi"` and `kind = "geometric"`), the theory hunt
//! ([`crate::theory::hunt`]) and the initial states of sweeps
//! ([`crate::sweep`]).
//!
//! SplitMix64 (Steele, Lea and Flood, 2014): a 64-bit state advanced by a
//! constant and mixed by two multiply-xorshift rounds. It is tiny, has no
//! dependencies, and gives the same stream on every platform, so a scenario
//! file with `seed = 7` names one graph forever. Not for cryptography.

/// The SplitMix64 generator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator whose stream is fixed by `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The generator of stream `stream` of `seed`: seeded with `seed` XOR
    /// the first output of a generator seeded with `stream` (initial state j
    /// of a sweep is stream j).
    #[must_use]
    pub fn stream(seed: u64, stream: u64) -> Self {
        SplitMix64::new(seed ^ SplitMix64::new(stream).next_u64())
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform float in [0, 1), from the top 53 bits.
    #[expect(clippy::cast_precision_loss, reason = "53 bits fit a double exactly")]
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform integer in `lo..=hi` (`lo <= hi`), without modulo bias.
    pub fn range(&mut self, lo: u64, hi: u64) -> u64 {
        let span = hi.wrapping_sub(lo).wrapping_add(1);
        if span == 0 {
            return self.next_u64();
        }
        // Reject the top partial block so every value is equally likely.
        let zone = u64::MAX - u64::MAX % span;
        loop {
            let v = self.next_u64();
            if v < zone {
                return lo + v % span;
            }
        }
    }

    /// A uniform index in `0..len` (`len >= 1`).
    pub fn index(&mut self, len: usize) -> usize {
        let hi = u64::try_from(len.saturating_sub(1)).unwrap_or(u64::MAX);
        usize::try_from(self.range(0, hi)).unwrap_or(0)
    }

    /// True with probability `p` (clamped to [0, 1]).
    pub fn chance(&mut self, p: f64) -> bool {
        self.next_f64() < p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_stream() {
        // First outputs of SplitMix64 seeded with 0 (reference implementation).
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn ranges_stay_inside_and_cover() {
        let mut r = SplitMix64::new(42);
        let mut seen = [false; 5];
        for _ in 0..1000 {
            let v = r.range(3, 7);
            assert!((3..=7).contains(&v));
            seen[usize::try_from(v - 3).unwrap()] = true;
            let f = r.next_f64();
            assert!((0.0..1.0).contains(&f));
        }
        assert!(seen.iter().all(|&s| s));
        assert_eq!(r.index(1), 0);
        assert!(!r.chance(0.0));
        assert!(r.chance(1.0));
    }
}
