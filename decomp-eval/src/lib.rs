//! # decomp-eval
//!
//! Measuring decompositions: synthetic trajectories with known truth (the paper's Section III-B),
//! datasets on disk, and the quality measures that `decomp eval` reports.

mod synthetic;

pub use synthetic::{SyntheticCase, SyntheticSpec, synthetic_case};

mod metrics;

pub use metrics::{exact_recovery, relative_rmse, rmse_between};

mod retention;

pub use retention::{DESCRIPTOR_POINTS, descriptor, nearest_neighbour_accuracy, retention};
