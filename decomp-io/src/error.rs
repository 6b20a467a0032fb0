//! The error type of `decomp-io`.

use thiserror::Error;

/// Everything that can go wrong reading or writing decomp's files.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// Delimited text could not be read; `line` is 1-based, `column` the 1-based field (0: the
    /// whole line), `name` the field's header when there is one.
    #[error("{}", located(*line, *column, name.as_deref(), message))]
    Csv {
        /// 1-based line number.
        line: usize,
        /// 1-based field number (0 when the whole line is at fault).
        column: usize,
        /// The field's header name, when the file has a header.
        name: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// JSON input or a result file could not be read (line and column 1-based, as serde_json
    /// counts them; 0 when unknown).
    #[error("{}", located_json(*line, *column, message))]
    Json {
        /// 1-based line number, 0 when unknown.
        line: usize,
        /// 1-based character column, 0 when unknown.
        column: usize,
        /// What is wrong.
        message: String,
    },
    /// The bytes are not UTF-8 text.
    #[error("{0}")]
    Encoding(String),
    /// A column specification (`x=COL,y=COL,...`) is malformed.
    #[error("{0}")]
    Columns(String),
    /// A file could not be read or written.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// What the system said.
        message: String,
    },
    /// A file, folder or pattern of the inputs names no demonstration to read.
    #[error("{0}")]
    Inputs(String),
    /// The samples do not make a trajectory.
    #[error(transparent)]
    Trajectory(#[from] decomp_core::Error),
}

fn located(line: usize, column: usize, name: Option<&str>, message: &str) -> String {
    match (column, name) {
        (0, _) => format!("line {line}: {message}"),
        (c, Some(n)) => format!("line {line}, column {c} ({n}): {message}"),
        (c, None) => format!("line {line}, column {c}: {message}"),
    }
}

fn located_json(line: usize, column: usize, message: &str) -> String {
    match (line, column) {
        (0, _) => message.to_string(),
        (_, 0) => format!("line {line}: {message}"),
        _ => format!("line {line}, column {column}: {message}"),
    }
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
