//! The error type of `decomp-core`.

use thiserror::Error;

/// Everything that can go wrong in `decomp-core`.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A trajectory has fewer than two samples.
    #[error("a trajectory needs at least 2 samples, found {0}")]
    TooFewSamples(usize),
    /// A coordinate or time stamp is NaN or infinite.
    #[error("sample {index}: {what} is not a finite number")]
    NonFinite {
        /// Zero-based sample index.
        index: usize,
        /// Which value: `x`, `y`, `z` (`coordinate 1` .. beyond three dimensions) or `t`.
        what: &'static str,
    },
    /// A coordinate is so large that squared distances would overflow.
    #[error("sample {index}: {what} = {value:e} is beyond +-1e150; rescale the input")]
    OutOfRange {
        /// Zero-based sample index.
        index: usize,
        /// Which coordinate: `x`, `y` or `z`.
        what: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A sample's orientation is not a rotation (a zero or non-finite quaternion).
    #[error("sample {index}: orientation {message}")]
    Orientation {
        /// Zero-based sample index.
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// Samples must have 2 to 64 coordinates.
    #[error("samples must have 2 to 64 coordinates, found {0}")]
    Dimension(usize),
    /// One sample has a different number of coordinates than the first.
    #[error("sample {index} has {found} coordinates, the first has {expected}")]
    RaggedSample {
        /// Zero-based sample index.
        index: usize,
        /// Coordinates of the first sample.
        expected: usize,
        /// Coordinates of this sample.
        found: usize,
    },
    /// The number of time stamps differs from the number of samples.
    #[error("{times} time stamps for {samples} samples")]
    TimeCount {
        /// Number of time stamps.
        times: usize,
        /// Number of samples.
        samples: usize,
    },
    /// Time stamps are not strictly increasing.
    #[error("time stamps must increase strictly: t[{index}] = {value} follows {previous}")]
    TimeNotIncreasing {
        /// Zero-based index of the offending stamp.
        index: usize,
        /// The stamp before it.
        previous: f64,
        /// The offending stamp.
        value: f64,
    },
    /// A primitive set breaks the contract of [`PrimitiveSource`](crate::PrimitiveSource).
    #[error("primitive set `{set}`: {message}")]
    InvalidSet {
        /// The set's name.
        set: String,
        /// What is wrong.
        message: String,
    },
    /// A 3D primitive set cannot draw a 2D trajectory.
    #[error("primitive set `{set}` is {set_dim}D but the trajectory is {trajectory_dim}D")]
    DimensionMismatch {
        /// The set's name.
        set: String,
        /// Dimension of the set's primitives.
        set_dim: usize,
        /// Dimension of the trajectory.
        trajectory_dim: usize,
    },
    /// A name that is not one of an option's values.
    #[error("unknown {kind} `{name}`; expected one of: {expected}")]
    UnknownName {
        /// Which option: `strategy`, `alignment`, `anchors`, `stop rule`, `termination`.
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names it can be.
        expected: String,
    },
    /// An option of the solver is out of range.
    #[error("option `{name}`: {message}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The trajectory's first and last samples coincide where a chord is needed.
    #[error("the first and last samples coincide: {0} needs a chord between them")]
    NoChord(&'static str),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
