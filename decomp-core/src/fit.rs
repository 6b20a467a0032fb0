//! One segment's fit as a value: which primitive, placed how, and how well.

use crate::{ChordFrame, Pairing};

/// The primitive chosen for a segment and how it is laid on the chord: the outcome of Eq. 1's
/// least squares over the set, the mirror image (2D) or the roll about the chord (3D), and the
/// pairing of samples with primitive points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Choice {
    /// Index of the primitive in the set.
    pub(crate) primitive: usize,
    /// Reflected about the chord (2D, when the set allows mirror images).
    pub(crate) mirrored: bool,
    /// Roll about the chord, radians (3D).
    pub(crate) roll: f64,
    /// How samples were paired with the primitive: `Time` or `ArcLength`.
    pub(crate) pairing: Pairing,
}

/// The best primitive of a set on the segment [start, end] and how well it does.
///
/// Stores what the fit measured; the paper's errors derive from it, with M the dimension and
/// N = end - start + 1 samples p_k against the fitted primitive x_hat_k:
///
/// - [`SegmentFit::mse`] = (1 / MN) sum_k |p_k - x_hat_k|^2 (Eq. 1), which chose the primitive;
/// - [`SegmentFit::me`] = max_k (1 / M) |p_k - x_hat_k|^2 (Eq. 2), attained at sample `pme`;
/// - [`SegmentFit::max_distance`] = max_k |p_k - x_hat_k| in input units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SegmentFit {
    /// First sample index.
    pub(crate) start: usize,
    /// Last sample index.
    pub(crate) end: usize,
    /// Dimension M of the samples (2 or 3).
    pub(crate) dim: usize,
    /// The primitive and its placement in the chord frame; for a dwell, primitive 0.
    pub(crate) choice: Choice,
    /// The placement of the primitive; `None` when the chord has (nearly) zero length and the
    /// segment is drawn as a dwell at p_start.
    pub(crate) frame: Option<ChordFrame>,
    /// Sum of squared Euclidean errors over the segment's samples, input units squared.
    pub(crate) sse: f64,
    /// For a pose demonstration, the orientation's share of the ranking cost: the sum of the
    /// samples' squared angular errors weighted by (brush / angle tolerance)^2, so that a sample
    /// at the angular tolerance counts as one a brush off in position; 0 without orientations.
    pub(crate) turn: f64,
    /// Largest squared Euclidean error, input units squared.
    pub(crate) worst: f64,
    /// Sample index of the maximum error (the paper's PME); for a dwell, the sample farthest from
    /// p_start.
    pub(crate) pme: usize,
    /// The paper's boxFlag: the demonstration leaves the area of focus.
    pub(crate) out_of_focus: bool,
    /// The stop test rejected the fit: the segment still shows a feature.
    pub(crate) needs_work: bool,
}

impl SegmentFit {
    /// Index of the fitted primitive.
    pub(crate) fn primitive(&self) -> usize {
        self.choice.primitive
    }

    /// What the strategies rank placements of decomposition points by: the squared error,
    /// plus the orientation's share for a pose demonstration ([`SegmentFit::turn`]).
    pub(crate) fn cost(&self) -> f64 {
        self.sse + self.turn
    }

    /// Mean squared error (Eq. 1), input units squared.
    pub(crate) fn mse(&self) -> f64 {
        self.sse / (self.dim as f64 * (self.end - self.start + 1) as f64)
    }

    /// Maximum error (Eq. 2), input units squared.
    pub(crate) fn me(&self) -> f64 {
        self.worst / self.dim as f64
    }

    /// Largest Euclidean distance between a sample and its reproduction, input units.
    pub(crate) fn max_distance(&self) -> f64 {
        self.worst.sqrt()
    }

    /// Whether the segment can be split at `pme` (it lies strictly inside).
    pub(crate) fn splittable(&self) -> bool {
        self.pme > self.start && self.pme < self.end
    }
}
