//! The paper's loop: Algorithms 1 (main loop), 2 (verifyNearViaPoint) and 3
//! (findSegmentToImprove), read as documented in `docs/algorithm.md`.

use std::collections::HashSet;

use crate::fitter::Fitter;
use crate::partition::Partition;
use crate::search::{Run, Search, find_segment_to_improve, split_pays};
use crate::{PrimitiveSource, Termination};

/// Algorithm 1 with Algorithms 2 and 3, for at most `cap` iterations.
///
/// 1. Fit the best primitive between the first and last sample.
/// 2. Algorithm 3: among segments whose fit fails the stop test, take the one of largest ME (Eq. 2).
/// 3. Fit both sides of its point of maximum error (PME). Accept the split if either side's ME is
///    below the segment's, or the segment leaves the area of focus (boxFlag), or its chord is zero.
///    Otherwise the segment is settled as it is.
/// 4. Algorithm 2 on the new point; repeat from 2 until no segment is left, a configuration of
///    decomposition points repeats (a cycle), or `cap` iterations have run.
pub(crate) struct PaperLoop {
    pub(crate) cap: usize,
}

impl Search for PaperLoop {
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run {
        let n = fitter.trajectory().len();
        let mut run = Run::start(Partition::whole(fitter.fit(0, n - 1)));
        let mut seen = HashSet::from([run.partition.points()]);
        let mut settled: HashSet<(usize, usize)> = HashSet::new();
        run.termination = loop {
            let Some(i) = find_segment_to_improve(&run.partition, &settled) else {
                break Termination::Converged;
            };
            if run.iterations >= self.cap {
                break Termination::IterationCap;
            }
            if fitter.out_of_time() {
                break Termination::Timeout;
            }
            run.iterations += 1;
            let seg = *run.partition.fit(i);
            let p = seg.pme;
            let left = fitter.fit(seg.start, p);
            let right = fitter.fit(p, seg.end);
            if split_pays(&seg, &left, &right) {
                run.partition.split(i, left, right);
                verify_near_via_point(fitter, &mut run.partition, p);
                let points = run.partition.points();
                let fresh = seen.insert(points.clone());
                run.history.push(points);
                if !fresh {
                    break Termination::Cycle;
                }
            } else {
                settled.insert((seg.start, seg.end));
            }
        };
        run
    }
}

/// Algorithm 2: after inserting `p`, try primitives that skip each neighbouring decomposition
/// point K. K is removed when the merged segment's ME is not larger than the larger ME of the two
/// segments K separates (K does not reduce the maximum error), or when the merged segment passes
/// the stop test. Repeats until no neighbour is removed.
fn verify_near_via_point<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    p: usize,
) {
    loop {
        let Some(j) = part.position(p) else { return };
        let mut removed = false;
        // Left neighbour K = point j - 1, an inner point.
        if j >= 2 {
            let merged = fitter.fit(part.point(j - 2), p);
            let with_k = part.fit(j - 2).me().max(part.fit(j - 1).me());
            if merged.me() <= with_k || !merged.needs_work {
                part.remove(j - 1, merged);
                removed = true;
            }
        }
        let Some(j) = part.position(p) else { return };
        // Right neighbour K = point j + 1, an inner point.
        if j + 2 <= part.segments() {
            let merged = fitter.fit(p, part.point(j + 2));
            let with_k = part.fit(j).me().max(part.fit(j + 1).me());
            if merged.me() <= with_k || !merged.needs_work {
                part.remove(j + 1, merged);
                removed = true;
            }
        }
        if !removed {
            return;
        }
    }
}
