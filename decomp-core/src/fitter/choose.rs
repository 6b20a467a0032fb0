//! Choosing the primitive of a segment: every primitive scored on the set's tables (Eq. 1), long
//! segments screened first, and a floor on the exact fit's squared error.

use super::{FitContext, Samples, Scratch};
use crate::fit::Choice;
use crate::prepared::TablePos;
use crate::{Alignment, ChordFrame, Pairing, PrimitiveSource, Vec3};

/// Samples scored per primitive when screening a long segment (and one more).
pub(super) const SCREEN: usize = 16;
/// Fewest primitives kept after screening.
const SHORTLIST_MIN: usize = 1;
/// Most primitives kept after screening.
const SHORTLIST_MAX: usize = 4;

/// The screening samples of a segment under one pairing ([`FitContext::screen`]): in its
/// chord frame, their table positions, the order they are read in (farthest from the corridor
/// first), and the two bounds, in chord lengths squared: a sample farther than `far` from its
/// tabulated point fails a placement, a table score of `dear` or more costs too much.
#[derive(Clone, Copy)]
struct Screening<'s> {
    q: &'s [Vec3; SCREEN + 1],
    at: &'s [TablePos; SCREEN + 1],
    order: [usize; SCREEN + 1],
    by_arc: bool,
    far: f64,
    dear: f64,
}

/// What a few samples of a segment show of any fit of it ([`FitContext::screen`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Screened {
    /// Every fit fails the stop test.
    Fails,
    /// Every fit fails or costs at least the budget.
    TooCostly,
    /// Some fit might pass within the budget.
    Open,
}

/// What ranking the primitives keeps from fit to fit: the previous winner, and buffers for the
/// screening of long segments and the scores of every primitive at once.
#[derive(Default)]
pub(super) struct Ranking {
    /// The primitive of the previous fit: scored first by the next one.
    pub(super) hint: usize,
    /// A long segment's screening samples and their table positions.
    pub(super) screen_q: [Vec3; SCREEN + 1],
    pub(super) screen_at: [TablePos; SCREEN + 1],
    /// (screening score, primitive) for every primitive.
    pub(super) scores: Vec<(f64, usize)>,
    /// Every primitive's planar score, plain and mirrored (screening samples, or a short
    /// segment's samples).
    pub(super) plain: Vec<f64>,
    pub(super) mirrored: Vec<f64>,
}

impl<S: PrimitiveSource + ?Sized> FitContext<'_, S> {
    /// The primitive of least table score on [a, b] (Eq. 1, [`FitContext::choose`]) with a
    /// floor on the exact squared error its fit will have: scale^2 (sqrt(T) - sqrt(m) delta)^2
    /// for table score T over m samples and table deviation delta, less 1e-9 of it for
    /// rounding, and 0 when that is negative. Leaves the alignment parameters in the scratch
    /// buffers (`u`, and `time_u` under alignment `Best`) for the fit.
    pub(super) fn choose_on<V: Samples + ?Sized>(
        &self,
        view: &V,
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
        q.extend((a..=b).map(|k| frame.to_chord(view.at(k))));
        let chord = frame.scale;
        let positions = |u: &[f64], at: &mut Vec<TablePos>| {
            at.clear();
            at.extend(u.iter().map(|&u| TablePos::of(u)));
        };
        let (choice, score) = if self.alignment == Alignment::Best {
            self.align(Pairing::Time, a, b, time_u);
            self.align(Pairing::ArcLength, a, b, u);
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
        let origin = self
            .traj
            .sample(a)
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        let rounding = 1e-14 * (1.0 + origin / chord);
        let delta = self.prepared.deviation(self.source, choice.primitive) + rounding;
        let root = score.max(0.0).sqrt() - (q.len() as f64).sqrt() * delta;
        let floor = if root > 0.0 {
            root * root * chord * chord * (1.0 - 1e-9)
        } else {
            0.0
        };
        (choice, floor)
    }

    /// Whether `SCREEN + 1` evenly spread samples of [a, b] (the ends included) already show
    /// that no fit of it is of use: that whichever primitive, mirror flag, roll and pairing a
    /// fit keeps, it fails the stop test or costs `budget` or more ([`SegmentFit::cost`]).
    /// `None` for a segment of at most 2 `SCREEN` samples or a folded one, where the screen
    /// would cost about what a choice does.
    ///
    /// With delta the set's slack (no primitive's table lies farther than delta from its exact
    /// curve, chord lengths), scale the chord's length, and a placement of a primitive read at
    /// the screening samples' table positions q_k -> c(u_k):
    ///
    /// - it *fails* when a sample lies farther than L / scale + delta from its tabulated point
    ///   (in 3D in (x, radius) about the chord, a distance no roll changes), L the level beyond
    ///   which the stop test rejects every segment ([`Acceptance::rejects_beyond`]): the exact
    ///   curve is then farther than L / scale, the aligned error above L;
    /// - it *costs too much* when its table score over these samples is at least
    ///   (sqrt(budget) / scale + sqrt(SCREEN + 1) delta)^2: the exact squared error over them,
    ///   hence over all samples, is then at least `budget` (the ends are exact, the other
    ///   samples add non-negative terms).
    ///
    /// First the set's corridor ([`PreparedSet::corridor`]): a sample far from where any
    /// primitive can be at its u fails every placement at once. Then placement by placement,
    /// each read until one of the two shows (samples farthest from the corridor first, the
    /// previous fit's primitive first), and the first placement that shows neither ends the
    /// screen: `Screened::Open`. Each bound carries 1e-9 of room for rounding.
    pub(super) fn screen(
        &self,
        scratch: &mut Scratch,
        a: usize,
        b: usize,
        frame: &ChordFrame,
        budget: f64,
    ) -> Option<Screened> {
        let m = b - a + 1;
        if self.wide || m <= 2 * SCREEN {
            return None;
        }
        let level = self.acceptance.rejects_beyond(self.brush, self.noise);
        if level.is_none() && !budget.is_finite() {
            return None;
        }
        let ranking = &mut scratch.ranking;
        for j in 0..=SCREEN {
            let k = a + j * (m - 1) / SCREEN;
            ranking.screen_q[j] = frame.to_chord(self.traj.point(k));
        }
        let pairings: &[Pairing] = match self.alignment.pairing() {
            Some(p) => &[p][..],
            None => &[Pairing::ArcLength, Pairing::Time][..],
        };
        let chord = frame.scale;
        let origin = self
            .traj
            .sample(a)
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        let delta = self.prepared.slack(self.source) + 1e-14 * (1.0 + origin / chord);
        let room = 1.0 + 1e-9;
        // Squared distances (chord lengths) beyond which a sample fails a placement, and
        // table scores from which a placement costs too much.
        let far = level.map_or(f64::INFINITY, |l| (l * room / chord + delta).powi(2) * room);
        let dear = if budget.is_finite() {
            ((budget.max(0.0)).sqrt() * room / chord + ((SCREEN + 1) as f64).sqrt() * delta).powi(2)
                * room
        } else {
            f64::INFINITY
        };
        let radial = self.traj.dim() == 3;
        let mirror = self.source.allows_mirror();
        let all = self.source.len();
        let hint = ranking.hint.min(all - 1);
        let mut all_fail = true;
        for &pairing in pairings {
            let by_arc = pairing == Pairing::ArcLength;
            self.screen_positions(a, b, by_arc, &mut ranking.screen_at);
            let (q, at) = (&ranking.screen_q, &ranking.screen_at);
            // The corridor: each sample's least squared distance to any placement.
            let corridor = self.prepared.corridor(by_arc, radial);
            let mut gap = [(0.0f64, 0u8); SCREEN + 1];
            for (j, (q, at)) in q.iter().zip(at).enumerate() {
                let y = if radial { q.y.hypot(q.z) } else { q.y };
                let [x_lo, x_hi, y_lo, y_hi] = corridor[at.entry().0];
                let dx = (x_lo - q.x).max(q.x - x_hi).max(0.0);
                let dy = (y_lo - y).max(y - y_hi).max(0.0);
                gap[j] = (dx * dx + dy * dy, j as u8);
            }
            if gap.iter().any(|g| g.0 > far) {
                continue;
            }
            gap.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
            let samples = Screening {
                q,
                at,
                order: gap.map(|g| usize::from(g.1)),
                by_arc,
                far,
                dear,
            };
            for i in std::iter::once(hint).chain((0..all).filter(|&i| i != hint)) {
                let (fails, open) = if radial {
                    self.screen_rolled(i, &samples)
                } else {
                    self.screen_planar(i, &samples, mirror)
                };
                if open {
                    return Some(Screened::Open);
                }
                all_fail &= fails;
            }
        }
        Some(if all_fail {
            Screened::Fails
        } else {
            Screened::TooCostly
        })
    }

    /// Primitive `i` on the screening samples in the plane ([`FitContext::screen`]), plain and
    /// mirrored (when `mirror`): (every placement read fails, some placement shows neither).
    fn screen_planar(&self, i: usize, samples: &Screening<'_>, mirror: bool) -> (bool, bool) {
        let Screening {
            q,
            at,
            order,
            by_arc,
            far,
            dear,
        } = *samples;
        let ramps = self.prepared.ramps(i, by_arc);
        let (mut sum, mut sum_m) = (0.0, 0.0);
        let (mut fails, mut fails_m) = (false, !mirror);
        let (mut costly, mut costly_m) = (false, false);
        for &k in &order {
            let (cx, cy) = at[k].planar(ramps);
            let dx = (q[k].x - cx).powi(2);
            let (d, d_m) = (dx + (q[k].y - cy).powi(2), dx + (q[k].y + cy).powi(2));
            sum += d;
            sum_m += d_m;
            fails |= d > far;
            fails_m |= d_m > far;
            costly |= sum >= dear;
            costly_m |= sum_m >= dear;
            if (fails || costly) && (fails_m || costly_m) {
                return (fails && fails_m, false);
            }
        }
        (false, true)
    }

    /// Primitive `i` on the screening samples about the chord ([`FitContext::screen`]): the
    /// distance in (x, radius) for failing, the least score over the roll for the cost.
    fn screen_rolled(&self, i: usize, samples: &Screening<'_>) -> (bool, bool) {
        let Screening {
            q,
            at,
            order,
            by_arc,
            far,
            dear,
        } = *samples;
        for &k in &order {
            let c = self.prepared.tabulated(i, at[k], by_arc);
            let radial = q[k].y.hypot(q[k].z) - c.y.hypot(c.z);
            if (q[k].x - c.x).powi(2) + radial * radial > far {
                return (true, false);
            }
        }
        let pairing = if by_arc {
            Pairing::ArcLength
        } else {
            Pairing::Time
        };
        // `score` answers `None` when its least score (less its rounding allowance) exceeds
        // the bound; at the bound or above it costs too much as well.
        match self.score(i, &q[..], &at[..], pairing, dear) {
            Some(e) if e.3 < dear => (false, true),
            _ => (false, false),
        }
    }

    /// The table positions of the screening samples of [a, b] (m > 2 `SCREEN` samples) under
    /// arc-length (`by_arc`) or time pairing: the alignment parameters as
    /// [`FitContext::align`] computes them ([`normalised`](crate::alignment)), at the samples.
    fn screen_positions(&self, a: usize, b: usize, by_arc: bool, at: &mut [TablePos; SCREEN + 1]) {
        let m = b - a + 1;
        let v = if by_arc && self.arc[b] > self.arc[a] {
            &self.arc
        } else {
            &self.times
        };
        let span = v[b] - v[a];
        for (j, at) in at.iter_mut().enumerate() {
            let k = a + j * (m - 1) / SCREEN;
            let u = if j == 0 {
                0.0
            } else if j == SCREEN {
                1.0
            } else if span > 0.0 {
                ((v[k] - v[a]) / span).clamp(0.0, 1.0)
            } else {
                (k - a) as f64 / (m - 1) as f64
            };
            *at = TablePos::of(u);
        }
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
    pub(super) fn choose(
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
        let scored = |i: usize, q: &[Vec3], at: &[TablePos], pairing: Pairing, bound: f64| {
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
                let table = self.prepared.sweep(pairing == Pairing::ArcLength);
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
            let table = self.prepared.sweep(pairing == Pairing::ArcLength);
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
                if let Some((e, ch, floor)) = scored(i, q, tu, Pairing::Time, best.0)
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
    pub(super) fn good(&self, sse: f64, m: usize, chord: f64) -> bool {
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
    pub(super) fn score(
        &self,
        i: usize,
        q: &[Vec3],
        at: &[TablePos],
        pairing: Pairing,
        bound: f64,
    ) -> Option<(f64, bool, f64, f64)> {
        /// Samples between two checks of the bound.
        const CHUNK: usize = 4;
        let by_arc = pairing == Pairing::ArcLength;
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
}
