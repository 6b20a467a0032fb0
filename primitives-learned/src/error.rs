//! The error type of `primitives-learned`.

use thiserror::Error;

/// Everything that can go wrong when describing, loading or resolving a primitive set.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A RON set description could not be parsed or holds a bad value; 1-based line and column.
    #[error(transparent)]
    Ron(#[from] decomp_core::RonError),
    /// A set description parses but does not make a valid set.
    #[error("set `{set}`: {message}")]
    InvalidSet {
        /// The set's name.
        set: String,
        /// What is wrong.
        message: String,
    },
    /// A problem in a file: a set description, or a file it names.
    #[error("{path}: {source}")]
    InFile {
        /// The file.
        path: String,
        /// What is wrong there.
        source: Box<Error>,
    },
    /// A file could not be read.
    #[error("{0}")]
    Io(String),
    /// No built-in set has this name and no file has this path.
    #[error("no primitive set `{name}`: neither a built-in set nor a file")]
    UnknownSet {
        /// The name or path asked for.
        name: String,
        /// The built-in names, comma-separated.
        builtins: String,
    },
    /// Set files name each other more than [`MAX_NESTING`](crate::MAX_NESTING) deep.
    #[error("set files name each other more than {0} deep")]
    TooDeep(usize),
    /// Set files name each other in a cycle; the files by their resolved paths, the first again
    /// at the end.
    #[error("set files name each other in a cycle: {}", files.join(" -> "))]
    Cycle {
        /// The files of the cycle, outermost first, the first repeated at the end.
        files: Vec<String>,
    },
    /// A plugin was refused, failed to load or broke its contract.
    #[error("plugin {plugin}: {message}")]
    Plugin {
        /// The plugin's library path.
        plugin: String,
        /// What happened.
        message: String,
    },
    /// A minimum-jerk set could not be built.
    #[error(transparent)]
    MinJerk(#[from] primitives_minjerk::Error),
    /// A DMP set could not be built.
    #[error(transparent)]
    Dmp(#[from] primitives_dmp::Error),
    /// A trajectory or set breaks a contract of decomp-core.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

impl Error {
    /// This error, located in `path`.
    pub fn in_file(self, path: &std::path::Path) -> Self {
        Error::InFile {
            path: path.display().to_string(),
            source: Box::new(self),
        }
    }
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
