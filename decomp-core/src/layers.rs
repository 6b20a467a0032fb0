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
///    ([`Fitter::passing_below`]); the predecessors whose segment is a passing fit in the
///    cache are read first, so that the best so far starts as low as the cache can make it.
///
/// Before them, d'(j) ([`ToEnd`]): the fewest segments from c_j to the last candidate over the
/// segments the corridor does not fail, breadth first back from the end. It prunes without
/// changing the answer (docs/algorithm.md Section 8, rule 12):
///
/// - *Segments that surely fail.* A passing segment [c_i, c_j] is one the corridor does not
///   fail, so d'(i) <= d'(j) + 1; a segment with d'(i) > d'(j) + 1 is not asked in any pass.
/// - *Candidates on no decomposition of `upper` segments* ([`Layers::knowing`]: a decomposition
///   over the candidates with that many passing segments is known, so K <= `upper`). A
///   candidate reached with m segments at the fewest lies on a K-segment path only if
///   m + d(j) = K, and d'(j) <= d(j); so only candidates with m + d'(j) <= `upper` join F_m.
///   Every point of every K-segment path passes that test, with its path's prefix: the layers
///   of those points, K, R_0, .., R_K and the third pass are as without the test.
///
/// An iteration is one candidate expanded in the first pass. After `cap` of them, or when the
/// clock runs out, the answer is the first pass's: the farthest candidate reached, by the
/// segments that first reached each, and one segment from there to the end (which may fail).
pub(crate) struct Layers<'c> {
    cand: &'c [usize],
    window: usize,
    cap: usize,
    /// A decomposition over the candidates whose segments all pass (its points, samples),
    /// when known: the answer has at most its segments.
    known: Option<&'c [usize]>,
}

/// Lower bounds on the segments from each candidate to the last ([`Layers::segments_to_end`]):
/// d'(j), the fewest segments from candidate j to the last over the segments the corridor does
/// not fail. Every segment that passes is one of those, so d'(j) <= d(j), the fewest over
/// segments that pass; and a segment [c_i, c_j] that passes has d'(i) <= d'(j) + 1.
struct ToEnd {
    /// The distance to the last candidate over the segments that may pass, where it is at most
    /// `beyond - 1`; `usize::MAX` where it is more.
    exact: Vec<usize>,
    /// What the candidates left at `usize::MAX` are at least.
    beyond: usize,
}

impl ToEnd {
    /// A lower bound on the segments of any decomposition from candidate `j` to the last whose
    /// segments all pass.
    fn at_least(&self, j: usize) -> usize {
        match self.exact[j] {
            usize::MAX => self.beyond,
            d => d,
        }
    }

    /// Whether the segment from candidate `i` to `j` may pass as far as the distances show:
    /// `false` when d'(i) > d'(j) + 1 is known, and the segment then surely fails.
    fn may_link(&self, i: usize, j: usize) -> bool {
        self.exact[j] == usize::MAX || self.at_least(i) <= self.exact[j] + 1
    }
}

/// What the first pass leaves: the layers F_0, F_1, .. (candidates ascending), for each
/// candidate reached the candidate it was first reached from, whether the last candidate was
/// reached, the iterations and the termination.
struct FirstPass {
    layers: Vec<Vec<usize>>,
    reached: Vec<bool>,
    first: Vec<usize>,
    at_end: bool,
    iterations: usize,
    termination: Termination,
}

impl<'c> Layers<'c> {
    pub(crate) fn new(cand: &'c [usize], window: usize, cap: usize) -> Self {
        Layers {
            cand,
            window,
            cap,
            known: None,
        }
    }

    /// The programme knowing a decomposition over the candidates whose segments all pass, at
    /// the samples `points` (0 first, the last sample last): the answer has at most its
    /// segments, and where it has as many, at most its total error.
    pub(crate) fn knowing(mut self, points: &'c [usize]) -> Self {
        self.known = Some(points);
        self
    }

    /// The segments of the known decomposition: the answer has at most that many.
    fn upper(&self) -> Option<usize> {
        self.known.map(|points| points.len() - 1)
    }

    /// The solution's candidates (indices into `cand`, 0 first, the last candidate last), the
    /// iterations and the termination.
    pub(crate) fn solve<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
    ) -> (Vec<usize>, usize, Termination) {
        let k = self.cand.len();
        let last = k - 1;
        // Lower bounds on the segments left from each candidate, as deep as they can prune.
        let depth = self.upper().map_or(k, |upper| upper.saturating_sub(1));
        let to_end = self.segments_to_end(fitter, depth);
        let first_pass = match self.upper() {
            Some(upper) => self.first_pass(fitter, &to_end, |m, j| {
                m.saturating_add(to_end.at_least(j)) <= upper
            }),
            None => self.first_pass(fitter, &to_end, |_, _| true),
        };
        let FirstPass {
            layers,
            reached,
            first,
            at_end,
            iterations,
            termination,
        } = first_pass;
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
        // The candidates on a path of the fewest segments, then the least error over them.
        let Some(on) = self.on_paths(fitter, &to_end, &layers) else {
            return (path_by(&first, last), iterations, Termination::Timeout);
        };
        let first_points: Vec<usize> = path_by(&first, last)
            .into_iter()
            .map(|j| self.cand[j])
            .collect();
        let Some(prev) = self.least_error(fitter, &to_end, &on, &first_points) else {
            return (path_by(&first, last), iterations, Termination::Timeout);
        };
        (path_by(&prev, last), iterations, termination)
    }

    /// The second pass: back from the end, R_K = {last} and R_m the candidates of F_m
    /// (`layers[m]`) with a passing segment to one of R_m+1, the candidates on a path of
    /// K = `layers.len()` segments. `None` when the clock runs out.
    fn on_paths<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        to_end: &ToEnd,
        layers: &[Vec<usize>],
    ) -> Option<Vec<Vec<usize>>> {
        let segments = layers.len();
        let mut on: Vec<Vec<usize>> = vec![Vec::new(); segments + 1];
        on[segments] = vec![self.cand.len() - 1];
        for m in (0..segments).rev() {
            let (lower, upper) = on.split_at_mut(m + 1);
            let ahead = &upper[0];
            for &i in &layers[m] {
                // On a K-segment path, c_i has m + d(i) = K segments, and d'(i) <= d(i).
                if m.saturating_add(to_end.at_least(i)) > segments {
                    continue;
                }
                if ahead.iter().any(|&j| {
                    i < j
                        && j <= i + self.window
                        && to_end.may_link(i, j)
                        && self.passes(fitter, i, j)
                }) {
                    lower[m].push(i);
                }
            }
            if fitter.out_of_time() {
                return None;
            }
        }
        Some(on)
    }

    /// The third pass: the least total error over the candidates on paths of the fewest
    /// segments (`on`, from [`Layers::on_paths`]), each candidate's predecessor on its best
    /// partial path (ties to the earliest). `first_points` is the first pass's path (samples).
    /// `None` when the clock runs out.
    ///
    /// The first pass's path has the fewest segments, so the least total is at most its total
    /// (summed as this pass sums, from the start; a sum of costs >= 0 never falls along a
    /// path), and so is the known decomposition's when it has as many: a partial path already
    /// above that, or a segment whose floor takes it there, is on no better decomposition.
    fn least_error<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        to_end: &ToEnd,
        on: &[Vec<usize>],
        first_points: &[usize],
    ) -> Option<Vec<usize>> {
        let segments = on.len() - 1;
        let total = |fitter: &mut Fitter<'_, S>, points: &[usize]| {
            points
                .windows(2)
                .fold(0.0, |e, w| e + fitter.fit(w[0], w[1]).cost())
        };
        let mut ceiling = total(fitter, first_points);
        if let Some(known) = self.known
            && known.len() == segments + 1
        {
            ceiling = ceiling.min(total(fitter, known));
        }
        let k = self.cand.len();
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
                // The segments fitted already first: they cost nothing, and the best of them
                // tightens the budget of every other.
                for &(err, i) in &order {
                    if err > ceiling {
                        break;
                    }
                    if let Some(e) = fitter.known_passing_cost(self.cand[i], self.cand[j]) {
                        let c = (m + 1, err + e);
                        if better(c, best) || (c == best && i < prev[j]) {
                            best = c;
                            prev[j] = i;
                        }
                    }
                }
                for &(err, i) in &order {
                    if err > ceiling {
                        break;
                    }
                    if !to_end.may_link(i, j) {
                        continue;
                    }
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
                    // Of use up to the ceiling, with room for the sums' rounding.
                    let below_ceiling = ceiling - err + 4.0 * f64::EPSILON * ceiling;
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
                        fitter.passing_below(a, b, budget.min(below_ceiling))
                    } else {
                        fitter.passing_below(a, b, below_ceiling)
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
                return None;
            }
        }
        Some(prev)
    }

    /// The first pass: the layers breadth first, a candidate j joining layer m only when
    /// `admit(m, j)`, until the last candidate is reached, nothing is, the cap or the clock.
    fn first_pass<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        to_end: &ToEnd,
        admit: impl Fn(usize, usize) -> bool,
    ) -> FirstPass {
        let k = self.cand.len();
        let last = k - 1;
        let mut pass = FirstPass {
            layers: vec![vec![0]],
            reached: vec![false; k],
            first: vec![0usize; k],
            at_end: false,
            iterations: 0,
            termination: Termination::Converged,
        };
        pass.reached[0] = true;
        while !pass.at_end {
            let m = pass.layers.len();
            let frontier = pass.layers.last().map(Vec::as_slice).unwrap_or_default();
            if pass.iterations >= self.cap {
                pass.termination = Termination::IterationCap;
                break;
            }
            if fitter.out_of_time() {
                pass.termination = Termination::Timeout;
                break;
            }
            pass.iterations += frontier.len();
            if admit(m, last)
                && let Some(i) = self.nearest_passing(fitter, to_end, frontier, last)
            {
                pass.first[last] = i;
                pass.at_end = true;
                continue;
            }
            let mut next = Vec::new();
            let from = frontier[0] + 1;
            let to = (frontier[frontier.len() - 1] + self.window).min(last - 1);
            for j in from..=to {
                if pass.reached[j] || !admit(m, j) {
                    continue;
                }
                if fitter.out_of_time() {
                    pass.termination = Termination::Timeout;
                    break;
                }
                if let Some(i) = self.nearest_passing(fitter, to_end, frontier, j) {
                    pass.reached[j] = true;
                    pass.first[j] = i;
                    next.push(j);
                }
            }
            if next.is_empty() || pass.termination != Termination::Converged {
                break;
            }
            pass.layers.push(next);
        }
        pass
    }

    /// For each candidate, a lower bound on the segments of any decomposition from it to the
    /// last candidate whose segments all pass: its distance to the last candidate over the
    /// segments the corridor does not fail ([`CorridorTest`](crate::fitter::CorridorTest), a
    /// relaxation of passing: every segment that passes is among them), breadth first back from
    /// the end, up to `depth`.
    fn segments_to_end<S: PrimitiveSource + ?Sized>(
        &self,
        fitter: &mut Fitter<'_, S>,
        depth: usize,
    ) -> ToEnd {
        let k = self.cand.len();
        let Some(test) = fitter.corridor_test() else {
            // Nothing to screen with: every candidate at least one segment from the end.
            return ToEnd {
                exact: (0..k)
                    .map(|j| if j == k - 1 { 0 } else { usize::MAX })
                    .collect(),
                beyond: 1,
            };
        };
        let mut exact = vec![usize::MAX; k];
        exact[k - 1] = 0;
        let mut frontier = vec![k - 1];
        // The depth up to which every candidate's distance is known.
        let mut done = 0;
        for d in 1..=depth {
            let mut next = Vec::new();
            let from = frontier[0].saturating_sub(self.window);
            for i in from..frontier[frontier.len() - 1] {
                if exact[i] != usize::MAX {
                    continue;
                }
                if fitter.out_of_time() {
                    return ToEnd {
                        exact,
                        beyond: done + 1,
                    };
                }
                // Nearest first: the shortest segments are the likeliest to pass.
                let (a, window) = (self.cand[i], self.window);
                let reaches = frontier
                    .iter()
                    .filter(|&&j| i < j && j <= i + window)
                    .any(|&j| !test.fails(a, self.cand[j]));
                if reaches {
                    exact[i] = d;
                    next.push(i);
                }
            }
            done = d;
            if next.is_empty() {
                // No candidate is any nearer: the others are beyond every depth.
                return ToEnd {
                    exact,
                    beyond: usize::MAX,
                };
            }
            frontier = next;
        }
        ToEnd {
            exact,
            beyond: done + 1,
        }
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
        to_end: &ToEnd,
        frontier: &[usize],
        j: usize,
    ) -> Option<usize> {
        frontier
            .iter()
            .rev()
            .filter(|&&i| i < j)
            .take_while(|&&i| j <= i + self.window)
            .copied()
            .filter(|&i| to_end.may_link(i, j))
            .find(|&i| self.passes(fitter, i, j))
    }
}
