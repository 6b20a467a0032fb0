//! The error type of `primitives-dmp`.

use thiserror::Error;

/// Everything that can go wrong when learning, building or loading DMPs.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A configuration parameter is out of range.
    #[error("{field} {message}")]
    Config {
        /// The parameter's name.
        field: &'static str,
        /// What is wrong with it.
        message: String,
    },
    /// A joint-space demonstration (D >= 4 coordinates) where a 2D or 3D chord frame is needed.
    #[error(
        "the demonstration has {0} coordinates a sample; a DMP's chord frame is 2D or 3D: fold it into 3D first (Trajectory::folded), as Learner::learn does"
    )]
    JointSpace(usize),
    /// Weights have the wrong shape or are not finite.
    #[error("weights: {0}")]
    Weights(String),
    /// A pose demonstration's orientation cannot be learned.
    #[error("orientation: {0}")]
    Orientation(String),
    /// A DMP's rollout does not end at its goal.
    #[error(
        "the rollout ends {distance:.3e} chord lengths from its goal (at most 1e-3 allowed); the weights do not describe a movement to the goal"
    )]
    GoalMiss {
        /// Distance from the goal, chord lengths.
        distance: f64,
    },
    /// A rollout was asked for with bad times.
    #[error("rollout: {0}")]
    Rollout(String),
    /// The demonstration's start and end (nearly) coincide: it has no chord to learn in.
    #[error(
        "start and end are {chord:.4} apart, under {:.0} % of the demonstration's extent {extent:.4}: a DMP is learned in the frame of its chord, and this one has none (split the demonstration, e.g. at its farthest point)",
        100.0 * crate::MIN_CHORD_FRACTION
    )]
    NoChord {
        /// Distance between the first and the last sample, input units.
        chord: f64,
        /// Largest distance of a sample from the first, input units.
        extent: f64,
    },
    /// The regression's normal matrix is not positive definite.
    #[error("the least-squares system is singular: {0}")]
    Singular(String),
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
    /// A demonstration named by a set description cannot be read or learned.
    #[error("{path}: {message}")]
    Demonstration {
        /// The file, as the description names it, resolved against the description's folder.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A file could not be read.
    #[error("{path}: {message}")]
    Io {
        /// The file.
        path: String,
        /// The system's message.
        message: String,
    },
    /// The set to imitate could not be had.
    #[error("imitate `{set}`: {source}")]
    Imitate {
        /// The set's name or path.
        set: String,
        /// What went wrong, as the resolver said it.
        source: crate::ResolveError,
    },
    /// A trajectory or set breaks a contract of decomp-core.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
