//! What bounds a search (paper Sec. 4's backward induction made safe to run
//! on a shared machine): a node budget, a memory budget, and a [`Monitor`]
//! through which a caller watches the node count and can interrupt; and
//! [`SolveError`], what a solve that a budget stops (or that a caller
//! interrupts) returns.
//!
//! Every search counts its nodes with a [`Meter`]. The meter fails the
//! search as soon as the game's node budget is spent, and every
//! [`FLUSH`] nodes it publishes its count to the monitor and checks whether
//! the caller asked to stop, so that watching and interrupting cost nothing
//! measurable in the search itself.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use thiserror::Error;

/// Nodes a meter counts between two visits to its monitor.
pub(crate) const FLUSH: u64 = 1 << 12;

/// Shared between a running search (any number of threads) and its caller:
/// the nodes visited so far, and a request to stop.
///
/// ```
/// use rhgame::solver::Monitor;
/// let monitor = Monitor::new();
/// assert_eq!(monitor.nodes(), 0);
/// monitor.cancel();
/// assert!(monitor.is_cancelled());
/// ```
#[derive(Debug, Default)]
pub struct Monitor {
    nodes: AtomicU64,
    cancelled: AtomicBool,
    /// The bracket [L, U] of the game being solved by the bounded solver,
    /// as the bits of the two floats, while `bracketed` is set.
    lower: AtomicU64,
    upper: AtomicU64,
    bracketed: AtomicBool,
}

impl Monitor {
    /// A monitor with no nodes counted and no stop requested.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every search watched by this monitor to stop: each returns
    /// [`SolveError::Interrupted`] within a few thousand nodes.
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// True once [`Monitor::cancel`] has been called.
    #[must_use]
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// Nodes visited so far by the searches watched (published every few
    /// thousand nodes, so slightly behind while a search runs).
    #[must_use]
    pub fn nodes(&self) -> u64 {
        self.nodes.load(Ordering::Relaxed)
    }

    fn add(&self, nodes: u64) {
        self.nodes.fetch_add(nodes, Ordering::Relaxed);
    }

    /// The bracket [L, U] on the value of the game being solved, as the
    /// bounded solver last reported it (`None`: no bracket yet, or another
    /// solver). For display: the two ends may come from moments a few
    /// nodes apart.
    #[must_use]
    pub fn bracket(&self) -> Option<(f64, f64)> {
        self.bracketed.load(Ordering::Relaxed).then(|| {
            (f64::from_bits(self.lower.load(Ordering::Relaxed)), f64::from_bits(self.upper.load(Ordering::Relaxed)))
        })
    }

    /// Reports the bracket of the game being solved.
    pub(crate) fn report_bracket(&self, lower: f64, upper: f64) {
        self.lower.store(lower.to_bits(), Ordering::Relaxed);
        self.upper.store(upper.to_bits(), Ordering::Relaxed);
        self.bracketed.store(true, Ordering::Relaxed);
    }

    /// Reports a lower upper end of the bracket of the game being solved.
    pub(crate) fn report_upper(&self, upper: f64) {
        self.upper.store(upper.to_bits(), Ordering::Relaxed);
    }

    /// Reports a higher lower end of the bracket of the game being solved.
    pub(crate) fn report_lower(&self, lower: f64) {
        self.lower.store(lower.to_bits(), Ordering::Relaxed);
    }

    /// Forgets the bracket (a new game starts).
    pub(crate) fn clear_bracket(&self) {
        self.bracketed.store(false, Ordering::Relaxed);
    }
}

/// Counts the nodes of one search (or one parallel task of a search)
/// against the game's node budget.
///
/// All the meters of one game share one count: the questions of a session
/// ([`Meter::next_game`] starts the next game's), the parallel tasks of a
/// search ([`Meter::fork`]), whose counts their parent takes over
/// ([`Meter::absorb`]). A game fails with [`SolveError::NodeBudget`]
/// exactly when the nodes it needs to finish exceed its budget, whatever
/// the number of threads: every check compares with the budget a count
/// that never exceeds the game's final count (the nodes of each task
/// depend only on the position, never on the thread count), and the last
/// check, once every task is absorbed, compares the whole count. Where
/// tasks run in parallel, one may see the others' nodes only at their next
/// publication ([`FLUSH`] nodes), so a stopped game may have visited a few
/// thousand nodes past its budget; a finished one never has.
pub(crate) struct Meter<'m> {
    solver: &'static str,
    /// What a message advises once the budget is spent.
    advice: &'static str,
    /// Nodes counted by this meter (its own and those of the forks it
    /// absorbed).
    nodes: u64,
    /// Of `nodes`, those already added to `spent` and to the monitor.
    published: u64,
    /// This meter fails past this many nodes: `nodes` when it last looked
    /// at `spent`, plus what was left of the game's budget then.
    cap: u64,
    /// The game's budget.
    max_nodes: u64,
    /// The nodes of the game published so far by all its meters.
    spent: std::sync::Arc<AtomicU64>,
    /// Nodes of the game counted by the meters this one was forked from
    /// and not yet published (they wait while their forks run).
    reserved: u64,
    /// False for a meter whose nodes are no game's (the exact solver's
    /// preflight probes): it watches the monitor for a stop request but
    /// adds nothing to its count.
    counted: bool,
    monitor: Option<&'m Monitor>,
    /// The search stops with [`SolveError::Interrupted`] once this instant
    /// has passed (checked when the count is published).
    deadline: Option<std::time::Instant>,
}

impl<'m> Meter<'m> {
    /// A meter for a search of `solver` with the game's budget `max_nodes`;
    /// `advice` is what its message says to change once the budget is spent.
    pub(crate) fn new(
        solver: &'static str,
        advice: &'static str,
        max_nodes: u64,
        monitor: Option<&'m Monitor>,
    ) -> Self {
        Meter {
            solver,
            advice,
            nodes: 0,
            published: 0,
            cap: max_nodes,
            max_nodes,
            spent: std::sync::Arc::new(AtomicU64::new(0)),
            reserved: 0,
            counted: true,
            monitor,
            deadline: None,
        }
    }

    /// The same meter, stopping once `deadline` (if any) has passed.
    pub(crate) fn until(self, deadline: Option<std::time::Instant>) -> Self {
        Meter { deadline, ..self }
    }

    /// The same meter, its nodes kept out of the monitor's count (it still
    /// stops when the monitor asks): for searches that are no game's.
    pub(crate) fn uncounted(self) -> Self {
        Meter { counted: false, ..self }
    }

    /// The nodes from now on are the next game's, with a budget of its own
    /// (a session that answers the questions of several games).
    pub(crate) fn next_game(&mut self) {
        self.tell_monitor();
        self.published = self.nodes;
        self.spent = std::sync::Arc::new(AtomicU64::new(0));
        self.reserved = 0;
        self.cap = self.nodes.saturating_add(self.max_nodes);
    }

    /// A meter for a parallel task of this one's game: it shares the
    /// game's count, so the task may use what is left of the game's budget
    /// by the others' nodes published so far.
    pub(crate) fn fork(&self) -> Self {
        let reserved = self.reserved + (self.nodes - self.published);
        let used = self.spent.load(Ordering::Relaxed).saturating_add(reserved);
        Meter {
            nodes: 0,
            published: 0,
            cap: self.max_nodes.saturating_sub(used),
            spent: std::sync::Arc::clone(&self.spent),
            reserved,
            ..*self
        }
    }

    /// The game's node budget.
    pub(crate) fn max_nodes(&self) -> u64 {
        self.max_nodes
    }

    /// Nodes counted so far.
    pub(crate) fn nodes(&self) -> u64 {
        self.nodes
    }

    /// Takes over the nodes of a finished fork, and fails when the game's
    /// count has passed its budget.
    pub(crate) fn absorb(&mut self, fork: &Meter<'_>) -> Result<(), SolveError> {
        self.nodes += fork.nodes;
        self.published += fork.published;
        self.look()
    }

    /// Counts one node.
    ///
    /// # Errors
    /// [`SolveError::NodeBudget`] past the budget, [`SolveError::Interrupted`]
    /// when the monitor was cancelled.
    #[inline]
    pub(crate) fn count(&mut self) -> Result<(), SolveError> {
        self.nodes += 1;
        if self.nodes > self.cap {
            return Err(self.out_of_nodes());
        }
        if self.nodes - self.published >= FLUSH {
            self.publish()?;
        }
        Ok(())
    }

    /// Publishes the count to the game's count and to the monitor, checks
    /// for a stop request, and fails when the game's count has passed its
    /// budget.
    pub(crate) fn publish(&mut self) -> Result<(), SolveError> {
        self.tell_monitor();
        self.published = self.nodes;
        if self.monitor.is_some_and(Monitor::is_cancelled) {
            return Err(SolveError::Interrupted);
        }
        if self.deadline.is_some_and(|deadline| std::time::Instant::now() >= deadline) {
            return Err(SolveError::Interrupted);
        }
        self.look()
    }

    /// Adds the nodes not yet published to the game's count and to the
    /// monitor (the caller then marks them published).
    fn tell_monitor(&self) {
        let fresh = self.nodes - self.published;
        self.spent.fetch_add(fresh, Ordering::Relaxed);
        if let Some(monitor) = self.monitor.filter(|_| self.counted) {
            monitor.add(fresh);
        }
    }

    /// Compares the game's count known to this meter (every meter's
    /// published nodes, and this one's and its parents' not yet published)
    /// with the budget, and sets the cap to what is left of it.
    fn look(&mut self) -> Result<(), SolveError> {
        let used = self.spent.load(Ordering::Relaxed).saturating_add(self.reserved + (self.nodes - self.published));
        if used > self.max_nodes {
            return Err(self.out_of_nodes());
        }
        self.cap = self.nodes.saturating_add(self.max_nodes - used);
        Ok(())
    }

    fn out_of_nodes(&self) -> SolveError {
        SolveError::NodeBudget { solver: self.solver, max_nodes: self.max_nodes, advice: self.advice }
    }
}

/// A count for messages: plain digits with thousands separators below a
/// million (`414`, `215,851`), two significant digits above (`1.2e57`).
#[must_use]
pub fn count_text(value: f64) -> String {
    if !value.is_finite() {
        return "more than 1e308".to_string();
    }
    if value < 1e6 {
        #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "0 <= value < 1e6")]
        let whole = value.max(0.0).round() as u64;
        let digits = whole.to_string();
        let mut out = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i) % 3 == 0 {
                out.push(',');
            }
            out.push(c);
        }
        return out;
    }
    let text = format!("{value:.1e}");
    text.replace(".0e", "e")
}

/// As [`count_text`], for a whole count.
#[must_use]
pub fn nodes_text(nodes: u64) -> String {
    #[expect(clippy::cast_precision_loss, reason = "a count to read; exact below 2^53")]
    count_text(nodes as f64)
}

/// A size in bytes for messages: `512 MiB`, `4 GiB`, `1.5 TiB`.
#[must_use]
pub fn bytes_text(bytes: f64) -> String {
    const UNITS: [&str; 6] = ["B", "KiB", "MiB", "GiB", "TiB", "PiB"];
    let mut value = bytes;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < UNITS.len() {
        value /= 1024.0;
        unit += 1;
    }
    if !value.is_finite() || value >= 1024.0 {
        return format!("{} B", count_text(bytes));
    }
    let text = if (value - value.round()).abs() < 0.05 { format!("{value:.0}") } else { format!("{value:.1}") };
    format!("{text} {}", UNITS[unit])
}

/// Why a game could not be solved.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SolveError {
    /// Refused before searching: the search would need more nodes than the
    /// budget allows.
    #[error(
        "the {solver} search would visit about {} nodes ({basis}), more than game.max_nodes = {}; {advice}",
        count_text(*estimate),
        nodes_text(*max_nodes)
    )]
    TooManyNodes {
        /// The solver's name.
        solver: &'static str,
        /// Estimated nodes.
        estimate: f64,
        /// The budget.
        max_nodes: u64,
        /// How the estimate was made.
        basis: String,
        /// What to change.
        advice: String,
    },
    /// The search used up its node budget without finishing.
    #[error(
        "the {solver} search visited game.max_nodes = {} nodes without finishing; {}",
        nodes_text(*max_nodes),
        advice
    )]
    NodeBudget {
        /// The solver's name.
        solver: &'static str,
        /// The budget.
        max_nodes: u64,
        /// What to change, as the solver declares
        /// ([`SolverInfo::node_advice`](crate::solver::SolverInfo::node_advice)).
        advice: &'static str,
    },
    /// Something the search needs does not fit in the memory budget.
    #[error(
        "the {solver} search needs about {} for {what}, more than game.max_memory = {}; {advice}",
        bytes_text(*needed),
        bytes_text(u64_f64(*max_memory))
    )]
    MemoryBudget {
        /// The solver's name.
        solver: &'static str,
        /// What needs the memory.
        what: String,
        /// Bytes needed.
        needed: f64,
        /// The budget in bytes.
        max_memory: u64,
        /// What to change.
        advice: String,
    },
    /// The caller stopped the search through its [`Monitor`].
    #[error("the search was interrupted")]
    Interrupted,
    /// The solver does not handle this kind of game.
    #[error("the {solver} solver does not handle {what}; use solver = \"exact\"")]
    Unsupported {
        /// The solver's name.
        solver: &'static str,
        /// What it does not handle.
        what: &'static str,
    },
    /// The linear program of a game with private types failed, or its
    /// strategies did not pass the certificate (docs/MODEL.md,
    /// "Incomplete information").
    #[error("the linear program of the game with private types {problem}")]
    LinearProgram {
        /// What went wrong.
        problem: String,
    },
}

#[expect(clippy::cast_precision_loss, reason = "a size to read")]
fn u64_f64(v: u64) -> f64 {
    v as f64
}

/// Default `game.max_memory`: 4 GiB per run.
pub const DEFAULT_MAX_MEMORY: u64 = 4 * 1024 * 1024 * 1024;

/// Memory a run needs besides its search: the program, the run's records,
/// allocator slack.
pub(crate) const BASELINE_BYTES: u64 = 8 << 20;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_read_as_numbers() {
        assert_eq!(count_text(0.0), "0");
        assert_eq!(count_text(414.0), "414");
        assert_eq!(count_text(215_851.0), "215,851");
        assert_eq!(count_text(1_000_000.0), "1e6");
        assert_eq!(count_text(1.23e57), "1.2e57");
        assert_eq!(bytes_text(512.0), "512 B");
        assert_eq!(bytes_text(4.0 * 1024.0 * 1024.0 * 1024.0), "4 GiB");
        assert_eq!(bytes_text(1.5 * 1024.0 * 1024.0), "1.5 MiB");
    }

    #[test]
    fn meter_fails_past_the_budget_and_forks_share_it() {
        let mut meter = Meter::new("exact", "advice", 10, None);
        for _ in 0..6 {
            meter.count().unwrap();
        }
        let mut fork = meter.fork();
        for _ in 0..4 {
            fork.count().unwrap();
        }
        let err = fork.count().unwrap_err();
        assert_eq!(err, SolveError::NodeBudget { solver: "exact", max_nodes: 10, advice: "advice" });
        assert!(meter.absorb(&fork).is_err());
    }

    #[test]
    fn the_questions_of_a_game_share_its_budget() {
        let mut meter = Meter::new("exact", "advice", 10, None);
        // A first question of 6 nodes, then a second: 4 more fit, not 5.
        for _ in 0..6 {
            meter.count().unwrap();
        }
        meter.publish().unwrap();
        for _ in 0..4 {
            meter.count().unwrap();
        }
        assert!(meter.count().is_err());
        // The next game's budget starts afresh; the count goes on.
        meter.next_game();
        for _ in 0..10 {
            meter.count().unwrap();
        }
        assert!(meter.count().is_err());
        assert_eq!(meter.nodes(), 22);
    }

    #[test]
    fn forks_running_together_share_what_is_left() {
        // Two tasks forked at once, each within what is left alone, but not
        // together: the game fails once both are absorbed, in either order.
        for first in [0, 1] {
            let mut meter = Meter::new("exact", "advice", 10, None);
            for _ in 0..2 {
                meter.count().unwrap();
            }
            let mut forks = [meter.fork(), meter.fork()];
            for fork in &mut forks {
                for _ in 0..5 {
                    fork.count().unwrap();
                }
            }
            assert!(meter.absorb(&forks[first]).is_ok());
            assert!(meter.absorb(&forks[1 - first]).is_err());
        }
        // A fork started after the other's nodes were published sees them.
        let meter = Meter::new("exact", "advice", 3 * FLUSH, None);
        let mut one = meter.fork();
        for _ in 0..2 * FLUSH {
            one.count().unwrap();
        }
        let mut two = meter.fork();
        let stopped = (0..2 * FLUSH).try_for_each(|_| two.count());
        assert!(matches!(stopped, Err(SolveError::NodeBudget { .. })), "{stopped:?}");
        assert_eq!(two.nodes(), FLUSH + 1);
    }

    #[test]
    fn an_uncounted_meter_stops_but_adds_nothing() {
        let monitor = Monitor::new();
        let mut probe = Meter::new("exact", "advice", u64::MAX, Some(&monitor)).uncounted();
        for _ in 0..2 * FLUSH {
            probe.count().unwrap();
        }
        probe.publish().unwrap();
        assert_eq!(monitor.nodes(), 0);
        monitor.cancel();
        assert_eq!(probe.publish(), Err(SolveError::Interrupted));
    }

    #[test]
    fn monitor_sees_nodes_and_stops_searches() {
        let monitor = Monitor::new();
        let mut meter = Meter::new("brute", "advice", u64::MAX, Some(&monitor));
        for _ in 0..FLUSH {
            meter.count().unwrap();
        }
        assert_eq!(monitor.nodes(), FLUSH);
        monitor.cancel();
        let stopped = (0..FLUSH).try_for_each(|_| meter.count());
        assert_eq!(stopped, Err(SolveError::Interrupted));
    }
}
