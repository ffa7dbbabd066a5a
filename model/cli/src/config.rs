//! The parameter file (TOML) of the `headneck` command: overrides of the assumptions, of
//! Table 5's aviator and of Table 6's helmets, in the thesis's units. Every field is optional;
//! unknown fields are errors (a typo must not be silently ignored). See
//! `model/cli/examples/parameters.toml` for a documented example.

use serde::Deserialize;

use thesis::case::Assumptions;
use thesis::data::{Aviator, Helmet, HelmetCase, Segment};
use thesis::study::Inputs;
use thesis::units::n_cm_to_n_m;

use crate::units::readable;

/// Overrides of one Table 5 segment.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SegmentFile {
    /// Mass, kg.
    pub mass_kg: Option<f64>,
    /// CG relative to C7-T1, cm.
    pub location_cm: Option<[f64; 3]>,
    /// Principal moments at the CG, kg·cm².
    pub inertia_kg_cm2: Option<[f64; 3]>,
}

/// Overrides of Table 5.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AviatorFile {
    /// The neck.
    pub neck: Option<SegmentFile>,
    /// The head.
    pub head: Option<SegmentFile>,
    /// The A-OC pivot, cm.
    pub pivot_cm: Option<[f64; 3]>,
}

/// Overrides of one Table 6 helmet.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HelmetFile {
    /// Mass, kg.
    pub mass_kg: Option<f64>,
    /// CG relative to the ear-canal point, cm.
    pub cg_cm: Option<[f64; 3]>,
    /// Moments about the ear-canal point, kg·cm².
    pub inertia_kg_cm2: Option<[f64; 3]>,
}

/// Overrides of the assumptions. Springs are in N*cm/rad and gravity in m/s^2, as every
/// input of the command (README, "Units"); the names say so.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssumptionsFile {
    /// Ear-canal point in Table 5's frame, cm.
    pub ear_canal_cm: Option<[f64; 3]>,
    /// Use Table 5's neck inertia as `I^O`.
    pub neck_inertia: Option<bool>,
    /// `beta_thetaN`, N*cm/rad.
    pub beta_theta_n_n_cm_per_rad: Option<f64>,
    /// `beta_phiN`, N*cm/rad.
    pub beta_phi_n_n_cm_per_rad: Option<f64>,
    /// `beta_phiH`, N*cm/rad.
    pub beta_phi_h_n_cm_per_rad: Option<f64>,
    /// Gravity, m/s^2. `gravity`, its name before units were in names, is accepted: its unit
    /// did not change, so it cannot be misread.
    #[serde(alias = "gravity")]
    pub gravity_m_s2: Option<f64>,
}

/// The `[assumptions]` keys whose unit changed, and the key and unit that replace them. A
/// value under an old key is refused, never silently read in the new unit.
pub const RENAMED_KEYS: [(&str, &str); 3] = [
    ("beta_theta_n", "beta_theta_n_n_cm_per_rad"),
    ("beta_phi_n", "beta_phi_n_n_cm_per_rad"),
    ("beta_phi_h", "beta_phi_h_n_cm_per_rad"),
];

/// The whole file.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterFile {
    /// `[assumptions]`.
    pub assumptions: Option<AssumptionsFile>,
    /// `[aviator]`.
    pub aviator: Option<AviatorFile>,
    /// `[helmets.<case>]`, keyed by case name (`center`, `high`, `front`, `side`, `heavy`).
    pub helmets: Option<std::collections::BTreeMap<String, HelmetFile>>,
}

/// Why a parameter file cannot be used.
#[derive(Debug)]
pub enum ConfigError {
    /// Not TOML, or not the file's layout (an unknown field, a wrong type).
    Toml(toml::de::Error),
    /// A value out of range; the message names the field.
    Invalid(String),
}

impl std::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ConfigError::Toml(e) => write!(f, "invalid parameter file: {e}"),
            ConfigError::Invalid(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for ConfigError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            ConfigError::Toml(e) => Some(e),
            ConfigError::Invalid(_) => None,
        }
    }
}

/// The largest distance, cm, a location of the file may give: larger than any head, neck or
/// helmet, so a value beyond it is a unit slip or a typo, not an anthropometric variant.
const MAX_DISTANCE_CM: f64 = 100.0;

/// The largest gravity, m/s², the file may give: about 100 g, beyond any centrifuge or crash
/// pulse the model could describe (it is a small-vibration model).
const MAX_GRAVITY_M_S2: f64 = 1000.0;

/// The stiffest neck spring, N*cm/rad, the file may give: 1e8 N*cm/rad (1e6 N*m/rad) is the
/// top of the study's spring searches and some 10^5 times the thesis's springs; beyond it the
/// spring is a unit slip, and the eigenproblems lose every digit of the other terms.
const MAX_SPRING_N_CM_PER_RAD: f64 = 1e8;

/// The largest principal moment, kg*cm^2, the file may give: 1e6 kg*cm^2 (100 kg*m^2) is
/// some thousand times a head's; beyond it a value is a unit slip.
const MAX_INERTIA_KG_CM2: f64 = 1e6;

/// The largest mass, kg, the file may give: a hundred times a head's.
const MAX_MASS_KG: f64 = 500.0;

fn check_finite(what: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(format!("{what} must be finite, found {}", readable(*v))),
        None => Ok(()),
    }
}

/// A location in cm: finite, and no coordinate beyond [`MAX_DISTANCE_CM`].
fn check_location(what: &str, values: &[f64]) -> Result<(), String> {
    check_finite(what, values)?;
    match values.iter().find(|v| v.abs() > MAX_DISTANCE_CM) {
        Some(v) => Err(format!(
            "{what} has a coordinate of {} cm, beyond {MAX_DISTANCE_CM} cm (larger than any \
             head, neck or helmet: a unit slip?)",
            readable(*v)
        )),
        None => Ok(()),
    }
}

/// A mass in kg: positive, finite, at most [`MAX_MASS_KG`].
fn check_mass(what: &str, m: f64) -> Result<(), String> {
    if m.is_finite() && m > 0.0 && m <= MAX_MASS_KG {
        Ok(())
    } else {
        Err(format!(
            "{what} must be positive and at most {MAX_MASS_KG} kg, found {} kg",
            readable(m)
        ))
    }
}

/// Principal moments in kg*cm^2: finite, none beyond [`MAX_INERTIA_KG_CM2`].
fn check_inertia(what: &str, values: &[f64]) -> Result<(), String> {
    check_finite(what, values)?;
    match values.iter().find(|v| v.abs() > MAX_INERTIA_KG_CM2) {
        Some(v) => Err(format!(
            "{what} has a moment of {} kg*cm^2, beyond {} kg*cm^2 (a thousand times a \
             head's: a unit slip?)",
            readable(*v),
            readable(MAX_INERTIA_KG_CM2)
        )),
        None => Ok(()),
    }?;
    if let Some(v) = values.iter().find(|v| **v < 0.0) {
        return Err(format!(
            "{what} has a negative moment, {} kg*cm^2: moments of inertia are >= 0",
            readable(*v)
        ));
    }
    // Principal moments of any rigid body about any point: each at most the sum of the
    // other two (I_x + I_y - I_z = 2 * integral of z^2 dm >= 0).
    for i in 0..values.len() {
        let others: f64 = values
            .iter()
            .enumerate()
            .filter(|(j, _)| *j != i)
            .map(|(_, v)| v)
            .sum();
        if values[i] > others * (1.0 + 1e-9) {
            return Err(format!(
                "{what} = [{}] kg*cm^2: moment {} exceeds the sum of the other two, which \
                 no rigid body's principal moments do (the triangle inequality)",
                values
                    .iter()
                    .map(|v| readable(*v))
                    .collect::<Vec<_>>()
                    .join(", "),
                i + 1
            ));
        }
    }
    Ok(())
}

fn apply_segment(s: &mut Segment, f: &SegmentFile, name: &str) -> Result<(), String> {
    if let Some(m) = f.mass_kg {
        check_mass(&format!("aviator.{name}.mass_kg"), m)?;
        s.mass_kg = m;
    }
    if let Some(l) = f.location_cm {
        check_location(&format!("aviator.{name}.location_cm"), &l)?;
        s.location_cm = l;
    }
    if let Some(i) = f.inertia_kg_cm2 {
        check_inertia(&format!("aviator.{name}.inertia_kg_cm2"), &i)?;
        s.inertia_kg_cm2 = i;
    }
    Ok(())
}

/// Parses a parameter file and applies it to the thesis's data. Errors name the field.
pub fn parse(text: &str) -> Result<Inputs, ConfigError> {
    refuse_renamed_keys(text)?;
    let file: ParameterFile = toml::from_str(text).map_err(ConfigError::Toml)?;
    apply(file).map_err(ConfigError::Invalid)
}

/// Refuses the keys of [`RENAMED_KEYS`] before the file is read into its layout (where they
/// would be unknown fields, and listing them as expected would invite them back).
fn refuse_renamed_keys(text: &str) -> Result<(), ConfigError> {
    // A text that is not TOML is reported by the layout's reader, with its position.
    let Ok(table) = text.parse::<toml::Table>() else {
        return Ok(());
    };
    let Some(assumptions) = table.get("assumptions").and_then(|a| a.as_table()) else {
        return Ok(());
    };
    match RENAMED_KEYS
        .iter()
        .find(|(old, _)| assumptions.contains_key(*old))
    {
        Some((old, new)) => Err(ConfigError::Invalid(format!(
            "assumptions.{old} is no longer read (it was in N*m/rad): give assumptions.{new}, \
             in N*cm/rad (100 times the old value)"
        ))),
        None => Ok(()),
    }
}

/// The thesis's data with the file's overrides, each checked.
fn apply(file: ParameterFile) -> Result<Inputs, String> {
    let mut inp = Inputs::default();
    if let Some(a) = &file.assumptions {
        apply_assumptions(&mut inp.assumptions, a)?;
    }
    if let Some(av) = &file.aviator {
        apply_aviator(&mut inp.aviator, av)?;
    }
    let mut seen: Vec<(HelmetCase, &str)> = Vec::new();
    for (name, h) in file.helmets.iter().flatten() {
        let case = HelmetCase::from_name(name).ok_or_else(|| {
            format!(
                "unknown helmet `{name}` in [helmets]: expected center, high, front, side or heavy"
            )
        })?;
        if let Some((_, first)) = seen.iter().find(|(c, _)| *c == case) {
            return Err(format!(
                "[helmets.{first}] and [helmets.{name}] both name the {} helmet: give one of them",
                case.name()
            ));
        }
        seen.push((case, name));
        apply_helmet(inp.helmet_mut(case), h, name)?;
    }
    Ok(inp)
}

/// `[assumptions]`: the ear-canal point, the neck inertia switch, the springs and gravity.
fn apply_assumptions(s: &mut Assumptions, a: &AssumptionsFile) -> Result<(), String> {
    if let Some(v) = a.ear_canal_cm {
        check_location("assumptions.ear_canal_cm", &v)?;
        s.ear_canal_cm = v;
    }
    if let Some(v) = a.neck_inertia {
        s.neck_inertia = v;
    }
    for (name, src, dst) in [
        (
            "beta_theta_n_n_cm_per_rad",
            a.beta_theta_n_n_cm_per_rad,
            &mut s.beta_theta_n,
        ),
        (
            "beta_phi_n_n_cm_per_rad",
            a.beta_phi_n_n_cm_per_rad,
            &mut s.beta_phi_n,
        ),
        (
            "beta_phi_h_n_cm_per_rad",
            a.beta_phi_h_n_cm_per_rad,
            &mut s.beta_phi_h,
        ),
    ] {
        if let Some(v) = src {
            if !(v.is_finite() && (0.0..=MAX_SPRING_N_CM_PER_RAD).contains(&v)) {
                return Err(format!(
                    "assumptions.{name} must be between 0 and {} N*cm/rad, found {} N*cm/rad",
                    readable(MAX_SPRING_N_CM_PER_RAD),
                    readable(v)
                ));
            }
            *dst = n_cm_to_n_m(v);
        }
    }
    if let Some(v) = a.gravity_m_s2 {
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!(
                "assumptions.gravity_m_s2 must be finite and >= 0, found {} m/s^2",
                readable(v)
            ));
        }
        if v > MAX_GRAVITY_M_S2 {
            return Err(format!(
                "assumptions.gravity_m_s2 = {} m/s^2 is beyond {MAX_GRAVITY_M_S2} m/s^2 (about \
                 100 g): not a posture this small-vibration model describes",
                readable(v)
            ));
        }
        s.gravity = v;
    }
    Ok(())
}

/// `[aviator]`: Table 5's neck, head and pivot.
fn apply_aviator(av: &mut Aviator, f: &AviatorFile) -> Result<(), String> {
    if let Some(n) = &f.neck {
        apply_segment(&mut av.neck, n, "neck")?;
    }
    if let Some(h) = &f.head {
        apply_segment(&mut av.head, h, "head")?;
    }
    if let Some(p) = f.pivot_cm {
        check_location("aviator.pivot_cm", &p)?;
        // P is the top of the neck, measured from the C7-T1 origin O: the model is an upright
        // neck (an inverted pendulum), so P must be above O.
        if p[2] <= 0.0 {
            return Err(format!(
                "aviator.pivot_cm = [{}] cm puts the head pivot P at or below the C7-T1 origin O \
                 (its z must be positive): the model describes an upright neck (a sign slip?)",
                p.map(readable).join(", ")
            ));
        }
        av.pivot_cm = p;
    }
    Ok(())
}

/// `[helmets.<name>]`: one of Table 6's helmets.
fn apply_helmet(slot: &mut Helmet, h: &HelmetFile, name: &str) -> Result<(), String> {
    if let Some(m) = h.mass_kg {
        check_mass(&format!("helmets.{name}.mass_kg"), m)?;
        slot.mass_kg = m;
    }
    if let Some(c) = h.cg_cm {
        check_location(&format!("helmets.{name}.cg_cm"), &c)?;
        slot.cg_cm = c;
    }
    if let Some(i) = h.inertia_kg_cm2 {
        check_inertia(&format!("helmets.{name}.inertia_kg_cm2"), &i)?;
        slot.inertia_kg_cm2 = i;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aliases_of_one_helmet_and_implausible_sizes_are_refused() {
        let e = parse("[helmets.top]\nmass_kg = 2.0\n[helmets.high]\nmass_kg = 3.0\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("both name the high helmet"), "{e}");
        let e = parse("[assumptions]\ngravity = 1e308\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("gravity_m_s2 = 1e308 m/s^2 is beyond 1000 m/s^2"),
            "{e}"
        );
        assert!(
            parse("[assumptions]\ngravity = 98.1\n").is_ok(),
            "10 g is accepted"
        );
        for (file, field) in [
            (
                "[assumptions]\near_canal_cm = [1e200, 0, 0]\n",
                "assumptions.ear_canal_cm",
            ),
            ("[aviator]\npivot_cm = [0, 0, 250]\n", "aviator.pivot_cm"),
            (
                "[aviator.head]\nlocation_cm = [0, -101, 0]\n",
                "aviator.head.location_cm",
            ),
            (
                "[helmets.side]\ncg_cm = [0, 0, 1000]\n",
                "helmets.side.cg_cm",
            ),
        ] {
            let e = parse(file).unwrap_err().to_string();
            assert!(
                e.contains(field) && e.contains("beyond 100 cm"),
                "{file}: {e}"
            );
        }
        // The head pivot P at or below the C7-T1 origin O: a hanging neck, refused naming the key.
        for (file, field) in [
            (
                "[aviator]\npivot_cm = [0, 0, 0]\n",
                "aviator.pivot_cm = [0, 0, 0] cm puts the head pivot P at or below",
            ),
            (
                "[aviator]\npivot_cm = [-1, -1, -1]\n",
                "aviator.pivot_cm = [-1, -1, -1] cm puts",
            ),
        ] {
            let e = parse(file).unwrap_err().to_string();
            assert!(e.contains(field), "{file}: {e}");
        }
        for (file, field) in [
            ("[aviator.head]\nmass_kg = 1e300\n", "aviator.head.mass_kg"),
            (
                "[helmets.center]\nmass_kg = 1e200\n",
                "helmets.center.mass_kg",
            ),
            (
                "[aviator.head]\ninertia_kg_cm2 = [1e308, 1, 1]\n",
                "aviator.head.inertia_kg_cm2",
            ),
            (
                "[assumptions]\nbeta_theta_n_n_cm_per_rad = 1e300\n",
                "assumptions.beta_theta_n_n_cm_per_rad",
            ),
        ] {
            let e = parse(file).unwrap_err().to_string();
            assert!(e.contains(field) && !e.contains("000000"), "{file}: {e}");
        }
    }

    #[test]
    fn overrides_apply_and_mistakes_are_named() {
        let i = parse(
            "[assumptions]\nbeta_theta_n_n_cm_per_rad = 3000.0\ngravity_m_s2 = 9.0\n\
             [helmets.front]\nmass_kg = 2.5\n",
        )
        .unwrap();
        assert!(
            (i.assumptions.beta_theta_n - 30.0).abs() < 1e-12,
            "N*cm/rad in, N*m/rad inside"
        );
        assert_eq!(i.assumptions.gravity, 9.0);
        assert_eq!(
            parse("[assumptions]\ngravity = 9.5\n")
                .unwrap()
                .assumptions
                .gravity,
            9.5
        );
        assert_eq!(i.helmet(HelmetCase::Front).mass_kg, 2.5);
        assert!(parse("[aviator.head]\nmass_kg = -4.0\n")
            .unwrap_err()
            .to_string()
            .contains("aviator.head.mass_kg"));
        assert!(parse("[helmets.purple]\nmass_kg = 2.0\n")
            .unwrap_err()
            .to_string()
            .contains("unknown helmet"));
        let e = parse("[assumptions]\nbeta_theta = 3\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown field"), "{e}");
        assert!(
            !e.contains("`beta_theta_n`"),
            "an old key is not offered: {e}"
        );
        assert!(parse("this is not toml")
            .unwrap_err()
            .to_string()
            .contains("invalid parameter file"));
    }

    #[test]
    fn impossible_moments_are_refused_naming_the_field() {
        let e = parse("[aviator.head]\ninertia_kg_cm2 = [-5, 1, 1]\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("aviator.head.inertia_kg_cm2 has a negative moment, -5 kg*cm^2"),
            "{e}"
        );
        let e = parse("[helmets.side]\ninertia_kg_cm2 = [1000, 1, 1]\n")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("helmets.side.inertia_kg_cm2 = [1000, 1, 1] kg*cm^2: moment 1 exceeds"),
            "{e}"
        );
        assert!(parse("[helmets.side]\ninertia_kg_cm2 = [2, 1, 1]\n").is_ok());
    }

    #[test]
    fn keys_whose_unit_changed_are_refused_naming_the_new_key() {
        for (old, new) in RENAMED_KEYS {
            let e = parse(&format!("[assumptions]\n{old} = 20.0\n"))
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("assumptions.{new}")) && e.contains("N*m/rad"),
                "{e}"
            );
        }
    }

    #[test]
    fn the_shipped_example_parses() {
        let text = include_str!("../examples/parameters.toml");
        let i = parse(text).unwrap();
        assert_eq!(i.helmets.len(), 5);
    }
}
