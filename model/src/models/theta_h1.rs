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
    ///
    /// Defaults: the center helmet of the case study (Table 5's aviator with Table 6's center
    /// helmet under `thesis::case::Assumptions`' defaults), the spring tuned for head bobbing
    /// at 5 Hz, and the geometric angle theta_H0 as the operating point (a test in
    /// `model/thesis` holds every value to the thesis layer's computation).
    pub ThetaH1 {
        coordinates {
            /// Head flexion-extension angle from the vertical.
            theta_h [rad],
        }
        parameters {
            /// Combined head and helmet mass.
            ///
            /// Default: Table 5's head (4.24 kg) with Table 6's center helmet (2.04 kg).
            m_h [kg] > 0 = 6.28,
            /// Distance from the pivot P to the head/helmet CG.
            ///
            /// Default: Table 5's pivot P to the center helmet's combined CG, the helmet's
            /// ear-canal point at the assumed (1.4, 0, 12.7) cm (`Assumptions::ear_canal_cm`).
            len_h [m] >= 0 = 0.0338873167620593,
            /// Head/helmet inertia about its CG (pitch axis).
            ///
            /// Default: Table 5's head (about its CG) and Table 6's center helmet (its moments
            /// about the ear canal moved to its CG) combined about the joint CG.
            i_yy_p [kg * m^2] >= 0 = 0.028798560509554143,
            /// Flexion spring at P.
            ///
            /// Default: the spring that puts this model's only mode at 5 Hz (Section IV's head
            /// bobbing) for the center helmet at theta_H0 (`thesis::study::tuned_case`).
            beta_theta_h [N * m / rad] >= 0 = 37.627105694409906,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (`Assumptions::gravity`).
            g [m / s^2] >= 0 = 9.80665,
        }
        // The center helmet's geometric angle of P-CG from the vertical.
        operating_point { theta_h = 0.022180982801775637 }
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
            head [m] = r_h,
        }
    }
}
