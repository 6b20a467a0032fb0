//! Reading a stream's window: which segments are final, where the last final point lies, and
//! what they record.

use super::{PLACEMENT_GRID, STREAM_STEP, STREAM_WINDOW, Stream, Window};
use crate::prefixes::Prefixes;
use crate::record::SegmentRecord;
use crate::{
    Acceptance, Decomposer, Decomposition, FinalSegment, Options, PrimitiveSource, Result, Segment,
    SegmentEvidence, SegmentKind, StopRule, Trajectory,
};

impl<S: PrimitiveSource> Stream<S> {
    /// Reads the window; with `last`, every segment is final and the window is emptied, else
    /// all but the last segment (and, when the window is full, the first half of a movement
    /// that has no decomposition point).
    pub(super) fn read_window(&mut self, last: bool) -> Result<Vec<FinalSegment>> {
        let n = self.window_len();
        if n == 0 {
            return Ok(Vec::new());
        }
        if n == 1 {
            if !last {
                return Ok(Vec::new());
            }
            let dot = self.dot();
            self.clear_window();
            return Ok(vec![dot]);
        }
        let sigma = self.noise_sigma()?;
        self.last_noise = sigma;
        let trajectory = self.window_trajectory()?;
        let options = Options {
            noise: Some(sigma),
            ..self.options
        };
        let decomposer = self.decomposer();
        let mut r = decomposer.decompose_with(&trajectory, &options)?;
        let mut keep = if last {
            r.segments.len()
        } else {
            self.final_segments(&trajectory, &r, &options)?
        };
        if keep == 0 && n >= STREAM_WINDOW {
            // The window is full: what its reading has before its last segment is final, or,
            // when it has one segment, the first half of it.
            if r.segments.len() >= 2 {
                keep = r.segments.len() - 1;
            } else {
                r = decomposer.decompose_at_with(&trajectory, &[0, n / 2, n - 1], &options)?;
                keep = 1;
            }
        }
        if !last && keep > 0 && keep < r.segments.len() {
            r = self.placed(&trajectory, r, keep, &options)?;
        }
        drop(decomposer);
        let out = self.commit(&trajectory, &r, keep, last);
        self.in_progress.clear();
        if !last {
            let offset = self.offset;
            self.in_progress
                .extend(r.segments[keep..].iter().cloned().map(|mut s| {
                    s.start += offset;
                    s.end += offset;
                    s
                }));
        }
        if last {
            self.clear_window();
        } else if keep > 0 {
            let cut = r.segments[keep - 1].end;
            self.drop_front(cut);
        }
        let len = self.window_len();
        self.next_reading = (len + STREAM_STEP)
            .max(len + len.div_ceil(8))
            .min(STREAM_WINDOW);
        Ok(out)
    }

    /// A decomposer of the set.
    pub(super) fn decomposer(&self) -> Decomposer<'_, S> {
        Decomposer::trusted(self.beginnings.set(), &self.tables.set).options(self.options)
    }

    /// A decomposer of the beginnings of the set's primitives, judged as movements in progress
    /// ([`InProgress`]).
    fn beginnings_decomposer(&self) -> Decomposer<'_, Prefixes<S>> {
        let rule = *self
            .options
            .stop_rule
            .as_ref()
            .unwrap_or(self.options.strategy.default_stop_rule());
        Decomposer::trusted(&self.beginnings, &self.tables.beginnings)
            .with_acceptance(InProgress(rule))
    }

    /// How many leading segments of the window's reading `r` are final: all those before the
    /// movement still in progress. The window's last segment is in progress; so is a run of
    /// movements ending with it whose samples, together, read as the beginning of one primitive
    /// of the set (within the stop test): the reading's decomposition points in that run may be
    /// those of a primitive cut by the window's end, and a later sample may remove them.
    fn final_segments(
        &self,
        trajectory: &Trajectory,
        r: &Decomposition,
        options: &Options,
    ) -> Result<usize> {
        let m = r.segments.len();
        let mut j = m - 1;
        let beginnings = self.beginnings_decomposer();
        while j > 0 && r.segments[j - 1..].iter().all(Segment::is_movement) {
            let start = r.segments[j - 1].start;
            let tail = trajectory.part(start..trajectory.len())?;
            let last = tail.len() - 1;
            let read = beginnings.decompose_at_with(&tail, &[0, last], options)?;
            if !read.segments[0].accepted {
                break;
            }
            j -= 1;
        }
        Ok(j)
    }

    /// `r` with its last final decomposition point p (the start of segment `keep`) moved to
    /// where the final segment before it, read as a whole primitive that passes the stop test,
    /// and the samples after it, read as the beginning of one, have the least squared error
    /// together; the movement in progress after it is then one segment.
    fn placed(
        &self,
        trajectory: &Trajectory,
        r: Decomposition,
        keep: usize,
        options: &Options,
    ) -> Result<Decomposition> {
        let q = r.segments[keep - 1].start;
        let p = r.segments[keep].start;
        let n = trajectory.len() - 1;
        let (lo, hi) = (q + 2, n.saturating_sub(2));
        // Only between movements: a rest's ends are where the stillness says.
        if hi <= lo || !r.segments[keep - 1].is_movement() || !r.segments[keep].is_movement() {
            return Ok(r);
        }
        let beginnings = self.beginnings_decomposer();
        let sse = |d: &Decomposition| d.rmse * d.rmse * d.samples() as f64;
        // The cost of a final point at `at`, when the segment it ends passes the stop test.
        let cost = |at: usize| -> Result<Option<f64>> {
            let whole = self.decomposer().decompose_at_with(
                &trajectory.part(q..at + 1)?,
                &[0, at - q],
                options,
            )?;
            if !whole.segments[0].accepted {
                return Ok(None);
            }
            let begun = beginnings.decompose_at_with(
                &trajectory.part(at..n + 1)?,
                &[0, n - at],
                options,
            )?;
            Ok(Some(sse(&whole) + sse(&begun)))
        };
        // Another point must do better by more than one sample a twentieth of a brush off:
        // where the samples cannot tell (a straight line), the reading's point stays.
        let margin = (r.brush / 20.0).powi(2);
        let mut best = (cost(p)?.map_or(f64::INFINITY, |c| c - margin), p);
        let consider = |at: usize, best: &mut (f64, usize)| -> Result<()> {
            if let Some(c) = cost(at)?
                && c < best.0
            {
                *best = (c, at);
            }
            Ok(())
        };
        // A grid over the whole span, then around the best, halving the step.
        let span = hi - lo;
        let mut step = span.div_ceil(PLACEMENT_GRID).max(1);
        for k in 0..=PLACEMENT_GRID {
            consider((lo + k * step).min(hi), &mut best)?;
        }
        while step > 1 {
            step /= 2;
            let centre = best.1;
            consider(centre.saturating_sub(step).max(lo), &mut best)?;
            consider((centre + step).min(hi), &mut best)?;
        }
        if best.1 == p || !best.0.is_finite() {
            return Ok(r);
        }
        // The movement in progress is one, from the new point to the window's end.
        let mut points = r.decomposition_points()[..keep].to_vec();
        points.extend([best.1, n]);
        self.decomposer()
            .decompose_at_with(trajectory, &points, options)
    }

    /// The first `keep` segments of the window's reading `r`, final now.
    fn commit(
        &mut self,
        trajectory: &Trajectory,
        r: &Decomposition,
        keep: usize,
        last: bool,
    ) -> Vec<FinalSegment> {
        if keep == 0 {
            return Vec::new();
        }
        let record = r.to_record().with_demonstration(trajectory);
        let mut out = Vec::with_capacity(keep);
        for (i, (s, rec)) in r
            .segments
            .iter()
            .zip(record.segments)
            .take(keep)
            .enumerate()
        {
            // Each sample's error is counted once: a decomposition point's with the segment it
            // ends, except the window's last sample, which the next reading starts from.
            let end = if last && i + 1 == keep {
                s.end + 1
            } else {
                s.end
            };
            for k in s.start..end {
                let e = crate::trajectory::squared_distance(trajectory.sample(k), r.reproduced(k));
                self.sse += e;
                self.max_error = self.max_error.max(e.sqrt());
            }
            let mut segment = s.clone();
            segment.start += self.offset;
            segment.end += self.offset;
            let mut rec = rec;
            rec.start = segment.start;
            rec.end = segment.end;
            self.segments += 1;
            self.movements += usize::from(segment.is_movement());
            out.push(FinalSegment {
                segment,
                record: rec,
                stroke: self.stroke,
                final_at: self.read,
            });
        }
        out
    }

    /// A stroke of one sample: a dot.
    fn dot(&mut self) -> FinalSegment {
        let dim = self.dim.unwrap_or(2);
        let at = self.offset;
        let p = &self.window.coords[..dim];
        let segment = Segment::unfitted(at, at, SegmentKind::Dot);
        let record = SegmentRecord::dot(at, p, self.window.times.first().copied());
        self.segments += 1;
        FinalSegment {
            segment,
            record,
            stroke: self.stroke,
            final_at: self.read,
        }
    }

    /// Forgets the window's samples before `cut` (window index): they are final.
    fn drop_front(&mut self, cut: usize) {
        let dim = self.dim.unwrap_or(2);
        self.window.coords.drain(..cut * dim);
        if !self.window.times.is_empty() {
            self.window.times.drain(..cut);
        }
        if !self.window.orientations.is_empty() {
            self.window.orientations.drain(..cut);
        }
        self.offset += cut;
    }

    fn clear_window(&mut self) {
        let n = self.window_len();
        self.window = Window::default();
        self.offset += n;
        self.next_reading = 2 * STREAM_STEP;
    }
}

/// The stop test of a movement in progress: the stream's rule without the area of focus (the
/// paper's boxFlag). The area of focus is drawn about a whole primitive's chord; the chord of
/// a movement in progress ends at its newest sample and moves with it, so samples that leave
/// its area say nothing yet.
struct InProgress(StopRule);

impl Acceptance for InProgress {
    fn name(&self) -> &str {
        "in progress"
    }
    fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool {
        self.0.accepts(&SegmentEvidence {
            out_of_focus: false,
            ..*evidence
        })
    }
    fn reach(&self) -> f64 {
        self.0.reach()
    }
    fn focus_margin(&self) -> f64 {
        self.0.focus_margin()
    }
    fn rejects_beyond(&self, brush: f64, noise: f64) -> Option<f64> {
        self.0.rejects_beyond(brush, noise)
    }
}
