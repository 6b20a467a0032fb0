//! The optimal strategy: the fewest segments such that every segment passes the stop test.

use crate::fitter::Fitter;
use crate::partition::Partition;
use crate::refine::{shift_pairs, shift_points};
use crate::refined::RefinedLoop;
use crate::search::{Run, Search};
use crate::{PrimitiveSource, Termination};

/// Candidate decomposition points the dynamic programme considers, at most.
pub(crate) const CANDIDATES: usize = 120;

/// Beyond this many candidates, a segment spans at most `WINDOW` of them.
const ALL_PAIRS: usize = 2 * CANDIDATES + 2;

/// Candidates a segment may span, at most, when there are more than `ALL_PAIRS` (long input with
/// many features, where the refined points join the grid): bounds the programme to O(candidates
/// x WINDOW) segment fits instead of O(candidates^2) - on 10^6 samples with 9 000 refined points
/// every pair took over 7 GB and did not finish in 11 minutes. A segment over more than 32
/// candidates is then left out, as the refined strategy's merge joins at most 16 segments.
const WINDOW: usize = 32;

/// Lexicographic cost of a partial decomposition: (segments, largest max error).
type Cost = (usize, f64);

fn better(a: Cost, b: Cost) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// Dynamic programme over candidate decomposition points, then local refinement.
///
/// Candidates are every `stride`-th sample (stride = ceil((n - 1) / CANDIDATES), so every sample
/// for n <= 121) and the last one. Over candidates c_0 = 0 < .. < c_K = n - 1,
///
/// cost(c_j) = min over i < j with [c_i, c_j] accepted of
///             (cost(c_i).segments + 1, max(cost(c_i).max_error, max_error[c_i, c_j])),
///
/// lexicographically, from cost(0) = (0, 0): the fewest segments, and among those the smallest
/// maximum error (over at most `WINDOW` candidates per segment beyond `ALL_PAIRS` candidates). A segment of two samples (a straight line through both) is always accepted,
/// so a solution exists. With stride > 1 the refined strategy's decomposition points are
/// candidates too (when all its segments pass), so the result never has more segments than
/// the refined one; each decomposition point of the solution is then moved within +-stride
/// samples to lower the error of its two segments ([`shift_points`](crate::refine)) without
/// failing the stop test.
///
/// An iteration is one candidate expanded (its row of the programme); after `cap` of them the
/// programme stops, and the result reaches the last sample from the farthest candidate reached
/// by one segment that may fail (termination `IterationCap`).
pub(crate) struct Optimum {
    pub(crate) cap: usize,
}

impl Search for Optimum {
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run {
        let n = fitter.trajectory().len();
        let stride = (n - 1).div_ceil(CANDIDATES).max(1);
        let mut cand: Vec<usize> = (0..n - 1).step_by(stride).collect();
        cand.push(n - 1);
        if stride > 1 {
            // The refined strategy's points join the candidates: when all its segments pass, the
            // programme can do no worse than it (its reading is one of the paths), whatever the
            // grid misses between candidates.
            let seed = RefinedLoop { cap: self.cap }.search(fitter);
            if seed.partition.fits().iter().all(|f| !f.needs_work) {
                cand.extend(seed.partition.points());
                cand.sort_unstable();
                cand.dedup();
            }
        }
        let k = cand.len();
        let window = if k > ALL_PAIRS { WINDOW } else { k };
        let mut cost: Vec<Cost> = vec![(usize::MAX, f64::INFINITY); k];
        let mut prev = vec![0usize; k];
        cost[0] = (0, 0.0);
        let mut iterations = 0;
        let mut termination = Termination::Converged;
        for i in 0..k - 1 {
            let (count, err) = cost[i];
            if count == usize::MAX || count + 1 > cost[k - 1].0 {
                continue;
            }
            if iterations >= self.cap {
                termination = Termination::IterationCap;
                break;
            }
            if fitter.out_of_time() {
                termination = Termination::Timeout;
                break;
            }
            iterations += 1;
            for j in i + 1..k.min(i + window + 1) {
                let accepted = if cand[j] == cand[i] + 1 {
                    Some(fitter.fit(cand[i], cand[j]))
                } else {
                    fitter.passing(cand[i], cand[j])
                };
                if let Some(f) = accepted {
                    let c = (count + 1, err.max(f.max_distance()));
                    if better(c, cost[j]) {
                        cost[j] = c;
                        prev[j] = i;
                    }
                }
            }
        }
        if cost[k - 1].0 == usize::MAX {
            // Stopped by the cap or the clock before reaching the end: one segment from the
            // farthest reached.
            let reached = (0..k - 1)
                .rev()
                .find(|&j| cost[j].0 != usize::MAX)
                .unwrap_or(0);
            prev[k - 1] = reached;
        }
        let mut idx = vec![k - 1];
        while let Some(&j) = idx.last()
            && j > 0
        {
            idx.push(prev[j]);
        }
        idx.reverse();
        let points: Vec<usize> = idx.iter().map(|&j| cand[j]).collect();
        let mut run = Run {
            partition: Partition::at(fitter, &points),
            history: vec![vec![0, n - 1]],
            iterations,
            termination,
        };
        run.record();
        if stride > 1 && termination == Termination::Converged {
            shift_points(fitter, &mut run.partition, stride);
            shift_pairs(fitter, &mut run.partition, 2);
            run.record();
        }
        run
    }
}
