//! A helmet case of the thesis as model parameters: Table 5's aviator plus one of Table 6's
//! helmets, combined into one head/helmet body, with every assumption the thesis leaves open
//! stated in [`Assumptions`] (documented, overridable, never hidden).

use nalgebra::{Matrix3, SVector, Vector3};

use crate::combine::{PropertyError, RigidBody};
use crate::data::{Aviator, HelmetCase, AVIATOR_50TH};
use crate::units::{cm_to_m, kg_cm2_to_kg_m2, m_to_cm, STANDARD_GRAVITY};
use model::models::{
    HeadNeck4ExactParameters, HeadNeck4Parameters, HeadNeck6Parameters, ThetaH1Parameters,
};

/// What the thesis does not state, with the defaults used here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Assumptions {
    /// Location of Table 6's ear-canal reference point in Table 5's frame (cm, relative to the
    /// C7-T1 junction). The thesis does not give it. Default: 1.0 cm behind and 2.5 cm below
    /// the head CG, i.e. (1.4, 0, 12.7) cm: cadaver studies of the head place its CG a little
    /// anterior and a few centimetres superior to the ear canal (e.g. Beier et al. 1980, the
    /// coordinate system of Thomas 1972 through the external auditory meati). How results
    /// depend on this choice is reported by the statics sweep (`statics::ear_canal_sensitivity`).
    pub ear_canal_cm: [f64; 3],
    /// Use Table 5's neck inertias (about the neck CG) as `I^O`; the thesis set the neck's
    /// inertia to zero (Section II). Default: true (the data exist; set false to follow the
    /// thesis).
    pub neck_inertia: bool,
    /// Neck flexion spring `beta_thetaN` (N·m/rad); the thesis gives none. Default 20 N·m/rad:
    /// about three times the neck's gravitational stiffness `(m_N l_N + m_H L_N) g` ~ 7 N·m/rad,
    /// so that the neck is stable and the theta_H-dominated head mode is the one the thesis
    /// studies.
    pub beta_theta_n: f64,
    /// Neck axial-rotation spring `beta_phiN` (N·m/rad). Default 5 N·m/rad (order of measured
    /// axial neck stiffness; the thesis gives none).
    pub beta_phi_n: f64,
    /// Head axial-rotation spring `beta_phiH` (N·m/rad). Default 2 N·m/rad.
    pub beta_phi_h: f64,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
}

impl Default for Assumptions {
    fn default() -> Self {
        Assumptions {
            ear_canal_cm: [1.4, 0.0, 12.7],
            neck_inertia: true,
            beta_theta_n: 20.0,
            beta_phi_n: 5.0,
            beta_phi_h: 2.0,
            gravity: STANDARD_GRAVITY,
        }
    }
}

/// The geometry and mass properties of one case, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseProperties {
    /// Which helmet.
    pub case: HelmetCase,
    /// The helmet alone (CG and inertia about its own CG, in Table 5's frame).
    pub helmet: RigidBody,
    /// The head alone.
    pub head: RigidBody,
    /// Head and helmet combined.
    pub head_helmet: RigidBody,
    /// Inertia of the combined body about the pivot P (parallel-axis theorem), kg·m².
    pub inertia_at_pivot: Matrix3<f64>,
    /// The pivot P, m.
    pub pivot: Vector3<f64>,
    /// `L_H`: distance from P to the combined CG, m.
    pub len_h: f64,
    /// `theta_H0`: angle of P->CG from the vertical, rad (positive forward; signed for a
    /// mid-sagittal CG).
    pub theta_h0: f64,
    /// `phi_H0`: azimuth of P->CG about the vertical, rad (0 for a mid-sagittal CG).
    pub phi_h0: f64,
    /// `L_N`: neck rod length O->P, m.
    pub len_n: f64,
    /// `theta_N0`: angle of O->P from the vertical, rad.
    pub theta_n0: f64,
    /// `l_N`: distance from O to the neck mass (projection of the neck CG on the rod), m.
    pub l_n: f64,
    /// Neck mass, kg.
    pub m_n: f64,
    /// Neck inertia about its CG, kg·m².
    pub neck_inertia: Matrix3<f64>,
}

fn vec_cm(v: [f64; 3]) -> Vector3<f64> {
    Vector3::new(cm_to_m(v[0]), cm_to_m(v[1]), cm_to_m(v[2]))
}

/// Length, polar angle from the vertical and azimuth of `d`. A point in the mid-sagittal plane
/// (`y = 0`) gets `phi = 0` and a signed `theta` (negative behind the pivot) rather than
/// `phi = pi`, so the operating point stays in the plane the thesis studies.
fn spherical(d: &Vector3<f64>) -> (f64, f64, f64) {
    let len = d.norm();
    if d.y == 0.0 {
        return (len, d.x.atan2(d.z), 0.0);
    }
    let horizontal = (d.x * d.x + d.y * d.y).sqrt();
    (len, horizontal.atan2(d.z), d.y.atan2(d.x))
}

/// Properties of a helmet case of Table 6 on Table 5's aviator.
pub fn properties(case: HelmetCase, a: &Assumptions) -> Result<CaseProperties, PropertyError> {
    properties_for(&AVIATOR_50TH, case, a)
}

/// Properties for a given aviator (Table 5 layout) and helmet case.
pub fn properties_for(
    av: &Aviator,
    case: HelmetCase,
    a: &Assumptions,
) -> Result<CaseProperties, PropertyError> {
    properties_with(av, &case.helmet(), a)
}

/// Properties for a given aviator and helmet data (Table 6 layout, e.g. from a parameter file).
pub fn properties_with(
    av: &Aviator,
    h: &crate::data::Helmet,
    a: &Assumptions,
) -> Result<CaseProperties, PropertyError> {
    let case = h.case;
    let ear = vec_cm(a.ear_canal_cm);
    let helmet_cg = ear + vec_cm(h.cg_cm);
    let i_ear = Matrix3::from_diagonal(&Vector3::from(h.inertia_kg_cm2.map(kg_cm2_to_kg_m2)));
    let helmet = RigidBody::from_inertia_about(h.mass_kg, helmet_cg, ear, i_ear);
    helmet.validate().map_err(|e| match e {
        PropertyError::TriangleInequality { .. } | PropertyError::NotPositive { .. } => {
            PropertyError::HelmetAboutEarCanal {
                case: case.name(),
                inner: Box::new(e),
            }
        }
        other => other,
    })?;
    let head = RigidBody::from_principal(
        av.head.mass_kg,
        vec_cm(av.head.location_cm),
        av.head.inertia_kg_cm2.map(kg_cm2_to_kg_m2),
    );
    head.validate()?;
    let head_helmet = RigidBody::combine(&[head, helmet]);
    head_helmet.validate()?;
    let pivot = vec_cm(av.pivot_cm);
    let (len_h, theta_h0, phi_h0) = spherical(&(head_helmet.cg - pivot));
    let (len_n, theta_n0, _) = spherical(&pivot);
    if len_n.is_nan() || len_n <= 0.0 {
        return Err(PropertyError::NonFinite(
            "the neck rod (the pivot P coincides with the C7-T1 origin O)",
        ));
    }
    for (segment, above) in [
        ("head/helmet CG", head_helmet.cg.z - pivot.z),
        ("head pivot P (the top of the neck)", pivot.z),
    ] {
        if above <= 0.0 {
            return Err(PropertyError::Hanging {
                segment,
                drop_cm: m_to_cm(-above),
            });
        }
    }
    RigidBody::from_principal(
        av.neck.mass_kg,
        vec_cm(av.neck.location_cm),
        av.neck.inertia_kg_cm2.map(kg_cm2_to_kg_m2),
    )
    .validate()?;
    let neck_cg = vec_cm(av.neck.location_cm);
    let l_n = neck_cg.dot(&pivot) / len_n;
    let neck_inertia = if a.neck_inertia {
        Matrix3::from_diagonal(&Vector3::from(av.neck.inertia_kg_cm2.map(kg_cm2_to_kg_m2)))
    } else {
        Matrix3::zeros()
    };
    Ok(CaseProperties {
        case,
        helmet,
        head,
        head_helmet,
        inertia_at_pivot: head_helmet.inertia_about(&pivot),
        pivot,
        len_h,
        theta_h0,
        phi_h0,
        len_n,
        theta_n0,
        l_n,
        m_n: av.neck.mass_kg,
        neck_inertia,
    })
}

impl CaseProperties {
    /// HeadNeck4 parameters with the head flexion spring `beta_theta_h` (N·m/rad). `I^P` is the
    /// combined inertia about the combined CG (the reading that ONEEQ.FOR's
    /// `A22 = MH*LH**2 + IYYP` implies), `I^O` the neck's about its CG; products of inertia
    /// enter as `I_yz = -(tensor)_yz`.
    #[allow(clippy::needless_update)]
    pub fn head_neck4(&self, beta_theta_h: f64, a: &Assumptions) -> HeadNeck4Parameters {
        let ip = &self.head_helmet.inertia_cg;
        let io = &self.neck_inertia;
        HeadNeck4Parameters {
            m_n: self.m_n,
            m_h: self.head_helmet.mass,
            l_n: self.l_n,
            len_n: self.len_n,
            len_h: self.len_h,
            i_yy_o: io[(1, 1)],
            i_yz_o: -io[(1, 2)],
            i_zz_o: io[(2, 2)],
            i_yy_p: ip[(1, 1)],
            i_yz_p: -ip[(1, 2)],
            i_zz_p: ip[(2, 2)],
            beta_theta_n: a.beta_theta_n,
            beta_theta_h,
            beta_phi_n: a.beta_phi_n,
            beta_phi_h: a.beta_phi_h,
            g: a.gravity,
            // Every value is given; the base sets any parameter added later with a default.
            ..model::models::HeadNeck4Required {}.into()
        }
    }

    /// ThetaH1 parameters (the 1-DOF model of Section III) with spring `beta_theta_h` (N·m/rad).
    #[allow(clippy::needless_update)]
    pub fn theta_h1(&self, beta_theta_h: f64, a: &Assumptions) -> ThetaH1Parameters {
        ThetaH1Parameters {
            m_h: self.head_helmet.mass,
            len_h: self.len_h,
            i_yy_p: self.head_helmet.inertia_cg[(1, 1)],
            beta_theta_h,
            g: a.gravity,
            // Every value is given; the base sets any parameter added later with a default.
            ..model::models::ThetaH1Required {}.into()
        }
    }

    /// The geometric operating point of HeadNeck6, `(theta_N0, phi_N0, psi_N0, theta_H0,
    /// phi_H0, psi_H0)`: with the sequence `Rz(phi) Ry(theta) Rx(psi)` the head rod's direction
    /// `(cos psi sin theta, -sin psi, cos psi cos theta)` reaches the CG with `phi_H0 = 0`, a
    /// sagittal angle `theta_H0 = atan2(dx, dz)` and a lateral angle `psi_H0 = -asin(dy / L_H)`
    /// (the side helmet leans the head to the left by a negative psi), so no spherical
    /// azimuth is needed.
    pub fn operating_point6(&self) -> SVector<f64, 6> {
        let d = self.head_helmet.cg - self.pivot;
        let theta_h = d.x.atan2(d.z);
        let psi_h = if self.len_h > 0.0 {
            -(d.y / self.len_h).asin()
        } else {
            0.0
        };
        SVector::<f64, 6>::from_column_slice(&[self.theta_n0, 0.0, 0.0, theta_h, 0.0, psi_h])
    }

    /// Inertia tensors (neck, head/helmet) in the segments' body axes at the geometric posture:
    /// `R0^T I R0` with `R0 = Ry(theta0) Rx(psi0)`.
    fn body_inertias(&self) -> (Matrix3<f64>, Matrix3<f64>) {
        let q = self.operating_point6();
        let rot = |theta: f64, psi: f64| {
            let ry = nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), theta);
            let rx = nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), psi);
            (ry * rx).into_inner()
        };
        let rn = rot(q[0], q[2]);
        let rh = rot(q[3], q[5]);
        (
            rn.transpose() * self.neck_inertia * rn,
            rh.transpose() * self.head_helmet.inertia_cg * rh,
        )
    }

    /// HeadNeck6 parameters: the inertias in body axes, the lateral springs equal to the
    /// flexion springs (an isotropic joint, for lack of data: `beta_psiN = beta_thetaN`,
    /// `beta_psiH = beta_thetaH`).
    #[allow(clippy::needless_update)]
    pub fn head_neck6(&self, beta_theta_h: f64, a: &Assumptions) -> HeadNeck6Parameters {
        let (n, h) = self.body_inertias();
        HeadNeck6Parameters {
            m_n: self.m_n,
            m_h: self.head_helmet.mass,
            l_n: self.l_n,
            len_n: self.len_n,
            len_h: self.len_h,
            i_xx_n: n[(0, 0)],
            i_yy_n: n[(1, 1)],
            i_zz_n: n[(2, 2)],
            i_xy_n: -n[(0, 1)],
            i_xz_n: -n[(0, 2)],
            i_yz_n: -n[(1, 2)],
            i_xx_h: h[(0, 0)],
            i_yy_h: h[(1, 1)],
            i_zz_h: h[(2, 2)],
            i_xy_h: -h[(0, 1)],
            i_xz_h: -h[(0, 2)],
            i_yz_h: -h[(1, 2)],
            beta_theta_n: a.beta_theta_n,
            beta_phi_n: a.beta_phi_n,
            beta_psi_n: a.beta_theta_n,
            beta_theta_h,
            beta_phi_h: a.beta_phi_h,
            beta_psi_h: beta_theta_h,
            g: a.gravity,
            // Every value is given; the base sets any parameter added later with a default.
            ..model::models::HeadNeck6Required {}.into()
        }
    }

    /// HeadNeck4Exact parameters (HeadNeck6's without the lateral springs).
    #[allow(clippy::needless_update)]
    pub fn head_neck4_exact(&self, beta_theta_h: f64, a: &Assumptions) -> HeadNeck4ExactParameters {
        let p = self.head_neck6(beta_theta_h, a);
        HeadNeck4ExactParameters {
            m_n: p.m_n,
            m_h: p.m_h,
            l_n: p.l_n,
            len_n: p.len_n,
            len_h: p.len_h,
            i_xx_n: p.i_xx_n,
            i_yy_n: p.i_yy_n,
            i_zz_n: p.i_zz_n,
            i_xy_n: p.i_xy_n,
            i_xz_n: p.i_xz_n,
            i_yz_n: p.i_yz_n,
            i_xx_h: p.i_xx_h,
            i_yy_h: p.i_yy_h,
            i_zz_h: p.i_zz_h,
            i_xy_h: p.i_xy_h,
            i_xz_h: p.i_xz_h,
            i_yz_h: p.i_yz_h,
            beta_theta_n: p.beta_theta_n,
            beta_phi_n: p.beta_phi_n,
            beta_theta_h: p.beta_theta_h,
            beta_phi_h: p.beta_phi_h,
            g: p.g,
            // Every value is given; the base sets any parameter added later with a default.
            ..model::models::HeadNeck4ExactRequired {}.into()
        }
    }

    /// The geometric operating point `(theta_N0, phi_N0, theta_H0, phi_H0)` of HeadNeck4 (and of
    /// HeadNeck4Exact, whose `Rz(phi) Ry(theta)` points a rod along the same spherical angles).
    pub fn operating_point(&self) -> SVector<f64, 4> {
        SVector::<f64, 4>::new(self.theta_n0, 0.0, self.theta_h0, self.phi_h0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::m_to_cm;

    #[test]
    fn degenerate_neck_geometry_is_a_typed_error() {
        use crate::data::AVIATOR_50TH;
        let a = Assumptions::default();
        let h = HelmetCase::Center.helmet();
        let mut av = AVIATOR_50TH;
        av.pivot_cm = [0.0; 3];
        let e = properties_with(&av, &h, &a).unwrap_err();
        assert!(e.to_string().contains("neck rod"), "{e}");
        let mut av = AVIATOR_50TH;
        av.neck.mass_kg = -1.0;
        assert!(properties_with(&av, &h, &a).is_err());
    }

    #[test]
    fn a_hanging_head_or_neck_is_a_typed_error() {
        use crate::data::AVIATOR_50TH;
        let a = Assumptions::default();
        let h = HelmetCase::Center.helmet();
        // The head's CG 30 cm lower: the combined CG falls below the head pivot.
        let mut av = AVIATOR_50TH;
        av.head.location_cm[2] -= 30.0;
        let e = properties_with(&av, &h, &a).unwrap_err();
        assert!(
            matches!(e, PropertyError::Hanging { segment: "head/helmet CG", drop_cm } if drop_cm > 0.0),
            "{e}"
        );
        assert!(e.to_string().contains("below its pivot"), "{e}");
        // The head pivot below C7-T1.
        let mut av = AVIATOR_50TH;
        av.pivot_cm[2] = -av.pivot_cm[2];
        let e = properties_with(&av, &h, &a).unwrap_err();
        assert!(e.to_string().contains("head pivot P"), "{e}");
        // Every thesis case stands upright.
        for c in HelmetCase::ALL {
            assert!(properties(c, &a).is_ok(), "{c:?}");
        }
    }

    #[test]
    fn center_helmet_combination_by_hand() {
        let a = Assumptions::default();
        let p = properties(HelmetCase::Center, &a).unwrap();
        // Combined mass and CG: (4.24 * (2.4, 15.2) + 2.04 * (1.4, 12.7)) / 6.28 cm.
        let total = 4.24 + 2.04;
        assert!((p.head_helmet.mass - total).abs() < 1e-12);
        let x = (4.24 * 2.4 + 2.04 * 1.4) / total;
        let z = (4.24 * 15.2 + 2.04 * 12.7) / total;
        assert!((m_to_cm(p.head_helmet.cg.x) - x).abs() < 1e-9);
        assert!((m_to_cm(p.head_helmet.cg.z) - z).abs() < 1e-9);
        // L_H and theta_H0 from P = (2.0, 11.0) cm.
        let (dx, dz) = (x - 2.0, z - 11.0);
        assert!((m_to_cm(p.len_h) - (dx * dx + dz * dz).sqrt()).abs() < 1e-9);
        assert!((p.theta_h0 - dx.atan2(dz)).abs() < 1e-12);
        assert_eq!(p.phi_h0, 0.0);
        // Neck rod O -> P.
        assert!((m_to_cm(p.len_n) - (4.0f64 + 121.0).sqrt()).abs() < 1e-9);
        assert!((m_to_cm(p.l_n) - (1.1 * 2.0 + 5.0 * 11.0) / 125f64.sqrt()).abs() < 1e-9);
    }

    #[test]
    fn helmet_inertia_is_shifted_from_the_ear_canal_point_to_its_cg() {
        let a = Assumptions::default();
        let p = properties(HelmetCase::High, &a).unwrap();
        // High helmet: CG 2 cm above the ear canal; about its own CG I_xx and I_yy drop by
        // m d^2 = 2.04 * 4 kg cm^2, I_zz is unchanged.
        let i = p.helmet.inertia_cg * 1e4;
        assert!((i[(0, 0)] - (310.0 - 8.16)).abs() < 1e-9);
        assert!((i[(1, 1)] - (14.0 - 8.16)).abs() < 1e-9);
        assert!((i[(2, 2)] - 296.0).abs() < 1e-9);
        // Still on the triangle boundary (a planar distribution), and legal.
        assert!(p.helmet.validate().is_ok());
    }

    #[test]
    fn every_case_is_physical_and_side_helmet_tilts_sideways() {
        let a = Assumptions::default();
        for c in HelmetCase::ALL {
            let p = properties(c, &a).unwrap();
            assert!(p.head_helmet.validate().is_ok(), "{c:?}");
            assert!(p.len_h > 0.0 && p.len_h < 0.1);
        }
        let side = properties(HelmetCase::Side, &a).unwrap();
        assert!(side.phi_h0 > 0.0, "CG to the left gives a positive azimuth");
        let params = side.head_neck4(1.5, &a);
        assert!(
            params.i_yz_p != 0.0,
            "a lateral CG offset creates a product of inertia"
        );
    }
}

#[cfg(test)]
mod ear_canal_tests {
    use super::*;

    /// The trial's `helmets.center.cg_cm = [-1, -1, -1]`: the moments about the ear canal,
    /// moved to a CG that far away, break the triangle inequality; the error says where the
    /// moments were given and which fields to check.
    #[test]
    fn a_helmet_cg_too_far_from_the_ear_canal_names_the_assumption() {
        let mut h = HelmetCase::Center.helmet();
        h.cg_cm = [-1.0, -1.0, -1.0];
        let e = properties_with(&AVIATOR_50TH, &h, &Assumptions::default()).unwrap_err();
        assert!(
            matches!(e, PropertyError::HelmetAboutEarCanal { .. }),
            "{e:?}"
        );
        let text = e.to_string();
        assert!(
            text.contains("given about the ear canal")
                && text.contains("helmets.center.cg_cm")
                && text.contains("kg*cm^2"),
            "{text}"
        );
    }
}
