//! The one unit convention of what users type and read: one unit per dimension, in every flag,
//! key, message and column (README, "Units"). Values are SI inside; this table converts at the
//! edge. A dimension the table does not name is shown in the unit its declaration gives.

use super::dimension::Dimension;
use super::unit::Unit;

/// A dimension's unit in the convention.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConventionUnit {
    /// The dimension.
    pub dimension: Dimension,
    /// As printed: `N*cm/rad`.
    pub written: &'static str,
    /// The suffix of keys and columns: `_n_cm_per_rad` (empty for a dimensionless number).
    pub suffix: &'static str,
    /// Convention units per SI unit: a value in SI times this is in the convention unit.
    pub per_si: f64,
}

/// The table (README, "Units"): lengths in cm, masses in kg, inertias in kg*cm^2, rotational
/// springs in N*cm/rad and dampers in N*cm*s/rad (the thesis's units), accelerations in
/// m/s^2, angles in rad, times in s, rates in 1/s, forces in N, linear springs in N/m and
/// dampers in N*s/m.
pub const CONVENTION: &[ConventionUnit] = &[
    ConventionUnit {
        dimension: Dimension::LENGTH,
        written: "cm",
        suffix: "_cm",
        per_si: 100.0,
    },
    ConventionUnit {
        dimension: Dimension::MASS,
        written: "kg",
        suffix: "_kg",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::INERTIA,
        written: "kg*cm^2",
        suffix: "_kg_cm2",
        per_si: 1e4,
    },
    ConventionUnit {
        dimension: Dimension::ROTATIONAL_STIFFNESS,
        written: "N*cm/rad",
        suffix: "_n_cm_per_rad",
        per_si: 100.0,
    },
    ConventionUnit {
        dimension: Dimension::ROTATIONAL_DAMPING,
        written: "N*cm*s/rad",
        suffix: "_n_cm_s_per_rad",
        per_si: 100.0,
    },
    ConventionUnit {
        dimension: Dimension::ACCELERATION,
        written: "m/s^2",
        suffix: "_m_s2",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::ANGLE,
        written: "rad",
        suffix: "_rad",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::TIME,
        written: "s",
        suffix: "_s",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::FREQUENCY,
        written: "1/s",
        suffix: "_per_s",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::FORCE,
        written: "N",
        suffix: "_n",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::STIFFNESS,
        written: "N/m",
        suffix: "_n_per_m",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::DAMPING,
        written: "N*s/m",
        suffix: "_n_s_per_m",
        per_si: 1.0,
    },
    ConventionUnit {
        dimension: Dimension::NONE,
        written: "",
        suffix: "",
        per_si: 1.0,
    },
];

/// The convention's unit of a dimension, if the table names one.
pub fn convention(dimension: Dimension) -> Option<&'static ConventionUnit> {
    CONVENTION.iter().find(|u| u.dimension == dimension)
}

/// How a quantity is shown: its unit as printed, its key/column suffix, and the factor from
/// the quantity's own (declared) unit to the shown one.
#[derive(Debug, Clone, PartialEq)]
pub struct Shown {
    /// As printed (`N*cm/rad`); empty for a dimensionless number.
    pub written: String,
    /// Key and column suffix (`_n_cm_per_rad`).
    pub suffix: String,
    /// Shown units per declared unit.
    pub per_declared: f64,
}

impl Shown {
    /// A value in the declared unit, in the shown one.
    pub fn from_declared(&self, value: f64) -> f64 {
        value * self.per_declared
    }

    /// A value in the shown unit, in the declared one.
    pub fn to_declared(&self, value: f64) -> f64 {
        value / self.per_declared
    }
}

/// How a quantity declared in `declared` is shown: in the convention's unit of its dimension,
/// or, for a dimension the table does not name, in the declared unit itself.
pub fn shown(declared: &Unit) -> Shown {
    match convention(declared.dimension) {
        Some(c) => Shown {
            written: c.written.to_string(),
            suffix: c.suffix.to_string(),
            per_declared: c.per_si * declared.factor,
        },
        None => Shown {
            written: declared.written.clone(),
            suffix: declared.suffix(),
            per_declared: 1.0,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dimension_once_and_the_thesis_units() {
        for (i, a) in CONVENTION.iter().enumerate() {
            for b in &CONVENTION[i + 1..] {
                assert_ne!(a.dimension, b.dimension, "{}", a.written);
            }
            // the written unit reads back as the dimension, and the factor agrees with it
            if !a.written.is_empty() {
                let u = Unit::parse(a.written).unwrap();
                assert_eq!(u.dimension, a.dimension, "{}", a.written);
                assert!((u.factor * a.per_si - 1.0).abs() < 1e-12, "{}", a.written);
            }
        }
        let spring = shown(&Unit::parse("N * m / rad").unwrap());
        assert_eq!(
            (spring.written.as_str(), spring.suffix.as_str()),
            ("N*cm/rad", "_n_cm_per_rad")
        );
        assert_eq!(spring.from_declared(15.0), 1500.0);
        let inertia = shown(&Unit::parse("kg * m ^ 2").unwrap());
        assert!((inertia.from_declared(0.035) - 350.0).abs() < 1e-9);
        // declared in cm already: shown in cm, factor one
        let cm = shown(&Unit::parse("cm").unwrap());
        assert!((cm.per_declared - 1.0).abs() < 1e-15);
        // a dimension the table does not name keeps its declared unit
        let odd = shown(&Unit::parse("kg*m/s").unwrap());
        assert_eq!(
            (odd.written.as_str(), odd.suffix.as_str(), odd.per_declared),
            ("kg*m/s", "_kg_m_per_s", 1.0)
        );
    }
}
