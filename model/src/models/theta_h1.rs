//! The one-degree-of-freedom theta_H model of the thesis's Section III.

use crate::lagrangian;

lagrangian! {
    /// The thesis's one-degree-of-freedom model of Section III ("the equation derived from the
    /// theta_H generalized coordinate"): the head/helmet swinging about the pivot P in the
    /// mid-sagittal (x-z) plane, P carried rigidly by the base (theta_N = phi_N = phi_H = 0).
    /// Its linearization is the thesis's linear theta_H equation,
    /// `(m_H L_H^2 + I_yy^P) theta_H'' + beta (theta_H0 + theta_H)
    /// + m_H L_H [x'' cos theta_H0 - (z'' + g)(sin theta_H0 + theta_H cos theta_H0)] = 0`,
    /// up to the terms the Jacobian linearization treats differently (see the errata).
    pub ThetaH1 {
        coordinates {
            /// Head flexion-extension angle from the vertical.
            theta_h [rad],
        }
        parameters {
            /// Combined head and helmet mass.
            m_h [kg] > 0,
            /// Distance from the pivot P to the head/helmet CG.
            len_h [m] >= 0,
            /// Head/helmet inertia about its CG (pitch axis).
            i_yy_p [kg * m^2] >= 0,
            /// Flexion spring at P.
            beta_theta_h [N * m / rad] >= 0,
            /// Gravitational acceleration.
            g [m / s^2] >= 0,
        }
        excitation {
            /// Base displacement forward.
            x [m],
            /// Base displacement up.
            z [m],
        }
        let r_h = [x + len_h * sin(theta_h), 0, z + len_h * cos(theta_h)];
        kinetic = m_h / 2 * dot(dt(r_h), dt(r_h)) + i_yy_p / 2 * dt(theta_h)^2;
        potential = beta_theta_h / 2 * theta_h^2 + m_h * g * r_h.z;
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        outputs {
            /// Absolute position of the head/helmet CG.
            head = r_h,
        }
    }
}
