//! Which model a command analyses: `--model NAME` (a thesis model under its helmet cases, or a
//! catalog model) or `--model-file FILE` (derived when the command runs).

use model::dynamic::DynModel;
use model::loaded::{LoadError, LoadedModel};
use thesis::study::ModelKind;

use crate::args::{ModelArg, ModelArgs};
use crate::CliError;

/// The model of a run.
pub enum Selected {
    /// A thesis model under the helmet cases (`--model 1dof|4dof|6dof`, the default).
    Thesis(ModelKind),
    /// Any other model, with its declared defaults overridden by `--params`.
    Generic(Generic),
}

/// A model that is not one of the thesis's case models.
pub enum Generic {
    /// A catalog model, compiled.
    Catalog(&'static dyn DynModel),
    /// A model file, derived at run time.
    File(Box<LoadedModel>),
}

impl Generic {
    /// The model.
    pub fn model(&self) -> &dyn DynModel {
        match self {
            Generic::Catalog(m) => *m,
            Generic::File(m) => m.as_ref(),
        }
    }

    /// How messages name it: `HeadNeck4`, `Torso3 (model file torso.lagrangian)`.
    pub fn label(&self) -> String {
        match self {
            Generic::Catalog(m) => m.name().to_string(),
            Generic::File(m) => format!("{} (model file {})", m.name(), m.origin()),
        }
    }
}

/// Whether the arguments name a model other than a thesis case model (no file is read).
pub fn is_generic(args: &ModelArgs) -> bool {
    args.model_file.is_some() || matches!(args.model, Some(ModelArg::Catalog(_)))
}

/// The model the arguments name, `default` when they name none.
pub fn select(args: &ModelArgs, default: ModelKind) -> Result<Selected, CliError> {
    if let Some(path) = &args.model_file {
        return load(path, args.model_name.as_deref())
            .map(|m| Selected::Generic(Generic::File(Box::new(m))));
    }
    match args.model {
        None => Ok(Selected::Thesis(default)),
        Some(ModelArg::Thesis(kind)) => Ok(Selected::Thesis(kind)),
        Some(ModelArg::Catalog(name)) => model::models::catalog::dynamic(name)
            .map(|m| Selected::Generic(Generic::Catalog(m)))
            .ok_or_else(|| CliError::msg(format!("no catalog model `{name}`"))),
    }
}

/// Loads a model file; its diagnostics are printed as the compiler prints the macro's.
pub fn load(path: &std::path::Path, name: Option<&str>) -> Result<LoadedModel, CliError> {
    LoadedModel::from_file(path, name).map_err(|e| match e {
        LoadError::Model(d) => CliError::rendered(d),
        e => CliError::from_source(e),
    })
}

/// Refuses the thesis's case flags for a model that is not a case model.
pub fn refuse_case_flags(
    label: &str,
    case: Option<&str>,
    beta: Option<f64>,
) -> Result<(), CliError> {
    if case.is_some() {
        return Err(CliError::msg(format!(
            "--case applies to the thesis's models (--model 1dof, 4dof or 6dof), not to {label}: \
             give its parameters in --params"
        )));
    }
    if beta.is_some() {
        return Err(CliError::msg(format!(
            "--beta applies to the thesis's models (--model 1dof, 4dof or 6dof), not to {label}: \
             give `beta_theta_h` (or any parameter) in --params"
        )));
    }
    Ok(())
}
