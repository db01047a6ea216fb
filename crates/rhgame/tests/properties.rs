//! Properties that hold by the model itself (proptest over seeded random
//! scenarios): the average of x is preserved, z (complete Laplacian) never
//! increases, energy never goes negative, c <= 0, the groups match an
//! independent component count, and a scenario always gives the same bytes.

#![allow(clippy::cast_precision_loss, clippy::cast_possible_wrap, clippy::cast_lossless, clippy::struct_field_names)]

use crate::common;

use proptest::prelude::*;
use rhgame::bits::Bits as _;
use rhgame::payoff::ZLaplacian;
use rhgame::{SolverKind, report, rolling};

/// Components by depth-first search, independent of `Groups`.
fn dfs_components(n: usize, edges: &[(usize, usize)], active: u64) -> Vec<usize> {
    let mut comp = vec![usize::MAX; n];
    let mut sizes = Vec::new();
    for start in 0..n {
        if comp[start] != usize::MAX {
            continue;
        }
        let id = sizes.len();
        let mut stack = vec![start];
        comp[start] = id;
        let mut size = 0;
        while let Some(v) = stack.pop() {
            size += 1;
            for (idx, &(i, j)) in edges.iter().enumerate() {
                if active >> idx & 1 == 0 {
                    continue;
                }
                let other = if i == v {
                    j
                } else if j == v {
                    i
                } else {
                    continue;
                };
                if comp[other] == usize::MAX {
                    comp[other] = id;
                    stack.push(other);
                }
            }
        }
        sizes.push(size);
    }
    sizes
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, .. ProptestConfig::default() })]

    #[test]
    fn attacks_by_key_walk_the_sorted_list(seed in any::<u64>(), same_costs in any::<bool>(), restrict in any::<u64>(), tenths in 0i64..60) {
        // Strong and normal jams of the same cost merge the size classes;
        // a candidate set restricts the edges; some energies afford nothing.
        let mut model = common::random_scenario(seed, common::SMALL).model;
        if same_costs {
            model.attacker.beta_strong = model.attacker.beta;
        }
        if restrict % 3 == 0 {
            model.attackable = Some(rhgame::bits::EdgeSet::from_words(&[restrict >> 2]) & model.graph.all_edges());
        }
        let e_a = rhgame::Energy::parse_decimal(&format!("{}", tenths as f64 / 10.0)).unwrap();
        for rich in [false, true] {
            let mut want: Vec<rhgame::game::Attack<u64>> = model.attacks(e_a);
            want.sort_by_key(|&a| model.attack_key(a, rich));
            let got: Vec<rhgame::game::Attack<u64>> = model.attacks_by_key(e_a, rich).collect();
            prop_assert_eq!(got, want, "seed {}, rich {}", seed, rich);
        }
        // Past 64 edges (the sets of the widest width).
        let wide = common::random_wide(seed).model;
        let e_a = rhgame::Energy::parse_decimal(&format!("{}", tenths as f64 / 20.0)).unwrap();
        for rich in [false, true] {
            let mut want: Vec<rhgame::game::Attack> = wide.attacks(e_a);
            want.sort_by_key(|&a| wide.attack_key(a, rich));
            let got: Vec<rhgame::game::Attack> = wide.attacks_by_key(e_a, rich).collect();
            prop_assert!(got == want, "seed {}, rich {}: {} moves against {}", seed, rich, got.len(), want.len());
        }
    }

    #[test]
    fn model_invariants_hold(seed in any::<u64>()) {
        let scenario = common::random_scenario(seed, common::SMALL);
        let run = rolling::simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
        let model = &scenario.model;
        let n = model.graph.n() as f64;
        let mean0: f64 = scenario.x0.iter().sum::<f64>() / n;
        for x in &run.trajectory {
            let mean: f64 = x.iter().sum::<f64>() / n;
            prop_assert!((mean - mean0).abs() <= 1e-12 * (1.0 + mean0.abs()), "seed {seed}: mean drifted");
        }
        let z_complete = |x: &[f64]| rhgame::payoff::state_difference(&model.graph, ZLaplacian::Complete, x);
        for w in run.trajectory.windows(2) {
            prop_assert!(z_complete(&w[1]) <= z_complete(&w[0]) * (1.0 + 1e-12) + 1e-15, "seed {seed}: z increased");
        }
        for s in &run.steps {
            prop_assert!(!s.attacker_energy.is_negative() && !s.defender_energy.is_negative());
            prop_assert!(s.attacker_cost <= s.attacker_energy, "seed {seed}: attacker overspent at {}", s.k);
            prop_assert!(s.defender_cost <= s.defender_energy, "seed {seed}: defender overspent at {}", s.k);
            prop_assert!(s.actions.strong & s.actions.normal == 0);
            prop_assert!(s.actions.recovered & !s.actions.normal == 0);
            prop_assert!(s.outcome.group_index <= 0);
            let active: u64 = (model.graph.all_edges::<rhgame::EdgeSet>() & !s.actions.removed()).to();
            let sizes = dfs_components(model.graph.n(), model.graph.edges(), active);
            prop_assert_eq!(sizes.len(), s.outcome.groups, "seed {}: group count at {}", seed, s.k);
            let nn = model.graph.n() as i64;
            let c: i64 = sizes.iter().map(|&s| (s * s) as i64).sum::<i64>() - nn * nn;
            prop_assert_eq!(c, s.outcome.group_index);
        }
    }

    #[test]
    fn same_scenario_same_bytes(seed in any::<u64>()) {
        let scenario = common::random_scenario(seed, common::SMALL);
        let render = || {
            let run = rolling::simulate(&scenario, SolverKind::Exact.build().as_ref(), &mut []).unwrap();
            let (mut a, mut b) = (Vec::new(), Vec::new());
            report::write_steps_csv(&mut a, &scenario, &run).unwrap();
            report::write_trajectory_csv(&mut b, &run).unwrap();
            let mut summary = report::Summary::new("s.toml", &scenario, &run);
            summary.solver.seconds = 0.0;
            (a, b, summary.to_json())
        };
        prop_assert_eq!(render(), render());
    }
}
