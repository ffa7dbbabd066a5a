//! Welch's averaged modified periodograms: the segmentation, the shared per-segment transform
//! and the one-sided power spectral density `S[k] = c_k |X[k]|^2 / (fs sum_n w[n]^2)`.

use rustfft::num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

use super::{Detrend, SpectraError, Window};

/// Parameters of Welch's method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WelchOptions {
    /// Samples per segment `L` (at least 2, at most the signal length); the frequency
    /// resolution is `fs / L`.
    pub segment_len: usize,
    /// Fraction of a segment shared with the next one, in `[0, 1)`; the segments start every
    /// `L - floor(overlap L)` samples.
    pub overlap: f64,
    /// Taper of each segment.
    pub window: Window,
    /// Trend removed from each segment.
    pub detrend: Detrend,
}

impl Default for WelchOptions {
    /// 256-sample segments, 50% overlap, Hann window, mean removal.
    fn default() -> Self {
        WelchOptions {
            segment_len: 256,
            overlap: 0.5,
            window: Window::Hann,
            detrend: Detrend::Mean,
        }
    }
}

impl WelchOptions {
    /// The defaults with segments of `segment_len` samples.
    pub fn new(segment_len: usize) -> Self {
        WelchOptions {
            segment_len,
            ..Self::default()
        }
    }

    /// The same options with segments of `segment_len` samples.
    pub fn with_segment_len(self, segment_len: usize) -> Self {
        WelchOptions {
            segment_len,
            ..self
        }
    }

    /// The same options with overlap fraction `overlap`.
    pub fn with_overlap(self, overlap: f64) -> Self {
        WelchOptions { overlap, ..self }
    }

    /// The same options with window `window`.
    pub fn with_window(self, window: Window) -> Self {
        WelchOptions { window, ..self }
    }

    /// The same options with detrending `detrend`.
    pub fn with_detrend(self, detrend: Detrend) -> Self {
        WelchOptions { detrend, ..self }
    }

    /// Samples between the starts of consecutive segments: `L - floor(overlap L)`, at least 1.
    pub fn step(&self) -> usize {
        // A NaN or negative product casts to 0 shared samples.
        let shared = (self.overlap * self.segment_len as f64).floor() as usize;
        let shared = shared.min(self.segment_len.saturating_sub(1));
        (self.segment_len - shared).max(1)
    }

    /// Checks the segment length and the overlap (not the signal).
    pub fn validate(&self) -> Result<(), SpectraError> {
        if self.segment_len < 2 {
            return Err(SpectraError::SegmentTooShort {
                segment_len: self.segment_len,
            });
        }
        if !(self.overlap.is_finite() && (0.0..1.0).contains(&self.overlap)) {
            return Err(SpectraError::InvalidOverlap {
                overlap: self.overlap,
            });
        }
        Ok(())
    }
}

/// A one-sided power spectral density estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct Psd {
    /// Bin frequencies `k fs / L`, `k = 0 ..= L / 2` (Hz).
    pub frequency: Vec<f64>,
    /// One-sided density at each frequency (units² / Hz).
    pub density: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
}

impl Psd {
    /// Bin spacing `fs / L` (Hz); 0 if there are fewer than two bins (never for an estimate
    /// returned by [`welch_psd`]).
    pub fn resolution(&self) -> f64 {
        match self.frequency.as_slice() {
            [f0, f1, ..] => f1 - f0,
            _ => 0.0,
        }
    }

    /// Integral of the density over all bins (sum times the resolution): the window-weighted
    /// mean square of the detrended segments, for a stationary signal its variance.
    pub fn total_power(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.resolution()
    }

    /// Integral of the density over the bins with frequency in `[f_lo, f_hi]`.
    pub fn band_power(&self, f_lo: f64, f_hi: f64) -> f64 {
        self.frequency
            .iter()
            .zip(&self.density)
            .filter(|(f, _)| (f_lo..=f_hi).contains(*f))
            .map(|(_, s)| s)
            .sum::<f64>()
            * self.resolution()
    }

    /// Frequency and density of the largest bin (the first if several are equal); `None` if
    /// there are no bins.
    pub fn peak(&self) -> Option<(f64, f64)> {
        self.frequency
            .iter()
            .zip(&self.density)
            .fold(None, |best: Option<(f64, f64)>, (&f, &s)| match best {
                Some((_, b)) if b >= s => best,
                _ => Some((f, s)),
            })
    }
}

/// The frequencies `k fs / L`, `k = 0 ..= L / 2`, of the one-sided spectra of `L`-sample
/// segments sampled at `fs` (Hz).
pub fn frequencies(segment_len: usize, fs: f64) -> Vec<f64> {
    (0..=segment_len / 2)
        .map(|k| k as f64 * fs / segment_len as f64)
        .collect()
}

/// Welch estimate of the one-sided power spectral density of `x` sampled at `fs` (Hz).
///
/// Errors, checked in this order: the sample rate, the options, an empty signal, a signal
/// shorter than one segment, a non-finite sample.
pub fn welch_psd(x: &[f64], fs: f64, opts: &WelchOptions) -> Result<Psd, SpectraError> {
    check_rate(fs)?;
    opts.validate()?;
    check_signal(x, "x", opts.segment_len)?;
    let mut welch = Welch::new(x.len(), fs, opts);
    let mut buf = vec![Complex64::default(); opts.segment_len];
    let mut acc = vec![0.0; welch.bins];
    for s in 0..welch.segments {
        welch.transform(&x[s * welch.step..][..opts.segment_len], &mut buf);
        for (a, b) in acc.iter_mut().zip(&buf) {
            *a += b.norm_sqr();
        }
    }
    let density = acc
        .iter()
        .enumerate()
        .map(|(k, a)| a * welch.bin_scale(k))
        .collect();
    Ok(Psd {
        frequency: frequencies(opts.segment_len, fs),
        density,
        segments: welch.segments,
    })
}

pub(super) fn check_rate(fs: f64) -> Result<(), SpectraError> {
    if fs.is_finite() && fs > 0.0 {
        Ok(())
    } else {
        Err(SpectraError::InvalidSampleRate { fs })
    }
}

pub(super) fn check_signal(
    x: &[f64],
    signal: &'static str,
    segment_len: usize,
) -> Result<(), SpectraError> {
    if x.is_empty() {
        return Err(SpectraError::EmptySignal);
    }
    if x.len() < segment_len {
        return Err(SpectraError::SignalTooShort {
            len: x.len(),
            segment_len,
        });
    }
    match x.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(SpectraError::NonFiniteSample { signal, index }),
        None => Ok(()),
    }
}

/// Shared state of one Welch estimate: the FFT planned once, the window, its scaling and the
/// segmentation.
pub(super) struct Welch {
    fft: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex64>,
    window: Vec<f64>,
    detrend: Detrend,
    /// `1 / (fs sum w², segments)`.
    scale: f64,
    pub(super) step: usize,
    pub(super) segments: usize,
    pub(super) bins: usize,
    len: usize,
}

impl Welch {
    /// For a validated signal of `n >= L` samples and validated options.
    pub(super) fn new(n: usize, fs: f64, opts: &WelchOptions) -> Self {
        let len = opts.segment_len;
        let fft = FftPlanner::<f64>::new().plan_fft_forward(len);
        let scratch = vec![Complex64::default(); fft.get_inplace_scratch_len()];
        let window = opts.window.coefficients(len);
        let step = opts.step();
        let segments = (n - len) / step + 1;
        let power: f64 = window.iter().map(|w| w * w).sum();
        Welch {
            fft,
            scratch,
            window,
            detrend: opts.detrend,
            scale: 1.0 / (fs * power * segments as f64),
            step,
            segments,
            bins: len / 2 + 1,
            len,
        }
    }

    /// Density factor of one-sided bin `k`: the scale, doubled except at DC and Nyquist.
    pub(super) fn bin_scale(&self, k: usize) -> f64 {
        if k == 0 || 2 * k == self.len {
            self.scale
        } else {
            2.0 * self.scale
        }
    }

    /// Detrends, windows and transforms one segment into `out` (same length).
    pub(super) fn transform(&mut self, seg: &[f64], out: &mut [Complex64]) {
        let len = seg.len() as f64;
        let (offset, slope) = match self.detrend {
            Detrend::None => (0.0, 0.0),
            Detrend::Mean => (seg.iter().sum::<f64>() / len, 0.0),
            Detrend::Linear => {
                let mid = (len - 1.0) / 2.0;
                let mean = seg.iter().sum::<f64>() / len;
                let (num, den) = seg
                    .iter()
                    .enumerate()
                    .fold((0.0, 0.0), |(num, den), (i, v)| {
                        let t = i as f64 - mid;
                        (num + t * (v - mean), den + t * t)
                    });
                // den > 0 for len >= 2; the offset is the fitted value at i = 0.
                let slope = num / den;
                (mean - slope * mid, slope)
            }
        };
        for (i, ((o, v), w)) in out.iter_mut().zip(seg).zip(&self.window).enumerate() {
            *o = Complex64::new((v - offset - slope * i as f64) * w, 0.0);
        }
        self.fft.process_with_scratch(out, &mut self.scratch);
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::{variance, white};
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn frequencies_span_dc_to_nyquist() {
        assert_eq!(frequencies(8, 16.0), vec![0.0, 2.0, 4.0, 6.0, 8.0]);
        assert_eq!(frequencies(7, 14.0), vec![0.0, 2.0, 4.0, 6.0]);
    }

    #[test]
    fn segmentation_counts_overlapping_segments() {
        let x = vec![0.0; 1000];
        let psd = welch_psd(&x, 1.0, &WelchOptions::new(100)).unwrap();
        assert_eq!(psd.segments, 19); // starts 0, 50, ..., 900
        let psd = welch_psd(&x, 1.0, &WelchOptions::new(100).with_overlap(0.0)).unwrap();
        assert_eq!(psd.segments, 10);
        let psd = welch_psd(&x, 1.0, &WelchOptions::new(1000)).unwrap();
        assert_eq!(psd.segments, 1);
        assert_eq!(WelchOptions::new(255).step(), 128); // floor(0.5 * 255) = 127 shared
        assert_eq!(WelchOptions::new(0).step(), 1); // invalid, but no panic
        let empty = Psd {
            frequency: vec![],
            density: vec![],
            segments: 0,
        };
        assert_eq!((empty.resolution(), empty.peak()), (0.0, None));
    }

    #[test]
    fn periodogram_obeys_parseval_exactly_even_and_odd() {
        // One rectangular, undetrended segment: the one-sided density integrates to the
        // mean square exactly, for even L (Nyquist bin not doubled) and odd L (no Nyquist).
        for len in [64usize, 63] {
            let x = white(len, 1.5, 7);
            let opts = WelchOptions::new(len)
                .with_window(Window::Rectangular)
                .with_detrend(Detrend::None);
            let psd = welch_psd(&x, 10.0, &opts).unwrap();
            let mean_square = x.iter().map(|v| v * v).sum::<f64>() / len as f64;
            let rel = (psd.total_power() - mean_square).abs() / mean_square;
            assert!(rel < 1e-12, "L = {len}: relative error {rel:e}");
            assert_eq!(psd.density.len(), len / 2 + 1);
        }
    }

    #[test]
    fn sine_power_and_peak() {
        // A = 2 at a bin-centred 100 Hz (fs = 1024, L = 1024, df = 1 Hz): the power A^2/2 = 2
        // lies in the Hann main lobe around the peak.
        let (fs, len, amp, f0) = (1024.0, 1024usize, 2.0, 100.0);
        let x: Vec<f64> = (0..8 * len)
            .map(|n| amp * (2.0 * PI * f0 * n as f64 / fs + 0.7).sin())
            .collect();
        for window in [Window::Hann, Window::Hamming, Window::Rectangular] {
            let psd = welch_psd(&x, fs, &WelchOptions::new(len).with_window(window)).unwrap();
            let (f_peak, _) = psd.peak().unwrap();
            assert_eq!(f_peak, f0, "{window:?}");
            let power = psd.band_power(f0 - 4.0, f0 + 4.0);
            let rel = (power - amp * amp / 2.0).abs() / (amp * amp / 2.0);
            assert!(
                rel < 0.01,
                "{window:?}: power {power}, relative error {rel:e}"
            );
            // Nothing of the sine outside the peak.
            let total = psd.total_power();
            assert!((total - power).abs() < 1e-9 * total, "{window:?}");
        }
    }

    #[test]
    fn white_noise_level_and_parseval() {
        // Variance s^2 = 4 at fs = 200 Hz: one-sided level s^2 / (fs / 2) = 0.04 / Hz.
        let (fs, sigma) = (200.0, 2.0);
        let x = white(1 << 17, sigma, 42);
        let psd = welch_psd(&x, fs, &WelchOptions::new(256)).unwrap();
        let interior = &psd.density[1..psd.density.len() - 1];
        let level = interior.iter().sum::<f64>() / interior.len() as f64;
        let expected = sigma * sigma / (fs / 2.0);
        let rel = (level - expected).abs() / expected;
        // Measured 1.07e-2: this record's sample variance is itself 0.9% below s^2.
        assert!(
            rel < 0.03,
            "mean level {level}, expected {expected}, rel {rel:e}"
        );
        // Against the record's own variance the level is unbiased (measured -1.7e-3: mean
        // removal takes 1/6 of bin 1).
        let var = variance(&x);
        let rel = (level / (var / (fs / 2.0)) - 1.0).abs();
        assert!(rel < 5e-3, "level / sample level - 1 = {rel:e}");
        // Parseval: the integral of the density is the variance (measured 4.2e-3).
        let rel = (psd.total_power() - var).abs() / var;
        assert!(rel < 0.01, "integral {}, variance {var}", psd.total_power());
    }

    #[test]
    fn linear_detrend_removes_a_ramp() {
        let x: Vec<f64> = (0..4096).map(|n| 3.0 + 0.01 * n as f64).collect();
        let lin = WelchOptions::new(512).with_detrend(Detrend::Linear);
        let psd = welch_psd(&x, 1.0, &lin).unwrap();
        assert!(psd.total_power() < 1e-20, "{}", psd.total_power());
        let mean = WelchOptions::new(512).with_detrend(Detrend::Mean);
        let psd = welch_psd(&x, 1.0, &mean).unwrap();
        assert!(psd.total_power() > 0.1, "{}", psd.total_power());
    }
}
