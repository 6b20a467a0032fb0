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
        let delta =
            self.prepared.deviation(self.source, choice.primitive) + self.rounding(a, chord);
        let root = score.max(0.0).sqrt() - (q.len() as f64).sqrt() * delta;
        let floor = if root > 0.0 {
            root * root * chord * chord * (1.0 - 1e-9)
        } else {
            0.0
        };
        (choice, floor)
    }

    /// Rounding of the chord frame's maps of segment [a, ..] (a chord of length `chord`), in
    /// chord lengths: a few ulps of the coordinates.
    pub(super) fn rounding(&self, a: usize, chord: f64) -> f64 {
        let origin = self
            .traj
            .sample(a)
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        1e-14 * (1.0 + origin / chord)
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
                // (A plain square root here: it is within a few units of the last place of
                // `hypot`, far inside the 1e-9 the test allows, at a fraction of the cost.)
                let least = sx + syz - 2.0 * (dot * dot + cross * cross).sqrt();
                if least - 1e-9 * (sx + syz) > bound {
                    return None;
                }
            }
            let least = sx + syz - 2.0 * dot.hypot(cross);
            Some((least, false, cross.atan2(dot), least - 1e-9 * (sx + syz)))
        }
    }
}
