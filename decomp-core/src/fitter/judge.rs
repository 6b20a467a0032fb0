//! Judging a fit: its errors against the demonstration (Eq. 1 and 2), whether it leaves the area
//! of focus (the boxFlag), and the stop test's verdict.

use super::{FitContext, Samples};
use crate::fit::{Choice, SegmentFit};
use crate::prepared::Lateral;
use crate::{ChordFrame, Outside, PrimitiveSource, SegmentEvidence, Vec3};

impl<S: PrimitiveSource + ?Sized> FitContext<'_, S> {
    /// Errors, focus and stop test of `choice` placed by `frame` on [a, b], with `c` the
    /// primitive at the segment's parameters; `errors` is scratch.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn evaluate<V: Samples + ?Sized>(
        &self,
        view: &V,
        a: usize,
        b: usize,
        choice: Choice,
        frame: ChordFrame,
        c: &[Vec3],
        errors: &mut Vec<f64>,
    ) -> SegmentFit {
        let (mut sse, mut worst, mut pme) = (0.0, 0.0, a);
        errors.clear();
        for (j, k) in (a..=b).enumerate() {
            let p = view.at(k);
            let x_hat = if k == a || k == b {
                p
            } else {
                frame.to_world(c[j])
            };
            let e = (p - x_hat).norm_squared() + view.off(k);
            sse += e;
            if e > worst {
                worst = e;
                pme = k;
            }
            errors.push(e.sqrt());
        }
        let out_of_focus = self.leaves_focus(view, a, &frame, errors);
        let accepted = self.judge(view, a, choice.primitive, &frame, errors, out_of_focus);
        let (needs_work, pme, turn) = self.turning(a, b, Some(choice.primitive), !accepted, pme);
        SegmentFit {
            start: a,
            end: b,
            dim: self.traj.dim(),
            choice,
            frame: Some(frame),
            sse,
            turn,
            worst,
            pme,
            out_of_focus,
            needs_work,
        }
    }

    /// The orientation's part of the stop test, for a pose demonstration: whether [a, b] needs
    /// work (it does when its position does, or when a sample's orientation is farther than the
    /// angular tolerance from the segment's reproduced orientation: the `primitive`'s own
    /// orientation channel where it has one, else the geodesic), where to split it (the
    /// position's `pme` when the position needs work, else the sample farthest off in angle),
    /// and the orientation's share of the ranking cost ([`crate::fit::SegmentFit::turn`], kept
    /// in single precision so that a fit restored from the cache ranks as it did).
    pub(super) fn turning(
        &self,
        a: usize,
        b: usize,
        primitive: Option<usize>,
        fails: bool,
        pme: usize,
    ) -> (bool, usize, f64) {
        let Some(o) = self.traj.orientations() else {
            return (fails, pme, 0.0);
        };
        let turn = match primitive {
            Some(i) => o.segment_by(
                a,
                b,
                |k| self.times[k],
                |start, end, s, out| self.source.orientations_into(i, start, end, s, out),
            ),
            None => o.segment(a, b, |k| self.times[k]),
        };
        let weight = (self.brush / self.angle_tolerance).powi(2);
        let cost = f64::from((weight * turn.squared_sum) as f32);
        match (fails, turn.max_error > self.angle_tolerance) {
            (true, _) => (true, pme, cost),
            (false, true) => (true, turn.worst, cost),
            (false, false) => (false, pme, cost),
        }
    }

    /// The boxFlag: whether a sample of the segment starting at `a` lies outside the area of
    /// focus widened by the stop test's margin. The area contains the curve, so only a sample
    /// whose aligned error exceeds the margin can leave it; those are checked, in the primitive's
    /// own frame (roll and mirror undone).
    fn leaves_focus<V: Samples + ?Sized>(
        &self,
        view: &V,
        a: usize,
        frame: &ChordFrame,
        errors: &[f64],
    ) -> bool {
        let focus = self.prepared.focus(self.traj.dim().min(3));
        let margin = self.acceptance.focus_margin() * self.brush / frame.scale;
        errors.iter().enumerate().any(|(j, &e)| {
            e > margin * frame.scale && !focus.contains(frame.to_chord(view.at(a + j)), margin)
        })
    }

    /// The stop test's verdict on primitive `i` placed by `frame` on the segment starting at `a`:
    /// the samples farther from the curve than the test's reach are pushed in order, until the
    /// verdict is known. The distance to the curve is at most the aligned error, so only samples
    /// whose error exceeds the reach are measured.
    fn judge<V: Samples + ?Sized>(
        &self,
        view: &V,
        a: usize,
        i: usize,
        frame: &ChordFrame,
        errors: &[f64],
        out_of_focus: bool,
    ) -> bool {
        let reach = self.acceptance.reach() * self.brush;
        let mut verdict = self.acceptance.verdict(SegmentEvidence {
            brush: self.brush,
            reach,
            chord: frame.scale,
            errors,
            outside: &[],
            out_of_focus,
            planar: self.traj.dim() == 2,
            noise: self.noise,
        });
        let mut lateral = Lateral::new(self.prepared, i);
        for (j, &e) in errors.iter().enumerate() {
            if e <= reach {
                continue;
            }
            let q = frame.to_chord(view.at(a + j));
            let (offset, side) = lateral.nearest(q);
            let off = view.off(a + j);
            let distance = if off > 0.0 {
                (offset.norm_squared() * frame.scale * frame.scale + off).sqrt()
            } else {
                offset.norm() * frame.scale
            };
            if distance <= reach {
                continue;
            }
            let known = verdict.push(Outside {
                offset_index: j,
                distance,
                side,
                offset: offset * frame.scale,
            });
            if let Some(v) = known {
                return v;
            }
        }
        verdict.finish()
    }
}
