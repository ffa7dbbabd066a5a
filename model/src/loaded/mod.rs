//! Models loaded from a text file at run time: written in the `lagrangian!` language (the same
//! grammar, the same checks, the same messages), derived by the same core the macro uses, and
//! evaluated through the same CSE'd straight-line programs the macro emits, run by a register
//! tape (`derivation::codegen::bytecode`) instead of compiled Rust. A [`LoadedModel`] is a
//! [`DynModel`], so every analysis and every tool serves it.
//!
//! Behind the default-on cargo feature `model-files` (it compiles the derivation, and with it
//! `syn`, into the user's program); without it `model` serves generated models only.

mod error;
mod evaluate;

pub use error::LoadError;

use std::borrow::Cow;
use std::path::Path;
use std::sync::OnceLock;

use derivation::lagrangian::derive::Built;
use derivation::lagrangian::emit::text::equations;
use derivation::lagrangian::runtime::{self, OutputSensitivityTape, SensitivityTape, Tapes};
use derivation::lagrangian::{check, file};

use crate::dynamic::Equations;
use crate::{Declared, DeclaredParameter, Description, ParameterBound};

/// Where a model's definition came from.
#[derive(Debug, Clone)]
struct Source {
    origin: String,
    text: String,
    name: Option<String>,
}

impl Source {
    /// Derives the model again (it derived once already, so it does again).
    fn build(&self) -> Result<Built, String> {
        file::load(&self.origin, &self.text, self.name.as_deref()).map_err(|e| e.to_string())
    }
}

/// A model derived at run time from its `lagrangian!` source.
#[derive(Debug)]
pub struct LoadedModel {
    description: Description,
    text: [String; 4],
    tapes: Tapes,
    /// The source, for what is derived again on demand (the sensitivity programs of a model
    /// declared without them, the generated Rust, the listing): the derivation's own state
    /// holds tokens, which cannot cross threads, so it is not kept.
    source: Source,
    /// The sensitivity tapes, built on first use unless the model declares them.
    sensitivity: OnceLock<Result<(SensitivityTape, OutputSensitivityTape), String>>,
}

impl LoadedModel {
    /// Reads and derives the model of the file at `path` (see [`LoadedModel::from_text`]).
    pub fn from_file(path: &Path, name: Option<&str>) -> Result<LoadedModel, LoadError> {
        let text = std::fs::read_to_string(path).map_err(|e| LoadError::Io {
            path: path.display().to_string(),
            error: e.to_string(),
        })?;
        LoadedModel::from_text(&path.display().to_string(), &text, name)
    }

    /// Derives the model written in `text`: the definition a `lagrangian! { ... }` invocation
    /// holds, or a Rust source file with such invocations (the one named `name`, or its only
    /// one). `origin` names the text in messages (`file:line:col`).
    pub fn from_text(
        origin: &str,
        text: &str,
        name: Option<&str>,
    ) -> Result<LoadedModel, LoadError> {
        let mut built = file::load(origin, text, name).map_err(LoadError::Model)?;
        let eq = equations(&mut built);
        let tapes = runtime::tapes(&mut built).map_err(|e| LoadError::Tape(e.to_string()))?;
        let description = description(&built.declarations.description);
        let sensitivity = OnceLock::new();
        if let (Some(s), Some(o)) = (&tapes.sensitivity, &tapes.output_sensitivity) {
            let _ = sensitivity.set(Ok((s.clone(), o.clone())));
        }
        Ok(LoadedModel {
            description,
            text: [eq.plain, eq.latex, eq.linear_plain, eq.linear_latex],
            tapes,
            source: Source {
                origin: origin.to_string(),
                text: text.to_string(),
                name: name.map(str::to_string),
            },
            sensitivity,
        })
    }

    /// Where the model's source came from (a file's path as given, or a label).
    pub fn origin(&self) -> &str {
        &self.source.origin
    }

    /// The model's source text.
    pub fn source(&self) -> &str {
        &self.source.text
    }

    /// The Rust the `lagrangian!` macro generates from this model's definition
    /// (pretty-printed): what a crate depending on `model` compiles when the definition is
    /// pasted into a `lagrangian! { ... }` invocation.
    pub fn rust_code(&self) -> Result<String, LoadError> {
        let mut built = self.source.build().map_err(LoadError::Tape)?;
        Ok(file::emit_rust(&mut built))
    }

    /// Every straight-line program of the model as plain text, in a fixed order: what the
    /// compiled path and this one both evaluate.
    pub fn listing(&self) -> Result<String, LoadError> {
        let mut built = self.source.build().map_err(LoadError::Tape)?;
        Ok(runtime::listing(&mut built))
    }

    /// Instructions of the tape of `mass_matrix_and_rest` (its size, for reports).
    pub fn mass_and_rest_instructions(&self) -> usize {
        self.tapes.mass_and_rest.instructions()
    }

    /// The sensitivity tapes: the model's own, or derived now (once) if it was declared
    /// without `generate { sensitivities }`.
    fn sensitivity_tapes(
        &self,
    ) -> Result<&(SensitivityTape, OutputSensitivityTape), crate::ModelError> {
        let tapes = self.sensitivity.get_or_init(|| {
            let mut built = self.source.build()?;
            runtime::sensitivity_programs(&mut built);
            let all = runtime::tapes(&mut built).map_err(|e| e.to_string())?;
            match (all.sensitivity, all.output_sensitivity) {
                (Some(s), Some(o)) => Ok((s, o)),
                _ => Err("the sensitivity programs were not derived".to_string()),
            }
        });
        tapes
            .as_ref()
            .map_err(|e| crate::ModelError::Invalid(format!("the sensitivities: {e}")))
    }

    fn equations_text(&self) -> Equations<'_> {
        Equations {
            plain: &self.text[0],
            latex: &self.text[1],
            linear_plain: &self.text[2],
            linear_latex: &self.text[3],
        }
    }
}

/// The derivation's plain-data description as the runtime's [`Description`].
fn description(d: &check::Description) -> Description {
    let declared = |x: &check::Declared| Declared {
        name: Cow::Owned(x.name.clone()),
        unit: Cow::Owned(x.unit.clone()),
        tex: Cow::Owned(x.tex.clone()),
        doc: Cow::Owned(x.doc.clone()),
    };
    let bound = |b: Option<derivation::lagrangian::ast::Bound>| match b {
        None => ParameterBound::Unbounded,
        Some(derivation::lagrangian::ast::Bound::NonNegative) => ParameterBound::NonNegative,
        Some(derivation::lagrangian::ast::Bound::Positive) => ParameterBound::Positive,
    };
    Description {
        name: Cow::Owned(d.name.clone()),
        doc: Cow::Owned(d.doc.clone()),
        coordinates: Cow::Owned(d.coordinates.iter().map(declared).collect()),
        channels: Cow::Owned(d.channels.iter().map(declared).collect()),
        outputs: Cow::Owned(d.outputs.iter().map(declared).collect()),
        parameters: Cow::Owned(
            d.parameters
                .iter()
                .map(|p| DeclaredParameter {
                    declared: declared(&p.declared),
                    bound: bound(p.bound),
                    default: p.default,
                })
                .collect(),
        ),
        operating_point: Cow::Owned(d.operating_point.clone()),
        dissipation: d.dissipation,
        sensitivities: d.sensitivities,
    }
}
