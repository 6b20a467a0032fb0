//! The error type of `decomp-recognition`.

use thiserror::Error;

/// Everything that can go wrong while training, using or reading a classifier.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// Training was given no demonstration.
    #[error("no labelled demonstration to train on")]
    NoTrainingData,
    /// A demonstration to train on has an empty label.
    #[error("{name} has an empty label")]
    EmptyLabel {
        /// The demonstration's name.
        name: String,
    },
    /// A demonstration was given with a set other than the model's.
    #[error("the model was trained with set `{model}`, not `{given}`")]
    OtherSet {
        /// The model's set.
        model: String,
        /// The set given.
        given: String,
    },
    /// The model has no reference to compare with.
    #[error("the model has no reference")]
    NoReference,
    /// A model file of another version.
    #[error(
        "the model is of version {found}; this decomp reads version {} (train it again)",
        crate::MODEL_VERSION
    )]
    Version {
        /// The file's version.
        found: u64,
    },
    /// A file that is not a classifier model.
    #[error("not a decomp classifier model: {message}")]
    NotAModel {
        /// Where and what is wrong.
        message: String,
    },
    /// A model whose reference has a descriptor of the wrong length.
    #[error(
        "reference {name} has {points} descriptor points, expected {}",
        crate::DESCRIPTOR_POINTS
    )]
    Descriptor {
        /// The reference's name.
        name: String,
        /// Its number of points.
        points: usize,
    },
    /// A demonstration of another dimension than the model's or the other demonstrations'.
    #[error("{name} has {dim} coordinates a sample; the model reads {}", readable(*width))]
    OtherDimension {
        /// The demonstration's name.
        name: String,
        /// Its dimension.
        dim: usize,
        /// The width of the model's points: 3 (2D and 3D demonstrations) or D.
        width: usize,
    },
    /// A fraction of a demonstration outside (0, 1].
    #[error("a fraction of a demonstration is in (0, 1], got {0}")]
    Fraction(f64),
    /// A model with no class of two references, whose reaches cannot be measured.
    #[error(
        "no class of the model has two references, so no class's reach can be measured (train with two or more demonstrations of a class)"
    )]
    NoReach,
    /// The solver failed.
    #[error(transparent)]
    Core(#[from] decomp_core::Error),
}

/// `Result` with [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

fn readable(width: usize) -> String {
    match width {
        3 => "2D and 3D demonstrations".into(),
        d => format!("demonstrations of {d} coordinates a sample"),
    }
}
