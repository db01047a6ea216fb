//! rhgame: game-theoretic security of networked multiagent systems.
//!
//! A library for the rolling-horizon attack/recovery game of Nugraha,
//! Cetinkaya, Hayakawa, Ishii and Zhu ("A Rolling Horizon Game Considering
//! Network Effect in Cluster Forming for Dynamic Resilient Multiagent
//! Systems"), as docs/MODEL.md specifies it. Modules follow the paper:
//!
//! | module | paper |
//! |---|---|
//! | [`graph`] | Sec. 2: the network, subgraphs, groups |
//! | [`dynamics`] | Sec. 2: consensus update (1)-(2) |
//! | [`energy`] | Sec. 2.2: exact energy budgets (3)-(4) |
//! | [`payoff`] | Sec. 3: z, c and utilities (5)-(8) |
//! | [`game`] | Secs. 2-4: the rules of one game, the tie-break, who plays when |
//! | [`solver`] | Sec. 4: subgame-perfect equilibrium by backward induction |
//! | [`rolling`] | Secs. 2.1, 4, 8.2: the rolling-horizon simulation |
//! | [`incomplete`] | Sec. 9 (extension): private types, beliefs, the sequence-form equilibrium |
//! | [`theory`] | Secs. 5-7: connectivity, Theta and the paper's conditions |
//! | [`scenario`] | scenario files and their validation |
//! | [`report`] | what a run reports: steps, trajectory, summary |
//! | [`format`](mod@format) | the columns of every file rhgame writes, with their types |
//! | [`sweep`] | parameter sweeps: grids of scenarios and initial states |
//! | [`rng`] | a seeded generator for random graphs and hunts |
//! | [`input`] | reading input files: positions, typo suggestions, byte sizes |
//! | [`text`] | how printed text words numbers and counts |
//!
//! ```
//! use rhgame::{rolling, scenario::Scenario};
//! let text = r#"
//! [graph]
//! n = 3
//! kind = "path"
//! weight = 0.2
//! [initial]
//! x = [1.0, 0.0, -1.0]
//! [attacker]
//! kappa = 1.0
//! rho = 1.0
//! beta = 0.5
//! beta_strong = 1.0
//! [defender]
//! kappa = 1.0
//! rho = 0.5
//! beta = 1.0
//! [game]
//! a = 1.0
//! b = 0.0
//! horizon = 2
//! steps = 5
//! "#;
//! let scenario = Scenario::from_toml_str(text, "example.toml").unwrap();
//! let run = rolling::simulate(&scenario, scenario.solver.build().as_ref(), &mut []).unwrap();
//! assert_eq!(run.steps.len(), 5);
//! ```

pub mod bits;
pub mod dynamics;
pub mod energy;
pub mod format;
pub mod game;
pub mod graph;
pub mod incomplete;
pub mod input;
pub mod payoff;
pub mod report;
pub mod rng;
pub mod rolling;
pub mod scenario;
pub mod solver;
pub mod sweep;
pub mod text;
pub mod theory;

pub use energy::Energy;
pub use game::{Model, State, StepActions};
pub use graph::{EdgeSet, Graph};
pub use scenario::{Scenario, ScenarioError};
pub use solver::{Solution, SolveError, SolveOptions, Solver, SolverKind};
pub use sweep::{Shard, Sweep, SweepError};
