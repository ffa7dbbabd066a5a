//! The hasher of the pool's intern table and memo tables: the multiply-rotate hash of rustc's
//! `FxHasher` (one multiplication per word), instead of std's SipHash-1-3, which took about a
//! fifth of the derivation time of the large benchmark systems. The keys are the pool's own
//! nodes and ids, built at compile time from the model's source, so SipHash's resistance to
//! chosen-key collisions buys nothing here. Hash order never reaches a result: these maps are
//! only looked up, never iterated (a test compares the generated text of two processes).

use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// Multiply-rotate hasher (rustc's `FxHasher`).
#[derive(Debug, Default, Clone, Copy)]
pub(crate) struct FastHasher {
    hash: u64,
}

const SEED: u64 = 0x51_7c_c1_b7_27_22_0a_95;

impl FastHasher {
    #[inline]
    fn add(&mut self, word: u64) {
        self.hash = (self.hash.rotate_left(5) ^ word).wrapping_mul(SEED);
    }
}

impl Hasher for FastHasher {
    #[inline]
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut word = [0u8; 8];
            word[..chunk.len()].copy_from_slice(chunk);
            self.add(u64::from_le_bytes(word));
        }
    }

    #[inline]
    fn write_u8(&mut self, i: u8) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_u16(&mut self, i: u16) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_u32(&mut self, i: u32) {
        self.add(u64::from(i));
    }

    #[inline]
    fn write_u64(&mut self, i: u64) {
        self.add(i);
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

/// A `HashMap` with [`FastHasher`].
pub(crate) type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FastHasher>>;

/// A `HashSet` with [`FastHasher`].
pub(crate) type FastSet<K> = HashSet<K, BuildHasherDefault<FastHasher>>;

#[cfg(test)]
mod tests {
    use super::*;
    use std::hash::{BuildHasher, Hash};

    fn hash<T: Hash>(t: &T) -> u64 {
        BuildHasherDefault::<FastHasher>::default().hash_one(t)
    }

    #[test]
    fn equal_keys_hash_equal_and_distinct_keys_spread() {
        assert_eq!(hash(&(3u32, "theta")), hash(&(3u32, "theta")));
        let hashes: FastSet<u64> = (0u32..10_000).map(|i| hash(&i)).collect();
        assert_eq!(hashes.len(), 10_000);
        let top: FastSet<u64> = (0u32..10_000).map(|i| hash(&i) >> 57).collect();
        assert!(
            top.len() > 100,
            "the top 7 bits (hashbrown's tags) vary: {}",
            top.len()
        );
    }
}
