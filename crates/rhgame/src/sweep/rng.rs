//! The deterministic generator of a sweep's initial states: splitmix64
//! (Steele, Lea and Flood 2014; Vigna's reference constants).
//!
//! Initial state j of a sweep with seed s is drawn from the generator
//! seeded with `s XOR splitmix64_first(j)` (the first output of a
//! splitmix64 seeded with j): agent i gets `low + (high - low) * u_i`,
//! u_i the i-th draw in [0, 1) (the top 53 bits of an output times
//! 2^-53). The state depends on (s, j) alone, so the same j gives the same
//! x at every grid point, whatever the thread count, order or sharding.

pub use crate::rng::SplitMix64;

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
