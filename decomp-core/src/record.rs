//! A plain, serialisable form of a [`Decomposition`]: the JSON schema of `decomp decompose --json`.

use serde::{Deserialize, Serialize};

use crate::{Alignment, Anchors, ChordFrame, Decomposition, Strategy, Termination, Vec3};

/// A primitive's placement as plain numbers: x = origin + scale * rotation * M * c (see
/// [`ChordFrame`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TransformRecord {
    /// Where c(0) lands (the segment's first sample), `dim` coordinates.
    pub origin: Vec<f64>,
    /// Chord length, input units (0 for a dwell).
    pub scale: f64,
    /// Heading of the chord in the xy plane, radians.
    pub angle: f64,
    /// Rotation matrix, `dim` rows of `dim` numbers (row-major).
    pub rotation: Vec<Vec<f64>>,
    /// Whether the primitive is reflected about its chord.
    pub mirrored: bool,
}

/// One segment as plain numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentRecord {
    /// First sample index.
    pub start: usize,
    /// Last sample index.
    pub end: usize,
    /// Primitive name.
    pub primitive: String,
    /// Primitive index in the set.
    pub primitive_index: usize,
    /// Mean squared error (Eq. 1).
    pub mse: f64,
    /// Maximum error (Eq. 2).
    pub me: f64,
    /// Largest Euclidean distance, input units.
    pub max_error: f64,
    /// The placement.
    pub transform: TransformRecord,
    /// Whether the stop test accepted the segment.
    pub accepted: bool,
    /// Time of the first sample, when the input has times
    /// ([`DecompositionRecord::with_demonstration`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub t_start: Option<f64>,
    /// Time of the last sample, when the input has times.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub t_end: Option<f64>,
    /// A stroke of a single sample (the dot of an i, a tap), kept as a dot: no primitive is
    /// fitted (`primitive` is `dot`, `primitive_index` 0) and `start` = `end` = 0.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub dot: bool,
    /// A rest (the trajectory still within its noise): no primitive is fitted (`primitive` is
    /// `rest`, `primitive_index` 0, scale 0); see [`crate::Trajectory::rests`].
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub rest: bool,
}

/// A [`Decomposition`] as plain numbers; fields may be added in later versions, never renamed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecompositionRecord {
    /// Primitive set name.
    pub set: String,
    /// The strategy.
    pub strategy: Strategy,
    /// How samples were paired with primitive points.
    pub alignment: Alignment,
    /// The stop test's label (a [`StopRule`](crate::StopRule)'s, like `within:1.25`, or a
    /// custom test's).
    pub stop_rule: String,
    /// Precision (fraction of the drawing area).
    pub precision: f64,
    /// Brush width, input units.
    pub brush: f64,
    /// Measurement noise sigma the stop test allowed for, input units (0 in older records).
    #[serde(default)]
    pub noise: f64,
    /// Where the primitives' ends lie (`samples` in older records).
    #[serde(default)]
    pub anchors: Anchors,
    /// Dimension of the input.
    pub dim: usize,
    /// Number of input samples.
    pub samples: usize,
    /// Largest Euclidean distance, input units.
    pub max_error: f64,
    /// Root mean squared Euclidean distance, input units.
    pub rmse: f64,
    /// Iterations of the main loop.
    pub iterations: usize,
    /// Why the solver stopped.
    pub termination: Termination,
    /// Decomposition points, 0 and n - 1 included.
    pub decomposition_points: Vec<usize>,
    /// The segments.
    pub segments: Vec<SegmentRecord>,
    /// One point per input sample.
    pub reproduction: Vec<Vec<f64>>,
    /// Decomposition points after each accepted step.
    pub history: Vec<Vec<usize>>,
    /// The input samples, when the writer included them
    /// ([`DecompositionRecord::with_demonstration`]); empty otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub demonstration: Vec<Vec<f64>>,
    /// The input's time stamps, one per sample, when it has them and the writer included the
    /// demonstration; empty otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub times: Vec<f64>,
}

impl DecompositionRecord {
    /// This record with the input samples included, so that it can be drawn on its own, and,
    /// when the input has times, those times and each segment's first and last.
    pub fn with_demonstration(mut self, trajectory: &crate::Trajectory) -> Self {
        let dim = trajectory.dim();
        self.demonstration = trajectory.points().iter().map(|p| coords(p, dim)).collect();
        if let Some(times) = trajectory.times() {
            self.times = times.to_vec();
            for s in &mut self.segments {
                s.t_start = times.get(s.start).copied();
                s.t_end = times.get(s.end).copied();
            }
        }
        self
    }
}

fn coords(p: &Vec3, dim: usize) -> Vec<f64> {
    p.as_slice()[..dim].to_vec()
}

fn transform(frame: Option<&ChordFrame>, origin: Vec3, dim: usize) -> TransformRecord {
    match frame {
        Some(f) => TransformRecord {
            origin: coords(&f.origin, dim),
            scale: f.scale,
            angle: f.angle(),
            rotation: (0..dim)
                .map(|r| (0..dim).map(|c| f.rotation[(r, c)]).collect())
                .collect(),
            mirrored: f.mirrored,
        },
        None => TransformRecord {
            origin: coords(&origin, dim),
            scale: 0.0,
            angle: 0.0,
            rotation: (0..dim)
                .map(|r| (0..dim).map(|c| if r == c { 1.0 } else { 0.0 }).collect())
                .collect(),
            mirrored: false,
        },
    }
}

impl Decomposition {
    /// The plain, serialisable form of this result.
    pub fn to_record(&self) -> DecompositionRecord {
        let dim = self.dim;
        DecompositionRecord {
            set: self.set.clone(),
            strategy: self.strategy,
            alignment: self.alignment,
            stop_rule: self.stop_rule.clone(),
            precision: self.precision,
            brush: self.brush,
            noise: self.noise,
            anchors: self.anchors,
            dim,
            samples: self.samples(),
            max_error: self.max_error,
            rmse: self.rmse,
            iterations: self.iterations,
            termination: self.termination,
            decomposition_points: self.decomposition_points(),
            segments: self
                .segments
                .iter()
                .map(|s| SegmentRecord {
                    start: s.start,
                    end: s.end,
                    primitive: s.primitive_name.clone(),
                    primitive_index: s.primitive,
                    mse: s.mse,
                    me: s.me,
                    max_error: s.max_error,
                    transform: transform(s.frame.as_ref(), self.reproduction[s.start], dim),
                    accepted: s.accepted,
                    t_start: None,
                    t_end: None,
                    dot: false,
                    rest: s.rest,
                })
                .collect(),
            reproduction: self.reproduction.iter().map(|p| coords(p, dim)).collect(),
            history: self.history.clone(),
            demonstration: Vec::new(),
            times: Vec::new(),
        }
    }
}
