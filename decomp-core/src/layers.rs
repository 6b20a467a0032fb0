//! The optimal strategy's programme, layer by layer: the fewest segments first (breadth first),
//! then the least total squared error over the candidates that lie on a decomposition of that
//! many segments.

use crate::PrimitiveSource;
use crate::Termination;
use crate::fitter::Fitter;

/// Lexicographic cost of a partial decomposition: (segments, total squared error), the error
/// of each segment its [`SegmentFit::cost`](crate::fit::SegmentFit::cost).
pub(crate) type Cost = (usize, f64);

/// Whether `a` is the better cost: fewer segments, or as many and less error.
pub(crate) fn better(a: Cost, b: Cost) -> bool {
    a.0 < b.0 || (a.0 == b.0 && a.1 < b.1)
}

/// The programme over candidate decomposition points `cand` (sample indices, ascending, the
/// first 0 and the last n - 1), a segment spanning at most `window` candidates.
///
/// Its answer is the dynamic programme's of [`Optimum`](crate::optimal): over paths
/// 0 = c_0 < .. < c_K = k - 1 of candidates whose segments all pass (a segment between
/// neighbouring samples always does), the least K and, among those, the least sum of the
/// segments' costs, ties to the earliest predecessor. It gets there in three passes, each a
/// proof that the passes before lose nothing:
///
/// 1. *Layers.* F_m, the candidates reached with m segments at the fewest, breadth first: a
///    candidate not in F_0..F_m joins F_m+1 when a segment from some candidate of F_m passes
///    (tried from the nearest, the first pass decides), until the last candidate joins F_K.
/// 2. *Back from the end.* R_K = {k - 1}, and R_m the candidates of F_m with a passing segment
///    to one of R_m+1: exactly the candidates that lie on some path of K segments. A
///    K-segment path visits F_m at its m-th point (reached with fewer, the path would have a
///    shorter way to the end), and each of its points reaches the next, so its m-th point is
///    in R_m; conversely each candidate of R_m lies on such a path.
/// 3. *The least error.* The programme over R_0, .., R_K only: for c_j in R_m+1, the least
///    cost(c_i) + E[c_i, c_j] over c_i in R_m, i ascending, the first least kept. Every
///    predecessor the full programme could give c_j with m segments is in R_m (it reaches c_j,
///    which lies on a K-segment path), so the costs, and the path, are the full programme's.
///    A segment whose floor already costs more than the best so far is not evaluated
///    ([`Fitter::passing_below`]).
///
/// An iteration is one candidate expanded in the first pass. After `cap` of them, or when the
/// clock runs out, the answer is the first pass's: the farthest candidate reached, by the
/// segments that first reached each, and one segment from there to the end (which may fail).
pub(crate) struct Layers<'c> {
    cand: &'c [usize],
    window: usize,
    cap: usize,
}

impl<'c> Layers<'c> {
    pub(crate) fn new(cand: &'c [usize], window: usize, cap: usize) -> Self {
        Layers { cand, window, cap }
    }

    /// The solution's candidates (indices into `cand`, 0 first, the last candidate last), the
    /// iterations and the termination.
    pub(crate) fn solve<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
    ) -> (Vec<usize>, usize, Termination) {
        let k = self.cand.len();
        let last = k - 1;
        // First pass: the layers, and for each candidate the segment that first reached it.
        let mut reached = vec![false; k];
        let mut first = vec![0usize; k];
        reached[0] = true;
        let mut layers: Vec<Vec<usize>> = vec![vec![0]];
        let mut iterations = 0;
        let mut termination = Termination::Converged;
        let mut at_end = false;
        while !at_end {
            let frontier = layers.last().map(Vec::as_slice).unwrap_or_default();
            if iterations >= self.cap {
                termination = Termination::IterationCap;
                break;
            }
            if fitter.out_of_time() {
                termination = Termination::Timeout;
                break;
            }
            iterations += frontier.len();
            if let Some(i) = self.nearest_passing(fitter, frontier, last) {
                first[last] = i;
                at_end = true;
                continue;
            }
            let mut next = Vec::new();
            let from = frontier[0] + 1;
            let to = (frontier[frontier.len() - 1] + self.window).min(last - 1);
            for j in from..=to {
                if reached[j] {
                    continue;
                }
                if fitter.out_of_time() {
                    termination = Termination::Timeout;
                    break;
                }
                if let Some(i) = self.nearest_passing(fitter, frontier, j) {
                    reached[j] = true;
                    first[j] = i;
                    next.push(j);
                }
            }
            if next.is_empty() || termination != Termination::Converged {
                break;
            }
            layers.push(next);
        }
        let path_by = |prev: &[usize], end: usize| {
            let mut path = vec![end];
            while let Some(&j) = path.last()
                && j > 0
            {
                path.push(prev[j]);
            }
            path.reverse();
            path
        };
        if !at_end {
            // Stopped, or no path over the candidates: one segment from the farthest reached.
            let farthest = (0..last).rev().find(|&j| reached[j]).unwrap_or(0);
            let mut path = path_by(&first, farthest);
            path.push(last);
            return (path, iterations, termination);
        }
        // Second pass: back from the end, the candidates on a path of `layers.len()` segments.
        let segments = layers.len();
        let mut on: Vec<Vec<usize>> = vec![Vec::new(); segments + 1];
        on[segments] = vec![last];
        for m in (0..segments).rev() {
            let (lower, upper) = on.split_at_mut(m + 1);
            let ahead = &upper[0];
            for &i in &layers[m] {
                if ahead
                    .iter()
                    .any(|&j| i < j && j <= i + self.window && self.passes(fitter, i, j))
                {
                    lower[m].push(i);
                }
            }
            if fitter.out_of_time() {
                return (path_by(&first, last), iterations, Termination::Timeout);
            }
        }
        // Third pass: the least total error over those candidates.
        let mut cost: Vec<Cost> = vec![(usize::MAX, f64::INFINITY); k];
        let mut prev = vec![0usize; k];
        let mut order: Vec<(f64, usize)> = Vec::new();
        cost[0] = (0, 0.0);
        for m in 0..segments {
            for &j in &on[m + 1] {
                let mut best: Cost = (usize::MAX, f64::INFINITY);
                // Predecessors by their own error first: the best is then often found first,
                // and the segments of the others turned away by their floors.
                order.clear();
                order.extend(
                    on[m]
                        .iter()
                        .filter(|&&i| i < j && j <= i + self.window)
                        .map(|&i| (cost[i].1, i)),
                );
                order.sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
                for &(err, i) in &order {
                    if best.0 == m + 1 {
                        // The path through c_i adds an error >= 0: with more error already it
                        // cannot win, with as much it can only tie, which an earlier candidate
                        // wins.
                        if err > best.1 {
                            break;
                        }
                        if err == best.1 && i > prev[j] {
                            continue;
                        }
                    }
                    let (a, b) = (self.cand[i], self.cand[j]);
                    let accepted = if b == a + 1 {
                        Some(fitter.fit(a, b))
                    } else if best.0 == m + 1 {
                        // Of use below the best; an earlier candidate also at it (a tie it
                        // wins), so its budget has room for the sum's rounding.
                        let budget = best.1 - err;
                        let budget = if i < prev[j] {
                            budget + 4.0 * f64::EPSILON * best.1
                        } else {
                            budget
                        };
                        fitter.passing_below(a, b, budget)
                    } else {
                        fitter.passing_after_floor(a, b)
                    };
                    if let Some(f) = accepted {
                        let c = (m + 1, err + f.cost());
                        if better(c, best) || (c == best && i < prev[j]) {
                            best = c;
                            prev[j] = i;
                        }
                    }
                }
                cost[j] = best;
            }
            if fitter.out_of_time() {
                return (path_by(&first, last), iterations, Termination::Timeout);
            }
        }
        (path_by(&prev, last), iterations, termination)
    }

    /// Whether the segment between candidates `i` < `j` passes (between neighbouring samples,
    /// always).
    fn passes<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        i: usize,
        j: usize,
    ) -> bool {
        let (a, b) = (self.cand[i], self.cand[j]);
        b == a + 1 || fitter.passing_after_floor(a, b).is_some()
    }

    /// The candidate of `frontier` (ascending) nearest below `j`, within the window, from
    /// which the segment to `j` passes.
    fn nearest_passing<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        frontier: &[usize],
        j: usize,
    ) -> Option<usize> {
        frontier
            .iter()
            .rev()
            .filter(|&&i| i < j)
            .take_while(|&&i| j <= i + self.window)
            .copied()
            .find(|&i| self.passes(fitter, i, j))
    }
}
