//! Unit conversions at the edges, by name: the thesis states lengths in cm, inertias in
//! kg·cm² and spring constants in N·cm/rad; everything inside is SI.

/// Centimetres to metres.
pub fn cm_to_m(cm: f64) -> f64 {
    cm * 1e-2
}

/// Metres to centimetres.
pub fn m_to_cm(m: f64) -> f64 {
    m * 1e2
}

/// kg·cm² to kg·m².
pub fn kg_cm2_to_kg_m2(i: f64) -> f64 {
    i * 1e-4
}

/// kg·m² to kg·cm².
pub fn kg_m2_to_kg_cm2(i: f64) -> f64 {
    i * 1e4
}

/// N·cm/rad to N·m/rad.
pub fn n_cm_to_n_m(k: f64) -> f64 {
    k * 1e-2
}

/// N·m/rad to N·cm/rad.
pub fn n_m_to_n_cm(k: f64) -> f64 {
    k * 1e2
}

/// Standard gravity, m/s².
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// The gravity ONEEQ.FOR uses, cm/s² (`GRAV = 981.0D0`).
pub const ONEEQ_GRAVITY_CM_S2: f64 = 981.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips() {
        assert_eq!(m_to_cm(cm_to_m(15.2)), 15.2);
        assert!((kg_m2_to_kg_cm2(kg_cm2_to_kg_m2(226.0)) - 226.0).abs() < 1e-12);
        assert!((n_m_to_n_cm(n_cm_to_n_m(150.0)) - 150.0).abs() < 1e-12);
        assert_eq!(n_cm_to_n_m(150.0), 1.5);
    }
}
