//! Axis words: what a scenario key (`game.a`) or a result column
//! (`clusters_by_links`) means, in words with its symbol and unit, for the
//! axes, legends and titles of plots, and what kind of number it is, which
//! decides its axis range ([`Scale`]). Unknown keys keep their raw name.

/// What kind of number a quantity is, which decides the range of its axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Scale {
    /// Any number: the range fits the data with a margin (a constant gets a
    /// small range around its value).
    #[default]
    Auto,
    /// A fraction or a probability: the axis shows 0 to 1, its ticks never
    /// beyond.
    Fraction,
    /// A count (clusters, attacks, nodes): whole-number ticks, the axis from
    /// 0, or from a round number below the data when the data lie far from 0.
    Count,
}

/// The words of a quantity, from [`label`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    /// The axis label, in words with its symbol and unit
    /// (`attacker recharge rho_A (energy/step)`).
    pub text: String,
    /// The symbol alone (`rho_A`), for legend entries such as `rho_A = 2`.
    pub symbol: String,
    /// The kind of number.
    pub scale: Scale,
}

/// (key, words, symbol, scale) of every known scenario key and result column.
const KNOWN: [(&str, &str, &str, Scale); 33] = [
    ("graph.n", "number of agents n", "n", Scale::Count),
    ("graph.m", "number of edges m", "m", Scale::Count),
    ("graph.weight", "edge weight a_ij", "a_ij", Scale::Auto),
    ("graph.p", "edge probability p", "p", Scale::Fraction),
    ("graph.seed", "graph seed", "seed", Scale::Count),
    ("graph.rows", "grid rows", "rows", Scale::Count),
    ("graph.cols", "grid columns", "columns", Scale::Count),
    ("attacker.kappa", "attacker initial energy kappa_A", "kappa_A", Scale::Auto),
    ("attacker.rho", "attacker recharge rho_A (energy/step)", "rho_A", Scale::Auto),
    ("attacker.beta", "normal jamming cost beta (energy/edge/step)", "beta", Scale::Auto),
    ("attacker.beta_strong", "strong jamming cost beta_strong (energy/edge/step)", "beta_strong", Scale::Auto),
    ("defender.kappa", "defender initial energy kappa_D", "kappa_D", Scale::Auto),
    ("defender.rho", "defender recharge rho_D (energy/step)", "rho_D", Scale::Auto),
    ("defender.beta", "recovery cost beta_D (energy/edge/step)", "beta_D", Scale::Auto),
    ("game.a", "utility weight a", "a", Scale::Auto),
    ("game.b", "utility weight b", "b", Scale::Auto),
    ("game.horizon", "horizon h (steps)", "h", Scale::Count),
    ("game.period", "game period T (steps)", "T", Scale::Count),
    ("game.steps", "run length K (steps)", "K", Scale::Count),
    ("game.cluster_window", "cluster window W (steps)", "W", Scale::Count),
    ("game.cluster_tol", "state-cluster tolerance tol (x initial spread)", "tol", Scale::Auto),
    ("game.max_nodes", "search budget max_nodes (nodes per game)", "max_nodes", Scale::Count),
    ("total_applied_utility", "total applied utility sum_k r_k", "sum_k r_k", Scale::Auto),
    ("final_z", "final state difference z_{K-1}", "z_{K-1}", Scale::Auto),
    ("clusters", "number of clusters", "clusters", Scale::Count),
    ("clusters_by_links", "number of clusters (by links)", "clusters", Scale::Count),
    ("clusters_by_state", "number of clusters (by state)", "clusters", Scale::Count),
    ("consensus", "fraction of runs reaching consensus", "consensus", Scale::Fraction),
    ("normal_attacks", "normal attacks (edge-steps)", "normal attacks", Scale::Count),
    ("strong_attacks", "strong attacks (edge-steps)", "strong attacks", Scale::Count),
    ("recoveries", "recoveries (edge-steps)", "recoveries", Scale::Count),
    ("nodes", "solver nodes", "nodes", Scale::Count),
    ("k", "time step k", "k", Scale::Count),
];

/// The words, symbol and kind of the scenario key or result column `key`:
/// `game.a` is "utility weight a", `attacker.rho` "attacker recharge rho_A
/// (energy/step)", `clusters` "number of clusters". An unknown key is its
/// own label and symbol, on an [`Scale::Auto`] axis.
///
/// ```
/// use rhgame_plot::{Scale, label};
/// assert_eq!(label("game.horizon").text, "horizon h (steps)");
/// assert_eq!(label("game.horizon").symbol, "h");
/// assert_eq!(label("consensus").scale, Scale::Fraction);
/// assert_eq!(label("my.key").text, "my.key");
/// ```
#[must_use]
pub fn label(key: &str) -> Label {
    KNOWN.iter().find(|k| k.0 == key).map_or_else(
        || Label { text: key.to_string(), symbol: key.to_string(), scale: Scale::Auto },
        |&(_, text, symbol, scale)| Label { text: text.to_string(), symbol: symbol.to_string(), scale },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_known_key_is_listed_once_with_words() {
        for (i, k) in KNOWN.iter().enumerate() {
            assert!(KNOWN[..i].iter().all(|o| o.0 != k.0), "{} twice", k.0);
            assert_ne!(k.1, k.0, "{} has words", k.0);
            assert!(k.1.contains(k.2), "{}: the words name the symbol {}", k.0, k.2);
        }
        assert_eq!(label("attacker.rho").text, "attacker recharge rho_A (energy/step)");
        assert_eq!(label("clusters_by_links").scale, Scale::Count);
    }
}
