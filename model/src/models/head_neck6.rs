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
            m_n [kg] >= 0 tex "m_N",
            /// Combined head and helmet mass.
            m_h [kg] > 0 tex "m_H",
            /// Distance from O to the neck mass.
            l_n [m] >= 0 tex "l_N",
            /// Neck rod, O to P.
            len_n [m] >= 0 tex "L_N",
            /// Head rod, P to the head/helmet CG.
            len_h [m] >= 0 tex "L_H",
            /// Neck inertia about its CG, body axes: I_xx.
            i_xx_n [kg * m^2] >= 0,
            /// Neck I_yy.
            i_yy_n [kg * m^2] >= 0,
            /// Neck I_zz.
            i_zz_n [kg * m^2] >= 0,
            /// Neck product of inertia I_xy.
            i_xy_n [kg * m^2],
            /// Neck I_xz.
            i_xz_n [kg * m^2],
            /// Neck I_yz.
            i_yz_n [kg * m^2],
            /// Head/helmet inertia about its CG, body axes: I_xx.
            i_xx_h [kg * m^2] >= 0,
            /// Head/helmet I_yy.
            i_yy_h [kg * m^2] >= 0,
            /// Head/helmet I_zz.
            i_zz_h [kg * m^2] >= 0,
            /// Head/helmet I_xy.
            i_xy_h [kg * m^2],
            /// Head/helmet I_xz.
            i_xz_h [kg * m^2],
            /// Head/helmet I_yz.
            i_yz_h [kg * m^2],
            /// Neck flexion spring.
            beta_theta_n [N * m / rad] >= 0,
            /// Neck axial spring.
            beta_phi_n [N * m / rad] >= 0,
            /// Neck lateral-bending spring.
            beta_psi_n [N * m / rad] >= 0,
            /// Head flexion spring (on theta_H - theta_N).
            beta_theta_h [N * m / rad] >= 0,
            /// Head axial spring (on phi_H - phi_N).
            beta_phi_h [N * m / rad] >= 0,
            /// Head lateral-bending spring (on psi_H - psi_N).
            beta_psi_h [N * m / rad] >= 0,
            /// Gravitational acceleration.
            g [m / s^2] >= 0,
        }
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
            head = r_h,
            /// Absolute position of the head pivot P.
            pivot = r_p,
        }
    }
}

lagrangian! {
    /// HeadNeck6 with the lateral angles removed: the thesis's four coordinates with the same
    /// exact kinematics (orientation `Rz(phi) Ry(theta)`, angular velocity from it, full inertia
    /// tensors). HeadNeck6 reduces to this model when psi_N = psi_H = 0 are held (tested); its
    /// difference from HeadNeck4 is the thesis's simplified angular velocity (0, theta', phi').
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
            m_n [kg] >= 0 tex "m_N",
            /// Combined head and helmet mass.
            m_h [kg] > 0 tex "m_H",
            /// Distance from O to the neck mass.
            l_n [m] >= 0 tex "l_N",
            /// Neck rod.
            len_n [m] >= 0 tex "L_N",
            /// Head rod.
            len_h [m] >= 0 tex "L_H",
            /// Neck I_xx (body axes, about the CG).
            i_xx_n [kg * m^2] >= 0,
            /// Neck I_yy.
            i_yy_n [kg * m^2] >= 0,
            /// Neck I_zz.
            i_zz_n [kg * m^2] >= 0,
            /// Neck I_xy.
            i_xy_n [kg * m^2],
            /// Neck I_xz.
            i_xz_n [kg * m^2],
            /// Neck I_yz.
            i_yz_n [kg * m^2],
            /// Head/helmet I_xx.
            i_xx_h [kg * m^2] >= 0,
            /// Head/helmet I_yy.
            i_yy_h [kg * m^2] >= 0,
            /// Head/helmet I_zz.
            i_zz_h [kg * m^2] >= 0,
            /// Head/helmet I_xy.
            i_xy_h [kg * m^2],
            /// Head/helmet I_xz.
            i_xz_h [kg * m^2],
            /// Head/helmet I_yz.
            i_yz_h [kg * m^2],
            /// Neck flexion spring.
            beta_theta_n [N * m / rad] >= 0,
            /// Neck axial spring.
            beta_phi_n [N * m / rad] >= 0,
            /// Head flexion spring.
            beta_theta_h [N * m / rad] >= 0,
            /// Head axial spring.
            beta_phi_h [N * m / rad] >= 0,
            /// Gravitational acceleration.
            g [m / s^2] >= 0,
        }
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
            head = r_h,
        }
    }
}
