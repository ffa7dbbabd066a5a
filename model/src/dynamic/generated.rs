//! The one bridge from a generated model (`lagrangian!`, fixed sizes `N`, `C`, `K` and `P`) to
//! the dynamic-size [`DynModel`]: a zero-sized wrapper type per model. (A blanket
//! `impl<M: Model<N, C, K>> DynModel for M` does not compile: `N`, `C` and `K` would be
//! unconstrained by `M`; here they are the wrapper's own parameters.)
//!
//! Every call converts its slices into the model's fixed-size arguments, calls the generated
//! function and copies the result out: the values are the generated code's, bit for bit.

use std::marker::PhantomData;

use nalgebra::{DMatrix, DVector, SVector};

use super::model::{check_len, DynModel, Equations};
use super::{DynBase, DynLinearization, DynOutputLinearization, DynOutputs};
use crate::runtime::LinearSensitivity;
use crate::{Base, Description, Energy, Model, ModelError, ParameterSet};

/// A generated model `M` with sensitivities (`generate { sensitivities }`) as a [`DynModel`]:
/// `Generated::<HeadNeck4, 4, 3, 6, { HeadNeck4::PARAMETER_COUNT }>::new()`. It holds the
/// model's description (borrowed data) and nothing else; `new` is `const`, so a wrapper can
/// be a `static`.
pub struct Generated<M, const N: usize, const C: usize, const K: usize, const P: usize> {
    description: Description,
    model: PhantomData<fn() -> M>,
}

/// A generated model `M` declared without `generate { sensitivities }` as a [`DynModel`]; its
/// sensitivity functions return [`ModelError::Invalid`].
pub struct GeneratedWithoutSensitivities<M, const N: usize, const C: usize, const K: usize> {
    description: Description,
    model: PhantomData<fn() -> M>,
}

impl<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize, const P: usize>
    Generated<M, N, C, K, P>
{
    /// The wrapper of `M`.
    pub const fn new() -> Self {
        Generated {
            description: M::DESCRIPTION,
            model: PhantomData,
        }
    }
}

impl<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize>
    GeneratedWithoutSensitivities<M, N, C, K>
{
    /// The wrapper of `M`.
    pub const fn new() -> Self {
        GeneratedWithoutSensitivities {
            description: M::DESCRIPTION,
            model: PhantomData,
        }
    }
}

impl<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize, const P: usize> Default
    for Generated<M, N, C, K, P>
{
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize> Default
    for GeneratedWithoutSensitivities<M, N, C, K>
{
    fn default() -> Self {
        Self::new()
    }
}

impl<M, const N: usize, const C: usize, const K: usize, const P: usize> std::fmt::Debug
    for Generated<M, N, C, K, P>
where
    M: Model<N, C, K>,
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Generated({})", M::NAME)
    }
}

impl<M, const N: usize, const C: usize, const K: usize> std::fmt::Debug
    for GeneratedWithoutSensitivities<M, N, C, K>
where
    M: Model<N, C, K>,
{
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "GeneratedWithoutSensitivities({})", M::NAME)
    }
}

/// The parameter struct of `M` from a slice in declaration order.
fn parameters<M: Model<N, C, K>, const N: usize, const C: usize, const K: usize>(
    p: &[f64],
) -> Result<M::Parameters, ModelError> {
    check_len("parameters", p, M::Parameters::NAMES.len())?;
    M::Parameters::from_values(p).ok_or_else(|| {
        ModelError::Invalid(format!(
            "parameters: {} values do not fit {}",
            p.len(),
            M::NAME
        ))
    })
}

/// A fixed-size vector from a slice of `N` values.
fn vector<const N: usize>(what: &str, v: &[f64]) -> Result<SVector<f64, N>, ModelError> {
    check_len(what, v, N)?;
    Ok(SVector::<f64, N>::from_column_slice(v))
}

/// A fixed-size base from a dynamic one with `C` channels.
fn base<const C: usize>(b: &DynBase) -> Result<Base<C>, ModelError> {
    b.to_fixed::<C>().ok_or_else(|| {
        ModelError::Invalid(format!(
            "base motion: {} channels given, the model has {C}",
            b.channels()
        ))
    })
}

/// The functions every wrapper forwards the same way.
macro_rules! forward {
    () => {
        fn description(&self) -> &Description {
            &self.description
        }

        fn equations(&self) -> Equations<'_> {
            Equations {
                plain: M::EQUATIONS,
                latex: M::EQUATIONS_LATEX,
                linear_plain: M::LINEAR_EQUATIONS,
                linear_latex: M::LINEAR_EQUATIONS_LATEX,
            }
        }

        fn mass_matrix(&self, p: &[f64], q: &[f64]) -> Result<DMatrix<f64>, ModelError> {
            let m = M::mass_matrix(&parameters::<M, N, C, K>(p)?, &vector::<N>("q", q)?);
            Ok(DMatrix::from_column_slice(N, N, m.as_slice()))
        }

        fn mass_matrix_and_rest(
            &self,
            p: &[f64],
            q: &[f64],
            qd: &[f64],
            b: &DynBase,
        ) -> Result<(DMatrix<f64>, DVector<f64>), ModelError> {
            let (m, rest) = M::mass_matrix_and_rest(
                &parameters::<M, N, C, K>(p)?,
                &vector::<N>("q", q)?,
                &vector::<N>("qd", qd)?,
                &base::<C>(b)?,
            );
            Ok((
                DMatrix::from_column_slice(N, N, m.as_slice()),
                DVector::from_column_slice(rest.as_slice()),
            ))
        }

        fn residual(
            &self,
            p: &[f64],
            q: &[f64],
            qd: &[f64],
            qdd: &[f64],
            b: &DynBase,
        ) -> Result<DVector<f64>, ModelError> {
            let r = M::residual(
                &parameters::<M, N, C, K>(p)?,
                &vector::<N>("q", q)?,
                &vector::<N>("qd", qd)?,
                &vector::<N>("qdd", qdd)?,
                &base::<C>(b)?,
            );
            Ok(DVector::from_column_slice(r.as_slice()))
        }

        fn energy(
            &self,
            p: &[f64],
            q: &[f64],
            qd: &[f64],
            b: &DynBase,
        ) -> Result<Energy, ModelError> {
            Ok(M::energy(
                &parameters::<M, N, C, K>(p)?,
                &vector::<N>("q", q)?,
                &vector::<N>("qd", qd)?,
                &base::<C>(b)?,
            ))
        }

        fn linearize(&self, p: &[f64], q0: &[f64]) -> Result<DynLinearization, ModelError> {
            let lin = M::linearize(&parameters::<M, N, C, K>(p)?, &vector::<N>("q0", q0)?);
            Ok(DynLinearization::from(&lin))
        }

        fn outputs(
            &self,
            p: &[f64],
            q: &[f64],
            qd: &[f64],
            qdd: &[f64],
            b: &DynBase,
        ) -> Result<DynOutputs, ModelError> {
            let o = M::outputs(
                &parameters::<M, N, C, K>(p)?,
                &vector::<N>("q", q)?,
                &vector::<N>("qd", qd)?,
                &vector::<N>("qdd", qdd)?,
                &base::<C>(b)?,
            );
            Ok(DynOutputs::from(&o))
        }

        fn linearize_outputs(
            &self,
            p: &[f64],
            q0: &[f64],
        ) -> Result<DynOutputLinearization, ModelError> {
            let o = M::linearize_outputs(&parameters::<M, N, C, K>(p)?, &vector::<N>("q0", q0)?);
            Ok(DynOutputLinearization::from(&o))
        }

        fn accelerations(
            &self,
            p: &[f64],
            q: &[f64],
            qd: &[f64],
            b: &DynBase,
        ) -> Result<DVector<f64>, ModelError> {
            let a = M::accelerations(
                &parameters::<M, N, C, K>(p)?,
                &vector::<N>("q", q)?,
                &vector::<N>("qd", qd)?,
                &base::<C>(b)?,
            )?;
            Ok(DVector::from_column_slice(a.as_slice()))
        }
    };
}

impl<M, const N: usize, const C: usize, const K: usize, const P: usize> DynModel
    for Generated<M, N, C, K, P>
where
    M: LinearSensitivity<N, C, K, P>,
{
    forward!();

    fn linearize_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynLinearization, Vec<DynLinearization>), ModelError> {
        let (lin, d) =
            M::linearize_with_sensitivities(&parameters::<M, N, C, K>(p)?, &vector::<N>("q0", q0)?);
        Ok((
            DynLinearization::from(&lin),
            d.iter().map(DynLinearization::from).collect(),
        ))
    }

    fn linearize_outputs_with_sensitivities(
        &self,
        p: &[f64],
        q0: &[f64],
    ) -> Result<(DynOutputLinearization, Vec<DynOutputLinearization>), ModelError> {
        let (out, d) = M::linearize_outputs_with_sensitivities(
            &parameters::<M, N, C, K>(p)?,
            &vector::<N>("q0", q0)?,
        );
        Ok((
            DynOutputLinearization::from(&out),
            d.iter().map(DynOutputLinearization::from).collect(),
        ))
    }
}

impl<M, const N: usize, const C: usize, const K: usize> DynModel
    for GeneratedWithoutSensitivities<M, N, C, K>
where
    M: Model<N, C, K>,
{
    forward!();

    fn linearize_with_sensitivities(
        &self,
        _p: &[f64],
        _q0: &[f64],
    ) -> Result<(DynLinearization, Vec<DynLinearization>), ModelError> {
        Err(no_sensitivities(M::NAME))
    }

    fn linearize_outputs_with_sensitivities(
        &self,
        _p: &[f64],
        _q0: &[f64],
    ) -> Result<(DynOutputLinearization, Vec<DynOutputLinearization>), ModelError> {
        Err(no_sensitivities(M::NAME))
    }
}

fn no_sensitivities(name: &str) -> ModelError {
    ModelError::Invalid(format!(
        "{name} was compiled without its parameter sensitivities: declare \
         `generate {{ sensitivities }}` in its model, or load it from its model file"
    ))
}
