//! The paper's loop: Algorithms 1 (main loop), 2 (verifyNearViaPoint) and 3
//! (findSegmentToImprove), read as documented in `docs/algorithm.md`.

use std::collections::HashSet;

use crate::fit::Fitter;
use crate::partition::Partition;
use crate::{PrimitiveSource, Termination};

/// What a strategy hands back: the final partition and how it got there.
pub(crate) struct Run {
    pub(crate) partition: Partition,
    pub(crate) history: Vec<Vec<usize>>,
    pub(crate) iterations: usize,
    pub(crate) termination: Termination,
}

/// Algorithm 1 with Algorithms 2 and 3.
///
/// 1. Fit the best primitive between the first and last sample.
/// 2. Algorithm 3: among segments whose fit fails the stop test, take the one of largest ME (Eq. 2).
/// 3. Fit both sides of its point of maximum error (PME). Accept the split if either side's ME is
///    below the segment's, or the segment leaves the area of focus (boxFlag), or its chord is zero.
///    Otherwise the segment is settled as it is.
/// 4. Algorithm 2 on the new point; repeat from 2 until no segment is left, a configuration of
///    decomposition points repeats (a cycle), or `cap` iterations have run.
pub(crate) fn run<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, cap: usize) -> Run {
    let n = fitter.trajectory().len();
    let mut partition = Partition::whole(fitter.fit(0, n - 1));
    let mut history = vec![partition.points.clone()];
    let mut seen = HashSet::from([partition.points.clone()]);
    let mut settled: HashSet<(usize, usize)> = HashSet::new();
    let mut iterations = 0;
    let termination = loop {
        let Some(i) = find_segment_to_improve(&partition, &settled) else {
            break Termination::Converged;
        };
        if iterations >= cap {
            break Termination::IterationCap;
        }
        iterations += 1;
        let seg = partition.fits[i];
        let p = seg.pme;
        let left = fitter.fit(seg.start, p);
        let right = fitter.fit(p, seg.end);
        if left.me < seg.me || right.me < seg.me || seg.out_of_focus || seg.frame.is_none() {
            partition.split(i, left, right);
            verify_near_via_point(fitter, &mut partition, p);
            let fresh = seen.insert(partition.points.clone());
            history.push(partition.points.clone());
            if !fresh {
                break Termination::Cycle;
            }
        } else {
            settled.insert((seg.start, seg.end));
        }
    };
    Run {
        partition,
        history,
        iterations,
        termination,
    }
}

/// Algorithm 3: the segment of largest ME among those that fail the stop test and can be split.
pub(crate) fn find_segment_to_improve(
    p: &Partition,
    settled: &HashSet<(usize, usize)>,
) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, f) in p.fits.iter().enumerate() {
        if f.needs_work
            && f.splittable()
            && !settled.contains(&(f.start, f.end))
            && best.is_none_or(|(_, me)| f.me > me)
        {
            best = Some((i, f.me));
        }
    }
    best.map(|(i, _)| i)
}

/// Algorithm 2: after inserting `p`, try primitives that skip each neighbouring decomposition
/// point K. K is removed when the merged segment's ME is not larger than the larger ME of the two
/// segments K separates (K does not reduce the maximum error), or when the merged segment passes
/// the stop test. Repeats until no neighbour is removed.
pub(crate) fn verify_near_via_point<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    p: usize,
) {
    loop {
        let Some(j) = part.position(p) else { return };
        let mut removed = false;
        // Left neighbour K = points[j - 1], an inner point.
        if j >= 2 {
            let merged = fitter.fit(part.points[j - 2], p);
            let with_k = part.fits[j - 2].me.max(part.fits[j - 1].me);
            if merged.me <= with_k || !merged.needs_work {
                part.remove(j - 1, merged);
                removed = true;
            }
        }
        let Some(j) = part.position(p) else { return };
        // Right neighbour K = points[j + 1], an inner point.
        if j + 2 < part.points.len() {
            let merged = fitter.fit(p, part.points[j + 2]);
            let with_k = part.fits[j].me.max(part.fits[j + 1].me);
            if merged.me <= with_k || !merged.needs_work {
                part.remove(j + 1, merged);
                removed = true;
            }
        }
        if !removed {
            return;
        }
    }
}
