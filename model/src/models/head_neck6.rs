//! The 6-DOF head-neck model with lateral bending (the thesis's Section V recommendation), and
//! the 4-DOF model with the same exact kinematics that it reduces to.

use crate::lagrangian;

lagrangian! {
    /// Six-degree-of-freedom head-neck-helmet model: the thesis's recommendation (Section V,
    /// "Change of coordinate system") to add a rotation about the x axis at both pivots, so that
    /// lateral (side-to-side) bending is represented.
    ///
    /// Each segment is oriented by the rotation sequence `R = Rz(phi) Ry(theta) Rx(psi)`
    /// (body to moving frame): with `psi = 0` its axis `R e_z` is the thesis's link direction
    /// `(sin theta cos phi, sin theta sin phi, cos theta)`, and the sequence is regular in the
    /// upright posture (singular only at theta = 90 degrees). Angular velocities are derived
    /// from the orientation (`omega_body(R)`, exact), not the thesis's simplified `(0, theta',
    /// phi')`; the neck and the combined head/helmet carry full inertia tensors about their CGs
    /// in their body axes (products of inertia included); springs act on the neck angles and on
    /// the head-to-neck differences of all three angles; gravity and base excitation as in
    /// HeadNeck4.
    ///
    /// Defaults: the center helmet of the case study, as HeadNeck4's (Table 5's aviator with
    /// Table 6's center helmet under `thesis::case::Assumptions`' defaults), with the inertias
    /// in the segments' body axes at the geometric posture, the lateral springs equal to the
    /// flexion springs (an isotropic joint, for lack of data), this model's own head spring for
    /// head bobbing at 5 Hz, and the geometric posture as the operating point (a test in
    /// `model/thesis` holds every value to the thesis layer's computation).
    pub HeadNeck6 {
        coordinates {
            /// Neck flexion-extension (about y).
            theta_n [rad] tex r"\theta_N",
            /// Neck axial rotation (about z).
            phi_n [rad] tex r"\phi_N",
            /// Neck lateral bending (about x).
            psi_n [rad] tex r"\psi_N",
            /// Head flexion-extension.
            theta_h [rad] tex r"\theta_H",
            /// Head axial rotation.
            phi_h [rad] tex r"\phi_H",
            /// Head lateral bending.
            psi_h [rad] tex r"\psi_H",
        }
        parameters {
            /// Neck point mass.
            ///
            /// Default: Table 5's neck, 1.06 kg.
            m_n [kg] >= 0 = 1.06 tex "m_N",
            /// Combined head and helmet mass.
            ///
            /// Default: Table 5's head (4.24 kg) with Table 6's center helmet (2.04 kg).
            m_h [kg] > 0 = 6.28 tex "m_H",
            /// Distance from O to the neck mass.
            ///
            /// Default: Table 5's neck CG projected on the rod O-P, as HeadNeck4's `l_n`.
            l_n [m] >= 0 = 0.05116123532519519 tex "l_N",
            /// Neck rod, O to P.
            ///
            /// Default: Table 5's pivot P, as HeadNeck4's `len_n`.
            len_n [m] >= 0 = 0.11180339887498948 tex "L_N",
            /// Head rod, P to the head/helmet CG.
            ///
            /// Default: P to the center helmet's combined CG, as HeadNeck4's `len_h`.
            len_h [m] >= 0 = 0.0338873167620593 tex "L_H",
            /// Neck inertia about its CG, body axes: I_xx.
            ///
            /// Default: Table 5's neck inertia (17, 21, 26 kg·cm² about its CG, used as
            /// `Assumptions::neck_inertia` says) in the neck's body axes at the posture,
            /// `R0^T I R0` with `R0 = Ry(theta_N0)`; so are the other neck inertias.
            i_xx_n [kg * m^2] >= 0 = 0.0017288000000000002,
            /// Neck I_yy.
            ///
            /// Default: Table 5's 21 kg·cm² (a rotation about y leaves it).
            i_yy_n [kg * m^2] >= 0 = 0.0021000000000000003,
            /// Neck I_zz.
            ///
            /// Default: Table 5's neck inertia in body axes, as `i_xx_n`.
            i_zz_n [kg * m^2] >= 0 = 0.0025712,
            /// Neck product of inertia I_xy.
            ///
            /// Default: 0 (the neck is mid-sagittal).
            i_xy_n [kg * m^2] = 0,
            /// Neck I_xz.
            ///
            /// Default: the product that the rotation to body axes brings, as `i_xx_n`.
            i_xz_n [kg * m^2] = 0.0001584,
            /// Neck I_yz.
            ///
            /// Default: 0 (the neck is mid-sagittal).
            i_yz_n [kg * m^2] = 0,
            /// Head/helmet inertia about its CG, body axes: I_xx.
            ///
            /// Default: Table 5's head and Table 6's center helmet combined about the joint CG
            /// (as HeadNeck4's `I^P`), in the head's body axes at the posture, `R0^T I R0` with
            /// `R0 = Ry(theta_H0)`; so are the other head/helmet inertias.
            i_xx_h [kg * m^2] >= 0 = 0.05547067579551172,
            /// Head/helmet I_yy.
            ///
            /// Default: the combined inertia, as HeadNeck4's `i_yy_p`.
            i_yy_h [kg * m^2] >= 0 = 0.028798560509554143,
            /// Head/helmet I_zz.
            ///
            /// Default: the combined inertia in body axes, as `i_xx_h`.
            i_zz_h [kg * m^2] >= 0 = 0.04442788471404243,
            /// Head/helmet I_xy.
            ///
            /// Default: 0 (the center helmet's CG is mid-sagittal).
            i_xy_h [kg * m^2] = 0,
            /// Head/helmet I_xz.
            ///
            /// Default: the product that the rotation to body axes brings, as `i_xx_h`.
            i_xz_h [kg * m^2] = 9.956954244350622e-5,
            /// Head/helmet I_yz.
            ///
            /// Default: 0 (the center helmet's CG is mid-sagittal).
            i_yz_h [kg * m^2] = 0,
            /// Neck flexion spring.
            ///
            /// Default: `Assumptions::beta_theta_n`, 20 N·m/rad (the thesis gives none).
            beta_theta_n [N * m / rad] >= 0 = 20,
            /// Neck axial spring.
            ///
            /// Default: `Assumptions::beta_phi_n`, 5 N·m/rad (the thesis gives none).
            beta_phi_n [N * m / rad] >= 0 = 5,
            /// Neck lateral-bending spring.
            ///
            /// Default: the neck flexion spring, 20 N·m/rad (an isotropic joint, for lack of
            /// data).
            beta_psi_n [N * m / rad] >= 0 = 20,
            /// Head flexion spring (on theta_H - theta_N).
            ///
            /// Default: the spring that puts this model's head-bobbing mode at 5 Hz (Section
            /// IV) for the center helmet at the geometric posture
            /// (`thesis::study::tuned_case`).
            beta_theta_h [N * m / rad] >= 0 = 13.544898849299548,
            /// Head axial spring (on phi_H - phi_N).
            ///
            /// Default: `Assumptions::beta_phi_h`, 2 N·m/rad (the thesis gives none).
            beta_phi_h [N * m / rad] >= 0 = 2,
            /// Head lateral-bending spring (on psi_H - psi_N).
            ///
            /// Default: the head flexion spring (an isotropic joint, for lack of data).
            beta_psi_h [N * m / rad] >= 0 = 13.544898849299548,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (`Assumptions::gravity`).
            g [m / s^2] >= 0 = 9.80665,
        }
        // The center helmet's geometric posture: theta_N0 is the angle of O-P from the
        // vertical, theta_H0 that of P-CG; the mid-sagittal CG needs no azimuth and no lateral
        // angle.
        operating_point { theta_n = 0.17985349979247828, theta_h = 0.022180982801775637 }
        excitation {
            /// Base displacement forward.
            x [m],
            /// Base displacement to the left.
            y [m],
            /// Base displacement up.
            z [m],
        }
        let base = [x, y, z];
        let rot_n = rot_z(phi_n) * rot_y(theta_n) * rot_x(psi_n);
        let rot_h = rot_z(phi_h) * rot_y(theta_h) * rot_x(psi_h);
        let e_n = rot_n * [0, 0, 1];
        let e_h = rot_h * [0, 0, 1];
        let r_n = base + l_n * e_n;
        let r_p = base + len_n * e_n;
        let r_h = r_p + len_h * e_h;
        let w_n = omega_body(rot_n);
        let w_h = omega_body(rot_h);
        let inertia_n = inertia(i_xx_n, i_yy_n, i_zz_n, i_xy_n, i_xz_n, i_yz_n);
        let inertia_h = inertia(i_xx_h, i_yy_h, i_zz_h, i_xy_h, i_xz_h, i_yz_h);
        kinetic = m_n / 2 * dot(dt(r_n), dt(r_n)) + m_h / 2 * dot(dt(r_h), dt(r_h))
            + dot(w_n, inertia_n * w_n) / 2 + dot(w_h, inertia_h * w_h) / 2;
        potential = beta_theta_n / 2 * theta_n^2 + beta_phi_n / 2 * phi_n^2 + beta_psi_n / 2 * psi_n^2
            + beta_theta_h / 2 * (theta_h - theta_n)^2 + beta_phi_h / 2 * (phi_h - phi_n)^2
            + beta_psi_h / 2 * (psi_h - psi_n)^2
            + m_n * g * r_n.z + m_h * g * r_h.z;
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        outputs {
            /// Absolute position of the head/helmet CG.
            head [m] = r_h,
            /// Absolute position of the head pivot P.
            pivot [m] = r_p,
        }
    }
}

lagrangian! {
    /// HeadNeck6 with the lateral angles removed: the thesis's four coordinates with the same
    /// exact kinematics (orientation `Rz(phi) Ry(theta)`, angular velocity from it, full inertia
    /// tensors). HeadNeck6 reduces to this model when psi_N = psi_H = 0 are held (tested); its
    /// difference from HeadNeck4 is the thesis's simplified angular velocity (0, theta', phi').
    ///
    /// Defaults: HeadNeck6's center helmet without the lateral springs, with this model's own
    /// head spring for head bobbing at 5 Hz (`thesis::helmet_study::
    /// head_neck4_exact_beta_for_frequency`) and the geometric posture as the operating point
    /// (a test in `model/thesis` holds every value to the thesis layer's computation).
    pub HeadNeck4Exact {
        coordinates {
            /// Neck flexion-extension.
            theta_n [rad] tex r"\theta_N",
            /// Neck axial rotation.
            phi_n [rad] tex r"\phi_N",
            /// Head flexion-extension.
            theta_h [rad] tex r"\theta_H",
            /// Head axial rotation.
            phi_h [rad] tex r"\phi_H",
        }
        parameters {
            /// Neck point mass.
            ///
            /// Default: Table 5's neck, 1.06 kg.
            m_n [kg] >= 0 = 1.06 tex "m_N",
            /// Combined head and helmet mass.
            ///
            /// Default: Table 5's head (4.24 kg) with Table 6's center helmet (2.04 kg).
            m_h [kg] > 0 = 6.28 tex "m_H",
            /// Distance from O to the neck mass.
            ///
            /// Default: as HeadNeck4's `l_n`.
            l_n [m] >= 0 = 0.05116123532519519 tex "l_N",
            /// Neck rod.
            ///
            /// Default: as HeadNeck4's `len_n`.
            len_n [m] >= 0 = 0.11180339887498948 tex "L_N",
            /// Head rod.
            ///
            /// Default: as HeadNeck4's `len_h`.
            len_h [m] >= 0 = 0.0338873167620593 tex "L_H",
            /// Neck I_xx (body axes, about the CG).
            ///
            /// Default: as HeadNeck6's `i_xx_n` (Table 5's neck in body axes at the posture);
            /// so are the other inertias HeadNeck6's.
            i_xx_n [kg * m^2] >= 0 = 0.0017288000000000002,
            /// Neck I_yy.
            ///
            /// Default: as HeadNeck6's.
            i_yy_n [kg * m^2] >= 0 = 0.0021000000000000003,
            /// Neck I_zz.
            ///
            /// Default: as HeadNeck6's.
            i_zz_n [kg * m^2] >= 0 = 0.0025712,
            /// Neck I_xy.
            ///
            /// Default: 0, as HeadNeck6's.
            i_xy_n [kg * m^2] = 0,
            /// Neck I_xz.
            ///
            /// Default: as HeadNeck6's.
            i_xz_n [kg * m^2] = 0.0001584,
            /// Neck I_yz.
            ///
            /// Default: 0, as HeadNeck6's.
            i_yz_n [kg * m^2] = 0,
            /// Head/helmet I_xx.
            ///
            /// Default: as HeadNeck6's `i_xx_h` (the center helmet combined, in body axes at
            /// the posture).
            i_xx_h [kg * m^2] >= 0 = 0.05547067579551172,
            /// Head/helmet I_yy.
            ///
            /// Default: as HeadNeck6's.
            i_yy_h [kg * m^2] >= 0 = 0.028798560509554143,
            /// Head/helmet I_zz.
            ///
            /// Default: as HeadNeck6's.
            i_zz_h [kg * m^2] >= 0 = 0.04442788471404243,
            /// Head/helmet I_xy.
            ///
            /// Default: 0, as HeadNeck6's.
            i_xy_h [kg * m^2] = 0,
            /// Head/helmet I_xz.
            ///
            /// Default: as HeadNeck6's.
            i_xz_h [kg * m^2] = 9.956954244350622e-5,
            /// Head/helmet I_yz.
            ///
            /// Default: 0, as HeadNeck6's.
            i_yz_h [kg * m^2] = 0,
            /// Neck flexion spring.
            ///
            /// Default: `Assumptions::beta_theta_n`, 20 N·m/rad (the thesis gives none).
            beta_theta_n [N * m / rad] >= 0 = 20,
            /// Neck axial spring.
            ///
            /// Default: `Assumptions::beta_phi_n`, 5 N·m/rad (the thesis gives none).
            beta_phi_n [N * m / rad] >= 0 = 5,
            /// Head flexion spring.
            ///
            /// Default: the spring that puts this model's head-bobbing mode at 5 Hz for the
            /// center helmet at the geometric posture. It comes out equal, to the last bit, to
            /// HeadNeck4's: in the mid-sagittal posture the two models differ only in the phi
            /// motion, which the head-bobbing mode does not involve.
            beta_theta_h [N * m / rad] >= 0 = 13.544898849291974,
            /// Head axial spring.
            ///
            /// Default: `Assumptions::beta_phi_h`, 2 N·m/rad (the thesis gives none).
            beta_phi_h [N * m / rad] >= 0 = 2,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (`Assumptions::gravity`).
            g [m / s^2] >= 0 = 9.80665,
        }
        // The center helmet's geometric posture, as HeadNeck4's.
        operating_point { theta_n = 0.17985349979247828, theta_h = 0.022180982801775637 }
        excitation { x [m], y [m], z [m] }
        let base = [x, y, z];
        let rot_n = rot_z(phi_n) * rot_y(theta_n);
        let rot_h = rot_z(phi_h) * rot_y(theta_h);
        let e_n = rot_n * [0, 0, 1];
        let e_h = rot_h * [0, 0, 1];
        let r_n = base + l_n * e_n;
        let r_p = base + len_n * e_n;
        let r_h = r_p + len_h * e_h;
        let w_n = omega_body(rot_n);
        let w_h = omega_body(rot_h);
        let inertia_n = inertia(i_xx_n, i_yy_n, i_zz_n, i_xy_n, i_xz_n, i_yz_n);
        let inertia_h = inertia(i_xx_h, i_yy_h, i_zz_h, i_xy_h, i_xz_h, i_yz_h);
        kinetic = m_n / 2 * dot(dt(r_n), dt(r_n)) + m_h / 2 * dot(dt(r_h), dt(r_h))
            + dot(w_n, inertia_n * w_n) / 2 + dot(w_h, inertia_h * w_h) / 2;
        potential = beta_theta_n / 2 * theta_n^2 + beta_phi_n / 2 * phi_n^2
            + beta_theta_h / 2 * (theta_h - theta_n)^2 + beta_phi_h / 2 * (phi_h - phi_n)^2
            + m_n * g * r_n.z + m_h * g * r_h.z;
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        outputs {
            /// Absolute position of the head/helmet CG.
            head [m] = r_h,
        }
    }
}
