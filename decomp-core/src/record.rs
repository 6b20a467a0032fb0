//! A plain, serialisable form of a [`Decomposition`]: the JSON schema of `decomp decompose --json`.

use serde::{Deserialize, Serialize};

use crate::{
    Alignment, Anchors, ChordFrame, ChordFrameNd, Decomposition, KindLabel, SegmentKind, Strategy,
    Termination, Vec3,
};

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
    /// Largest aligned error of the segment's fit, as the stop test judged it, input units
    /// (movements; absent in older records).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fit_error: Option<f64>,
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
    /// What drew the segment: `movement`, `rest` or `dot`. Records written before this field
    /// existed read as the `rest` and `dot` flags say ([`SegmentRecord::kind`]).
    #[serde(default, rename = "kind", skip_serializing_if = "Option::is_none")]
    pub kind_label: Option<KindLabel>,
    /// Kept for readers of older results: the same as `kind: dot` (`primitive` is `dot`,
    /// `primitive_index` 0, `start` = `end` = 0).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub dot: bool,
    /// Kept for readers of older results: the same as `kind: rest` (`primitive` is `rest`,
    /// `primitive_index` 0, scale 0); see [`crate::Trajectory::rests`].
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub rest: bool,
    /// For a pose demonstration, when the writer included the demonstration: what the segment
    /// does with the orientation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<OrientationRecord>,
}

/// A segment's orientation as plain numbers: it turns from `start` to `end` (quaternions
/// `[x, y, z, w]`) along the geodesic, `angle` radians, missing the demonstration by at most
/// `max_error` radians.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OrientationRecord {
    /// The orientation at the segment's first sample.
    pub start: [f64; 4],
    /// The orientation at its last sample.
    pub end: [f64; 4],
    /// The rotation turned, radians.
    pub angle: f64,
    /// The largest angle between a sample's orientation and the reproduced one, radians.
    pub max_error: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Records written before the `kind` field read their kind from the flags; new ones write
    /// both, and the field wins.
    #[test]
    fn a_segments_kind_reads_from_old_and_new_records() {
        let base = r#""start":0,"end":4,"primitive":"rest","primitive_index":0,"mse":0.0,"me":0.0,"max_error":0.0,"transform":{"origin":[0.0,0.0],"scale":0.0,"angle":0.0,"rotation":[[1.0,0.0],[0.0,1.0]],"mirrored":false},"accepted":true"#;
        let read = |extra: &str| -> SegmentRecord {
            serde_json::from_str(&format!("{{{base}{extra}}}")).unwrap()
        };
        assert_eq!(read("").kind(), KindLabel::Movement);
        assert_eq!(read(r#","rest":true"#).kind(), KindLabel::Rest);
        assert_eq!(read(r#","dot":true"#).kind(), KindLabel::Dot);
        assert_eq!(
            read(r#","kind":"rest","rest":true"#).kind(),
            KindLabel::Rest
        );
        assert!(
            serde_json::from_str::<SegmentRecord>(&format!(r#"{{{base},"kind":"jump"}}"#)).is_err()
        );
        let mut r = read(r#","rest":true"#);
        r.kind_label = Some(r.kind());
        let written = serde_json::to_string(&r).unwrap();
        assert!(
            written.contains(r#""kind":"rest""#) && written.contains(r#""rest":true"#),
            "{written}"
        );
    }
}

impl SegmentRecord {
    /// The record of a dot: a stroke of one sample, sample `at` at `point` (its time `time`),
    /// drawn by no primitive.
    pub fn dot(at: usize, point: &[f64], time: Option<f64>) -> SegmentRecord {
        let dim = point.len();
        SegmentRecord {
            start: at,
            end: at,
            primitive: "dot".into(),
            primitive_index: 0,
            mse: 0.0,
            me: 0.0,
            max_error: 0.0,
            fit_error: None,
            transform: TransformRecord {
                origin: point.to_vec(),
                scale: 0.0,
                angle: 0.0,
                rotation: (0..dim)
                    .map(|r| (0..dim).map(|c| f64::from(u8::from(r == c))).collect())
                    .collect(),
                mirrored: false,
            },
            accepted: true,
            t_start: time,
            t_end: time,
            kind_label: Some(KindLabel::Dot),
            dot: true,
            rest: false,
            orientation: None,
        }
    }

    /// What drew the segment: the `kind` field, or for records without one, what the `rest` and
    /// `dot` flags say.
    pub fn kind(&self) -> KindLabel {
        self.kind_label.unwrap_or(if self.dot {
            KindLabel::Dot
        } else if self.rest {
            KindLabel::Rest
        } else {
            KindLabel::Movement
        })
    }

    /// Whether a primitive drew the segment.
    pub fn is_movement(&self) -> bool {
        self.kind() == KindLabel::Movement
    }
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
    /// The aligned error beyond which the stop test rejects every segment, input units
    /// (absent for a test without one, and in older records).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_level: Option<f64>,
    /// Iterations of the main loop.
    pub iterations: usize,
    /// Why the solver stopped.
    pub termination: Termination,
    /// Decomposition points, 0 and n - 1 included.
    pub decomposition_points: Vec<usize>,
    /// The segments.
    pub segments: Vec<SegmentRecord>,
    /// One point per input sample; empty in a compact record ([`DecompositionRecord::compact`]).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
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
    /// The input's orientations `[x, y, z, w]`, one per sample, for a pose demonstration when
    /// the writer included the demonstration; empty otherwise.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub orientations: Vec<[f64; 4]>,
}

impl DecompositionRecord {
    /// Number of segments drawn by a primitive (`kind: movement`): the count every table of
    /// decomp reports as "segments", as [`Decomposition::fitted_segments`] does.
    pub fn movements(&self) -> usize {
        self.segments.iter().filter(|s| s.is_movement()).count()
    }

    /// This record without its per-sample arrays (reproduction, demonstration, times and
    /// orientations): the symbols, errors and history only, a few kilobytes whatever the
    /// length of the input. It cannot be drawn.
    pub fn compact(&self) -> Self {
        DecompositionRecord {
            reproduction: Vec::new(),
            demonstration: Vec::new(),
            times: Vec::new(),
            orientations: Vec::new(),
            segments: self.segments.clone(),
            decomposition_points: self.decomposition_points.clone(),
            history: self.history.clone(),
            set: self.set.clone(),
            stop_rule: self.stop_rule.clone(),
            ..*self
        }
    }

    /// Whether this is a [`DecompositionRecord::compact`] record of a non-empty input: no
    /// reproduction for its samples.
    pub fn is_compact(&self) -> bool {
        self.reproduction.is_empty() && self.samples > 0
    }

    /// This record with the input samples included, so that it can be drawn on its own, and,
    /// when the input has times, those times and each segment's first and last.
    pub fn with_demonstration(mut self, trajectory: &crate::Trajectory) -> Self {
        let dim = trajectory.dim();
        self.demonstration = (0..trajectory.len())
            .map(|k| trajectory.sample(k)[..dim].to_vec())
            .collect();
        if let Some(times) = trajectory.times() {
            self.times = times.to_vec();
            for s in &mut self.segments {
                s.t_start = times.get(s.start).copied();
                s.t_end = times.get(s.end).copied();
            }
        }
        if let Some(o) = trajectory.orientations() {
            self.orientations = (0..o.len()).map(|k| o.get(k)).collect();
            for s in &mut self.segments {
                // Kept where the decomposer measured a primitive's own orientation channel.
                if s.orientation.is_none() && s.start < s.end && s.end < o.len() {
                    let turn = o.segment(s.start, s.end, |k| trajectory.time(k));
                    s.orientation = Some(OrientationRecord {
                        start: turn.start,
                        end: turn.end,
                        angle: turn.angle,
                        max_error: turn.max_error,
                    });
                }
            }
        }
        self
    }
}

fn coords(p: &Vec3, dim: usize) -> Vec<f64> {
    p.as_slice()[..dim].to_vec()
}

/// The record of a placement in R^D (D >= 4): origin, scale, the D x D rotation whose first
/// columns are the primitive's axes, and the chord's heading in the plane of the first two
/// coordinates.
fn transform_nd(placement: &ChordFrameNd) -> TransformRecord {
    let r = placement.rotation();
    let d = placement.dim();
    let e1 = &placement.axes()[0];
    TransformRecord {
        origin: placement.origin().to_vec(),
        scale: placement.scale(),
        angle: e1[1].atan2(e1[0]),
        rotation: (0..d)
            .map(|i| (0..d).map(|j| r[(i, j)]).collect())
            .collect(),
        mirrored: false,
    }
}

fn transform(frame: Option<&ChordFrame>, origin: &[f64], dim: usize) -> TransformRecord {
    let origin = || {
        let mut o = origin.to_vec();
        o.resize(dim, 0.0);
        o
    };
    // In D >= 4 dimensions a movement's transform is its placement's (`transform_nd`); what
    // comes here is a dwell, a rest or a dot.
    match frame.filter(|_| dim <= 3) {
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
            origin: origin(),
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
            stop_level: self.stop_level,
            iterations: self.iterations,
            termination: self.termination,
            decomposition_points: self.decomposition_points(),
            segments: self
                .segments
                .iter()
                .map(|s| SegmentRecord {
                    start: s.start,
                    end: s.end,
                    primitive: s.name().to_string(),
                    primitive_index: s.primitive().unwrap_or(0),
                    mse: s.mse,
                    me: s.me,
                    max_error: s.max_error,
                    fit_error: s.primitive().map(|_| s.fit_error),
                    transform: match s.placement() {
                        Some(p) => transform_nd(p),
                        None => transform(s.frame(), self.reproduced(s.start), dim),
                    },
                    accepted: s.accepted,
                    t_start: None,
                    t_end: None,
                    kind_label: Some(s.kind.label()),
                    dot: matches!(s.kind, SegmentKind::Dot),
                    rest: matches!(s.kind, SegmentKind::Rest),
                    orientation: s.orientation.map(|o| OrientationRecord {
                        start: o.start,
                        end: o.end,
                        angle: o.angle,
                        max_error: o.max_error,
                    }),
                })
                .collect(),
            reproduction: (0..self.samples())
                .map(|k| self.reproduced(k).to_vec())
                .collect(),
            history: self.history.clone(),
            demonstration: Vec::new(),
            times: Vec::new(),
            orientations: Vec::new(),
        }
    }
}
