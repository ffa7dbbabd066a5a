//! A model with its parameters and its operating point: what every study starts from.

use nalgebra::DVector;

use super::StudyError;
use crate::analysis::statics::{static_equilibrium_dyn, DynEquilibrium};
use crate::dynamic::{DynLinearization, DynModel, DynOutputLinearization};

/// Where a setup linearizes the model.
#[derive(Debug, Clone, PartialEq)]
pub enum OperatingPoint {
    /// The model's declared operating point (`operating_point { .. }`, zeros elsewhere).
    Declared,
    /// These coordinates, one per coordinate.
    Given(Vec<f64>),
    /// The static equilibrium found by Newton's method from this guess
    /// ([`static_equilibrium_dyn`]).
    Equilibrium {
        /// The guess, one value per coordinate.
        guess: Vec<f64>,
    },
}

/// A static residual `|r0_i|` at most this times `1 + max |K0_ii|` (in the coordinates'
/// units) counts as zero: the operating point is then an equilibrium. Newton's method stops at
/// a residual of `1e-12` relative, far below; a posture held by preloaded springs leaves
/// residuals of the size of its gravity torques, far above.
pub const EQUILIBRIUM_RESIDUAL: f64 = 1e-9;

/// A model, its parameters (checked) and its operating point.
pub struct Setup<'m> {
    /// The model.
    pub model: &'m dyn DynModel,
    /// One value per parameter, declaration order, in the declared units.
    pub parameters: Vec<f64>,
    /// The operating point, one value per coordinate.
    pub q0: Vec<f64>,
    /// How `q0` was found, when it is a static equilibrium the setup solved for.
    pub equilibrium: Option<DynEquilibrium>,
    /// The linearization about `q0` (computed once).
    pub linearization: DynLinearization,
}

impl<'m> Setup<'m> {
    /// Checks the parameters, finds the operating point and linearizes there.
    pub fn new(
        model: &'m dyn DynModel,
        parameters: Vec<f64>,
        operating_point: OperatingPoint,
    ) -> Result<Setup<'m>, StudyError> {
        model.validate(&parameters)?;
        let n = model.dof();
        let (q0, equilibrium) = match operating_point {
            OperatingPoint::Declared => (model.description().operating_point.to_vec(), None),
            OperatingPoint::Given(q) => (q, None),
            OperatingPoint::Equilibrium { guess } => {
                let e = static_equilibrium_dyn(model, &parameters, &guess)
                    .map_err(StudyError::Equilibrium)?;
                (e.q.as_slice().to_vec(), Some(e))
            }
        };
        if q0.len() != n {
            return Err(StudyError::Invalid(format!(
                "the operating point has {} values, the model has {n} coordinates",
                q0.len()
            )));
        }
        if let Some(i) = q0.iter().position(|v| !v.is_finite()) {
            return Err(StudyError::Invalid(format!(
                "the operating point's `{}` is not finite",
                model.description().coordinates[i].name
            )));
        }
        let linearization = model.linearize(&parameters, &q0)?;
        Ok(Setup {
            model,
            parameters,
            q0,
            equilibrium,
            linearization,
        })
    }

    /// A setup at the model's declared defaults and operating point (every parameter must have
    /// a default).
    pub fn defaults(model: &'m dyn DynModel) -> Result<Setup<'m>, StudyError> {
        let p = model.default_parameters().ok_or_else(|| {
            let missing: Vec<&str> = model
                .description()
                .parameters
                .iter()
                .filter(|p| p.default.is_none())
                .map(|p| &*p.declared.name)
                .collect();
            StudyError::Invalid(format!(
                "{} has parameters without a default: {}",
                model.name(),
                missing.join(", ")
            ))
        })?;
        Setup::new(model, p, OperatingPoint::Declared)
    }

    /// The static residual `r0` at the operating point (zero at an equilibrium).
    pub fn residual(&self) -> &DVector<f64> {
        &self.linearization.r0
    }

    /// Whether `q0` is a static equilibrium: every `|r0_i|` within [`EQUILIBRIUM_RESIDUAL`]
    /// `(1 + max |K0_ii|)`. Elsewhere the posture is held by forces the model does not
    /// contain (preloaded springs), and the linearization describes small motions about it.
    pub fn is_equilibrium(&self) -> bool {
        let k = &self.linearization.k0;
        let scale = 1.0 + (0..k.nrows()).map(|i| k[(i, i)].abs()).fold(0.0, f64::max);
        self.residual()
            .iter()
            .all(|r| r.abs() <= EQUILIBRIUM_RESIDUAL * scale)
    }

    /// The output linearization about `q0`.
    pub fn output_linearization(&self) -> Result<DynOutputLinearization, StudyError> {
        Ok(self.model.linearize_outputs(&self.parameters, &self.q0)?)
    }

    /// The coordinates' names.
    pub fn coordinate_names(&self) -> Vec<&str> {
        self.model.coordinate_names()
    }
}
