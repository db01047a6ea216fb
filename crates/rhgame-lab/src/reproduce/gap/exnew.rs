//! The paper's Table exnew (Sec. 5, the example after Proposition lem3.5):
//! its published z_20 and consensus verdicts, the two ways a run's
//! consensus is judged against them, and how one reading's runs compare.
//!
//! The paper tests "whether consensus is prevented or not ... based on agent
//! states at time k = 20". A run's `consensus` is the link-cluster one of
//! docs/MODEL.md (one component of the union of G^D_k over the last W
//! steps); judged on the states, consensus is one by-state cluster of the
//! final states at `cluster_tol` = [`STATE_TOL`]. A run's *critical
//! tolerance* is the largest gap between neighbouring sorted final states
//! divided by the initial spread: its states form one cluster at `tol` iff
//! the critical tolerance is at most `tol`.

use rhgame::Scenario;
use rhgame::rolling::{Run, state_clusters};

/// One row of the paper's Table exnew.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Published {
    /// rho_A / beta_strong.
    pub(crate) ratio: f64,
    /// z_20, the state difference at k = 20.
    pub(crate) z20: f64,
    /// Whether consensus happens.
    pub(crate) consensus: bool,
}

/// The paper's Table exnew, "Agent state difference for various values of
/// rho_A / beta_strong" (Sec. 5, after Proposition lem3.5), as published:
/// rho_A / beta_strong, z_20 and consensus.
pub(crate) const TABLE_EXNEW: [Published; 6] = [
    Published { ratio: 1.0, z20: 0.113, consensus: true },
    Published { ratio: 1.1, z20: 0.115, consensus: true },
    Published { ratio: 1.2, z20: 1.3405, consensus: false },
    Published { ratio: 1.4, z20: 235.345, consensus: false },
    Published { ratio: 1.8, z20: 706.8, consensus: false },
    Published { ratio: 2.0, z20: 1354.0, consensus: false },
];

/// The `cluster_tol` at which consensus is judged on the states (docs/MODEL.md
/// section 8, "Judging consensus on the states"): the paper calls
/// z_20 = 0.115 consensus and z_20 = 1.3405 not, which bounds its own
/// tolerance.
pub(crate) const STATE_TOL: f64 = 0.01;

/// How close a z_20 must be to the paper's to count as reproduced, relative
/// to the paper's value.
pub(crate) const Z_TOLERANCE: f64 = 0.1;

/// How a run's consensus is judged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Judgement {
    /// One link cluster: a run's `consensus`.
    Links,
    /// One by-state cluster of the final states at [`STATE_TOL`].
    States,
}

impl Judgement {
    /// Both, in the order of the data files.
    pub(crate) const ALL: [Judgement; 2] = [Judgement::Links, Judgement::States];

    /// Its name in the data files.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Judgement::Links => "links",
            Judgement::States => "states",
        }
    }

    /// In a reading's label: "consensus by links".
    pub(crate) fn words(self) -> String {
        match self {
            Judgement::Links => "consensus by links".to_string(),
            Judgement::States => format!("consensus on the states at k = 20 (cluster_tol = {STATE_TOL})"),
        }
    }

    /// In a table's header: "by links".
    pub(crate) fn short(self) -> &'static str {
        match self {
            Judgement::Links => "by links",
            Judgement::States => "on the states",
        }
    }
}

/// What the comparison needs of one run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Outcome {
    /// rho_A / beta_strong.
    pub(crate) ratio: f64,
    /// The state difference of the final state x[K].
    pub(crate) z: f64,
    /// One link cluster (the run's `consensus`).
    pub(crate) by_links: bool,
    /// One by-state cluster at [`STATE_TOL`].
    pub(crate) on_states: bool,
    /// The run's critical tolerance ([`critical_tolerance`]).
    pub(crate) critical: f64,
}

impl Outcome {
    pub(crate) fn of(scenario: &Scenario, run: &Run) -> Self {
        let attacker = &scenario.model.attacker;
        let x0 = run.trajectory.first().map_or(&scenario.x0[..], Vec::as_slice);
        let x = run.trajectory.last().map_or(x0, Vec::as_slice);
        Outcome {
            ratio: attacker.rho.ratio(attacker.beta_strong),
            z: scenario.model.state_difference(x),
            by_links: run.clusters.consensus(),
            on_states: consensus_on_states(x0, x, STATE_TOL),
            critical: critical_tolerance(x0, x),
        }
    }

    pub(crate) fn consensus(&self, judgement: Judgement) -> bool {
        match judgement {
            Judgement::Links => self.by_links,
            Judgement::States => self.on_states,
        }
    }
}

/// One cluster of the final states `x` (initial states `x0`) at `tol`, by
/// rhgame's own by-state clustering.
pub(crate) fn consensus_on_states(x0: &[f64], x: &[f64], tol: f64) -> bool {
    state_clusters(x0, x, tol).len() == 1
}

/// The smallest tolerance at which the final states `x` form one by-state
/// cluster: the largest gap between neighbouring sorted states over the
/// initial spread of `x0` (0 for states all equal; infinite for states
/// apart with no initial spread).
pub(crate) fn critical_tolerance(x0: &[f64], x: &[f64]) -> f64 {
    let spread =
        x0.iter().copied().fold(f64::NEG_INFINITY, f64::max) - x0.iter().copied().fold(f64::INFINITY, f64::min);
    let mut sorted = x.to_vec();
    sorted.sort_by(f64::total_cmp);
    let gap = sorted.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    if gap == 0.0 {
        0.0
    } else if spread > 0.0 {
        gap / spread
    } else {
        f64::INFINITY
    }
}

/// The same ratio, up to rounding.
pub(crate) fn same_ratio(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(1.0)
}

/// Each row of Table exnew with the run of `outcomes` (one reading's) at its
/// ratio, if there is one.
pub(crate) fn paired(outcomes: &[Outcome]) -> [(Published, Option<Outcome>); 6] {
    TABLE_EXNEW.map(|p| (p, outcomes.iter().find(|o| same_ratio(o.ratio, p.ratio)).copied()))
}

/// How many of the paper's 6 consensus verdicts `outcomes` match under
/// `judgement`.
pub(crate) fn matched(outcomes: &[Outcome], judgement: Judgement) -> usize {
    paired(outcomes).iter().filter(|(p, o)| o.is_some_and(|o| o.consensus(judgement) == p.consensus)).count()
}

/// How far `rhgame` is from `paper`, as a factor >= 1: max(r/p, p/r);
/// infinite when one of them is 0 and the other not.
#[expect(clippy::float_cmp, reason = "equal values, both 0 included, are a factor of 1")]
pub(crate) fn factor(rhgame: f64, paper: f64) -> f64 {
    if rhgame == paper {
        1.0
    } else if rhgame <= 0.0 || paper <= 0.0 {
        f64::INFINITY
    } else {
        (rhgame / paper).max(paper / rhgame)
    }
}

/// Where a reading's z_20 are furthest from the paper's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Worst {
    /// The largest [`factor`] over the 6 rows (a ratio without a run:
    /// infinite).
    pub(crate) factor: f64,
    /// The first row where it is.
    pub(crate) at: Published,
    /// rhgame's z_20 there.
    pub(crate) z: Option<f64>,
}

/// The largest factor between the z_20 of `outcomes` and the paper's, and
/// where.
pub(crate) fn worst(outcomes: &[Outcome]) -> Worst {
    let mut out = Worst { factor: 0.0, at: TABLE_EXNEW[0], z: None };
    for (p, o) in paired(outcomes) {
        let f = o.map_or(f64::INFINITY, |o| factor(o.z, p.z20));
        if f > out.factor {
            out = Worst { factor: f, at: p, z: o.map(|o| o.z) };
        }
    }
    out
}

/// Every z_20 of `outcomes` within [`Z_TOLERANCE`] of the paper's.
pub(crate) fn z_reproduced(outcomes: &[Outcome]) -> bool {
    paired(outcomes).iter().all(|(p, o)| o.is_some_and(|o| (o.z - p.z20).abs() <= Z_TOLERANCE * p.z20))
}

/// The tolerances `tol` at which judging consensus on the states reproduces
/// all 6 of the paper's verdicts, `[low, high)`: at least the critical
/// tolerance of every run the paper calls consensus, below that of every run
/// it does not. `None` when there is no such tolerance or a ratio has no run.
pub(crate) fn tolerances(outcomes: &[Outcome]) -> Option<(f64, f64)> {
    let (mut low, mut high) = (0.0_f64, f64::INFINITY);
    for (p, o) in paired(outcomes) {
        let critical = o?.critical;
        if p.consensus {
            low = low.max(critical);
        } else {
            high = high.min(critical);
        }
    }
    (low < high).then_some((low, high))
}

/// A tolerance interval in a sentence: "[0.0136, 0.0234)", or "none".
pub(crate) fn interval(tolerances: Option<(f64, f64)>) -> String {
    tolerances
        .map_or_else(|| "none".to_string(), |(low, high)| format!("[{}, {})", significant(low), significant(high)))
}

/// `v` to 3 significant digits, in plain notation.
pub(crate) fn significant(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return crate::reproduce::table::num(v);
    }
    #[expect(clippy::cast_possible_truncation, reason = "the exponent of a finite f64 is within +-400")]
    let exponent = v.abs().log10().floor() as i64;
    let digits = usize::try_from(2 - exponent).unwrap_or(0);
    crate::reproduce::table::fixed(v, digits)
}

/// "yes" or "no".
pub(crate) fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn outcome(ratio: f64, z: f64, critical: f64) -> Outcome {
        Outcome { ratio, z, by_links: true, on_states: critical <= STATE_TOL, critical }
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "0 and infinity are exact")]
    fn the_critical_tolerance_is_the_largest_gap_over_the_initial_spread() {
        // Initial spread 40; sorted final states 1, 1.2, 3, 3.5: gaps 0.2, 1.8, 0.5.
        let x0 = [-10.0, 30.0, 0.0, 5.0];
        let x = [3.0, 1.0, 3.5, 1.2];
        let critical = critical_tolerance(&x0, &x);
        assert!((critical - 1.8 / 40.0).abs() < 1e-15, "{critical}");
        assert_eq!(critical_tolerance(&x0, &[2.0, 2.0, 2.0, 2.0]), 0.0);
        assert_eq!(critical_tolerance(&[1.0, 1.0], &[1.0, 2.0]), f64::INFINITY);
        assert_eq!(critical_tolerance(&[1.0], &[7.0]), 0.0);
    }

    #[test]
    fn judged_on_the_states_consensus_flips_at_the_critical_tolerance() {
        let x0 = [-5.0, 0.0, -20.0, 10.0];
        let x = [0.31, -0.42, 0.05, 0.6];
        let critical = critical_tolerance(&x0, &x);
        assert!(consensus_on_states(&x0, &x, critical * (1.0 + 1e-12)));
        assert!(!consensus_on_states(&x0, &x, critical * (1.0 - 1e-12)));
        // Below it the states split at the largest gap only.
        assert_eq!(state_clusters(&x0, &x, critical * 0.99).len(), 2);
    }

    #[test]
    fn the_tolerances_that_reproduce_the_verdicts_lie_between_the_critical_ones() {
        let criticals = [0.001, 0.004, 0.02, 0.5, 0.6, 0.7];
        let outcomes: Vec<Outcome> =
            TABLE_EXNEW.iter().zip(criticals).map(|(p, c)| outcome(p.ratio, p.z20, c)).collect();
        assert_eq!(tolerances(&outcomes), Some((0.004, 0.02)));
        assert_eq!(interval(tolerances(&outcomes)), "[0.00400, 0.0200)");
        assert_eq!(matched(&outcomes, Judgement::States), 6);
        // A run the paper calls consensus that is further apart than one it
        // does not: no tolerance.
        let mut crossed = outcomes.clone();
        crossed[1].critical = 0.03;
        assert_eq!(tolerances(&crossed), None);
        // A ratio without a run: no tolerance, and that verdict unmatched.
        assert_eq!(tolerances(&outcomes[1..]), None);
        assert_eq!(matched(&outcomes[1..], Judgement::States), 5);
        assert_eq!(matched(&outcomes, Judgement::Links), 2, "consensus by links everywhere");
    }

    #[test]
    #[expect(clippy::float_cmp, reason = "factors of exact binary fractions")]
    fn z_20_is_compared_by_its_factor_to_the_paper() {
        assert_eq!(factor(2.0, 4.0), 2.0);
        assert_eq!(factor(8.0, 4.0), 2.0);
        assert_eq!(factor(0.0, 4.0), f64::INFINITY);
        let mut outcomes: Vec<Outcome> = TABLE_EXNEW.iter().map(|p| outcome(p.ratio, p.z20 * 1.05, 0.0)).collect();
        assert!(z_reproduced(&outcomes));
        outcomes[3].z = TABLE_EXNEW[3].z20 / 10.0;
        assert!(!z_reproduced(&outcomes));
        let w = worst(&outcomes);
        assert!((w.factor - 10.0).abs() < 1e-12 && w.at.ratio == 1.4 && w.z == Some(23.5345), "{w:?}");
        let w = worst(&outcomes[..5]);
        assert!(w.factor.is_infinite() && w.at.ratio == 2.0 && w.z.is_none(), "{w:?}");
    }

    #[test]
    fn the_published_table_is_the_papers() {
        let ratios: Vec<f64> = TABLE_EXNEW.iter().map(|p| p.ratio).collect();
        assert_eq!(ratios, [1.0, 1.1, 1.2, 1.4, 1.8, 2.0]);
        // Consensus below 1.2 only, and the paper's own z_20 values bound the
        // tolerance at which it judged: 0.115 is consensus, 1.3405 is not.
        assert_eq!(TABLE_EXNEW.map(|p| p.consensus), [true, true, false, false, false, false]);
        assert!(Judgement::States.words().contains("cluster_tol = 0.01"));
        assert_eq!(significant(0.012_345_6), "0.0123");
        assert_eq!(significant(235.345), "235");
    }
}
