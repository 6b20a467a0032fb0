//! A partition of the demonstration into contiguous segments, each with its fit.

use crate::PrimitiveSource;
use crate::fit::SegmentFit;
use crate::fitter::Fitter;

/// Contiguous segments [d_i, d_{i+1}] with their fits, over decomposition points
/// 0 = d_0 < d_1 < .. < d_m = n - 1. Only the fits are stored: d_0 is the first fit's start
/// and d_{i+1} the end of fit i, so points and fits cannot disagree.
#[derive(Debug, Clone)]
pub(crate) struct Partition {
    fits: Vec<SegmentFit>,
}

impl Partition {
    /// One segment over the whole demonstration.
    pub(crate) fn whole(fit: SegmentFit) -> Self {
        Partition { fits: vec![fit] }
    }

    /// The partition at `points` (strictly increasing, at least two), each segment fitted.
    pub(crate) fn at<S: PrimitiveSource + ?Sized>(
        fitter: &mut Fitter<'_, S>,
        points: &[usize],
    ) -> Self {
        Partition {
            fits: points.windows(2).map(|w| fitter.fit(w[0], w[1])).collect(),
        }
    }

    /// The segments' fits, in order.
    pub(crate) fn fits(&self) -> &[SegmentFit] {
        &self.fits
    }

    /// Fit of segment `i`.
    pub(crate) fn fit(&self, i: usize) -> &SegmentFit {
        &self.fits[i]
    }

    /// Number of segments.
    pub(crate) fn segments(&self) -> usize {
        self.fits.len()
    }

    /// Decomposition point `j` (0 ..= segments()).
    pub(crate) fn point(&self, j: usize) -> usize {
        if j == 0 {
            self.fits[0].start
        } else {
            self.fits[j - 1].end
        }
    }

    /// The decomposition points, first and last sample included.
    pub(crate) fn points(&self) -> Vec<usize> {
        std::iter::once(self.fits[0].start)
            .chain(self.fits.iter().map(|f| f.end))
            .collect()
    }

    /// Position of decomposition point `p` among the points.
    pub(crate) fn position(&self, p: usize) -> Option<usize> {
        if p == self.fits[0].start {
            return Some(0);
        }
        self.fits
            .binary_search_by(|f| f.end.cmp(&p))
            .ok()
            .map(|i| i + 1)
    }

    /// Replaces segment `i` by `left` and `right`, which meet at a new decomposition point.
    pub(crate) fn split(&mut self, i: usize, left: SegmentFit, right: SegmentFit) {
        debug_assert!(left.start == self.fits[i].start && right.end == self.fits[i].end);
        debug_assert_eq!(left.end, right.start);
        self.fits[i] = left;
        self.fits.insert(i + 1, right);
    }

    /// Removes the inner decomposition point `j`, joining segments j - 1 and j into `merged`.
    pub(crate) fn remove(&mut self, j: usize, merged: SegmentFit) {
        debug_assert!(j > 0 && j < self.fits.len());
        debug_assert!(merged.start == self.point(j - 1) && merged.end == self.point(j + 1));
        self.fits[j - 1] = merged;
        self.fits.remove(j);
    }

    /// Replaces segments i..j (points i + 1 ..= j - 1 removed) by `merged`, from point i to j.
    pub(crate) fn join(&mut self, i: usize, j: usize, merged: SegmentFit) {
        debug_assert!(i < j && j <= self.fits.len());
        debug_assert!(merged.start == self.point(i) && merged.end == self.point(j));
        self.fits[i] = merged;
        self.fits.drain(i + 1..j);
    }

    /// Replaces segments `i ..i + run.len()` by `run`, contiguous fits over the same samples
    /// (the inner points move).
    pub(crate) fn replace(&mut self, i: usize, run: &[SegmentFit]) {
        let last = i + run.len() - 1;
        debug_assert!(
            run[0].start == self.fits[i].start && run[run.len() - 1].end == self.fits[last].end
        );
        debug_assert!(run.windows(2).all(|w| w[0].end == w[1].start));
        self.fits[i..=last].copy_from_slice(run);
    }

    /// Moves the inner decomposition point `j` to where `left` ends and `right` starts.
    pub(crate) fn shift(&mut self, j: usize, left: SegmentFit, right: SegmentFit) {
        debug_assert!(j > 0 && j < self.fits.len());
        debug_assert!(left.start == self.point(j - 1) && right.end == self.point(j + 1));
        debug_assert_eq!(left.end, right.start);
        self.fits[j - 1] = left;
        self.fits[j] = right;
    }
}
