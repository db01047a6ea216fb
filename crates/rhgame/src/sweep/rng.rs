//! The deterministic generator of a sweep's initial states: splitmix64
//! (Steele, Lea and Flood 2014; Vigna's reference constants).
//!
//! Initial state j of a sweep with seed s is drawn from the generator
//! seeded with `s XOR splitmix64_first(j)` (the first output of a
//! splitmix64 seeded with j): agent i gets `low + (high - low) * u_i`,
//! u_i the i-th draw in [0, 1) (the top 53 bits of an output times
//! 2^-53). The state depends on (s, j) alone, so the same j gives the same
//! x at every grid point, whatever the thread count, order or sharding.

/// The splitmix64 generator.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed`.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The generator of stream `stream` of `seed` (initial state j of a
    /// sweep is stream j).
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

    /// A uniform draw in [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        #[expect(clippy::cast_precision_loss, reason = "a 53-bit integer is exact in an f64")]
        let top = (self.next_u64() >> 11) as f64;
        top * (1.0 / 9_007_199_254_740_992.0)
    }
}

/// Initial state `j` of a sweep seeded with `seed`: `n` agents, each
/// uniform in [low, high).
#[must_use]
pub fn initial_state(seed: u64, j: u64, n: usize, low: f64, high: f64) -> Vec<f64> {
    let mut rng = SplitMix64::stream(seed, j);
    (0..n).map(|_| low + (high - low) * rng.next_f64()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_outputs() {
        // Vigna's splitmix64.c seeded with 1234567.
        let mut g = SplitMix64::new(1_234_567);
        let got: Vec<u64> = (0..5).map(|_| g.next_u64()).collect();
        assert_eq!(
            got,
            [
                6_457_827_717_110_365_317,
                3_203_168_211_198_807_973,
                9_817_491_932_198_370_423,
                4_593_380_528_125_082_431,
                16_408_922_859_458_223_821
            ]
        );
    }

    #[test]
    fn states_are_uniform_in_range_and_depend_on_seed_and_index_only() {
        let a = initial_state(7, 3, 4, -1.0, 1.0);
        assert_eq!(a, initial_state(7, 3, 4, -1.0, 1.0));
        assert_ne!(a, initial_state(7, 4, 4, -1.0, 1.0));
        assert_ne!(a, initial_state(8, 3, 4, -1.0, 1.0));
        // A longer state starts with the shorter one.
        assert_eq!(initial_state(7, 3, 6, -1.0, 1.0)[..4], a[..]);
        let mut sum = 0.0;
        for j in 0..2000 {
            for x in initial_state(1, j, 3, -1.0, 1.0) {
                assert!((-1.0..1.0).contains(&x));
                sum += x;
            }
        }
        assert!((sum / 6000.0).abs() < 0.05, "mean {}", sum / 6000.0);
        assert_eq!(initial_state(1, 0, 2, 0.5, 0.5), [0.5, 0.5]);
    }
}
