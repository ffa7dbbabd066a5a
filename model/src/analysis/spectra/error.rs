//! Typed errors of the spectral estimates.

use std::fmt;

use crate::analysis::readable::readable;

/// Why a spectral estimate could not be computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpectraError {
    /// A signal has no samples (or zero samples were requested).
    EmptySignal,
    /// The signal is shorter than one segment.
    SignalTooShort {
        /// Samples in the signal.
        len: usize,
        /// Samples per segment requested.
        segment_len: usize,
    },
    /// The input and output signals differ in length.
    LengthMismatch {
        /// Samples in `x`.
        x: usize,
        /// Samples in `y`.
        y: usize,
    },
    /// The sample rate is not a positive finite number.
    InvalidSampleRate {
        /// The rate given.
        fs: f64,
    },
    /// A sample is NaN or infinite.
    NonFiniteSample {
        /// Which signal: `"x"` or `"y"`.
        signal: &'static str,
        /// Index of the first offending sample.
        index: usize,
    },
    /// The overlap is not in `[0, 1)`.
    InvalidOverlap {
        /// The overlap given.
        overlap: f64,
    },
    /// A segment must have at least 2 samples.
    SegmentTooShort {
        /// Samples per segment requested.
        segment_len: usize,
    },
    /// The band is not `0 <= f_lo < f_hi <= fs / 2` (finite).
    InvalidBand {
        /// Lower edge given (Hz).
        f_lo: f64,
        /// Upper edge given (Hz).
        f_hi: f64,
    },
    /// The band is valid but contains no DFT bin of the requested record.
    BandHasNoBins {
        /// Lower edge given (Hz).
        f_lo: f64,
        /// Upper edge given (Hz).
        f_hi: f64,
        /// Bin spacing `fs / n` of the record (Hz).
        resolution: f64,
    },
    /// The requested RMS is negative or not finite.
    InvalidRms {
        /// The RMS given.
        rms: f64,
    },
}

impl fmt::Display for SpectraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SpectraError::EmptySignal => write!(f, "the signal has no samples"),
            SpectraError::SignalTooShort { len, segment_len } => write!(
                f,
                "the signal has {len} samples, fewer than one segment of {segment_len}"
            ),
            SpectraError::LengthMismatch { x, y } => write!(
                f,
                "the input has {x} samples but the output has {y}; they must be equal"
            ),
            SpectraError::InvalidSampleRate { fs } => {
                write!(
                    f,
                    "sample rate {} Hz is not a positive finite number",
                    readable(fs)
                )
            }
            SpectraError::NonFiniteSample { signal, index } => {
                write!(f, "sample {index} of {signal} is not finite")
            }
            SpectraError::InvalidOverlap { overlap } => {
                write!(f, "overlap {} is not in [0, 1)", readable(overlap))
            }
            SpectraError::SegmentTooShort { segment_len } => {
                write!(f, "segment length {segment_len} is below the minimum of 2")
            }
            SpectraError::InvalidBand { f_lo, f_hi } => write!(
                f,
                "band [{}, {}] Hz is not 0 <= f_lo < f_hi <= fs / 2",
                readable(f_lo),
                readable(f_hi)
            ),
            SpectraError::BandHasNoBins {
                f_lo,
                f_hi,
                resolution,
            } => write!(
                f,
                "band [{}, {}] Hz contains no frequency of a record with \
                 resolution {} Hz",
                readable(f_lo),
                readable(f_hi),
                readable(resolution)
            ),
            SpectraError::InvalidRms { rms } => {
                write!(
                    f,
                    "RMS {} is not a non-negative finite number",
                    readable(rms)
                )
            }
        }
    }
}

impl std::error::Error for SpectraError {}
