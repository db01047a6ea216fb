//! Who plays when (paper Secs. 2.1 and 4; docs/MODEL.md, "Game forms"):
//! each player's horizon h_i and period T_i, the same for both players in
//! the paper's rolling horizon and different in the non-uniform game form,
//! and which player a game of the non-uniform form belongs to.

/// Each player's horizon and period (docs/MODEL.md, "Game forms").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Clock {
    /// The player's horizon h_i.
    pub horizon: usize,
    /// The player's period T_i, 1 <= T_i <= h_i.
    pub period: usize,
}

impl Clock {
    /// At step k of a run of `steps` steps: the steps left in the player's
    /// current game, this one included (its game began at T_i floor(k /
    /// T_i); `cut` ends it at the run's end).
    #[must_use]
    pub fn steps_left(&self, k: usize, steps: usize, cut: bool) -> usize {
        let start = self.period * (k / self.period);
        let end = if cut { (start + self.horizon).min(steps) } else { start + self.horizon };
        end - k
    }

    /// True when the player solves a new game at step k.
    #[must_use]
    pub fn recomputes(&self, k: usize) -> bool {
        k % self.period == 0
    }
}

/// Both players' clocks: the same for the uniform rolling horizon of the
/// paper, different in the non-uniform game form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Timing {
    /// The attacker's h_A and T_A.
    pub attacker: Clock,
    /// The defender's h_D and T_D.
    pub defender: Clock,
}

impl Timing {
    /// Both players on the clock (h, T).
    #[must_use]
    pub fn uniform(horizon: usize, period: usize) -> Self {
        let clock = Clock { horizon, period };
        Timing { attacker: clock, defender: clock }
    }

    /// True when both players share one clock.
    #[must_use]
    pub fn is_uniform(&self) -> bool {
        self.attacker == self.defender
    }
}

/// Which player a game belongs to, in the non-uniform game form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Player {
    /// The attacker's own game of h_A steps.
    Attacker,
    /// The defender's own game of h_D steps.
    Defender,
}
