//! Frame names to frame indices: an open-addressing table (linear probing, deletion by
//! shifting back) whose 32-byte slots hold the name's hash, the index and, for names of up to
//! 16 bytes, the name itself — so that finding a frame in a large graph reads one cache line,
//! where a map of `String`s reads its control bytes, its bucket and the key's heap block.

use crate::prefetch::prefetch;

/// The longest name kept in its slot; longer ones are compared with the frame's own name.
const INLINE: usize = 16;

/// 32 bytes on a 32-byte boundary: a slot never straddles two cache lines.
#[derive(Clone, Copy)]
#[repr(align(32))]
struct Slot {
    /// 0 for an empty slot (a name's hash never is: its top bit is set).
    hash: u64,
    id: u32,
    len: u32,
    inline: [u8; INLINE],
}

const EMPTY: Slot = Slot { hash: 0, id: 0, len: 0, inline: [0; INLINE] };

/// Names to indices. The names themselves live with the frames (`names[id]`); the table is
/// told them again where it needs them.
#[derive(Default)]
pub(crate) struct NameTable {
    slots: Vec<Slot>,
    len: usize,
}

/// Odd constants with well-spread bits (wyhash's).
const SEED: u64 = 0xa076_1d64_78bd_642f;
const SEED2: u64 = 0xe703_7ed1_a0b4_28db;

/// The 128-bit product of `a` and `b`, its halves xored.
#[inline]
fn folded_multiply(a: u64, b: u64) -> u64 {
    let p = u128::from(a) * u128::from(b);
    (p as u64) ^ ((p >> 64) as u64)
}

/// The name's hash, its top bit set: the length, then one folded multiply (as wyhash and
/// foldhash mix) per 8 bytes, the last 8 read where they end (overlapping the word before)
/// and shorter names as two overlapping halves or three bytes — reads of a fixed size, with no
/// copy of a variable length before them to stall on; together they still cover every byte,
/// so names of one length differ in what is mixed. Several times quicker than SipHash on
/// short names; it does not resist crafted collisions, which frame names need not.
fn hash(name: &str) -> u64 {
    let add = |h: u64, word: u64| folded_multiply(h ^ word ^ SEED2, SEED);
    let b = name.as_bytes();
    let n = b.len();
    let word = |i: usize| {
        let mut w = [0u8; 8];
        w.copy_from_slice(&b[i..i + 8]);
        u64::from_le_bytes(w)
    };
    let half = |i: usize| {
        let mut w = [0u8; 4];
        w.copy_from_slice(&b[i..i + 4]);
        u64::from(u32::from_le_bytes(w))
    };
    let mut h = add(0, n as u64);
    if n >= 8 {
        let mut i = 0;
        while i + 8 < n {
            h = add(h, word(i));
            i += 8;
        }
        h = add(h, word(n - 8));
    } else if n >= 4 {
        h = add(h, half(0) << 32 | half(n - 4));
    } else if n > 0 {
        h = add(h, u64::from(b[0]) << 16 | u64::from(b[n / 2]) << 8 | u64::from(b[n - 1]));
    }
    h | (1 << 63)
}

impl Slot {
    fn new(name: &str, hash: u64, id: u32) -> Self {
        let mut inline = [0; INLINE];
        if name.len() <= INLINE {
            inline[..name.len()].copy_from_slice(name.as_bytes());
        }
        // Names longer than u32::MAX bytes do not fit in memory beside 4 × 10⁹ others.
        Self { hash, id, len: u32::try_from(name.len()).unwrap_or(u32::MAX), inline }
    }

    /// True if this slot holds `name` (`names` gives the names too long to be inline).
    #[inline]
    fn holds(&self, name: &str, hash: u64, names: &[String]) -> bool {
        self.hash == hash
            && self.len as usize == name.len()
            && if name.len() <= INLINE {
                &self.inline[..name.len()] == name.as_bytes()
            } else {
                names[self.id as usize] == name
            }
    }
}

impl NameTable {
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    fn mask(&self) -> usize {
        self.slots.len() - 1
    }

    /// The index of `name`, if it is there.
    #[inline]
    pub(crate) fn get(&self, name: &str, names: &[String]) -> Option<u32> {
        if self.slots.is_empty() {
            return None;
        }
        self.probe(name, hash(name), names)
    }

    /// The indices of two names, their first slots asked for together: in a large graph each
    /// is a cache miss, and two at once take little more than the time of one.
    #[inline]
    pub(crate) fn get_pair(&self, a: &str, b: &str, names: &[String]) -> (Option<u32>, Option<u32>) {
        if self.slots.is_empty() {
            return (None, None);
        }
        let (ha, hb) = (hash(a), hash(b));
        prefetch(&self.slots[ha as usize & self.mask()]);
        prefetch(&self.slots[hb as usize & self.mask()]);
        (self.probe(a, ha, names), self.probe(b, hb, names))
    }

    /// Finds `name`, whose hash is `h`, from its home slot; the table is not empty.
    #[inline]
    fn probe(&self, name: &str, h: u64, names: &[String]) -> Option<u32> {
        let mut i = h as usize & self.mask();
        loop {
            let s = &self.slots[i];
            if s.hash == 0 {
                return None;
            }
            if s.holds(name, h, names) {
                return Some(s.id);
            }
            i = (i + 1) & self.mask();
        }
    }

    /// Adds `name → id`; `name` must not be there.
    pub(crate) fn insert(&mut self, name: &str, id: u32) {
        // At most three quarters full, so that probes stay short.
        if (self.len + 1) * 4 > self.slots.len() * 3 {
            self.grow();
        }
        self.place(Slot::new(name, hash(name), id));
        self.len += 1;
    }

    fn place(&mut self, slot: Slot) {
        let mut i = slot.hash as usize & self.mask();
        while self.slots[i].hash != 0 {
            i = (i + 1) & self.mask();
        }
        self.slots[i] = slot;
    }

    fn grow(&mut self) {
        let size = (self.slots.len() * 2).max(16);
        let old = core::mem::replace(&mut self.slots, vec![EMPTY; size]);
        for s in old.into_iter().filter(|s| s.hash != 0) {
            self.place(s);
        }
    }

    /// Removes `name`, if it is there, shifting back the slots after it that probed past it.
    pub(crate) fn remove(&mut self, name: &str, names: &[String]) {
        if self.slots.is_empty() {
            return;
        }
        let h = hash(name);
        let mask = self.mask();
        let mut i = h as usize & mask;
        loop {
            let s = &self.slots[i];
            if s.hash == 0 {
                return;
            }
            if s.holds(name, h, names) {
                break;
            }
            i = (i + 1) & mask;
        }
        // Backward-shift deletion: the hole at i takes the next slot whose home is not in
        // (i, j], until an empty slot ends the run.
        let mut hole = i;
        let mut j = (i + 1) & mask;
        while self.slots[j].hash != 0 {
            let home = self.slots[j].hash as usize & mask;
            // Is home cyclically in (hole, j]? Then the slot must stay.
            let stays = if hole <= j { hole < home && home <= j } else { hole < home || home <= j };
            if !stays {
                self.slots[hole] = self.slots[j];
                hole = j;
            }
            j = (j + 1) & mask;
        }
        self.slots[hole] = EMPTY;
        self.len -= 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::HashMap;

    proptest! {
        /// Against a `HashMap` on random inserts, removals and lookups, names short and long,
        /// in a small alphabet so that removals and probes collide often.
        #[test]
        fn behaves_as_a_map(ops in prop::collection::vec((0u8..3, 0usize..64, 0usize..40), 1..400)) {
            let mut table = NameTable::default();
            let mut names: Vec<String> = Vec::new();
            let mut model: HashMap<String, u32> = HashMap::new();
            for (op, k, len) in ops {
                let name: String = format!("{k}-").repeat(1 + len / 4);
                match op {
                    0 if !model.contains_key(&name) => {
                        let id = names.len() as u32;
                        names.push(name.clone());
                        table.insert(&name, id);
                        model.insert(name, id);
                    }
                    1 => {
                        table.remove(&name, &names);
                        model.remove(&name);
                    }
                    _ => prop_assert_eq!(table.get(&name, &names), model.get(&name).copied()),
                }
                prop_assert_eq!(table.len(), model.len());
            }
            for (name, id) in &model {
                prop_assert_eq!(table.get(name, &names), Some(*id));
            }
            // Pairs: every known name beside every name ever used, known or removed.
            for (name, id) in &model {
                for other in &names {
                    let expected = (Some(*id), model.get(other).copied());
                    prop_assert_eq!(table.get_pair(name, other, &names), expected);
                    prop_assert_eq!(table.get_pair(other, name, &names), (expected.1, expected.0));
                }
            }
        }
    }

    #[test]
    fn hashes_of_neighbouring_names_differ() {
        let hashes: std::collections::HashSet<u64> =
            (0..100_000).map(|i| hash(&format!("frame_{i}"))).collect();
        assert_eq!(hashes.len(), 100_000);
        // Every length up to 40, every name of it differing from one base in one byte.
        for n in 0..40 {
            let base = vec![b'a'; n];
            let mut seen = std::collections::HashSet::new();
            assert!(seen.insert(hash(std::str::from_utf8(&base).unwrap())));
            for i in 0..n {
                for c in [b'b', b'z', b'0'] {
                    let mut v = base.clone();
                    v[i] = c;
                    assert!(seen.insert(hash(std::str::from_utf8(&v).unwrap())), "{n} {i}");
                }
            }
        }
        // Names alike but for their length cannot collide by their bytes: the length is hashed
        // first.
        assert_ne!(hash("a"), hash("a\0"));
        assert_ne!(hash(""), hash("\0"));
    }

    #[test]
    fn many_names() {
        let names: Vec<String> = (0..100_000).map(|i| format!("frame_{i}")).collect();
        let mut t = NameTable::default();
        for (i, n) in names.iter().enumerate() {
            t.insert(n, i as u32);
        }
        assert!(names.iter().enumerate().all(|(i, n)| t.get(n, &names) == Some(i as u32)));
        assert_eq!(t.get("frame_100000", &names), None);
        for n in names.iter().step_by(2) {
            t.remove(n, &names);
        }
        assert_eq!(t.len(), 50_000);
        assert!(names.iter().enumerate().all(|(i, n)| t.get(n, &names) == (i % 2 == 1).then_some(i as u32)));
    }
}
