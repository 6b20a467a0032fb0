//! The refined strategy: the paper's loop, then local moves, merges and re-splits until stable.

use std::collections::HashSet;

use crate::fitter::Fitter;
use crate::partition::Partition;
use crate::refine::{best_split, shift_pairs, shift_points};
use crate::search::{Run, Search, find_segment_to_improve, split_pays};
use crate::{PrimitiveSource, Termination};

/// Rounds of move, merge and split after the top-down pass, at most.
const ROUNDS: usize = 8;

/// Longer input is solved on a decimated copy of about this many samples first.
const COARSE_SAMPLES: usize = 100;

/// The paper's process plus refinement, for at most `cap` iterations of the top-down pass:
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
/// Each split tried in 1 and each round of 2-4 is an iteration; at `cap` the run stops as it is.
///
/// Input longer than `COARSE_SAMPLES` is solved on every k-th sample first; the points are then
/// placed at finer resolutions, every k/10-th, k/100-th, ... sample while that is 2 or more, and
/// finally every sample: at each, moved within the window of the previous step, merged, split
/// where they fail, and moved and merged once more ([`place`]). Up to 20 x `COARSE_SAMPLES`
/// samples there is no intermediate resolution.
pub(crate) struct RefinedLoop {
    pub(crate) cap: usize,
}

impl Search for RefinedLoop {
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run {
        let traj = fitter.trajectory();
        let n = traj.len();
        let step = n.div_ceil(COARSE_SAMPLES);
        if step < 2 {
            return solve(fitter, self.cap);
        }
        // Long input: solve on every `step`-th sample, then place the points at full resolution.
        let coarse = traj.decimate(step);
        let coarse_run = {
            let mut cf = fitter.for_trajectory(&coarse);
            solve(&mut cf, self.cap)
        };
        let to_full = |p: usize, s: usize| (p * s).min(n - 1);
        let mut points: Vec<usize> = coarse_run
            .partition
            .points()
            .into_iter()
            .map(|p| to_full(p, step))
            .collect();
        // Placed at finer and finer resolution - every tenth of the step, down to every sample -
        // so that features too small for the coarse copy are found on a copy where they are
        // first visible, at a tenth of the cost of finding them at full resolution.
        let mut s = step;
        let part = loop {
            let next = s / 10;
            if next < 2 {
                break place(fitter, &points, s);
            }
            let level = traj.decimate(next);
            let m = level.len();
            let mut lf = fitter.for_trajectory(&level);
            let mut at_level: Vec<usize> = points
                .iter()
                .map(|&p| {
                    if p == n - 1 {
                        m - 1
                    } else {
                        ((p + next / 2) / next).min(m - 1)
                    }
                })
                .collect();
            at_level.dedup();
            let placed = place(&mut lf, &at_level, s / next);
            points = placed
                .points()
                .into_iter()
                .map(|p| if p == m - 1 { n - 1 } else { to_full(p, next) })
                .collect();
            s = next;
        };
        let to_full = |p: usize| to_full(p, step);
        let mut run = Run {
            partition: part,
            history: coarse_run
                .history
                .iter()
                .map(|h| h.iter().map(|&p| to_full(p)).collect())
                .collect(),
            iterations: coarse_run.iterations,
            termination: coarse_run.termination,
        };
        run.record();
        run
    }
}

/// Decomposition points found on a coarser copy, placed on `fitter`'s trajectory: moved within
/// +-`window` samples, merged, split where they fail, moved in pairs and merged again.
fn place<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    points: &[usize],
    window: usize,
) -> Partition {
    let mut part = Partition::at(fitter, points);
    shift_points(fitter, &mut part, window);
    merge(fitter, &mut part);
    split_failing(fitter, &mut part);
    shift_pairs(fitter, &mut part, 2);
    merge(fitter, &mut part);
    part
}

/// The refined process on one resolution.
fn solve<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, cap: usize) -> Run {
    let n = fitter.trajectory().len();
    let mut run = Run::start(Partition::whole(fitter.fit(0, n - 1)));
    let mut settled: HashSet<(usize, usize)> = HashSet::new();
    // 1. Top-down: split the worst failing segment at its best point until every segment passes.
    while let Some(i) = find_segment_to_improve(&run.partition, &settled) {
        if run.iterations >= cap {
            run.termination = Termination::IterationCap;
            break;
        }
        if fitter.out_of_time() {
            run.record();
            return run;
        }
        run.iterations += 1;
        if try_split(fitter, &mut run.partition, i) {
            run.history.push(run.partition.points());
        } else {
            let f = run.partition.fit(i);
            settled.insert((f.start, f.end));
        }
    }
    // 2-4. Move, merge, re-split until a round changes nothing.
    let window = (n / 20).max(3);
    let mut stable = false;
    for _ in 0..ROUNDS {
        if run.iterations >= cap {
            run.termination = Termination::IterationCap;
            return run;
        }
        if fitter.out_of_time() {
            run.record();
            return run;
        }
        let before = run.partition.points();
        shift_points(fitter, &mut run.partition, window);
        merge(fitter, &mut run.partition);
        split_failing(fitter, &mut run.partition);
        run.iterations += 1;
        let after = run.partition.points();
        if after == before {
            stable = true;
            break;
        }
        run.history.push(after);
    }
    shift_pairs(fitter, &mut run.partition, 2);
    merge(fitter, &mut run.partition);
    run.record();
    if !stable && run.termination == Termination::Converged {
        run.termination = Termination::IterationCap;
    }
    run
}

/// Splits segment `i` at its best point if that pays off ([`split_pays`]).
fn try_split<S: PrimitiveSource + ?Sized>(
    fitter: &mut Fitter<'_, S>,
    part: &mut Partition,
    i: usize,
) -> bool {
    let f = *part.fit(i);
    let Some(q) = best_split(fitter, f.start, f.end, f.pme) else {
        return false;
    };
    let (l, r) = (fitter.fit(f.start, q), fitter.fit(q, f.end));
    if split_pays(&f, &l, &r) {
        part.split(i, l, r);
        true
    } else {
        false
    }
}

/// Decompositions of up to this many points are merged over every pair of points.
const MERGE_ALL: usize = 64;

/// Segments a merge may join into one, at most, in decompositions of more than `MERGE_ALL`
/// points: bounds a merge pass to O(points x MERGE_RUN) candidate segments of at most MERGE_RUN
/// segments each, where trying every pair of points costs O(points^2) fits of up to the whole
/// input (on 10^5 samples, a thousand points after the full-resolution splits took over a
/// minute).
const MERGE_RUN: usize = 16;

/// Replaces runs of consecutive segments by one segment that passes the stop test: among all
/// pairs of decomposition points i < j - 1 (j - i <= `MERGE_RUN` beyond `MERGE_ALL` points)
/// whose skipping segment
/// [p_i, p_j] passes, the one that removes the most points (then of smallest maximum error)
/// first, until none is left. Answers are cached, so a rescan after a merge refits nothing.
fn merge<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) {
    while !fitter.out_of_time() {
        let k = part.segments() + 1;
        let run = if k <= MERGE_ALL { k } else { MERGE_RUN };
        let mut best: Option<(usize, f64, usize, usize)> = None;
        for i in 0..k {
            for j in i + 2..k.min(i + run + 1) {
                let Some(f) = fitter.passing(part.point(i), part.point(j)) else {
                    continue;
                };
                let better = best.is_none_or(|(span, e, _, _)| {
                    j - i > span || (j - i == span && f.max_distance() < e)
                });
                if better {
                    best = Some((j - i, f.max_distance(), i, j));
                }
            }
        }
        let Some((_, _, i, j)) = best else {
            return;
        };
        let merged = fitter.fit(part.point(i), part.point(j));
        part.join(i, j, merged);
    }
}

/// Splits every segment that fails the stop test, as in the top-down pass.
fn split_failing<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>, part: &mut Partition) {
    let mut i = 0;
    while i < part.segments() && !fitter.out_of_time() {
        if !(part.fit(i).needs_work && try_split(fitter, part, i)) {
            i += 1;
        }
    }
}
