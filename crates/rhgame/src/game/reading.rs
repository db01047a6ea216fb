//! The readings of the paper's open choices (docs/MODEL.md, "Model
//! variants"): when the energy supply of a step arrives (Sec. 2.2), how ties
//! are broken (Sec. 4), which state z measures and which agent-group index
//! c the payoff uses (Sec. 3), how a game that runs past the end is solved
//! (Sec. 2.1), the tie tolerance, and how edge weights are derived (Sec. 2).
//! The defaults are the reading of docs/MODEL.md's main sections.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// Defines a choice among named options: the enum, its names (the spelling
/// in scenario files) and their parsing.
macro_rules! choice {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $variant:ident = $text:literal),+ $(,)? } default $default:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
        pub enum $name {
            $($(#[$vdoc])* #[serde(rename = $text)] $variant,)+
        }

        impl $name {
            /// Every option with its scenario-file name.
            pub const OPTIONS: &'static [(&'static str, $name)] = &[$(($text, $name::$variant)),+];

            /// The scenario-file name.
            #[must_use]
            pub fn as_str(self) -> &'static str {
                match self {
                    $($name::$variant => $text,)+
                }
            }
        }

        impl FromStr for $name {
            type Err = String;
            fn from_str(s: &str) -> Result<Self, Self::Err> {
                Self::OPTIONS.iter().find(|(name, _)| *name == s).map(|&(_, v)| v).ok_or_else(|| {
                    let names: Vec<String> = Self::OPTIONS.iter().map(|(n, _)| format!("\"{n}\"")).collect();
                    format!("unknown option \"{s}\"; expected one of {}", names.join(", "))
                })
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }

        impl Default for $name {
            fn default() -> Self {
                $name::$default
            }
        }
    };
}

choice! {
    /// When the energy of step k's supply becomes available (Sec. 2.2).
    Supply {
        /// e\[k\] = kappa + rho k - spent before k (the default).
        AfterStep = "after_step",
        /// e\[k\] = kappa + rho (k + 1) - spent before k: the supply of step
        /// k arrives before its actions.
        BeforeStep = "before_step",
    } default AfterStep
}

choice! {
    /// How a player breaks ties among its best moves (Sec. 4): when it
    /// counts as rich (acting on more edges) rather than saving energy.
    Ties {
        /// Rich iff its recharge or its energy covers acting on every edge
        /// at every remaining step (the default).
        Paper = "paper",
        /// Never rich: always the save-energy order.
        Save = "save",
        /// Always rich: always the act-on-more-edges order.
        Spend = "spend",
        /// As `paper`, and rich at the last step of the game being solved.
        SpendAtEnd = "spend_at_end",
    } default Paper
}

choice! {
    /// Which state the state difference z_k measures (Sec. 3).
    ZState {
        /// z_k on x\[k+1\], the state the step produces (the default).
        Next = "next",
        /// z_k on x\[k\], the state the step starts from.
        Current = "current",
    } default Next
}

choice! {
    /// The agent-group index c(G') of the stage payoff (Sec. 3 and the
    /// authors' earlier resilient graph games).
    GroupIndex {
        /// c = sum over components p of |V_p|^2 - n^2 (the default).
        GroupsSquared = "groups_squared",
        /// c = -(number of components - 1).
        Components = "components",
        /// c = the edge connectivity of G' when it is connected, else
        /// -(number of components - 1).
        Connectivity = "connectivity",
    } default GroupsSquared
}

choice! {
    /// How a game that would run past the last step K is solved (Sec. 2.1).
    LastGame {
        /// Over its whole horizon h (the default).
        Full = "full",
        /// Over the steps left before K.
        Cut = "cut",
    } default Full
}

choice! {
    /// How the edge weights a_ij are derived (Sec. 2).
    WeightsScheme {
        /// As given by `graph.weight` or `graph.weights` (the default).
        Uniform = "uniform",
        /// a_ij = 1 / (1 + max(d_i, d_j)), symmetric.
        Metropolis = "metropolis",
        /// a_ij = 1 / (1 + d_i) in the update of agent i: not symmetric,
        /// so the average state is not preserved.
        OutDegree = "out_degree",
    } default Uniform
}

/// The default `model.tie_tolerance`: utilities within 1e-9, relative, are
/// equal.
pub const DEFAULT_TIE_TOLERANCE: f64 = 1e-9;

/// One reading of the model: the value of every `[model]` key.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reading {
    /// When each step's energy supply arrives.
    pub supply: Supply,
    /// The attacker's tie-break.
    pub attacker_ties: Ties,
    /// The defender's tie-break.
    pub defender_ties: Ties,
    /// The state z measures.
    pub z_state: ZState,
    /// The agent-group index c.
    pub index: GroupIndex,
    /// How the last game is solved.
    pub last_game: LastGame,
    /// Two utilities are equal when |u - v| <= tol max(1, |u|, |v|); 0 means
    /// exact equality.
    pub tie_tolerance: f64,
}

impl Default for Reading {
    fn default() -> Self {
        Reading {
            supply: Supply::default(),
            attacker_ties: Ties::default(),
            defender_ties: Ties::default(),
            z_state: ZState::default(),
            index: GroupIndex::default(),
            last_game: LastGame::default(),
            tie_tolerance: DEFAULT_TIE_TOLERANCE,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for &(name, v) in Ties::OPTIONS {
            assert_eq!(name.parse::<Ties>(), Ok(v));
            assert_eq!(v.to_string(), name);
        }
        assert_eq!(GroupIndex::default().as_str(), "groups_squared");
        let err = "spend_at_start".parse::<Ties>().unwrap_err();
        assert!(err.contains("\"spend_at_end\""), "{err}");
        let json = serde_json::to_string(&Reading::default()).unwrap();
        assert!(json.contains("\"supply\":\"after_step\""), "{json}");
    }
}
