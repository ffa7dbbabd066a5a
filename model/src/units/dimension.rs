//! Physical dimensions as integer exponents of mass, length, time and plane angle.

use std::fmt;

/// A dimension `M^mass L^length T^time A^angle`. The plane angle is kept as a base quantity of
/// its own (it is dimensionless in SI): a rotational stiffness in N*m/rad and a torque in N*m
/// are then different dimensions, and a value given in one is never read as the other.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Dimension {
    /// Exponent of mass.
    pub mass: i8,
    /// Exponent of length.
    pub length: i8,
    /// Exponent of time.
    pub time: i8,
    /// Exponent of plane angle.
    pub angle: i8,
}

impl Dimension {
    /// No dimension: a ratio or a count.
    pub const NONE: Dimension = Dimension::new(0, 0, 0, 0);
    /// Mass (kg).
    pub const MASS: Dimension = Dimension::new(1, 0, 0, 0);
    /// Length (m).
    pub const LENGTH: Dimension = Dimension::new(0, 1, 0, 0);
    /// Time (s).
    pub const TIME: Dimension = Dimension::new(0, 0, 1, 0);
    /// Plane angle (rad).
    pub const ANGLE: Dimension = Dimension::new(0, 0, 0, 1);
    /// Frequency or rate (1/s, Hz).
    pub const FREQUENCY: Dimension = Dimension::new(0, 0, -1, 0);
    /// Acceleration (m/s^2).
    pub const ACCELERATION: Dimension = Dimension::new(0, 1, -2, 0);
    /// Force (N).
    pub const FORCE: Dimension = Dimension::new(1, 1, -2, 0);
    /// Energy, and torque (J, N*m).
    pub const ENERGY: Dimension = Dimension::new(1, 2, -2, 0);
    /// Moment of inertia (kg*m^2).
    pub const INERTIA: Dimension = Dimension::new(1, 2, 0, 0);
    /// Rotational stiffness (N*m/rad).
    pub const ROTATIONAL_STIFFNESS: Dimension = Dimension::new(1, 2, -2, -1);
    /// Rotational damping (N*m*s/rad).
    pub const ROTATIONAL_DAMPING: Dimension = Dimension::new(1, 2, -1, -1);
    /// Linear stiffness (N/m).
    pub const STIFFNESS: Dimension = Dimension::new(1, 0, -2, 0);
    /// Linear damping (N*s/m).
    pub const DAMPING: Dimension = Dimension::new(1, 0, -1, 0);

    /// `M^mass L^length T^time A^angle`.
    pub const fn new(mass: i8, length: i8, time: i8, angle: i8) -> Dimension {
        Dimension {
            mass,
            length,
            time,
            angle,
        }
    }

    /// The product of two dimensions (`None` if an exponent leaves `i8`).
    pub fn times(self, other: Dimension) -> Option<Dimension> {
        Some(Dimension {
            mass: self.mass.checked_add(other.mass)?,
            length: self.length.checked_add(other.length)?,
            time: self.time.checked_add(other.time)?,
            angle: self.angle.checked_add(other.angle)?,
        })
    }

    /// The dimension to an integer power (`None` if an exponent leaves `i8`).
    pub fn powi(self, n: i32) -> Option<Dimension> {
        let p = |e: i8| i8::try_from(i32::from(e).checked_mul(n)?).ok();
        Some(Dimension {
            mass: p(self.mass)?,
            length: p(self.length)?,
            time: p(self.time)?,
            angle: p(self.angle)?,
        })
    }

    /// The quotient of two dimensions.
    pub fn per(self, other: Dimension) -> Option<Dimension> {
        self.times(other.powi(-1)?)
    }

    /// What the dimension is called in messages (`a rotational stiffness`), or its SI
    /// unit's spelling for one without a name (`a quantity in kg*m/s`).
    pub fn describe(self) -> String {
        let named = [
            (Dimension::NONE, "a dimensionless number"),
            (Dimension::MASS, "a mass"),
            (Dimension::LENGTH, "a length"),
            (Dimension::TIME, "a time"),
            (Dimension::ANGLE, "an angle"),
            (Dimension::FREQUENCY, "a frequency"),
            (Dimension::ACCELERATION, "an acceleration"),
            (Dimension::FORCE, "a force"),
            (Dimension::ENERGY, "an energy or torque"),
            (Dimension::INERTIA, "a moment of inertia"),
            (Dimension::ROTATIONAL_STIFFNESS, "a rotational stiffness"),
            (Dimension::ROTATIONAL_DAMPING, "a rotational damping"),
            (Dimension::STIFFNESS, "a stiffness"),
            (Dimension::DAMPING, "a damping coefficient"),
        ];
        match named.iter().find(|(d, _)| *d == self) {
            Some((_, name)) => (*name).to_string(),
            None => format!("a quantity in {self}"),
        }
    }
}

impl fmt::Display for Dimension {
    /// The SI unit of the dimension: `kg*m^2/(s^2*rad)` spelled `kg*m^2*s^-2*rad^-1`, or `1`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut parts = Vec::new();
        for (unit, e) in [
            ("kg", self.mass),
            ("m", self.length),
            ("s", self.time),
            ("rad", self.angle),
        ] {
            match e {
                0 => {}
                1 => parts.push(unit.to_string()),
                e => parts.push(format!("{unit}^{e}")),
            }
        }
        if parts.is_empty() {
            f.write_str("1")
        } else {
            f.write_str(&parts.join("*"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn algebra_and_names() {
        let stiffness = Dimension::ENERGY.per(Dimension::ANGLE).unwrap();
        assert_eq!(stiffness, Dimension::ROTATIONAL_STIFFNESS);
        assert_eq!(stiffness.describe(), "a rotational stiffness");
        assert_eq!(
            Dimension::FORCE.times(Dimension::LENGTH),
            Some(Dimension::ENERGY)
        );
        assert_eq!(Dimension::LENGTH.powi(2).unwrap().to_string(), "m^2");
        assert_eq!(
            Dimension::ROTATIONAL_STIFFNESS.to_string(),
            "kg*m^2*s^-2*rad^-1"
        );
        assert_eq!(Dimension::NONE.to_string(), "1");
        assert_eq!(
            Dimension::new(1, 1, -1, 0).describe(),
            "a quantity in kg*m*s^-1"
        );
        assert_eq!(Dimension::new(100, 0, 0, 0).powi(2), None);
    }
}
