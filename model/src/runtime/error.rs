//! Typed errors of the runtime: bad input never panics, it returns one of these.

use std::fmt;

/// What went wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter is not finite or violates its declared bound.
    InvalidParameter {
        /// Parameter name.
        name: String,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// A name that the parameter set does not have.
    UnknownParameter(String),
    /// The mass matrix is singular or not positive definite at this state.
    SingularMassMatrix,
    /// The mass matrix is positive definite but so ill-conditioned that the accelerations
    /// would carry no reliable digits: its smallest Cholesky pivot relative to its largest
    /// diagonal entry is below the threshold (see [`crate::runtime::MASS_PIVOT_RATIO_MIN`]).
    /// A coordinate singularity, such as a spherical joint at zero tilt, gives this.
    IllConditionedMass {
        /// Smallest pivot / largest diagonal entry.
        ratio: f64,
        /// The smallest accepted ratio.
        threshold: f64,
    },
    /// A state or input contains NaN or infinity.
    NonFinite(&'static str),
    /// Anything else an analysis rejects, with its explanation.
    Invalid(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::InvalidParameter {
                name,
                value,
                reason,
            } => write!(f, "invalid parameter `{name}` = {value}: {reason}"),
            ModelError::UnknownParameter(n) => write!(f, "unknown parameter `{n}`"),
            ModelError::SingularMassMatrix => {
                write!(f, "the mass matrix is singular or not positive definite")
            }
            ModelError::IllConditionedMass { ratio, threshold } => write!(
                f,
                "the mass matrix is ill-conditioned: smallest Cholesky pivot / largest diagonal \
                 entry = {ratio:e} < {threshold:e} (a coordinate singularity, such as a spherical \
                 joint at zero tilt?)"
            ),
            ModelError::NonFinite(what) => write!(f, "{what} contains NaN or infinity"),
            ModelError::Invalid(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for ModelError {}
