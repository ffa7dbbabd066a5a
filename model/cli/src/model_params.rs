//! The parameter file of a model that is not a thesis case model (`--params FILE` with
//! `--model NAME` or `--model-file FILE`): the model's parameters by their declared names, its
//! operating point by coordinate, and what to analyse. Every value names its unit, as every
//! key and column does (README, "Units"):
//!
//! ```toml
//! [parameters]
//! len_h = "4.5 cm"          # a value with its unit, any unit of the declared dimension
//! beta_theta_h_n_cm_per_rad = 1500   # or a unit suffix on the name, and a number
//! m_h_kg = 6.3
//!
//! [operating_point]          # q0 by coordinate (the declared operating point elsewhere)
//! theta_n = "10 deg"
//! equilibrium = true         # solve the static equilibrium from these values as the guess
//!
//! [analysis]
//! channel = "x"              # the excitation channel to analyse
//! outputs = ["head.x"]       # the outputs whose transmissibility to report
//! ```
//!
//! A parameter left out keeps its declared default; one without a default must be given. A
//! bare number under the plain name is refused unless the quantity is dimensionless (its unit
//! would be a guess). Unknown sections, parameters and coordinates are errors naming the valid
//! ones; a unit of the wrong dimension is an error naming both.

use model::dynamic::DynModel;
use model::study::OperatingPoint;
use model::units::{parse_quantity, unit_of_suffix, Unit};
use model::Declared;

use crate::units::readable;

/// What a parameter file gives a model.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelParameters {
    /// Every parameter's value in its declared unit, declaration order.
    pub values: Vec<f64>,
    /// Where to linearize.
    pub operating_point: OperatingPoint,
    /// `[analysis] channel`, if given.
    pub channel: Option<String>,
    /// `[analysis] outputs`, if given.
    pub outputs: Option<Vec<String>>,
    /// The parameters the file set, by declaration index.
    pub given: Vec<usize>,
}

/// The sections a model's parameter file may have.
const SECTIONS: [&str; 3] = ["parameters", "operating_point", "analysis"];

/// The sections of the thesis's parameter file, refused here with a pointer to it.
const THESIS_SECTIONS: [&str; 3] = ["assumptions", "aviator", "helmets"];

/// The declared defaults and operating point of `model`, with no file.
pub fn defaults(model: &dyn DynModel) -> Result<ModelParameters, String> {
    resolve(model, None)
}

/// Reads a model's parameter file `text` (named `file` in messages) against `model`.
pub fn parse(model: &dyn DynModel, text: &str) -> Result<ModelParameters, String> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| format!("invalid parameter file: {e}"))?;
    resolve(model, Some(&table))
}

fn resolve(model: &dyn DynModel, table: Option<&toml::Table>) -> Result<ModelParameters, String> {
    let d = model.description();
    let empty = toml::Table::new();
    let table = table.unwrap_or(&empty);
    for key in table.keys() {
        if THESIS_SECTIONS.contains(&key.as_str()) {
            return Err(format!(
                "[{key}] belongs to the parameter file of the thesis's models (--model 1dof, \
                 4dof or 6dof); a parameter file of {} has [parameters], [operating_point] and \
                 [analysis]",
                model.name()
            ));
        }
        if !SECTIONS.contains(&key.as_str()) {
            return Err(format!(
                "unknown section `{key}`: a model's parameter file has [parameters], \
                 [operating_point] and [analysis]"
            ));
        }
    }
    let section = |name: &str| -> Result<Option<&toml::Table>, String> {
        match table.get(name) {
            None => Ok(None),
            Some(toml::Value::Table(t)) => Ok(Some(t)),
            Some(_) => Err(format!("`{name}` must be a section, [{name}]")),
        }
    };
    // Parameters: the declared defaults, then the file's values.
    let declared: Vec<&Declared> = d.parameters.iter().map(|p| &p.declared).collect();
    let mut values: Vec<Option<f64>> = d.parameters.iter().map(|p| p.default).collect();
    let mut given = Vec::new();
    if let Some(t) = section("parameters")? {
        for (key, value) in t {
            let (index, v) = quantity("parameters", &declared, key, value)?;
            if given.contains(&index) {
                return Err(format!(
                    "[parameters] gives `{}` twice (under two unit spellings)",
                    declared[index].name
                ));
            }
            given.push(index);
            values[index] = Some(v);
        }
    }
    let missing: Vec<&str> = values
        .iter()
        .zip(&declared)
        .filter(|(v, _)| v.is_none())
        .map(|(_, d)| &*d.name)
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "{} declares no default for {}: give {} in [parameters] (with a unit: `{} = \"1.5 {}\"`)",
            model.name(),
            missing.join(", "),
            if missing.len() == 1 { "it" } else { "them" },
            missing[0],
            declared[values.iter().position(Option::is_none).unwrap_or(0)].unit
        ));
    }
    let values: Vec<f64> = values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect();
    // The operating point: the declared one, then the file's coordinates.
    let coordinates: Vec<&Declared> = d.coordinates.iter().collect();
    let mut q0 = d.operating_point.to_vec();
    let mut equilibrium = false;
    let mut set_coordinates = Vec::new();
    if let Some(t) = section("operating_point")? {
        for (key, value) in t {
            if key == "equilibrium" {
                equilibrium = value.as_bool().ok_or_else(|| {
                    "operating_point.equilibrium must be true or false".to_string()
                })?;
                continue;
            }
            let (index, v) = quantity("operating_point", &coordinates, key, value)?;
            if set_coordinates.contains(&index) {
                return Err(format!(
                    "[operating_point] gives `{}` twice (under two unit spellings)",
                    coordinates[index].name
                ));
            }
            set_coordinates.push(index);
            q0[index] = v;
        }
    }
    let operating_point = match (equilibrium, set_coordinates.is_empty()) {
        (true, _) => OperatingPoint::Equilibrium { guess: q0 },
        (false, true) => OperatingPoint::Declared,
        (false, false) => OperatingPoint::Given(q0),
    };
    // What to analyse.
    let (mut channel, mut outputs) = (None, None);
    if let Some(t) = section("analysis")? {
        for (key, value) in t {
            match key.as_str() {
                "channel" => {
                    let c = value
                        .as_str()
                        .ok_or("analysis.channel must be a channel's name, e.g. \"x\"")?;
                    if model.channel_index(c).is_none() {
                        return Err(format!(
                            "analysis.channel = \"{c}\": {} has no channel `{c}` (it has {})",
                            model.name(),
                            names(&d.channels)
                        ));
                    }
                    channel = Some(c.to_string());
                }
                "outputs" => {
                    let list = value
                        .as_array()
                        .ok_or("analysis.outputs must be a list of output names")?;
                    let mut v = Vec::new();
                    for o in list {
                        let o = o
                            .as_str()
                            .ok_or("analysis.outputs must be a list of output names")?;
                        if model.output_index(o).is_none() {
                            return Err(format!(
                                "analysis.outputs names `{o}`, which {} does not have (it has \
                                 {})",
                                model.name(),
                                names(&d.outputs)
                            ));
                        }
                        v.push(o.to_string());
                    }
                    outputs = Some(v);
                }
                other => {
                    return Err(format!(
                        "unknown key `analysis.{other}`: [analysis] has `channel` and `outputs`"
                    ))
                }
            }
        }
    }
    Ok(ModelParameters {
        values,
        operating_point,
        channel,
        outputs,
        given,
    })
}

/// The names of a list of declarations, comma-separated (or `none`).
fn names(list: &[Declared]) -> String {
    if list.is_empty() {
        return "none".into();
    }
    list.iter().map(|d| &*d.name).collect::<Vec<_>>().join(", ")
}

/// The declaration a key names and the key's value in the declared unit: `name = "4.5 cm"`,
/// `name_cm = 4.5`, or `name = 4.5` for a dimensionless quantity.
fn quantity(
    section: &str,
    declared: &[&Declared],
    key: &str,
    value: &toml::Value,
) -> Result<(usize, f64), String> {
    let number = |v: &toml::Value| -> Option<f64> {
        v.as_float().or_else(|| v.as_integer().map(|i| i as f64))
    };
    let declared_unit = |d: &Declared| -> Result<Unit, String> {
        if d.unit.trim().is_empty() {
            return Ok(Unit::none());
        }
        Unit::parse(&d.unit).map_err(|e| {
            format!(
                "{section}.{key}: `{}` is declared in `{}`, which this reads no unit from ({e})",
                d.name, d.unit
            )
        })
    };
    let finite = |v: f64| -> Result<f64, String> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(format!(
                "{section}.{key} must be finite, found {}",
                readable(v)
            ))
        }
    };
    // The plain name: a value with its unit (or a bare number if dimensionless).
    if let Some(index) = declared.iter().position(|d| d.name == key) {
        let d = declared[index];
        let unit = declared_unit(d)?;
        return match value {
            toml::Value::String(text) => {
                let (v, typed) =
                    parse_quantity(text).map_err(|e| format!("{section}.{key}: {e}"))?;
                let typed = typed.unwrap_or_else(Unit::none);
                if typed.dimension != unit.dimension {
                    return Err(format!(
                        "{section}.{key} = \"{text}\" is {}, where `{key}` is {} (declared in \
                         `{}`)",
                        typed.dimension.describe(),
                        unit.dimension.describe(),
                        d.unit
                    ));
                }
                Ok((index, finite(v * typed.factor / unit.factor)?))
            }
            v if number(v).is_some() && unit.dimension == model::units::Dimension::NONE => {
                Ok((index, finite(number(v).unwrap_or(f64::NAN))?))
            }
            v if number(v).is_some() => {
                let shown = model::units::shown(&unit);
                let n = number(v).unwrap_or(f64::NAN);
                Err(format!(
                    "{section}.{key} = {} has no unit: write `{key}{} = {}` or `{key} = \"{} \
                     {}\"`",
                    readable(n),
                    shown.suffix,
                    readable(n),
                    readable(n),
                    shown.written
                ))
            }
            _ => Err(format!(
                "{section}.{key} must be a value with its unit, e.g. `{key} = \"1.5 {}\"`",
                d.unit
            )),
        };
    }
    // A unit suffix on the name: the longest declared name the key starts with whose rest
    // names a unit.
    let mut candidates: Vec<(usize, Unit)> = declared
        .iter()
        .enumerate()
        .filter_map(|(i, d)| {
            let rest = key.strip_prefix(&*d.name)?;
            let unit = unit_of_suffix(rest)?;
            Some((i, unit))
        })
        .collect();
    candidates.sort_by_key(|(i, _)| std::cmp::Reverse(declared[*i].name.len()));
    let Some((index, typed)) = candidates.into_iter().next() else {
        return Err(format!(
            "unknown key `{section}.{key}`: the model's {} are {}",
            if section == "parameters" {
                "parameters"
            } else {
                "coordinates"
            },
            declared
                .iter()
                .map(|d| &*d.name)
                .collect::<Vec<_>>()
                .join(", ")
        ));
    };
    let d = declared[index];
    let unit = declared_unit(d)?;
    if typed.dimension != unit.dimension {
        return Err(format!(
            "{section}.{key}: the suffix `{}` names {}, where `{}` is {} (declared in `{}`)",
            &key[d.name.len()..],
            typed.dimension.describe(),
            d.name,
            unit.dimension.describe(),
            d.unit
        ));
    }
    let v = number(value).ok_or_else(|| {
        format!("{section}.{key} must be a number (in the unit its name ends in)")
    })?;
    Ok((index, finite(v * typed.factor / unit.factor)?))
}
