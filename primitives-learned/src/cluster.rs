//! Clustering segment shapes: k-means++ under the chord-frame shape distance, with mirror images
//! optionally folded together.

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A shape: chord-frame points at uniform normalised times, flattened (x, y[, z] per point).
pub(crate) type Shape = Vec<f64>;

/// The squared distance between two shapes: sum over points of |a_k - b_k|^2.
pub(crate) fn distance2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// How shapes are compared: as they are, or with a shape and its mirror image about the chord
/// (2D: y negated, as `ChordFrame::mirror` reflects) taken as one, the distance being the smaller
/// of the two.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Fold {
    mirror: bool,
    dim: usize,
}

impl Fold {
    /// Folds mirror images together when `mirror` (then `dim` must be 2).
    pub(crate) fn new(mirror: bool, dim: usize) -> Self {
        Fold { mirror, dim }
    }

    /// The squared distance from `s` to `c`, and whether it is `s`'s mirror image that is that
    /// close.
    pub(crate) fn distance2(&self, s: &[f64], c: &[f64]) -> (f64, bool) {
        if !self.mirror {
            return (distance2(s, c), false);
        }
        let (mut plain, mut flipped) = (0.0, 0.0);
        for (p, q) in s.chunks_exact(self.dim).zip(c.chunks_exact(self.dim)) {
            let dx = (p[0] - q[0]).powi(2);
            plain += dx + (p[1] - q[1]).powi(2);
            flipped += dx + (p[1] + q[1]).powi(2);
        }
        if flipped < plain {
            (flipped, true)
        } else {
            (plain, false)
        }
    }

    /// Adds `s` (its mirror image when `flip`) to `sum`.
    fn accumulate(&self, sum: &mut [f64], s: &[f64], flip: bool) {
        for (k, (a, b)) in sum.iter_mut().zip(s).enumerate() {
            *a += if flip && k % self.dim == 1 { -b } else { *b };
        }
    }

    /// The mean of `shapes`, each turned (when folding) to the side nearer the mean: oriented
    /// towards the first shape, then once more towards that mean. `None` when there is none.
    pub(crate) fn mean(&self, shapes: &[Shape]) -> Option<Shape> {
        let mut mean = shapes.first()?.clone();
        for _ in 0..2 {
            let mut sum = vec![0.0; mean.len()];
            for s in shapes {
                let flip = self.distance2(s, &mean).1;
                self.accumulate(&mut sum, s, flip);
            }
            mean = sum.into_iter().map(|v| v / shapes.len() as f64).collect();
            if !self.mirror {
                break;
            }
        }
        Some(mean)
    }
}

/// k-means++ with `restarts` seeded restarts (ChaCha8 from `seed`): the `k` centres with the
/// least within-cluster error under `fold`'s distance. Empty when `shapes` is.
pub(crate) fn kmeans(
    shapes: &[Shape],
    k: usize,
    seed: u64,
    restarts: usize,
    fold: Fold,
) -> Vec<Shape> {
    if shapes.is_empty() || k == 0 {
        return vec![];
    }
    let d = |s: &[f64], c: &[f64]| fold.distance2(s, c).0;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut best: Option<(f64, Vec<Shape>)> = None;
    for _ in 0..restarts.max(1) {
        // k-means++ seeding: each next centre drawn with probability proportional to its
        // squared distance from the nearest chosen one.
        let mut centres = vec![shapes[rng.random_range(0..shapes.len())].clone()];
        let mut nearest: Vec<f64> = shapes.iter().map(|s| d(s, &centres[0])).collect();
        while centres.len() < k {
            let total: f64 = nearest.iter().sum();
            let pick = if total > 0.0 {
                let mut r = rng.random_range(0.0..total);
                nearest
                    .iter()
                    .position(|&d| {
                        r -= d;
                        r < 0.0
                    })
                    .unwrap_or(shapes.len() - 1)
            } else {
                rng.random_range(0..shapes.len())
            };
            centres.push(shapes[pick].clone());
            for (n, s) in nearest.iter_mut().zip(shapes) {
                *n = n.min(d(s, &centres[centres.len() - 1]));
            }
        }
        // Lloyd iterations; each shape joins the nearest centre on its nearer side.
        let mut assign = vec![(usize::MAX, false); shapes.len()];
        for _ in 0..100 {
            let mut changed = false;
            for (a, s) in assign.iter_mut().zip(shapes) {
                let (c, (_, flip)) = (0..k)
                    .map(|i| (i, fold.distance2(s, &centres[i])))
                    .min_by(|x, y| x.1.0.total_cmp(&y.1.0))
                    .unwrap_or((0, (0.0, false)));
                changed |= *a != (c, flip);
                *a = (c, flip);
            }
            if !changed {
                break;
            }
            let len = shapes[0].len();
            let mut sums = vec![vec![0.0; len]; k];
            let mut counts = vec![0usize; k];
            for (&(c, flip), s) in assign.iter().zip(shapes) {
                fold.accumulate(&mut sums[c], s, flip);
                counts[c] += 1;
            }
            for i in 0..k {
                if counts[i] > 0 {
                    centres[i] = sums[i].iter().map(|v| v / counts[i] as f64).collect();
                }
            }
        }
        let error: f64 = assign
            .iter()
            .zip(shapes)
            .map(|(&(c, _), s)| d(s, &centres[c]))
            .sum();
        if best.as_ref().is_none_or(|(e, _)| error < *e) {
            best = Some((error, centres));
        }
    }
    best.map(|(_, c)| c).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bump(h: f64) -> Shape {
        (0..9)
            .flat_map(|k| {
                let u = k as f64 / 8.0;
                [u, h * (std::f64::consts::PI * u).sin()]
            })
            .collect()
    }

    #[test]
    fn folded_distance_takes_the_nearer_side() {
        let fold = Fold::new(true, 2);
        let (d, flip) = fold.distance2(&bump(-0.3), &bump(0.3));
        assert!(d < 1e-24 && flip);
        let (d, flip) = Fold::new(false, 2).distance2(&bump(-0.3), &bump(0.3));
        assert!(d > 0.1 && !flip);
    }

    #[test]
    fn mirror_images_share_a_cluster_when_folded() {
        // Two shapes and their mirror images: folded, two clusters hold one shape each, both
        // sides averaged into one (no flattening towards the chord).
        let shapes: Vec<Shape> = [0.3, -0.3, 0.31, -0.31, 0.05, -0.05, 0.06, -0.06]
            .iter()
            .map(|&h| bump(h))
            .collect();
        let centres = kmeans(&shapes, 2, 1, 4, Fold::new(true, 2));
        let mut heights: Vec<f64> = centres.iter().map(|c| c[9].abs()).collect();
        heights.sort_by(f64::total_cmp);
        assert!((heights[0] - 0.055).abs() < 1e-9, "{heights:?}");
        assert!((heights[1] - 0.305).abs() < 1e-9, "{heights:?}");
        // Unfolded, a cluster mixes a shape with its mirror image or splits by side.
        let centres = kmeans(&shapes, 2, 1, 4, Fold::new(false, 2));
        assert!(centres.iter().all(|c| c[9].abs() > 0.1), "{centres:?}");
    }

    #[test]
    fn fold_mean_turns_every_shape_to_one_side() {
        let fold = Fold::new(true, 2);
        let mean = fold.mean(&[bump(0.2), bump(-0.2), bump(0.4)]).unwrap();
        assert!((mean[9].abs() - (0.8 / 3.0) * (std::f64::consts::PI * 0.5).sin()).abs() < 1e-12);
        assert!(fold.mean(&[]).is_none());
    }
}
