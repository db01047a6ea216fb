//! The transposition table of the exact search (paper Sec. 4's backward
//! induction over a game whose positions repeat), kept within a memory
//! budget.
//!
//! A position is its exact state: the bits of x, both energies, the steps
//! left. Its key is those words, stored whole, so a lookup never confuses
//! two positions (a hash only picks the slots to look in). Slots are
//! probed linearly, at most [`PROBES`] from a key's home slot. The table
//! doubles while it is at most half full and the budget allows; at its
//! largest, a new position takes a free slot of its window or replaces the
//! entry with the fewest steps left there (the cheapest to find again), and
//! is dropped if every entry there has more steps left than it. Forgetting
//! a position only costs a re-search: values, and so results, never depend
//! on the budget. Everything is deterministic: the same sequence of
//! insertions gives the same table.

use crate::bits::{Bits, EdgeSet};
use crate::game::Attack;

/// What is known of a position's value v: lower <= v <= upper, and the
/// best attack found there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Bounds<B = EdgeSet> {
    pub(crate) lower: f64,
    pub(crate) upper: f64,
    pub(crate) best: Option<Attack<B>>,
}

impl<B: Bits> Bounds<B> {
    /// Nothing known.
    pub(crate) const UNKNOWN: Bounds<B> = Bounds { lower: f64::NEG_INFINITY, upper: f64::INFINITY, best: None };

    /// Takes in what another search learnt of the same position.
    pub(crate) fn merge(&mut self, other: &Bounds<B>) {
        self.lower = self.lower.max(other.lower);
        self.upper = self.upper.min(other.upper);
        if other.best.is_some() {
            self.best = other.best;
        }
    }
}

/// Slots looked at from a key's home slot.
const PROBES: usize = 16;
/// The smallest table.
const MIN_SLOTS: usize = 64;

/// A bounded table from keys of fixed length (whose last word ranks them
/// for replacement: the steps left of a position) to values `V`
/// ([`Bounds`] for the zero-sum search).
pub(crate) struct Table<V = Bounds> {
    words: usize,
    /// Per slot: the key's tag (its hash with the low bit set), 0 if empty.
    tags: Vec<u64>,
    /// Per slot: its key, `words` words.
    keys: Vec<u64>,
    bounds: Vec<V>,
    /// What an empty slot holds.
    empty: V,
    len: usize,
    /// log2 of the slot count.
    bits: u32,
    max_slots: usize,
}

/// A key's hash (not zero).
#[must_use]
pub(crate) fn hash(key: &[u64]) -> u64 {
    let mut h: u64 = 0x243f_6a88_85a3_08d3;
    for &w in key {
        h = (h ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        h ^= h >> 29;
    }
    // splitmix64's finaliser: every input bit reaches the high bits, which
    // pick the home slot.
    h ^= h >> 30;
    h = h.wrapping_mul(0xbf58_476d_1ce4_e5b9);
    h ^= h >> 27;
    h = h.wrapping_mul(0x94d0_49bb_1331_11eb);
    h ^= h >> 31;
    h | 1
}

impl<B: Bits> Table<Bounds<B>> {
    /// An empty table of [`Bounds`] for keys of `words` words that never
    /// takes more than `max_bytes` (but at least its smallest size).
    pub(crate) fn new(words: usize, max_bytes: u64) -> Self {
        Self::with_empty(words, max_bytes, Bounds::UNKNOWN)
    }
}

impl<V: Copy> Table<V> {
    /// Bytes one slot takes for keys of `words` words.
    pub(crate) fn slot_bytes(words: usize) -> usize {
        8 + 8 * words + std::mem::size_of::<V>()
    }

    /// An empty table for keys of `words` words whose empty slots hold
    /// `empty`, never taking more than `max_bytes` (but at least its
    /// smallest size).
    pub(crate) fn with_empty(words: usize, max_bytes: u64, empty: V) -> Self {
        let fit = usize::try_from(max_bytes).unwrap_or(usize::MAX) / Self::slot_bytes(words);
        let max_slots = if fit < MIN_SLOTS { MIN_SLOTS } else { 1 << fit.ilog2() };
        let mut table =
            Table { words, tags: Vec::new(), keys: Vec::new(), bounds: Vec::new(), empty, len: 0, bits: 0, max_slots };
        table.allocate(MIN_SLOTS.min(max_slots));
        table
    }

    fn allocate(&mut self, slots: usize) {
        self.tags = vec![0; slots];
        self.keys = vec![0; slots * self.words];
        self.bounds = vec![self.empty; slots];
        self.bits = slots.ilog2();
        self.len = 0;
    }

    fn slots(&self) -> usize {
        self.tags.len()
    }

    fn home(&self, tag: u64) -> usize {
        usize::try_from(tag >> (64 - self.bits)).unwrap_or(0)
    }

    fn key_at(&self, slot: usize) -> &[u64] {
        &self.keys[slot * self.words..(slot + 1) * self.words]
    }

    /// Positions stored.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// Bytes the table holds now.
    #[cfg(test)]
    pub(crate) fn bytes(&self) -> usize {
        self.slots() * Self::slot_bytes(self.words)
    }

    /// The slot holding `key`, or where the search for it stopped: `Err`
    /// with the first empty slot of its window, if any.
    fn find(&self, key: &[u64], tag: u64) -> Result<usize, Option<usize>> {
        let mask = self.slots() - 1;
        let home = self.home(tag);
        for probe in 0..PROBES.min(self.slots()) {
            let slot = (home + probe) & mask;
            let t = self.tags[slot];
            if t == 0 {
                return Err(Some(slot));
            }
            if t == tag && self.key_at(slot) == key {
                return Ok(slot);
            }
        }
        Err(None)
    }

    /// What is stored for `key` (hash `tag`).
    pub(crate) fn get(&self, key: &[u64], tag: u64) -> Option<&V> {
        self.find(key, tag).ok().map(|slot| &self.bounds[slot])
    }

    /// The entry of `key`, made from `init` if absent; `None` when the
    /// table is at its largest and keeps deeper positions in the key's
    /// window.
    pub(crate) fn entry(&mut self, key: &[u64], tag: u64, init: impl FnOnce() -> V) -> Option<&mut V> {
        debug_assert_eq!(key.len(), self.words);
        loop {
            match self.find(key, tag) {
                Ok(slot) => return Some(&mut self.bounds[slot]),
                Err(free) => {
                    let can_grow = self.slots() < self.max_slots;
                    if can_grow && (free.is_none() || 2 * (self.len + 1) > self.slots()) {
                        self.grow();
                        continue;
                    }
                    let slot = match free {
                        Some(slot) => {
                            self.len += 1;
                            slot
                        }
                        None => self.victim(key, tag)?,
                    };
                    self.tags[slot] = tag;
                    self.keys[slot * self.words..(slot + 1) * self.words].copy_from_slice(key);
                    self.bounds[slot] = init();
                    return Some(&mut self.bounds[slot]);
                }
            }
        }
    }

    /// In a full window: the slot with the fewest steps left, if it has no
    /// more than `key`.
    fn victim(&self, key: &[u64], tag: u64) -> Option<usize> {
        let depth = key[self.words - 1];
        let mask = self.slots() - 1;
        let home = self.home(tag);
        (0..PROBES.min(self.slots()))
            .map(|probe| (home + probe) & mask)
            .min_by_key(|&slot| self.key_at(slot)[self.words - 1])
            .filter(|&slot| self.key_at(slot)[self.words - 1] <= depth)
    }

    fn grow(&mut self) {
        let old_tags = std::mem::take(&mut self.tags);
        let old_keys = std::mem::take(&mut self.keys);
        let old_bounds = std::mem::take(&mut self.bounds);
        self.allocate(old_tags.len() * 2);
        for (slot, &tag) in old_tags.iter().enumerate() {
            if tag != 0 {
                let key = &old_keys[slot * self.words..(slot + 1) * self.words];
                let b = old_bounds[slot];
                if let Some(entry) = self.entry(key, tag, || b) {
                    *entry = b;
                }
            }
        }
    }

    /// Every stored position, in slot order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (&[u64], u64, &V)> {
        self.tags
            .iter()
            .enumerate()
            .filter(|(_, tag)| **tag != 0)
            .map(|(slot, &tag)| (self.key_at(slot), tag, &self.bounds[slot]))
    }
}

/// A bounded map from edge sets to values, emptied in O(1): each entry is
/// stamped with the generation it was written in, and [`EdgeMap::clear`]
/// starts a new generation. The search's caches of stage payoffs (per
/// position, cleared at every last-step position) and of agent-group
/// indices (per search) use it. When it is at its largest and half full it
/// is emptied, which only costs recomputation.
pub(crate) struct EdgeMap<K, V> {
    keys: Vec<EdgeSetKey<K>>,
    values: Vec<V>,
    generation: u32,
    len: usize,
    max_slots: usize,
    empty: V,
}

/// A slot's key and the generation that wrote it (0: never written).
#[derive(Clone, Copy, Default)]
struct EdgeSetKey<K> {
    set: K,
    generation: u32,
}

impl<K: Bits, V: Copy> EdgeMap<K, V> {
    /// An empty map that never holds more than `max_entries` entries (but
    /// at least its smallest size); `empty` fills unused slots.
    pub(crate) fn new(max_entries: usize, empty: V) -> Self {
        let max_slots = (2 * max_entries.max(MIN_SLOTS / 2)).next_power_of_two().max(MIN_SLOTS);
        EdgeMap {
            keys: vec![EdgeSetKey::default(); MIN_SLOTS],
            values: vec![empty; MIN_SLOTS],
            generation: 1,
            len: 0,
            max_slots,
            empty,
        }
    }

    fn home(&self, set: K) -> usize {
        // Fibonacci hashing: the high bits of the product pick the slot.
        let bits = self.keys.len().trailing_zeros();
        usize::try_from(set.fold().wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - bits)).unwrap_or(0)
    }

    /// Forgets every entry.
    pub(crate) fn clear(&mut self) {
        self.len = 0;
        if self.generation == u32::MAX {
            self.keys.fill(EdgeSetKey::default());
            self.generation = 1;
        } else {
            self.generation += 1;
        }
    }

    /// The value stored for `set`.
    #[inline]
    pub(crate) fn get(&self, set: K) -> Option<V> {
        let mask = self.keys.len() - 1;
        let mut slot = self.home(set);
        loop {
            let k = self.keys[slot];
            if k.generation != self.generation {
                return None;
            }
            if k.set == set {
                return Some(self.values[slot]);
            }
            slot = (slot + 1) & mask;
        }
    }

    /// Stores `value` for `set` (not already stored).
    pub(crate) fn insert(&mut self, set: K, value: V) {
        if 2 * (self.len + 1) > self.keys.len() {
            if self.keys.len() < self.max_slots {
                self.grow();
            } else {
                self.clear();
            }
        }
        let mask = self.keys.len() - 1;
        let mut slot = self.home(set);
        while self.keys[slot].generation == self.generation {
            slot = (slot + 1) & mask;
        }
        self.keys[slot] = EdgeSetKey { set, generation: self.generation };
        self.values[slot] = value;
        self.len += 1;
    }

    fn grow(&mut self) {
        let keys = std::mem::take(&mut self.keys);
        let values = std::mem::take(&mut self.values);
        let generation = self.generation;
        self.keys = vec![EdgeSetKey::default(); keys.len() * 2];
        self.values = vec![self.empty; keys.len() * 2];
        self.generation = 1;
        self.len = 0;
        for (k, v) in keys.iter().zip(values) {
            if k.generation == generation {
                self.insert(k.set, v);
            }
        }
    }

    /// Entries stored.
    #[cfg(test)]
    pub(crate) fn len(&self) -> usize {
        self.len
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bound(v: f64) -> Bounds {
        Bounds { lower: v, upper: v, best: None }
    }

    #[test]
    fn stores_and_finds_whole_keys() {
        let mut t = Table::new(3, 1 << 20);
        for i in 0..1000u64 {
            let key = [i, i * 7, i % 5];
            let b = bound(f64::from(u32::try_from(i).unwrap()));
            *t.entry(&key, hash(&key), || Bounds::UNKNOWN).unwrap() = b;
        }
        assert_eq!(t.len(), 1000);
        for i in 0..1000u64 {
            let key = [i, i * 7, i % 5];
            assert_eq!(
                t.get(&key, hash(&key)).unwrap().lower.to_bits(),
                f64::from(u32::try_from(i).unwrap()).to_bits()
            );
        }
        let absent = [5, 0, 0];
        assert!(t.get(&absent, hash(&absent)).is_none());
        // A key that collides in tag but differs is not confused.
        assert!(t.get(&absent, hash(&[5, 35, 0])).is_none());
    }

    #[test]
    fn stays_within_its_budget_and_keeps_deep_positions() {
        let budget = 64 * 1024;
        let mut t = Table::new(2, budget);
        for i in 0..100_000u64 {
            let key = [i, i % 4];
            if let Some(e) = t.entry(&key, hash(&key), || Bounds::UNKNOWN) {
                *e = bound(1.0);
            }
            assert!(t.bytes() <= usize::try_from(budget).unwrap());
        }
        let deep = (0..100_000u64).filter(|i| i % 4 == 3).filter(|&i| t.get(&[i, 3], hash(&[i, 3])).is_some()).count();
        let shallow =
            (0..100_000u64).filter(|i| i % 4 == 0).filter(|&i| t.get(&[i, 0], hash(&[i, 0])).is_some()).count();
        assert!(deep > 2 * shallow, "deep {deep} shallow {shallow}");
        assert!(t.len() <= t.slots());
    }

    #[test]
    fn edge_maps_forget_on_clear_and_stay_bounded() {
        let mut m: EdgeMap<u64, f64> = EdgeMap::new(100, 0.0);
        for set in 0..80u64 {
            m.insert(set * 7, f64::from(u32::try_from(set).unwrap()));
        }
        assert_eq!(m.get(7 * 5).map(f64::to_bits), Some(5f64.to_bits()));
        assert_eq!(m.get(3), None);
        m.clear();
        assert_eq!((m.get(7 * 5), m.len()), (None, 0));
        for set in 0..10_000u64 {
            m.insert(set, 1.0);
            assert!(m.len() <= 128 && m.keys.len() <= 256);
        }
    }

    #[test]
    fn the_same_insertions_give_the_same_table() {
        let fill = || {
            let mut t: Table<Bounds<u64>> = Table::new(2, 16 * 1024);
            for i in 0..5000u64 {
                let key = [i * 31 % 977, i % 3];
                if let Some(e) = t.entry(&key, hash(&key), || Bounds::UNKNOWN) {
                    e.lower = f64::from(u32::try_from(i).unwrap());
                }
            }
            t.iter().map(|(k, tag, b)| (k.to_vec(), tag, b.lower.to_bits())).collect::<Vec<_>>()
        };
        assert_eq!(fill(), fill());
    }
}
