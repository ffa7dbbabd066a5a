//! The parameter file (TOML) of the `headneck` command: overrides of the assumptions, of
//! Table 5's aviator and of Table 6's helmets, in the thesis's units. Every field is optional;
//! unknown fields are errors (a typo must not be silently ignored). See
//! `model/cli/examples/parameters.toml` for a documented example.

use serde::Deserialize;

use thesis::case::Assumptions;
use thesis::data::{Aviator, Helmet, HelmetCase, Segment};
use thesis::study::Inputs;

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

/// Overrides of the assumptions (SI for springs, as documented on [`thesis::case::Assumptions`]).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AssumptionsFile {
    /// Ear-canal point in Table 5's frame, cm.
    pub ear_canal_cm: Option<[f64; 3]>,
    /// Use Table 5's neck inertia as `I^O`.
    pub neck_inertia: Option<bool>,
    /// `beta_thetaN`, N·m/rad.
    pub beta_theta_n: Option<f64>,
    /// `beta_phiN`, N·m/rad.
    pub beta_phi_n: Option<f64>,
    /// `beta_phiH`, N·m/rad.
    pub beta_phi_h: Option<f64>,
    /// Gravity, m/s².
    pub gravity: Option<f64>,
}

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

/// A number as a person reads it: plain in the usual range, in scientific notation when it
/// would print with more than a handful of digits (`1e308`, not 309 digits).
fn readable(v: f64) -> String {
    if v != 0.0 && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

fn check_finite(what: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(v) => Err(format!("{what} must be finite, found {v}")),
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

fn apply_segment(s: &mut Segment, f: &SegmentFile, name: &str) -> Result<(), String> {
    if let Some(m) = f.mass_kg {
        if !(m.is_finite() && m > 0.0) {
            return Err(format!(
                "aviator.{name}.mass_kg must be positive, found {m}"
            ));
        }
        s.mass_kg = m;
    }
    if let Some(l) = f.location_cm {
        check_location(&format!("aviator.{name}.location_cm"), &l)?;
        s.location_cm = l;
    }
    if let Some(i) = f.inertia_kg_cm2 {
        check_finite(&format!("aviator.{name}.inertia_kg_cm2"), &i)?;
        s.inertia_kg_cm2 = i;
    }
    Ok(())
}

/// Parses a parameter file and applies it to the thesis's data. Errors name the field.
pub fn parse(text: &str) -> Result<Inputs, ConfigError> {
    let file: ParameterFile = toml::from_str(text).map_err(ConfigError::Toml)?;
    apply(file).map_err(ConfigError::Invalid)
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
        ("beta_theta_n", a.beta_theta_n, &mut s.beta_theta_n),
        ("beta_phi_n", a.beta_phi_n, &mut s.beta_phi_n),
        ("beta_phi_h", a.beta_phi_h, &mut s.beta_phi_h),
        ("gravity", a.gravity, &mut s.gravity),
    ] {
        if let Some(v) = src {
            if !(v.is_finite() && v >= 0.0) {
                return Err(format!(
                    "assumptions.{name} must be finite and >= 0, found {v}"
                ));
            }
            if name == "gravity" && v > MAX_GRAVITY_M_S2 {
                return Err(format!(
                    "assumptions.gravity = {} m/s^2 is beyond {MAX_GRAVITY_M_S2} m/s^2 (about \
                     100 g): not a posture this small-vibration model describes",
                    readable(v)
                ));
            }
            *dst = v;
        }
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
        av.pivot_cm = p;
    }
    Ok(())
}

/// `[helmets.<name>]`: one of Table 6's helmets.
fn apply_helmet(slot: &mut Helmet, h: &HelmetFile, name: &str) -> Result<(), String> {
    if let Some(m) = h.mass_kg {
        if !(m.is_finite() && m > 0.0) {
            return Err(format!(
                "helmets.{name}.mass_kg must be positive, found {m}"
            ));
        }
        slot.mass_kg = m;
    }
    if let Some(c) = h.cg_cm {
        check_location(&format!("helmets.{name}.cg_cm"), &c)?;
        slot.cg_cm = c;
    }
    if let Some(i) = h.inertia_kg_cm2 {
        check_finite(&format!("helmets.{name}.inertia_kg_cm2"), &i)?;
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
            e.contains("gravity = 1e308 m/s^2 is beyond 1000 m/s^2"),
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
        assert_eq!(readable(1e308), "1e308");
        assert_eq!(readable(12.5), "12.5");
    }

    #[test]
    fn overrides_apply_and_mistakes_are_named() {
        let i =
            parse("[assumptions]\nbeta_theta_n = 30.0\n[helmets.front]\nmass_kg = 2.5\n").unwrap();
        assert_eq!(i.assumptions.beta_theta_n, 30.0);
        assert_eq!(i.helmet(HelmetCase::Front).mass_kg, 2.5);
        assert!(parse("[aviator.head]\nmass_kg = -4.0\n")
            .unwrap_err()
            .to_string()
            .contains("aviator.head.mass_kg"));
        assert!(parse("[helmets.purple]\nmass_kg = 2.0\n")
            .unwrap_err()
            .to_string()
            .contains("unknown helmet"));
        assert!(parse("[assumptions]\nbeta_theta = 3\n")
            .unwrap_err()
            .to_string()
            .contains("unknown field"));
        assert!(parse("this is not toml")
            .unwrap_err()
            .to_string()
            .contains("invalid parameter file"));
    }

    #[test]
    fn the_shipped_example_parses() {
        let text = include_str!("../examples/parameters.toml");
        let i = parse(text).unwrap();
        assert_eq!(i.helmets.len(), 5);
    }
}
