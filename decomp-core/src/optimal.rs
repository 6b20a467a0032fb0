//! The optimal strategy: the fewest segments such that every segment passes the stop test, and
//! among those the least total squared error.

use crate::fitter::Fitter;
use crate::layers::Layers;
#[cfg(test)]
use crate::layers::{Cost, better};
use crate::partition::Partition;
use crate::refine::{shift_pairs, shift_points_near};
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

/// Dynamic programme over candidate decomposition points, then local refinement.
///
/// Candidates are every `stride`-th sample (stride = ceil((n - 1) / CANDIDATES), so every sample
/// for n <= 121) and the last one. Over candidates c_0 = 0 < .. < c_K = n - 1,
///
/// cost(c_j) = min over i < j with [c_i, c_j] accepted of
///             (cost(c_i).segments + 1, cost(c_i).error + E[c_i, c_j]),
///
/// lexicographically, from cost(0) = (0, 0), where E[a, b] = sum over k = a..=b of
/// |p_k - x_hat_k|^2 is the segment's squared error (input units squared, both end samples
/// included, so a decomposition point counts in both its segments; plus the orientation's share
/// for a pose demonstration): the fewest segments, and among those the least total squared
/// error (over at most `WINDOW` candidates per segment beyond `ALL_PAIRS` candidates). Ties go
/// to the earliest predecessor: c_j keeps the first i that reaches its least cost, i scanned
/// upwards. A segment of two samples (a straight line through both) is always accepted,
/// so a solution exists. With stride > 1 the refined strategy's decomposition points are
/// candidates too (when all its segments pass), so the result never has more segments than
/// the refined one; each decomposition point of the solution is then moved within +-stride
/// samples to lower the error of its two segments ([`shift_points`](crate::refine)) without
/// failing the stop test.
///
/// The programme is solved layer by layer ([`Layers`]: the fewest segments breadth first,
/// then the least error over the candidates on a path of that many), with the same answer as
/// the programme row by row; knowing the refined reading, it leaves out the candidates on no
/// decomposition of as many segments and the partial decompositions costlier than it. An
/// iteration is one candidate expanded in its first pass; after `cap` of them the programme
/// stops, and the result reaches the last sample from the farthest candidate reached by one
/// segment that may fail (termination `IterationCap`).
pub(crate) struct Optimum {
    pub(crate) cap: usize,
}

impl Search for Optimum {
    fn search<S: PrimitiveSource + ?Sized>(&self, fitter: &mut Fitter<'_, S>) -> Run {
        let n = fitter.trajectory().len();
        let stride = (n - 1).div_ceil(CANDIDATES).max(1);
        let mut cand: Vec<usize> = (0..n - 1).step_by(stride).collect();
        cand.push(n - 1);
        let mut known = None;
        if stride > 1 {
            // The refined strategy's points join the candidates: when all its segments pass, the
            // programme can do no worse than it (its reading is one of the paths), whatever the
            // grid misses between candidates.
            let seed = RefinedLoop { cap: self.cap }.search(fitter);
            if seed.partition.fits().iter().all(|f| !f.needs_work) {
                cand.extend(seed.partition.points());
                cand.sort_unstable();
                cand.dedup();
                known = Some(seed.partition.points());
            }
        }
        let k = cand.len();
        let window = if k > ALL_PAIRS { WINDOW } else { k };
        let mut layers = Layers::new(&cand, window, self.cap);
        if let Some(points) = &known {
            layers = layers.knowing(points);
        }
        let (points, iterations, termination) = layers.solve(fitter);
        let points: Vec<usize> = points.iter().map(|&j| cand[j]).collect();
        let mut run = Run {
            partition: Partition::at(fitter, &points),
            history: vec![vec![0, n - 1]],
            iterations,
            termination,
        };
        run.record();
        if stride > 1 && termination == Termination::Converged {
            shift_points_near(fitter, &mut run.partition, stride);
            shift_pairs(fitter, &mut run.partition, 2);
            run.record();
        }
        run
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_sets::Bumps;
    use crate::{Alignment, PreparedSet, StopRule, Trajectory, Vec3};
    use rand::{RngExt, SeedableRng};

    /// A smooth random curve of `n` samples: a sum of three random sinusoids per coordinate.
    fn random_curve(rng: &mut rand_chacha::ChaCha8Rng, n: usize, dim: usize) -> Trajectory {
        let waves: Vec<[f64; 3]> = (0..3 * dim)
            .map(|_| {
                [
                    rng.random_range(0.2..1.5),
                    rng.random_range(0.5..4.0),
                    rng.random_range(0.0..6.3),
                ]
            })
            .collect();
        let points: Vec<Vec3> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                let mut p = Vec3::zeros();
                for (c, w) in waves.iter().enumerate() {
                    p[c / 3] += w[0] * (w[1] * t * std::f64::consts::TAU / 2.0 + w[2]).sin();
                }
                p
            })
            .collect();
        Trajectory::new(dim, points).unwrap()
    }

    /// The programme without any pruning: every pair of candidates fitted.
    fn unpruned<S: PrimitiveSource + ?Sized>(fitter: &mut Fitter<'_, S>) -> (Vec<usize>, Cost) {
        let n = fitter.trajectory().len();
        let mut cost: Vec<Cost> = vec![(usize::MAX, f64::INFINITY); n];
        let mut prev = vec![0usize; n];
        cost[0] = (0, 0.0);
        for i in 0..n - 1 {
            if cost[i].0 == usize::MAX {
                continue;
            }
            for j in i + 1..n {
                let f = fitter.fit(i, j);
                if j == i + 1 || !f.needs_work {
                    let c = (cost[i].0 + 1, cost[i].1 + f.cost());
                    if better(c, cost[j]) {
                        cost[j] = c;
                        prev[j] = i;
                    }
                }
            }
        }
        let mut points = vec![n - 1];
        while let Some(&j) = points.last()
            && j > 0
        {
            points.push(prev[j]);
        }
        points.reverse();
        (points, cost[n - 1])
    }

    /// On random curves in 2D and 3D, under every stop rule, with and without noise and mirror
    /// images, the pruned programme finds the unpruned one's decomposition points and cost.
    #[test]
    fn the_pruned_programme_finds_the_unpruned_optimum() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(28);
        let mut cases = 0;
        for dim in [2, 3] {
            for mirror in [false, true] {
                let set = Bumps {
                    height: 0.25,
                    mirror,
                };
                let prepared = PreparedSet::new(&set).unwrap();
                for rule in [StopRule::WITHIN, StopRule::Crossing, StopRule::Band] {
                    for noise in [0.0, 0.01] {
                        let n = rng.random_range(20..70);
                        let traj = random_curve(&mut rng, n, dim);
                        let brush = 0.05 * traj.extent();
                        let fitter = || {
                            Fitter::new(
                                &set,
                                &prepared,
                                &traj,
                                Alignment::Best,
                                &rule,
                                brush,
                                noise,
                            )
                        };
                        let run = Optimum { cap: usize::MAX }.search(&mut fitter());
                        let (points, cost) = unpruned(&mut fitter());
                        assert_eq!(run.partition.points(), points, "{dim}D {rule:?} {mirror}");
                        // Knowing a decomposition (as the refined reading is known where
                        // candidates are strided) prunes the candidates and the third pass but
                        // not the answer: the optimum itself (its total the ceiling, a tie),
                        // and every sample (the most segments).
                        let cand: Vec<usize> = (0..n).collect();
                        for known in [points.clone(), cand.clone()] {
                            let layers = Layers::new(&cand, n, usize::MAX).knowing(&known);
                            let (at, _, termination) = layers.solve(&mut fitter());
                            assert_eq!(termination, Termination::Converged);
                            let upper = known.len() - 1;
                            assert_eq!(at, points, "{dim}D {rule:?} {mirror} knowing {upper}");
                        }
                        let fits = run.partition.fits();
                        // The same sum, in the same order.
                        let total = fits.iter().fold(0.0, |e, f| e + f.cost());
                        assert_eq!((fits.len(), total), cost, "{dim}D {rule:?} {mirror}");
                        cases += 1;
                    }
                }
            }
        }
        assert_eq!(cases, 24);
    }

    /// A capped programme stops after its first layers and still reaches the end: from the
    /// farthest candidate reached, by the segments that first reached each.
    #[test]
    fn a_capped_programme_reaches_the_end_from_the_farthest_candidate() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let set = Bumps::PLAIN;
        let prepared = PreparedSet::new(&set).unwrap();
        let traj = random_curve(&mut rng, 90, 2);
        let brush = 0.02 * traj.extent();
        let fitter = || {
            Fitter::new(
                &set,
                &prepared,
                &traj,
                Alignment::Best,
                &StopRule::WITHIN,
                brush,
                0.0,
            )
        };
        let full = Optimum { cap: usize::MAX }.search(&mut fitter());
        assert_eq!(full.termination, Termination::Converged);
        assert!(
            full.partition.points().len() > 3,
            "{:?}",
            full.partition.points()
        );
        let capped = Optimum { cap: 2 }.search(&mut fitter());
        assert_eq!(capped.termination, Termination::IterationCap);
        let points = capped.partition.points();
        assert_eq!((points[0], points[points.len() - 1]), (0, 89));
        assert!(points.windows(2).all(|w| w[0] < w[1]), "{points:?}");
        // Every segment but the last was one that passed.
        let fits = capped.partition.fits();
        assert!(fits[..fits.len() - 1].iter().all(|f| !f.needs_work));
    }

    /// On short random curves, every set of decomposition points tried: among those whose
    /// segments all pass, the programme's has the fewest segments and, among the fewest, the
    /// least total squared error.
    #[test]
    fn the_programme_returns_the_most_faithful_of_the_fewest() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let set = Bumps::PLAIN;
        let prepared = PreparedSet::new(&set).unwrap();
        let mut ties = 0;
        for case in 0..12 {
            let n = rng.random_range(8..15);
            let traj = random_curve(&mut rng, n, 2 + case % 2);
            let brush = 0.03 * traj.extent();
            let mut fitter = Fitter::new(
                &set,
                &prepared,
                &traj,
                Alignment::Best,
                &StopRule::WITHIN,
                brush,
                0.0,
            );
            // The fewest segments, and the total errors of the decompositions with that many.
            let mut fewest = usize::MAX;
            let mut at_fewest = Vec::new();
            for inner in 0u32..1 << (n - 2) {
                let mut points = vec![0];
                points.extend((1..n - 1).filter(|k| inner & (1 << (k - 1)) != 0));
                points.push(n - 1);
                let mut total = 0.0;
                let mut passes = true;
                for w in points.windows(2) {
                    let f = fitter.fit(w[0], w[1]);
                    passes &= w[1] == w[0] + 1 || !f.needs_work;
                    total += f.cost();
                }
                let segments = points.len() - 1;
                if passes && segments <= fewest {
                    if segments < fewest {
                        (fewest, at_fewest) = (segments, Vec::new());
                    }
                    at_fewest.push(total);
                }
            }
            let least = at_fewest.iter().copied().fold(f64::INFINITY, f64::min);
            let run = Optimum { cap: usize::MAX }.search(&mut fitter);
            let fits = run.partition.fits();
            let total: f64 = fits.iter().map(|f| f.cost()).sum();
            assert_eq!(fits.len(), fewest, "case {case}");
            assert!(
                (total - least).abs() <= 1e-9 * least.max(1e-300),
                "case {case}: {total} against {least}"
            );
            ties += usize::from(at_fewest.len() > 1);
        }
        // The cases do choose among several decompositions of the fewest segments.
        assert!(ties > 0, "{ties}");
    }
}
