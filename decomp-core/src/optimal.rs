//! The optimal strategy: the fewest segments such that every segment passes the stop test.

use crate::fit::Fitter;
use crate::paper::Run;
use crate::partition::Partition;
use crate::refine::{shift_pairs, shift_points};
use crate::{PrimitiveSource, Termination, refined};

/// Candidate decomposition points the dynamic programme considers, at most.
pub(crate) const CANDIDATES: usize = 120;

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
/// maximum error. A segment of two samples (a straight line through both) is always accepted,
/// so a solution exists. With stride > 1 the refined strategy's decomposition points are
/// candidates too (when all its segments pass), so the result never has more segments than
/// the refined one; each decomposition point of the solution is then moved within +-stride
/// samples to lower the error of its two segments ([`shift_points`](crate::refine)) without
/// failing the stop test.
pub(crate) fn run<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>) -> Run {
    let n = fitter.trajectory().len();
    let stride = (n - 1).div_ceil(CANDIDATES).max(1);
    let mut cand: Vec<usize> = (0..n - 1).step_by(stride).collect();
    cand.push(n - 1);
    if stride > 1 {
        // The refined strategy's points join the candidates: when all its segments pass, the
        // programme can do no worse than it (its reading is one of the paths), whatever the
        // grid misses between candidates.
        let seed = refined::run(fitter, 4 * n + 100);
        if seed.partition.fits.iter().all(|f| !f.needs_work) {
            cand.extend_from_slice(&seed.partition.points);
            cand.sort_unstable();
            cand.dedup();
        }
    }
    let k = cand.len();
    let mut cost: Vec<Cost> = vec![(usize::MAX, f64::INFINITY); k];
    let mut prev = vec![0usize; k];
    cost[0] = (0, 0.0);
    let mut iterations = 0;
    for i in 0..k - 1 {
        let (count, err) = cost[i];
        if count == usize::MAX || count + 1 > cost[k - 1].0 {
            continue;
        }
        for j in i + 1..k {
            if cand[j] > cand[i] + 1 && fitter.surely_fails(cand[i], cand[j]) {
                continue;
            }
            let f = fitter.fit(cand[i], cand[j]);
            iterations += 1;
            if !f.needs_work || cand[j] == cand[i] + 1 {
                let c = (count + 1, err.max(f.max_distance));
                if better(c, cost[j]) {
                    cost[j] = c;
                    prev[j] = i;
                }
            }
        }
    }
    let mut idx = vec![k - 1];
    while let Some(&j) = idx.last()
        && j > 0
    {
        idx.push(prev[j]);
    }
    idx.reverse();
    let points: Vec<usize> = idx.iter().map(|&j| cand[j]).collect();
    let fits = points.windows(2).map(|w| fitter.fit(w[0], w[1])).collect();
    let mut partition = Partition { points, fits };
    let mut history = vec![vec![0, n - 1], partition.points.clone()];
    if stride > 1 {
        iterations += shift_points(fitter, &mut partition, stride);
        iterations += shift_pairs(fitter, &mut partition, 2);
        if history.last() != Some(&partition.points) {
            history.push(partition.points.clone());
        }
    }
    Run {
        partition,
        history,
        iterations,
        termination: Termination::Converged,
    }
}
