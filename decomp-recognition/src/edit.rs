//! The alternative to [`crate::dtw`] that issue 16 asked to compare: an edit distance between
//! the decompositions' sequences of segments. Compared with the drawn-curve DTW in
//! docs/quality.md ("Recognition"); the model uses the DTW, which measured better.
//!
//! A decomposition becomes a [`SegmentSequence`]: its fitted segments in order, each its
//! primitive drawn by the segment's transform, all normalised together as [`crate::descriptor`]
//! normalises a curve (centred, unit RMS), each resampled to [`SEGMENT_POINTS`] points by arc
//! length and weighted by its share w of the drawing's arc length. Rests and dwells hold a
//! point and draw nothing, so they are left out.
//!
//! The distance is the least total cost of aligning two sequences in order with
//! - a match of a run of one or two consecutive segments of one sequence with a run of one or
//!   two of the other, costing (w_a + w_b) / 2 x the mean squared distance between the runs'
//!   curves (each resampled by arc length), so that a stroke read as one segment in one
//!   demonstration and as two in another still matches;
//! - a gap: a segment left unmatched, costing w x its mean squared distance to the point where
//!   the other sequence is (the start of its next segment, or its end) - what a time warping
//!   pays when one curve dwells while the other moves.
//!
//! Every cost is a squared distance integrated over arc length, as in [`crate::dtw`]; there is
//! no weight to tune.

use decomp_core::{Decomposition, PrimitiveSource};

use crate::curve::squared_distance;
use crate::drawn::segment_curve;
use crate::{Curve, DESCRIPTOR_POINTS, normalisation, resample_by_arc_length};

/// Points per segment (and per run of two segments) in a [`SegmentSequence`].
pub const SEGMENT_POINTS: usize = 16;

/// A decomposition as the [`segment_edit_distance`] reads it: per fitted segment its curve
/// ([`SEGMENT_POINTS`] points) and its share of arc length, and the same for each pair of
/// consecutive segments.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentSequence {
    curves: Vec<Curve>,
    weights: Vec<f64>,
    pairs: Vec<Curve>,
}

impl SegmentSequence {
    /// The sequence of `r`'s fitted segments, each drawn from its symbols with `set`.
    ///
    /// ```
    /// use decomp_core::{Decomposer, Trajectory};
    /// use decomp_recognition::{SegmentSequence, segment_edit_distance};
    /// let set = primitives_minjerk::builtin("minjerk-7")?;
    /// let l = Trajectory::from_xy(&[[0.0, 1.0], [0.0, 0.5], [0.0, 0.0], [0.25, 0.0], [0.5, 0.0]])?;
    /// let r = Decomposer::new(&set)?.decompose(&l)?;
    /// let a = SegmentSequence::of(&set, &r);
    /// assert_eq!(a.len(), r.fitted_segments());
    /// assert!(segment_edit_distance(&a, &a) < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn of<S: PrimitiveSource + ?Sized>(set: &S, r: &Decomposition) -> SegmentSequence {
        let width = if r.dim > 3 { r.dim } else { 3 };
        let raw: Vec<Curve> = r
            .segments
            .iter()
            .filter_map(|s| segment_curve(set, s))
            .filter(|c| c.width() == width)
            .collect();
        let mut all = Curve::new(width);
        for c in &raw {
            all.extend(c);
        }
        let (centre, scale) = normalisation(&resample_by_arc_length(&all, DESCRIPTOR_POINTS));
        let placed: Vec<Curve> = raw.iter().map(|c| c.normalised(&centre, scale)).collect();
        let lengths: Vec<f64> = placed.iter().map(Curve::arc_length).collect();
        let total: f64 = lengths.iter().sum();
        let weights = lengths
            .iter()
            .map(|l| {
                if total > 0.0 {
                    l / total
                } else {
                    1.0 / lengths.len() as f64
                }
            })
            .collect();
        let pairs = placed
            .windows(2)
            .map(|w| {
                let mut joined = w[0].clone();
                joined.extend(&w[1]);
                resample_by_arc_length(&joined, SEGMENT_POINTS)
            })
            .collect();
        let curves = placed
            .iter()
            .map(|c| resample_by_arc_length(c, SEGMENT_POINTS))
            .collect();
        SegmentSequence {
            curves,
            weights,
            pairs,
        }
    }

    /// Fitted segments in the sequence.
    pub fn len(&self) -> usize {
        self.curves.len()
    }

    /// True when no segment was fitted (a dot or a rest only).
    pub fn is_empty(&self) -> bool {
        self.curves.is_empty()
    }

    /// The run of `count` (1 or 2) segments ending before segment `end`: curve and weight.
    fn run(&self, end: usize, count: usize) -> (&Curve, f64) {
        let w = self.weights[end - count..end].iter().sum();
        match count {
            1 => (&self.curves[end - 1], w),
            _ => (&self.pairs[end - 2], w),
        }
    }

    /// Where the drawing is before segment `k` (its start, or the last segment's end).
    fn pivot(&self, k: usize) -> Option<&[f64]> {
        match self.curves.get(k) {
            Some(c) => (!c.is_empty()).then(|| c.point(0)),
            None => self
                .curves
                .last()
                .and_then(|c| c.len().checked_sub(1).map(|k| c.point(k))),
        }
    }
}

fn mean_squared(a: &Curve, b: &Curve) -> f64 {
    a.squared_distance(b) / a.len().max(1) as f64
}

/// A segment left unmatched: w x its mean squared distance to the point `at` where the other
/// sequence is (the origin when the other sequence is empty).
fn gap(curve: &Curve, weight: f64, at: Option<&[f64]>) -> f64 {
    let sum: f64 = match at {
        Some(at) => curve.points().map(|p| squared_distance(p, at)).sum(),
        None => curve
            .points()
            .map(|p| p.iter().map(|x| x * x).sum::<f64>())
            .sum(),
    };
    weight * sum / curve.len().max(1) as f64
}

/// The least cost of aligning `a` and `b` (see the module's documentation): 0 for identical
/// sequences, symmetric, O(len(a) x len(b)) runs compared.
pub fn segment_edit_distance(a: &SegmentSequence, b: &SegmentSequence) -> f64 {
    let (n, m) = (a.len(), b.len());
    let mut cost = vec![f64::INFINITY; (n + 1) * (m + 1)];
    let at = |i: usize, j: usize| i * (m + 1) + j;
    cost[0] = 0.0;
    for i in 0..=n {
        for j in 0..=m {
            let mut best = cost[at(i, j)];
            if i > 0 {
                best = best
                    .min(cost[at(i - 1, j)] + gap(&a.curves[i - 1], a.weights[i - 1], b.pivot(j)));
            }
            if j > 0 {
                best = best
                    .min(cost[at(i, j - 1)] + gap(&b.curves[j - 1], b.weights[j - 1], a.pivot(i)));
            }
            for p in 1..=2.min(i) {
                for q in 1..=2.min(j) {
                    let (ca, wa) = a.run(i, p);
                    let (cb, wb) = b.run(j, q);
                    let c = cost[at(i - p, j - q)] + 0.5 * (wa + wb) * mean_squared(ca, cb);
                    best = best.min(c);
                }
            }
            cost[at(i, j)] = best;
        }
    }
    cost[at(n, m)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use decomp_core::{Decomposer, Trajectory};

    fn read(points: &[[f64; 2]]) -> SegmentSequence {
        let set = primitives_minjerk::builtin("minjerk-7").unwrap();
        let t = Trajectory::from_xy(points).unwrap();
        let r = Decomposer::new(&set).unwrap().decompose(&t).unwrap();
        SegmentSequence::of(&set, &r)
    }

    fn polyline(corners: &[[f64; 2]], per_side: usize) -> Vec<[f64; 2]> {
        let mut out = vec![corners[0]];
        for w in corners.windows(2) {
            for k in 1..=per_side {
                let f = k as f64 / per_side as f64;
                out.push([
                    w[0][0] + (w[1][0] - w[0][0]) * f,
                    w[0][1] + (w[1][1] - w[0][1]) * f,
                ]);
            }
        }
        out
    }

    #[test]
    fn symmetric_and_zero_on_itself() {
        let l = read(&polyline(&[[0.0, 1.0], [0.0, 0.0], [0.6, 0.0]], 20));
        let z = read(&polyline(
            &[[0.0, 1.0], [1.0, 1.0], [0.0, 0.0], [1.0, 0.0]],
            20,
        ));
        assert!(segment_edit_distance(&l, &l) < 1e-12);
        let (lz, zl) = (segment_edit_distance(&l, &z), segment_edit_distance(&z, &l));
        assert!(lz > 0.1 && (lz - zl).abs() < 1e-12 * lz);
    }

    #[test]
    fn one_stroke_read_as_two_segments_still_matches() {
        // An L, and the same L with its foot drawn in two straight halves: the run of two
        // matches the one segment at almost no cost, where a Z is far.
        let l = read(&polyline(&[[0.0, 1.0], [0.0, 0.0], [0.6, 0.0]], 20));
        let mut split = l.clone();
        let foot = split.curves.pop().unwrap();
        let w = split.weights.pop().unwrap();
        let half = |from: usize, to: usize| {
            let mut part = Curve::new(foot.width());
            for k in from..=to {
                part.push(foot.point(k));
            }
            resample_by_arc_length(&part, SEGMENT_POINTS)
        };
        let (a, b) = (
            half(0, SEGMENT_POINTS / 2),
            half(SEGMENT_POINTS / 2, SEGMENT_POINTS - 1),
        );
        let mut joined = split.curves[0].clone();
        joined.extend(&a);
        split.pairs = vec![resample_by_arc_length(&joined, SEGMENT_POINTS)];
        let mut joined = a.clone();
        joined.extend(&b);
        split
            .pairs
            .push(resample_by_arc_length(&joined, SEGMENT_POINTS));
        split.curves.extend([a, b]);
        split.weights.extend([w / 2.0, w / 2.0]);
        let z = read(&polyline(
            &[[0.0, 1.0], [1.0, 1.0], [0.0, 0.0], [1.0, 0.0]],
            20,
        ));
        let near = segment_edit_distance(&l, &split);
        assert!(near < 0.01, "{near}");
        assert!(segment_edit_distance(&l, &z) > 20.0 * near.max(1e-3));
    }
}
