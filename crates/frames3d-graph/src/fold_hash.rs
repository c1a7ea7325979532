//! The hash of the frames' names: one folded multiply (the 128-bit product's halves xored, as
//! wyhash and foldhash mix) per 8 bytes, several times quicker than the standard library's
//! SipHash on short names. It does not resist crafted collisions, which frame names from a
//! robot's description need not.

use core::hash::{BuildHasherDefault, Hasher};

/// `HashMap<K, V, FoldBuild>`.
pub(crate) type FoldBuild = BuildHasherDefault<FoldHasher>;

#[derive(Default, Clone, Copy)]
pub(crate) struct FoldHasher {
    hash: u64,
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

impl FoldHasher {
    #[inline]
    fn add(&mut self, word: u64) {
        self.hash = folded_multiply(self.hash ^ word ^ SEED2, SEED);
    }
}

impl Hasher for FoldHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        // The length first, so that the zero padding of the last word cannot collide.
        self.add(bytes.len() as u64);
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut w = [0u8; 8];
            w.copy_from_slice(c);
            self.add(u64::from_le_bytes(w));
        }
        let rest = chunks.remainder();
        if !rest.is_empty() {
            let mut w = [0u8; 8];
            w[..rest.len()].copy_from_slice(rest);
            self.add(u64::from_le_bytes(w));
        }
    }

    #[inline]
    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_usize(&mut self, i: usize) {
        self.add(i as u64);
    }

    #[inline]
    fn finish(&self) -> u64 {
        self.hash
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::hash::BuildHasher;

    #[test]
    fn equal_names_hash_equal_and_neighbours_differ() {
        let b = FoldBuild::default();
        assert_eq!(b.hash_one("frame_1"), b.hash_one(String::from("frame_1")));
        let hashes: std::collections::HashSet<u64> =
            (0..100_000).map(|i| b.hash_one(format!("frame_{i}"))).collect();
        assert_eq!(hashes.len(), 100_000);
        // A name and the same with a zero byte appended differ (the length is hashed too).
        assert_ne!(b.hash_one("a"), b.hash_one("a\0"));
    }
}
