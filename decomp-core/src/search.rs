//! What every search strategy shares: the interface, the run record, Algorithm 1's split rule
//! and Algorithm 3's choice of segment.

use std::collections::HashSet;

use crate::fit::SegmentFit;
use crate::fitter::Fitter;
use crate::partition::Partition;
use crate::{PrimitiveSource, Termination};

/// A search strategy: from a fitting context over one demonstration to a partition into
/// segments. Each strategy is one implementation in its own file ([`crate::Strategy`] names
/// them); they share the fitter, this record and the rules below.
pub(crate) trait Search {
    /// Searches the decomposition of the fitter's trajectory.
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run;
}

/// What a search hands back: the final partition and how it got there.
pub(crate) struct Run {
    pub(crate) partition: Partition,
    /// The decomposition points after each accepted change, the first being [0, n - 1].
    pub(crate) history: Vec<Vec<usize>>,
    /// Turns of the strategy's main loop (its unit of work, which the cap bounds).
    pub(crate) iterations: usize,
    pub(crate) termination: Termination,
}

impl Run {
    /// A run that starts from `partition` and records it.
    pub(crate) fn start(partition: Partition) -> Self {
        Run {
            history: vec![partition.points()],
            partition,
            iterations: 0,
            termination: Termination::Converged,
        }
    }

    /// Records the current points in the history, unless they are the last recorded.
    pub(crate) fn record(&mut self) {
        let points = self.partition.points();
        if self.history.last() != Some(&points) {
            self.history.push(points);
        }
    }
}

/// Algorithm 1, line 6: splitting segment `seg` into `left` and `right` pays off when either
/// side's maximum error (Eq. 2) is below the segment's, or the segment leaves the area of focus
/// (boxFlag), or its chord is zero; for a pose demonstration also when either side's
/// orientation cost ([`SegmentFit::turn`]) is below the segment's, since a segment the
/// orientation alone fails may be drawn as well as can be in position (0 < 0 never holds
/// without orientations).
pub(crate) fn split_pays(seg: &SegmentFit, left: &SegmentFit, right: &SegmentFit) -> bool {
    left.me() < seg.me()
        || right.me() < seg.me()
        || seg.out_of_focus
        || seg.frame.is_none()
        || left.turn < seg.turn
        || right.turn < seg.turn
}

/// Algorithm 3: the segment of largest ME among those that fail the stop test and can be split,
/// leaving out the segments in `settled` (splits that did not pay).
pub(crate) fn find_segment_to_improve(
    p: &Partition,
    settled: &HashSet<(usize, usize)>,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, f) in p.fits().iter().enumerate() {
        if f.needs_work
            && f.splittable()
            && !settled.contains(&(f.start, f.end))
            && best.is_none_or(|(_, me)| f.me() > me)
        {
            best = Some((i, f.me()));
        }
    }
    best.map(|(i, _)| i)
}

/// No search: the reading at given decomposition points (a ground truth, a hand labelling).
pub(crate) struct Given<'p> {
    pub(crate) points: &'p [usize],
}

impl Search for Given<'_> {
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run {
        let n = fitter.trajectory().len();
        let partition = Partition::at(fitter, self.points);
        let mut history = vec![vec![0, n - 1]];
        if self.points.len() > 2 {
            history.push(self.points.to_vec());
        }
        Run {
            partition,
            history,
            iterations: 0,
            termination: Termination::Converged,
        }
    }
}
