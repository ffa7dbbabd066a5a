//! A sampled base acceleration record, integrated exactly to velocity and position, and its
//! CSV form (`time, acceleration` with a header, read by [`crate::analysis::csv`]).

use super::excitation::finite;
use super::ChannelError;
use crate::analysis::csv::{read_numeric_csv, Columns};

/// A sampled base acceleration record (from a measurement file, or band-limited noise).
///
/// The acceleration is linearly interpolated between samples; velocity and position are the
/// exact integrals of that piecewise-linear acceleration, starting from rest at the origin at
/// the first sample time. At the samples the velocity is therefore the cumulative trapezoidal
/// integral of the record, and the position the exact integral of the resulting piecewise
/// quadratic velocity (`x[i+1] = x[i] + h v[i] + h^2 (2 a[i] + a[i+1]) / 6`), so position,
/// velocity and acceleration are mutually consistent derivatives at every time.
///
/// Outside the record's time span the acceleration is held at zero: before the first sample
/// the base is at rest at the origin; after the last it keeps the final velocity (and so moves
/// on uniformly from the final position). A record whose acceleration does not integrate to
/// zero velocity therefore leaves the base drifting; only position and velocity outputs see
/// that, because for translational base motion the equations of motion (those of the thesis's
/// models) depend on the base acceleration only.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    time: Vec<f64>,
    acceleration: Vec<f64>,
    velocity: Vec<f64>,
    position: Vec<f64>,
}

impl Record {
    /// Reads a record from CSV text in the format of [`crate::analysis::csv`]: a header line
    /// naming the two columns, time (s) and base acceleration (m/s²), e.g.
    /// `time_s,acceleration_m_s2`, then one row per sample; blank lines and `#` comments are
    /// skipped. Every malformed line is reported with its number ([`ChannelError::Csv`]); the
    /// samples are then checked as by [`Record::new`].
    pub fn from_csv(text: &str) -> Result<Self, ChannelError> {
        let columns = Columns::described(&["time", "acceleration"]);
        let table = read_numeric_csv(text, &columns).map_err(ChannelError::Csv)?;
        let mut columns = table.columns.into_iter();
        let time = columns.next().unwrap_or_default();
        let acceleration = columns.next().unwrap_or_default();
        Record::new(time, acceleration)
    }

    /// A record from its sample times (finite, strictly increasing) and accelerations
    /// (finite, same length, at least two samples).
    pub fn new(time: Vec<f64>, acceleration: Vec<f64>) -> Result<Self, ChannelError> {
        if time.len() != acceleration.len() {
            return Err(ChannelError::LengthMismatch {
                time: time.len(),
                acceleration: acceleration.len(),
            });
        }
        if time.len() < 2 {
            return Err(ChannelError::TooFewSamples(time.len()));
        }
        for (i, (&t, &a)) in time.iter().zip(&acceleration).enumerate() {
            finite("record time", t)?;
            finite("record acceleration", a)?;
            if i > 0 && t <= time[i - 1] {
                return Err(ChannelError::UnsortedTime { index: i });
            }
        }
        let n = time.len();
        let mut velocity = Vec::with_capacity(n);
        let mut position = Vec::with_capacity(n);
        let (mut v, mut x) = (0.0, 0.0);
        velocity.push(v);
        position.push(x);
        for i in 0..n - 1 {
            let h = time[i + 1] - time[i];
            let (a0, a1) = (acceleration[i], acceleration[i + 1]);
            x += h * v + h * h * (2.0 * a0 + a1) / 6.0;
            v += h * (a0 + a1) / 2.0;
            velocity.push(v);
            position.push(x);
        }
        Ok(Record {
            time,
            acceleration,
            velocity,
            position,
        })
    }

    /// A uniformly sampled record: sample `i` at `t0 + i * dt`.
    pub fn uniform(t0: f64, dt: f64, acceleration: Vec<f64>) -> Result<Self, ChannelError> {
        finite("record start time", t0)?;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ChannelError::InvalidSampleInterval(dt));
        }
        let time = (0..acceleration.len())
            .map(|i| t0 + i as f64 * dt)
            .collect();
        Record::new(time, acceleration)
    }

    /// Sample times.
    pub fn time(&self) -> &[f64] {
        &self.time
    }

    /// Sampled accelerations.
    pub fn acceleration(&self) -> &[f64] {
        &self.acceleration
    }

    /// Velocity at the samples (cumulative trapezoidal integral of the acceleration).
    pub fn velocity(&self) -> &[f64] {
        &self.velocity
    }

    /// Position at the samples (exact integral of the piecewise-quadratic velocity).
    pub fn position(&self) -> &[f64] {
        &self.position
    }

    /// Smallest sample interval.
    pub fn min_interval(&self) -> f64 {
        self.time
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min)
    }

    /// Position, velocity and acceleration at time `t` (see the type's documentation for the
    /// interpolation and for times outside the record).
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let n = self.time.len();
        let (first, last) = (self.time[0], self.time[n - 1]);
        if t.is_nan() {
            return (f64::NAN, f64::NAN, f64::NAN);
        }
        if t < first {
            return (0.0, 0.0, 0.0);
        }
        if t >= last {
            let (x, v) = (self.position[n - 1], self.velocity[n - 1]);
            if t == last {
                return (x, v, self.acceleration[n - 1]);
            }
            return (x + v * (t - last), v, 0.0);
        }
        // time[i] <= t < time[i + 1], with 0 <= i <= n - 2.
        let i = self.time.partition_point(|&s| s <= t).clamp(1, n - 1) - 1;
        let h = self.time[i + 1] - self.time[i];
        let tau = t - self.time[i];
        let a0 = self.acceleration[i];
        let slope = (self.acceleration[i + 1] - a0) / h;
        let (x0, v0) = (self.position[i], self.velocity[i]);
        (
            x0 + tau * (v0 + tau * (a0 / 2.0 + tau * slope / 6.0)),
            v0 + tau * (a0 + tau * slope / 2.0),
            a0 + tau * slope,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::super::test_support::derivative_error;
    use super::super::{BaseMotion, Channel};
    use super::*;

    #[test]
    fn csv_records_parse_and_report_bad_lines() {
        let r =
            Record::from_csv("time_s,acceleration\n# comment\n0,0\n0.1,1.0\n0.2,0.5\n").unwrap();
        assert_eq!(r.time().len(), 3);
        assert_eq!(r.acceleration()[1], 1.0);
        let e = Record::from_csv("t,a\n0,0\n0.1,x\n").unwrap_err();
        assert!(matches!(&e, ChannelError::Csv(c) if c.line == 3), "{e:?}");
        assert_eq!(
            e.to_string(),
            "acceleration record, line 3: column `a`: `x` is not a number"
        );
        // The chain: channel error -> CSV error -> float parse error.
        let csv = std::error::Error::source(&e).expect("the CSV error");
        assert!(csv.to_string().starts_with("line 3: "), "{csv}");
        assert!(csv.source().is_some());
        // A file name given to the reader's error replaces the generic description.
        if let ChannelError::Csv(c) = e {
            let named = ChannelError::Csv(c.in_file("rec.csv"));
            assert!(
                named.to_string().starts_with("rec.csv: line 3: "),
                "{named}"
            );
        }
        assert!(matches!(
            Record::from_csv("t,a\n0,0,1\n"),
            Err(ChannelError::Csv(c)) if c.line == 2
        ));
        // The header is required: a first line of numbers is reported, not swallowed.
        assert!(matches!(
            Record::from_csv("0,0\n0.1,1\n"),
            Err(ChannelError::Csv(c)) if c.line == 1
        ));
        assert!(matches!(
            Record::from_csv("t,a\n0,0\n"),
            Err(ChannelError::TooFewSamples(1))
        ));
        assert!(matches!(
            Record::from_csv("t,a\n0,0\n0,1\n"),
            Err(ChannelError::UnsortedTime { .. })
        ));
    }

    #[test]
    fn record_interpolates_and_integrates_exactly_for_piecewise_linear_acceleration() {
        // a = t on [0, 1]: v = t^2 / 2, x = t^3 / 6 exactly, at any time (not only samples).
        let r = Record::uniform(0.0, 0.1, (0..=10).map(|i| i as f64 * 0.1).collect()).unwrap();
        for i in 0..=1000 {
            let t = i as f64 * 1e-3;
            let (x, v, a) = r.at(t);
            assert!((a - t).abs() < 1e-14, "a({t}) = {a}");
            assert!((v - t * t / 2.0).abs() < 1e-14, "v({t}) = {v}");
            assert!((x - t * t * t / 6.0).abs() < 1e-14, "x({t}) = {x}");
        }
        // Outside the span: at rest before, zero acceleration (uniform motion) after.
        assert_eq!(r.at(-0.5), (0.0, 0.0, 0.0));
        let (x, v, a) = r.at(3.0);
        assert_eq!(a, 0.0);
        assert!((v - 0.5).abs() < 1e-14 && (x - (1.0 / 6.0 + 0.5 * 2.0)).abs() < 1e-14);
        assert!(r.at(f64::NAN).0.is_nan());

        // a = t^2 with h = 0.01: the trapezoidal rule overestimates the integral 1/3 by
        // exactly h^2 / 6 (Euler-Maclaurin, terminating for a quadratic).
        let h = 0.01;
        let q =
            Record::uniform(0.0, h, (0..=100).map(|i| (i as f64 * h).powi(2)).collect()).unwrap();
        let v1 = q.velocity()[100];
        assert!((v1 - (1.0 / 3.0 + h * h / 6.0)).abs() < 1e-14, "{v1}");
        // Between samples, velocity and acceleration are the derivatives of position and
        // velocity (non-uniform times included).
        let times = vec![0.0, 0.013, 0.05, 0.051, 0.2, 0.33];
        let acc = vec![1.0, -2.0, 0.5, 3.0, 0.0, -1.0];
        let c = Channel::record(times, acc).unwrap();
        let probe: Vec<f64> = (0..60).map(|i| 0.0021 + 0.0053 * i as f64).collect();
        let probe: Vec<f64> = probe.into_iter().filter(|&t| t < 0.32).collect();
        assert!(derivative_error(|t| c.at(t).0, |t| c.at(t).1, &probe) < 1e-6);
        assert!(derivative_error(|t| c.at(t).1, |t| c.at(t).2, &probe) < 1e-6);
        assert_eq!(c.at(0.05).2, 0.5);
        assert_eq!(c.at(0.33).2, -1.0);
        if let Channel::Record(rec) = &c {
            assert!((rec.min_interval() - 0.001).abs() < 1e-15);
            assert_eq!(rec.time().len(), 6);
            assert_eq!(rec.acceleration()[1], -2.0);
            assert_eq!(rec.position()[0], 0.0);
        }
        // A base motion reads every channel at the same time.
        let base = BaseMotion {
            channels: [
                Channel::Zero,
                Channel::sine(1.0, 0.25, 0.0).unwrap(),
                c.clone(),
            ],
        };
        let b = base.at(1.0);
        assert_eq!(b.time, 1.0);
        assert_eq!(
            (b.position[0], b.velocity[0], b.acceleration[0]),
            (0.0, 0.0, 0.0)
        );
        assert!((b.position[1] - 1.0).abs() < 1e-15);
        assert_eq!(b.acceleration[2], 0.0);
        assert_eq!(b.velocity[2], c.at(0.33).1);
    }
}
