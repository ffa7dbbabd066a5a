//! Statics (Section IV, Table 7): the thesis's static spring constants, the Newton solve of
//! static equilibrium for given springs, and an honest comparison with Table 7's printed values
//! under several readings of the thesis's computation.

use std::fmt;

use crate::case::{properties, Assumptions, CaseProperties};
use crate::combine::PropertyError;
use crate::data::{HelmetCase, TABLE7};
use crate::units::{m_to_cm, n_m_to_n_cm};
use model::analysis::statics::EquilibriumError;

/// The thesis's static condition for the 1-DOF model,
/// `beta theta_H0 = m_H L_H g sin theta_H0`, solved for beta (N·m/rad).
pub fn static_spring_constant(p: &CaseProperties, g: f64) -> f64 {
    let m = p.head_helmet.mass;
    let th = p.theta_h0;
    // sin(th)/th -> 1 as th -> 0 (an upright CG needs no spring to stand).
    let sinc = if th.abs() < 1e-12 { 1.0 } else { th.sin() / th };
    m * p.len_h * g * sinc
}

/// The 4-DOF static conditions with the thesis's zero-neutral-angle springs at the geometric
/// operating point: from the theta_H equation
/// `beta_thetaH (theta_H0 - theta_N0) = m_H L_H g sin theta_H0`, and then from the theta_N
/// equation `(beta_thetaN + beta_thetaH) theta_N0 - beta_thetaH theta_H0 = (m_N l_N + m_H L_N) g
/// sin theta_N0` (N·m/rad). A negative value means no zero-neutral spring can hold the posture.
pub fn static_spring_constants_4dof(p: &CaseProperties, g: f64) -> (f64, f64) {
    let m = p.head_helmet.mass;
    let rel = p.theta_h0 - p.theta_n0;
    let beta_h = m * p.len_h * g * p.theta_h0.sin() / rel;
    let neck = (p.m_n * p.l_n + m * p.len_n) * g * p.theta_n0.sin();
    let beta_n = (neck + beta_h * rel) / p.theta_n0;
    (beta_h, beta_n)
}

/// Why a statics computation of a case failed.
#[derive(Debug, Clone, PartialEq)]
pub enum StaticsError {
    /// The static equilibrium could not be found.
    Equilibrium(EquilibriumError),
    /// Invalid mass properties.
    Properties(PropertyError),
}

impl fmt::Display for StaticsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StaticsError::Equilibrium(e) => write!(f, "{e}"),
            StaticsError::Properties(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for StaticsError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StaticsError::Equilibrium(e) => Some(e),
            StaticsError::Properties(e) => Some(e),
        }
    }
}

impl From<EquilibriumError> for StaticsError {
    fn from(e: EquilibriumError) -> Self {
        StaticsError::Equilibrium(e)
    }
}

impl From<PropertyError> for StaticsError {
    fn from(e: PropertyError) -> Self {
        StaticsError::Properties(e)
    }
}

/// A reading of how the thesis may have computed its "calculated static values".
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// The stated condition in consistent units: `beta = m_H L_H g sin(theta_H0) / theta_H0`.
    Stated,
    /// The static torque taken as the constant: `beta = m_H L_H g sin(theta_H0)` (N·cm per
    /// radian of a one-radian deflection).
    TorqueOnly,
    /// The 4-DOF condition on the relative angle `theta_H0 - theta_N0`.
    FourDof,
}

impl Reading {
    /// All readings.
    pub const ALL: [Reading; 3] = [Reading::Stated, Reading::TorqueOnly, Reading::FourDof];

    /// Short description.
    pub fn describe(self) -> &'static str {
        match self {
            Reading::Stated => {
                "beta = m_H L_H g sin(theta_H0) / theta_H0 (the stated condition, SI)"
            }
            Reading::TorqueOnly => {
                "beta = m_H L_H g sin(theta_H0) (static torque, no division by theta_H0)"
            }
            Reading::FourDof => {
                "4-DOF: beta_thetaH (theta_H0 - theta_N0) = m_H L_H g sin(theta_H0)"
            }
        }
    }

    /// The spring constant of this reading, N·cm/rad.
    pub fn beta_n_cm(self, p: &CaseProperties, g: f64) -> f64 {
        n_m_to_n_cm(match self {
            Reading::Stated => static_spring_constant(p, g),
            Reading::TorqueOnly => p.head_helmet.mass * p.len_h * g * p.theta_h0.sin(),
            Reading::FourDof => static_spring_constants_4dof(p, g).0,
        })
    }
}

/// One row of the Table 7 comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct Table7Comparison {
    /// Helmet.
    pub case: HelmetCase,
    /// Table 7's treatment.
    pub treatment: &'static str,
    /// Printed static value, N·cm/rad.
    pub printed_static: f64,
    /// Printed dynamic value, N·cm/rad.
    pub printed_dynamic: f64,
    /// `L_H`, cm.
    pub len_h_cm: f64,
    /// `theta_H0`, degrees.
    pub theta_h0_deg: f64,
    /// Computed values under each [`Reading`], N·cm/rad.
    pub computed: Vec<(Reading, f64)>,
    /// The `L_H` (cm) that the stated condition would need to give the printed value.
    pub len_h_needed_cm: f64,
}

/// Table 7's six rows next to the computed static spring constants.
pub fn table7(a: &Assumptions) -> Result<Vec<Table7Comparison>, StaticsError> {
    TABLE7
        .iter()
        .map(|row| {
            let p = properties(row.case, a).map_err(StaticsError::Properties)?;
            let computed = Reading::ALL
                .iter()
                .map(|r| (*r, r.beta_n_cm(&p, a.gravity)))
                .collect();
            let per_length = n_m_to_n_cm(static_spring_constant(&p, a.gravity)) / m_to_cm(p.len_h);
            Ok(Table7Comparison {
                case: row.case,
                treatment: row.treatment,
                printed_static: row.static_n_cm,
                printed_dynamic: row.dynamic_n_cm,
                len_h_cm: m_to_cm(p.len_h),
                theta_h0_deg: p.theta_h0.to_degrees(),
                computed,
                len_h_needed_cm: row.static_n_cm / per_length,
            })
        })
        .collect()
}

/// Root-mean-square of `ln(computed / printed)` over Table 7's rows for one reading (infinite
/// where a computed value is not positive): how well a reading reproduces the table.
pub fn reading_error(rows: &[Table7Comparison], reading: Reading) -> f64 {
    let mut s = 0.0;
    for r in rows {
        let v = r
            .computed
            .iter()
            .find(|(k, _)| *k == reading)
            .map(|(_, v)| *v)
            .unwrap_or(f64::NAN);
        if v.is_nan() || v <= 0.0 {
            return f64::INFINITY;
        }
        s += (v / r.printed_static).ln().powi(2);
    }
    (s / rows.len() as f64).sqrt()
}

/// Per ear-canal shift `(dx, dz)` (cm), the stated static constant of each case (N·cm/rad).
pub type Sensitivity = Vec<((f64, f64), Vec<(HelmetCase, f64)>)>;

/// The stated static constant of every case as the ear-canal point moves by `offsets_cm`
/// (each an (x, z) shift from the assumed location): how the result depends on the assumption.
pub fn ear_canal_sensitivity(
    a: &Assumptions,
    offsets_cm: &[(f64, f64)],
) -> Result<Sensitivity, StaticsError> {
    offsets_cm
        .iter()
        .map(|&(dx, dz)| {
            let mut b = *a;
            b.ear_canal_cm[0] += dx;
            b.ear_canal_cm[2] += dz;
            let row = HelmetCase::ALL
                .iter()
                .map(|&c| {
                    let p = properties(c, &b).map_err(StaticsError::Properties)?;
                    Ok((c, n_m_to_n_cm(static_spring_constant(&p, b.gravity))))
                })
                .collect::<Result<Vec<_>, StaticsError>>()?;
            Ok(((dx, dz), row))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use model::analysis::statics::{static_equilibrium, EquilibriumError};
    use model::models::{HeadNeck4, ThetaH1};
    use nalgebra::SVector;

    #[test]
    fn static_constant_makes_the_geometric_angle_an_equilibrium_of_the_1dof_model() {
        let a = Assumptions::default();
        for c in HelmetCase::ALL {
            let p = properties(c, &a).unwrap();
            let beta = static_spring_constant(&p, a.gravity);
            let params = p.theta_h1(beta, &a);
            let q0 = SVector::<f64, 1>::new(p.theta_h0);
            let r0 = ThetaH1::linearize(&params, &q0).r0[0];
            assert!(r0.abs() < 1e-12, "{c:?}: r0 = {r0}");
        }
    }

    #[test]
    fn newton_finds_the_equilibrium_and_reports_failures() {
        let a = Assumptions::default();
        let p = properties(HelmetCase::Front, &a).unwrap();
        // A spring stiffer than gravity: the equilibrium exists near the geometric angle.
        let params = p.theta_h1(10.0, &a);
        let eq =
            static_equilibrium::<ThetaH1, 1, 2, 3>(&params, SVector::<f64, 1>::new(0.0)).unwrap();
        let th = eq.q[0];
        let m = params.m_h * params.len_h * params.g;
        assert!((10.0 * th - m * th.sin()).abs() < 1e-10);
        // The 4-DOF model with the default springs.
        let p4 = p.head_neck4(10.0, &a);
        let eq4 = static_equilibrium::<HeadNeck4, 4, 3, 6>(&p4, p.operating_point()).unwrap();
        assert!(eq4.residual_norm < 1e-9);
        // Invalid parameters are a typed error.
        let mut bad = params;
        bad.m_h = -1.0;
        assert!(matches!(
            static_equilibrium::<ThetaH1, 1, 2, 3>(&bad, SVector::<f64, 1>::new(0.0)),
            Err(EquilibriumError::Model(_))
        ));
    }

    #[test]
    fn table7_rows_and_readings_are_computed() {
        let a = Assumptions::default();
        let rows = table7(&a).unwrap();
        assert_eq!(rows.len(), 6);
        for r in &rows {
            assert_eq!(r.computed.len(), 3);
            assert!(r.len_h_needed_cm > 0.0);
        }
        // The stated reading is finite; the errors are comparable numbers.
        assert!(reading_error(&rows, Reading::Stated).is_finite());
    }
}
