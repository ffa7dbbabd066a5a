//! What every command does the same way for a model that is not a thesis case model
//! (`--model NAME`, `--model-file FILE`): its setup from the declared defaults and
//! `--params`, the line that says what was analysed, the warning when the operating point is
//! not an equilibrium, the damping, the channel and the outputs, and the units of what is
//! printed. The numbers come from `model::study`.

use model::analysis::modal::Damping;
use model::dynamic::DynModel;
use model::study::{OperatingPoint, Setup};
use model::units::{shown, Dimension, Shown, Unit};

use crate::model_params::{self, ModelParameters};
use crate::units::readable;
use crate::{CliError, Run};

/// The parameter file's values for `model` (or its declared defaults without one).
pub fn parameters(model: &dyn DynModel, run: &Run) -> Result<ModelParameters, CliError> {
    match run.params_text()? {
        None => model_params::defaults(model).map_err(CliError::msg),
        Some((path, text)) => model_params::parse(model, &text)
            .map_err(|e| CliError::msg(format!("{}: {e}", path.display()))),
    }
}

/// The setup of `model` from `params`.
pub fn setup<'m>(model: &'m dyn DynModel, params: &ModelParameters) -> Result<Setup<'m>, CliError> {
    Setup::new(model, params.values.clone(), params.operating_point.clone())
        .map_err(|e| CliError::context(model.name(), e))
}

/// How a declared unit is shown (the convention's unit of its dimension); a unit that does
/// not parse is shown as declared.
pub fn shown_unit(declared: &str) -> Shown {
    match Unit::parse(declared) {
        Ok(u) => shown(&u),
        Err(_) if declared.trim().is_empty() => shown(&Unit::none()),
        Err(_) => Shown {
            written: declared.chars().filter(|c| !c.is_whitespace()).collect(),
            suffix: String::new(),
            per_declared: 1.0,
        },
    }
}

/// A value in a declared unit, with the unit it is shown in: `0.179853 rad`, `4.5 cm`.
pub fn with_unit(value: f64, declared: &str) -> String {
    let s = shown_unit(declared);
    let v = readable(s.from_declared(value));
    if s.written.is_empty() {
        v
    } else {
        format!("{v} {}", s.written)
    }
}

/// `theta_n 0.179853 rad, phi_n 0 rad, ...`: the setup's operating point.
pub fn operating_point(setup: &Setup) -> String {
    setup
        .model
        .description()
        .coordinates
        .iter()
        .zip(&setup.q0)
        .map(|(c, v)| format!("{} {}", c.name, with_unit(*v, &c.unit)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The line that says which model, parameters and operating point were analysed, and a
/// warning line when the operating point is not a static equilibrium (stating `r0`).
pub fn header(setup: &Setup, label: &str, params: &ModelParameters) -> String {
    let m = setup.model;
    let where_ = match (&params.operating_point, &setup.equilibrium) {
        (_, Some(e)) => format!(
            "at its static equilibrium ({} Newton iterations, |r0| {})",
            e.iterations,
            readable(e.residual_norm)
        ),
        (OperatingPoint::Declared, _) => "at its declared operating point".to_string(),
        _ => "at the operating point of the parameter file".to_string(),
    };
    let given = if params.given.is_empty() {
        "its declared parameters".to_string()
    } else {
        let mut given = params.given.clone();
        given.sort_unstable();
        format!(
            "its declared parameters with {} from the parameter file",
            given
                .iter()
                .map(|&k| &*m.description().parameters[k].declared.name)
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let mut text = format!(
        "{label}: {} coordinate{}, {given}, {where_} q0 = ({})\n",
        m.dof(),
        if m.dof() == 1 { "" } else { "s" },
        operating_point(setup)
    );
    if !setup.is_equilibrium() {
        text.push_str(&format!("warning: {}\n", non_equilibrium(setup)));
    }
    text
}

/// What the warning says when `q0` is not a static equilibrium: the largest entries of `r0`
/// with their units.
pub fn non_equilibrium(setup: &Setup) -> String {
    let coords = &setup.model.description().coordinates;
    let r0 = setup.residual();
    let mut entries: Vec<(usize, f64)> = r0.iter().copied().enumerate().collect();
    entries.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    let listed: Vec<String> = entries
        .iter()
        .filter(|(_, v)| *v != 0.0)
        .take(3)
        .map(|&(i, v)| format!("{} {}", coords[i].name, force_value(v, &coords[i].unit)))
        .collect();
    format!(
        "the operating point is not a static equilibrium: the static residual r0 is {} (largest \
         first); the analyses linearize about it as if forces the model does not contain (a \
         preload) held it there. Set `equilibrium = true` in [operating_point] to solve for one",
        listed.join(", ")
    )
}

/// The generalized force's unit of a coordinate declared in `unit`: energy per unit of the
/// coordinate, written as a torque for an angle (`N*m`: the radian is dimensionless in SI) and
/// a force for a length (`N`); `J/(unit)` for anything else.
pub fn force_unit(coordinate_unit: &str) -> String {
    match Unit::parse(coordinate_unit) {
        Ok(u) if u.dimension == Dimension::ANGLE && u.factor == 1.0 => "N*m".into(),
        Ok(u) if u.dimension == Dimension::LENGTH && u.factor == 1.0 => "N".into(),
        Ok(u) => format!("J/({})", u.written),
        Err(_) => format!("J/({coordinate_unit})"),
    }
}

fn force_value(v: f64, coordinate_unit: &str) -> String {
    format!("{} {}", readable(v), force_unit(coordinate_unit))
}

/// The damping of a run: modal with `ratio` when given; otherwise the model's own dissipation
/// when it declares one, else the thesis's modal 19%.
pub fn damping(model: &dyn DynModel, ratio: Option<f64>) -> Result<Damping, CliError> {
    match ratio {
        Some(r) => Ok(Damping::Modal {
            ratio: super::damping_ratio(r)?,
        }),
        None if model.description().dissipation => Ok(Damping::Model),
        None => Ok(Damping::Modal {
            ratio: thesis::study::THESIS_MODAL_DAMPING_RATIO,
        }),
    }
}

/// The damping as the summary names it.
pub fn describe_damping(d: Damping) -> String {
    match d {
        Damping::Model => "the model's own damping (its dissipation function, C0)".into(),
        Damping::Modal { ratio } => {
            format!("modal damping ratio {} in every mode", readable(ratio))
        }
        Damping::Rayleigh { alpha, beta } => format!(
            "Rayleigh damping alpha = {} 1/s, beta = {} s",
            readable(alpha),
            readable(beta)
        ),
    }
}

/// The excitation channel a run analyses: `--channel`, else `[analysis] channel`, else the
/// model's first channel.
pub fn channel(
    model: &dyn DynModel,
    flag: Option<&str>,
    params: &ModelParameters,
) -> Result<usize, CliError> {
    let d = model.description();
    if d.channels.is_empty() {
        return Err(CliError::msg(format!(
            "{} has no excitation channel: it has no response to base motion",
            model.name()
        )));
    }
    let name = flag.or(params.channel.as_deref());
    match name {
        None => Ok(0),
        Some(n) => model.channel_index(n).ok_or_else(|| {
            CliError::msg(format!(
                "{} has no excitation channel `{n}`: it has {}",
                model.name(),
                d.channels
                    .iter()
                    .map(|c| &*c.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        }),
    }
}

/// The outputs a run reports: `--outputs`, else `[analysis] outputs`, else every output.
pub fn outputs(
    model: &dyn DynModel,
    flag: &[String],
    params: &ModelParameters,
) -> Result<Vec<usize>, CliError> {
    let d = model.description();
    let names: Vec<String> = if !flag.is_empty() {
        flag.to_vec()
    } else if let Some(o) = &params.outputs {
        o.clone()
    } else {
        return Ok((0..d.outputs.len()).collect());
    };
    names
        .iter()
        .map(|n| {
            model.output_index(n).ok_or_else(|| {
                CliError::msg(format!(
                    "{} has no output `{n}`: it has {}",
                    model.name(),
                    if d.outputs.is_empty() {
                        "none".to_string()
                    } else {
                        d.outputs
                            .iter()
                            .map(|c| &*c.name)
                            .collect::<Vec<_>>()
                            .join(", ")
                    }
                ))
            })
        })
        .collect()
}

/// A name as a column name: `head.x` is `head_x`.
pub fn column(name: &str) -> String {
    name.replace('.', "_")
}

/// The unit of a response per unit base acceleration: as written (`rad per m/s^2`), as a
/// column suffix (`_rad_per_m_s2`), and the factor from the declared units to the shown ones.
#[derive(Debug, Clone, PartialEq)]
pub struct PerBase {
    /// As printed.
    pub written: String,
    /// Column suffix.
    pub suffix: String,
    /// Shown per declared.
    pub factor: f64,
}

/// The unit of a quantity declared in `numerator` per unit base acceleration of a channel
/// declared in `channel` (a coordinate's response, or, with the output's unit, its
/// acceleration over the base's: the transmissibility, dimensionless when both are lengths).
pub fn per_base_acceleration(numerator: &str, channel: &str) -> PerBase {
    let num = shown_unit(numerator);
    let acc = match Unit::parse(channel) {
        Ok(u) => {
            let d = Dimension::TIME
                .powi(2)
                .and_then(|t2| u.dimension.per(t2))
                .unwrap_or(u.dimension);
            shown(&Unit {
                dimension: d,
                factor: u.factor,
                written: format!("{}/s^2", u.written),
            })
        }
        Err(_) => shown_unit(""),
    };
    let n = if num.written.is_empty() {
        "1".to_string()
    } else {
        num.written.clone()
    };
    PerBase {
        written: format!("{n} per {}", acc.written),
        suffix: format!("{}_per{}", num.suffix, acc.suffix),
        factor: num.per_declared / acc.per_declared,
    }
}

/// The transmissibility's unit of an output declared in `output` over a channel declared in
/// `channel`: a ratio of accelerations, dimensionless (no suffix) when the two have one
/// dimension, else [`per_base_acceleration`] of the output's unit.
pub fn transmissibility_unit(output: &str, channel: &str) -> PerBase {
    match (Unit::parse(output), Unit::parse(channel)) {
        (Ok(o), Ok(c)) if o.dimension == c.dimension => PerBase {
            written: String::new(),
            suffix: String::new(),
            factor: o.factor / c.factor,
        },
        _ => per_base_acceleration(output, channel),
    }
}
