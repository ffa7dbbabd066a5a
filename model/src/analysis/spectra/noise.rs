//! Seeded band-limited Gaussian test noise: white noise from [`crate::analysis::random`] with
//! the DFT bins outside the band zeroed.

use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;

use super::welch::check_rate;
use super::SpectraError;
use crate::analysis::random::SplitMix64;

/// `n` samples of band-limited Gaussian noise at `fs` (Hz): seeded white Gaussian noise
/// ([`SplitMix64::normals`], deterministic for a given `seed`) whose DFT bins with frequency
/// outside `[f_lo, f_hi]` (Hz, edges included) are zeroed, then scaled to the RMS `rms`
/// exactly (the RMS about zero: with `f_lo > 0` the mean is zero up to rounding).
///
/// The record is periodic with period `n` (the mask is applied to its `n`-point DFT), so it
/// can also be repeated seamlessly. Use `f_lo = 0`, `f_hi = fs / 2` for white noise.
///
/// Errors: `n = 0`, an invalid sample rate, a band that is not `0 <= f_lo < f_hi <= fs / 2`,
/// a negative or non-finite `rms`, a band holding no bin of spacing `fs / n` above 0 Hz (the
/// 0 Hz bin alone is a constant offset, not noise).
pub fn band_limited_noise(
    n: usize,
    fs: f64,
    f_lo: f64,
    f_hi: f64,
    rms: f64,
    seed: u64,
) -> Result<Vec<f64>, SpectraError> {
    if n == 0 {
        return Err(SpectraError::EmptySignal);
    }
    check_rate(fs)?;
    if !(f_lo.is_finite() && f_hi.is_finite() && 0.0 <= f_lo && f_lo < f_hi && f_hi <= fs / 2.0) {
        return Err(SpectraError::InvalidBand { f_lo, f_hi });
    }
    if !(rms.is_finite() && rms >= 0.0) {
        return Err(SpectraError::InvalidRms { rms });
    }
    let resolution = fs / n as f64;
    let in_band = |k: usize| (f_lo..=f_hi).contains(&(k.min(n - k) as f64 * resolution));
    // The 0 Hz bin alone would be a constant, not noise: the band must hold another bin.
    if !(1..n).any(in_band) {
        return Err(SpectraError::BandHasNoBins {
            f_lo,
            f_hi,
            resolution,
        });
    }
    let mut buf: Vec<Complex64> = SplitMix64::new(seed)
        .normals(n)
        .into_iter()
        .map(|v| Complex64::new(v, 0.0))
        .collect();
    let mut planner = FftPlanner::<f64>::new();
    planner.plan_fft_forward(n).process(&mut buf);
    for (k, b) in buf.iter_mut().enumerate() {
        if !in_band(k) {
            *b = Complex64::default();
        }
    }
    planner.plan_fft_inverse(n).process(&mut buf);
    let mut out: Vec<f64> = buf.iter().map(|b| b.re).collect();
    let now = (out.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    if now > 0.0 {
        let g = rms / now;
        out.iter_mut().for_each(|v| *v *= g);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::{welch_psd, Detrend, WelchOptions};
    use super::*;

    #[test]
    fn a_band_holding_only_the_0_hz_bin_is_refused() {
        let e = band_limited_noise(1000, 200.0, 0.0, 1e-300, 0.1, 1).unwrap_err();
        assert!(matches!(e, SpectraError::BandHasNoBins { .. }), "{e:?}");
        assert!(band_limited_noise(1000, 200.0, 0.0, 0.2, 0.1, 1).is_ok());
    }

    #[test]
    fn band_limited_noise_rms_band_and_determinism() {
        let (n, fs, lo, hi, rms) = (1 << 16, 1000.0, 50.0, 150.0, 0.7);
        let x = band_limited_noise(n, fs, lo, hi, rms, 2024).unwrap();
        assert_eq!(x.len(), n);
        let got = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
        assert!((got - rms).abs() < 1e-12 * rms, "rms {got}");
        let psd = welch_psd(&x, fs, &WelchOptions::new(512).with_detrend(Detrend::None)).unwrap();
        let df = psd.resolution();
        let in_band: Vec<f64> = psd
            .frequency
            .iter()
            .zip(&psd.density)
            .filter(|(f, _)| (lo + 2.0 * df..=hi - 2.0 * df).contains(*f))
            .map(|(_, s)| *s)
            .collect();
        let level = in_band.iter().sum::<f64>() / in_band.len() as f64;
        // The in-band level is rms^2 / (hi - lo).
        assert!(
            (level / (rms * rms / (hi - lo)) - 1.0).abs() < 0.05,
            "level {level}"
        );
        let out_max = psd
            .frequency
            .iter()
            .zip(&psd.density)
            .filter(|(f, _)| **f < lo - 8.0 * df || **f > hi + 8.0 * df)
            .map(|(_, s)| *s)
            .fold(0.0, f64::max);
        assert!(
            out_max < 1e-5 * level,
            "out of band {out_max:e} vs {level:e}"
        );
        assert_eq!(x, band_limited_noise(n, fs, lo, hi, rms, 2024).unwrap());
        assert_ne!(x, band_limited_noise(n, fs, lo, hi, rms, 2025).unwrap());
    }
}
