//! The error type of `decomp-eval`.

use thiserror::Error;

/// Everything that can go wrong while generating or evaluating.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A dataset file or folder could not be read.
    #[error("{path}: {message}")]
    Input {
        /// The file or folder.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A synthetic series cannot be drawn with these settings.
    #[error("synthetic data: {0}")]
    Spec(String),
    /// A classifier cannot be trained or used as asked.
    #[error("classifier: {0}")]
    Classifier(String),
    /// The solver failed.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
