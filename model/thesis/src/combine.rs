//! Rigid-body properties: inertia tensors, the parallel-axis theorem, the combination of head
//! and helmet into one body, and physical validity checks with a tolerance.

use model::analysis::readable::readable;
use nalgebra::{Matrix3, Vector3};
use std::fmt;

/// Why a set of mass properties is not physical.
#[derive(Debug, Clone, PartialEq)]
pub enum PropertyError {
    /// Mass not positive or not finite.
    Mass(f64),
    /// A value is NaN or infinite.
    NonFinite(&'static str),
    /// The inertia tensor is not symmetric.
    NotSymmetric,
    /// The inertia tensor has a negative principal moment.
    NotPositive {
        /// The smallest principal moment, kg·m².
        smallest: f64,
    },
    /// A principal moment exceeds the sum of the other two (beyond the tolerance).
    TriangleInequality {
        /// Principal moments, kg·m².
        principal: [f64; 3],
    },
    /// The helmet's moments, given about the ear canal (Table 6), moved to its CG by the
    /// parallel-axis theorem, are not a rigid body's: its CG is too far from the ear-canal
    /// point for those moments.
    HelmetAboutEarCanal {
        /// The helmet case's short name (`center`, ...), as the parameter file's section.
        case: &'static str,
        /// What the moved tensor violates.
        inner: Box<PropertyError>,
    },
    /// A segment hangs from its pivot: the model is of an upright head on an upright neck
    /// (inverted pendulums held by springs), so a CG at or below its pivot is outside it - in
    /// practice a sign or unit slip in a location.
    Hanging {
        /// Which point: the head/helmet CG or the head pivot.
        segment: &'static str,
        /// How far it is below its pivot, cm (>= 0).
        drop_cm: f64,
    },
}

/// kg·m² to the kg·cm² users read (Table 6's unit).
const KG_M2_TO_KG_CM2: f64 = 1e4;

impl fmt::Display for PropertyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PropertyError::Mass(m) => write!(f, "mass must be positive and finite, got {m} kg"),
            PropertyError::NonFinite(what) => write!(f, "{what} contains NaN or infinity"),
            PropertyError::HelmetAboutEarCanal { case, inner } => write!(
                f,
                "the helmet's moments of inertia, given about the ear canal \
                 (assumptions.ear_canal_cm) and moved to its CG (helmets.{case}.cg_cm, from the \
                 ear canal), are not a rigid body's: {inner}; the CG is too far from the ear \
                 canal for these moments (check helmets.{case}.cg_cm and \
                 helmets.{case}.inertia_kg_cm2)"
            ),
            PropertyError::NotSymmetric => write!(f, "the inertia tensor is not symmetric"),
            PropertyError::Hanging { segment, drop_cm } => {
                // A CG exactly level with its pivot is "at", not "-0.00 cm below", it.
                let place = if *drop_cm > 0.0 {
                    format!("{} cm below", readable(*drop_cm))
                } else {
                    "level with".to_string()
                };
                write!(
                    f,
                    "the {segment} is {place} its pivot: the model describes an upright head on \
                     an upright neck (check the signs and units of the locations)"
                )
            }
            // Messages in the convention's kg*cm^2 (README, "Units"); the fields stay SI.
            PropertyError::NotPositive { smallest } => write!(
                f,
                "the inertia tensor is not positive semi-definite (principal moment {} kg*cm^2)",
                readable(smallest * KG_M2_TO_KG_CM2)
            ),
            PropertyError::TriangleInequality { principal } => write!(
                f,
                "principal moments [{}] kg*cm^2 violate the triangle inequality (each must not \
                 exceed the sum of the other two)",
                principal
                    .iter()
                    .map(|m| readable(m * KG_M2_TO_KG_CM2))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    }
}

impl std::error::Error for PropertyError {}

/// Relative tolerance of the validity checks: Table 6's inertias sit exactly on the triangle
/// boundary (`I_xx = I_yy + I_zz`, a mass distribution in one plane), which is legal, and
/// rounding of printed data must not turn it into an error.
pub const VALIDITY_TOLERANCE: f64 = 1e-6;

/// A rigid body: mass (kg), CG (m, in Table 5's frame) and inertia tensor about the CG (kg·m²,
/// the tensor with products of inertia entering with a minus sign).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidBody {
    /// Mass, kg.
    pub mass: f64,
    /// Centre of gravity, m.
    pub cg: Vector3<f64>,
    /// Inertia tensor about the CG, kg·m².
    pub inertia_cg: Matrix3<f64>,
}

/// `m (|d|^2 E - d d^T)`: the parallel-axis term for an offset `d`.
pub fn parallel_axis(mass: f64, d: &Vector3<f64>) -> Matrix3<f64> {
    (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * mass
}

impl RigidBody {
    /// A body with principal moments along the frame's axes.
    pub fn from_principal(mass: f64, cg: Vector3<f64>, moments: [f64; 3]) -> RigidBody {
        RigidBody {
            mass,
            cg,
            inertia_cg: Matrix3::from_diagonal(&Vector3::from(moments)),
        }
    }

    /// A body whose inertia is given about another point (Table 6's ear-canal point): the
    /// parallel-axis theorem taken backwards, `I_cg = I_point - m (|d|^2 E - d d^T)`,
    /// `d = cg - point`.
    pub fn from_inertia_about(
        mass: f64,
        cg: Vector3<f64>,
        point: Vector3<f64>,
        inertia_point: Matrix3<f64>,
    ) -> RigidBody {
        let d = cg - point;
        RigidBody {
            mass,
            cg,
            inertia_cg: inertia_point - parallel_axis(mass, &d),
        }
    }

    /// The inertia tensor about `point` (parallel-axis theorem).
    pub fn inertia_about(&self, point: &Vector3<f64>) -> Matrix3<f64> {
        self.inertia_cg + parallel_axis(self.mass, &(self.cg - point))
    }

    /// The bodies rigidly joined: total mass, mass-weighted CG, inertia about the common CG.
    pub fn combine(parts: &[RigidBody]) -> RigidBody {
        let mass: f64 = parts.iter().map(|b| b.mass).sum();
        let cg = parts.iter().map(|b| b.cg * b.mass).sum::<Vector3<f64>>() / mass;
        let inertia_cg = parts.iter().map(|b| b.inertia_about(&cg)).sum();
        RigidBody {
            mass,
            cg,
            inertia_cg,
        }
    }

    /// Principal moments (ascending).
    pub fn principal_moments(&self) -> [f64; 3] {
        let e = self.inertia_cg.symmetric_eigen().eigenvalues;
        let mut v = [e[0], e[1], e[2]];
        v.sort_by(f64::total_cmp);
        v
    }

    /// Physical validity: positive finite mass, symmetric positive semi-definite inertia whose
    /// principal moments satisfy the triangle inequality, all within [`VALIDITY_TOLERANCE`]
    /// relative to the largest moment.
    pub fn validate(&self) -> Result<(), PropertyError> {
        if !self.mass.is_finite() || self.mass <= 0.0 {
            return Err(PropertyError::Mass(self.mass));
        }
        if !self.cg.iter().all(|v| v.is_finite()) {
            return Err(PropertyError::NonFinite("the centre of gravity"));
        }
        if !self.inertia_cg.iter().all(|v| v.is_finite()) {
            return Err(PropertyError::NonFinite("the inertia tensor"));
        }
        let scale = self.inertia_cg.abs().max().max(f64::MIN_POSITIVE);
        let tol = VALIDITY_TOLERANCE * scale;
        if (self.inertia_cg - self.inertia_cg.transpose()).abs().max() > tol {
            return Err(PropertyError::NotSymmetric);
        }
        let p = self.principal_moments();
        if p[0] < -tol {
            return Err(PropertyError::NotPositive { smallest: p[0] });
        }
        if p[2] > p[0] + p[1] + tol {
            return Err(PropertyError::TriangleInequality { principal: p });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_axis_round_trip_and_point_masses() {
        // Two point masses of 1 kg at x = +-1: about the origin I_yy = I_zz = 2, I_xx = 0.
        let a = RigidBody::from_principal(1.0, Vector3::new(1.0, 0.0, 0.0), [0.0; 3]);
        let b = RigidBody::from_principal(1.0, Vector3::new(-1.0, 0.0, 0.0), [0.0; 3]);
        let c = RigidBody::combine(&[a, b]);
        assert_eq!(c.mass, 2.0);
        assert!(c.cg.norm() < 1e-15);
        assert!(
            (c.inertia_cg - Matrix3::from_diagonal(&Vector3::new(0.0, 2.0, 2.0))).norm() < 1e-12
        );
        // A thin rod is exactly on the triangle boundary: legal.
        assert!(c.validate().is_ok());
        let p = Vector3::new(0.3, -0.2, 0.5);
        let i_p = c.inertia_about(&p);
        let back = RigidBody::from_inertia_about(c.mass, c.cg, p, i_p);
        assert!((back.inertia_cg - c.inertia_cg).norm() < 1e-12);
    }

    #[test]
    fn products_of_inertia_have_the_tensor_sign() {
        // A point mass at (0, 1, 1): tensor entry (y, z) is -m y z.
        let a = RigidBody::from_principal(2.0, Vector3::new(0.0, 1.0, 1.0), [0.0; 3]);
        let i = a.inertia_about(&Vector3::zeros());
        assert!((i[(1, 2)] + 2.0).abs() < 1e-12);
        assert!((i[(0, 0)] - 4.0).abs() < 1e-12);
    }

    #[test]
    fn non_physical_properties_are_typed_errors() {
        let bad = RigidBody::from_principal(1.0, Vector3::zeros(), [1.0, 1.0, 3.0]);
        assert!(matches!(
            bad.validate(),
            Err(PropertyError::TriangleInequality { .. })
        ));
        let neg = RigidBody::from_principal(1.0, Vector3::zeros(), [-1.0, 1.0, 1.0]);
        assert!(matches!(
            neg.validate(),
            Err(PropertyError::NotPositive { .. })
        ));
        let m = RigidBody::from_principal(-1.0, Vector3::zeros(), [1.0, 1.0, 1.0]);
        assert!(matches!(m.validate(), Err(PropertyError::Mass(_))));
        let nan = RigidBody::from_principal(1.0, Vector3::new(f64::NAN, 0.0, 0.0), [1.0; 3]);
        assert!(matches!(nan.validate(), Err(PropertyError::NonFinite(_))));
        // Just beyond the boundary by more than the tolerance is rejected ...
        let over = RigidBody::from_principal(1.0, Vector3::zeros(), [1.0, 1.0, 2.0 + 1e-3]);
        assert!(over.validate().is_err());
        // ... and on it within rounding is accepted.
        let on = RigidBody::from_principal(1.0, Vector3::zeros(), [1.0, 1.0, 2.0 + 1e-9]);
        assert!(on.validate().is_ok());
    }
}
