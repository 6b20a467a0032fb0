//! What goes into a [`Stream`](super::Stream) and what comes out: samples, final segments, the
//! summary of a finished stream.

use crate::Segment;
use crate::record::SegmentRecord;

/// One sample pushed into a [`Stream`](super::Stream): its coordinates, and its time and orientation when the
/// stream has them (every sample of a stroke alike).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample<'a> {
    /// The sample's coordinates (2 to [`MAX_DIM`](crate::MAX_DIM); the same number for every sample).
    pub coords: &'a [f64],
    /// Its time stamp, seconds (strictly increasing within a stroke).
    pub time: Option<f64>,
    /// Its orientation `[x, y, z, w]` (a pose stream).
    pub orientation: Option<[f64; 4]>,
}

impl<'a> Sample<'a> {
    /// A sample with coordinates only.
    pub fn at(coords: &'a [f64]) -> Self {
        Sample {
            coords,
            time: None,
            orientation: None,
        }
    }

    /// This sample with a time stamp.
    pub fn timed(mut self, time: f64) -> Self {
        self.time = Some(time);
        self
    }

    /// This sample with an orientation `[x, y, z, w]`.
    pub fn oriented(mut self, orientation: [f64; 4]) -> Self {
        self.orientation = Some(orientation);
        self
    }
}

/// A segment that has become final: it will not change, whatever samples follow.
#[derive(Debug, Clone, PartialEq)]
pub struct FinalSegment {
    /// The segment; `start` and `end` count the stream's samples from 0 (across strokes).
    pub segment: Segment,
    /// The segment as the JSON result writes it (indices as `segment`'s; times and orientation
    /// when the stream has them).
    pub record: SegmentRecord,
    /// The stroke it belongs to, from 1 (a stroke ends at [`Stream::end_stroke`](super::Stream::end_stroke)).
    pub stroke: usize,
    /// How many samples the stream had read when the segment became final.
    pub final_at: usize,
}

/// What a finished stream read: counts and the reproduction's errors over all its samples.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StreamSummary {
    /// Samples read.
    pub samples: usize,
    /// Segments written, of every kind.
    pub segments: usize,
    /// Of them, segments drawn by a primitive.
    pub movements: usize,
    /// Strokes read.
    pub strokes: usize,
    /// Largest Euclidean distance between a sample and its reproduction, input units.
    pub max_error: f64,
    /// Root mean squared distance over all samples, input units.
    pub rmse: f64,
    /// The brush width, input units.
    pub brush: f64,
    /// The noise sigma the last reading allowed for, input units.
    pub noise: f64,
}
