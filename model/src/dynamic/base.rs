//! Prescribed base motion of any number of channels, the run-time-sized [`crate::Base`].

use crate::Base;

/// The base motion of every excitation channel at one time (see [`Base`]).
#[derive(Debug, Clone, PartialEq)]
pub struct DynBase {
    /// Time, for models whose energies name `t`.
    pub time: f64,
    /// Displacement of each channel.
    pub position: Vec<f64>,
    /// Velocity of each channel.
    pub velocity: Vec<f64>,
    /// Acceleration of each channel.
    pub acceleration: Vec<f64>,
}

impl DynBase {
    /// The base at rest at the origin, with `channels` channels.
    pub fn at_rest(channels: usize) -> Self {
        DynBase {
            time: 0.0,
            position: vec![0.0; channels],
            velocity: vec![0.0; channels],
            acceleration: vec![0.0; channels],
        }
    }

    /// Number of channels (that of `position`; the three lengths agree in a valid base).
    pub fn channels(&self) -> usize {
        self.position.len()
    }

    /// Whether every value is finite.
    pub fn is_finite(&self) -> bool {
        self.time.is_finite()
            && self
                .position
                .iter()
                .chain(&self.velocity)
                .chain(&self.acceleration)
                .all(|v| v.is_finite())
    }

    /// The fixed-size base, if every list has `C` channels.
    pub fn to_fixed<const C: usize>(&self) -> Option<Base<C>> {
        let array = |v: &[f64]| <[f64; C]>::try_from(v).ok();
        Some(Base {
            time: self.time,
            position: array(&self.position)?,
            velocity: array(&self.velocity)?,
            acceleration: array(&self.acceleration)?,
        })
    }
}

impl<const C: usize> From<&Base<C>> for DynBase {
    fn from(b: &Base<C>) -> Self {
        DynBase {
            time: b.time,
            position: b.position.to_vec(),
            velocity: b.velocity.to_vec(),
            acceleration: b.acceleration.to_vec(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_wrong_sizes() {
        let mut b = Base::<2>::at_rest();
        b.time = 1.5;
        b.acceleration[1] = -9.0;
        let d = DynBase::from(&b);
        assert_eq!(d.channels(), 2);
        assert_eq!(d.to_fixed::<2>(), Some(b));
        assert_eq!(d.to_fixed::<3>(), None);
        assert!(d.is_finite());
        let mut bad = DynBase::at_rest(1);
        bad.velocity[0] = f64::NAN;
        assert!(!bad.is_finite());
    }
}
