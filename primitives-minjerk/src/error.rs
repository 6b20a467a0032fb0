//! The error type of `primitives-minjerk`.

use thiserror::Error;

/// Everything that can go wrong when building or loading minimum-jerk sets.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A RON set description could not be parsed; line and column are 1-based.
    #[error(transparent)]
    Ron(#[from] decomp_core::RonError),
    /// A set description parses but is not a valid set.
    #[error("set `{set}`: {message}")]
    InvalidSpec {
        /// The set's name.
        set: String,
        /// What is wrong.
        message: String,
    },
    /// No built-in set has this name.
    #[error("no built-in set `{0}` (built-in: {names})", names = crate::BUILTIN.map(|(name, _)| name).join(", "))]
    UnknownSet(String),
    /// A set file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The set breaks the primitive contract of decomp-core.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
