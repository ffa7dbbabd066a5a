//! The one pseudo-random generator of the analyses: SplitMix64 with uniform and Box-Muller
//! normal deviates, deterministic for a given seed.
//!
//! Seeded synthetic data (band-limited noise, the noisy "measured" fit fixture) must be
//! reproducible bit for bit on every platform and across releases of every dependency, so the
//! generator is these few lines rather than a crate whose stream may change:
//!
//! * [`SplitMix64`] (Steele, Lea and Flood 2014, the generator Java's `SplittableRandom` and
//!   Vigna's seeding of xoshiro use): the state advances by the golden-ratio increment
//!   `s <- s + 0x9E3779B97F4A7C15` and each output is the mixed state
//!   `z = (s ^ (s >> 30)) * 0xBF58476D1CE4E5B9`, `z = (z ^ (z >> 27)) * 0x94D049BB133111EB`,
//!   `z ^ (z >> 31)` (wrapping arithmetic).
//! * [`SplitMix64::uniform`]: `k / 2^53` with `k` the top 53 bits, in `[0, 1)`;
//!   [`SplitMix64::uniform_positive`]: `(k + 1) / 2^53`, in `(0, 1]` (finite logarithm).
//! * [`box_muller`]: `(r cos t, r sin t)` with `r = sqrt(-2 ln u1)`, `t = 2 pi u2`, two
//!   independent standard normal deviates from two uniforms with `u1` in `(0, 1]`.
//!
//! Not for cryptography; the statistical quality (it passes BigCrush) is ample for noise.

use std::f64::consts::PI;

/// `2^53`, the number of distinct uniforms with 53 random bits.
const TWO_POW_53: f64 = (1u64 << 53) as f64;

/// The SplitMix64 generator (see the module documentation for the recurrence).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator whose first output is the mix of `seed + 0x9E3779B97F4A7C15`; every seed,
    /// zero included, gives a full-period stream.
    pub const fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)`: `k / 2^53`, `k` the top 53 bits of [`SplitMix64::next_u64`].
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / TWO_POW_53)
    }

    /// Uniform in `(0, 1]`: `(k + 1) / 2^53`, so that its logarithm is finite.
    pub fn uniform_positive(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 1.0) / TWO_POW_53
    }

    /// Two independent standard normal deviates: [`box_muller`]`(1 - u, v)` with `u`, `v`
    /// consecutive [`SplitMix64::uniform`]s (`1 - u` is in `(0, 1]`).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        let u1 = 1.0 - self.uniform();
        let u2 = self.uniform();
        box_muller(u1, u2)
    }

    /// `n` independent standard normal deviates, pairs of [`SplitMix64::normal_pair`] in
    /// order (the second of the last pair is dropped when `n` is odd).
    pub fn normals(&mut self, n: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(n + 1);
        while out.len() < n {
            let (a, b) = self.normal_pair();
            out.push(a);
            out.push(b);
        }
        out.truncate(n);
        out
    }
}

/// The Box-Muller transform: `(r cos t, r sin t)`, `r = sqrt(-2 ln u1)`, `t = 2 pi u2`; for
/// independent uniforms `u1` in `(0, 1]` and `u2` in `[0, 1]` two independent standard normal
/// deviates. `u1 = 0` gives infinities, so draw it with [`SplitMix64::uniform_positive`] or as
/// `1 - `[`SplitMix64::uniform`].
pub fn box_muller(u1: f64, u2: f64) -> (f64, f64) {
    let r = (-2.0 * u1.ln()).sqrt();
    let t = 2.0 * PI * u2;
    (r * t.cos(), r * t.sin())
}

/// `clean` with complex Gaussian noise of RMS magnitude `level |h|` added to every point
/// `h`: `h + level |h| (n1 + j n2) / sqrt(2)`, with `(n1, n2)` = [`box_muller`] of two
/// [`SplitMix64::uniform_positive`] draws per point, in order (the stream of the shipped fit
/// fixture). Synthetic "measured" data for a fit.
pub fn proportional_noise(
    clean: &[nalgebra::Complex<f64>],
    level: f64,
    seed: u64,
) -> Vec<nalgebra::Complex<f64>> {
    let mut rng = SplitMix64::new(seed);
    clean
        .iter()
        .map(|h| {
            let (n1, n2) = box_muller(rng.uniform_positive(), rng.uniform_positive());
            *h + nalgebra::Complex::new(n1, n2) * (level * h.norm() / std::f64::consts::SQRT_2)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_outputs_match_the_reference_stream() {
        // The reference values of SplitMix64 for seed 1234567 (as published, e.g. with the
        // Rosetta Code task "Pseudo-random numbers/Splitmix64").
        let mut g = SplitMix64::new(1234567);
        let first: Vec<u64> = (0..5).map(|_| g.next_u64()).collect();
        assert_eq!(
            first,
            [
                6457827717110365317,
                3203168211198807973,
                9817491932198370423,
                4593380528125082431,
                16408922859458223821,
            ]
        );
        // Uniforms are the top 53 bits.
        let mut g = SplitMix64::new(1234567);
        let u = g.uniform();
        assert_eq!(u, (6457827717110365317u64 >> 11) as f64 / TWO_POW_53);
        let p = g.uniform_positive();
        assert_eq!(p, ((3203168211198807973u64 >> 11) + 1) as f64 / TWO_POW_53);
    }

    #[test]
    fn uniforms_stay_in_their_intervals_and_box_muller_maps_them() {
        // r = sqrt(-2 ln e^(-1/2)) = 1, t = 2 pi / 4.
        let (a, b) = box_muller((-0.5f64).exp(), 0.25);
        assert!(a.abs() < 1e-15 && (b - 1.0).abs() < 1e-15, "{a} {b}");
        let mut g = SplitMix64::new(0);
        for _ in 0..10_000 {
            let u = g.uniform();
            assert!((0.0..1.0).contains(&u));
            let p = g.uniform_positive();
            assert!(p > 0.0 && p <= 1.0);
        }
    }

    #[test]
    fn normal_deviates_have_unit_variance_and_are_reproducible() {
        let x = SplitMix64::new(99).normals(200_001);
        assert_eq!(x.len(), 200_001);
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
        let kurt = x.iter().map(|v| (v - mean).powi(4)).sum::<f64>() / n / (var * var);
        // Standard errors: mean 1/sqrt(n) = 2.2e-3, variance sqrt(2/n) = 3.2e-3.
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.015, "variance {var}");
        assert!((kurt - 3.0).abs() < 0.05, "kurtosis {kurt}");
        assert_eq!(x, SplitMix64::new(99).normals(200_001));
        assert_ne!(x[..10], SplitMix64::new(100).normals(10)[..]);
        // normals() is normal_pair() in order.
        let mut g = SplitMix64::new(99);
        let (a, b) = g.normal_pair();
        assert_eq!((x[0], x[1]), (a, b));
    }
}
