//! The command's error: a message for the user, with the failure that caused it kept as the
//! error's `source()`.

use std::error::Error;
use std::fmt;

/// A failure of the command: what the user reads, and the underlying error if there is one.
#[derive(Debug)]
pub struct CliError {
    message: String,
    source: Option<Box<dyn Error + Send + Sync + 'static>>,
    /// The message is already rendered as the compiler renders errors (`error: ...` with
    /// `--> file:line:col` and a caret), so it is printed as it is.
    rendered: bool,
}

impl CliError {
    /// A failure described by `message` alone (an invalid option, a malformed file).
    pub fn msg(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            source: None,
            rendered: false,
        }
    }

    /// A failure whose message is already rendered as the compiler renders errors (a model
    /// file's diagnostics): printed as it is, without another `error: `.
    pub fn rendered(source: impl Error + Send + Sync + 'static) -> Self {
        CliError {
            message: source.to_string(),
            source: Some(Box::new(source)),
            rendered: true,
        }
    }

    /// Whether the message is printed as it is (see [`CliError::rendered`]).
    pub fn is_rendered(&self) -> bool {
        self.rendered
    }

    /// A failure of `source`, reported with `context` in front: `context: source`.
    pub fn context(context: impl fmt::Display, source: impl Error + Send + Sync + 'static) -> Self {
        CliError {
            message: format!("{context}: {source}"),
            source: Some(Box::new(source)),
            rendered: false,
        }
    }

    /// A failure of `source` with advice for the user after it: `source (hint)`.
    pub fn with_hint(source: impl Error + Send + Sync + 'static, hint: &str) -> Self {
        CliError {
            message: format!("{source} ({hint})"),
            source: Some(Box::new(source)),
            rendered: false,
        }
    }

    /// A failure of `source`, reported as it describes itself.
    pub fn from_source(source: impl Error + Send + Sync + 'static) -> Self {
        CliError {
            message: source.to_string(),
            source: Some(Box::new(source)),
            rendered: false,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl Error for CliError {
    fn source(&self) -> Option<&(dyn Error + 'static)> {
        self.source.as_deref().map(|e| e as &(dyn Error + 'static))
    }
}

impl From<thesis::study::StudyError> for CliError {
    fn from(e: thesis::study::StudyError) -> Self {
        CliError::from_source(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapped_errors_keep_their_cause() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "gone");
        let e = CliError::context("cannot read `x`", io);
        assert_eq!(e.to_string(), "cannot read `x`: gone");
        assert_eq!(e.source().map(|s| s.to_string()).as_deref(), Some("gone"));
        assert!(CliError::msg("plain").source().is_none());
    }
}
