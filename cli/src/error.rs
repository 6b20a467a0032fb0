//! The command's one error type: a message with context, a hint and an exit code.

use std::fmt;
use std::path::Path;

/// Exit code for bad input or usage.
pub const EXIT_INPUT: u8 = 2;
/// Exit code for other failures.
pub const EXIT_RUNTIME: u8 = 1;

/// An error as the user sees it: `decomp: <message>` and an optional `hint: ...` line.
#[derive(Debug, thiserror::Error)]
pub struct CliError {
    /// What went wrong, with the file and line where known.
    pub message: String,
    /// What to try instead.
    pub hint: Option<String>,
    /// The process exit code.
    pub code: u8,
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\nhint: {h}")?;
        }
        Ok(())
    }
}

impl CliError {
    /// Bad input or usage (exit 2).
    pub fn input(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            hint: None,
            code: EXIT_INPUT,
        }
    }

    /// A failure that is not the input's fault (exit 1).
    pub fn runtime(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            hint: None,
            code: EXIT_RUNTIME,
        }
    }

    /// Bad input in `path`.
    pub fn in_file(path: &Path, problem: impl fmt::Display) -> Self {
        Self::input(format!("{}: {problem}", display(path)))
    }

    /// Adds a hint.
    pub fn hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

impl From<decomp_render::RenderError> for CliError {
    /// A size outside the limits is the user's (exit 2); the rest is drawing failing (exit 1).
    fn from(e: decomp_render::RenderError) -> Self {
        match e {
            decomp_render::RenderError::Size { .. } => CliError::input(e.to_string()),
            e => CliError::runtime(format!("drawing failed: {e}")),
        }
    }
}

/// How a path is shown in messages: `-` is standard input.
pub fn display(path: &Path) -> String {
    if path == Path::new("-") {
        "<stdin>".to_string()
    } else {
        path.display().to_string()
    }
}

/// `Result` with [`CliError`].
pub type CliResult<T = ()> = Result<T, CliError>;
