//! Private types and the public belief (docs/MODEL.md, "Incomplete
//! information"): what a scenario declares for each player (its types,
//! their priors and energy parameters, the true one) and what both players
//! believe, with Bayes' rule.

use crate::energy::Energy;
use crate::game::{AttackerParams, DefenderParams, Model, StepActions};

/// One type of a player: its name, its prior probability and the energy
/// parameters it plays with.
#[derive(Clone, Debug, PartialEq)]
pub struct TypeOf<P> {
    /// The type's name (letters, digits, `_`, `-`; unique within the player).
    pub name: String,
    /// Its prior probability (> 0).
    pub prior: f64,
    /// The player's energy parameters when it is of this type.
    pub params: P,
}

/// The types of one player and which one nature drew.
#[derive(Clone, Debug, PartialEq)]
pub struct PlayerTypes<P> {
    /// The types, as listed (at least one).
    pub types: Vec<TypeOf<P>>,
    /// The index of the true type.
    pub truth: usize,
    /// True when the scenario lists the player's types (`[[attacker.types]]`);
    /// false for the one type, known to both, of a player without them.
    pub declared: bool,
}

impl<P: Copy> PlayerTypes<P> {
    /// The single type, known to both players, of a player without types.
    #[must_use]
    pub fn known(params: P) -> Self {
        PlayerTypes { types: vec![TypeOf { name: "known".to_string(), prior: 1.0, params }], truth: 0, declared: false }
    }

    /// The number of types.
    #[must_use]
    pub fn len(&self) -> usize {
        self.types.len()
    }

    /// True when there are no types (never, for a checked scenario).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.types.is_empty()
    }

    /// The priors, in the order listed.
    #[must_use]
    pub fn priors(&self) -> Vec<f64> {
        self.types.iter().map(|t| t.prior).collect()
    }

    /// The true type's parameters.
    #[must_use]
    pub fn true_params(&self) -> P {
        self.types[self.truth].params
    }
}

/// Both players' types.
#[derive(Clone, Debug, PartialEq)]
pub struct Types {
    /// The attacker's types.
    pub attacker: PlayerTypes<AttackerParams>,
    /// The defender's types.
    pub defender: PlayerTypes<DefenderParams>,
}

impl Types {
    /// One type per player, those of `model`: complete information.
    #[must_use]
    pub fn complete(model: &Model) -> Self {
        Types { attacker: PlayerTypes::known(model.attacker), defender: PlayerTypes::known(model.defender) }
    }

    /// True when either player lists types in the scenario.
    #[must_use]
    pub fn declared(&self) -> bool {
        self.attacker.declared || self.defender.declared
    }

    /// The game of the type profile (`i`, `j`): `base` with attacker type
    /// `i`'s and defender type `j`'s energy parameters.
    #[must_use]
    pub fn profile_model(&self, base: &Model, i: usize, j: usize) -> Model {
        Model { attacker: self.attacker.types[i].params, defender: self.defender.types[j].params, ..base.clone() }
    }

    /// The game of the true types.
    #[must_use]
    pub fn true_model(&self, base: &Model) -> Model {
        self.profile_model(base, self.attacker.truth, self.defender.truth)
    }

    /// The priors as a belief.
    #[must_use]
    pub fn prior(&self) -> Belief {
        Belief { attacker: self.attacker.priors(), defender: self.defender.priors() }
    }
}

/// The public belief: the probability of each type of each player given
/// the actions seen (a product of one distribution per player).
#[derive(Clone, Debug, PartialEq)]
pub struct Belief {
    /// The probability of each attacker type, in the order listed.
    pub attacker: Vec<f64>,
    /// The probability of each defender type.
    pub defender: Vec<f64>,
}

impl Belief {
    /// The attacker types the belief gives positive probability.
    #[must_use]
    pub fn attacker_support(&self) -> Vec<usize> {
        support(&self.attacker)
    }

    /// The defender types the belief gives positive probability.
    #[must_use]
    pub fn defender_support(&self) -> Vec<usize> {
        support(&self.defender)
    }
}

fn support(p: &[f64]) -> Vec<usize> {
    p.iter().enumerate().filter(|&(_, &q)| q > 0.0).map(|(i, _)| i).collect()
}

/// Bayes' rule for one player: `belief` times each type's probability of
/// the move seen, normalised. A type that gives the move probability 0 gets
/// posterior 0; the true type's probability is positive, so the sum is too.
pub(crate) fn update(belief: &mut [f64], likelihood: &[f64]) {
    let mut total = 0.0;
    for (p, l) in belief.iter_mut().zip(likelihood) {
        *p *= *l;
        total += *p;
    }
    if total > 0.0 {
        for p in belief.iter_mut() {
            *p /= total;
        }
    }
}

/// Every type's energy after the step `actions`: `attackers[i]` and
/// `defenders[j]` are the games of attacker type i and defender type j
/// (section 2 with the type's own rho and costs). A type that could not
/// afford the step gets a value no history of its own reaches.
pub(crate) fn spend(
    (attackers, defenders): (&[Model], &[Model]),
    (e_a, e_d): (&mut [Energy], &mut [Energy]),
    actions: &StepActions,
) {
    for (e, m) in e_a.iter_mut().zip(attackers) {
        *e = m.next_energies(*e, Energy::ZERO, m.attack_cost(actions.attack()), Energy::ZERO).0;
    }
    for (e, m) in e_d.iter_mut().zip(defenders) {
        *e = m.next_energies(Energy::ZERO, *e, Energy::ZERO, m.defense_cost(actions.recovered)).1;
    }
}
