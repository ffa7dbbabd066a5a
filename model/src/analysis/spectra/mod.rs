//! Spectral estimation: Welch auto- and cross-spectra, the H1 transfer estimate and coherence.
//!
//! This is the modern counterpart of the IMSL subroutine `FTFREQ` that the thesis program
//! `ONEEQ.FOR` used to turn its time data into frequency-response data (see `docs/FTFREQ.md`
//! for what `FTFREQ` computed and how it differs: it was a lag-window, Blackman-Tukey
//! estimate, this module uses Welch's averaged modified periodograms). To compare with
//! `FTFREQ` output: its `PS` is a density per unit angular frequency, so `density = 2 pi PS`,
//! and its phase is `-arg(h1) / (2 pi)` modulo 1.
//!
//! # Conventions
//!
//! * A signal is sampled at `fs` (Hz); the estimates are computed on segments of
//!   [`WelchOptions::segment_len`] samples that overlap by [`WelchOptions::overlap`], each
//!   detrended ([`Detrend`]) and multiplied by a [`Window`], then transformed with the forward
//!   DFT `X[k] = sum_n x[n] exp(-2 pi i k n / L)` and averaged over segments.
//! * Frequencies are `k fs / L`, `k = 0 ..= L / 2` (see [`frequencies`]): the densities are
//!   **one-sided**, in units² / Hz: every bin except DC and (for even `L`) Nyquist is doubled,
//!   so that the integral of the density over `[0, fs / 2]` (the sum times `fs / L`, see
//!   [`Psd::total_power`]) is the mean square of the detrended segments, weighted by
//!   `w² / mean(w²)` and averaged over segments: for a stationary signal, its variance
//!   (Parseval).
//! * Density scaling: `S[k] = c_k |X[k]|² / (fs sum_n w[n]²)`, `c_k` = 1 or 2 as above.
//! * Cross spectrum: `Sxy = E[conj(X) Y]` (scaled and folded like the auto-spectra), so that
//!   for a linear system `y = h * x` with frequency response `H(f) = sum_n h[n]
//!   exp(-2 pi i f n / fs)`, `Sxy = H Sxx`; the H1 estimate `Sxy / Sxx` is then `Y / X = H`,
//!   and a delay of `y` behind `x` shows as a negative phase of H1.
//! * Coherence (magnitude-squared): `|Sxy|² / (Sxx Syy)`, in `[0, 1]`. It is 1 identically
//!   when only one segment is averaged, so use several segments.
//!
//! All inputs are validated; invalid ones return a [`SpectraError`], never a panic or NaN.
//!
//! The estimators, one per file: the tapers and detrending ([`Window`], [`Detrend`]), Welch's
//! power spectral density ([`welch_psd`]), the cross-spectra with H1 and coherence
//! ([`cross_spectra`]) and seeded band-limited test noise ([`band_limited_noise`]).

mod cross;
mod error;
mod noise;
mod welch;
mod window;

pub use cross::{cross_spectra, CrossSpectra};
pub use error::SpectraError;
pub use noise::band_limited_noise;
pub use welch::{frequencies, welch_psd, Psd, WelchOptions};
pub use window::{Detrend, Window};

/// Helpers shared by the tests of the estimators.
#[cfg(test)]
mod test_support {
    use crate::analysis::random::SplitMix64;

    /// `n` samples of seeded white Gaussian noise of standard deviation `sigma`.
    pub fn white(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
        SplitMix64::new(seed)
            .normals(n)
            .into_iter()
            .map(|v| sigma * v)
            .collect()
    }

    /// The population variance of `x`.
    pub fn variance(x: &[f64]) -> f64 {
        let m = x.iter().sum::<f64>() / x.len() as f64;
        x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_error_case() {
        use SpectraError as E;
        let x = vec![1.0; 64];
        let o = WelchOptions::new(16);
        assert_eq!(welch_psd(&[], 1.0, &o), Err(E::EmptySignal));
        assert_eq!(
            welch_psd(&x[..10], 1.0, &o),
            Err(E::SignalTooShort {
                len: 10,
                segment_len: 16
            })
        );
        for fs in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                welch_psd(&x, fs, &o),
                Err(E::InvalidSampleRate { .. })
            ));
        }
        let mut bad = x.clone();
        bad[5] = f64::NAN;
        assert_eq!(
            welch_psd(&bad, 1.0, &o),
            Err(E::NonFiniteSample {
                signal: "x",
                index: 5
            })
        );
        bad[5] = f64::NEG_INFINITY;
        assert_eq!(
            cross_spectra(&x, &bad, 1.0, &o),
            Err(E::NonFiniteSample {
                signal: "y",
                index: 5
            })
        );
        for overlap in [-0.1, 1.0, 1.5, f64::NAN] {
            assert!(matches!(
                welch_psd(&x, 1.0, &o.with_overlap(overlap)),
                Err(E::InvalidOverlap { .. })
            ));
        }
        for segment_len in [0, 1] {
            assert_eq!(
                welch_psd(&x, 1.0, &o.with_segment_len(segment_len)),
                Err(E::SegmentTooShort { segment_len })
            );
        }
        assert_eq!(
            cross_spectra(&x, &x[..63], 1.0, &o),
            Err(E::LengthMismatch { x: 64, y: 63 })
        );
        assert_eq!(cross_spectra(&x, &[], 1.0, &o), Err(E::EmptySignal));
        assert_eq!(
            cross_spectra(&x[..8], &x[..8], 1.0, &o),
            Err(E::SignalTooShort {
                len: 8,
                segment_len: 16
            })
        );
        assert_eq!(
            band_limited_noise(0, 1.0, 0.0, 0.5, 1.0, 0),
            Err(E::EmptySignal)
        );
        assert!(matches!(
            band_limited_noise(8, 0.0, 0.0, 0.5, 1.0, 0),
            Err(E::InvalidSampleRate { .. })
        ));
        for (lo, hi) in [
            (0.3, 0.2),
            (-0.1, 0.2),
            (0.1, 0.6),
            (0.1, f64::NAN),
            (0.2, 0.2),
        ] {
            assert!(matches!(
                band_limited_noise(8, 1.0, lo, hi, 1.0, 0),
                Err(E::InvalidBand { .. })
            ));
        }
        for rms in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                band_limited_noise(8, 1.0, 0.0, 0.5, rms, 0),
                Err(E::InvalidRms { .. })
            ));
        }
        // Bins at 0, 0.125, 0.25, ...: none in [0.13, 0.2].
        assert!(matches!(
            band_limited_noise(8, 1.0, 0.13, 0.2, 1.0, 0),
            Err(E::BandHasNoBins { .. })
        ));
        // Every error displays.
        assert!(E::LengthMismatch { x: 1, y: 2 }.to_string().contains("2"));
    }
}
