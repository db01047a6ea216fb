//! The root of a game's exact search split among parallel tasks (paper
//! Sec. 4: the attacker's first move of each game, the widest choice of
//! its tree).
//!
//! The root's attacks can number millions, and no single list of them is
//! ever built or sorted. [`Model::attacks_into`]'s list is cut into blocks
//! (a strong set S and a [`SubsetBlock`] of normal sets N); one parallel
//! pass scores every move and keeps, for each family (S, |N|), its size
//! and its two best-ranked moves; the families are then dealt to the
//! tasks, and each task generates, scores and sorts only its own moves.
//! A move's rank is its static score (higher first) and then its place in
//! that list: the order a stable sort of the whole list by score gives.
//! Nothing here depends on the number of threads, so neither do the node
//! counts of the search.

use std::cmp::Ordering;
use std::ops::Range;

use rayon::prelude::*;

use super::order::attack_score;
use crate::bits::{Bits, SubsetBlock, binomial};
use crate::energy::Energy;
use crate::game::{Attack, Model};

/// Parallel tasks at the root of a search (fixed, whatever the thread
/// count).
pub(super) const TASKS: usize = 16;

/// A family of more than 1/CUT of the root's moves is cut into units of
/// at most that many (see [`RootSplit::new`]).
const CUT: usize = 4;

/// Blocks per task the root's list is cut into, at least, so that the
/// first pass shares it evenly among threads.
const PIECES: usize = 16;

/// Where a move stands in the root's order.
#[derive(Clone, Copy, Debug)]
struct Rank {
    score: f64,
    block: usize,
    pos: usize,
}

impl Rank {
    /// Less: `self` comes first (the higher score, then the earlier move).
    fn order(&self, other: &Rank) -> Ordering {
        other.score.total_cmp(&self.score).then((self.block, self.pos).cmp(&(other.block, other.pos)))
    }
}

/// The two best-ranked of some moves, and how many there are.
#[derive(Clone, Copy, Debug, Default)]
struct Best {
    count: usize,
    first: Option<Rank>,
    second: Option<Rank>,
}

impl Best {
    fn push(&mut self, rank: Rank) {
        self.count += 1;
        match self.first {
            Some(first) if first.order(&rank).is_le() => {
                if self.second.is_none_or(|second| rank.order(&second).is_lt()) {
                    self.second = Some(rank);
                }
            }
            _ => {
                self.second = self.first;
                self.first = Some(rank);
            }
        }
    }

    fn merge(&mut self, other: &Best) {
        let count = self.count + other.count;
        for rank in [other.first, other.second].into_iter().flatten() {
            self.push(rank);
        }
        self.count = count;
    }
}

/// One block of the root's list: its strong set, its normal sets and
/// the number of its family.
type Block<B> = (B, SubsetBlock<B>, u32);

/// Bytes the split holds per move of the root's list, at most: a block and
/// its summary (at most one block per move), and a task's scored and
/// sorted list.
pub(super) fn bytes_per_move<B: Bits>() -> usize {
    std::mem::size_of::<Block<B>>()
        + std::mem::size_of::<Best>()
        + std::mem::size_of::<(Rank, Attack<B>)>()
        + std::mem::size_of::<Attack<B>>()
}

/// The root's affordable attacks, dealt to at most [`TASKS`] tasks.
pub(super) struct RootSplit<B: Bits> {
    blocks: Vec<Block<B>>,
    /// The best-ranked move, searched first and alone.
    pub(super) first: Attack<B>,
    first_rank: Rank,
    /// The blocks of each task, in list order.
    tasks: Vec<Vec<usize>>,
    /// The number of moves, the first included.
    pub(super) moves: usize,
}

impl<B: Bits> RootSplit<B> {
    /// Splits the attacks energy `e_a` affords, scored with the pulls `q`
    /// and `d` recoveries. Attacks with the same strong set and the same
    /// number of normal jams (a family) reach the same positions when the
    /// defender recovers the same number of edges to the same removed set,
    /// so a family goes to one task, whose table then finds the
    /// transpositions; a family of more than 1/CUT of the moves is cut
    /// into runs of consecutive blocks of at most that many, so that no
    /// task holds up the others (cutting families finer costs more nodes
    /// than it saves time). Those units go, largest first (then by
    /// their best move's rank), to the task with the fewest moves; the
    /// first move belongs to none.
    pub(super) fn new(model: &Model, e_a: Energy, q: &[f64], d: u64) -> Self {
        let blocks = blocks(model, e_a);
        let summaries: Vec<Best> = blocks
            .par_iter()
            .enumerate()
            .with_max_len(1)
            .map(|(block, &(strong, sets, _))| {
                let mut best = Best::default();
                for (pos, normal) in sets.sets().enumerate() {
                    best.push(Rank { score: attack_score(q, d, &Attack { strong, normal }), block, pos });
                }
                best
            })
            .collect();
        // Units: each family, cut into runs of consecutive blocks of at
        // most 1/CUT of all the moves when it is larger.
        let moves: usize = summaries.iter().map(|b| b.count).sum();
        let cap = moves.div_ceil(CUT).max(1);
        let mut units: Vec<(Range<usize>, Best)> = Vec::new();
        let mut last_family = None;
        for (i, (&(_, _, f), summary)) in blocks.iter().zip(&summaries).enumerate() {
            let fresh = match units.last() {
                Some((_, unit)) => last_family != Some(f) || unit.count + summary.count > cap,
                None => true,
            };
            if fresh {
                units.push((i..i, Best::default()));
            }
            if let Some((members, unit)) = units.last_mut() {
                members.end = i + 1;
                unit.merge(summary);
            }
            last_family = Some(f);
        }
        // The empty attack is always affordable, so some unit has a move.
        let (first_unit, first_rank) = units
            .iter()
            .enumerate()
            .filter_map(|(u, (_, best))| best.first.map(|rank| (u, rank)))
            .min_by(|x, y| x.1.order(&y.1))
            .unwrap_or((0, Rank { score: 0.0, block: 0, pos: 0 }));
        let first = blocks
            .get(first_rank.block)
            .and_then(|&(strong, sets, _)| sets.sets().nth(first_rank.pos).map(|normal| Attack { strong, normal }))
            .unwrap_or_default();
        // Each unit without the first move: its size and its best rank.
        let mut order: Vec<(usize, usize, Rank)> = units
            .iter()
            .enumerate()
            .filter_map(|(u, (_, best))| {
                let (count, rank) = if u == first_unit {
                    (best.count.saturating_sub(1), best.second)
                } else {
                    (best.count, best.first)
                };
                rank.filter(|_| count > 0).map(|rank| (u, count, rank))
            })
            .collect();
        order.sort_by(|x, y| y.1.cmp(&x.1).then(x.2.order(&y.2)));
        let tasks = TASKS.min(order.len()).max(1);
        let mut loads = vec![0usize; tasks];
        let mut dealt: Vec<Vec<usize>> = vec![Vec::new(); tasks];
        for &(u, count, _) in &order {
            let lightest = (0..tasks).min_by_key(|&t| (loads[t], t)).unwrap_or(0);
            loads[lightest] += count;
            dealt[lightest].extend(units[u].0.clone());
        }
        dealt.retain(|blocks| !blocks.is_empty());
        RootSplit { blocks, first, first_rank, tasks: dealt, moves }
    }

    /// The number of tasks.
    pub(super) fn tasks(&self) -> usize {
        self.tasks.len()
    }

    /// The moves of task `task`, best-ranked first (scored as in
    /// [`RootSplit::new`]).
    pub(super) fn task_moves(&self, task: usize, q: &[f64], d: u64) -> Vec<Attack<B>> {
        let mut ranked = Vec::new();
        for &block in &self.tasks[task] {
            let (strong, sets, _) = self.blocks[block];
            for (pos, normal) in sets.sets().enumerate() {
                if (block, pos) != (self.first_rank.block, self.first_rank.pos) {
                    let attack = Attack { strong, normal };
                    ranked.push((Rank { score: attack_score(q, d, &attack), block, pos }, attack));
                }
            }
        }
        ranked.sort_unstable_by(|x, y| x.0.order(&y.0));
        ranked.into_iter().map(|(_, attack)| attack).collect()
    }
}

/// The affordable attacks with energy `e_a` as blocks, with the numbers of
/// their families (S, |N|). In order, the blocks spell
/// [`Model::attacks_into`]'s list.
fn blocks<B: Bits>(model: &Model, e_a: Energy) -> Vec<Block<B>> {
    let all: B = model.attackable();
    let classes: Vec<(B, u32)> = model.attack_classes(e_a).collect();
    let moves: f64 =
        classes.iter().map(|&(strong, n)| binomial(u64::from((all & !strong).count()), u64::from(n))).sum();
    #[expect(clippy::cast_precision_loss, reason = "a block size")]
    let cap = moves / (TASKS * PIECES) as f64;
    let mut blocks = Vec::new();
    for (family, &(strong, n)) in classes.iter().enumerate() {
        let family = u32::try_from(family).unwrap_or(u32::MAX);
        blocks.extend(SubsetBlock::split(all & !strong, n, cap).into_iter().map(|sets| (strong, sets, family)));
    }
    blocks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn best_keeps_the_two_first_ranks() {
        let rank = |score, pos| Rank { score, block: 0, pos };
        let mut best = Best::default();
        for (score, pos) in [(1.0, 0), (3.0, 1), (2.0, 2), (3.0, 3), (0.5, 4)] {
            best.push(rank(score, pos));
        }
        assert_eq!((best.count, best.first.map(|r| r.pos), best.second.map(|r| r.pos)), (5, Some(1), Some(3)));
        let mut other = Best::default();
        other.push(rank(2.5, 5));
        let mut merged = other;
        merged.merge(&best);
        assert_eq!((merged.count, merged.first.map(|r| r.pos), merged.second.map(|r| r.pos)), (6, Some(1), Some(3)));
    }
}
