//! The paper's theory (Secs. 5-7, "Consensus Analysis" and "Clustering
//! Analysis"): the graph quantities its results are stated in, the results
//! themselves with the numbers of a scenario filled in, and their check
//! against simulated runs.
//!
//! This module owns
//! - lambda, the edge connectivity of G ([`edge_connectivity`], in
//!   `connectivity.rs`): the fewest edges whose removal disconnects G, by
//!   unit-capacity max-flow between agent 1 and every other agent,
//!   O(n m lambda);
//! - Theta_j (j = 1..m), the most components G minus any j edges can have
//!   ([`theta`], in `theta.rs`), the vector of Sec. 6 (before lem5.5).
//!   Computing it is a minimum k-cut problem for every k, NP-hard in
//!   general; here it is exact for every graph the game supports (m <= 64),
//!   block by block (`blocks.rs`), each block by partition search
//!   (`partition.rs`) or frontier dynamic programming (`frontier.rs`);
//! - the labels of the paper's results ([`Lemma`]) and why a quantity could
//!   not be computed ([`TheoryError`]).
//!
//! Its submodules hold the conditions ([`analysis`]: lem1, lem1b, lem2,
//! lem3.4, lem3, lem3.5, lem3.2, lem5.5, lem6), which of them a scenario's
//! game form and reading keep (`scope`), their comparison with a run
//! ([`check`], each prediction an [`check::Item`]) and a seeded search for
//! runs that contradict them ([`hunt`]).

pub mod analysis;
mod blocks;
pub mod check;
mod connectivity;
mod error;
mod frontier;
pub mod hunt;
mod item;
mod lemma;
mod partition;
mod scope;
mod theta;

pub use connectivity::{edge_connectivity, edge_connectivity_of};
pub use error::TheoryError;
pub use lemma::{Lemma, UnknownLemma};
pub use theta::{DEFAULT_THETA_BUDGET, Theta, theta, theta_of};
