//! Why a theoretical quantity could not be computed: Theta over its search
//! budget, numbers too large for exact arithmetic, or two computations
//! that disagree.

use thiserror::Error;

/// Why a theoretical quantity could not be computed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum TheoryError {
    /// Theta needs more search nodes than the budget allows. The message
    /// names the command line's `--theta-budget`; [`TheoryError::message_raising_budget_by`]
    /// words it for another way of setting the budget.
    #[error("{}", budget_message(*budget, *agents, *edges, *estimate, "--theta-budget"))]
    BudgetExceeded {
        /// The budget, in nodes.
        budget: u64,
        /// Agents of the block being solved.
        agents: usize,
        /// Edges of that block.
        edges: usize,
        /// The estimated nodes of that block.
        estimate: f64,
    },
    /// A number of the scenario is too large for exact arithmetic.
    #[error("{0} is too large to compute exactly; use smaller energies, horizon or period")]
    Overflow(String),
    /// Two computations that must agree do not: a bug, not bad input.
    #[error("internal error: {0}; please report it")]
    Internal(String),
}

impl TheoryError {
    /// True for problems of the input (exit status 2), false for bugs.
    #[must_use]
    pub fn is_user_error(&self) -> bool {
        !matches!(self, TheoryError::Internal(_))
    }

    /// The message, with Theta's budget raised by `how` instead of the
    /// command line's `--theta-budget` (the Python `theta_budget` argument).
    #[must_use]
    pub fn message_raising_budget_by(&self, how: &str) -> String {
        match *self {
            TheoryError::BudgetExceeded { budget, agents, edges, estimate } => {
                budget_message(budget, agents, edges, estimate, how)
            }
            _ => self.to_string(),
        }
    }
}

/// The message of [`TheoryError::BudgetExceeded`], `how` naming the way to
/// raise the budget.
fn budget_message(budget: u64, agents: usize, edges: usize, estimate: f64, how: &str) -> String {
    format!(
        "computing Theta exactly needs more than the budget of {budget} search nodes: the hardest part of the graph \
         is a block of {agents} agents and {edges} edges (estimated {estimate:.2e} nodes); use a smaller or sparser \
         graph, or raise the budget ({how}) if you can wait"
    )
}
