//! The tapers applied to each segment and the trends removed before it.

use std::f64::consts::PI;

/// The taper applied to each segment before its transform.
///
/// The tapers are the periodic ("DFT-even") forms used for spectral analysis:
/// `w[n] = a - (1 - a) cos(2 pi n / L)`, `n = 0 .. L`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Window {
    /// No taper: `w[n] = 1` (lowest variance, highest leakage).
    Rectangular,
    /// Hann (raised cosine): `w[n] = 0.5 - 0.5 cos(2 pi n / L)`.
    #[default]
    Hann,
    /// Hamming: `w[n] = 0.54 - 0.46 cos(2 pi n / L)` (note: FTFREQ's "Hamming" was a lag
    /// window on the autocovariances, not this data taper).
    Hamming,
}

impl Window {
    /// The `len` window coefficients.
    pub fn coefficients(self, len: usize) -> Vec<f64> {
        let raised = |a: f64| -> Vec<f64> {
            (0..len)
                .map(|n| a - (1.0 - a) * (2.0 * PI * n as f64 / len as f64).cos())
                .collect()
        };
        match self {
            Window::Rectangular => vec![1.0; len],
            Window::Hann => raised(0.5),
            Window::Hamming => raised(0.54),
        }
    }
}

/// What is removed from each segment before it is windowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Detrend {
    /// Nothing.
    None,
    /// The segment's mean.
    #[default]
    Mean,
    /// The segment's least-squares straight line.
    Linear,
}
