//! A partition of the demonstration into contiguous segments, with each segment's fit.

use crate::SegmentFit;

/// Decomposition points 0 = d_0 < d_1 < .. < d_m = n - 1 and the fit of each segment
/// [d_i, d_{i+1}]. Invariant: `fits[i].start == points[i]` and `fits[i].end == points[i + 1]`.
#[derive(Debug, Clone)]
pub(crate) struct Partition {
    pub(crate) points: Vec<usize>,
    pub(crate) fits: Vec<SegmentFit>,
}

impl Partition {
    /// One segment over the whole demonstration.
    pub(crate) fn whole(fit: SegmentFit) -> Self {
        Partition {
            points: vec![fit.start, fit.end],
            fits: vec![fit],
        }
    }

    /// Replaces segment `i` by `left` and `right`, which meet at a new decomposition point.
    pub(crate) fn split(&mut self, i: usize, left: SegmentFit, right: SegmentFit) {
        debug_assert!(left.start == self.points[i] && right.end == self.points[i + 1]);
        debug_assert_eq!(left.end, right.start);
        self.points.insert(i + 1, left.end);
        self.fits[i] = left;
        self.fits.insert(i + 1, right);
    }

    /// Removes the inner decomposition point `points[j]`, joining segments j - 1 and j into `merged`.
    pub(crate) fn remove(&mut self, j: usize, merged: SegmentFit) {
        debug_assert!(j > 0 && j + 1 < self.points.len());
        debug_assert!(merged.start == self.points[j - 1] && merged.end == self.points[j + 1]);
        self.points.remove(j);
        self.fits[j - 1] = merged;
        self.fits.remove(j);
    }

    /// Position of decomposition point `p` in `points`.
    pub(crate) fn position(&self, p: usize) -> Option<usize> {
        self.points.binary_search(&p).ok()
    }
}
