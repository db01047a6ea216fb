//! The static order of the exact search's attacks (paper Sec. 4's
//! backward induction, searched best move first): an attack's score is the
//! pull of the edges it leaves jammed against a greedy defender, which
//! recovers the edges of largest pull first.

use crate::bits::Bits;
use crate::game::Attack;

fn sum_over<B: Bits>(q: &[f64], set: B) -> f64 {
    let mut s = 0.0;
    for e in set.edges() {
        s += q[e];
    }
    s
}

/// The static score attacks are ordered by (higher first): the pull of the
/// strongly jammed edges plus that of the normal ones a greedy defender
/// with `d` recoveries would leave jammed.
pub(super) fn attack_score<B: Bits>(q: &[f64], d: u64, a: &Attack<B>) -> f64 {
    let kept = a.normal & !greedy_recovery(q, a.normal, d);
    sum_over(q, a.strong) + sum_over(q, kept) + 1e-3 * f64::from((a.strong | a.normal).count())
}

/// The `d` edges of `normal` with the largest pull: the recovery a
/// defender would try first.
pub(super) fn greedy_recovery<B: Bits>(q: &[f64], normal: B, d: u64) -> B {
    let mut chosen = B::EMPTY;
    for _ in 0..d {
        let mut best: Option<usize> = None;
        for e in (normal & !chosen).edges() {
            if best.is_none_or(|b| q[e] > q[b]) {
                best = Some(e);
            }
        }
        match best {
            Some(e) => chosen |= B::bit(e),
            None => break,
        }
    }
    chosen
}
