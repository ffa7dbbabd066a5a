//! Why a model file could not be loaded.

use std::fmt;

use derivation::lagrangian::file::Diagnostics;

/// A model file that could not be read, parsed, checked or derived.
#[derive(Debug)]
pub enum LoadError {
    /// The file could not be read.
    Io {
        /// Its path.
        path: String,
        /// The system's message.
        error: String,
    },
    /// The model language's errors, each at its `file:line:col` with the offending line and
    /// a caret: the messages the macro gives at compile time.
    Model(Diagnostics),
    /// The derived programs could not be turned into tapes (an internal error).
    Tape(String),
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Io { path, error } => {
                write!(f, "cannot read the model file {path}: {error}")
            }
            LoadError::Model(d) => write!(f, "{d}"),
            LoadError::Tape(e) => write!(f, "the model's programs: {e}"),
        }
    }
}

impl std::error::Error for LoadError {}
