//! Why a sensitivity could not be computed.

use std::fmt;

use crate::analysis::AnalysisError;
use crate::ModelError;

/// Why a sensitivity analysis could not be carried out.
#[derive(Debug, Clone, PartialEq)]
pub enum SensitivityError {
    /// The underlying analysis (modes, frequency response) failed.
    Analysis(AnalysisError),
    /// The parameters are invalid.
    Model(ModelError),
    /// Two eigenvalues are so close that the derivative of either one alone is not defined:
    /// a repeated eigenvalue is not differentiable as a function of the parameters (its
    /// eigenvectors, and so the split of the derivative between the two, are arbitrary). See
    /// [`super::frequencies::REPEATED_EIGENVALUE_GAP`].
    RepeatedEigenvalue {
        /// Index of the mode asked for (ascending order).
        mode: usize,
        /// Index of the mode it nearly coincides with.
        other: usize,
        /// `|lambda_mode - lambda_other| / max(|lambda_mode|, |lambda_other|)`.
        relative_gap: f64,
    },
    /// A mode with `omega^2 <= 0` has no natural frequency to differentiate.
    NotOscillatory {
        /// Index of the mode.
        mode: usize,
        /// Its eigenvalue `omega^2`, 1/s² (or the damped eigenvalue's real part for a
        /// non-oscillatory damped mode).
        eigenvalue: f64,
    },
    /// The stiffness matrix is singular at the operating point, so the static equilibrium
    /// does not depend smoothly on the parameters there (implicit function theorem).
    SingularStiffness,
    /// A quantity of zero size has no elasticity `p/f df/dp`.
    ZeroValue(&'static str),
}

impl fmt::Display for SensitivityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SensitivityError::Analysis(e) => e.fmt(f),
            SensitivityError::Model(e) => e.fmt(f),
            SensitivityError::RepeatedEigenvalue {
                mode,
                other,
                relative_gap,
            } => write!(
                f,
                "modes {mode} and {other} have (nearly) repeated eigenvalues (relative gap \
                 {relative_gap:.3e}): the derivative of each one alone is not defined"
            ),
            SensitivityError::NotOscillatory { mode, eigenvalue } => write!(
                f,
                "mode {mode} is not oscillatory (eigenvalue {eigenvalue:.4e}): it has no \
                 frequency to differentiate"
            ),
            SensitivityError::SingularStiffness => write!(
                f,
                "the stiffness matrix K0 is singular at the operating point: the static \
                 equilibrium has no derivative in the parameters there"
            ),
            SensitivityError::ZeroValue(what) => {
                write!(f, "{what} is zero, so it has no relative sensitivity")
            }
        }
    }
}

impl std::error::Error for SensitivityError {}

impl From<AnalysisError> for SensitivityError {
    fn from(e: AnalysisError) -> Self {
        SensitivityError::Analysis(e)
    }
}

impl From<ModelError> for SensitivityError {
    fn from(e: ModelError) -> Self {
        SensitivityError::Model(e)
    }
}
