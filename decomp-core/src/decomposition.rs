//! The result of a decomposition: segments, the reproduction, and how the solver got there.

use crate::names::named_enum;
use crate::{Alignment, Anchors, ChordFrame, ChordFrameNd, Strategy, Trajectory, Vec3};

/// What drew a segment: a primitive of the set, a rest, or a dot.
#[derive(Debug, Clone, PartialEq)]
pub enum SegmentKind {
    /// A primitive of the set, placed on the segment's chord.
    Movement {
        /// Index of the primitive in its set.
        primitive: usize,
        /// Name of the primitive.
        name: String,
        /// The primitive's placement; `None` for a dwell (a zero-length chord drawn as one
        /// point). Of a trajectory in D >= 4 dimensions, the placement in the segment's fold
        /// (its chord and the two directions its samples leave it most, in input units) as
        /// the fit found it, before least-squares anchors moved its ends.
        frame: Option<ChordFrame>,
        /// Of a trajectory in D >= 4 dimensions, the primitive's placement in R^D: x_hat =
        /// origin + scale (c_x e1 + c_y u + c_z v) for the frame's axes e1, u, v; `None` in 2D
        /// and 3D and for a dwell.
        placement: Option<ChordFrameNd>,
    },
    /// A rest ([`crate::Trajectory::rests`]): the trajectory still within its noise, no primitive
    /// fitted; the reproduction holds the mean of its samples between the ends of the movements
    /// on either side.
    Rest,
    /// A stroke of a single sample (the dot of an i, a tap): nothing to fit. Made by readers of
    /// drawings (`decomp-io`), never by the solver, which needs two samples.
    Dot,
}

impl SegmentKind {
    /// The kind's name as results write it: `movement`, `rest` or `dot`.
    pub fn label(&self) -> KindLabel {
        match self {
            SegmentKind::Movement { .. } => KindLabel::Movement,
            SegmentKind::Rest => KindLabel::Rest,
            SegmentKind::Dot => KindLabel::Dot,
        }
    }
}

/// A [`SegmentKind`] without its data: what the `kind` field of a result's segment says.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum KindLabel {
    /// Drawn by a primitive.
    #[default]
    Movement,
    /// A rest.
    Rest,
    /// A dot.
    Dot,
}

named_enum!(KindLabel, "segment kind", {
    Movement => "movement", "Drawn by a primitive of the set";
    Rest => "rest", "The trajectory rests: no primitive";
    Dot => "dot", "A stroke of one sample: no primitive";
});

/// One segment of a decomposition: the samples start..=end, drawn by one primitive, or a rest.
///
/// The errors are measured on the final reproduction: with least-squares anchors
/// ([`Anchors::LeastSquares`]) the primitive's ends move after the search, and the errors are
/// measured again, so they are the result's, not the search's.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// First sample index (a decomposition point, or 0).
    pub start: usize,
    /// Last sample index (a decomposition point, or n - 1).
    pub end: usize,
    /// What drew it.
    pub kind: SegmentKind,
    /// Mean squared error (Eq. 1), input units squared.
    pub mse: f64,
    /// Maximum error (Eq. 2), input units squared.
    pub me: f64,
    /// Largest Euclidean distance between a sample and its reproduction, input units.
    pub max_error: f64,
    /// Largest aligned error of the segment's fit, as the stop test judged it (before its
    /// ends were placed by least squares), input units; 0 for a rest or a dot.
    pub fit_error: f64,
    /// The paper's boxFlag on this segment's final fit.
    pub out_of_focus: bool,
    /// Whether the stop test accepted this segment (false when the solver stopped on a cap,
    /// a cycle, or a split that did not improve).
    pub accepted: bool,
    /// For a pose demonstration whose segment's primitive has its own orientation channel
    /// ([`crate::PrimitiveSource::orientations_into`]): what the segment does with the
    /// orientation, measured against that channel. `None` otherwise: the record measures the
    /// geodesic between the segment's end orientations ([`crate::Orientations::segment`]).
    pub orientation: Option<crate::SegmentOrientation>,
}

/// Why the solver stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Termination {
    /// No segment is left that needs work and can be improved.
    Converged,
    /// A configuration of decomposition points repeated (Algorithm 2 undid Algorithm 1's split).
    Cycle,
    /// The iteration cap was reached.
    IterationCap,
    /// The time limit ([`crate::Options::time_limit`]) ran out: the result is the last state.
    Timeout,
}

impl Segment {
    /// A segment drawn by no primitive (a rest or a dot) over samples `start..=end`, accepted,
    /// its errors not yet measured (zero).
    pub(crate) fn unfitted(start: usize, end: usize, kind: SegmentKind) -> Segment {
        Segment {
            start,
            end,
            kind,
            mse: 0.0,
            me: 0.0,
            max_error: 0.0,
            fit_error: 0.0,
            out_of_focus: false,
            accepted: true,
            orientation: None,
        }
    }

    /// The primitive's index in its set, for a movement.
    pub fn primitive(&self) -> Option<usize> {
        match self.kind {
            SegmentKind::Movement { primitive, .. } => Some(primitive),
            _ => None,
        }
    }

    /// The primitive's name for a movement; `rest` or `dot` for the others.
    pub fn name(&self) -> &str {
        match &self.kind {
            SegmentKind::Movement { name, .. } => name,
            SegmentKind::Rest => "rest",
            SegmentKind::Dot => "dot",
        }
    }

    /// The primitive's placement, for a movement that is not a dwell.
    pub fn frame(&self) -> Option<&ChordFrame> {
        match &self.kind {
            SegmentKind::Movement { frame, .. } => frame.as_ref(),
            _ => None,
        }
    }

    /// The primitive's placement in R^D, for a movement of a trajectory in D >= 4 dimensions
    /// that is not a dwell.
    pub fn placement(&self) -> Option<&ChordFrameNd> {
        match &self.kind {
            SegmentKind::Movement { placement, .. } => placement.as_ref(),
            _ => None,
        }
    }

    /// Places a movement's primitive anew (least-squares anchors); other kinds have no frame.
    pub(crate) fn set_frame(&mut self, placed: Option<ChordFrame>) {
        if let SegmentKind::Movement { frame, .. } = &mut self.kind {
            *frame = placed;
        }
    }

    /// Places a movement's primitive in R^D anew (least-squares anchors in D >= 4 dimensions).
    pub(crate) fn set_placement(&mut self, placed: ChordFrameNd) {
        if let SegmentKind::Movement { placement, .. } = &mut self.kind {
            *placement = Some(placed);
        }
    }

    /// Whether a primitive drew it.
    pub fn is_movement(&self) -> bool {
        matches!(self.kind, SegmentKind::Movement { .. })
    }

    /// Recomputes the segment's MSE (Eq. 1), ME (Eq. 2) and largest distance from its stretch
    /// of `reproduction` against `trajectory` (after the anchors moved).
    pub(crate) fn measure(&mut self, trajectory: &Trajectory, reproduction: &[Vec3]) {
        self.measure_by(trajectory.dim(), |k| {
            (trajectory.point(k) - reproduction[k]).norm_squared()
        });
    }

    /// [`Segment::measure`] with `error(k)` the squared distance of sample k from its
    /// reproduction, for samples of dimension `dim`.
    pub(crate) fn measure_by(&mut self, dim: usize, error: impl Fn(usize) -> f64) {
        let (mut sse, mut worst) = (0.0, 0.0f64);
        for k in self.start..=self.end {
            let e = error(k);
            sse += e;
            worst = worst.max(e);
        }
        let dim = dim as f64;
        self.mse = sse / (dim * (self.end - self.start + 1) as f64);
        self.me = worst / dim;
        self.max_error = worst.sqrt();
    }
}

named_enum!(Termination, "termination", {
    Converged => "converged", "No segment is left that needs work and can be improved";
    Cycle => "cycle", "A configuration of decomposition points repeated";
    IterationCap => "iteration-cap", "The iteration cap was reached";
    Timeout => "timeout", "The time limit ran out";
});

/// A demonstration read as a sequence of primitives.
///
/// Invariants: `segments` are contiguous (`segments[i].end == segments[i + 1].start`), the first
/// starts at 0 and the last ends at n - 1; `reproduction` has one point per input sample, is
/// continuous across decomposition points, and with `anchors == Anchors::Samples` equals the input
/// exactly at every decomposition point.
#[derive(Debug, Clone, PartialEq)]
pub struct Decomposition {
    /// Name of the primitive set.
    pub set: String,
    /// The strategy that produced it.
    pub strategy: Strategy,
    /// How samples were paired with primitive points.
    pub alignment: Alignment,
    /// Name of the stop test.
    pub stop_rule: String,
    /// The set's precision (fraction of the drawing area), after any override.
    pub precision: f64,
    /// Brush width w in input units.
    pub brush: f64,
    /// Measurement noise sigma per coordinate the stop test allowed for, input units.
    pub noise: f64,
    /// Where the primitives' ends were placed.
    pub anchors: Anchors,
    /// Dimension of the input.
    pub dim: usize,
    /// The segments, in order.
    pub segments: Vec<Segment>,
    /// The reproduction: one point per input sample (of a trajectory in D >= 4 dimensions, its
    /// first three coordinates; all of them are [`Decomposition::reproduced`]).
    pub reproduction: Vec<Vec3>,
    /// Of a trajectory in D >= 4 dimensions: the reproduction, D coordinates per sample, row
    /// after row; empty in 2D and 3D.
    pub reproduction_nd: Vec<f64>,
    /// Decomposition points (including 0 and n - 1) after the start and after each accepted step.
    pub history: Vec<Vec<usize>>,
    /// Iterations of the strategy's main loop (see [`Strategy`]).
    pub iterations: usize,
    /// Why the solver stopped.
    pub termination: Termination,
    /// Largest Euclidean distance between a sample and its reproduction, input units.
    pub max_error: f64,
    /// Root mean squared Euclidean distance over all samples, input units.
    pub rmse: f64,
    /// The aligned error beyond which the stop test rejects every segment, input units
    /// (`within:t`: t brushes plus 3 sigma of noise); `None` for a test without one.
    pub stop_level: Option<f64>,
}

impl Decomposition {
    /// The reproduction of sample `k`: its `dim` coordinates.
    ///
    /// # Panics
    /// If `k >= self.samples()`.
    pub fn reproduced(&self, k: usize) -> &[f64] {
        if self.reproduction_nd.is_empty() {
            &self.reproduction[k].as_slice()[..self.dim.min(3)]
        } else {
            &self.reproduction_nd[k * self.dim..(k + 1) * self.dim]
        }
    }

    /// The decomposition points: 0, every segment boundary, and n - 1.
    pub fn decomposition_points(&self) -> Vec<usize> {
        let mut p: Vec<usize> = self.segments.iter().map(|s| s.start).collect();
        p.extend(self.segments.last().map(|s| s.end));
        p
    }

    /// Number of segments drawn by a primitive (movements): every segment but the rests. This
    /// is the count every table of decomp reports as "segments".
    pub fn fitted_segments(&self) -> usize {
        self.segments.iter().filter(|s| s.is_movement()).count()
    }

    /// Number of samples of the input.
    pub fn samples(&self) -> usize {
        self.reproduction.len()
    }
}
