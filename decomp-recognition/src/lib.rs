//! # decomp-recognition
//!
//! Recognising a demonstration from its decomposition alone, in the plane, in space or in
//! joint space (R^D; every curve is a [`Curve`]): the curve its symbols draw ([`drawn`]),
//! shape descriptors ([`descriptor`]), dynamic time warping ([`dtw`]), the nearest-reference
//! classifier that `decomp classify` trains and stores ([`Model`]), and the edit distance
//! between sequences of segments it was compared with ([`segment_edit_distance`]). How well
//! each recognises is measured by `decomp-eval`.
//!
//! ```
//! use decomp_core::{Options, Trajectory};
//! use decomp_recognition::Model;
//! let set = primitives_minjerk::builtin("minjerk-7")?;
//! let line = |points: &[[f64; 2]]| Trajectory::from_xy(points).unwrap();
//! let items = vec![
//!     ("a".to_string(), "-".to_string(), line(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])),
//!     ("b".to_string(), "L".to_string(), line(&[[0.0, 2.0], [0.0, 0.0], [1.0, 0.0]])),
//! ];
//! let model = Model::train(&set, &Options::default(), &items)?;
//! let p = model.predict(&set, &line(&[[0.0, 1.0], [0.0, 0.1], [0.9, 0.0]]))?;
//! assert_eq!(p.label, "L");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod curve;
mod descriptor;
mod drawn;
mod dtw;
mod early;
mod edit;
mod error;
mod model;
mod partial;
mod progress;
mod reach;

pub use curve::Curve;
pub use descriptor::{DESCRIPTOR_POINTS, descriptor, normalisation, resample_by_arc_length};
pub use drawn::{POINTS_PER_SEGMENT, drawn, segment_curve};
pub use dtw::{DTW_BAND, dtw, dtw_within};
pub use early::StreamLabels;
pub use edit::{SEGMENT_POINTS, SegmentSequence, segment_edit_distance};
pub use error::{Error, Result};
pub use model::{MODEL_VERSION, Model, Prediction, Reference};
pub use partial::{LENGTH_WEIGHTS, PACE_WEIGHTS, PREFIX_STEP, TIME_WEIGHTS, first_part};
pub use progress::{PACE_SHARE, Progress};
pub use reach::Reaches;
