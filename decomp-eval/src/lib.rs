//! # decomp-eval
//!
//! Measuring decompositions: synthetic trajectories with known truth (the paper's Section III-B),
//! datasets on disk, and the quality measures and tables that `decomp eval` reports - among them
//! how well the classifiers of `decomp-recognition` recognise ([`recognition`]).

mod dataset;
mod early;
mod error;
mod evaluate;
mod metrics;
mod recognition;
mod retention;
mod synthetic;

pub use dataset::{Dataset, INDEX_FILE, Item, NotRead, TRUTH_FILE, TruthEntry, TruthFile};
pub use early::early_recognition;
pub use error::{Error, Result};
pub use evaluate::{Report, Row, evaluate};
pub use metrics::{exact_recovery, relative_rmse, rmse_between};
pub use recognition::{
    Method, Noise, Recognition, RecognitionRow, confusions, recognition, wilson,
};
pub use retention::{nearest_neighbour_accuracy, retention};
pub use synthetic::{SyntheticCase, SyntheticSpec, synthetic_case, with_noise};
