//! How rhgame writes numbers and counts in the text it prints: floats in
//! plain decimal notation, nouns in the plural unless there is one. Every
//! front end (reports, checks, the command line, the charts, the Python
//! package) words its numbers through here.

/// A float in plain decimal notation (shortest round-trip digits, no
/// exponent, no negative zero).
#[must_use]
pub fn float(v: f64) -> String {
    format!("{}", v + 0.0)
}

/// `noun` in the plural (an `s` added) unless `n` is 1: every count that
/// rhgame prints goes through here or [`count`].
#[must_use]
pub fn plural(n: impl std::fmt::Display, noun: &str) -> String {
    if n.to_string() == "1" { noun.to_string() } else { format!("{noun}s") }
}

/// `n` and `noun`, in the plural unless `n` is 1: `count(1, "cluster")` is
/// "1 cluster", `count(3, "cluster")` "3 clusters".
#[must_use]
pub fn count(n: impl std::fmt::Display, noun: &str) -> String {
    let n = n.to_string();
    let word = plural(&n, noun);
    format!("{n} {word}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_agree_with_their_number() {
        assert_eq!(count(1, "cluster"), "1 cluster");
        assert_eq!(count(0_u64, "cluster"), "0 clusters");
        assert_eq!(count(2_usize, "contradiction"), "2 contradictions");
        assert_eq!(plural(1, "step"), "step");
        assert_eq!(plural(11, "step"), "steps");
    }
}
