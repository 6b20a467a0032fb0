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
    /// Recognition cannot be judged on this data.
    #[error("recognition: {0}")]
    Recognition(String),
    /// A classifier could not be trained or used.
    #[error(transparent)]
    Classifier(#[from] decomp_recognition::Error),
    /// The solver failed.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
