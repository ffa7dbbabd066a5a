//! [`DynModel`]: a model whose sizes are known at run time, as an object-safe trait. Generated
//! models reach it through [`super::Generated`]; models loaded from a text file at run time
//! implement it directly (`model::loaded`). The analyses take it, so that every tool serves
//! every model.

use nalgebra::{DMatrix, DVector};

use super::{DynBase, DynLinearization, DynOutputLinearization, DynOutputs};
use crate::runtime::solve_accelerations_dyn;
use crate::{Description, Energy, ModelError, ParameterBound};

/// The derived equations as text, in the layout of the thesis's Tables 3 and 4.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Equations<'a> {
    /// Lagrange's equations, plain text.
    pub plain: &'a str,
    /// Lagrange's equations, LaTeX.
    pub latex: &'a str,
    /// The linearized equations, plain text.
    pub linear_plain: &'a str,
    /// The linearized equations, LaTeX.
    pub linear_latex: &'a str,
}

/// A model with `n` coordinates, `c` excitation channels, `k` scalar outputs and `p`
/// parameters, all known at run time (see [`crate::Model`] for the meaning of each function).
///
/// Every value is SI (or the unit the declaration gives). Parameters are one `f64` per
/// declared parameter in declaration order (`description().parameters`); `q`, `qd`, `qdd`,
/// `q0` one per coordinate. A slice of the wrong length is [`ModelError::Invalid`], never a
/// panic. The evaluation functions do not check the parameters' bounds (a loop would pay for
/// it at every step): call [`DynModel::validate`] once, as the analyses do.
pub trait DynModel: Send + Sync {
    /// What the model declares: names, units, LaTeX, docs, bounds, defaults, operating point.
    fn description(&self) -> &Description;
    /// The derived equations as text.
    fn equations(&self) -> Equations<'_>;

    /// Mass matrix `M(q)`, `n x n`.
    fn mass_matrix(&self, p: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError>;
    /// The mass matrix and the rest of the residual, `r = M q'' + rest`.
    fn mass_matrix_and_rest(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        base: &DynBase,
    ) -> Result<(DMatrix<f64>, DVector<f64>), ModelError>;
    /// Residual `r(q, q', q'', base)`; the equations of motion are `r = 0`.
    fn residual(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        base: &DynBase,
    ) -> Result<DVector<f64>, ModelError>;
    /// Kinetic and potential energy and the Rayleigh dissipation function.
    fn energy(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        base: &DynBase,
    ) -> Result<Energy, ModelError>;
    /// Jacobian linearization about `q0` with the base at rest.
    fn linearize(&self, p: &[f64], q0: &[f64]) -> Result<DynLinearization, ModelError>;
    /// Output values and their first two time derivatives.
    fn outputs(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        base: &DynBase,
    ) -> Result<DynOutputs, ModelError>;
    /// Jacobians of the outputs' accelerations (and positions) about `q0`.
    fn linearize_outputs(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<DynOutputLinearization, ModelError>;
    /// The linearization about `q0` and its partial derivatives in every parameter
    /// (see [`crate::runtime::LinearSensitivity`]); [`ModelError::Invalid`] for a generated
    /// model declared without `generate { sensitivities }`.
    fn linearize_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynLinearization, Vec<DynLinearization>), ModelError>;
    /// The output linearization about `q0` and its partial derivatives in every parameter.
    fn linearize_outputs_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynOutputLinearization, Vec<DynOutputLinearization>), ModelError>;

    /// Accelerations solving `M q'' = -r(q, q', 0, base)` with the rule of
    /// [`crate::runtime::solve_accelerations`].
    fn accelerations(
        &self,
        p: &[f64],
        q: &[f64],
        qd: &[f64],
        base: &DynBase,
    ) -> Result<DVector<f64>, ModelError> {
        let (m, rest) = self.mass_matrix_and_rest(p, q, qd, base)?;
        solve_accelerations_dyn(m, rest)
    }

    /// [`DynModel::mass_matrix_and_rest`] at several states with one parameter set: `out[l]`
    /// is the single call at `(q[l], qd[l], base[l])`. Implementations evaluate the states
    /// together where they can (the generated lanes, the run-time tape's lanes).
    #[allow(clippy::type_complexity)]
    fn mass_matrix_and_rest_batch(
        &self,
        p: &[f64],
        q: &[&[f64]],
        qd: &[&[f64]],
        base: &[DynBase],
    ) -> Result<Vec<(DMatrix<f64>, DVector<f64>)>, ModelError> {
        check_batch(q.len(), qd.len(), base.len())?;
        (0..q.len())
            .map(|l| self.mass_matrix_and_rest(p, q[l], qd[l], &base[l]))
            .collect()
    }

    /// The model's name.
    fn name(&self) -> &str {
        &self.description().name
    }
    /// Number of coordinates `n`.
    fn dof(&self) -> usize {
        self.description().coordinates.len()
    }
    /// Number of excitation channels `c`.
    fn channel_count(&self) -> usize {
        self.description().channels.len()
    }
    /// Number of scalar outputs `k`.
    fn output_count(&self) -> usize {
        self.description().outputs.len()
    }
    /// Number of parameters `p`.
    fn parameter_count(&self) -> usize {
        self.description().parameters.len()
    }
    /// The declared defaults of every parameter, if every parameter has one.
    fn default_parameters(&self) -> Option<Vec<f64>> {
        self.description().default_values()
    }

    /// Checks that `p` has one value per parameter and that each is finite and satisfies its
    /// declared bound: the rule (and the messages) of the generated
    /// [`crate::ParameterSet::validate`].
    fn validate(&self, p: &[f64]) -> Result<(), ModelError> {
        let declared = &self.description().parameters;
        check_len("parameters", p, declared.len())?;
        for (d, &value) in declared.iter().zip(p) {
            let reason = if !value.is_finite() {
                Some("must be finite")
            } else {
                match d.bound {
                    ParameterBound::Positive if value <= 0.0 => Some("must be > 0"),
                    ParameterBound::NonNegative if value < 0.0 => Some("must be >= 0"),
                    _ => None,
                }
            };
            if let Some(reason) = reason {
                return Err(ModelError::InvalidParameter {
                    name: d.declared.name.to_string(),
                    value,
                    reason: reason.to_string(),
                });
            }
        }
        Ok(())
    }

    /// The index of the coordinate named `name`.
    fn coordinate_index(&self, name: &str) -> Option<usize> {
        self.description()
            .coordinates
            .iter()
            .position(|d| d.name == name)
    }
    /// The index of the excitation channel named `name`.
    fn channel_index(&self, name: &str) -> Option<usize> {
        self.description()
            .channels
            .iter()
            .position(|d| d.name == name)
    }
    /// The index of the output channel named `name` (`head.x`).
    fn output_index(&self, name: &str) -> Option<usize> {
        self.description()
            .outputs
            .iter()
            .position(|d| d.name == name)
    }
    /// The index of the parameter named `name`.
    fn parameter_index(&self, name: &str) -> Option<usize> {
        self.description().parameter_index(name)
    }
    /// The coordinate names, in equation order.
    fn coordinate_names(&self) -> Vec<&str> {
        self.description()
            .coordinates
            .iter()
            .map(|d| &*d.name)
            .collect()
    }
}

/// `Ok` if a batch has as many `q`, `qd` and base states, else [`ModelError::Invalid`].
pub fn check_batch(q: usize, qd: usize, base: usize) -> Result<(), ModelError> {
    if q == qd && q == base {
        Ok(())
    } else {
        Err(ModelError::Invalid(format!(
            "a batch of {q} q, {qd} qd and {base} base states"
        )))
    }
}

/// `Ok` if `values` has `expected` entries, else [`ModelError::Invalid`] naming `what`.
pub fn check_len(what: &str, values: &[f64], expected: usize) -> Result<(), ModelError> {
    if values.len() == expected {
        Ok(())
    } else {
        Err(ModelError::Invalid(format!(
            "{what}: {} values given, the model has {expected}",
            values.len()
        )))
    }
}
