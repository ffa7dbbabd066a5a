//! IMSL `FTFREQ` (November 1984 revision), the spectral step of ONEEQ.FOR, emulated as
//! `docs/FTFREQ.md` describes it from the routine's source: a Blackman-Tukey (lag-window)
//! estimate of one record, with
//!
//! * the mean removed (no prewhitening, no detrending: ONEEQ sets `IND(5) = IND(6) = 0`);
//! * autocovariances `C_0 = (1/N) sum x_t^2` and `C_k = (1/(N-k)) sum x_t x_{t+k}`, k = 1..M;
//! * `FREQ(i+1) = i / (2 M Delta)`, i = 0..M;
//! * the raw spectrum `PS_i = (2 Delta/pi) [C_0/2 + sum_{k=1}^{M-1} C_k cos(w_i k) + C_M/2 cos(pi i)]`,
//!   `w_i = pi i / M`, smoothed across frequency with 0.23/0.54/0.23 (0.54/0.46 at the two end
//!   lines), which is the Tukey-Hamming lag window `0.54 + 0.46 cos(pi k / M)`; non-positive
//!   values set to 0 (`IER = 67`);
//! * cross-covariances `c(tau) = (1/(N-|tau|)) sum_t x_t y_{t+tau}`, tau = -M..M, the cospectrum
//!   `(Delta/pi) [c(0) + sum_{k=1}^{M-1} (c(k)+c(-k)) cos(w_i k) + (c(M)+c(-M))/2 cos(pi i)]` and the
//!   quadrature spectrum `(Delta/pi) sum_{k=1}^{M-1} (c(k)-c(-k)) sin(w_i k)`, smoothed the same way;
//! * amplitude `sqrt(co^2 + quad^2)`, phase `atan2(quad, co) / (2 pi)` in [0, 1);
//! * `XFER` = amplitude / PS_x and amplitude / PS_y (infinite where a PS is 0);
//! * `COHER` = amplitude^2 / (PS_x PS_y), set to 1 where it exceeds 1 (`IER = 68`) or a PS is 0.
//!
//! `PS` is a one-sided density per unit angular frequency (its trapezoidal integral over
//! `w` from 0 to pi/Delta is the variance), as in the routine.
//!
//! Checked against the routine's source (the November 1984 revision, `docs/FTFREQ.md`): the
//! same covariance divisors and indexing, `PI = 3.141593` as in its DATA statement, the phase as
//! its `ATAN` with the quadrant fix (0.25 or 0.75 where the cospectrum is 0), and `IER = 67`
//! taking precedence over 68. It computes in double precision where the routine mixes single
//! and double, so the numbers agree to single precision, not bit for bit.

use std::fmt;

/// `PI = 3.141593`, the routine's DATA statement.
// The routine's rounded pi, reproduced on purpose.
#[allow(clippy::approx_constant)]
pub const FTFREQ_PI: f64 = 3.141593;
const PI: f64 = FTFREQ_PI;

/// Why FTFREQ would stop (its terminal errors 129 and 130) or the data are unusable.
#[derive(Debug, Clone, PartialEq)]
pub enum FtfreqError {
    /// `IER = 129`: N <= 3, M not in (2, N), or the two series differ in length.
    Index(String),
    /// `IER = 130`: the sampling interval is not positive.
    Interval(f64),
    /// A sample is NaN or infinite.
    NotFinite,
}

impl fmt::Display for FtfreqError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FtfreqError::Index(s) => write!(f, "FTFREQ IER = 129: {s}"),
            FtfreqError::Interval(d) => {
                write!(f, "FTFREQ IER = 130: sampling interval {d} is not positive")
            }
            FtfreqError::NotFinite => write!(f, "FTFREQ: a sample is NaN or infinite"),
        }
    }
}

impl std::error::Error for FtfreqError {}

/// What FTFREQ returns for a base series x and a cross series y (`IND(3) = 1`), every array
/// with its M+1 frequency lines.
#[derive(Debug, Clone, PartialEq)]
pub struct Ftfreq {
    /// `FREQ`, cycles per unit time.
    pub freq: Vec<f64>,
    /// `PS(1..M+1)`: the smoothed power spectrum of x.
    pub ps_x: Vec<f64>,
    /// `PS(M+2..2M+2)`: that of y.
    pub ps_y: Vec<f64>,
    /// `XSPECT(1..M+1)`: the cospectrum.
    pub cospectrum: Vec<f64>,
    /// `XSPECT(M+2..2M+2)`: the quadrature spectrum.
    pub quadrature: Vec<f64>,
    /// `AMPHAS(1..M+1)`: the cross amplitude.
    pub amplitude: Vec<f64>,
    /// `AMPHAS(M+2..2M+2)`: the phase, fractions of a circle in [0, 1).
    pub phase: Vec<f64>,
    /// `XFER(1..M+1)`: the gain from x to y.
    pub xfer_xy: Vec<f64>,
    /// `XFER(M+2..2M+2)`: the gain from y to x.
    pub xfer_yx: Vec<f64>,
    /// `COHER`: the squared coherence.
    pub coher: Vec<f64>,
    /// `IER`: 0, or the warnings 67 (a PS was not positive) and 68 (a coherence above 1 was
    /// clamped); 67 when both occur, as in the routine.
    pub ier: u32,
}

impl Ftfreq {
    /// `XSPECT` as the routine lays it out: cospectrum in 1..M+1, quadrature in M+2..2M+2
    /// (index 0 here is the routine's 1).
    pub fn xspect(&self) -> Vec<f64> {
        [self.cospectrum.clone(), self.quadrature.clone()].concat()
    }

    /// `AMPHAS` as the routine lays it out: amplitude, then phase.
    pub fn amphas(&self) -> Vec<f64> {
        [self.amplitude.clone(), self.phase.clone()].concat()
    }
}

/// The 0.23/0.54/0.23 smoothing across the M+1 lines (0.54/0.46 at the ends).
fn hamming(raw: &[f64]) -> Vec<f64> {
    let m = raw.len() - 1;
    (0..=m)
        .map(|i| match i {
            0 => 0.54 * raw[0] + 0.46 * raw[1],
            _ if i == m => 0.54 * raw[m] + 0.46 * raw[m - 1],
            _ => 0.23 * raw[i - 1] + 0.54 * raw[i] + 0.23 * raw[i + 1],
        })
        .collect()
}

/// Cross-covariance at lag `tau` (y taken `tau` samples after x), divisor N - |tau|.
fn covariance(x: &[f64], y: &[f64], tau: isize) -> f64 {
    let n = x.len();
    let k = tau.unsigned_abs();
    let s: f64 = if tau >= 0 {
        (0..n - k).map(|t| x[t] * y[t + k]).sum()
    } else {
        (k..n).map(|t| x[t] * y[t - k]).sum()
    };
    s / (n - k) as f64
}

/// FTFREQ on base series `x` and cross series `y` with `m` lags and sampling interval `delta`.
pub fn ftfreq(x: &[f64], y: &[f64], m: usize, delta: f64) -> Result<Ftfreq, FtfreqError> {
    let n = x.len();
    if n <= 3 || y.len() != n || m <= 2 || m >= n {
        return Err(FtfreqError::Index(format!(
            "N = {n} (> 3), M = {m} (2 < M < N), y has {} samples",
            y.len()
        )));
    }
    if delta.is_nan() || delta <= 0.0 {
        return Err(FtfreqError::Interval(delta));
    }
    if !x.iter().chain(y).all(|v| v.is_finite()) {
        return Err(FtfreqError::NotFinite);
    }
    let demean = |v: &[f64]| {
        let mean = v.iter().sum::<f64>() / n as f64;
        v.iter().map(|a| a - mean).collect::<Vec<f64>>()
    };
    let (x, y) = (demean(x), demean(y));
    let mut ier = 0;
    let lines: Vec<f64> = (0..=m).map(|i| PI * i as f64 / m as f64).collect();
    let c0 = |v: &[f64]| v.iter().map(|a| a * a).sum::<f64>() / n as f64;
    let spectrum = |v: &[f64], ier: &mut u32| -> Vec<f64> {
        let c: Vec<f64> = (0..=m)
            .map(|k| {
                if k == 0 {
                    c0(v)
                } else {
                    covariance(v, v, k as isize)
                }
            })
            .collect();
        let raw: Vec<f64> = lines
            .iter()
            .enumerate()
            .map(|(i, w)| {
                let mid: f64 = (1..m).map(|k| c[k] * (w * k as f64).cos()).sum();
                2.0 * delta / PI * (c[0] / 2.0 + mid + c[m] / 2.0 * (PI * i as f64).cos())
            })
            .collect();
        hamming(&raw)
            .into_iter()
            .map(|p| {
                if p > 0.0 {
                    p
                } else {
                    *ier = 67;
                    0.0
                }
            })
            .collect()
    };
    let ps_x = spectrum(&x, &mut ier);
    let ps_y = spectrum(&y, &mut ier);
    let cross: Vec<(f64, f64)> = (0..=m)
        .map(|k| {
            let k = k as isize;
            (covariance(&x, &y, k), covariance(&x, &y, -k))
        })
        .collect();
    let co_raw: Vec<f64> = lines
        .iter()
        .enumerate()
        .map(|(i, w)| {
            let mid: f64 = (1..m)
                .map(|k| (cross[k].0 + cross[k].1) * (w * k as f64).cos())
                .sum();
            let end = (cross[m].0 + cross[m].1) / 2.0 * (PI * i as f64).cos();
            delta / PI * (cross[0].0 + mid + end)
        })
        .collect();
    let quad_raw: Vec<f64> = lines
        .iter()
        .map(|w| {
            delta / PI
                * (1..m)
                    .map(|k| (cross[k].0 - cross[k].1) * (w * k as f64).sin())
                    .sum::<f64>()
        })
        .collect();
    let cospectrum = hamming(&co_raw);
    let quadrature = hamming(&quad_raw);
    let amplitude: Vec<f64> = cospectrum
        .iter()
        .zip(&quadrature)
        .map(|(c, q)| c.hypot(*q))
        .collect();
    // The routine: ATAN(quad/co), plus PI where co < 0, over 2 PI, plus 1 where negative;
    // 0.25 or 0.75 where co = 0.
    let phase: Vec<f64> = cospectrum
        .iter()
        .zip(&quadrature)
        .map(|(c, q)| {
            if *c == 0.0 {
                return if *q >= 0.0 { 0.25 } else { 0.75 };
            }
            let mut p = (q / c).atan();
            if *c < 0.0 {
                p += PI;
            }
            p /= 2.0 * PI;
            if p < 0.0 {
                p + 1.0
            } else {
                p
            }
        })
        .collect();
    let gain = |a: f64, p: f64| if p > 0.0 { a / p } else { f64::INFINITY };
    let xfer_xy = amplitude
        .iter()
        .zip(&ps_x)
        .map(|(a, p)| gain(*a, *p))
        .collect();
    let xfer_yx = amplitude
        .iter()
        .zip(&ps_y)
        .map(|(a, p)| gain(*a, *p))
        .collect();
    let coher = (0..=m)
        .map(|i| {
            let (px, py) = (ps_x[i], ps_y[i]);
            if px <= 0.0 || py <= 0.0 {
                // COHER = machine infinity, then set to 1 (IER 68 unless 67).
                if ier != 67 {
                    ier = 68;
                }
                return 1.0;
            }
            let c = amplitude[i] * amplitude[i] / (px * py);
            if c > 1.0 {
                if ier != 67 {
                    ier = 68;
                }
                1.0
            } else {
                c
            }
        })
        .collect();
    Ok(Ftfreq {
        freq: (0..=m)
            .map(|i| i as f64 / (2.0 * m as f64 * delta))
            .collect(),
        ps_x,
        ps_y,
        cospectrum,
        quadrature,
        amplitude,
        phase,
        xfer_xy,
        xfer_yx,
        coher,
        ier,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI as TRUE_PI;

    /// A deterministic, broadband test series (a linear congruential sequence).
    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect()
    }

    #[test]
    fn smoothing_is_the_tukey_hamming_lag_window_and_ps_integrates_to_the_variance() {
        let (n, m, delta) = (100, 50, 0.02);
        let x = noise(n, 7);
        let f = ftfreq(&x, &x, m, delta).unwrap();
        // The lag-window form, computed independently: PS_i = (2 delta / pi) sum over k of
        // w_k C_k cos(w_i k) with half weight at k = 0 and k = M and w_k = 0.54 + 0.46 cos(pi k/M).
        let mean = x.iter().sum::<f64>() / n as f64;
        let d: Vec<f64> = x.iter().map(|v| v - mean).collect();
        let c = |k: usize| -> f64 {
            let s: f64 = (0..n - k).map(|t| d[t] * d[t + k]).sum();
            s / if k == 0 { n } else { n - k } as f64
        };
        // With the true pi the two forms are identical; the routine's rounded pi (3.141593)
        // moves them apart by about 1e-6 of the largest line.
        let largest = f.ps_x.iter().copied().fold(0.0, f64::max);
        for i in 0..=m {
            let w = TRUE_PI * i as f64 / m as f64;
            let lag = |k: usize| (0.54 + 0.46 * (TRUE_PI * k as f64 / m as f64).cos()) * c(k);
            let sum: f64 = lag(0) / 2.0
                + (1..m).map(|k| lag(k) * (w * k as f64).cos()).sum::<f64>()
                + lag(m) / 2.0 * (w * m as f64).cos();
            let expected = (2.0 * delta / TRUE_PI * sum).max(0.0);
            assert!((f.ps_x[i] - expected).abs() < 1e-5 * largest, "line {i}");
        }
        // Trapezoidal integral over w = 0..pi/delta equals the variance (divisor N), up to the
        // routine's rounded pi.
        let dw = PI / (m as f64 * delta);
        let integral: f64 = (0..=m)
            .map(|i| if i == 0 || i == m { 0.5 } else { 1.0 } * f.ps_x[i] * dw)
            .sum();
        assert_eq!(f.ier, 0, "no line of this record is clipped at 0");
        assert!(
            (integral - c(0)).abs() < 1e-4 * c(0),
            "{integral} vs {}",
            c(0)
        );
        assert_eq!(f.freq.len(), m + 1);
        assert!((f.freq[m] - 25.0).abs() < 1e-12 && (f.freq[1] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn gain_phase_and_coherence_of_a_scaled_and_a_delayed_copy() {
        let (n, m, delta) = (200, 40, 0.01);
        let x = noise(n, 3);
        let y: Vec<f64> = x.iter().map(|v| 2.0 * v).collect();
        let f = ftfreq(&x, &y, m, delta).unwrap();
        for i in 0..=m {
            if f.ps_x[i] > 0.0 {
                assert!(
                    (f.xfer_xy[i] - 2.0).abs() < 1e-9,
                    "line {i}: {}",
                    f.xfer_xy[i]
                );
                assert!((f.coher[i] - 1.0).abs() < 1e-9);
                assert!(f.phase[i] < 1e-9 || f.phase[i] > 1.0 - 1e-9);
            }
        }
        // y lags x by one sample: FTFREQ's phase is + w D / (2 pi) (docs/FTFREQ.md, phase sign).
        let y: Vec<f64> = (0..n)
            .map(|t| if t == 0 { 0.0 } else { x[t - 1] })
            .collect();
        let f = ftfreq(&x, &y, m, delta).unwrap();
        for i in 1..m / 2 {
            let expected = i as f64 / (2.0 * m as f64);
            assert!(
                (f.phase[i] - expected).abs() < 0.03,
                "line {i}: {} vs {expected}",
                f.phase[i]
            );
        }
        // Two independent series: the coherence is below 1 (the smoothing is what makes it so).
        let z = noise(n, 11);
        let f = ftfreq(&x, &z, m, delta).unwrap();
        let mean: f64 = f.coher.iter().sum::<f64>() / f.coher.len() as f64;
        assert!(mean < 0.9, "mean coherence {mean}");
    }

    #[test]
    fn a_zero_spectrum_is_warning_67_with_infinite_gain_and_unit_coherence() {
        // A constant series has no variance once its mean is removed: PS = 0, IER = 67 (which
        // takes precedence over 68), XFER infinite, COHER 1, and the phase of a zero cospectrum
        // 0.25 (the routine's branch for XSPECT(I) = 0).
        let x = vec![3.0; 20];
        let y = noise(20, 5);
        let f = ftfreq(&x, &y, 5, 0.1).unwrap();
        assert_eq!(f.ier, 67);
        assert!(f.ps_x.iter().all(|p| *p == 0.0));
        assert!(f.xfer_xy.iter().all(|g| g.is_infinite()));
        assert!(f.coher.iter().all(|c| *c == 1.0));
        assert!(f.phase.iter().all(|p| *p == 0.25));
    }

    #[test]
    fn invalid_arguments_are_typed_errors() {
        let x = noise(10, 1);
        assert!(matches!(ftfreq(&x, &x, 2, 0.1), Err(FtfreqError::Index(_))));
        assert!(matches!(
            ftfreq(&x, &x, 10, 0.1),
            Err(FtfreqError::Index(_))
        ));
        assert!(matches!(
            ftfreq(&x[..3], &x[..3], 2, 0.1),
            Err(FtfreqError::Index(_))
        ));
        assert!(matches!(
            ftfreq(&x, &x[..9], 4, 0.1),
            Err(FtfreqError::Index(_))
        ));
        assert!(matches!(
            ftfreq(&x, &x, 4, 0.0),
            Err(FtfreqError::Interval(_))
        ));
        let mut bad = x.clone();
        bad[2] = f64::NAN;
        assert_eq!(ftfreq(&bad, &x, 4, 0.1), Err(FtfreqError::NotFinite));
    }
}
