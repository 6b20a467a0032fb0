//! Fitting the best primitive of a set to segments [a, b] of one demonstration: the context
//! (configuration, fixed for a run), scratch buffers, and a cache of answers.

use crate::clock::Clock;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::alignment::normalised;
use crate::fit::{Choice, SegmentFit};
use crate::prepared::{Lateral, TablePos};
use crate::{
    Acceptance, Alignment, ChordFrame, Outside, PreparedSet, PrimitiveSource, SegmentEvidence,
    Trajectory, Vec3,
};

/// Samples scored per primitive when screening a long segment (and one more).
const SCREEN: usize = 16;
/// Fewest primitives kept after screening.
const SHORTLIST_MIN: usize = 1;
/// Most primitives kept after screening.
const SHORTLIST_MAX: usize = 4;

/// What fitting needs and never changes during a run: the set and its tables, the stop test,
/// the brush and noise, and the demonstration with its arc length.
pub(crate) struct FitContext<'a, S: ?Sized> {
    source: &'a S,
    prepared: &'a PreparedSet,
    traj: &'a Trajectory,
    alignment: Alignment,
    acceptance: &'a dyn Acceptance,
    brush: f64,
    /// Measurement noise sigma, input units.
    noise: f64,
    /// Cumulative arc length at each sample.
    arc: Vec<f64>,
    /// Time of each sample ([`Trajectory::time`]).
    times: Vec<f64>,
    /// Chords shorter than this (1e-9 of the extent) are dwells.
    tiny: f64,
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
}

/// What ranking the primitives keeps from fit to fit: the previous winner, and buffers for the
/// screening of long segments and the scores of every primitive at once.
#[derive(Default)]
struct Ranking {
    /// The primitive of the previous fit: scored first by the next one.
    hint: usize,
    /// A long segment's screening samples and their table positions.
    screen_q: [Vec3; SCREEN + 1],
    screen_at: [TablePos; SCREEN + 1],
    /// (screening score, primitive) for every primitive.
    scores: Vec<(f64, usize)>,
    /// Every primitive's planar score, plain and mirrored (screening samples, or a short
    /// segment's samples).
    plain: Vec<f64>,
    mirrored: Vec<f64>,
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
}

impl Kept {
    fn of(f: &SegmentFit) -> Self {
        Kept {
            choice: f.choice,
            sse: f.sse,
            worst: f.worst,
            pme: f.pme,
            out_of_focus: f.out_of_focus,
            needs_work: f.needs_work,
        }
    }
}

/// Per-trajectory fitting: the context, scratch buffers and the cache of answers.
pub(crate) struct Fitter<'a, S: ?Sized> {
    context: FitContext<'a, S>,
    scratch: Scratch,
    cache: HashMap<(usize, usize), Answer, BuildHasherDefault<PairHasher>>,
    clock: Clock,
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
        let extent = traj.bounding_box().diagonal();
        Fitter {
            context: FitContext {
                source,
                prepared,
                traj,
                alignment,
                acceptance,
                brush,
                noise,
                arc: traj.cumulative_arc_length(),
                times: (0..traj.len()).map(|k| traj.time(k)).collect(),
                tiny: 1e-9 * extent,
            },
            scratch: Scratch::default(),
            cache: HashMap::default(),
            clock: Clock::default(),
        }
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
            c.noise,
        )
        .with_clock(self.clock.clone())
    }

    /// The best primitive on [a, b] (a < b), whether it passes the stop test or not; cached.
    pub(crate) fn fit(&mut self, a: usize, b: usize) -> SegmentFit {
        let f = match self.cache.get(&(a, b)) {
            Some(Answer::Fitted(k)) => return self.context.restore(a, b, k),
            Some(&Answer::Chosen(choice, _)) => {
                self.context.fit_chosen(&mut self.scratch, a, b, choice)
            }
            _ => self.context.fit(&mut self.scratch, a, b),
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
        match self.context.base_frame(a, b) {
            Some(frame) => {
                let (choice, floor) = self.context.choose_on(&mut self.scratch, a, b, &frame);
                self.cache.insert((a, b), Answer::Chosen(choice, floor));
                (self.context.surely_rejected(a, b, floor), floor)
            }
            None => {
                let f = self.fit(a, b);
                (u8::from(f.needs_work), f.sse)
            }
        }
    }

    /// The [`Fitter::floor`] of [a, b] when it costs nothing: the segment was fitted, chosen
    /// or turned away before.
    pub(crate) fn known_floor(&self, a: usize, b: usize) -> Option<(u8, f64)> {
        match self.cache.get(&(a, b))? {
            Answer::Fitted(k) => Some((u8::from(k.needs_work), k.sse)),
            &Answer::Chosen(_, floor) => Some((self.context.surely_rejected(a, b, floor), floor)),
            Answer::Fails => Some((1, 0.0)),
        }
    }

    /// The fit of [a, b] when it passes the stop test, `None` when it does not. Segments that
    /// surely fail ([`FitContext::surely_fails`]) are not fitted; both answers are cached, so
    /// a rejected segment is never fitted again.
    pub(crate) fn passing(&mut self, a: usize, b: usize) -> Option<SegmentFit> {
        match self.cache.get(&(a, b)) {
            Some(Answer::Fitted(k)) => {
                return (!k.needs_work).then(|| self.context.restore(a, b, k));
            }
            Some(Answer::Fails) => return None,
            Some(Answer::Chosen(..)) | None => {}
        }
        if self.context.surely_fails(a, b) {
            self.cache.insert((a, b), Answer::Fails);
            return None;
        }
        let f = self.fit(a, b);
        (!f.needs_work).then_some(f)
    }

    /// Appends the reproduction of `fit` for samples start..end (the last sample excluded) to
    /// `out`; the first point is exactly p_start.
    pub(crate) fn reproduce(&mut self, fit: &SegmentFit, out: &mut Vec<Vec3>) {
        self.context.reproduce(&mut self.scratch, fit, out);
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
        match self.acceptance.rejects_beyond(self.brush, self.noise) {
            Some(level) if inner > 0.0 => u8::from(floor / inner > level * level * (1.0 + 1e-12)),
            _ => 0,
        }
    }

    /// The chord frame of [a, b], or `None` when the chord is (nearly) zero.
    fn base_frame(&self, a: usize, b: usize) -> Option<ChordFrame> {
        let (pa, pb) = (self.traj.point(a), self.traj.point(b));
        ChordFrame::between(self.traj.dim(), pa, pb).filter(|f| f.scale > self.tiny)
    }

    /// Normalised alignment parameters u_k of [a, b] under `pairing`, into `u`.
    fn align(&self, pairing: Alignment, a: usize, b: usize, u: &mut Vec<f64>) {
        match pairing {
            Alignment::ArcLength if self.arc[b] > self.arc[a] => normalised(&self.arc[a..=b], u),
            _ => normalised(&self.times[a..=b], u),
        }
    }

    /// Primitive `choice.primitive` at the segment's alignment parameters `u`, into `c` (with
    /// `s` for the primitive parameters).
    fn place(&self, choice: &Choice, u: &[f64], s: &mut Vec<f64>, c: &mut Vec<Vec3>) {
        let i = choice.primitive;
        s.clear();
        match choice.pairing {
            Alignment::ArcLength => self.prepared.params_at_arc(i, u, s),
            _ => s.extend_from_slice(u),
        }
        c.resize(s.len(), Vec3::zeros());
        self.source.eval_into(i, s, c);
    }

    /// Whether [a, b] certainly fails the stop test, known without a fit: the test rejects
    /// segments that leave the area of focus, and a sample of [a, b] mapped into the chord frame
    /// of (a, b) lies beyond the area's bounding box widened by the test's margin. A fit would
    /// raise the boxFlag for that sample (the area holds every primitive, and mirror images when
    /// the set allows them), so skipping such segments changes no result. The bounding box keeps
    /// the check to a few operations per sample; segments that leave the area only between box
    /// and hull are left to the fit.
    fn surely_fails(&self, a: usize, b: usize) -> bool {
        if !self.acceptance.rejects_out_of_focus() {
            return false;
        }
        let Some(frame) = self.base_frame(a, b) else {
            return false;
        };
        let focus = self.prepared.focus(self.traj.dim());
        let margin = self.acceptance.focus_margin() * self.brush / frame.scale;
        (a..=b).any(|k| focus.clearly_outside(frame.to_chord(self.traj.point(k)), margin))
    }

    /// The best primitive on [a, b] (a < b) and its verdict.
    fn fit(&self, scratch: &mut Scratch, a: usize, b: usize) -> SegmentFit {
        match self.base_frame(a, b) {
            Some(frame) => self.fit_chord(scratch, a, b, frame),
            None => self.fit_dwell(a, b),
        }
    }

    /// A segment whose chord is (nearly) zero, drawn as one point: p_start.
    fn fit_dwell(&self, a: usize, b: usize) -> SegmentFit {
        let pa = self.traj.point(a);
        let (mut sse, mut worst, mut pme) = (0.0, 0.0, a);
        for k in a..=b {
            let e = (self.traj.point(k) - pa).norm_squared();
            sse += e;
            if e > worst {
                worst = e;
                pme = k;
            }
        }
        let fails = worst.sqrt() > self.brush / 2.0;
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
            worst,
            pme,
            out_of_focus: fails,
            needs_work: fails,
        }
    }

    /// The pairing a fit starts from: time for `Time`, arc length otherwise.
    fn default_pairing(&self) -> Alignment {
        if self.alignment == Alignment::Time {
            Alignment::Time
        } else {
            Alignment::ArcLength
        }
    }

    fn fit_chord(
        &self,
        scratch: &mut Scratch,
        a: usize,
        b: usize,
        frame: ChordFrame,
    ) -> SegmentFit {
        let (choice, _) = self.choose_on(scratch, a, b, &frame);
        let Scratch {
            u,
            time_u,
            s,
            c,
            errors,
            ..
        } = scratch;
        let u = if choice.pairing == Alignment::Time && self.alignment == Alignment::Best {
            &*time_u
        } else {
            &*u
        };
        self.finish(a, b, frame, choice, u, s, c, errors)
    }

    /// The fit of [a, b] with the primitive already chosen (by [`FitContext::choose_on`]): the
    /// same evaluation as [`FitContext::fit_chord`] makes after choosing.
    fn fit_chosen(&self, scratch: &mut Scratch, a: usize, b: usize, choice: Choice) -> SegmentFit {
        let Some(frame) = self.base_frame(a, b) else {
            return self.fit_dwell(a, b);
        };
        let Scratch {
            u, s, c, errors, ..
        } = scratch;
        self.align(choice.pairing, a, b, u);
        self.finish(a, b, frame, choice, u, s, c, errors)
    }

    /// The exact evaluation of `choice` on [a, b] at the alignment parameters `u` of its
    /// pairing; `s`, `c` and `errors` are scratch.
    #[allow(clippy::too_many_arguments)]
    fn finish(
        &self,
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
        self.evaluate(a, b, choice, frame, c, errors)
    }

    /// The primitive of least table score on [a, b] (Eq. 1, [`FitContext::choose`]) with a
    /// floor on the exact squared error its fit will have: scale^2 (sqrt(T) - sqrt(m) delta)^2
    /// for table score T over m samples and table deviation delta, less 1e-9 of it for
    /// rounding, and 0 when that is negative. Leaves the alignment parameters in the scratch
    /// buffers (`u`, and `time_u` under alignment `Best`) for the fit.
    fn choose_on(
        &self,
        scratch: &mut Scratch,
        a: usize,
        b: usize,
        frame: &ChordFrame,
    ) -> (Choice, f64) {
        let Scratch {
            u,
            time_u,
            at,
            time_at,
            q,
            ranking,
            ..
        } = scratch;
        q.clear();
        q.extend((a..=b).map(|k| frame.to_chord(self.traj.point(k))));
        let chord = frame.scale;
        let positions = |u: &[f64], at: &mut Vec<TablePos>| {
            at.clear();
            at.extend(u.iter().map(|&u| TablePos::of(u)));
        };
        let (choice, score) = if self.alignment == Alignment::Best {
            self.align(Alignment::Time, a, b, time_u);
            self.align(Alignment::ArcLength, a, b, u);
            positions(time_u, time_at);
            positions(u, at);
            self.choose(q, at, Some(time_at), chord, ranking)
        } else {
            self.align(self.default_pairing(), a, b, u);
            positions(u, at);
            self.choose(q, at, None, chord, ranking)
        };
        ranking.hint = choice.primitive;
        // Rounding of the chord frame's maps, in chord lengths: a few ulps of the coordinates.
        let rounding = 1e-14 * (1.0 + self.traj.point(a).norm() / chord);
        let delta = self.prepared.deviation(self.source, choice.primitive) + rounding;
        let root = score.max(0.0).sqrt() - (q.len() as f64).sqrt() * delta;
        let floor = if root > 0.0 {
            root * root * chord * chord * (1.0 - 1e-9)
        } else {
            0.0
        };
        (choice, floor)
    }

    /// The primitive (with mirror flag, roll and pairing) of least squared error on the
    /// chord-frame samples `q` at the table positions `at` of the arc-length or configured
    /// parameters (Eq. 1), and its table score.
    ///
    /// Segments of more than 2 `SCREEN` samples are screened first: every primitive is scored
    /// on `SCREEN + 1` evenly spread samples (in 2D all at once, [`PlanarSweep`](crate::sweep::PlanarSweep)),
    /// and only a shortlist (those within 1.5 times the best screening score, at least
    /// `SHORTLIST_MIN` and at most `SHORTLIST_MAX`) is scored on all samples.
    ///
    /// With `time_at` (alignment `Best`), each shortlisted primitive is also scored under time
    /// pairing unless the arc-length winner already fits within a quarter of the brush.
    fn choose(
        &self,
        q: &[Vec3],
        at: &[TablePos],
        time_at: Option<&[TablePos]>,
        chord: f64,
        ranking: &mut Ranking,
    ) -> (Choice, f64) {
        let m = q.len();
        let all = self.source.len();
        let pairing = self.default_pairing();
        // The hint (the previous fit's primitive, often the best again) first, so that the
        // bounds below cut the others' scores short; ties go to the lower index whatever the
        // order, so the order changes no result.
        let hint = ranking.hint.min(all - 1);
        let order = || std::iter::once(hint).chain((0..all).filter(move |&i| i != hint));
        let scored = |i: usize, q: &[Vec3], at: &[TablePos], pairing: Alignment, bound: f64| {
            self.score(i, q, at, pairing, bound).map(|e| {
                (
                    e.0,
                    Choice {
                        primitive: i,
                        mirrored: e.1,
                        roll: e.2,
                        pairing,
                    },
                    e.3,
                )
            })
        };
        let mut best = (
            f64::INFINITY,
            Choice {
                primitive: 0,
                mirrored: false,
                roll: 0.0,
                pairing,
            },
            0.0,
        );
        let better = |e: f64, i: usize, best: &(f64, Choice, f64)| {
            e < best.0 || (e == best.0 && i < best.1.primitive)
        };
        // At most `SHORTLIST_MAX` primitives, in a fixed array (a fit allocates nothing here).
        let mut shortlist = [usize::MAX; SHORTLIST_MAX];
        let mut listed = 0;
        let mut list = |i: usize| {
            if listed < SHORTLIST_MAX {
                shortlist[listed] = i;
                listed += 1;
            }
        };
        if m > 2 * SCREEN && all > SHORTLIST_MAX {
            // The screening samples: SCREEN + 1 evenly spread, the ends included.
            let Ranking {
                screen_q,
                screen_at,
                scores,
                plain,
                mirrored,
                ..
            } = ranking;
            for j in 0..=SCREEN {
                let k = j * (m - 1) / SCREEN;
                (screen_q[j], screen_at[j]) = (q[k], at[k]);
            }
            scores.clear();
            if self.traj.dim() == 2 {
                // Every primitive at once: the same sums as `score` gives each.
                let table = self.prepared.sweep(pairing == Alignment::ArcLength);
                table.scores(&screen_q[..], &screen_at[..], plain, mirrored);
                let mirror = self.source.allows_mirror();
                scores.extend(
                    plain
                        .iter()
                        .zip(mirrored.iter())
                        .enumerate()
                        .map(|(i, (&p, &r))| (if mirror && r < p { r } else { p }, i)),
                );
            } else {
                // Screening scores above 1.5 times the best so far never make the shortlist.
                let mut least = f64::INFINITY;
                for i in order() {
                    if let Some((e, _, _)) =
                        scored(i, &screen_q[..], &screen_at[..], pairing, 1.5 * least)
                    {
                        least = least.min(e);
                        scores.push((e, i));
                    }
                }
            }
            // The `SHORTLIST_MAX` least scores, by (score, index), by insertion.
            let mut top = [(f64::INFINITY, usize::MAX); SHORTLIST_MAX];
            for &(e, i) in scores.iter() {
                if (e, i) < top[SHORTLIST_MAX - 1] {
                    let at = top.partition_point(|&t| t < (e, i));
                    top.copy_within(at..SHORTLIST_MAX - 1, at + 1);
                    top[at] = (e, i);
                }
            }
            let bound = 1.5 * top[0].0;
            let keep = top
                .iter()
                .enumerate()
                .take_while(|(rank, (e, _))| {
                    *rank < SHORTLIST_MIN || (*e <= bound && *rank < SHORTLIST_MAX)
                })
                .count();
            top[..keep].iter().for_each(|&(_, i)| list(i));
            for &(_, i) in &top[..keep] {
                if let Some((e, ch, floor)) = scored(i, q, at, pairing, best.0)
                    && better(e, i, &best)
                {
                    best = (e, ch, floor);
                }
            }
        } else if self.traj.dim() == 2 {
            // Every primitive at once, both mirror flags: the same sums as `score` gives.
            let Ranking {
                plain, mirrored, ..
            } = ranking;
            let table = self.prepared.sweep(pairing == Alignment::ArcLength);
            table.scores(q, at, plain, mirrored);
            let mirror = self.source.allows_mirror();
            let mut top = [(f64::INFINITY, usize::MAX); SHORTLIST_MAX];
            for (i, (&p, &r)) in plain.iter().zip(mirrored.iter()).enumerate() {
                let (e, flip) = if mirror && r < p {
                    (r, true)
                } else {
                    (p, false)
                };
                if better(e, i, &best) {
                    let choice = Choice {
                        primitive: i,
                        mirrored: flip,
                        roll: 0.0,
                        pairing,
                    };
                    best = (e, choice, e);
                }
                if (e, i) < top[SHORTLIST_MAX - 1] {
                    let at = top.partition_point(|&t| t < (e, i));
                    top.copy_within(at..SHORTLIST_MAX - 1, at + 1);
                    top[at] = (e, i);
                }
            }
            if time_at.is_some() && !self.good(best.0, m, chord) {
                top.iter().filter(|t| t.1 < all).for_each(|&(_, i)| list(i));
            }
        } else {
            // Scores above the best so far are cut short; the best `SHORTLIST_MAX` are only
            // needed when time pairing follows, so those cut short are then scored again.
            let mut done: Vec<(f64, usize)> = Vec::with_capacity(all);
            let mut cut = Vec::new();
            for i in order() {
                match scored(i, q, at, pairing, best.0) {
                    Some((e, ch, floor)) => {
                        done.push((e, i));
                        if better(e, i, &best) {
                            best = (e, ch, floor);
                        }
                    }
                    None => cut.push(i),
                }
            }
            if time_at.is_some() && !self.good(best.0, m, chord) {
                let rank =
                    |x: &(f64, usize), y: &(f64, usize)| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1));
                done.sort_unstable_by(rank);
                done.truncate(SHORTLIST_MAX);
                for i in cut {
                    let bound = if done.len() < SHORTLIST_MAX {
                        f64::INFINITY
                    } else {
                        done[SHORTLIST_MAX - 1].0
                    };
                    if let Some((e, _, _)) = scored(i, q, at, pairing, bound) {
                        let at = done.partition_point(|&(f, j)| (f, j) < (e, i));
                        done.insert(at, (e, i));
                        done.truncate(SHORTLIST_MAX);
                    }
                }
                done.iter().for_each(|&(_, i)| list(i));
            }
        }
        if let Some(tu) = time_at.filter(|_| !self.good(best.0, m, chord)) {
            // The best few under arc-length pairing, once more under time pairing.
            for &i in &shortlist[..listed] {
                if let Some((e, ch, floor)) = scored(i, q, tu, Alignment::Time, best.0)
                    && e < best.0
                {
                    best = (e, ch, floor);
                }
            }
        }
        (best.1, best.2)
    }

    /// Whether a least squared error `sse` over `m` chord-frame samples (of a chord of length
    /// `chord`) is good enough to skip time pairing: time pairing can only matter where arc
    /// length leaves a visible residual, so it is skipped when the RMS error is below a quarter
    /// of the brush.
    fn good(&self, sse: f64, m: usize, chord: f64) -> bool {
        sse / m as f64 <= (0.25 * self.brush / chord).powi(2)
    }

    /// Least squared error of primitive `i` against chord-frame samples `q` at the table
    /// positions `at` of the alignment parameters under `pairing`, over the mirror image (2D,
    /// when allowed) or the roll about the chord (3D), with the mirror flag and roll that attain
    /// it; on the set's tables (linear interpolation between 257 points, about 1e-4 chord
    /// lengths off): it ranks the primitives, and the winner is then evaluated exactly.
    ///
    /// `None` when the error is known to exceed `bound` before every sample is read: the least
    /// error over the samples read so far never decreases as samples are added (each sample adds
    /// a non-negative term for every mirror flag and roll), so the primitive cannot attain a
    /// score within `bound`. In 2D the sums are of non-negative terms, so this holds in floating
    /// point exactly; in 3D the test allows 1e-9 of the sums' magnitude for rounding.
    fn score(
        &self,
        i: usize,
        q: &[Vec3],
        at: &[TablePos],
        pairing: Alignment,
        bound: f64,
    ) -> Option<(f64, bool, f64, f64)> {
        /// Samples between two checks of the bound.
        const CHUNK: usize = 4;
        let by_arc = pairing == Alignment::ArcLength;
        let p = self.prepared;
        if self.traj.dim() == 2 {
            let mirror = self.source.allows_mirror();
            let ramps = p.ramps(i, by_arc);
            let m = q.len().min(at.len());
            let (q, at) = (&q[..m], &at[..m]);
            let (mut plain, mut mirrored) = (0.0, 0.0);
            let mut k = 0;
            while k < m {
                let end = (k + CHUNK).min(m);
                for (q, at) in q[k..end].iter().zip(&at[k..end]) {
                    let (cx, cy) = at.planar(ramps);
                    let dx = (q.x - cx).powi(2);
                    plain += dx + (q.y - cy).powi(2);
                    mirrored += dx + (q.y + cy).powi(2);
                }
                let least = if mirror { plain.min(mirrored) } else { plain };
                if least > bound {
                    return None;
                }
                k = end;
            }
            Some(if mirror && mirrored < plain {
                (mirrored, true, 0.0, mirrored)
            } else {
                (plain, false, 0.0, plain)
            })
        } else {
            let (mut sx, mut syz, mut dot, mut cross) = (0.0, 0.0, 0.0, 0.0);
            for (qs, ats) in q.chunks(CHUNK).zip(at.chunks(CHUNK)) {
                for (q, &at) in qs.iter().zip(ats) {
                    let c = p.tabulated(i, at, by_arc);
                    sx += (q.x - c.x).powi(2);
                    syz += q.y * q.y + q.z * q.z + c.y * c.y + c.z * c.z;
                    dot += q.y * c.y + q.z * c.z;
                    cross += q.z * c.y - q.y * c.z;
                }
                // argmin over the roll phi of sum |q - R_x(phi) c|^2: phi = atan2(cross, dot).
                let least = sx + syz - 2.0 * dot.hypot(cross);
                if least - 1e-9 * (sx + syz) > bound {
                    return None;
                }
            }
            let least = sx + syz - 2.0 * dot.hypot(cross);
            Some((least, false, cross.atan2(dot), least - 1e-9 * (sx + syz)))
        }
    }

    /// Errors, focus and stop test of `choice` placed by `frame` on [a, b], with `c` the
    /// primitive at the segment's parameters; `errors` is scratch.
    fn evaluate(
        &self,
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
            let p = self.traj.point(k);
            let x_hat = if k == a || k == b {
                p
            } else {
                frame.to_world(c[j])
            };
            let e = (p - x_hat).norm_squared();
            sse += e;
            if e > worst {
                worst = e;
                pme = k;
            }
            errors.push(e.sqrt());
        }
        let out_of_focus = self.leaves_focus(a, &frame, errors);
        let accepted = self.judge(a, choice.primitive, &frame, errors, out_of_focus);
        SegmentFit {
            start: a,
            end: b,
            dim: self.traj.dim(),
            choice,
            frame: Some(frame),
            sse,
            worst,
            pme,
            out_of_focus,
            needs_work: !accepted,
        }
    }

    /// The boxFlag: whether a sample of the segment starting at `a` lies outside the area of
    /// focus widened by the stop test's margin. The area contains the curve, so only a sample
    /// whose aligned error exceeds the margin can leave it; those are checked, in the primitive's
    /// own frame (roll and mirror undone).
    fn leaves_focus(&self, a: usize, frame: &ChordFrame, errors: &[f64]) -> bool {
        let focus = self.prepared.focus(self.traj.dim());
        let margin = self.acceptance.focus_margin() * self.brush / frame.scale;
        errors.iter().enumerate().any(|(j, &e)| {
            e > margin * frame.scale
                && !focus.contains(frame.to_chord(self.traj.point(a + j)), margin)
        })
    }

    /// The stop test's verdict on primitive `i` placed by `frame` on the segment starting at `a`:
    /// the samples farther from the curve than the test's reach are pushed in order, until the
    /// verdict is known. The distance to the curve is at most the aligned error, so only samples
    /// whose error exceeds the reach are measured.
    fn judge(
        &self,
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
            let q = frame.to_chord(self.traj.point(a + j));
            let (offset, side) = lateral.nearest(q);
            let distance = offset.norm() * frame.scale;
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
mod tests {
    use super::*;
    use crate::{PreparedSet, StopRule, Trajectory};

    /// The line and two sine bumps of height 0.2, up and down.
    struct Bumps;
    impl PrimitiveSource for Bumps {
        fn name(&self) -> &str {
            "bumps"
        }
        fn precision(&self) -> f64 {
            0.05
        }
        fn len(&self) -> usize {
            3
        }
        fn primitive_name(&self, index: usize) -> &str {
            ["line", "up", "down"][index]
        }
        fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
            let h = [0.0, 0.2, -0.2][index];
            for (o, &s) in out.iter_mut().zip(s) {
                *o = Vec3::new(s, h * (std::f64::consts::PI * s).sin(), 0.0);
            }
        }
    }

    /// A wandering curve: loops and straight runs, 120 samples.
    fn wandering() -> Trajectory {
        let pts: Vec<[f64; 2]> = (0..120)
            .map(|k| {
                let t = k as f64 / 20.0;
                [t + 0.8 * (1.3 * t).sin(), 0.6 * (0.9 * t).cos() * t]
            })
            .collect();
        Trajectory::from_xy(&pts).unwrap()
    }

    #[test]
    fn the_focus_precheck_never_rejects_what_a_fit_accepts() {
        let traj = wandering();
        let prepared = PreparedSet::new(&Bumps).unwrap();
        let (mut pruned, mut total) = (0, 0);
        for rule in [StopRule::WITHIN, StopRule::Crossing, StopRule::Band] {
            let fitter = Fitter::new(&Bumps, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
            let mut scratch = Scratch::default();
            for a in (0..118).step_by(3) {
                for b in (a + 2..120).step_by(5) {
                    total += 1;
                    if fitter.context.surely_fails(a, b) {
                        pruned += 1;
                        assert!(
                            fitter.context.fit(&mut scratch, a, b).needs_work,
                            "{rule:?}: [{a}, {b}] pruned but accepted"
                        );
                    }
                }
            }
        }
        // The check must prune something to be worth having.
        assert!(pruned > total / 10, "{pruned} of {total} pruned");
    }

    #[test]
    fn a_rejected_segment_is_never_fitted_again() {
        let traj = wandering();
        let prepared = PreparedSet::new(&Bumps).unwrap();
        let rule = StopRule::Crossing;
        let mut fitter = Fitter::new(&Bumps, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
        let mut asked = 0;
        for a in (0..118).step_by(7) {
            for b in (a + 2..120).step_by(9) {
                asked += 1;
                let first = fitter.passing(a, b);
                let done = fitter.fits_done();
                // Asked again, in either form: the same answer and no new fit.
                assert_eq!(fitter.passing(a, b), first);
                assert_eq!(fitter.fits_done(), done, "[{a}, {b}] refitted");
                if let Some(f) = first {
                    assert_eq!(fitter.fit(a, b), f);
                    assert_eq!(fitter.fits_done(), done);
                }
            }
        }
        // Some segments were turned away without a fit.
        assert!(
            fitter.fits_done() < asked,
            "{} of {asked}",
            fitter.fits_done()
        );
    }

    #[test]
    fn a_floor_is_never_above_its_fit_and_a_chosen_fit_is_the_fit() {
        let prepared = PreparedSet::new(&Heights::new()).unwrap();
        let (mut tight, mut total, mut surely_failing) = (0, 0, 0);
        let cases = [StopRule::Crossing, StopRule::Within(0.5)]
            .into_iter()
            .flat_map(|rule| [(wandering(), rule), (wandering_3d(), rule)]);
        for (traj, rule) in cases {
            for alignment in [Alignment::Time, Alignment::ArcLength, Alignment::Best] {
                let set = Heights::new();
                let mut floors = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
                let mut direct = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
                for a in (0..110).step_by(3) {
                    for b in (a + 2..120).step_by(4) {
                        let (fails, sse) = floors.floor(a, b);
                        // The fit resumed from the cached choice, bit for bit the direct one.
                        let fit = floors.fit(a, b);
                        assert_eq!(fit, direct.fit(a, b), "[{a}, {b}] {alignment:?}");
                        assert!(fails <= u8::from(fit.needs_work), "[{a}, {b}] fails");
                        surely_failing += usize::from(fails);
                        assert!(sse <= fit.sse, "[{a}, {b}]: floor {sse} above {}", fit.sse);
                        // Once fitted, the floor is the fit's own key.
                        assert_eq!(floors.floor(a, b), (u8::from(fit.needs_work), fit.sse));
                        total += 1;
                        if sse >= 0.95 * fit.sse {
                            tight += 1;
                        }
                    }
                }
            }
        }
        // Floors far below their fits would prune nothing; under a rule with a level beyond
        // which it rejects, long failing segments are known to fail from their floor.
        assert!(
            tight > total * 3 / 4,
            "{tight} of {total} floors within 5 %"
        );
        assert!(
            surely_failing > total / 10,
            "{surely_failing} of {total} known to fail"
        );
    }

    #[test]
    fn every_primitive_at_once_scores_what_each_scores_alone() {
        let (heights, mirrored) = (Heights::new(), MirroredHeights(Heights::new()));
        for set in [&heights as &dyn PrimitiveSource, &mirrored] {
            sweep_agrees(set);
        }
    }

    /// The heights, mirror images allowed.
    struct MirroredHeights(Heights);
    impl PrimitiveSource for MirroredHeights {
        fn name(&self) -> &str {
            "mirrored heights"
        }
        fn precision(&self) -> f64 {
            self.0.precision()
        }
        fn len(&self) -> usize {
            self.0.len()
        }
        fn primitive_name(&self, index: usize) -> &str {
            self.0.primitive_name(index)
        }
        fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
            self.0.eval_into(index, s, out);
        }
        fn allows_mirror(&self) -> bool {
            true
        }
    }

    fn sweep_agrees(set: &dyn PrimitiveSource) {
        let prepared = PreparedSet::new(set).unwrap();
        let traj = wandering();
        let rule = StopRule::WITHIN;
        let fitter = Fitter::new(set, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
        let c = &fitter.context;
        let (mut u, mut plain, mut mirrored) = (Vec::new(), Vec::new(), Vec::new());
        for a in (0..110).step_by(5) {
            for b in (a + 2..120).step_by(9) {
                let frame = c.base_frame(a, b).unwrap();
                let q: Vec<Vec3> = (a..=b).map(|k| frame.to_chord(traj.point(k))).collect();
                for pairing in [Alignment::ArcLength, Alignment::Time] {
                    c.align(pairing, a, b, &mut u);
                    let at: Vec<TablePos> = u.iter().map(|&u| TablePos::of(u)).collect();
                    let by_arc = pairing == Alignment::ArcLength;
                    prepared
                        .sweep(by_arc)
                        .scores(&q, &at, &mut plain, &mut mirrored);
                    for i in 0..set.len() {
                        let (e, flip, _, _) = c.score(i, &q, &at, pairing, f64::INFINITY).unwrap();
                        let flipped = set.allows_mirror() && mirrored[i] < plain[i];
                        let swept = if flipped { mirrored[i] } else { plain[i] };
                        assert_eq!(swept.to_bits(), e.to_bits(), "[{a}, {b}] {i} {pairing}");
                        assert_eq!(flipped, flip);
                    }
                }
            }
        }
    }

    #[test]
    fn the_tables_lie_within_their_deviation() {
        let set = Heights::new();
        let prepared = PreparedSet::new(&set).unwrap();
        for i in 0..set.len() {
            let delta = prepared.deviation(&set, i);
            assert!(delta > 0.0 && delta < 1e-3, "{i}: {delta}");
            let u: Vec<f64> = (0..=5000).map(|k| k as f64 / 5000.0).collect();
            let mut s = Vec::new();
            prepared.params_at_arc(i, &u, &mut s);
            for (by_arc, s) in [(false, &u), (true, &s)] {
                let mut exact = vec![Vec3::zeros(); u.len()];
                set.eval_into(i, s, &mut exact);
                for (&u, e) in u.iter().zip(&exact) {
                    let off = (prepared.tabulated(i, TablePos::of(u), by_arc) - e).norm();
                    assert!(off <= delta, "{i} at {u} ({by_arc}): {off} > {delta}");
                }
            }
        }
    }

    /// The wandering curve lifted into 3D (a helix-like climb), 120 samples.
    fn wandering_3d() -> Trajectory {
        let pts = wandering()
            .points()
            .iter()
            .enumerate()
            .map(|(k, p)| Vec3::new(p.x, p.y, 0.4 * (k as f64 / 15.0).sin()))
            .collect();
        Trajectory::new(3, pts).unwrap()
    }

    #[test]
    fn a_bounded_score_is_the_score_or_shows_it_exceeds_the_bound() {
        let prepared = PreparedSet::new(&Bumps).unwrap();
        let rule = StopRule::WITHIN;
        let (mut cut, mut total) = (0, 0);
        for traj in [wandering(), wandering_3d()] {
            let fitter = Fitter::new(&Bumps, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
            let c = &fitter.context;
            let mut u = Vec::new();
            for a in (0..110).step_by(4) {
                for b in (a + 2..120).step_by(7) {
                    let frame = c.base_frame(a, b).unwrap();
                    let q: Vec<Vec3> = (a..=b).map(|k| frame.to_chord(traj.point(k))).collect();
                    for pairing in [Alignment::ArcLength, Alignment::Time] {
                        c.align(pairing, a, b, &mut u);
                        let at: Vec<TablePos> = u.iter().map(|&u| TablePos::of(u)).collect();
                        for i in 0..Bumps.len() {
                            let full = c.score(i, &q, &at, pairing, f64::INFINITY).unwrap();
                            for factor in [0.3, 0.9, 1.0, 1.1, 3.0] {
                                let bound = factor * full.0;
                                total += 1;
                                match c.score(i, &q, &at, pairing, bound) {
                                    // Whenever it answers, the answer is the full one, bit for bit.
                                    Some(s) => assert_eq!(s, full),
                                    None => {
                                        cut += 1;
                                        assert!(
                                            full.0 > bound,
                                            "[{a}, {b}] {i}: cut within its bound"
                                        );
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        // Bounds below the score must cut it short in most cases to be worth having.
        assert!(cut > total / 4, "{cut} of {total} cut short");
    }

    /// Sine bumps of nine heights, from -0.4 to 0.4: enough primitives to be screened.
    struct Heights(Vec<String>);
    impl Heights {
        fn new() -> Self {
            Heights((0..9).map(|k| format!("bump{k}")).collect())
        }
    }
    impl PrimitiveSource for Heights {
        fn name(&self) -> &str {
            "heights"
        }
        fn precision(&self) -> f64 {
            0.05
        }
        fn len(&self) -> usize {
            self.0.len()
        }
        fn primitive_name(&self, index: usize) -> &str {
            &self.0[index]
        }
        fn eval_into(&self, index: usize, s: &[f64], out: &mut [Vec3]) {
            let h = 0.1 * index as f64 - 0.4;
            for (o, &s) in out.iter_mut().zip(s) {
                *o = Vec3::new(s, h * (std::f64::consts::PI * s).sin(), 0.0);
            }
        }
    }

    #[test]
    fn the_primitive_scored_first_changes_no_fit() {
        let set = Heights::new();
        let prepared = PreparedSet::new(&set).unwrap();
        for traj in [wandering(), wandering_3d()] {
            for alignment in [Alignment::Best, Alignment::ArcLength, Alignment::Time] {
                let rule = StopRule::Crossing;
                let fitter = Fitter::new(&set, &prepared, &traj, alignment, &rule, 0.3, 0.0);
                let mut scratch = Scratch::default();
                // Short segments (every primitive scored in full) and long ones (screened).
                for a in (0..110).step_by(6) {
                    for b in (a + 2..120).step_by(11) {
                        let fits: Vec<SegmentFit> = (0..set.len())
                            .map(|hint| {
                                scratch.ranking.hint = hint;
                                fitter.context.fit(&mut scratch, a, b)
                            })
                            .collect();
                        assert!(fits.iter().all(|f| *f == fits[0]), "[{a}, {b}] {alignment}");
                    }
                }
            }
        }
    }
}
