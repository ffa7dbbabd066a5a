//! Why a study could not be carried out.

use std::fmt;

use crate::analysis::simulate::SimulationError;
use crate::analysis::statics::EquilibriumError;
use crate::analysis::AnalysisError;
use crate::ModelError;

/// What went wrong in a study.
#[derive(Debug, Clone, PartialEq)]
pub enum StudyError {
    /// The model rejected the parameters or the state.
    Model(ModelError),
    /// The static equilibrium could not be found.
    Equilibrium(EquilibriumError),
    /// A linear analysis failed (a non-physical mass matrix, NaN, a bad grid).
    Analysis(AnalysisError),
    /// The operating point is unstable, so it has no steady response.
    Unstable(AnalysisError),
    /// A simulation failed.
    Simulation(SimulationError),
    /// A request names something the model does not have, or is out of range.
    Invalid(String),
}

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StudyError::Model(e) => write!(f, "{e}"),
            StudyError::Equilibrium(e) => write!(f, "the static equilibrium: {e}"),
            StudyError::Analysis(e) => write!(f, "{e}"),
            StudyError::Unstable(e) => write!(f, "{e}: it has no steady response"),
            StudyError::Simulation(e) => write!(f, "{e}"),
            StudyError::Invalid(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for StudyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StudyError::Model(e) => Some(e),
            StudyError::Equilibrium(e) => Some(e),
            StudyError::Analysis(e) | StudyError::Unstable(e) => Some(e),
            StudyError::Simulation(e) => Some(e),
            StudyError::Invalid(_) => None,
        }
    }
}

impl From<ModelError> for StudyError {
    fn from(e: ModelError) -> Self {
        StudyError::Model(e)
    }
}

impl From<AnalysisError> for StudyError {
    fn from(e: AnalysisError) -> Self {
        StudyError::Analysis(e)
    }
}
