//! The files of one run (docs/MODEL.md, "What a run reports"; paper Secs.
//! 2-4 and 8.1): `steps.csv`, one row per step k, and `trajectory.csv`, the
//! states x\[k\]; and [`EdgeStatus`], what the three edge-set columns of a
//! step say about one edge (the four line styles of the paper's Figs. 2
//! and 4).
//!
//! A scenario with private types (docs/MODEL.md, "Incomplete information")
//! adds to `steps.csv` one column of the public belief per type of each
//! player that lists types ([`belief_columns`]).

use crate::game::{Player, StepActions};
use crate::graph::EdgeSet;
use crate::incomplete::Types;

use super::{Column, ColumnType};

/// The columns of `steps.csv` in every game, in order.
pub const STEPS: [Column; 12] = [
    Column::fixed("k", ColumnType::Integer, "the step k, from 0"),
    Column::fixed("strong", ColumnType::EdgeSet, "S_k, the edges strongly attacked at step k"),
    Column::fixed("normal", ColumnType::EdgeSet, "N_k, the edges normally attacked at step k"),
    Column::fixed("recovered", ColumnType::EdgeSet, "D_k, the edges of N_k the defender recovers at step k"),
    Column::fixed("attacker_cost", ColumnType::Decimal, "the attacker's energy spent at step k"),
    Column::fixed("defender_cost", ColumnType::Decimal, "the defender's energy spent at step k"),
    Column::fixed("attacker_energy", ColumnType::Decimal, "e_A[k], the attacker's energy before acting at k"),
    Column::fixed("defender_energy", ColumnType::Decimal, "e_D[k], the defender's energy before acting at k"),
    Column::fixed("z", ColumnType::Float, "z_k, the state difference of x[k+1]"),
    Column::fixed("c", ColumnType::Integer, "c(G^D_k), the group index of the graph the defender keeps"),
    Column::fixed("groups", ColumnType::Integer, "the number of groups (components) of G^D_k"),
    Column::fixed(
        "applied_utility",
        ColumnType::Float,
        "r_k (r^A_k in a general-sum game), the attacker's utility of the actions played at k",
    ),
];

/// The last column of `steps.csv` in a general-sum game (docs/MODEL.md,
/// "General-sum utilities").
pub const DEFENDER_UTILITY: Column =
    Column::fixed("defender_utility", ColumnType::Float, "r^D_k, the defender's utility of the actions played at k");

/// The column of `steps.csv` of the public belief that `player` is of
/// type `name`: `belief_attacker_NAME` or `belief_defender_NAME`, mu_k of
/// the type before acting at k.
#[must_use]
pub fn belief_column(player: Player, name: &str) -> Column {
    let player = match player {
        Player::Attacker => "attacker",
        Player::Defender => "defender",
    };
    Column::new(
        format!("belief_{player}_{name}"),
        ColumnType::Float,
        format!("mu_k({name}), the public belief that the {player} is of type {name}, before acting at k"),
    )
}

/// The belief columns of `steps.csv` under `types`: a [`belief_column`]
/// for each type of the attacker, in the order listed, when the scenario
/// lists its types, then the same for the defender; none for a player
/// without types (none at all under complete information).
#[must_use]
pub fn belief_columns(types: &Types) -> Vec<Column> {
    let attacker = types.attacker.types.iter().filter(|_| types.attacker.declared);
    let defender = types.defender.types.iter().filter(|_| types.defender.declared);
    attacker
        .map(|t| belief_column(Player::Attacker, &t.name))
        .chain(defender.map(|t| belief_column(Player::Defender, &t.name)))
        .collect()
}

/// The columns of `steps.csv`: [`STEPS`], then [`DEFENDER_UTILITY`] when
/// the game is general-sum, then the [`belief_columns`] of `types`.
#[must_use]
pub fn steps_columns(general_sum: bool, types: &Types) -> Vec<Column> {
    let mut out = STEPS.to_vec();
    if general_sum {
        out.push(DEFENDER_UTILITY);
    }
    out.extend(belief_columns(types));
    out
}

/// The columns of `trajectory.csv` for `n` agents: `k`, then `x1..xn`.
#[must_use]
pub fn trajectory_columns(n: usize) -> Vec<Column> {
    let states =
        (1..=n).map(|i| Column::new(format!("x{i}"), ColumnType::Float, format!("x_{i}[k], agent {i}'s state")));
    std::iter::once(Column::fixed("k", ColumnType::Integer, "the step k, from 0 to K")).chain(states).collect()
}

/// What an edge is at one step, as the edge charts draw it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EdgeStatus {
    /// Not attacked: the edge is up.
    Up,
    /// Normally attacked and recovered (in N_k and in D_k).
    Recovered,
    /// Normally attacked and not recovered (in N_k, not in D_k).
    Normal,
    /// Strongly attacked (in S_k).
    Strong,
}

impl EdgeStatus {
    /// The status of edge `edge` under the actions of a step.
    #[must_use]
    pub fn of(actions: &StepActions<EdgeSet>, edge: usize) -> Self {
        use crate::bits::Bits as _;
        if actions.strong.contains(edge) {
            EdgeStatus::Strong
        } else if actions.normal.contains(edge) {
            if actions.recovered.contains(edge) { EdgeStatus::Recovered } else { EdgeStatus::Normal }
        } else {
            EdgeStatus::Up
        }
    }

    /// Its code: 0 up, 1 recovered, 2 normally attacked and not recovered,
    /// 3 strongly attacked (the codes of the Python package's
    /// `Run.edge_status`).
    #[must_use]
    pub fn code(self) -> u8 {
        match self {
            EdgeStatus::Up => 0,
            EdgeStatus::Recovered => 1,
            EdgeStatus::Normal => 2,
            EdgeStatus::Strong => 3,
        }
    }
}
