//! Typed errors of a simulation.

use std::fmt;

use crate::analysis::readable::readable;

use super::ChannelError;
use crate::ModelError;

/// Why a simulation failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationError {
    /// An option is out of range.
    InvalidOption {
        /// Option name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// A base-motion channel is invalid.
    InvalidBase {
        /// Channel index.
        channel: usize,
        /// What is wrong with it.
        error: ChannelError,
    },
    /// The initial state contains NaN or infinity.
    NonFiniteInitialState {
        /// `"q0"` or `"qd0"`.
        what: &'static str,
        /// Index of the first non-finite entry.
        index: usize,
    },
    /// The parameters fail [`crate::ParameterSet::validate`].
    InvalidParameters(ModelError),
    /// The model failed inside the right-hand side (e.g. a singular mass matrix): the first
    /// error raised, with the time of the evaluation that raised it (possibly an intermediate
    /// stage slightly ahead of the last accepted step).
    Model {
        /// Time of the failing evaluation (s).
        time: f64,
        /// The model's error.
        error: ModelError,
    },
    /// The integrator needed more than `max_steps` steps.
    TooManySteps {
        /// Time reached (s).
        time: f64,
        /// Steps taken.
        steps: u32,
    },
    /// The step size fell below the resolution of the time (a singularity of the solution).
    StepSizeUnderflow {
        /// Time reached (s).
        time: f64,
    },
    /// Dopri5's stiffness detection fired: the step is limited by stability, not accuracy
    /// (a very fast mode, e.g. a tiny inertia against a stiff spring).
    Stiff {
        /// Time reached (s).
        time: f64,
    },
    /// The dense output does not cover an output time (should not happen).
    IncompleteOutput {
        /// The output time (s).
        time: f64,
    },
}

impl fmt::Display for SimulationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulationError::InvalidOption {
                name,
                value,
                reason,
            } => write!(
                f,
                "invalid option `{name}` = {}: {reason}",
                readable(*value)
            ),
            SimulationError::InvalidBase { channel, error } => {
                write!(f, "invalid base motion of channel {channel}: {error}")
            }
            SimulationError::NonFiniteInitialState { what, index } => {
                write!(f, "initial state `{what}[{index}]` is not finite")
            }
            SimulationError::InvalidParameters(e) => write!(f, "invalid parameters: {e}"),
            SimulationError::Model { time, error } => {
                write!(f, "the model failed at t = {} s: {error}", readable(*time))
            }
            SimulationError::TooManySteps { time, steps } => write!(
                f,
                "the integrator needed more than {steps} steps (stopped at t = {} s)",
                readable(*time)
            ),
            SimulationError::StepSizeUnderflow { time } => {
                write!(f, "step size underflow at t = {} s", readable(*time))
            }
            SimulationError::Stiff { time } => write!(
                f,
                "the problem became stiff at t = {} s (explicit Dopri5 is the wrong tool)",
                readable(*time)
            ),
            SimulationError::IncompleteOutput { time } => {
                write!(
                    f,
                    "the dense output does not cover t = {} s",
                    readable(*time)
                )
            }
        }
    }
}

impl std::error::Error for SimulationError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SimulationError::InvalidBase { error, .. } => Some(error),
            SimulationError::InvalidParameters(e) | SimulationError::Model { error: e, .. } => {
                Some(e)
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error;

    #[test]
    fn wrapped_errors_keep_their_cause() {
        let model = ModelError::SingularMassMatrix;
        let e = SimulationError::Model {
            time: 0.5,
            error: model.clone(),
        };
        assert_eq!(e.source().unwrap().downcast_ref(), Some(&model));
        let e = SimulationError::InvalidParameters(model.clone());
        assert_eq!(e.source().unwrap().downcast_ref(), Some(&model));
        let channel = ChannelError::ZeroFrequency;
        let e = SimulationError::InvalidBase {
            channel: 2,
            error: channel.clone(),
        };
        assert_eq!(e.source().unwrap().downcast_ref(), Some(&channel));
        assert!(e.to_string().contains("channel 2"), "{e}");
        assert!(SimulationError::Stiff { time: 1.0 }.source().is_none());
    }
}
