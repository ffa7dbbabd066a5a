//! The thesis's data, as printed, in its own units: Table 5 (50th-percentile aviator),
//! Table 6 (the variable-CG helmet's five configurations) and Table 7 (spring constants).

/// One body segment of Table 5: mass, location relative to the C7-T1 junction (cm; x face
/// out, y to the left, z up), and principal moments of inertia at its CG (kg·cm²).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// Mass, kg.
    pub mass_kg: f64,
    /// CG location, cm.
    pub location_cm: [f64; 3],
    /// `I_xx, I_yy, I_zz` at the CG, kg·cm².
    pub inertia_kg_cm2: [f64; 3],
}

/// Table 5: body parameters of the 50th-percentile Army aviator (Department of Defense, 1985).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aviator {
    /// Neck CG, mass and inertia.
    pub neck: Segment,
    /// Head CG, mass and inertia (measured at the head CG).
    pub head: Segment,
    /// The atlanto-occipital (A-OC) pivot P, cm.
    pub pivot_cm: [f64; 3],
}

/// Table 5 as printed.
pub const AVIATOR_50TH: Aviator = Aviator {
    neck: Segment {
        mass_kg: 1.06,
        location_cm: [1.1, 0.0, 5.0],
        inertia_kg_cm2: [17.0, 21.0, 26.0],
    },
    head: Segment {
        mass_kg: 4.24,
        location_cm: [2.4, 0.0, 15.2],
        inertia_kg_cm2: [198.0, 226.0, 147.0],
    },
    pivot_cm: [2.0, 0.0, 11.0],
};

/// The five helmet configurations of Table 6.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum HelmetCase {
    /// Center-weighted 2.04 kg helmet.
    Center,
    /// High (top) CG, like an SPH-4.
    High,
    /// Front CG, like an SPH-4 with night-vision goggles (NVG).
    Front,
    /// Side CG, like a helmet with a heads-up display (IHADSS).
    Side,
    /// Center-weighted 2.95 kg helmet.
    Heavy,
}

impl HelmetCase {
    /// All five, in Table 6's order.
    pub const ALL: [HelmetCase; 5] = [
        HelmetCase::Center,
        HelmetCase::High,
        HelmetCase::Front,
        HelmetCase::Side,
        HelmetCase::Heavy,
    ];

    /// Short name, as used on the command line: `center`, `high`, `front`, `side`, `heavy`.
    pub fn name(self) -> &'static str {
        match self {
            HelmetCase::Center => "center",
            HelmetCase::High => "high",
            HelmetCase::Front => "front",
            HelmetCase::Side => "side",
            HelmetCase::Heavy => "heavy",
        }
    }

    /// Parses a short name (case-insensitive; `top` and `2.95` are accepted aliases).
    pub fn from_name(s: &str) -> Option<HelmetCase> {
        match s.to_ascii_lowercase().as_str() {
            "center" | "centre" => Some(HelmetCase::Center),
            "high" | "top" => Some(HelmetCase::High),
            "front" | "nvg" => Some(HelmetCase::Front),
            "side" | "ihadss" => Some(HelmetCase::Side),
            "heavy" | "2.95" | "2.95kg" => Some(HelmetCase::Heavy),
            _ => None,
        }
    }

    /// Table 6's row.
    pub fn helmet(self) -> Helmet {
        HELMETS[self as usize]
    }
}

/// One row of Table 6: CG relative to the ear-canal reference point (the intersection of the
/// line through the ear canals with the mid-sagittal plane), and moments of inertia *about that
/// point*, not about the helmet's CG.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helmet {
    /// Which configuration.
    pub case: HelmetCase,
    /// Table 6's configuration name.
    pub configuration: &'static str,
    /// Table 6's description.
    pub description: &'static str,
    /// Mass, kg (2.04 kg except the 2.95 kg helmet).
    pub mass_kg: f64,
    /// CG relative to the ear-canal point, cm.
    pub cg_cm: [f64; 3],
    /// `I_xx, I_yy, I_zz` about the ear-canal point, kg·cm².
    pub inertia_kg_cm2: [f64; 3],
}

/// Table 6 as printed.
pub const HELMETS: [Helmet; 5] = [
    Helmet {
        case: HelmetCase::Center,
        configuration: "Center",
        description: "None",
        mass_kg: 2.04,
        cg_cm: [0.0, 0.0, 0.0],
        inertia_kg_cm2: [348.0, 52.0, 296.0],
    },
    Helmet {
        case: HelmetCase::High,
        configuration: "High",
        description: "SPH-4",
        mass_kg: 2.04,
        cg_cm: [0.0, 0.0, 2.0],
        inertia_kg_cm2: [310.0, 14.0, 296.0],
    },
    Helmet {
        case: HelmetCase::Front,
        configuration: "Front",
        description: "NVG",
        mass_kg: 2.04,
        cg_cm: [2.0, 0.0, 0.0],
        inertia_kg_cm2: [348.0, 64.0, 309.0],
    },
    Helmet {
        case: HelmetCase::Side,
        configuration: "Side",
        description: "IHADSS",
        mass_kg: 2.04,
        cg_cm: [0.0, 2.0, 0.0],
        inertia_kg_cm2: [338.0, 55.0, 286.0],
    },
    Helmet {
        case: HelmetCase::Heavy,
        configuration: "2.95 Kg Helmet",
        description: "None",
        mass_kg: 2.95,
        cg_cm: [0.0, 0.0, 0.0],
        inertia_kg_cm2: [616.0, 33.0, 583.0],
    },
];

/// One row of Table 7 (spring constants for beta_thetaH, N·cm/rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table7Row {
    /// `MASS EFFECTS` or `CENTER OF GRAVITY EFFECTS`.
    pub treatment: &'static str,
    /// Helmet loading.
    pub case: HelmetCase,
    /// "Calculated static values", N·cm/rad.
    pub static_n_cm: f64,
    /// "Required dynamic values", N·cm/rad.
    pub dynamic_n_cm: f64,
}

/// Table 7's treatment of the rows that vary the helmet's CG.
pub const CENTER_OF_GRAVITY_EFFECTS: &str = "center of gravity effects";

/// Table 7's treatment of the rows that vary the helmet's mass.
pub const MASS_EFFECTS: &str = "mass effects";

/// Table 7 as printed (the center 2.04 kg helmet appears twice, with 150 and 156).
pub const TABLE7: [Table7Row; 6] = [
    Table7Row {
        treatment: MASS_EFFECTS,
        case: HelmetCase::Center,
        static_n_cm: 33.0,
        dynamic_n_cm: 150.0,
    },
    Table7Row {
        treatment: MASS_EFFECTS,
        case: HelmetCase::Heavy,
        static_n_cm: 54.2,
        dynamic_n_cm: 150.0,
    },
    Table7Row {
        treatment: CENTER_OF_GRAVITY_EFFECTS,
        case: HelmetCase::Center,
        static_n_cm: 33.0,
        dynamic_n_cm: 156.0,
    },
    Table7Row {
        treatment: CENTER_OF_GRAVITY_EFFECTS,
        case: HelmetCase::Front,
        static_n_cm: 58.4,
        dynamic_n_cm: 168.0,
    },
    Table7Row {
        treatment: CENTER_OF_GRAVITY_EFFECTS,
        case: HelmetCase::High,
        static_n_cm: 74.0,
        dynamic_n_cm: 159.0,
    },
    Table7Row {
        treatment: CENTER_OF_GRAVITY_EFFECTS,
        case: HelmetCase::Side,
        static_n_cm: 49.3,
        dynamic_n_cm: 150.5,
    },
];
