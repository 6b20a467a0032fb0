//! Rests: stretches where a demonstration stays still, within its measurement noise, for a
//! while (a robot arm holding a pose, a pen pausing). A rest is no movement, so no primitive
//! is fitted to it: the solver reads the movements between rests and marks each rest as a
//! segment of its own ([`Segment::rest`]).

use std::collections::VecDeque;

use serde::{Deserialize, Serialize};

use crate::clock::Clock;
use crate::decomposer::{Assembled, Resolved};
use crate::{
    Anchors, Brush, Decomposer, Decomposition, Error, Options, PrimitiveSource, Result, Segment,
    SegmentKind, Termination, Trajectory, Vec3,
};

/// Half-width of a rest's box in noise standard deviations: a rest's samples lie in an
/// axis-aligned box of side at most 2 `REST_NOISE` sigma. The largest of 10^4 normal samples is
/// about 3.9 sigma from their mean, so a still stretch of up to that many samples fits.
pub const REST_NOISE: f64 = 4.0;

/// Default largest variance of a rest's samples about their mean, in noise variances (sigma^2
/// per coordinate, [`RestRule::variance`]): a still stretch of m samples has s^2 / sigma^2
/// near 1 (chi-square with (m - 1) dim degrees of freedom over those; above 1.5 for m = 50 in
/// 2D once in a thousand), while a slow movement that stays in the box adds the variance of its
/// own trend. Chosen by measurement (`docs/algorithm.md`, Section 15).
pub const REST_VARIANCE: f64 = 1.5;

/// Smallest half-width of a rest's box, as a fraction of the trajectory's bounding-box diagonal:
/// for exact data (sigma 0) only repeated samples, up to rounding, are still.
const REST_FLOOR: f64 = 1e-9;

/// How a rest is recognised: samples that stay within a box of side 2 [`REST_NOISE`] sigma
/// (sigma the measurement noise per coordinate, [`Trajectory::noise_sigma`] or the one given),
/// scatter about their mean by at most `variance` sigma^2 per coordinate, and last at least
/// `min_seconds` (a trajectory with times) or `min_samples` (one without).
///
/// ```
/// use decomp_core::RestRule;
/// let rule = RestRule::default();
/// assert_eq!((rule.min_seconds, rule.min_samples, rule.variance), (0.25, 50, 1.5));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct RestRule {
    /// Shortest rest of a trajectory with times, seconds (> 0).
    pub min_seconds: f64,
    /// Shortest rest of a trajectory without times, samples (at least 2).
    pub min_samples: usize,
    /// Largest variance of a rest's samples about their mean, in sigma^2 per coordinate (> 0;
    /// default [`REST_VARIANCE`]).
    pub variance: f64,
}

impl Default for RestRule {
    /// 0.25 s, or 50 samples (0.25 s at 200 Hz, the UCI characters' rate); [`REST_VARIANCE`].
    fn default() -> Self {
        RestRule {
            min_seconds: 0.25,
            min_samples: 50,
            variance: REST_VARIANCE,
        }
    }
}

impl RestRule {
    /// Checks the rule: a finite positive duration and variance, and at least 2 samples.
    pub fn validate(&self) -> Result<()> {
        if !(self.variance.is_finite() && self.variance > 0.0) {
            return Err(Error::InvalidOption {
                name: "rests",
                message: format!(
                    "a rest's variance must be a positive number of sigma^2, got {}",
                    self.variance
                ),
            });
        }
        if !(self.min_seconds.is_finite() && self.min_seconds > 0.0) {
            return Err(Error::InvalidOption {
                name: "rests",
                message: format!(
                    "the shortest rest must be a positive number of seconds, got {}",
                    self.min_seconds
                ),
            });
        }
        if self.min_samples < 2 {
            return Err(Error::InvalidOption {
                name: "rests",
                message: format!(
                    "the shortest rest must be at least 2 samples, got {}",
                    self.min_samples
                ),
            });
        }
        Ok(())
    }
}

impl RestRule {
    /// Reads a rule as the command line writes it: `off` (no rests: `None`), or seconds with
    /// an `s` and/or a number of samples, comma-separated (`0.5s`, `80`, `0.5s,80`); what is
    /// not given keeps its default. The rule is validated.
    ///
    /// ```
    /// use decomp_core::RestRule;
    /// let rule = RestRule::parse("0.5s,80")?.unwrap();
    /// assert_eq!((rule.min_seconds, rule.min_samples), (0.5, 80));
    /// assert_eq!(RestRule::parse("off")?, None);
    /// assert!(RestRule::parse("soon").is_err());
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn parse(text: &str) -> Result<Option<RestRule>> {
        let text = text.trim();
        if text.eq_ignore_ascii_case("off") {
            return Ok(None);
        }
        let fail = || Error::InvalidOption {
            name: "rests",
            message: format!(
                "expected `off`, seconds with an `s` (0.5s), a number of samples (80) or both \
                 (0.5s,80), got `{text}`"
            ),
        };
        let mut rule = RestRule::default();
        for part in text.split(',').map(str::trim) {
            if let Some(seconds) = part.strip_suffix('s') {
                rule.min_seconds = seconds.trim().parse().map_err(|_| fail())?;
            } else {
                rule.min_samples = part.parse().map_err(|_| fail())?;
            }
        }
        rule.validate()?;
        Ok(Some(rule))
    }
}

/// A rest: samples `start..=end` of a trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rest {
    /// First sample.
    pub start: usize,
    /// Last sample.
    pub end: usize,
}

/// Running minimum and maximum of one coordinate over a sliding window (monotone queues).
#[derive(Default)]
struct Extremes {
    low: VecDeque<usize>,
    high: VecDeque<usize>,
}

impl Extremes {
    fn push(&mut self, k: usize, v: &impl Fn(usize) -> f64) {
        while self.low.back().is_some_and(|&j| v(j) >= v(k)) {
            self.low.pop_back();
        }
        self.low.push_back(k);
        while self.high.back().is_some_and(|&j| v(j) <= v(k)) {
            self.high.pop_back();
        }
        self.high.push_back(k);
    }

    fn drop_before(&mut self, a: usize) {
        while self.low.front().is_some_and(|&j| j < a) {
            self.low.pop_front();
        }
        while self.high.front().is_some_and(|&j| j < a) {
            self.high.pop_front();
        }
    }

    fn range(&self, v: &impl Fn(usize) -> f64) -> f64 {
        match (self.low.front(), self.high.front()) {
            (Some(&l), Some(&h)) => v(h) - v(l),
            _ => 0.0,
        }
    }
}

impl Trajectory {
    /// The rests of this trajectory under `rule`, for measurement noise `sigma` per coordinate,
    /// in order and disjoint, with movement between any two (two still stretches that meet or
    /// touch - a pause whose samples shift once by more than the box, as an arm settling - are
    /// one rest).
    ///
    /// Scanning from the start, a rest is the longest stretch from the earliest sample whose
    /// samples fit a box of side 2 h, h = max([`REST_NOISE`] sigma, 10^-9 of the bounding-box
    /// diagonal), whose variance about their mean is at most [`RestRule::variance`] dim sigma^2 (a drift
    /// inside the box is movement), and that lasts long enough; the scan goes on after it. Work O(n): each sample enters and leaves the window once.
    ///
    /// ```
    /// use decomp_core::{RestRule, Trajectory};
    /// // Up a line, 60 samples still, on along the line.
    /// let mut pts: Vec<[f64; 2]> = (0..20).map(|k| [k as f64, 0.0]).collect();
    /// pts.extend(std::iter::repeat_n([19.0, 0.0], 60));
    /// pts.extend((20..40).map(|k| [k as f64, 0.0]));
    /// let rests = Trajectory::from_xy(&pts)?.rests(&RestRule::default(), 0.0);
    /// assert_eq!((rests.len(), rests[0].start, rests[0].end), (1, 19, 79));
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn rests(&self, rule: &RestRule, sigma: f64) -> Vec<Rest> {
        let n = self.len();
        let diagonal = self.extent();
        // Prefix sums lose about 1e-16 of diagonal^2 to rounding; a variance below 1e-12 of it is
        // none (the box test alone decides for exact data).
        let rounding = 1e-12 * diagonal * diagonal;
        let h = self.rest_half_width(sigma);
        let long = |a: usize, b: usize| match self.times() {
            Some(t) => b > a && t[b] - t[a] >= rule.min_seconds,
            None => b + 1 >= a + rule.min_samples.max(2),
        };
        let dim = self.dim();
        let coord = |c: usize| move |k: usize| self.sample(k)[c];
        let values: Vec<_> = (0..dim).map(coord).collect();
        let mut windows: Vec<Extremes> = (0..dim).map(|_| Extremes::default()).collect();
        let fits = |w: &[Extremes]| w.iter().zip(&values).all(|(e, v)| e.range(v) <= 2.0 * h);
        // Prefix sums of the samples (about the first) and of their squares: a window's variance
        // in O(1). Row k of `sum` is sum[k * dim..(k + 1) * dim].
        let origin = self.sample(0);
        let mut sum = vec![0.0; (n + 1) * dim];
        let mut squares = vec![0.0; n + 1];
        for k in 0..n {
            let mut square = 0.0;
            for (c, (p, o)) in self.sample(k).iter().zip(origin).enumerate() {
                let d = p - o;
                sum[(k + 1) * dim + c] = sum[k * dim + c] + d;
                square += d * d;
            }
            squares[k + 1] = squares[k] + square;
        }
        let still = |a: usize, b: usize| {
            let m = (b - a + 1) as f64;
            let mean_squared: f64 = (0..dim)
                .map(|c| ((sum[(b + 1) * dim + c] - sum[a * dim + c]) / m).powi(2))
                .sum();
            let variance = ((squares[b + 1] - squares[a]) / m - mean_squared).max(0.0);
            variance <= rule.variance * dim as f64 * sigma.max(0.0).powi(2) + rounding
        };
        let mut rests = Vec::new();
        let mut a = 0;
        for b in 0..n {
            for (w, v) in windows.iter_mut().zip(&values) {
                w.push(b, v);
            }
            // [a, b - 1] fits; move a until [a, b] does ([b, b] always does).
            while !fits(&windows) {
                if long(a, b - 1) && still(a, b - 1) {
                    rests.push(Rest {
                        start: a,
                        end: b - 1,
                    });
                    a = b - 1;
                } else {
                    a += 1;
                }
                for w in &mut windows {
                    w.drop_before(a);
                }
            }
        }
        if long(a, n - 1) && still(a, n - 1) {
            rests.push(Rest {
                start: a,
                end: n - 1,
            });
        }
        // Neighbouring rests (the second starting on the first's last sample or the one after,
        // with no movement between) are one.
        let mut merged: Vec<Rest> = Vec::with_capacity(rests.len());
        for r in rests {
            match merged.last_mut() {
                Some(last) if r.start <= last.end + 1 => last.end = r.end,
                _ => merged.push(r),
            }
        }
        merged
    }

    /// Samples `start..=end` (at least two) as a trajectory of their own, with their times.
    /// The half-width h of a rest's box: [`REST_NOISE`] sigma, at least [`REST_FLOOR`] of the
    /// bounding box's diagonal.
    pub(crate) fn rest_half_width(&self, sigma: f64) -> f64 {
        (REST_NOISE * sigma.max(0.0)).max(REST_FLOOR * self.extent())
    }

    pub(crate) fn section(&self, start: usize, end: usize) -> Trajectory {
        let idx: Vec<usize> = (start..=end).collect();
        let section = self.pick(&idx);
        match self.orientations() {
            Some(o) => section
                .with_orientations(o.section(start, end))
                .expect("a section has an orientation per sample"),
            None => section,
        }
    }
}

/// A movement between rests, decomposed: its first sample in the whole trajectory.
struct Movement {
    start: usize,
    result: Decomposition,
}

impl<S: PrimitiveSource + ?Sized> Decomposer<'_, S> {
    /// Decomposes `trajectory` around its `rests`: every movement between them under `options`
    /// with the brush and noise of the whole trajectory, the rests as segments of their own.
    /// A rest is reproduced by the mean of its samples (the still pose), its first and last
    /// sample by the ends of the movements beside it (the samples themselves where there is
    /// none), so the reproduction stays continuous at every decomposition point. With `given`
    /// decomposition points, each movement is read at those inside it (one segment where there
    /// are none) instead of searched.
    pub(crate) fn around_rests(
        &self,
        trajectory: &Trajectory,
        rests: &[Rest],
        options: &Options,
        resolved: &Resolved<'_>,
        clock: &Clock,
        given: Option<&[usize]>,
    ) -> Result<Decomposition> {
        let (brush, noise) = (resolved.brush, resolved.noise);
        let piece_options = Options {
            brush: Brush::Width(brush),
            noise: Some(noise),
            precision: Some(resolved.precision),
            rests: None,
            ..*options
        };
        let n = trajectory.len();
        // Movements: the stretches between rests (sharing their end samples with them). Without
        // given points, each movement's ends are placed in the rests beside it where it fits
        // best (`rest_edges.rs`), and the rests give up those samples.
        let mut rests: Vec<Rest> = rests.to_vec();
        if given.is_none()
            && let Some(rule) = &options.rests
        {
            still_ends(trajectory, &mut rests, rule, noise);
        }
        let mut movements = Vec::new();
        let mut from = 0;
        for i in 0..=rests.len() {
            let to = rests.get(i).map_or(n - 1, |r| r.start);
            if to > from {
                let before = i.checked_sub(1).map(|j| rests[j]);
                let after = rests.get(i).copied();
                match given {
                    Some(p) => {
                        // The given points inside the movement, counted from its first sample.
                        let inner = p.iter().filter(|&&k| k > from && k < to);
                        let mut points: Vec<usize> =
                            std::iter::once(0).chain(inner.map(|k| k - from)).collect();
                        points.push(to - from);
                        let piece = trajectory.section(from, to);
                        movements.push(Movement {
                            start: from,
                            result: self.solve(
                                &piece,
                                Some(&points),
                                &piece_options,
                                Some(clock),
                            )?,
                        });
                    }
                    None => {
                        let placed = self.placed_movement(
                            trajectory,
                            from,
                            to,
                            before,
                            after,
                            &piece_options,
                            noise,
                            clock,
                        )?;
                        if i > 0 {
                            rests[i - 1].end = placed.start;
                        }
                        if i < rests.len() {
                            rests[i].start = placed.end;
                        }
                        movements.push(Movement {
                            start: placed.start,
                            result: placed.result,
                        });
                    }
                }
            }
            from = rests.get(i).map_or(n - 1, |r| r.end);
        }
        let rests = &rests[..];
        let mut segments: Vec<Segment> = Vec::new();
        // The reproduction, row after row: three numbers a sample in 2D and 3D (a `Vec3`), D
        // in D >= 4 dimensions.
        let wide = trajectory.is_wide();
        let width = if wide { trajectory.dim() } else { 3 };
        let sample = |k: usize| -> &[f64] {
            if wide {
                trajectory.sample(k)
            } else {
                trajectory.points()[k].as_slice()
            }
        };
        let mut rows = vec![0.0; n * width];
        let mut iterations = 0;
        let mut termination = Termination::Converged;
        // Least-squares anchors when any movement kept them.
        let mut anchors = Anchors::Samples;
        for m in &movements {
            for s in &m.result.segments {
                let mut s = s.clone();
                s.start += m.start;
                s.end += m.start;
                if let Some(o) = &mut s.orientation {
                    o.worst += m.start;
                }
                segments.push(s);
            }
            let piece = &mut rows[m.start * width..(m.start + m.result.samples()) * width];
            if wide {
                piece.copy_from_slice(&m.result.reproduction_nd);
            } else {
                for (row, p) in piece.chunks_exact_mut(3).zip(&m.result.reproduction) {
                    row.copy_from_slice(p.as_slice());
                }
            }
            iterations += m.result.iterations;
            if termination == Termination::Converged {
                termination = m.result.termination;
            }
            if m.result.anchors == Anchors::LeastSquares {
                anchors = Anchors::LeastSquares;
            }
        }
        for r in rests {
            // The ends of the neighbouring movements, or the samples where none is.
            let before = movements
                .iter()
                .any(|m| m.start + m.result.samples() - 1 == r.start);
            let after = movements.iter().any(|m| m.start == r.end);
            let row = |k: usize| k * width..(k + 1) * width;
            if !before {
                rows[row(r.start)].copy_from_slice(sample(r.start));
            }
            if !after {
                rows[row(r.end)].copy_from_slice(sample(r.end));
            }
            // Inside, the still pose: the mean of the rest's samples.
            let mut mean = vec![0.0; width];
            for k in r.start..=r.end {
                mean.iter_mut().zip(sample(k)).for_each(|(m, x)| *m += x);
            }
            let count = (r.end - r.start + 1) as f64;
            mean.iter_mut().for_each(|m| *m /= count);
            for k in r.start + 1..r.end {
                rows[row(k)].copy_from_slice(&mean);
            }
            let mut s = Segment::unfitted(r.start, r.end, SegmentKind::Rest);
            s.measure_by(trajectory.dim(), |k| squared(sample(k), &rows[row(k)]));
            segments.push(s);
        }
        segments.sort_by_key(|s| s.start);
        let sse: f64 = (0..n)
            .map(|k| squared(sample(k), &rows[k * width..(k + 1) * width]))
            .sum();
        let reproduction: Vec<Vec3> = rows
            .chunks_exact(width)
            .map(|r| Vec3::new(r[0], r[1], r[2]))
            .collect();
        let reproduction_nd = if wide { rows } else { Vec::new() };
        let history = history(n, rests, &movements);
        Ok(resolved.decomposition(
            self.source().name(),
            options.strategy,
            Assembled {
                anchors,
                dim: trajectory.dim(),
                segments,
                reproduction,
                reproduction_nd,
                history,
                iterations,
                termination,
                sse,
            },
        ))
    }
}

/// The decomposition points after each step: one segment (as every history starts), the rests'
/// ends, then each movement's steps in turn, the movements before it at their final points.
fn history(n: usize, rests: &[Rest], movements: &[Movement]) -> Vec<Vec<usize>> {
    let mut fixed: Vec<usize> = vec![0, n - 1];
    fixed.extend(rests.iter().flat_map(|r| [r.start, r.end]));
    let points = |done: usize, current: Option<&[usize]>| {
        let mut p = fixed.clone();
        for (i, m) in movements.iter().enumerate() {
            let own = if i < done {
                m.result.decomposition_points()
            } else if i == done {
                current.map_or_else(Vec::new, <[usize]>::to_vec)
            } else {
                Vec::new()
            };
            p.extend(own.iter().map(|k| k + m.start));
        }
        p.sort_unstable();
        p.dedup();
        p
    };
    let mut out = vec![vec![0, n - 1], points(0, None)];
    out.dedup();
    for (i, m) in movements.iter().enumerate() {
        for step in m.result.history.iter().skip(1) {
            out.push(points(i, Some(step)));
        }
    }
    out
}

/// |a - b|^2, summed coordinate by coordinate in order (as `Vec3::norm_squared` sums).
/// Extends the first rest back to the trajectory's first sample, and the last rest on to its
/// last, when the samples between are as still about the rest's pose as a rest's samples are
/// about their mean (at most [`RestRule::variance`] sigma^2 per coordinate): a sample beyond the
/// box cut the rest short of the end, and the few samples left are no movement.
fn still_ends(trajectory: &Trajectory, rests: &mut [Rest], rule: &RestRule, sigma: f64) {
    let n = trajectory.len();
    let dim = trajectory.dim() as f64;
    let still = |rest: Rest, range: std::ops::Range<usize>| {
        let count = range.len();
        if count == 0 {
            return false;
        }
        let pose = crate::rest_edges::still_pose(trajectory, rest);
        let sse: f64 = range.map(|k| squared(trajectory.sample(k), &pose)).sum();
        sse <= rule.variance * sigma * sigma * dim * count as f64
    };
    if let Some(first) = rests.first().copied()
        && first.start > 0
        && still(first, 0..first.start)
    {
        rests[0].start = 0;
    }
    if let Some(last) = rests.last().copied()
        && last.end < n - 1
        && still(last, last.end + 1..n)
    {
        let k = rests.len() - 1;
        rests[k].end = n - 1;
    }
}

fn squared(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0, |acc, (a, b)| acc + (a - b) * (a - b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line_with_pause(pause: usize, jitter: f64) -> Trajectory {
        let mut pts: Vec<[f64; 2]> = (0..40).map(|k| [k as f64 / 10.0, 0.0]).collect();
        pts.extend((0..pause).map(|k| {
            let j = if k % 2 == 0 { jitter } else { -jitter };
            [3.9 + j, j]
        }));
        pts.extend((40..80).map(|k| [k as f64 / 10.0, (k - 40) as f64 / 10.0]));
        Trajectory::from_xy(&pts).unwrap()
    }

    #[test]
    fn a_pause_shorter_than_the_rule_is_no_rest() {
        let t = line_with_pause(30, 0.0);
        assert!(t.rests(&RestRule::default(), 0.0).is_empty());
    }

    #[test]
    fn a_noisy_pause_is_one_rest_within_its_noise() {
        let t = line_with_pause(100, 0.01);
        let none = t.rests(&RestRule::default(), 0.0);
        assert!(none.is_empty(), "exact data: jitter is movement, {none:?}");
        let rests = t.rests(&RestRule::default(), 0.01);
        assert_eq!(rests.len(), 1, "{rests:?}");
        // The rest covers the pause (samples 40..140) and at most its two neighbours.
        assert!(rests[0].start >= 38 && rests[0].start <= 40, "{rests:?}");
        assert!(rests[0].end >= 139 && rests[0].end <= 141, "{rests:?}");
    }

    #[test]
    fn times_measure_a_rest_in_seconds() {
        let t = line_with_pause(100, 0.0);
        let times: Vec<f64> = (0..t.len()).map(|k| k as f64 * 0.002).collect();
        let timed = t.clone().with_times(times).unwrap();
        // 100 samples at 500 Hz: 0.2 s, shorter than the default 0.25 s.
        assert!(timed.rests(&RestRule::default(), 0.0).is_empty());
        let rule = RestRule {
            min_seconds: 0.1,
            ..RestRule::default()
        };
        assert_eq!(timed.rests(&rule, 0.0).len(), 1);
    }

    #[test]
    fn a_pause_that_shifts_once_is_one_rest() {
        // A pause of 200 samples whose second half sits 0.05 from its first (a box of side 2 x
        // 4 x 0.002 holds either half, not both): one rest, not two that meet.
        let mut pts: Vec<[f64; 2]> = (0..40).map(|k| [k as f64 / 10.0, 0.0]).collect();
        pts.extend((0..200).map(|k| [3.9 + if k < 100 { 0.0 } else { 0.05 }, 0.0]));
        pts.extend((40..80).map(|k| [k as f64 / 10.0 + 0.05, (k - 40) as f64 / 10.0]));
        let t = Trajectory::from_xy(&pts).unwrap();
        let rests = t.rests(&RestRule::default(), 0.002);
        assert_eq!(rests.len(), 1, "{rests:?}");
        assert!(rests[0].start <= 40 && rests[0].end >= 239, "{rests:?}");
    }

    #[test]
    fn a_still_trajectory_is_one_rest() {
        let t = Trajectory::from_xy(&[[1.0, 2.0]; 60]).unwrap();
        assert_eq!(
            t.rests(&RestRule::default(), 0.0),
            vec![Rest { start: 0, end: 59 }]
        );
    }

    #[test]
    fn invalid_rules_are_refused() {
        for rule in [
            RestRule {
                min_seconds: 0.0,
                ..RestRule::default()
            },
            RestRule {
                min_seconds: f64::NAN,
                ..RestRule::default()
            },
            RestRule {
                min_samples: 1,
                ..RestRule::default()
            },
        ] {
            assert!(rule.validate().is_err(), "{rule:?}");
        }
    }
}
