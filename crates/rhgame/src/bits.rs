//! Edge sets as bit sets (docs/MODEL.md, Sec. 2 of the paper: edge e_i is
//! bit i of an edge set), of the width a network needs.
//!
//! The search works on [`Bits`], a trait with one implementation per width:
//! a plain `u64` for networks of at most 64 edges (the common case, as fast
//! as bit operations get) and [`Wide`] arrays of words beyond. A solver picks
//! the narrowest width that holds the network's edges at run time. What a
//! run reports uses the widest, [`EdgeSet`], so that every network fits.
//! Sets compare as the integers their bits spell (bit i worth 2^i): the
//! tie-break orders moves that way.

use std::cmp::Ordering;
use std::fmt::Debug;
use std::hash::Hash;
use std::ops::{BitAnd, BitAndAssign, BitOr, BitOrAssign, BitXor, Not};

/// The most edges a network may have.
pub const MAX_EDGES: usize = 1024;

/// Words of the widest set, [`EdgeSet`].
const EDGE_SET_WORDS: usize = MAX_EDGES / 64;

/// A set of edges of any network rhgame accepts: bit i is edge e_i.
pub type EdgeSet = Wide<EDGE_SET_WORDS>;

/// Evaluates `$body` with the type `$B` the narrowest [`Bits`] width that
/// holds `$m` edges: how a solver picks its edge sets at run time.
macro_rules! with_width {
    ($m:expr, $B:ident => $body:expr) => {{
        let m: usize = $m;
        if m <= 64 {
            type $B = u64;
            $body
        } else if m <= 128 {
            type $B = $crate::bits::Wide<2>;
            $body
        } else if m <= 256 {
            type $B = $crate::bits::Wide<4>;
            $body
        } else {
            type $B = $crate::bits::EdgeSet;
            $body
        }
    }};
}
pub(crate) use with_width;

/// A set of edges as bits, of a fixed width.
pub trait Bits:
    Copy
    + Eq
    + Ord
    + Hash
    + Default
    + Debug
    + Send
    + Sync
    + 'static
    + BitAnd<Output = Self>
    + BitOr<Output = Self>
    + BitXor<Output = Self>
    + Not<Output = Self>
    + BitAndAssign
    + BitOrAssign
{
    /// The most edges a set of this width holds.
    const CAPACITY: usize;
    /// 64-bit words of the set (for keys and hashes).
    const WORDS: usize;
    /// The empty set.
    const EMPTY: Self;

    /// The set of edges 0..m (all of them when m >= the capacity).
    fn full(m: usize) -> Self;
    /// The set of edge `i` alone.
    fn bit(i: usize) -> Self;
    /// True when edge `i` is in the set.
    fn contains(self, i: usize) -> bool;
    /// The number of edges in the set.
    fn count(self) -> u32;
    /// The smallest edge of the set, if any.
    fn first(self) -> Option<usize>;
    /// The set without its smallest edge.
    #[must_use]
    fn without_first(self) -> Self;
    /// Word `k` of the set (bits 64 k .. 64 k + 63).
    fn word(self, k: usize) -> u64;
    /// The set whose words are `words` (missing words are empty, extra
    /// ones ignored).
    fn from_words(words: &[u64]) -> Self;
    /// The words folded into one, for hashing (a `u64` is its own fold).
    fn fold(self) -> u64;

    /// True when the set has no edge.
    fn is_empty(self) -> bool {
        self == Self::EMPTY
    }

    /// The edges of the set, in increasing order.
    fn edges(self) -> Edges<Self> {
        Edges(self)
    }

    /// The same set at another width (edges past its capacity dropped).
    fn to<B: Bits>(self) -> B {
        let words: Vec<u64> = (0..Self::WORDS.min(B::WORDS)).map(|k| self.word(k)).collect();
        B::from_words(&words)
    }
}

/// The edges of a set, in increasing order.
#[derive(Clone, Debug)]
pub struct Edges<B>(B);

impl<B: Bits> Iterator for Edges<B> {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        let e = self.0.first()?;
        self.0 = self.0.without_first();
        Some(e)
    }
}

impl Bits for u64 {
    const CAPACITY: usize = 64;
    const WORDS: usize = 1;
    const EMPTY: Self = 0;

    #[inline]
    fn full(m: usize) -> Self {
        if m >= 64 { u64::MAX } else { (1u64 << m) - 1 }
    }

    #[inline]
    fn bit(i: usize) -> Self {
        1u64 << i
    }

    #[inline]
    fn contains(self, i: usize) -> bool {
        i < 64 && self >> i & 1 == 1
    }

    #[inline]
    fn count(self) -> u32 {
        self.count_ones()
    }

    #[inline]
    fn first(self) -> Option<usize> {
        (self != 0).then(|| self.trailing_zeros() as usize)
    }

    #[inline]
    fn without_first(self) -> Self {
        self & self.wrapping_sub(1)
    }

    #[inline]
    fn word(self, k: usize) -> u64 {
        if k == 0 { self } else { 0 }
    }

    fn from_words(words: &[u64]) -> Self {
        words.first().copied().unwrap_or(0)
    }

    #[inline]
    fn fold(self) -> u64 {
        self
    }
}

/// A set of up to 64 W edges: word k holds edges 64 k .. 64 k + 63.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Wide<const W: usize>(pub [u64; W]);

impl<const W: usize> Default for Wide<W> {
    fn default() -> Self {
        Wide([0; W])
    }
}

impl<const W: usize> Debug for Wide<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let edges: Vec<usize> = self.edges().collect();
        write!(f, "Wide{edges:?}")
    }
}

/// A set of at most 64 edges, as the `u64` of its bits.
impl<const W: usize> From<u64> for Wide<W> {
    fn from(bits: u64) -> Self {
        Wide::from_words(&[bits])
    }
}

/// Equal to the `u64` of its bits (`actions.strong == 0b101`).
impl<const W: usize> PartialEq<u64> for Wide<W> {
    fn eq(&self, other: &u64) -> bool {
        self.word(0) == *other && self.0.iter().skip(1).all(|&w| w == 0)
    }
}

/// Sets compare as the integers their bits spell: the highest word first.
impl<const W: usize> Ord for Wide<W> {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.iter().rev().cmp(other.0.iter().rev())
    }
}

impl<const W: usize> PartialOrd for Wide<W> {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

macro_rules! wide_op {
    ($trait:ident, $method:ident, $assign:ident, $assign_method:ident, $op:tt) => {
        impl<const W: usize> $trait for Wide<W> {
            type Output = Self;
            #[inline]
            fn $method(mut self, rhs: Self) -> Self {
                for (a, b) in self.0.iter_mut().zip(rhs.0) {
                    *a $op b;
                }
                self
            }
        }

        impl<const W: usize> $assign for Wide<W> {
            #[inline]
            fn $assign_method(&mut self, rhs: Self) {
                for (a, b) in self.0.iter_mut().zip(rhs.0) {
                    *a $op b;
                }
            }
        }
    };
}

wide_op!(BitAnd, bitand, BitAndAssign, bitand_assign, &=);
wide_op!(BitOr, bitor, BitOrAssign, bitor_assign, |=);

impl<const W: usize> BitXor for Wide<W> {
    type Output = Self;
    #[inline]
    fn bitxor(mut self, rhs: Self) -> Self {
        for (a, b) in self.0.iter_mut().zip(rhs.0) {
            *a ^= b;
        }
        self
    }
}

impl<const W: usize> Not for Wide<W> {
    type Output = Self;
    #[inline]
    fn not(mut self) -> Self {
        for a in &mut self.0 {
            *a = !*a;
        }
        self
    }
}

impl<const W: usize> Bits for Wide<W> {
    const CAPACITY: usize = 64 * W;
    const WORDS: usize = W;
    const EMPTY: Self = Wide([0; W]);

    fn full(m: usize) -> Self {
        let mut out = [0; W];
        for (k, word) in out.iter_mut().enumerate() {
            *word = u64::full(m.saturating_sub(64 * k));
        }
        Wide(out)
    }

    #[inline]
    fn bit(i: usize) -> Self {
        let mut out = [0; W];
        if i < 64 * W {
            out[i / 64] = 1 << (i % 64);
        }
        Wide(out)
    }

    #[inline]
    fn contains(self, i: usize) -> bool {
        i < 64 * W && self.0[i / 64] >> (i % 64) & 1 == 1
    }

    #[inline]
    fn count(self) -> u32 {
        self.0.iter().map(|w| w.count_ones()).sum()
    }

    #[inline]
    fn first(self) -> Option<usize> {
        self.0.iter().position(|&w| w != 0).map(|k| 64 * k + self.0[k].trailing_zeros() as usize)
    }

    #[inline]
    fn without_first(mut self) -> Self {
        if let Some(w) = self.0.iter_mut().find(|w| **w != 0) {
            *w &= *w - 1;
        }
        self
    }

    #[inline]
    fn word(self, k: usize) -> u64 {
        self.0.get(k).copied().unwrap_or(0)
    }

    fn from_words(words: &[u64]) -> Self {
        let mut out = [0; W];
        for (a, &b) in out.iter_mut().zip(words) {
            *a = b;
        }
        Wide(out)
    }

    #[inline]
    fn fold(self) -> u64 {
        self.0.iter().fold(0, |h, &w| (h ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15).rotate_left(23))
    }
}

/// The `count`-edge subsets of a set, in increasing order of the integers
/// they spell: Gosper's hack on the compressed positions of the set's
/// edges (no allocation) while there are at most 127 of them, the next
/// combination of a list of positions beyond.
#[derive(Clone, Debug)]
pub struct Subsets<B: Bits> {
    mask: B,
    state: Walk,
}

#[derive(Clone, Debug)]
enum Walk {
    /// The current combination as bits over the compressed positions.
    Packed {
        current: u128,
        limit: u128,
    },
    /// The edges of the set and the positions of the current combination
    /// (boxed: rare, and it keeps the common walk small).
    Listed(Box<(Vec<usize>, Vec<usize>)>),
    Done,
}

impl<B: Bits> Subsets<B> {
    /// All `count`-element subsets of `mask`.
    #[must_use]
    pub fn new(mask: B, count: u32) -> Self {
        let width = mask.count();
        let state = if count > width {
            Walk::Done
        } else if width < 128 {
            Walk::Packed { current: if count == 0 { 0 } else { (1u128 << count) - 1 }, limit: 1u128 << width }
        } else {
            Walk::Listed(Box::new((mask.edges().collect(), (0..count as usize).collect())))
        };
        Subsets { mask, state }
    }
}

/// The subset of `mask` whose compressed positions are the bits of
/// `compressed` (bit k: the k-th smallest edge of `mask`).
#[inline]
fn deposit<B: Bits>(mask: B, compressed: u128) -> B {
    let mut out = B::EMPTY;
    let mut m = mask;
    let mut c = compressed;
    while c != 0 {
        let Some(e) = m.first() else { break };
        if c & 1 == 1 {
            out |= B::bit(e);
        }
        m = m.without_first();
        c >>= 1;
    }
    out
}

impl<B: Bits> Iterator for Subsets<B> {
    type Item = B;
    #[inline]
    fn next(&mut self) -> Option<B> {
        match &mut self.state {
            Walk::Done => None,
            Walk::Packed { current, limit } => {
                let item = deposit(self.mask, *current);
                let c = *current;
                if c == 0 {
                    self.state = Walk::Done;
                } else {
                    // Gosper's hack: the next integer with as many bits.
                    let low = c & c.wrapping_neg();
                    let ripple = c + low;
                    let next = (((ripple ^ c) >> 2) / low) | ripple;
                    if next >= *limit {
                        self.state = Walk::Done;
                    } else {
                        *current = next;
                    }
                }
                Some(item)
            }
            Walk::Listed(listed) => {
                let (edges, picks) = &mut **listed;
                let mut item = B::EMPTY;
                for &p in picks.iter() {
                    item |= B::bit(edges[p]);
                }
                // The next combination in colexicographic order, the order
                // of the integers the subsets spell.
                let (k, width) = (picks.len(), edges.len());
                let mut i = 0;
                while i < k && (if i + 1 < k { picks[i] + 1 == picks[i + 1] } else { picks[i] + 1 == width }) {
                    i += 1;
                }
                if i == k {
                    self.state = Walk::Done;
                } else {
                    picks[i] += 1;
                    for (j, slot) in picks.iter_mut().enumerate().take(i) {
                        *slot = j;
                    }
                }
                Some(item)
            }
        }
    }
}

/// Binomial coefficient as a float (exact below 2^53).
pub(crate) fn binomial(n: u64, k: u64) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    let mut acc = 1.0_f64;
    for i in 0..k {
        #[expect(clippy::cast_precision_loss, reason = "counts are estimates")]
        {
            acc = acc * (n - i) as f64 / (i + 1) as f64;
        }
    }
    acc.round()
}

/// A block of [`Subsets`]: the sets `top + L` for every `k`-edge subset L
/// of `below` (every edge of `below` is smaller than `top`'s).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SubsetBlock<B: Bits> {
    /// The edges every set of the block holds, each above those of
    /// `below`.
    pub top: B,
    /// The edges the rest of each subset is drawn from.
    pub below: B,
    /// The number of edges drawn from `below`.
    pub k: u32,
}

impl<B: Bits> SubsetBlock<B> {
    /// The `count`-edge subsets of `mask` as blocks of at most `cap` sets
    /// each (a block of one set is never split): in order, the blocks' sets
    /// are [`Subsets::new`]'s, in its order. The sets come as the integers
    /// they spell, so those with the same highest edge are consecutive: a
    /// block too large is cut by its highest edge below `top`, and so on.
    /// Small blocks share the walk of a large family of subsets among
    /// threads without one block holding up the rest.
    #[must_use]
    pub fn split(mask: B, count: u32, cap: f64) -> Vec<Self> {
        let mut blocks = Vec::new();
        SubsetBlock { top: B::EMPTY, below: mask, k: count }.refine(cap.max(1.0), &mut blocks);
        blocks
    }

    /// The number of sets in the block.
    #[must_use]
    pub fn size(self) -> f64 {
        binomial(u64::from(self.below.count()), u64::from(self.k))
    }

    fn refine(self, cap: f64, out: &mut Vec<Self>) {
        let len = self.size();
        if len < 1.0 {
            return;
        }
        if self.k == 0 || len <= cap {
            out.push(self);
            return;
        }
        for e in self.below.edges() {
            let below = self.below & B::full(e);
            SubsetBlock { top: self.top | B::bit(e), below, k: self.k - 1 }.refine(cap, out);
        }
    }

    /// The block's sets, in [`Subsets`]'s order.
    pub fn sets(self) -> impl Iterator<Item = B> {
        Subsets::new(self.below, self.k).map(move |lower| lower | self.top)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wide_sets_order_as_integers_and_agree_with_u64() {
        let a = Wide::<2>::bit(70);
        let b = Wide::<2>::bit(3) | Wide::<2>::bit(63);
        assert!(a > b, "bit 70 spells a larger integer");
        for (x, y) in [(5u64, 9u64), (1 << 63, 3), (0, 1)] {
            assert_eq!(x.cmp(&y), x.to::<Wide<2>>().cmp(&y.to::<Wide<2>>()));
        }
        let full = Wide::<2>::full(70);
        assert_eq!((full.count(), full.contains(69), full.contains(70)), (70, true, false));
        assert_eq!(full.edges().last(), Some(69));
        assert_eq!((!Wide::<2>::EMPTY & Wide::<2>::full(5)).to::<u64>(), 0b11111);
        assert_eq!(u64::full(64), u64::MAX);
    }

    #[test]
    fn subsets_come_in_integer_order() {
        let mask = 0b1011_0110u64;
        for k in 0..=5 {
            let got: Vec<u64> = Subsets::new(mask, k).collect();
            let mut want: Vec<u64> = (0..=mask).filter(|s| s & !mask == 0 && s.count_ones() == k).collect();
            want.sort_unstable();
            assert_eq!(got, want, "k = {k}");
            let wide: Vec<u64> = Subsets::new(mask.to::<Wide<3>>(), k).map(Bits::to).collect();
            assert_eq!(wide, want);
        }
        assert_eq!(Subsets::new(0b11u64, 3).count(), 0);
        assert_eq!(Subsets::new(0u64, 0).collect::<Vec<_>>(), vec![0]);
        // Past 127 edges the listed walk gives the same order.
        let big = Wide::<4>::full(200);
        let pairs: Vec<Wide<4>> = Subsets::new(big, 2).take(5).collect();
        let want: Vec<Wide<4>> = [(0, 1), (0, 2), (1, 2), (0, 3), (1, 3)]
            .iter()
            .map(|&(i, j)| Wide::<4>::bit(i) | Wide::<4>::bit(j))
            .collect();
        assert_eq!(pairs, want);
        assert_eq!(Subsets::new(big, 2).count(), 200 * 199 / 2);
    }

    #[test]
    fn blocks_spell_the_subsets_in_order() {
        for mask in [0b1011_0110u64, 0, 0b1, u64::MAX >> 50] {
            for k in 0..=mask.count_ones() + 1 {
                let whole: Vec<u64> = Subsets::new(mask, k).collect();
                for cap in [1.0, 2.0, 5.0, f64::INFINITY] {
                    let blocks = SubsetBlock::split(mask, k, cap);
                    let joined: Vec<u64> = blocks.iter().flat_map(|b| b.sets()).collect();
                    assert_eq!(joined, whole, "mask {mask:#b}, k = {k}, cap {cap}");
                    for b in &blocks {
                        assert!(b.size() >= 1.0 && (b.size() <= cap || b.k == 0), "mask {mask:#b}, k = {k}: {b:?}");
                        assert_eq!(Some(b.sets().count()), format!("{}", b.size()).parse().ok());
                    }
                }
            }
        }
        let big = Wide::<4>::full(150) & !Wide::<4>::bit(7);
        let whole: Vec<Wide<4>> = Subsets::new(big, 2).collect();
        let joined: Vec<Wide<4>> = SubsetBlock::split(big, 2, 100.0).into_iter().flat_map(SubsetBlock::sets).collect();
        assert_eq!(joined, whole);
    }
}
