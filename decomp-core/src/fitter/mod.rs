//! Fitting the best primitive of a set to segments [a, b] of one demonstration: the context
//! (configuration, fixed for a run), scratch buffers, and the cache of answers. Choosing the
//! primitive is in `choose.rs`, judging its fit (errors, focus, stop test) in `judge.rs`.

mod balls;
mod choose;
mod fold;
mod judge;
mod screen;
#[cfg(test)]
mod tests;

use crate::clock::Clock;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::alignment::normalised;
use crate::fit::{Choice, SegmentFit};
use crate::prepared::TablePos;
use crate::{
    Acceptance, Alignment, ChordFrame, Pairing, PreparedSet, PrimitiveSource, Trajectory, Vec3,
};
use balls::{RUN, SampleBalls};
use choose::Ranking;
use fold::{Fold, Samples};
pub(crate) use screen::CorridorTest;
use screen::{Corridor, ScreenState, Screened};

/// What fitting needs and never changes during a run: the set and its tables, the stop test,
/// the brush and noise, and the demonstration with its arc length.
pub(crate) struct FitContext<'a, S: ?Sized> {
    source: &'a S,
    prepared: &'a PreparedSet,
    traj: &'a Trajectory,
    alignment: Alignment,
    acceptance: &'a dyn Acceptance,
    brush: f64,
    /// Measurement noise sigma the stop test allows for, input units: the measured sigma, scaled
    /// in D >= 4 dimensions by `noise_allowance(D) / NOISE_ALLOWANCE`.
    noise: f64,
    /// Measurement noise sigma as measured or given, input units.
    measured_noise: f64,
    /// The level beyond which the stop test rejects every segment
    /// ([`Acceptance::rejects_beyond`] at the brush and `noise`), input units.
    level: Option<f64>,
    /// Cumulative arc length at each sample.
    arc: Vec<f64>,
    /// Time of each sample ([`Trajectory::time`]).
    times: Vec<f64>,
    /// Chords shorter than this (1e-9 of the extent) are dwells.
    tiny: f64,
    /// The largest angular error a segment of a pose demonstration may have, radians.
    angle_tolerance: f64,
    /// The trajectory has D >= 4 dimensions: segments are read folded ([`Fold`]).
    wide: bool,
    /// Balls around runs of samples, for [`FitContext::surely_fails`] (empty when `wide`).
    balls: SampleBalls,
}

/// Buffers reused from fit to fit; nothing in them outlives a call.
#[derive(Default)]
struct Scratch {
    /// Alignment parameters of the pairing in use.
    u: Vec<f64>,
    /// Time parameters, when alignment `Best` compares both pairings.
    time_u: Vec<f64>,
    /// Where `u` and `time_u` fall in the primitives' tables.
    at: Vec<TablePos>,
    time_at: Vec<TablePos>,
    /// Primitive parameters.
    s: Vec<f64>,
    /// The segment's samples in its chord frame.
    q: Vec<Vec3>,
    /// The primitive's points.
    c: Vec<Vec3>,
    /// Each sample's aligned Euclidean error.
    errors: Vec<f64>,
    /// What ranking the primitives keeps from fit to fit.
    ranking: Ranking,
    /// The screen's samples between its two steps.
    screen: ScreenState,
}

/// A cached answer for a segment.
#[derive(Clone, Copy)]
enum Answer {
    /// The fit, accepted or not.
    Fitted(Kept),
    /// The primitive chosen, not yet evaluated exactly, and a floor on the fit's squared error
    /// ([`Fitter::floor`]).
    Chosen(Choice, f64),
    /// Known to fail the stop test without a fit (it leaves the area of focus).
    Fails,
}

/// A fit as the cache keeps it: what [`SegmentFit`] holds but the segment's ends (the key), its
/// dimension and its frame, which follow from the ends and the choice (`FitContext::frame`).
/// About a third of the size, which is what a long input's million cached fits take.
#[derive(Clone, Copy)]
struct Kept {
    choice: Choice,
    sse: f64,
    worst: f64,
    pme: usize,
    out_of_focus: bool,
    needs_work: bool,
    /// [`SegmentFit::turn`], in single precision: it fits where the flags leave room.
    turn: f32,
}

impl Kept {
    /// [`SegmentFit::cost`] of the fit kept.
    fn cost(&self) -> f64 {
        self.sse + f64::from(self.turn)
    }

    fn of(f: &SegmentFit) -> Self {
        Kept {
            choice: f.choice,
            sse: f.sse,
            worst: f.worst,
            pme: f.pme,
            out_of_focus: f.out_of_focus,
            needs_work: f.needs_work,
            turn: f.turn as f32,
        }
    }
}

/// Per-trajectory fitting: the context, scratch buffers and the cache of answers.
pub(crate) struct Fitter<'a, S: ?Sized> {
    context: FitContext<'a, S>,
    scratch: Scratch,
    cache: HashMap<(usize, usize), Answer, BuildHasherDefault<PairHasher>>,
    clock: Clock,
    /// The segment being fitted, folded into 3D (D >= 4 only).
    fold: Fold,
}

impl<'a, S: PrimitiveSource + ?Sized> Fitter<'a, S> {
    pub(crate) fn new(
        source: &'a S,
        prepared: &'a PreparedSet,
        traj: &'a Trajectory,
        alignment: Alignment,
        acceptance: &'a dyn Acceptance,
        brush: f64,
        noise: f64,
    ) -> Self {
        let extent = traj.extent();
        // The stop test allows NOISE_ALLOWANCE sigma; in D >= 4 dimensions the noise's norm
        // is larger, and so is its allowance.
        let allowed = crate::noise::allowed_noise(noise, traj.dim());
        Fitter {
            context: FitContext {
                source,
                prepared,
                traj,
                alignment,
                acceptance,
                brush,
                noise: allowed,
                measured_noise: noise,
                level: acceptance.rejects_beyond(brush, allowed),
                arc: traj.cumulative_arc_length(),
                times: (0..traj.len()).map(|k| traj.time(k)).collect(),
                tiny: 1e-9 * extent,
                angle_tolerance: crate::DEFAULT_ANGLE_TOLERANCE.to_radians(),
                wide: traj.is_wide(),
                balls: if traj.is_wide() {
                    SampleBalls::default()
                } else {
                    SampleBalls::of(traj)
                },
            },
            scratch: Scratch::default(),
            cache: HashMap::default(),
            clock: Clock::default(),
            fold: Fold::default(),
        }
    }

    /// This fitter with the stop test's angular tolerance for poses, radians.
    pub(crate) fn with_angle_tolerance(mut self, radians: f64) -> Self {
        self.context.angle_tolerance = radians;
        self
    }

    /// This fitter with the run's time limit.
    pub(crate) fn with_clock(mut self, clock: Clock) -> Self {
        self.clock = clock;
        self
    }

    /// Whether the run's time limit has passed: the strategies' loops stop at the next unit
    /// of work and return the decomposition they have.
    pub(crate) fn out_of_time(&self) -> bool {
        self.clock.out_of_time()
    }

    /// Whether a loop stopped on the time limit.
    pub(crate) fn timed_out(&self) -> bool {
        self.clock.expired()
    }

    pub(crate) fn trajectory(&self) -> &'a Trajectory {
        self.context.traj
    }

    /// A fitting context for another trajectory with the same set, options and brush.
    pub(crate) fn for_trajectory<'b>(&self, traj: &'b Trajectory) -> Fitter<'b, S>
    where
        'a: 'b,
    {
        let c = &self.context;
        Fitter::new(
            c.source,
            c.prepared,
            traj,
            c.alignment,
            c.acceptance,
            c.brush,
            c.measured_noise,
        )
        .with_angle_tolerance(c.angle_tolerance)
        .with_clock(self.clock.clone())
    }

    /// The best primitive on [a, b] (a < b), whether it passes the stop test or not; cached.
    pub(crate) fn fit(&mut self, a: usize, b: usize) -> SegmentFit {
        let f = match self.cache.get(&(a, b)) {
            Some(Answer::Fitted(k)) => return self.context.restore(a, b, k),
            Some(&Answer::Chosen(choice, _)) => {
                self.context
                    .fit_chosen(&mut self.scratch, &mut self.fold, a, b, choice)
            }
            _ => self.context.fit(&mut self.scratch, &mut self.fold, a, b),
        };
        self.cache.insert((a, b), Answer::Fitted(Kept::of(&f)));
        f
    }

    /// A floor under the fit of [a, b] as a ranking key (failing, squared error): the fit
    /// never fails fewer times (0 or 1) and never has a smaller `sse` than this. Exact when
    /// the fit is known; otherwise only the choice of primitive is made (cached, so that the
    /// fit does not repeat it) and its table score turned into a floor on the exact squared
    /// error ([`PreparedSet::deviation`]) - skipping the exact evaluation, the area of focus
    /// and the stop test, about half of a fit, where the floor already shows that a candidate
    /// cannot win.
    pub(crate) fn floor(&mut self, a: usize, b: usize) -> (u8, f64) {
        if let Some(known) = self.known_floor(a, b) {
            return known;
        }
        let frame = self.context.base_frame(a, b);
        self.floor_in(a, b, frame)
    }

    /// [`Fitter::floor`] of a segment not in the cache, in its chord frame `frame`
    /// ([`FitContext::base_frame`]).
    fn floor_in(&mut self, a: usize, b: usize, frame: Option<ChordFrame>) -> (u8, f64) {
        match frame {
            Some(frame) => {
                let c = &self.context;
                let (choice, floor) = if c.wide {
                    self.fold.fill(c.traj, a, b);
                    c.choose_on(&self.fold, &mut self.scratch, a, b, &frame)
                } else {
                    c.choose_on(c.traj, &mut self.scratch, a, b, &frame)
                };
                self.cache.insert((a, b), Answer::Chosen(choice, floor));
                (self.context.surely_rejected(a, b, floor), floor)
            }
            None => {
                let f = self.fit(a, b);
                (u8::from(f.needs_work), f.cost())
            }
        }
    }

    /// The [`Fitter::floor`] of [a, b] when it costs nothing: the segment was fitted, chosen
    /// or turned away before.
    pub(crate) fn known_floor(&self, a: usize, b: usize) -> Option<(u8, f64)> {
        match self.cache.get(&(a, b))? {
            Answer::Fitted(k) => Some((u8::from(k.needs_work), k.cost())),
            &Answer::Chosen(_, floor) => Some((self.context.surely_rejected(a, b, floor), floor)),
            Answer::Fails => Some((1, 0.0)),
        }
    }

    /// The cost ([`SegmentFit::cost`]) of [a, b] when it was fitted before and passed; `None`
    /// otherwise (not fitted yet, or failing). Answers from the cache alone.
    pub(crate) fn known_passing_cost(&self, a: usize, b: usize) -> Option<f64> {
        match self.cache.get(&(a, b)) {
            Some(Answer::Fitted(k)) if !k.needs_work => Some(k.cost()),
            _ => None,
        }
    }

    /// The screen's failing test against boxes, to ask of many segments ([`CorridorTest`]): a
    /// segment it fails surely fails the stop test. `None` where it cannot test.
    pub(crate) fn corridor_test(&self) -> Option<CorridorTest<'_>> {
        self.context.corridor_test()
    }

    /// The fit of [a, b] when it passes the stop test, `None` when it does not. Segments that
    /// surely fail ([`FitContext::surely_fails`]) are not fitted; both answers are cached, so
    /// a rejected segment is never fitted again.
    pub(crate) fn passing(&mut self, a: usize, b: usize) -> Option<SegmentFit> {
        self.passing_with(a, b, None)
    }

    /// [`Fitter::passing`], with the segment's [`Fitter::floor`] asked before its fit: a
    /// segment the floor shows to be surely rejected is not evaluated exactly. The floor's
    /// choice of primitive is kept, so a segment that goes on to its fit costs no more.
    pub(crate) fn passing_after_floor(&mut self, a: usize, b: usize) -> Option<SegmentFit> {
        self.passing_with(a, b, Some(f64::INFINITY))
    }

    /// [`Fitter::passing_after_floor`] for a segment that is of use only if it costs less than
    /// `budget` ([`SegmentFit::cost`]): `None` also when its floor ([`Fitter::floor`], which the
    /// cost never falls below) is `budget` or more, without evaluating it exactly. A fit known
    /// already is returned whatever it costs.
    pub(crate) fn passing_below(&mut self, a: usize, b: usize, budget: f64) -> Option<SegmentFit> {
        self.passing_with(a, b, Some(budget))
    }

    /// The fit of [a, b] when it passes; with `floor_below`, the floor is asked first and the
    /// segment turned away when it surely fails or its floor is not below the bound.
    fn passing_with(&mut self, a: usize, b: usize, floor_below: Option<f64>) -> Option<SegmentFit> {
        // The screen's corridor first (a few samples), then the cache, the box over every
        // sample and the screen's placements: each only when the ones before leave the segment
        // open. The corridor never turns away a segment that passes, so it goes before the
        // cache; what it turns away is not cached: asked again, it answers about as fast as
        // the cache would, and most such segments are never asked again. The box is asked only
        // of segments the corridor did not screen: after the corridor left a segment open it
        // turned none away in the measurements (docs/algorithm.md Section 8, rule 14), and
        // skipping a test that only ever fails segments that fail changes no answer.
        let mut screened = Corridor::Unscreened;
        let frame = floor_below.and_then(|_| self.context.base_frame(a, b));
        if let (Some(budget), Some(frame)) = (floor_below, &frame) {
            screened = self
                .context
                .screen_corridor(&mut self.scratch.screen, a, b, frame, budget);
            if screened == Corridor::Fails {
                return None;
            }
        }
        let chosen = match self.cache.get(&(a, b)) {
            Some(Answer::Fitted(k)) => {
                return (!k.needs_work).then(|| self.context.restore(a, b, k));
            }
            Some(Answer::Fails) => return None,
            Some(Answer::Chosen(..)) => true,
            None => false,
        };
        if screened != Corridor::Open && self.context.surely_fails(a, b) {
            self.cache.insert((a, b), Answer::Fails);
            return None;
        }
        if let Some(budget) = floor_below {
            if let (Corridor::Open, Some(frame), false) = (screened, &frame, chosen) {
                match self
                    .context
                    .screen_placements(&mut self.scratch, frame, budget)
                {
                    Screened::Fails => {
                        self.cache.insert((a, b), Answer::Fails);
                        return None;
                    }
                    Screened::TooCostly => return None,
                    Screened::Open => {}
                }
            }
            // The frame is known already when the corridor was asked.
            let (fails, floor) = match (chosen, frame) {
                (false, Some(frame)) => self.floor_in(a, b, Some(frame)),
                _ => self.floor(a, b),
            };
            if fails == 1 || floor >= budget {
                return None;
            }
        }
        let f = self.fit(a, b);
        (!f.needs_work).then_some(f)
    }

    /// Appends the reproduction of `fit` for samples start..end (the last sample excluded) to
    /// `out`; the first point is exactly p_start.
    pub(crate) fn reproduce(&mut self, fit: &SegmentFit, out: &mut Vec<Vec3>) {
        self.context.reproduce(&mut self.scratch, fit, out);
    }

    /// Of a trajectory in D >= 4 dimensions: appends the reproduction of `fit` for samples
    /// start..end (the last excluded), D coordinates each, to `out` (the first point exactly
    /// p_start), and returns the primitive's placement in R^D (`None` for a dwell).
    pub(crate) fn reproduce_wide(
        &mut self,
        fit: &SegmentFit,
        out: &mut Vec<f64>,
    ) -> Option<crate::ChordFrameNd> {
        let c = &self.context;
        let (a, b) = (fit.start, fit.end);
        let Some(frame) = fit.frame else {
            for _ in a..b {
                out.extend_from_slice(c.traj.sample(a));
            }
            return None;
        };
        self.fold.fill(c.traj, a, b);
        let Scratch { u, s, c: curve, .. } = &mut self.scratch;
        c.align(fit.choice.pairing, a, b, u);
        c.place(&fit.choice, u, s, curve);
        out.extend_from_slice(c.traj.sample(a));
        for &p in &curve[1..b - a] {
            self.fold.to_world(frame.to_world(p), out);
        }
        Some(self.fold.placement(&frame))
    }

    /// Fits done so far (cached answers that are fits), for tests.
    #[cfg(test)]
    pub(crate) fn fits_done(&self) -> usize {
        self.cache
            .values()
            .filter(|a| matches!(a, Answer::Fitted(_)))
            .count()
    }
}

impl<S: PrimitiveSource + ?Sized> FitContext<'_, S> {
    /// The fit of [a, b] from what the cache kept: the frame is rebuilt as the fit built it.
    fn restore(&self, a: usize, b: usize, k: &Kept) -> SegmentFit {
        SegmentFit {
            start: a,
            end: b,
            dim: self.traj.dim(),
            choice: k.choice,
            frame: self.frame(a, b, &k.choice),
            sse: k.sse,
            turn: f64::from(k.turn),
            worst: k.worst,
            pme: k.pme,
            out_of_focus: k.out_of_focus,
            needs_work: k.needs_work,
        }
    }

    /// The placement of `choice` on [a, b]: the chord frame rolled and mirrored as chosen;
    /// `None` for a dwell.
    fn frame(&self, a: usize, b: usize, choice: &Choice) -> Option<ChordFrame> {
        self.base_frame(a, b)
            .map(|f| f.rolled(choice.roll).mirror(choice.mirrored))
    }

    /// 1 when a fit of [a, b] whose squared error is at least `floor` is surely rejected, else
    /// 0: the largest aligned error of the m - 2 inner samples (the ends are exact) is at least
    /// their RMS, sqrt(sse / (m - 2)), so the fit fails when that exceeds the level beyond which
    /// the stop test rejects every segment ([`Acceptance::rejects_beyond`]).
    fn surely_rejected(&self, a: usize, b: usize, floor: f64) -> u8 {
        let inner = (b - a).saturating_sub(1) as f64;
        match self.level {
            Some(level) if inner > 0.0 => u8::from(floor / inner > level * level * (1.0 + 1e-12)),
            _ => 0,
        }
    }

    /// The chord frame of [a, b], or `None` when the chord is (nearly) zero.
    fn base_frame(&self, a: usize, b: usize) -> Option<ChordFrame> {
        if self.wide {
            return Fold::frame(self.traj.distance(a, b)).filter(|f| f.scale > self.tiny);
        }
        let (pa, pb) = (self.traj.point(a), self.traj.point(b));
        ChordFrame::between(self.traj.dim(), pa, pb).filter(|f| f.scale > self.tiny)
    }

    /// Normalised alignment parameters u_k of [a, b] under `pairing`, into `u`.
    fn align(&self, pairing: Pairing, a: usize, b: usize, u: &mut Vec<f64>) {
        let by_arc = pairing == Pairing::ArcLength;
        normalised(
            &pairing_params(&self.arc, &self.times, a, b, by_arc)[a..=b],
            u,
        );
    }

    /// Primitive `choice.primitive` at the segment's alignment parameters `u`, into `c` (with
    /// `s` for the primitive parameters).
    fn place(&self, choice: &Choice, u: &[f64], s: &mut Vec<f64>, c: &mut Vec<Vec3>) {
        let i = choice.primitive;
        s.clear();
        match choice.pairing {
            Pairing::ArcLength => self.prepared.params_at_arc(i, u, s),
            _ => s.extend_from_slice(u),
        }
        c.resize(s.len(), Vec3::zeros());
        self.source.eval_into(i, s, c);
    }

    /// Whether [a, b] certainly fails the stop test, known without a fit: a sample of [a, b]
    /// mapped into the chord frame of (a, b) lies farther than a margin beyond the bounding box
    /// of the area of focus (which holds every primitive, and mirror images when the set allows
    /// them; about the chord in 3D, where primitives roll). Two margins, each a proof:
    /// - when the test rejects segments that leave the area of focus, the test's own margin: a
    ///   fit would raise the boxFlag for that sample;
    /// - when the test rejects every segment with an aligned error above a level L
    ///   ([`Acceptance::rejects_beyond`]), L / scale plus the set's slack δ
    ///   ([`PreparedSet::slack`]): every point of every primitive's exact curve lies within δ
    ///   of the box, so the sample's aligned error, scale x |q - c(u)|, exceeds L whichever
    ///   primitive, pairing, roll or mirror image a fit would choose (in 3D the distance in
    ///   (x, radius) bounds the distance in space from below).
    ///
    /// Skipping such segments changes no result. The bounding box keeps the check to a few
    /// operations per sample; segments that fail only between box and hull are left to the fit.
    fn surely_fails(&self, a: usize, b: usize) -> bool {
        // A folded segment is only read once folded: left to the fit.
        if self.wide {
            return false;
        }
        let Some(frame) = self.base_frame(a, b) else {
            return false;
        };
        let mut margin = f64::INFINITY;
        if self.acceptance.rejects_out_of_focus() {
            margin = self.acceptance.focus_margin() * self.brush / frame.scale;
        }
        if let Some(level) = self.level {
            margin = margin.min(level / frame.scale + self.prepared.slack(self.source));
        }
        if !margin.is_finite() {
            return false;
        }
        self.any_clearly_outside(a, b, &frame, margin)
    }

    /// Whether a sample of [a, b] in `frame` is [`FocusArea::clearly_outside`] the area of
    /// focus with `margin`: whole runs of samples at once where their ball
    /// ([`SampleBalls`]) lies in the box ([`FocusArea::ball_within_box`]), none of them
    /// outside; sample by sample elsewhere. The answer is the same as sample by sample.
    fn any_clearly_outside(&self, a: usize, b: usize, frame: &ChordFrame, margin: f64) -> bool {
        let focus = self.prepared.focus(self.traj.dim().min(3));
        let outside = |k: usize| focus.clearly_outside(frame.to_chord(self.traj.point(k)), margin);
        let mut k = a;
        while k <= b {
            if k.is_multiple_of(RUN) && k + RUN - 1 <= b {
                let (centre, radius) = self.balls.ball(k / RUN);
                if focus.ball_within_box(frame.to_chord(centre), radius / frame.scale, margin) {
                    k += RUN;
                    continue;
                }
                if (k..k + RUN).any(outside) {
                    return true;
                }
                k += RUN;
            } else {
                if outside(k) {
                    return true;
                }
                k += 1;
            }
        }
        false
    }

    /// The best primitive on [a, b] (a < b) and its verdict.
    fn fit(&self, scratch: &mut Scratch, fold: &mut Fold, a: usize, b: usize) -> SegmentFit {
        match self.base_frame(a, b) {
            Some(frame) if self.wide => {
                fold.fill(self.traj, a, b);
                self.fit_chord(&*fold, scratch, a, b, frame)
            }
            Some(frame) => self.fit_chord(self.traj, scratch, a, b, frame),
            None => self.fit_dwell(a, b),
        }
    }

    /// A segment whose chord is (nearly) zero, drawn as one point: p_start.
    fn fit_dwell(&self, a: usize, b: usize) -> SegmentFit {
        let pa = self.traj.point(a);
        let (mut sse, mut worst, mut pme) = (0.0, 0.0, a);
        for k in a..=b {
            let e = if self.wide {
                crate::trajectory::squared_distance(self.traj.sample(k), self.traj.sample(a))
            } else {
                (self.traj.point(k) - pa).norm_squared()
            };
            sse += e;
            if e > worst {
                worst = e;
                pme = k;
            }
        }
        let fails = worst.sqrt() > self.brush / 2.0;
        let (fails, pme, turn) = self.turning(a, b, None, fails, pme);
        SegmentFit {
            start: a,
            end: b,
            dim: self.traj.dim(),
            choice: Choice {
                primitive: 0,
                mirrored: false,
                roll: 0.0,
                pairing: self.default_pairing(),
            },
            frame: None,
            sse,
            turn,
            worst,
            pme,
            out_of_focus: fails,
            needs_work: fails,
        }
    }

    /// The pairing a fit starts from: time for `Time`, arc length otherwise.
    fn default_pairing(&self) -> Pairing {
        if self.alignment == Alignment::Time {
            Pairing::Time
        } else {
            Pairing::ArcLength
        }
    }

    fn fit_chord<V: Samples + ?Sized>(
        &self,
        view: &V,
        scratch: &mut Scratch,
        a: usize,
        b: usize,
        frame: ChordFrame,
    ) -> SegmentFit {
        let (choice, _) = self.choose_on(view, scratch, a, b, &frame);
        let Scratch {
            u,
            time_u,
            s,
            c,
            errors,
            ..
        } = scratch;
        let u = if choice.pairing == Pairing::Time && self.alignment == Alignment::Best {
            &*time_u
        } else {
            &*u
        };
        self.finish(view, a, b, frame, choice, u, s, c, errors)
    }

    /// The fit of [a, b] with the primitive already chosen (by [`FitContext::choose_on`]): the
    /// same evaluation as [`FitContext::fit_chord`] makes after choosing.
    fn fit_chosen(
        &self,
        scratch: &mut Scratch,
        fold: &mut Fold,
        a: usize,
        b: usize,
        choice: Choice,
    ) -> SegmentFit {
        let Some(frame) = self.base_frame(a, b) else {
            return self.fit_dwell(a, b);
        };
        let Scratch {
            u, s, c, errors, ..
        } = scratch;
        self.align(choice.pairing, a, b, u);
        if self.wide {
            fold.fill(self.traj, a, b);
            return self.finish(&*fold, a, b, frame, choice, u, s, c, errors);
        }
        self.finish(self.traj, a, b, frame, choice, u, s, c, errors)
    }

    /// The exact evaluation of `choice` on [a, b] at the alignment parameters `u` of its
    /// pairing; `s`, `c` and `errors` are scratch.
    #[allow(clippy::too_many_arguments)]
    fn finish<V: Samples + ?Sized>(
        &self,
        view: &V,
        a: usize,
        b: usize,
        frame: ChordFrame,
        choice: Choice,
        u: &[f64],
        s: &mut Vec<f64>,
        c: &mut Vec<Vec3>,
        errors: &mut Vec<f64>,
    ) -> SegmentFit {
        // As `frame` rebuilds it for the cache.
        let frame = frame.rolled(choice.roll).mirror(choice.mirrored);
        self.place(&choice, u, s, c);
        self.evaluate(view, a, b, choice, frame, c, errors)
    }

    /// Appends the reproduction of `fit` for samples start..end (the last sample excluded) to
    /// `out`; the first point is exactly p_start.
    fn reproduce(&self, scratch: &mut Scratch, fit: &SegmentFit, out: &mut Vec<Vec3>) {
        let (a, b) = (fit.start, fit.end);
        let Some(frame) = fit.frame else {
            out.extend(std::iter::repeat_n(self.traj.point(a), b - a));
            return;
        };
        let Scratch { u, s, c, .. } = scratch;
        self.align(fit.choice.pairing, a, b, u);
        self.place(&fit.choice, u, s, c);
        out.push(self.traj.point(a));
        out.extend(c[1..b - a].iter().map(|&c| frame.to_world(c)));
    }
}

/// The sample parameters segment [a, b] is paired by, in [`FitContext::align`] and the screen
/// alike: the arc length under arc-length pairing (`by_arc`) when it grows over the segment,
/// the times otherwise.
pub(super) fn pairing_params<'v>(
    arc: &'v [f64],
    times: &'v [f64],
    a: usize,
    b: usize,
    by_arc: bool,
) -> &'v [f64] {
    if by_arc && arc[b] > arc[a] {
        arc
    } else {
        times
    }
}

/// A fast hasher for the fit cache's (start, end) keys (multiplicative mixing; the keys are
/// sample indices, not attacker-controlled).
#[derive(Default)]
struct PairHasher(u64);

impl Hasher for PairHasher {
    fn finish(&self) -> u64 {
        self.0
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }

    fn write_usize(&mut self, v: usize) {
        self.write_u64(v as u64);
    }

    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    }
}

#[cfg(test)]
mod kept_size {
    /// The orientation's ranking cost rides in the padding after the flags: a cached fit is no
    /// larger than before poses (what a million cached fits of a long input take).
    #[test]
    fn a_kept_fit_stays_56_bytes() {
        assert_eq!(std::mem::size_of::<super::Kept>(), 56);
    }
}
