//! Incomplete information: private types and public beliefs (docs/MODEL.md,
//! "Incomplete information (private types)"; the extension the paper's
//! conclusion, Sec. 9, names: players without perfect knowledge of each
//! other, after the authors' companion work on incomplete games).
//!
//! Each player may have several types, each with its own energy
//! parameters. Nature draws one type per player once; each player knows
//! its own, every action is public, and the public belief over the types
//! is updated by Bayes' rule. Each rolling-horizon game is then a zero-sum
//! game with a chance move and perfect recall, solved exactly:
//! - `types`: [`Types`] and [`Belief`], what a scenario declares and what
//!   the players believe;
//! - `tree`: the game's public tree (every move some type can afford);
//! - `lp`: the sequence-form linear programs of both players and the
//!   certificate that checks their strategies against best responses;
//! - `play`: the true types' moves drawn from their equilibrium
//!   strategies, and the beliefs the moves update (the rolling horizon
//!   itself is [`crate::rolling`]'s).

mod lp;
mod play;
mod tree;
mod types;

pub use lp::{BayesSolution, LP_TOLERANCE, solve_game};
pub use tree::{PublicTree, tree_size_bound};
pub(crate) use types::spend;
pub use types::{Belief, PlayerTypes, TypeOf, Types};
