//! # decomp-eval
//!
//! Measuring decompositions: synthetic trajectories with known truth (the paper's Section III-B),
//! datasets on disk, and the quality measures that `decomp eval` reports.

mod classify;
mod dataset;
mod edit;
mod error;
mod evaluate;
mod metrics;
mod recognition;
mod retention;
mod synthetic;

pub use classify::{
    DTW_BAND, MODEL_VERSION, Model, POINTS_PER_SEGMENT, Prediction, Reference, drawn, dtw,
};
pub use dataset::{Dataset, INDEX_FILE, Item, NotRead, TRUTH_FILE, TruthEntry, TruthFile};
pub use edit::{SEGMENT_POINTS, SegmentSequence, segment_edit_distance};
pub use error::{Error, Result};
pub use evaluate::{Report, Row, evaluate};
pub use metrics::{exact_recovery, relative_rmse, rmse_between};
pub use recognition::{
    Method, Noise, Recognition, RecognitionRow, confusions, recognition, wilson,
};
pub use retention::{
    DESCRIPTOR_POINTS, descriptor, nearest_neighbour_accuracy, normalisation,
    resample_by_arc_length, retention,
};
pub use synthetic::{SyntheticCase, SyntheticSpec, synthetic_case, with_noise};
