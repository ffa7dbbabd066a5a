//! Semantic equality of expressions ("are these equal?"): symbolic simplification first, then
//! seeded random evaluation.
//! Structural equality is id equality, but expressions equal only through identities the
//! canonical form does not apply are recognised here: an expression that simplifies to 0 is
//! zero; otherwise it is evaluated at a fixed set of pseudo-random points (seeded, so the
//! decision is deterministic) and called zero if it vanishes at all of them to a tolerance
//! relative to the magnitude of its terms.

use crate::eval::Env;
use crate::expr::{Id, Pool};

/// A small deterministic generator (SplitMix64), so zero tests do not depend on a seed source.
#[derive(Debug, Clone)]
pub struct SplitMix(pub u64);

impl SplitMix {
    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// Whether `id` is identically zero (simplification, then 8 seeded random points in
/// `[0.3, 1.7)` for every symbol).
pub fn identically_zero(pool: &mut Pool, id: Id) -> bool {
    let s = pool.simplify(id);
    if s == pool.zero() {
        return true;
    }
    let syms = pool.free_symbols(s);
    let terms = pool.terms(s);
    let mut rng = SplitMix(0x005E_ED0F_4EAD_u64);
    for _ in 0..8 {
        let env: Env = syms.iter().map(|&k| (k, rng.uniform(0.3, 1.7))).collect();
        let (Ok(v), Ok(parts)) = (pool.eval(s, &env), pool.eval_many(&terms, &env)) else {
            return false;
        };
        let scale: f64 = parts.iter().map(|x| x.abs()).sum::<f64>().max(1e-300);
        // NaN is not zero.
        if v.is_nan() || v.abs() > 1e-9 * scale {
            return false;
        }
    }
    true
}

/// Whether `a` and `b` are semantically equal.
pub fn equal(pool: &mut Pool, a: Id, b: Id) -> bool {
    a == b || {
        let d = pool.sub(a, b);
        identically_zero(pool, d)
    }
}
