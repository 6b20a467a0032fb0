//! Runs of samples in bounding balls: many samples tested against a box at once.

use crate::{Trajectory, Vec3};

/// Samples per ball.
pub(super) const RUN: usize = 16;

/// A ball around each run of `RUN` consecutive samples (samples RUN i .. RUN (i + 1), the last
/// run possibly shorter): its centre, the middle of the run's bounding box, and its radius, the
/// largest distance of a sample of the run from the centre, enlarged by a relative 1e-12 so that
/// every sample lies within it despite rounding.
///
/// A test that a point lies inside a convex region can be answered for a whole run when its
/// ball lies inside, one test instead of `RUN`; only runs whose ball crosses the region's border
/// are tested sample by sample.
#[derive(Debug, Clone, Default)]
pub(super) struct SampleBalls {
    balls: Vec<(Vec3, f64)>,
}

impl SampleBalls {
    /// The balls of a trajectory's runs (of its first three coordinates).
    pub(super) fn of(traj: &Trajectory) -> Self {
        let balls = traj
            .points()
            .chunks(RUN)
            .map(|run| {
                let mut lo = run[0];
                let mut hi = run[0];
                for p in run {
                    lo = lo.inf(p);
                    hi = hi.sup(p);
                }
                let centre = (lo + hi) / 2.0;
                let radius = run.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
                (centre, radius * (1.0 + 1e-12) + 1e-300)
            })
            .collect();
        SampleBalls { balls }
    }

    /// The ball of the run that starts at sample `RUN i`.
    #[inline]
    pub(super) fn ball(&self, i: usize) -> (Vec3, f64) {
        self.balls[i]
    }
}
