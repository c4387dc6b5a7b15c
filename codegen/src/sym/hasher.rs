//! The hasher of the graph's hash-consing map: FxHash's word step (as in
//! `rustc-hash` 2: add the word, multiply by an odd constant) and a
//! folding finish that brings the well-mixed high bits down to the bucket
//! index, written out here rather than depended on. Hashing is most of what
//! [`super::Graph::intern`] costs, and Cargo builds a build script's
//! dependencies unoptimised by default: there the standard SipHash-1-3, a
//! few dozen non-inlined calls per node, was about a tenth of the whole
//! generation. This one is a multiply per word. Its values are the same on
//! every run (no random seed); the map is only looked up, never iterated,
//! so the generated code does not depend on the hasher either way.

use std::hash::{BuildHasherDefault, Hasher};

/// Builds [`FxHasher`]s.
pub type FxBuild = BuildHasherDefault<FxHasher>;

/// The multiplier of `rustc-hash` 2 (odd; spreads every input bit upwards).
const K: u64 = 0xf135_7aea_2e62_a9c5;

/// A word-at-a-time multiplicative hasher (not for untrusted keys: the
/// graph's nodes are its own).
#[derive(Clone, Copy, Debug, Default)]
pub struct FxHasher {
    hash: u64,
}

impl FxHasher {
    #[inline]
    fn add(&mut self, word: u64) {
        self.hash = self.hash.wrapping_add(word).wrapping_mul(K);
    }
}

impl Hasher for FxHasher {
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
        // A product's bit i depends only on the input's bits 0..=i, so the
        // low bits, which pick the bucket, would not see a constant's
        // exponent: fold the high half down, multiply, fold again.
        let h = self.hash ^ (self.hash >> 32);
        let h = h.wrapping_mul(K);
        h ^ (h >> 32)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Id, Node};
    use super::FxBuild;
    use std::collections::HashSet;
    use std::hash::BuildHasher;

    #[test]
    fn is_deterministic_and_spreads_nodes_over_buckets() {
        let build = FxBuild::default();
        let node = Node::Add(Id(3), Id(7));
        assert_eq!(build.hash_one(node), FxBuild::default().hash_one(node));
        assert_ne!(build.hash_one(node), build.hash_one(Node::Add(Id(7), Id(3))));
        assert_ne!(build.hash_one(node), build.hash_one(Node::Sub(Id(3), Id(7))));
        // The low 12 bits (a 4096-bucket table's index) of 4096 binary
        // nodes over small ids, and of constants that differ only in their
        // exponent or high mantissa bits (1, 2, 0.5, …), mostly differ.
        let nodes: Vec<Node> = (0..64).flat_map(|a| (0..64).map(move |b| Node::Mul(Id(a), Id(b)))).collect();
        let buckets: HashSet<u64> = nodes.iter().map(|n| build.hash_one(n) & 0xfff).collect();
        assert!(buckets.len() > 2500, "{} of 4096 buckets", buckets.len());
        let constants: Vec<Node> = (-40..40).map(|e| Node::Const(2f64.powi(e).to_bits())).collect();
        let buckets: HashSet<u64> = constants.iter().map(|n| build.hash_one(n) & 0xfff).collect();
        assert!(buckets.len() > 70, "{} of 80 constants' buckets", buckets.len());
    }
}
