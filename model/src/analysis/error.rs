//! Typed errors of the linear analyses.

use std::fmt;

use crate::analysis::readable::readable;

/// Why a linear analysis could not be carried out (or gave a non-physical answer).
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// The mass matrix is not positive definite (non-physical inertia or a singular posture).
    MassNotPositiveDefinite {
        /// Smallest eigenvalue of M0.
        smallest: f64,
    },
    /// The operating point is unstable: a mode with negative stiffness.
    Unstable {
        /// Index of the mode (ascending eigenvalue order).
        mode: usize,
        /// The eigenvalue `omega^2` (negative), 1/s².
        eigenvalue: f64,
        /// The coordinate that dominates the unstable mode shape.
        dominant: String,
    },
    /// NaN or infinity in a matrix or input.
    NonFinite(&'static str),
    /// An eigenvalue solver failed.
    Eigen(String),
    /// Invalid input (frequencies out of order, empty grid, ...).
    Invalid(String),
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::MassNotPositiveDefinite { smallest } => write!(
                f,
                "the mass matrix is not positive definite (smallest eigenvalue {})",
                readable(*smallest)
            ),
            AnalysisError::Unstable {
                mode,
                eigenvalue,
                dominant,
            } => write!(
                f,
                "the operating point is unstable: mode {mode} has negative stiffness \
                 (omega^2 = {} 1/s^2), dominated by `{dominant}`",
                readable(*eigenvalue)
            ),
            AnalysisError::NonFinite(what) => write!(f, "{what} contains NaN or infinity"),
            AnalysisError::Eigen(e) => write!(f, "eigenvalue solver failed: {e}"),
            AnalysisError::Invalid(e) => f.write_str(e),
        }
    }
}

impl std::error::Error for AnalysisError {}
