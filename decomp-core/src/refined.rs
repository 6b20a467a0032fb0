//! The refined strategy: the paper's loop, then local moves, merges and re-splits until stable.

use std::collections::HashSet;

use crate::fit::Fitter;
use crate::paper::{Run, find_segment_to_improve, verify_near_via_point};
use crate::partition::Partition;
use crate::refine::{best_split, shift_pairs, shift_points};
use crate::{PrimitiveSource, Termination};

/// Rounds of move, merge and split after the paper's loop, at most.
const ROUNDS: usize = 8;

/// The paper's process plus refinement:
///
/// 1. the paper's loop (Algorithms 1-3) with the shared stop test, except that a segment is split
///    at the point (searched coarse to fine over the whole segment, the PME included) where its
///    two halves fail the stop test least and have the smallest summed squared error, rather than
///    at the PME itself;
/// 2. **move**: each decomposition point within a window of +-max(3, n / 20) samples to where
///    its two segments fail the stop test least and have the smallest summed squared error;
/// 3. **merge**: replace a run of segments by one when the segment that skips their inner points
///    passes the stop test (longest run first);
/// 4. **split**: a segment that still fails the stop test is split as in 1 and Algorithm 2 runs on
///    the new point;
///
/// repeating 2-4 until a round changes nothing, then moving neighbouring pairs of points
/// together (+-2 samples) where single moves are stuck.
pub(crate) fn run<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, cap: usize) -> Run {
    let n = fitter.trajectory().len();
    let mut part = Partition::whole(fitter.fit(0, n - 1));
    let mut history = vec![part.points.clone()];
    let mut seen = HashSet::from([part.points.clone()]);
    let mut settled: HashSet<(usize, usize)> = HashSet::new();
    let mut iterations = 0;
    let mut termination = loop {
        let Some(i) = find_segment_to_improve(&part, &settled) else {
            break Termination::Converged;
        };
        if iterations >= cap {
            break Termination::IterationCap;
        }
        iterations += 1;
        let seg = part.fits[i];
        let Some((q, tried)) = best_split(fitter, seg.start, seg.end, seg.pme) else {
            settled.insert((seg.start, seg.end));
            continue;
        };
        iterations += tried;
        let (left, right) = (fitter.fit(seg.start, q), fitter.fit(q, seg.end));
        if left.me < seg.me || right.me < seg.me || seg.out_of_focus || seg.frame.is_none() {
            part.split(i, left, right);
            verify_near_via_point(fitter, &mut part, q);
            let fresh = seen.insert(part.points.clone());
            history.push(part.points.clone());
            if !fresh {
                break Termination::Cycle;
            }
        } else {
            settled.insert((seg.start, seg.end));
        }
    };
    let window = (n / 20).max(3);
    let mut stable = false;
    for _ in 0..ROUNDS {
        let before = part.points.clone();
        iterations += shift_points(fitter, &mut part, window);
        iterations += merge(fitter, &mut part);
        iterations += split(fitter, &mut part);
        if part.points == before {
            stable = true;
            break;
        }
        history.push(part.points.clone());
    }
    iterations += shift_pairs(fitter, &mut part, 2);
    iterations += merge(fitter, &mut part);
    if history.last() != Some(&part.points) {
        history.push(part.points.clone());
    }
    if !stable && termination == Termination::Converged {
        termination = Termination::IterationCap;
    }
    Run {
        partition: part,
        history,
        iterations,
        termination,
    }
}

/// Replaces runs of consecutive segments by one segment that passes the stop test: among all
/// pairs of decomposition points i < j - 1 whose skipping segment [p_i, p_j] passes, the one that
/// removes the most points (then of smallest maximum error) first, until none is left. Returns
/// the number of fits tried.
fn merge<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) -> usize {
    let mut tried = 0;
    loop {
        let k = part.points.len();
        let mut best: Option<(usize, f64, usize, usize)> = None;
        for i in 0..k {
            for j in i + 2..k {
                let f = fitter.fit(part.points[i], part.points[j]);
                tried += 1;
                let better = best.is_none_or(|(span, e, _, _)| {
                    j - i > span || (j - i == span && f.max_distance < e)
                });
                if !f.needs_work && better {
                    best = Some((j - i, f.max_distance, i, j));
                }
            }
        }
        let Some((_, _, i, j)) = best else {
            return tried;
        };
        for _ in i + 1..j {
            let merged = fitter.fit(part.points[i], part.points[i + 2]);
            part.remove(i + 1, merged);
        }
        let merged = fitter.fit(part.points[i], part.points[i + 1]);
        part.fits[i] = merged;
    }
}

/// Splits every segment that fails the stop test at its point of maximum error, when that
/// lowers the maximum error on either side (Algorithm 1, line 6), then runs Algorithm 2 on the
/// new point. Returns the number of fits tried.
fn split<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) -> usize {
    let mut tried = 0;
    let mut i = 0;
    while i < part.fits.len() {
        let f = part.fits[i];
        if f.needs_work
            && let Some((q, t)) = best_split(fitter, f.start, f.end, f.pme)
        {
            let (l, r) = (fitter.fit(f.start, q), fitter.fit(q, f.end));
            tried += t;
            if l.me < f.me || r.me < f.me || f.out_of_focus || f.frame.is_none() {
                part.split(i, l, r);
                verify_near_via_point(fitter, part, q);
                continue;
            }
        }
        i += 1;
    }
    tried
}
