//! The thesis's four-degree-of-freedom head-neck-helmet model.

use crate::lagrangian;

lagrangian! {
    /// The four-degree-of-freedom head-neck-helmet model of Hayes (1988), Section II and
    /// Appendix A: a neck rod pivoting at O (the C7-T1 junction) and a head rod pivoting at P
    /// (the head-neck junction), each oriented by spherical angles theta (from the vertical)
    /// and phi (about the vertical), in a frame translating with the base motion x(t), y(t),
    /// z(t).
    ///
    /// Kinematics (Appendix A): with `e(th, ph) = (sin th cos ph, sin th sin ph, cos th)`,
    /// the neck mass is at `O + l_n e_N`, the pivot P at `O + L_N e_N` and the head/helmet
    /// mass at `P + L_H e_H`. Rotational terms and springs as in Table 2: `I^O` multiplies the
    /// neck rates, `I^P` the head rates, both with the thesis's simplified angular velocity
    /// `(0, theta', phi')`. Reading adopted for `I^P`: the head/helmet inertia about its own
    /// CG, as ONEEQ.FOR's `A22 = MH*LH**2 + IYYP` implies (the point mass already carries
    /// `m_H L_H^2`, so taking `I^P` about P would count it twice). `I^O` is likewise taken about
    /// the neck's own CG (the thesis sets the neck's inertia to zero). Gravity acts on the
    /// absolute heights of the two masses.
    ///
    /// Defaults: the center helmet of the case study (`thesis::study`): Table 5's
    /// 50th-percentile aviator with Table 6's center helmet, under `thesis::case::Assumptions`'
    /// defaults, the head spring tuned for head bobbing at 5 Hz, and the case's geometric
    /// posture as the operating point (a test in `model/thesis` holds every value to the
    /// thesis layer's computation).
    pub HeadNeck4 {
        coordinates {
            /// Neck flexion-extension: angle of the neck rod from the vertical (about y at O).
            theta_n [rad] tex r"\theta_N",
            /// Neck axial rotation: angle of the neck rod about the vertical z axis at O.
            phi_n [rad] tex r"\phi_N",
            /// Head flexion-extension: angle of the head rod from the vertical (about y at P).
            theta_h [rad] tex r"\theta_H",
            /// Head axial rotation about the vertical at P.
            phi_h [rad] tex r"\phi_H",
        }
        parameters {
            /// Neck point mass `m_N`.
            ///
            /// Default: Table 5's neck, 1.06 kg.
            m_n [kg] >= 0 = 1.06 tex "m_N",
            /// Combined head and helmet mass `m_H`.
            ///
            /// Default: Table 5's head (4.24 kg) with Table 6's center helmet (2.04 kg).
            m_h [kg] > 0 = 6.28 tex "m_H",
            /// Distance `l_N` from O to the neck mass.
            ///
            /// Default: Table 5's neck CG, (1.1, 0, 5.0) cm from O, projected on the rod O-P.
            l_n [m] >= 0 = 0.05116123532519519 tex "l_N",
            /// Neck rod length `L_N`, from O to the head pivot P.
            ///
            /// Default: Table 5's pivot P at (2.0, 0, 11.0) cm from O, sqrt(125) cm.
            len_n [m] >= 0 = 0.11180339887498948 tex "L_N",
            /// Head rod length `L_H`, from P to the head/helmet CG.
            ///
            /// Default: P to the CG of Table 5's head with Table 6's center helmet, whose
            /// ear-canal reference point is at the assumed (1.4, 0, 12.7) cm
            /// (`Assumptions::ear_canal_cm`).
            len_h [m] >= 0 = 0.0338873167620593 tex "L_H",
            /// `I_yy^O`: inertia attached to the neck rate theta_N'.
            ///
            /// Default: Table 5's neck inertia about its CG, 21 kg·cm² (the thesis sets it to
            /// zero; `Assumptions::neck_inertia` uses the data).
            i_yy_o [kg * m^2] >= 0 = 0.0021000000000000003 tex "I_{YY}^{O}",
            /// `I_yz^O`: product of inertia coupling theta_N' and phi_N'.
            ///
            /// Default: 0 (Table 5 gives principal moments).
            i_yz_o [kg * m^2] = 0 tex "I_{YZ}^{O}",
            /// `I_zz^O`: inertia attached to the neck rate phi_N'.
            ///
            /// Default: Table 5's neck inertia about its CG, 26 kg·cm² (as `i_yy_o`).
            i_zz_o [kg * m^2] >= 0 = 0.0026000000000000003 tex "I_{ZZ}^{O}",
            /// `I_yy^P`: head/helmet inertia about its CG attached to theta_H'.
            ///
            /// Default: Table 5's head (about its CG) and Table 6's center helmet (its moments
            /// about the ear canal moved to its CG) combined about the joint CG.
            i_yy_p [kg * m^2] >= 0 = 0.028798560509554143 tex "I_{YY}^{P}",
            /// `I_yz^P`: head/helmet product of inertia coupling theta_H' and phi_H'.
            ///
            /// Default: 0 (the center helmet's CG is mid-sagittal).
            i_yz_p [kg * m^2] = 0 tex "I_{YZ}^{P}",
            /// `I_zz^P`: head/helmet inertia about its CG attached to phi_H'.
            ///
            /// Default: the center helmet's combined inertia, as `i_yy_p`.
            i_zz_p [kg * m^2] >= 0 = 0.04443773248407644 tex "I_{ZZ}^{P}",
            /// Neck flexion spring `beta_thetaN`.
            ///
            /// Default: `Assumptions::beta_theta_n`, 20 N·m/rad (the thesis gives none).
            beta_theta_n [N * m / rad] >= 0 = 20 tex r"\beta_{\theta N}",
            /// Head flexion spring `beta_thetaH` (on theta_H - theta_N).
            ///
            /// Default: the spring that puts this model's head-bobbing mode at 5 Hz (Section
            /// IV) for the center helmet at the geometric posture
            /// (`thesis::study::tuned_case`).
            beta_theta_h [N * m / rad] >= 0 = 13.544898849291974 tex r"\beta_{\theta H}",
            /// Neck axial-rotation spring `beta_phiN`.
            ///
            /// Default: `Assumptions::beta_phi_n`, 5 N·m/rad (the thesis gives none).
            beta_phi_n [N * m / rad] >= 0 = 5 tex r"\beta_{\phi N}",
            /// Head axial-rotation spring `beta_phiH` (on phi_H - phi_N).
            ///
            /// Default: `Assumptions::beta_phi_h`, 2 N·m/rad (the thesis gives none).
            beta_phi_h [N * m / rad] >= 0 = 2 tex r"\beta_{\phi H}",
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (`Assumptions::gravity`).
            g [m / s^2] >= 0 = 9.80665,
        }
        // The center helmet's geometric posture: theta_N0 is the angle of O-P from the
        // vertical, theta_H0 that of P-CG (phi_N0 = phi_H0 = 0: the CG is mid-sagittal).
        operating_point { theta_n = 0.17985349979247828, theta_h = 0.022180982801775637 }
        excitation {
            /// Base displacement forward (face out).
            x [m],
            /// Base displacement to the body's left.
            y [m],
            /// Base displacement up.
            z [m],
        }
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        let base = [x, y, z];
        let e_n = [sin(theta_n) * cos(phi_n), sin(theta_n) * sin(phi_n), cos(theta_n)];
        let e_h = [sin(theta_h) * cos(phi_h), sin(theta_h) * sin(phi_h), cos(theta_h)];
        let r_n = base + l_n * e_n;
        let r_p = base + len_n * e_n;
        let r_h = r_p + len_h * e_h;
        kinetic = m_n / 2 * dot(dt(r_n), dt(r_n)) + m_h / 2 * dot(dt(r_h), dt(r_h))
            + (i_yy_o * dt(theta_n)^2 - 2 * i_yz_o * dt(theta_n) * dt(phi_n) + i_zz_o * dt(phi_n)^2) / 2
            + (i_yy_p * dt(theta_h)^2 - 2 * i_yz_p * dt(theta_h) * dt(phi_h) + i_zz_p * dt(phi_h)^2) / 2;
        potential = beta_theta_n / 2 * theta_n^2 + beta_theta_h / 2 * (theta_h - theta_n)^2
            + beta_phi_n / 2 * phi_n^2 + beta_phi_h / 2 * (phi_h - phi_n)^2
            + m_n * g * r_n.z + m_h * g * r_h.z;
        outputs {
            /// Absolute position of the head/helmet CG (its derivatives give the head's
            /// absolute velocity and acceleration).
            head [m] = r_h,
            /// Absolute position of the head pivot P.
            pivot [m] = r_p,
        }
    }
}

impl HeadNeck4Parameters {
    /// A round-number SI parameter set of the size of the thesis's case study (50th-percentile
    /// neck and head with helmet, springs in N·m/rad, `g` = 9.81 m/s²), for tests and
    /// benchmarks that need a realistic model without going through Tables 5-6; the case
    /// study's own sets come from `thesis::case`.
    #[allow(clippy::needless_update)]
    pub fn representative() -> Self {
        HeadNeck4Parameters {
            m_n: 1.06,
            m_h: 6.3,
            l_n: 0.051,
            len_n: 0.112,
            len_h: 0.045,
            i_yy_o: 0.002,
            i_yz_o: 0.0,
            i_zz_o: 0.002,
            i_yy_p: 0.035,
            i_yz_p: 0.001,
            i_zz_p: 0.025,
            beta_theta_n: 30.0,
            beta_theta_h: 5.0,
            beta_phi_n: 20.0,
            beta_phi_h: 2.0,
            g: 9.81,
            // Every value is given; the base sets any parameter added later with a default.
            ..HeadNeck4Required {}.into()
        }
    }
}
