//! # decomp-core
//!
//! Reads a demonstrated trajectory (2D or 3D) as a sequence of movement primitives, after
//! Soltoggio and Lemme, "Movement primitives as a robotic tool to interpret trajectories through
//! learning-by-doing": start from one primitive fitted between the first and last sample, split at
//! the point of maximum error, refit both sides, drop decomposition points that stop paying off,
//! and stop when the primitive's brush says no feature is left.
//!
//! - [`PrimitiveSource`]: the trait a primitive set implements (five required methods).
//! - [`Trajectory`]: validated input samples (files are read by the `decomp-io` crate).
//! - [`Decomposer`] / [`decompose`]: the solver, generic over the set, with [`Options`]
//!   ([`Strategy`], [`Alignment`], [`StopRule`], [`Brush`], [`Anchors`], the measurement noise
//!   of [`Trajectory::noise_sigma`]).
//! - [`CubicSpline`]: the not-a-knot C2 cubic through samples (resampling demonstrations).
//! - [`Decomposition`]: segments, reproduction and history; [`DecompositionRecord`] is its JSON form.
//!
//! ```
//! use decomp_core::{decompose, Options, PrimitiveSource, Trajectory, Vec3};
//!
//! /// A set with only the straight line.
//! struct Line;
//! impl PrimitiveSource for Line {
//!     fn name(&self) -> &str { "line" }
//!     fn precision(&self) -> f64 { 0.05 }
//!     fn len(&self) -> usize { 1 }
//!     fn primitive_name(&self, _: usize) -> &str { "straight" }
//!     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
//!         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
//!     }
//! }
//!
//! // A triangle's three sides, ten samples each.
//! let corners = [[0.0, 0.0], [4.0, 0.0], [2.0, 3.0], [0.0, 0.0]];
//! let mut pts = vec![];
//! for w in corners.windows(2) {
//!     for k in 0..10 {
//!         let f = k as f64 / 10.0;
//!         pts.push([w[0][0] + f * (w[1][0] - w[0][0]), w[0][1] + f * (w[1][1] - w[0][1])]);
//!     }
//! }
//! pts.push([0.0, 0.0]);
//! let result = decompose(&Line, &Trajectory::from_xy(&pts)?, &Options::default())?;
//! assert_eq!(result.decomposition_points(), vec![0, 10, 20, 30]);
//! # Ok::<(), decomp_core::Error>(())
//! ```

mod acceptance;
mod alignment;
mod anchors;
mod anchors3d;
mod anchors_nd;
mod brush;
mod clock;
mod corridor;
mod decomposer;
mod decomposition;
mod drawing;
mod error;
mod fit;
mod fitter;
mod focus;
mod frame;
mod frame_nd;
mod layers;
mod names;
mod noise;
mod optimal;
mod option_spec;
mod options;
mod orientation;
mod paper;
mod partition;
mod prefixes;
mod prepared;
mod primitive;
mod record;
mod refine;
mod refined;
mod rest;
mod rest_edges;
mod search;
mod set_spec;
mod spline;
mod strategy;
mod stream;
mod sweep;
#[cfg(test)]
mod test_sets;
mod trajectory;
mod verdict;

pub use acceptance::{Acceptance, Outside, SegmentEvidence, StopRule};
pub use alignment::{Alignment, Pairing};
pub use anchors::Anchors;
pub use brush::{Brush, SHORT_SIDE_FLOOR};
pub use decomposer::{Decomposer, Tables, decompose};
pub use decomposition::{Decomposition, KindLabel, Segment, SegmentKind, Termination};
pub use drawing::StrokeError;
pub use error::{Error, Result};
pub(crate) use focus::FocusArea;
pub use frame::ChordFrame;
pub use frame_nd::ChordFrameNd;
pub use noise::{MIN_NOISE_SAMPLES, NOISE_ALLOWANCE, noise_allowance};
pub use option_spec::{
    OptionDefault, OptionSpec, OptionValues, SET, SOLVER_OPTIONS, STRATEGY, ValueKind,
    solver_option,
};
pub use options::{DEFAULT_ANGLE_TOLERANCE, Options};
pub use orientation::{Orientations, SegmentOrientation};
pub(crate) use prepared::PreparedSet;
pub use primitive::{MAX_PRIMITIVES, PrimitiveSource};
pub use record::{DecompositionRecord, OrientationRecord, SegmentRecord, TransformRecord};
pub use rest::{REST_NOISE, REST_VARIANCE, Rest, RestRule};
pub use set_spec::{DEFAULT_PRECISION, RonError, SetSpec, bare, parse_ron};
pub use spline::{CubicSpline, hermite};
pub use strategy::Strategy;
pub use stream::{
    FinalSegment, PLACEMENT_GRID, STREAM_NOISE_SAMPLES, STREAM_STEP, STREAM_WINDOW, Sample, Stream,
    StreamSummary, StreamTables,
};
pub use trajectory::{BoundingBox, MAX_COORDINATE, MAX_DIM, Trajectory};
pub use verdict::{Replay, Verdict};

/// A point or vector in 3D; 2D data has z = 0.
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix.
pub type Mat3 = nalgebra::Matrix3<f64>;
