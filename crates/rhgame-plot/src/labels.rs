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
/// A key whose values are named options (a reading of the model) has the
/// key's own name as its symbol, so that legends read as the scenario file
/// does (`attacker_ties = spend`).
const KNOWN: &[(&str, &str, &str, Scale)] = &[
    ("graph.n", "number of agents n", "n", Scale::Count),
    ("graph.m", "number of edges m", "m", Scale::Count),
    ("graph.weight", "edge weight a_ij", "a_ij", Scale::Auto),
    ("graph.p", "edge probability p", "p", Scale::Fraction),
    ("graph.seed", "graph seed", "seed", Scale::Count),
    ("graph.rows", "grid rows", "rows", Scale::Count),
    ("graph.cols", "grid columns", "columns", Scale::Count),
    ("graph.kind", "graph family (kind)", "kind", Scale::Auto),
    ("graph.weights_scheme", "edge-weight scheme (weights_scheme)", "weights_scheme", Scale::Auto),
    ("graph.weight_scale", "edge-weight scale (x the scheme's weights)", "scale", Scale::Auto),
    ("attacker.kappa", "attacker initial energy kappa_A", "kappa_A", Scale::Auto),
    ("attacker.rho", "attacker recharge rho_A (energy/step)", "rho_A", Scale::Auto),
    ("attacker.beta", "normal jamming cost beta (energy/edge/step)", "beta", Scale::Auto),
    ("attacker.beta_strong", "strong jamming cost beta_strong (energy/edge/step)", "beta_strong", Scale::Auto),
    ("attacker.horizon", "attacker's horizon h_A (steps)", "h_A", Scale::Count),
    ("attacker.period", "attacker's period T_A (steps)", "T_A", Scale::Count),
    ("attacker.a", "attacker's utility weight a_A", "a_A", Scale::Auto),
    ("attacker.b", "attacker's utility weight b_A", "b_A", Scale::Auto),
    ("attacker.cost_weight", "attacker's cost weight w_A", "w_A", Scale::Auto),
    ("defender.kappa", "defender initial energy kappa_D", "kappa_D", Scale::Auto),
    ("defender.rho", "defender recharge rho_D (energy/step)", "rho_D", Scale::Auto),
    ("defender.beta", "recovery cost beta_D (energy/edge/step)", "beta_D", Scale::Auto),
    ("defender.horizon", "defender's horizon h_D (steps)", "h_D", Scale::Count),
    ("defender.period", "defender's period T_D (steps)", "T_D", Scale::Count),
    ("defender.a", "defender's utility weight a_D", "a_D", Scale::Auto),
    ("defender.b", "defender's utility weight b_D", "b_D", Scale::Auto),
    ("defender.cost_weight", "defender's cost weight w_D", "w_D", Scale::Auto),
    ("game.a", "utility weight a", "a", Scale::Auto),
    ("game.b", "utility weight b", "b", Scale::Auto),
    ("game.horizon", "horizon h (steps)", "h", Scale::Count),
    ("game.period", "game period T (steps)", "T", Scale::Count),
    ("game.steps", "run length K (steps)", "K", Scale::Count),
    ("game.cluster_window", "cluster window W (steps)", "W", Scale::Count),
    ("game.cluster_tol", "state-cluster tolerance tol (x initial spread)", "tol", Scale::Auto),
    ("game.max_nodes", "search budget max_nodes (nodes per game)", "max_nodes", Scale::Count),
    ("game.z_laplacian", "Laplacian of z (z_laplacian)", "z_laplacian", Scale::Auto),
    ("model.supply", "when the energy supply arrives (supply)", "supply", Scale::Auto),
    ("model.attacker_ties", "tie-break of the attacker (attacker_ties)", "attacker_ties", Scale::Auto),
    ("model.defender_ties", "tie-break of the defender (defender_ties)", "defender_ties", Scale::Auto),
    ("model.z_state", "state z_k measures (z_state)", "z_state", Scale::Auto),
    ("model.index", "agent-group index c", "c", Scale::Auto),
    ("model.last_game", "how the last game is solved (last_game)", "last_game", Scale::Auto),
    ("model.tie_tolerance", "tie tolerance (relative)", "tie tolerance", Scale::Auto),
    ("total_applied_utility", "total applied utility sum_k r_k", "sum_k r_k", Scale::Auto),
    ("total_defender_utility", "total defender utility sum_k r^D_k", "sum_k r^D_k", Scale::Auto),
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
///
/// The totals of a sweep's report step k are named too:
/// `strong_to_9` is "strong edge-steps by k = 9", its symbol
/// `sum_{t<=9} |S_t|`.
#[must_use]
pub fn label(key: &str) -> Label {
    if let Some(found) = KNOWN.iter().find(|k| k.0 == key) {
        let &(_, text, symbol, scale) = found;
        return Label { text: text.to_string(), symbol: symbol.to_string(), scale };
    }
    step_total(key).unwrap_or_else(|| Label { text: key.to_string(), symbol: key.to_string(), scale: Scale::Auto })
}

/// (column prefix, words, summed term, scale) of the totals up to a report
/// step, `PREFIX_to_K`.
const STEP_TOTALS: [(&str, &str, &str, Scale); 5] = [
    ("strong", "strong edge-steps", "|S_t|", Scale::Count),
    ("normal", "normal edge-steps", "|N_t|", Scale::Count),
    ("recovered", "recovered edge-steps", "|D_t|", Scale::Count),
    ("utility", "applied utility", "r_t", Scale::Auto),
    ("defender_utility", "defender utility", "r^D_t", Scale::Auto),
];

/// The words of a report step's total such as `strong_to_9`.
fn step_total(key: &str) -> Option<Label> {
    let (prefix, k) = key.rsplit_once("_to_")?;
    if k.is_empty() || !k.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    let &(_, words, term, scale) = STEP_TOTALS.iter().find(|t| t.0 == prefix)?;
    let symbol = format!("sum_{{t<={k}}} {term}");
    Some(Label { text: format!("{words} by k = {k}"), symbol, scale })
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

    #[test]
    fn readings_player_keys_and_report_steps_have_words() {
        assert_eq!(label("attacker.horizon").text, "attacker's horizon h_A (steps)");
        assert_eq!(label("attacker.horizon").scale, Scale::Count);
        assert_eq!(label("model.attacker_ties").symbol, "attacker_ties");
        assert!(label("model.attacker_ties").text.starts_with("tie-break of the attacker"));
        let strong = label("strong_to_9");
        assert_eq!(strong.text, "strong edge-steps by k = 9");
        assert_eq!(strong.symbol, "sum_{t<=9} |S_t|");
        assert_eq!(strong.scale, Scale::Count);
        assert_eq!(label("defender_utility_to_19").symbol, "sum_{t<=19} r^D_t");
        assert_eq!(label("utility_to_0").scale, Scale::Auto);
        for raw in ["strong_to_", "strong_to_x", "bogus_to_9", "to_9"] {
            assert_eq!(label(raw).text, raw, "{raw} is not a report-step total");
        }
    }
}
