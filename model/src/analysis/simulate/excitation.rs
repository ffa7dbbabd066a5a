//! Prescribed base motion: one [`Channel`] (at rest, a sine, a linear chirp or a sampled
//! [`Record`]) per excitation channel of the model.

use std::f64::consts::TAU;
use std::fmt;

use crate::analysis::readable::readable;

use super::{Record, SimulationError};
use crate::analysis::csv::CsvError;
use crate::dynamic::DynBase;
use crate::Base;

/// Why a base-motion channel is rejected.
#[derive(Debug, Clone, PartialEq)]
pub enum ChannelError {
    /// A CSV acceleration record cannot be read (the reader's error names the line; it is
    /// also this error's [`std::error::Error::source`]).
    Csv(CsvError),
    /// A value is NaN or infinite.
    NonFinite {
        /// Which value (`"amplitude"`, `"frequency"`, `"time"`, ...).
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A frequency is negative.
    NegativeFrequency {
        /// Which frequency.
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A sine given by its acceleration amplitude has frequency zero (infinite displacement).
    ZeroFrequency,
    /// The duration of a swept sine is not positive.
    NonPositiveDuration(f64),
    /// A record has fewer than two samples.
    TooFewSamples(usize),
    /// A record's time and acceleration vectors differ in length.
    LengthMismatch {
        /// Number of times.
        time: usize,
        /// Number of accelerations.
        acceleration: usize,
    },
    /// A record's times are not strictly increasing: `time[index] <= time[index - 1]`.
    UnsortedTime {
        /// Index of the first offending sample.
        index: usize,
    },
    /// The sample interval of a uniform record is not finite and positive.
    InvalidSampleInterval(f64),
}

impl fmt::Display for ChannelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ChannelError::Csv(e) if e.file.is_some() => write!(f, "{e}"),
            ChannelError::Csv(e) => write!(f, "acceleration record, {e}"),
            ChannelError::NonFinite { what, value } => {
                write!(f, "{what} = {} is not finite", readable(*value))
            }
            ChannelError::NegativeFrequency { what, value } => {
                write!(f, "{what} = {} Hz is negative", readable(*value))
            }
            ChannelError::ZeroFrequency => write!(
                f,
                "a sine given by its acceleration amplitude needs a positive frequency"
            ),
            ChannelError::NonPositiveDuration(d) => {
                write!(f, "swept-sine duration {} s is not positive", readable(*d))
            }
            ChannelError::TooFewSamples(n) => {
                write!(f, "a record needs at least 2 samples, got {n}")
            }
            ChannelError::LengthMismatch { time, acceleration } => write!(
                f,
                "record has {time} times but {acceleration} accelerations"
            ),
            ChannelError::UnsortedTime { index } => write!(
                f,
                "record times are not strictly increasing at sample {index}"
            ),
            ChannelError::InvalidSampleInterval(dt) => {
                write!(
                    f,
                    "sample interval {} s is not finite and positive",
                    readable(*dt)
                )
            }
        }
    }
}

impl std::error::Error for ChannelError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ChannelError::Csv(e) => Some(e),
            _ => None,
        }
    }
}

pub(super) fn finite(what: &'static str, value: f64) -> Result<(), ChannelError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ChannelError::NonFinite { what, value })
    }
}

fn frequency(what: &'static str, value: f64) -> Result<(), ChannelError> {
    finite(what, value)?;
    if value < 0.0 {
        Err(ChannelError::NegativeFrequency { what, value })
    } else {
        Ok(())
    }
}

/// Prescribed motion of one base channel (a displacement in metres for the thesis's models).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Channel {
    /// At rest at the origin.
    #[default]
    Zero,
    /// `x(t) = amplitude * sin(2 pi frequency t + phase)`.
    Sine {
        /// Displacement amplitude (m).
        amplitude: f64,
        /// Frequency (Hz), finite and non-negative.
        frequency: f64,
        /// Phase (rad).
        phase: f64,
    },
    /// Linear chirp of the displacement, `x(t) = amplitude * sin(psi(t))` with
    /// `psi(t) = 2 pi (f_start t + (f_end - f_start) t^2 / (2 duration))` on
    /// `0 <= t <= duration`: the instantaneous frequency sweeps linearly from `f_start` to
    /// `f_end`. Outside that span the phase continues at constant frequency (`f_start` before
    /// 0, `f_end` after `duration`), so position and velocity stay continuous. Velocity and
    /// acceleration are the analytic derivatives.
    SweptSine {
        /// Displacement amplitude (m).
        amplitude: f64,
        /// Start frequency (Hz), finite and non-negative.
        f_start: f64,
        /// End frequency (Hz), finite and non-negative.
        f_end: f64,
        /// Sweep duration (s), finite and positive.
        duration: f64,
    },
    /// A sampled acceleration record (see [`Record`]).
    Record(Record),
}

impl Channel {
    /// A validated sine of displacement amplitude `amplitude` (m), `frequency` (Hz) and
    /// `phase` (rad).
    pub fn sine(amplitude: f64, frequency: f64, phase: f64) -> Result<Self, ChannelError> {
        let c = Channel::Sine {
            amplitude,
            frequency,
            phase,
        };
        c.validate()?;
        Ok(c)
    }

    /// A validated sine given by its peak acceleration `acceleration` (m/s^2) at a positive
    /// `frequency` (Hz): displacement amplitude `acceleration / (2 pi frequency)^2`. The
    /// acceleration is `-acceleration * sin(2 pi frequency t + phase)`.
    pub fn sine_acceleration(
        acceleration: f64,
        frequency: f64,
        phase: f64,
    ) -> Result<Self, ChannelError> {
        finite("acceleration amplitude", acceleration)?;
        self::frequency("frequency", frequency)?;
        if frequency == 0.0 {
            return Err(ChannelError::ZeroFrequency);
        }
        let omega = TAU * frequency;
        Channel::sine(acceleration / (omega * omega), frequency, phase)
    }

    /// A validated linear chirp (see [`Channel::SweptSine`]).
    pub fn swept_sine(
        amplitude: f64,
        f_start: f64,
        f_end: f64,
        duration: f64,
    ) -> Result<Self, ChannelError> {
        let c = Channel::SweptSine {
            amplitude,
            f_start,
            f_end,
            duration,
        };
        c.validate()?;
        Ok(c)
    }

    /// A validated acceleration record (see [`Record::new`]).
    pub fn record(time: Vec<f64>, acceleration: Vec<f64>) -> Result<Self, ChannelError> {
        Ok(Channel::Record(Record::new(time, acceleration)?))
    }

    /// Checks the values of a channel built directly from its fields (a [`Record`] is valid
    /// by construction).
    pub fn validate(&self) -> Result<(), ChannelError> {
        match *self {
            Channel::Zero | Channel::Record(_) => Ok(()),
            Channel::Sine {
                amplitude,
                frequency,
                phase,
            } => {
                finite("amplitude", amplitude)?;
                self::frequency("frequency", frequency)?;
                finite("phase", phase)
            }
            Channel::SweptSine {
                amplitude,
                f_start,
                f_end,
                duration,
            } => {
                finite("amplitude", amplitude)?;
                self::frequency("f_start", f_start)?;
                self::frequency("f_end", f_end)?;
                finite("duration", duration)?;
                if duration > 0.0 {
                    Ok(())
                } else {
                    Err(ChannelError::NonPositiveDuration(duration))
                }
            }
        }
    }

    /// Position, velocity and acceleration at time `t`.
    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        match self {
            Channel::Zero => (0.0, 0.0, 0.0),
            &Channel::Sine {
                amplitude,
                frequency,
                phase,
            } => {
                let w = TAU * frequency;
                let (s, c) = (w * t + phase).sin_cos();
                (amplitude * s, amplitude * w * c, -amplitude * w * w * s)
            }
            &Channel::SweptSine {
                amplitude,
                f_start,
                f_end,
                duration,
            } => {
                // Phase psi, its rate psi' and its second derivative psi''.
                let (psi, rate, accel) = if t <= 0.0 {
                    (TAU * f_start * t, TAU * f_start, 0.0)
                } else if t <= duration {
                    let k = (f_end - f_start) / duration;
                    (
                        TAU * (f_start * t + 0.5 * k * t * t),
                        TAU * (f_start + k * t),
                        TAU * k,
                    )
                } else {
                    let end = TAU * 0.5 * (f_start + f_end) * duration;
                    (end + TAU * f_end * (t - duration), TAU * f_end, 0.0)
                };
                let (s, c) = psi.sin_cos();
                (
                    amplitude * s,
                    amplitude * c * rate,
                    amplitude * (c * accel - s * rate * rate),
                )
            }
            Channel::Record(r) => r.at(t),
        }
    }

    /// The largest integrator step that still resolves this channel: a quarter period of
    /// the highest frequency of a sine, or the smallest sample interval of a record (so a
    /// step cannot jump over a feature of the prescribed motion).
    pub(super) fn step_limit(&self) -> f64 {
        let quarter = |f: f64| if f > 0.0 { 0.25 / f } else { f64::INFINITY };
        match self {
            Channel::Zero => f64::INFINITY,
            Channel::Sine { frequency, .. } => quarter(*frequency),
            Channel::SweptSine { f_start, f_end, .. } => quarter(f_start.max(*f_end)),
            Channel::Record(r) => r.min_interval(),
        }
    }
}

/// Prescribed base motion: one [`Channel`] per excitation channel of the model (for the
/// thesis's models x, y, z in the order of `Model::CHANNELS`).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseMotion<const C: usize> {
    /// The channels.
    pub channels: [Channel; C],
}

impl<const C: usize> Default for BaseMotion<C> {
    fn default() -> Self {
        Self::at_rest()
    }
}

impl<const C: usize> BaseMotion<C> {
    /// Every channel at rest.
    pub fn at_rest() -> Self {
        BaseMotion {
            channels: std::array::from_fn(|_| Channel::Zero),
        }
    }

    /// Checks every channel ([`Channel::validate`]).
    pub fn validate(&self) -> Result<(), SimulationError> {
        validate_channels(&self.channels)
    }

    /// The base's time, position, velocity and acceleration at time `t`.
    pub fn at(&self, t: f64) -> Base<C> {
        let mut b = Base {
            time: t,
            ..Base::at_rest()
        };
        fill(
            &self.channels,
            t,
            &mut b.position,
            &mut b.velocity,
            &mut b.acceleration,
        );
        b
    }

    pub(super) fn step_limit(&self) -> f64 {
        step_limit(&self.channels)
    }
}

/// [`BaseMotion`] with as many channels as a model of run-time size has.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DynBaseMotion {
    /// The channels, one per excitation channel of the model, in its order.
    pub channels: Vec<Channel>,
}

impl DynBaseMotion {
    /// `channels` channels, every one at rest.
    pub fn at_rest(channels: usize) -> Self {
        DynBaseMotion {
            channels: vec![Channel::Zero; channels],
        }
    }

    /// Checks every channel ([`Channel::validate`]).
    pub fn validate(&self) -> Result<(), SimulationError> {
        validate_channels(&self.channels)
    }

    /// The base's time, position, velocity and acceleration at time `t`.
    pub fn at(&self, t: f64) -> DynBase {
        let mut b = DynBase::at_rest(self.channels.len());
        b.time = t;
        fill(
            &self.channels,
            t,
            &mut b.position,
            &mut b.velocity,
            &mut b.acceleration,
        );
        b
    }

    pub(super) fn step_limit(&self) -> f64 {
        step_limit(&self.channels)
    }
}

impl<const C: usize> From<BaseMotion<C>> for DynBaseMotion {
    fn from(b: BaseMotion<C>) -> Self {
        DynBaseMotion {
            channels: b.channels.into(),
        }
    }
}

fn validate_channels(channels: &[Channel]) -> Result<(), SimulationError> {
    for (channel, c) in channels.iter().enumerate() {
        c.validate()
            .map_err(|error| SimulationError::InvalidBase { channel, error })?;
    }
    Ok(())
}

fn fill(
    channels: &[Channel],
    t: f64,
    position: &mut [f64],
    velocity: &mut [f64],
    acceleration: &mut [f64],
) {
    for (i, c) in channels.iter().enumerate() {
        let (x, v, a) = c.at(t);
        position[i] = x;
        velocity[i] = v;
        acceleration[i] = a;
    }
}

fn step_limit(channels: &[Channel]) -> f64 {
    channels
        .iter()
        .map(Channel::step_limit)
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::super::test_support::derivative_error;
    use super::*;

    #[test]
    fn sine_and_swept_sine_derivatives_are_consistent() {
        let sine = Channel::sine(0.02, 3.0, 0.4).unwrap();
        let chirp = Channel::swept_sine(0.01, 1.0, 20.0, 2.0).unwrap();
        // Before, inside and after the sweep (off the two switching times).
        let times: Vec<f64> = (0..400).map(|i| -0.5 + 0.00937 * i as f64).collect();
        for (name, c) in [("sine", &sine), ("swept", &chirp)] {
            let ev = derivative_error(|t| c.at(t).0, |t| c.at(t).1, &times);
            let ea = derivative_error(|t| c.at(t).1, |t| c.at(t).2, &times);
            eprintln!("{name}: velocity {ev:.2e}, acceleration {ea:.2e}");
            assert!(ev < 1e-7 && ea < 1e-7, "{name}: {ev:e} {ea:e}");
        }
        // Sine values.
        let (x, v, a) = sine.at(0.1);
        let w = TAU * 3.0;
        assert!((x - 0.02 * (w * 0.1 + 0.4).sin()).abs() < 1e-15);
        assert!((v - 0.02 * w * (w * 0.1 + 0.4).cos()).abs() < 1e-13);
        assert!((a + w * w * x).abs() < 1e-12);
        // The chirp's instantaneous frequency at the end is f_end, and it continues there
        // with position and velocity continuous.
        let (x0, v0, _) = chirp.at(2.0 - 1e-9);
        let (x1, v1, a1) = chirp.at(2.0 + 1e-9);
        assert!((x1 - x0).abs() < 1e-8 && (v1 - v0).abs() < 1e-6);
        let (s, c) = (TAU * 0.5 * 21.0 * 2.0).sin_cos();
        assert!((x1 - 0.01 * s).abs() < 1e-8);
        assert!((v1 - 0.01 * c * TAU * 20.0).abs() < 1e-6);
        assert!((a1 + (TAU * 20.0).powi(2) * x1).abs() < 1e-5);
        // Peak acceleration constructor.
        let g = Channel::sine_acceleration(4.905, 5.0, 0.0).unwrap();
        let peak = (0..1000)
            .map(|i| g.at(i as f64 * 2e-4).2.abs())
            .fold(0.0, f64::max);
        assert!((peak - 4.905).abs() < 1e-3, "{peak}");
    }

    #[test]
    fn invalid_channels_are_typed_errors() {
        use ChannelError as E;
        assert_eq!(
            Channel::sine(1.0, -1.0, 0.0),
            Err(E::NegativeFrequency {
                what: "frequency",
                value: -1.0
            })
        );
        assert!(matches!(
            Channel::sine(f64::NAN, 1.0, 0.0),
            Err(E::NonFinite {
                what: "amplitude",
                ..
            })
        ));
        assert!(matches!(
            Channel::sine(1.0, f64::INFINITY, 0.0),
            Err(E::NonFinite {
                what: "frequency",
                ..
            })
        ));
        assert!(matches!(
            Channel::sine(1.0, 1.0, f64::NAN),
            Err(E::NonFinite { what: "phase", .. })
        ));
        assert_eq!(
            Channel::sine_acceleration(1.0, 0.0, 0.0),
            Err(E::ZeroFrequency)
        );
        assert_eq!(
            Channel::swept_sine(1.0, 1.0, -5.0, 1.0),
            Err(E::NegativeFrequency {
                what: "f_end",
                value: -5.0
            })
        );
        assert_eq!(
            Channel::swept_sine(1.0, 1.0, 5.0, 0.0),
            Err(E::NonPositiveDuration(0.0))
        );
        assert!(Channel::swept_sine(1.0, 0.0, 0.0, 1.0).is_ok());
        assert_eq!(
            Channel::record(vec![0.0], vec![1.0]),
            Err(E::TooFewSamples(1))
        );
        assert_eq!(Channel::record(vec![], vec![]), Err(E::TooFewSamples(0)));
        assert_eq!(
            Channel::record(vec![0.0, 1.0], vec![1.0]),
            Err(E::LengthMismatch {
                time: 2,
                acceleration: 1
            })
        );
        assert_eq!(
            Channel::record(vec![0.0, 1.0, 1.0], vec![0.0; 3]),
            Err(E::UnsortedTime { index: 2 })
        );
        assert_eq!(
            Channel::record(vec![0.0, 2.0, 1.0], vec![0.0; 3]),
            Err(E::UnsortedTime { index: 2 })
        );
        assert!(matches!(
            Channel::record(vec![0.0, 1.0], vec![0.0, f64::NAN]),
            Err(E::NonFinite {
                what: "record acceleration",
                ..
            })
        ));
        assert!(matches!(
            Channel::record(vec![f64::NAN, 1.0], vec![0.0, 0.0]),
            Err(E::NonFinite {
                what: "record time",
                ..
            })
        ));
        assert_eq!(
            Record::uniform(0.0, 0.0, vec![0.0; 4]),
            Err(E::InvalidSampleInterval(0.0))
        );
        // Every error displays.
        for e in [
            E::ZeroFrequency,
            E::TooFewSamples(1),
            E::UnsortedTime { index: 3 },
        ] {
            assert!(!e.to_string().is_empty());
        }
    }
}
