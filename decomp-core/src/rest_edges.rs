//! Where a movement leaves a rest and where it reaches the next one. A rest found by its
//! stillness (`rest.rs`) runs into the movements beside it: they start and end slower than the
//! noise can show, so the box of still samples holds their first and last tenth of a second or
//! so. A movement's end beside a rest is therefore a decomposition point like the others, placed
//! by the fit: within the outer half of the rest, where the movement's first (or last) segment
//! and the rest's still pose reproduce the samples with the least squared error.

use crate::clock::Clock;
use crate::rest::Rest;
use crate::{Decomposer, Decomposition, Options, PrimitiveSource, Result, Trajectory};

/// Steps of the first, even grid of candidate ends over a movement's reach into a rest; the
/// search then halves the step about the best.
pub const EDGE_GRID: usize = 8;

/// A movement between rests with its ends placed: samples `start..=end` and their reading.
pub(crate) struct PlacedMovement {
    pub start: usize,
    pub end: usize,
    pub result: Decomposition,
}

/// A rest's still pose (the mean of its samples) and the squared distances of samples to it.
struct StillPose {
    mean: Vec<f64>,
}

impl StillPose {
    fn of(trajectory: &Trajectory, rest: Rest) -> Self {
        let dim = trajectory.dim();
        let mut mean = vec![0.0; dim];
        for k in rest.start..=rest.end {
            mean.iter_mut()
                .zip(trajectory.sample(k))
                .for_each(|(m, x)| *m += x);
        }
        let count = (rest.end - rest.start + 1) as f64;
        mean.iter_mut().for_each(|m| *m /= count);
        StillPose { mean }
    }

    /// The squared error of reproducing samples `range` by the pose.
    fn sse(&self, trajectory: &Trajectory, range: std::ops::Range<usize>) -> f64 {
        range
            .map(|k| {
                trajectory
                    .sample(k)
                    .iter()
                    .zip(&self.mean)
                    .map(|(x, m)| (x - m) * (x - m))
                    .sum::<f64>()
            })
            .sum()
    }
}

/// The mean of a rest's samples: its still pose.
pub(crate) fn still_pose(trajectory: &Trajectory, rest: Rest) -> Vec<f64> {
    StillPose::of(trajectory, rest).mean
}

/// The squared error of a reading over all its samples.
fn sse(r: &Decomposition) -> f64 {
    r.rmse * r.rmse * r.samples() as f64
}

impl<S: PrimitiveSource + ?Sized> Decomposer<'_, S> {
    /// Reads the movement `from..=to` between the rests `before` (ending at `from`) and `after`
    /// (starting at `to`), either absent at the trajectory's ends, and places its ends: the
    /// movement may begin anywhere in the later half of `before` and end anywhere in the earlier
    /// half of `after`, and a rest may take up to a quarter of the movement where its samples
    /// lie within the rest's box (half-width 4 `noise`) about the rest's still pose. Without
    /// noise (`noise` 0) the rests' ends are exact and the first reading is kept. An end is
    /// scored by
    ///
    /// E = SSE of one primitive fitted between it and the other end + sum over the rest's
    /// samples beyond it of |x_k - m|^2 (m the rest's still pose),
    ///
    /// and two placements are tried beside the first reading:
    ///
    /// - when the first reading has more than one segment, its first and last segments' ends:
    ///   the start with the fitted stretch ending at the first segment's end, the end with it
    ///   starting at the last segment's start;
    /// - the whole movement as one primitive (a reading that the rests cut short often needs a
    ///   segment more than the movement has primitives): both ends moved together, then apart,
    ///   then the start, the end and the start again each on its own.
    ///
    /// The movement is read between each placement's ends (and one sample in where that
    /// reading ends in a segment of two samples beside a rest), and the reading with the fewest
    /// segments is kept, of those the one of least squared error over both rests' halves and
    /// the movement together (ties to the first reading).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn placed_movement(
        &self,
        trajectory: &Trajectory,
        from: usize,
        to: usize,
        before: Option<Rest>,
        after: Option<Rest>,
        options: &Options,
        noise: f64,
        clock: &Clock,
    ) -> Result<PlacedMovement> {
        let read =
            |a: usize, b: usize| self.solve(&trajectory.section(a, b), None, options, Some(clock));
        let first = read(from, to)?;
        let lo = before.map_or(from, |r| r.end - (r.end - r.start) / 2);
        let hi = after.map_or(to, |r| r.start + (r.end - r.start) / 2);
        // Without noise a rest is samples repeated exactly, and its ends are where the
        // movement stops: there is nothing to place.
        if (lo == from && hi == to) || noise <= 0.0 {
            return Ok(PlacedMovement {
                start: from,
                end: to,
                result: first,
            });
        }
        let pose_before = before.map(|r| StillPose::of(trajectory, r));
        let pose_after = after.map(|r| StillPose::of(trajectory, r));
        // A rest may also end later, or begin earlier, than its stillness said (a sample beyond
        // its box cut it short): its ends may move into the movement by up to a quarter of it,
        // over samples within the rest's box about its still pose.
        let inward = (to - from) / 4;
        let h = trajectory.rest_half_width(noise);
        let within = |pose: &StillPose, k: usize| {
            trajectory
                .sample(k)
                .iter()
                .zip(&pose.mean)
                .all(|(x, m)| (x - m).abs() <= h)
        };
        let (first_start, last_start) = match &pose_before {
            Some(pose) => {
                let mut s = from;
                while s < from + inward && within(pose, s + 1) {
                    s += 1;
                }
                (lo, s)
            }
            None => (from, from),
        };
        let (first_end, last_end) = match &pose_after {
            Some(pose) => {
                let mut e = to;
                while e > to - inward && within(pose, e - 1) {
                    e -= 1;
                }
                (e, hi)
            }
            None => (to, to),
        };
        // The squared error of the rests' samples from lo up to `s` and from `e` to hi.
        let still = |s: usize, e: usize| {
            pose_before
                .as_ref()
                .map_or(0.0, |p| p.sse(trajectory, lo..s))
                + pose_after
                    .as_ref()
                    .map_or(0.0, |p| p.sse(trajectory, e + 1..hi + 1))
        };
        let one = |a: usize, b: usize| -> Result<f64> {
            let piece = trajectory.section(a, b);
            Ok(sse(&self.solve(
                &piece,
                Some(&[0, b - a]),
                options,
                Some(clock),
            )?))
        };
        // The start of least error with the fitted stretch ending at `p`, the end likewise.
        let place_start = |p: usize| -> Result<usize> {
            let last = last_start.min(p.saturating_sub(1)).max(first_start);
            best(first_start, last, |s| Ok(one(s, p)? + still(s, hi)))
        };
        let place_end = |q: usize| -> Result<usize> {
            let first = first_end.max(q + 1).min(last_end);
            best(first, last_end, |e| Ok(one(q, e)? + still(lo, e)))
        };
        let segments = &first.segments;
        let mut placements = Vec::with_capacity(2);
        if segments.len() > 1 {
            let start = place_start(from + segments[0].end)?;
            let end = place_end(from + segments[segments.len() - 1].start)?;
            placements.push((start, end));
        }
        // The whole movement as one primitive: the ends moved together (the rests cut it
        // early or late alike), then apart (they cut both ends short, or long, alike), then
        // each on its own.
        let whole = |s: usize, e: usize| -> Result<f64> { Ok(one(s, e)? + still(s, e)) };
        let back = (from - first_start).min(to - first_end);
        let ahead = (last_start - from).min(last_end - to);
        let t = best(0, back + ahead, |t| whole(from + t - back, to + t - back))?;
        let (from_t, to_t) = (from + t - back, to + t - back);
        let apart = (from_t - first_start).min(last_end - to_t);
        let together = (last_start.saturating_sub(from_t)).min(to_t.saturating_sub(first_end));
        let d = best(0, apart + together, |d| {
            whole(from_t + together - d, to_t - together + d)
        })?;
        let end = to_t - together + d;
        let start = place_start(end)?;
        let end = place_end(start)?;
        placements.push((place_start(end)?, end));
        let cost = |r: &Decomposition, s: usize, e: usize| (r.segments.len(), sse(r) + still(s, e));
        let mut kept = PlacedMovement {
            start: from,
            end: to,
            result: first,
        };
        let mut kept_cost = cost(&kept.result, from, to);
        let mut k = 0;
        while k < placements.len() {
            let (start, end) = placements[k];
            k += 1;
            if (start, end) == (kept.start, kept.end) {
                continue;
            }
            let result = read(start, end)?;
            // A segment of two samples at an end beside a rest draws no movement: the end one
            // sample in is tried too (the search weighs squared errors, the stop test the
            // largest, and one sample can tip it).
            if let (Some(a), Some(b)) = (result.segments.first(), result.segments.last())
                && result.segments.len() > 1
                && placements.len() < 8
            {
                if a.end - a.start == 1 && pose_before.is_some() {
                    placements.push((start + 1, end));
                }
                if b.end - b.start == 1 && pose_after.is_some() {
                    placements.push((start, end - 1));
                }
            }
            let c = cost(&result, start, end);
            if c.0 < kept_cost.0 || (c.0 == kept_cost.0 && c.1 < kept_cost.1) {
                kept = PlacedMovement { start, end, result };
                kept_cost = c;
            }
        }
        Ok(kept)
    }
}

/// The candidate of `lo..=hi` of least `cost`: the best of an even grid of [`EDGE_GRID`] + 1
/// points, then, with the step halved until it is one sample, the best of it and its two
/// neighbours at the step (ties to the earlier candidate).
fn best(lo: usize, hi: usize, mut cost: impl FnMut(usize) -> Result<f64>) -> Result<usize> {
    let mut tried: Vec<(usize, f64)> = Vec::new();
    let mut at = |c: usize, tried: &mut Vec<(usize, f64)>| -> Result<f64> {
        if let Some(&(_, e)) = tried.iter().find(|&&(k, _)| k == c) {
            return Ok(e);
        }
        let e = cost(c)?;
        tried.push((c, e));
        Ok(e)
    };
    let mut step = (hi - lo).div_ceil(EDGE_GRID).max(1);
    let (mut centre, mut least) = (lo, f64::INFINITY);
    let mut c = lo;
    loop {
        let e = at(c, &mut tried)?;
        if e < least {
            (centre, least) = (c, e);
        }
        if c >= hi {
            break;
        }
        c = (c + step).min(hi);
    }
    while step > 1 {
        step = step.div_ceil(2);
        let here = centre;
        for c in [here.saturating_sub(step).max(lo), (here + step).min(hi)] {
            let e = at(c, &mut tried)?;
            if e < least || (e == least && c < centre) {
                (centre, least) = (c, e);
            }
        }
        if step == 1 {
            break;
        }
    }
    Ok(centre)
}

#[cfg(test)]
mod tests {
    use super::best;

    #[test]
    fn the_best_edge_is_found_between_grid_points() {
        // A cost with its least value off the grid of 0, 7, 14, ...
        let at = best(0, 100, |c| Ok((c as f64 - 38.0).powi(2))).unwrap();
        assert_eq!(at, 38);
        assert_eq!(best(5, 5, |_| Ok(1.0)).unwrap(), 5);
        // Ties go to the earlier candidate.
        assert_eq!(best(0, 10, |_| Ok(0.0)).unwrap(), 0);
    }
}
