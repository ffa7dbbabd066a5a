//! The spherical chain of the derivation benchmarks, N = 1..4 links, through the macro so the
//! generated-code path is benchmarked too: base O at (x, y, z); link k has angles `th_k`
//! (from the vertical) and `ph_k` (about it), length `l_k` and a point mass `m_k` at its end;
//! springs on the relative angles; gravity on the absolute heights. The equations are those of
//! `derivation::systems::spherical_chain_source(N)` (a test checks it); these blocks add what
//! does not enter them: units, docs, defaults, an operating point and the sensitivities.
//!
//! The defaults describe a human-scale chain and are representative values, not from a
//! source: every link 1 kg and 0.25 m, tilt springs of 100 N·m/rad and azimuth springs of
//! 5 N·m/rad, standard gravity, and the posture with every link tilted 0.3 rad in the x-z
//! plane. Upright (`th_k = 0`) the spherical angles are singular (the azimuths lose their
//! inertia), so the operating point leans; the springs' neutral angles are 0, so the posture is
//! held by their preload (`-r0`), as the case study's geometric operating point is. There
//! every mode is stable; the undamped natural frequencies are 4.8 and 6.3 Hz for one link and
//! spread with the number of links, 0.69 to 22 Hz for four (`tests/tests/catalog.rs`).

use crate::lagrangian;

lagrangian! {
    /// Spherical chain with one link (a spherical pendulum on a moving base).
    pub Chain1 {
        coordinates {
            /// Tilt of link 1 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_1 [rad],
            /// Azimuth of link 1 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_1 [rad],
        }
        parameters {
            /// Point mass at the end of link 1.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_1 [kg] > 0 = 1,
            /// Length of link 1.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_1 [m] > 0 = 0.25,
            /// Spring of link 1 on its tilt.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_1 [N * m / rad] >= 0 = 100,
            /// Spring of link 1 on its azimuth.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_1 [N * m / rad] >= 0 = 5,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (by definition; the chain's only
            /// default that is not a representative value).
            g [m / s^2] >= 0 = 9.80665,
        }
        excitation {
            /// Base displacement along x.
            x [m],
            /// Base displacement along y.
            y [m],
            /// Base displacement up.
            z [m],
        }
        // Every link tilted 0.3 rad in the x-z plane (the module docs say why it leans).
        operating_point { th_1 = 0.3 }
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        let r_1 = [x, y, z] + l_1 * [sin(th_1) * cos(ph_1), sin(th_1) * sin(ph_1), cos(th_1)];
        kinetic = m_1 / 2 * dot(dt(r_1), dt(r_1));
        potential = bth_1 / 2 * th_1^2 + bph_1 / 2 * ph_1^2 + m_1 * g * r_1.z;
    }
}

lagrangian! {
    /// Spherical chain with two links.
    pub Chain2 {
        coordinates {
            /// Tilt of link 1 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_1 [rad],
            /// Azimuth of link 1 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_1 [rad],
            /// Tilt of link 2 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_2 [rad],
            /// Azimuth of link 2 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_2 [rad],
        }
        parameters {
            /// Point mass at the end of link 1.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_1 [kg] > 0 = 1,
            /// Length of link 1.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_1 [m] > 0 = 0.25,
            /// Spring of link 1 on its tilt.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_1 [N * m / rad] >= 0 = 100,
            /// Spring of link 1 on its azimuth.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_1 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 2.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_2 [kg] > 0 = 1,
            /// Length of link 2.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_2 [m] > 0 = 0.25,
            /// Spring of link 2 on its tilt relative to link 1's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_2 [N * m / rad] >= 0 = 100,
            /// Spring of link 2 on its azimuth relative to link 1's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_2 [N * m / rad] >= 0 = 5,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (by definition; the chain's only
            /// default that is not a representative value).
            g [m / s^2] >= 0 = 9.80665,
        }
        excitation {
            /// Base displacement along x.
            x [m],
            /// Base displacement along y.
            y [m],
            /// Base displacement up.
            z [m],
        }
        // Every link tilted 0.3 rad in the x-z plane (the module docs say why it leans).
        operating_point { th_1 = 0.3, th_2 = 0.3 }
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        let r_1 = [x, y, z] + l_1 * [sin(th_1) * cos(ph_1), sin(th_1) * sin(ph_1), cos(th_1)];
        let r_2 = r_1 + l_2 * [sin(th_2) * cos(ph_2), sin(th_2) * sin(ph_2), cos(th_2)];
        kinetic = m_1 / 2 * dot(dt(r_1), dt(r_1)) + m_2 / 2 * dot(dt(r_2), dt(r_2));
        potential = bth_1 / 2 * th_1^2 + bph_1 / 2 * ph_1^2 + m_1 * g * r_1.z
            + bth_2 / 2 * (th_2 - th_1)^2 + bph_2 / 2 * (ph_2 - ph_1)^2 + m_2 * g * r_2.z;
    }
}

lagrangian! {
    /// Spherical chain with three links.
    pub Chain3 {
        coordinates {
            /// Tilt of link 1 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_1 [rad],
            /// Azimuth of link 1 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_1 [rad],
            /// Tilt of link 2 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_2 [rad],
            /// Azimuth of link 2 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_2 [rad],
            /// Tilt of link 3 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_3 [rad],
            /// Azimuth of link 3 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_3 [rad],
        }
        parameters {
            /// Point mass at the end of link 1.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_1 [kg] > 0 = 1,
            /// Length of link 1.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_1 [m] > 0 = 0.25,
            /// Spring of link 1 on its tilt.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_1 [N * m / rad] >= 0 = 100,
            /// Spring of link 1 on its azimuth.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_1 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 2.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_2 [kg] > 0 = 1,
            /// Length of link 2.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_2 [m] > 0 = 0.25,
            /// Spring of link 2 on its tilt relative to link 1's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_2 [N * m / rad] >= 0 = 100,
            /// Spring of link 2 on its azimuth relative to link 1's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_2 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 3.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_3 [kg] > 0 = 1,
            /// Length of link 3.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_3 [m] > 0 = 0.25,
            /// Spring of link 3 on its tilt relative to link 2's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_3 [N * m / rad] >= 0 = 100,
            /// Spring of link 3 on its azimuth relative to link 2's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_3 [N * m / rad] >= 0 = 5,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (by definition; the chain's only
            /// default that is not a representative value).
            g [m / s^2] >= 0 = 9.80665,
        }
        excitation {
            /// Base displacement along x.
            x [m],
            /// Base displacement along y.
            y [m],
            /// Base displacement up.
            z [m],
        }
        // Every link tilted 0.3 rad in the x-z plane (the module docs say why it leans).
        operating_point { th_1 = 0.3, th_2 = 0.3, th_3 = 0.3 }
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        let r_1 = [x, y, z] + l_1 * [sin(th_1) * cos(ph_1), sin(th_1) * sin(ph_1), cos(th_1)];
        let r_2 = r_1 + l_2 * [sin(th_2) * cos(ph_2), sin(th_2) * sin(ph_2), cos(th_2)];
        let r_3 = r_2 + l_3 * [sin(th_3) * cos(ph_3), sin(th_3) * sin(ph_3), cos(th_3)];
        kinetic = m_1 / 2 * dot(dt(r_1), dt(r_1)) + m_2 / 2 * dot(dt(r_2), dt(r_2))
            + m_3 / 2 * dot(dt(r_3), dt(r_3));
        potential = bth_1 / 2 * th_1^2 + bph_1 / 2 * ph_1^2 + m_1 * g * r_1.z
            + bth_2 / 2 * (th_2 - th_1)^2 + bph_2 / 2 * (ph_2 - ph_1)^2 + m_2 * g * r_2.z
            + bth_3 / 2 * (th_3 - th_2)^2 + bph_3 / 2 * (ph_3 - ph_2)^2 + m_3 * g * r_3.z;
    }
}

lagrangian! {
    /// Spherical chain with four links.
    pub Chain4 {
        coordinates {
            /// Tilt of link 1 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_1 [rad],
            /// Azimuth of link 1 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_1 [rad],
            /// Tilt of link 2 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_2 [rad],
            /// Azimuth of link 2 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_2 [rad],
            /// Tilt of link 3 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_3 [rad],
            /// Azimuth of link 3 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_3 [rad],
            /// Tilt of link 4 from the vertical.
            ///
            /// Operating point 0.3 rad: a representative value, not from a source.
            th_4 [rad],
            /// Azimuth of link 4 about the vertical.
            ///
            /// Operating point 0: the chain leans in the x-z plane.
            ph_4 [rad],
        }
        parameters {
            /// Point mass at the end of link 1.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_1 [kg] > 0 = 1,
            /// Length of link 1.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_1 [m] > 0 = 0.25,
            /// Spring of link 1 on its tilt.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_1 [N * m / rad] >= 0 = 100,
            /// Spring of link 1 on its azimuth.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_1 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 2.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_2 [kg] > 0 = 1,
            /// Length of link 2.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_2 [m] > 0 = 0.25,
            /// Spring of link 2 on its tilt relative to link 1's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_2 [N * m / rad] >= 0 = 100,
            /// Spring of link 2 on its azimuth relative to link 1's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_2 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 3.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_3 [kg] > 0 = 1,
            /// Length of link 3.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_3 [m] > 0 = 0.25,
            /// Spring of link 3 on its tilt relative to link 2's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_3 [N * m / rad] >= 0 = 100,
            /// Spring of link 3 on its azimuth relative to link 2's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_3 [N * m / rad] >= 0 = 5,
            /// Point mass at the end of link 4.
            ///
            /// Default 1 kg: a representative value, not from a source.
            m_4 [kg] > 0 = 1,
            /// Length of link 4.
            ///
            /// Default 0.25 m: a representative value, not from a source.
            l_4 [m] > 0 = 0.25,
            /// Spring of link 4 on its tilt relative to link 3's.
            ///
            /// Default 100 N·m/rad: a representative value, not from a source.
            bth_4 [N * m / rad] >= 0 = 100,
            /// Spring of link 4 on its azimuth relative to link 3's.
            ///
            /// Default 5 N·m/rad: a representative value, not from a source.
            bph_4 [N * m / rad] >= 0 = 5,
            /// Gravitational acceleration.
            ///
            /// Default: standard gravity, 9.80665 m/s² (by definition; the chain's only
            /// default that is not a representative value).
            g [m / s^2] >= 0 = 9.80665,
        }
        excitation {
            /// Base displacement along x.
            x [m],
            /// Base displacement along y.
            y [m],
            /// Base displacement up.
            z [m],
        }
        // Every link tilted 0.3 rad in the x-z plane (the module docs say why it leans).
        operating_point { th_1 = 0.3, th_2 = 0.3, th_3 = 0.3, th_4 = 0.3 }
        // Exact parameter derivatives of the linearization (model::analysis::sensitivity).
        generate { sensitivities }
        let r_1 = [x, y, z] + l_1 * [sin(th_1) * cos(ph_1), sin(th_1) * sin(ph_1), cos(th_1)];
        let r_2 = r_1 + l_2 * [sin(th_2) * cos(ph_2), sin(th_2) * sin(ph_2), cos(th_2)];
        let r_3 = r_2 + l_3 * [sin(th_3) * cos(ph_3), sin(th_3) * sin(ph_3), cos(th_3)];
        let r_4 = r_3 + l_4 * [sin(th_4) * cos(ph_4), sin(th_4) * sin(ph_4), cos(th_4)];
        kinetic = m_1 / 2 * dot(dt(r_1), dt(r_1)) + m_2 / 2 * dot(dt(r_2), dt(r_2))
            + m_3 / 2 * dot(dt(r_3), dt(r_3)) + m_4 / 2 * dot(dt(r_4), dt(r_4));
        potential = bth_1 / 2 * th_1^2 + bph_1 / 2 * ph_1^2 + m_1 * g * r_1.z
            + bth_2 / 2 * (th_2 - th_1)^2 + bph_2 / 2 * (ph_2 - ph_1)^2 + m_2 * g * r_2.z
            + bth_3 / 2 * (th_3 - th_2)^2 + bph_3 / 2 * (ph_3 - ph_2)^2 + m_3 * g * r_3.z
            + bth_4 / 2 * (th_4 - th_3)^2 + bph_4 / 2 * (ph_4 - ph_3)^2 + m_4 * g * r_4.z;
    }
}
