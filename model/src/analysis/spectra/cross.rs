//! Cross-spectra of an input and an output: `Sxy = E[conj(X) Y]`, the H1 transfer estimate
//! `Sxy / Sxx` and the magnitude-squared coherence `|Sxy|^2 / (Sxx Syy)`.

use rustfft::num_complex::Complex64;

use super::welch::{check_rate, check_signal, Welch};
use super::{frequencies, SpectraError, WelchOptions};

/// Auto- and cross-spectra of an input `x` and an output `y`, with the H1 transfer estimate
/// and the coherence (conventions in the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectra {
    /// Bin frequencies `k fs / L`, `k = 0 ..= L / 2` (Hz).
    pub frequency: Vec<f64>,
    /// One-sided auto-spectral density of the input (units_x² / Hz).
    pub sxx: Vec<f64>,
    /// One-sided auto-spectral density of the output (units_y² / Hz).
    pub syy: Vec<f64>,
    /// One-sided cross-spectral density `E[conj(X) Y]` (units_x units_y / Hz).
    pub sxy: Vec<Complex64>,
    /// H1 transfer estimate `Sxy / Sxx` (units_y / units_x); 0 where `Sxx` is zero (or so
    /// small that the ratio is not finite).
    pub h1: Vec<Complex64>,
    /// Magnitude-squared coherence `|Sxy|² / (Sxx Syy)`, clamped to `[0, 1]`; 0 where `Sxx` or
    /// `Syy` is zero.
    pub coherence: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
}

/// Welch estimates of the auto- and cross-spectra of an input `x` and output `y` sampled at
/// `fs` (Hz), with the H1 transfer estimate and the coherence.
///
/// Errors, checked in this order: the sample rate, the options, an empty `x` or `y`, unequal
/// lengths, signals shorter than one segment, a non-finite sample (first in `x`, then `y`).
pub fn cross_spectra(
    x: &[f64],
    y: &[f64],
    fs: f64,
    opts: &WelchOptions,
) -> Result<CrossSpectra, SpectraError> {
    check_pair(x, y, fs, opts)?;
    let mut welch = Welch::new(x.len(), fs, opts);
    let (sxx, syy, sxy) = averaged_spectra(&mut welch, x, y, opts.segment_len);
    let h1 = sxx
        .iter()
        .zip(&sxy)
        .map(|(&pxx, &pxy)| h1(pxx, pxy))
        .collect();
    let coherence = sxx
        .iter()
        .zip(&syy)
        .zip(&sxy)
        .map(|((&pxx, &pyy), &pxy)| coherence(pxx, pyy, pxy))
        .collect();
    Ok(CrossSpectra {
        frequency: frequencies(opts.segment_len, fs),
        sxx,
        syy,
        sxy,
        h1,
        coherence,
        segments: welch.segments,
    })
}

/// The checks of [`cross_spectra`], in its documented order.
fn check_pair(x: &[f64], y: &[f64], fs: f64, opts: &WelchOptions) -> Result<(), SpectraError> {
    check_rate(fs)?;
    opts.validate()?;
    if x.is_empty() || y.is_empty() {
        return Err(SpectraError::EmptySignal);
    }
    if x.len() != y.len() {
        return Err(SpectraError::LengthMismatch {
            x: x.len(),
            y: y.len(),
        });
    }
    check_signal(x, "x", opts.segment_len)?;
    check_signal(y, "y", opts.segment_len)
}

/// `Sxx`, `Syy` and `Sxy = E[conj(X) Y]` averaged over the segments and scaled to one-sided
/// densities.
fn averaged_spectra(
    welch: &mut Welch,
    x: &[f64],
    y: &[f64],
    len: usize,
) -> (Vec<f64>, Vec<f64>, Vec<Complex64>) {
    let mut bx = vec![Complex64::default(); len];
    let mut by = vec![Complex64::default(); len];
    let mut sxx = vec![0.0; welch.bins];
    let mut syy = vec![0.0; welch.bins];
    let mut sxy = vec![Complex64::default(); welch.bins];
    for s in 0..welch.segments {
        let start = s * welch.step;
        welch.transform(&x[start..][..len], &mut bx);
        welch.transform(&y[start..][..len], &mut by);
        for k in 0..welch.bins {
            sxx[k] += bx[k].norm_sqr();
            syy[k] += by[k].norm_sqr();
            sxy[k] += bx[k].conj() * by[k];
        }
    }
    for k in 0..welch.bins {
        let c = welch.bin_scale(k);
        sxx[k] *= c;
        syy[k] *= c;
        sxy[k] *= c;
    }
    (sxx, syy, sxy)
}

/// H1 `= Sxy / Sxx`; 0 where `Sxx` is zero or the ratio is not finite (no input power: the
/// transfer is not observed there).
fn h1(pxx: f64, pxy: Complex64) -> Complex64 {
    let h = pxy / pxx;
    if pxx > 0.0 && h.re.is_finite() && h.im.is_finite() {
        h
    } else {
        Complex64::default()
    }
}

/// Coherence `|Sxy|^2 / (Sxx Syy)` clamped to `[0, 1]` (rounding can push it just past 1);
/// 0 where either auto-spectrum is zero.
fn coherence(pxx: f64, pyy: f64, pxy: Complex64) -> f64 {
    let g = pxy.norm_sqr() / pxx / pyy;
    if pxx > 0.0 && pyy > 0.0 && g.is_finite() {
        g.clamp(0.0, 1.0)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::white;
    use super::*;
    use std::f64::consts::PI;

    /// y[n] = 0.5 x[n] + 0.3 x[n-1] - 0.2 x[n-2], zero initial state.
    fn fir(x: &[f64]) -> Vec<f64> {
        (0..x.len())
            .map(|n| {
                let at = |d: usize| if n >= d { x[n - d] } else { 0.0 };
                0.5 * at(0) + 0.3 * at(1) - 0.2 * at(2)
            })
            .collect()
    }

    fn fir_response(f: f64, fs: f64) -> Complex64 {
        let z = |d: f64| Complex64::from_polar(1.0, -2.0 * PI * f / fs * d);
        0.5 * z(0.0) + 0.3 * z(1.0) - 0.2 * z(2.0)
    }

    /// Largest |H| over the bins (about 0.775; H vanishes at Nyquist).
    fn fir_peak_gain(frequency: &[f64], fs: f64) -> f64 {
        frequency
            .iter()
            .map(|&f| fir_response(f, fs).norm())
            .fold(0.0, f64::max)
    }

    #[test]
    fn h1_of_fir_matches_its_frequency_response() {
        let fs = 100.0;
        let x = white(1 << 16, 1.0, 3);
        let y = fir(&x);
        let cs = cross_spectra(&x, &y, fs, &WelchOptions::new(256)).unwrap();
        let peak = fir_peak_gain(&cs.frequency, fs);
        let (mut worst_mag, mut worst_phase, mut worst_abs, mut worst_coh) =
            (0.0f64, 0.0f64, 0.0f64, 1.0f64);
        for (k, &f) in cs.frequency.iter().enumerate() {
            let h = fir_response(f, fs);
            worst_abs = worst_abs.max((cs.h1[k] - h).norm() / peak);
            if h.norm() > 0.2 * peak {
                worst_mag = worst_mag.max((cs.h1[k].norm() - h.norm()).abs() / h.norm());
                worst_phase = worst_phase.max((cs.h1[k] / h).arg().abs());
                worst_coh = worst_coh.min(cs.coherence[k]);
            }
        }
        assert!(worst_mag < 0.02, "magnitude error {worst_mag:e}");
        assert!(worst_phase < 0.02, "phase error {worst_phase:e} rad");
        assert!(
            worst_abs < 0.01,
            "complex error {worst_abs:e} of the peak gain"
        );
        assert!(worst_coh > 0.99, "coherence {worst_coh}");
        // The convention: a pure one-sample delay has H1 = exp(-i 2 pi f / fs).
        let delayed: Vec<f64> = (0..x.len())
            .map(|n| if n > 0 { x[n - 1] } else { 0.0 })
            .collect();
        let cs = cross_spectra(&x, &delayed, fs, &WelchOptions::new(256)).unwrap();
        let k = 32; // 12.5 Hz
        let expected = -2.0 * PI * cs.frequency[k] / fs;
        assert!(
            (cs.h1[k].arg() - expected).abs() < 0.01,
            "{}",
            cs.h1[k].arg()
        );
    }

    #[test]
    fn noise_on_the_output_lowers_coherence_predictably_and_leaves_h1_unbiased() {
        let fs = 100.0;
        let n = 1 << 17;
        let x = white(n, 1.0, 11);
        let opts = WelchOptions::new(256);
        // Noise through the same FIR: SNR = 1 in every bin, so coherence = 1/2 throughout.
        let w = white(n, 1.0, 12);
        let y: Vec<f64> = fir(&x).iter().zip(fir(&w)).map(|(a, b)| a + b).collect();
        let cs = cross_spectra(&x, &y, fs, &opts).unwrap();
        let peak = fir_peak_gain(&cs.frequency, fs);
        let (mut sum_coh, mut sum_ratio, mut count, mut worst_h, mut worst_coh) =
            (0.0, Complex64::default(), 0usize, 0.0f64, 0.0f64);
        for (k, &f) in cs.frequency.iter().enumerate().skip(1) {
            let h = fir_response(f, fs);
            if h.norm() > 0.2 * peak {
                sum_coh += cs.coherence[k];
                sum_ratio += cs.h1[k] / h;
                count += 1;
                worst_h = worst_h.max((cs.h1[k] / h - 1.0).norm());
                worst_coh = worst_coh.max((cs.coherence[k] - 0.5).abs());
            }
        }
        let mean_coh = sum_coh / count as f64;
        let bias = (sum_ratio / count as f64 - 1.0).norm();
        assert!((mean_coh - 0.5).abs() < 0.01, "mean coherence {mean_coh}");
        assert!(worst_coh < 0.12, "worst coherence deviation {worst_coh}");
        assert!(bias < 0.01, "mean H1 / H - 1 = {bias:e}");
        assert!(worst_h < 0.15, "worst |H1 / H - 1| = {worst_h}");
        // White noise of variance s^2 on the output: coherence |H|^2 / (|H|^2 + s^2).
        let s2: f64 = 0.25;
        let v = white(n, s2.sqrt(), 13);
        let y: Vec<f64> = fir(&x).iter().zip(&v).map(|(a, b)| a + b).collect();
        let cs = cross_spectra(&x, &y, fs, &opts).unwrap();
        let mut sum_dev = 0.0;
        for (k, &f) in cs.frequency.iter().enumerate() {
            let h2 = fir_response(f, fs).norm_sqr();
            sum_dev += (cs.coherence[k] - h2 / (h2 + s2)).abs();
        }
        let mean_dev = sum_dev / cs.frequency.len() as f64;
        assert!(mean_dev < 0.02, "mean coherence deviation {mean_dev}");
    }

    #[test]
    fn zero_input_power_gives_zero_h1_and_coherence() {
        let x = vec![0.0; 1024];
        let y = white(1024, 1.0, 5);
        let cs = cross_spectra(&x, &y, 10.0, &WelchOptions::new(128)).unwrap();
        assert!(cs.h1.iter().all(|h| *h == Complex64::default()));
        assert!(cs.coherence.iter().all(|&c| c == 0.0));
        // A constant input has only DC power, which mean removal takes away.
        let x = vec![1.0; 1024];
        let cs = cross_spectra(&x, &y, 10.0, &WelchOptions::new(128)).unwrap();
        assert!(cs
            .h1
            .iter()
            .chain(&cs.sxy)
            .all(|h| h.re.is_finite() && h.im.is_finite()));
        assert!(cs.coherence.iter().all(|c| (0.0..=1.0).contains(c)));
    }
}
