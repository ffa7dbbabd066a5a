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

/// The documented family of readings of Table 7's "calculated static values" searched by
/// [`table7_family_search`] (issue #11, item 4): `beta = m g d f(theta) * slip`, with `d` the
/// distance from a pivot to a centre of gravity and `theta` the angle of that line from the
/// vertical.
pub mod family {
    use super::*;
    use nalgebra::Vector3;

    /// Which mass.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Mass {
        /// The head alone (Table 5).
        Head,
        /// The helmet alone (Table 6).
        Helmet,
        /// Head and helmet combined.
        Combined,
    }

    /// Which pivot the length is measured from.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Pivot {
        /// The head pivot P (atlanto-occipital joint).
        HeadPivot,
        /// The C7-T1 origin O.
        C7T1,
        /// Table 6's ear-canal reference point (assumed, [`Assumptions::ear_canal_cm`]).
        EarCanal,
    }

    /// The angle factor.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Angle {
        /// `sin(theta) / theta`: the stated condition `beta theta = m g d sin theta`.
        SinOverAngle,
        /// `sin(theta)`: the static torque as the constant.
        Sin,
        /// `cos(theta)`: the gravitational stiffness `m g d cos theta`.
        Cos,
        /// 1: `m g d`.
        One,
    }

    /// A unit slip, as a factor on the N·cm/rad value.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Slip {
        /// None.
        None,
        /// `g` left out (a kgf·cm value read as N·cm): factor `1/g`.
        NoGravity,
        /// A factor 1/100: a value in N·m/rad printed as if in N·cm/rad (or a length in cm
        /// entered where m was meant, and the other way round in the result).
        MetreAsCentimetre,
        /// A factor 100: a length in cm used where m was meant.
        CentimetreAsMetre,
    }

    /// One reading of the family.
    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub struct FamilyReading {
        /// Which mass.
        pub mass: Mass,
        /// To which centre of gravity.
        pub cg: Mass,
        /// From which pivot.
        pub pivot: Pivot,
        /// Angle factor.
        pub angle: Angle,
        /// Unit slip.
        pub slip: Slip,
    }

    /// Every reading of the family: 3 masses x 3 centres of gravity x 3 pivots x 4 angle
    /// factors x 4 unit slips = 432.
    pub fn all() -> Vec<FamilyReading> {
        use Angle::*;
        use Mass::*;
        let masses = [Head, Helmet, Combined];
        let pivots = [Pivot::HeadPivot, Pivot::C7T1, Pivot::EarCanal];
        let angles = [SinOverAngle, Sin, Cos, One];
        let slips = [
            Slip::None,
            Slip::NoGravity,
            Slip::MetreAsCentimetre,
            Slip::CentimetreAsMetre,
        ];
        let mut out = Vec::new();
        for mass in masses {
            for cg in masses {
                for pivot in pivots {
                    for angle in angles {
                        for slip in slips {
                            out.push(FamilyReading {
                                mass,
                                cg,
                                pivot,
                                angle,
                                slip,
                            });
                        }
                    }
                }
            }
        }
        out
    }

    fn body(p: &CaseProperties, m: Mass) -> &crate::combine::RigidBody {
        match m {
            Mass::Head => &p.head,
            Mass::Helmet => &p.helmet,
            Mass::Combined => &p.head_helmet,
        }
    }

    impl FamilyReading {
        /// Short description, e.g. `m_combined g |P->CG_combined| sin/theta`.
        pub fn describe(&self) -> String {
            let name = |m: Mass| match m {
                Mass::Head => "head",
                Mass::Helmet => "helmet",
                Mass::Combined => "combined",
            };
            let pivot = match self.pivot {
                Pivot::HeadPivot => "P",
                Pivot::C7T1 => "O",
                Pivot::EarCanal => "ear canal",
            };
            let angle = match self.angle {
                Angle::SinOverAngle => " sin(theta)/theta",
                Angle::Sin => " sin(theta)",
                Angle::Cos => " cos(theta)",
                Angle::One => "",
            };
            let slip = match self.slip {
                Slip::None => "",
                Slip::NoGravity => ", g left out",
                Slip::MetreAsCentimetre => ", /100",
                Slip::CentimetreAsMetre => ", x100",
            };
            format!(
                "m_{} g d(|{pivot} -> CG {}|){angle}{slip}",
                name(self.mass),
                name(self.cg)
            )
        }

        /// The value for a case, N·cm/rad.
        pub fn beta_n_cm(&self, p: &CaseProperties, a: &Assumptions) -> f64 {
            let g = a.gravity;
            let from = match self.pivot {
                Pivot::HeadPivot => p.pivot,
                Pivot::C7T1 => Vector3::zeros(),
                Pivot::EarCanal => Vector3::from(a.ear_canal_cm.map(crate::units::cm_to_m)),
            };
            let d = body(p, self.cg).cg - from;
            let len = d.norm();
            let horizontal = (d.x * d.x + d.y * d.y).sqrt() * if d.x < 0.0 { -1.0 } else { 1.0 };
            let theta = horizontal.atan2(d.z);
            let f = match self.angle {
                Angle::SinOverAngle => {
                    if theta == 0.0 {
                        1.0
                    } else {
                        theta.sin() / theta
                    }
                }
                Angle::Sin => theta.sin(),
                Angle::Cos => theta.cos(),
                Angle::One => 1.0,
            };
            let slip = match self.slip {
                Slip::None => 1.0,
                Slip::NoGravity => 1.0 / g,
                Slip::MetreAsCentimetre => 0.01,
                Slip::CentimetreAsMetre => 100.0,
            };
            n_m_to_n_cm(body(p, self.mass).mass * g * len * f) * slip
        }
    }

    /// One reading's fit to Table 7's six printed static values.
    #[derive(Debug, Clone, PartialEq)]
    pub struct FamilyFit {
        /// The reading.
        pub reading: FamilyReading,
        /// RMS of `ln(computed / printed)` over the six rows (infinite if a value is not
        /// positive).
        pub rms: f64,
        /// The computed values, N·cm/rad, in Table 7's order.
        pub values: Vec<f64>,
    }

    /// Every reading of [`all`] fitted to Table 7, best first.
    pub fn table7_family_search(a: &Assumptions) -> Result<Vec<FamilyFit>, StaticsError> {
        let props: Vec<CaseProperties> = TABLE7
            .iter()
            .map(|r| properties(r.case, a).map_err(StaticsError::Properties))
            .collect::<Result<_, _>>()?;
        let mut fits: Vec<FamilyFit> = all()
            .into_iter()
            .map(|reading| {
                let values: Vec<f64> = props.iter().map(|p| reading.beta_n_cm(p, a)).collect();
                let rms = if values.iter().all(|v| *v > 0.0 && v.is_finite()) {
                    let s: f64 = values
                        .iter()
                        .zip(&TABLE7)
                        .map(|(v, r)| (v / r.static_n_cm).ln().powi(2))
                        .sum();
                    (s / values.len() as f64).sqrt()
                } else {
                    f64::INFINITY
                };
                FamilyFit {
                    reading,
                    rms,
                    values,
                }
            })
            .collect();
        fits.sort_by(|x, y| x.rms.total_cmp(&y.rms));
        Ok(fits)
    }

    #[cfg(test)]
    mod tests {
        use super::*;

        #[test]
        fn the_family_contains_the_stated_condition_and_the_search_ranks_it() {
            let a = Assumptions::default();
            let stated = FamilyReading {
                mass: Mass::Combined,
                cg: Mass::Combined,
                pivot: Pivot::HeadPivot,
                angle: Angle::SinOverAngle,
                slip: Slip::None,
            };
            assert_eq!(all().len(), 432);
            let p = properties(HelmetCase::Front, &a).unwrap();
            let v = stated.beta_n_cm(&p, &a);
            let expected = Reading::Stated.beta_n_cm(&p, a.gravity);
            assert!((v - expected).abs() < 1e-9 * expected, "{v} vs {expected}");
            let fits = table7_family_search(&a).unwrap();
            assert_eq!(fits.len(), 432);
            assert!(fits.windows(2).all(|w| w[0].rms <= w[1].rms));
            let rows = table7(&a).unwrap();
            let own = fits.iter().find(|f| f.reading == stated).unwrap();
            assert!((own.rms - reading_error(&rows, Reading::Stated)).abs() < 1e-9);
        }
    }
}
