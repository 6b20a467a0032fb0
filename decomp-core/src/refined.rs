//! The refined strategy: the paper's loop, then local moves, merges and re-splits until stable.

use std::collections::HashSet;

use crate::fit::Fitter;
use crate::paper::{Run, find_segment_to_improve};
use crate::partition::Partition;
use crate::refine::{best_split, shift_pairs, shift_points};
use crate::{PrimitiveSource, Termination};

/// Rounds of move, merge and split after the top-down pass, at most.
const ROUNDS: usize = 8;

/// The paper's process plus refinement:
///
/// 1. **top-down**, as Algorithms 1 and 3: the failing segment of largest ME is split, while
///    every segment fails the shared stop test - but at the point (searched coarse to fine over
///    the whole segment, the PME included) where its two halves fail the stop test least and have
///    the smallest summed squared error, rather than at the PME itself. A split that lowers the
///    maximum error on neither side settles the segment (Algorithm 1, line 6). Algorithm 2 is
///    replaced by step 3, whose merges are only made when the merged segment passes the stop
///    test, so no split is undone and nothing cycles;
/// 2. **move**: each decomposition point within a window of +-max(3, n / 20) samples to where
///    its two segments fail the stop test least and have the smallest summed squared error;
/// 3. **merge**: replace a run of segments by one when the segment that skips their inner points
///    passes the stop test (longest run first);
/// 4. **split**: a segment that still fails the stop test is split as in 1;
///
/// repeating 2-4 until a round changes nothing (at most `ROUNDS`), then moving neighbouring
/// pairs of points together (+-2 samples) where single moves are stuck, and merging again.
pub(crate) fn run<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, cap: usize) -> Run {
    let traj = fitter.trajectory();
    let n = traj.len();
    let step = n.div_ceil(COARSE_SAMPLES);
    if step < 2 {
        return solve(fitter, cap);
    }
    // Long input: solve on every `step`-th sample, then place the points at full resolution.
    let coarse = traj.decimate(step);
    let mut coarse_run = {
        let mut cf = fitter.for_trajectory(&coarse);
        solve(&mut cf, cap)
    };
    let to_full = |p: usize| (p * step).min(n - 1);
    let points: Vec<usize> = coarse_run
        .partition
        .points
        .iter()
        .map(|&p| to_full(p))
        .collect();
    let fits = points.windows(2).map(|w| fitter.fit(w[0], w[1])).collect();
    let mut part = Partition { points, fits };
    shift_points(fitter, &mut part, step);
    merge(fitter, &mut part);
    split_failing(fitter, &mut part);
    shift_pairs(fitter, &mut part, 2);
    merge(fitter, &mut part);
    let mut history: Vec<Vec<usize>> = coarse_run
        .history
        .iter()
        .map(|h| h.iter().map(|&p| to_full(p)).collect())
        .collect();
    if history.last() != Some(&part.points) {
        history.push(part.points.clone());
    }
    coarse_run.partition = part;
    coarse_run.history = history;
    coarse_run
}

/// Longer input is solved on a decimated copy of about this many samples first.
const COARSE_SAMPLES: usize = 100;

/// The refined process on one resolution.
fn solve<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, cap: usize) -> Run {
    let n = fitter.trajectory().len();
    let mut part = Partition::whole(fitter.fit(0, n - 1));
    let mut history = vec![part.points.clone()];
    let mut settled: HashSet<(usize, usize)> = HashSet::new();
    let mut iterations = 0;
    let mut termination = Termination::Converged;
    // 1. Top-down: split the worst failing segment at its best point until every segment passes.
    while let Some(i) = find_segment_to_improve(&part, &settled) {
        if iterations >= cap {
            termination = Termination::IterationCap;
            break;
        }
        iterations += 1;
        if !try_split(fitter, &mut part, i) {
            settled.insert((part.fits[i].start, part.fits[i].end));
        } else {
            history.push(part.points.clone());
        }
    }
    // 2-4. Move, merge, re-split until a round changes nothing.
    let window = (n / 20).max(3);
    let mut stable = false;
    for _ in 0..ROUNDS {
        let before = part.points.clone();
        shift_points(fitter, &mut part, window);
        merge(fitter, &mut part);
        split_failing(fitter, &mut part);
        iterations += 1;
        if part.points == before {
            stable = true;
            break;
        }
        history.push(part.points.clone());
    }
    shift_pairs(fitter, &mut part, 2);
    merge(fitter, &mut part);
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

/// Splits segment `i` at its best point if that lowers the maximum error (Eq. 2) on either side,
/// or the segment leaves the area of focus, or its chord is zero (Algorithm 1, line 6).
fn try_split<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    i: usize,
) -> bool {
    let f = part.fits[i];
    let Some((q, _)) = best_split(fitter, f.start, f.end, f.pme) else {
        return false;
    };
    let (l, r) = (fitter.fit(f.start, q), fitter.fit(q, f.end));
    if l.me < f.me || r.me < f.me || f.out_of_focus || f.frame.is_none() {
        part.split(i, l, r);
        true
    } else {
        false
    }
}

/// Replaces runs of consecutive segments by one segment that passes the stop test: among all
/// pairs of decomposition points i < j - 1 whose skipping segment [p_i, p_j] passes, the one that
/// removes the most points (then of smallest maximum error) first, until none is left.
fn merge<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) {
    loop {
        let k = part.points.len();
        let mut best: Option<(usize, f64, usize, usize)> = None;
        for i in 0..k {
            for j in i + 2..k {
                if fitter.surely_fails(part.points[i], part.points[j]) {
                    continue;
                }
                let f = fitter.fit(part.points[i], part.points[j]);
                let better = best.is_none_or(|(span, e, _, _)| {
                    j - i > span || (j - i == span && f.max_distance < e)
                });
                if !f.needs_work && better {
                    best = Some((j - i, f.max_distance, i, j));
                }
            }
        }
        let Some((_, _, i, j)) = best else {
            return;
        };
        for _ in i + 1..j {
            let merged = fitter.fit(part.points[i], part.points[i + 2]);
            part.remove(i + 1, merged);
        }
        let merged = fitter.fit(part.points[i], part.points[i + 1]);
        part.fits[i] = merged;
    }
}

/// Splits every segment that fails the stop test, as in the top-down pass.
fn split_failing<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) {
    let mut i = 0;
    while i < part.fits.len() {
        if !(part.fits[i].needs_work && try_split(fitter, part, i)) {
            i += 1;
        }
    }
}
