//! The screen of a long segment before its primitive is chosen: a few samples that show no fit
//! of it can pass the stop test within a budget (docs/algorithm.md Section 8, rule 5).

use super::choose::SCREEN;
use super::{FitContext, Scratch, pairing_params};
use crate::corridor::{Bounds, Corridors, Group, Leaf, gap2};
use crate::prepared::TablePos;
use crate::{ChordFrame, Pairing, PrimitiveSource, Trajectory, Vec3};

/// Room each bound of the screen leaves for rounding: 1e-9 of it.
const ROOM: f64 = 1.0 + 1e-9;

/// The screening samples of a segment under one pairing ([`FitContext::screen_placements`]):
/// in its chord frame, their table positions, the order they are read in (farthest from the
/// corridor first), and the two bounds, in chord lengths squared: a sample farther than `far`
/// from its tabulated point fails a placement, a table score of `dear` or more costs too much.
#[derive(Clone, Copy)]
struct Screening<'s> {
    q: &'s [Vec3; SCREEN + 1],
    at: &'s [TablePos; SCREEN + 1],
    order: [usize; SCREEN + 1],
    by_arc: bool,
    far: f64,
    dear: f64,
}

/// A pairing the corridor left open: its screening samples' table positions, and the order
/// the placements read them in.
#[derive(Clone, Copy, Default)]
struct Lane {
    by_arc: bool,
    at: [TablePos; SCREEN + 1],
    order: [usize; SCREEN + 1],
}

/// What the screen's first step ([`FitContext::screen_corridor`]) leaves for its second
/// ([`FitContext::screen_placements`]): the screening samples in the chord frame and the
/// pairings the corridor left open. Reused from segment to segment.
#[derive(Default)]
pub(super) struct ScreenState {
    q: [Vec3; SCREEN + 1],
    lanes: [Lane; 2],
    open: usize,
    /// The set's slack plus the chord frame's rounding, chord lengths.
    delta: f64,
    far: f64,
}

/// A chord-frame point's distance from the chord's axis, sqrt(y^2 + z^2): within a few units
/// of the last place of `hypot` (the screen's bounds leave 1e-9 of room), at a fraction of
/// its cost.
#[inline]
fn radius(p: Vec3) -> f64 {
    (p.y * p.y + p.z * p.z).sqrt()
}

/// The screen's failing test against boxes only, to ask of many segments: whether, under
/// every pairing the alignment may choose, some screening sample of a segment lies farther than
/// any passing fit can place it from the corridor's box at its table position, or from each
/// group's box ([`Corridors`]). The same bound and table positions as
/// [`FitContext::screen_corridor`] (Section 8, rule 5; every group box holds its leaves'
/// tables, so a sample far from all of them is far from every placement), with the chord
/// frame's map written out and no placement read: every fit of a segment it fails fails the
/// stop test.
pub(crate) struct CorridorTest<'f> {
    traj: &'f Trajectory,
    arc: &'f [f64],
    times: &'f [f64],
    /// Each pairing the alignment may choose (by arc length or not) and its corridor.
    lanes: [Option<(bool, &'f Corridors)>; 2],
    level: f64,
    slack: f64,
    tiny: f64,
    radial: bool,
}

impl CorridorTest<'_> {
    /// Whether every fit of [a, b] surely fails the stop test, by its screening samples and
    /// the boxes; `false` for a segment the screen does not screen (2 `SCREEN` samples or
    /// fewer, or a chord shorter than a dwell's).
    pub(crate) fn fails(&self, a: usize, b: usize) -> bool {
        let m = b - a + 1;
        if m <= 2 * SCREEN {
            return false;
        }
        let (pa, pb) = (self.traj.point(a), self.traj.point(b));
        let d = pb - pa;
        let chord2 = d.norm_squared();
        let chord = chord2.sqrt();
        if !(chord > self.tiny && chord.is_finite()) {
            return false;
        }
        // As `FitContext::rounding`: a few ulps of the coordinates, in chord lengths.
        let delta = self.slack + 1e-14 * (1.0 + pa.norm() / chord);
        let far = (self.level * ROOM / chord + delta).powi(2) * ROOM;
        // Screening sample j in chord lengths: along the chord, and across it (signed in the
        // plane, the distance from the chord's line where primitives roll); each computed once.
        let mut points = [(f64::NAN, 0.0); SCREEN + 1];
        let mut point = |j: usize| {
            if points[j].0.is_nan() {
                let v = self.traj.point(a + j * (m - 1) / SCREEN) - pa;
                let along = v.dot(&d) / chord2;
                let across = if self.radial {
                    (v - d * along).norm() / chord
                } else {
                    (d.x * v.y - d.y * v.x) / chord2
                };
                points[j] = (along, across);
            }
            points[j]
        };
        // The middle sample against each pairing's hull first: far from the hull, it is far
        // from the corridor at every table position, and no table position need be read.
        let (along, across) = point(CORRIDOR_ORDER[0]);
        if self
            .lanes
            .iter()
            .flatten()
            .all(|(_, corridor)| gap2(&corridor.hull, along, across) > far)
        {
            return true;
        }
        self.lanes.iter().flatten().all(|&(by_arc, corridor)| {
            let u = screening_u(pairing_params(self.arc, self.times, a, b, by_arc), a, b);
            let mut entries = [usize::MAX; SCREEN + 1];
            let mut entry = |j: usize| {
                if entries[j] == usize::MAX {
                    entries[j] = TablePos::of(u(j)).entry().0;
                }
                entries[j]
            };
            let mut far_from = |boxes: &[Bounds]| {
                CORRIDOR_ORDER.iter().any(|&j| {
                    let (along, across) = point(j);
                    gap2(&boxes[entry(j)], along, across) > far
                })
            };
            // Far from the whole corridor, or from every group's boxes (each group's box holds
            // its leaves' tables): every placement fails.
            far_from(&corridor.all) || corridor.groups.iter().all(|g| far_from(&g.boxes))
        })
    }
}

/// The alignment parameter of each screening sample j (0..=`SCREEN`) of [a, b] from the
/// sample parameters `v` (arc length or time), as [`FitContext::align`] computes it
/// ([`normalised`](crate::alignment)): 0 and 1 at the ends, evenly spread when `v` does not
/// grow over the segment. What every sample shares is computed once.
#[inline]
fn screening_u(v: &[f64], a: usize, b: usize) -> impl Fn(usize) -> f64 + '_ {
    let m = b - a + 1;
    let (start, span) = (v[a], v[b] - v[a]);
    let grows = span > 0.0;
    move |j| {
        let k = a + j * (m - 1) / SCREEN;
        if j == 0 {
            0.0
        } else if j == SCREEN {
            1.0
        } else if grows {
            ((v[k] - start) / span).clamp(0.0, 1.0)
        } else {
            (k - a) as f64 / (m - 1) as f64
        }
    }
}

/// The screening samples' indices (0..=SCREEN) in the order the corridor reads them: the
/// middle first, then the quarters and eighths, the ends (which lie on the chord) last, so
/// that a segment far out of the corridor is usually seen so at the first sample.
const CORRIDOR_ORDER: [usize; SCREEN + 1] =
    [8, 4, 12, 2, 6, 10, 14, 1, 3, 5, 7, 9, 11, 13, 15, 0, 16];

/// What the corridor shows of a segment ([`FitContext::screen_corridor`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Corridor {
    /// The segment is not screened (short, folded, or no bound to screen against).
    Unscreened,
    /// Under every pairing a sample lies farther from the corridor than any passing fit can.
    Fails,
    /// Some pairing is left to [`FitContext::screen_placements`].
    Open,
}

/// What a few samples of a segment show of any fit of it ([`FitContext::screen_placements`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Screened {
    /// Every fit fails the stop test.
    Fails,
    /// Every fit fails or costs at least the budget.
    TooCostly,
    /// Some fit might pass within the budget.
    Open,
}

impl<S: PrimitiveSource + ?Sized> FitContext<'_, S> {
    /// The screen's first step: whether `SCREEN + 1` evenly spread samples of [a, b] (the ends
    /// included) show that every fit of it fails the stop test before any primitive is read.
    /// `Unscreened` for a segment of at most 2 `SCREEN` samples, where the screen would cost
    /// about what a choice does, and when neither a level nor `budget` bounds the fits of use.
    ///
    /// With delta the set's slack (no primitive's table lies farther than delta from its exact
    /// curve, chord lengths) plus the chord frame's rounding, scale the chord's length, and
    /// L the level beyond which the stop test rejects every segment
    /// ([`Acceptance::rejects_beyond`]): a placement of a primitive read at the screening
    /// samples' table positions q_k -> c(u_k) *fails* when a sample lies farther than
    /// L / scale + delta from its tabulated point (in 3D in (x, radius) about the chord, a
    /// distance no roll changes; in D >= 4 the same, read without the fold,
    /// [`FitContext::about_chord`]), since the exact curve is then farther than L / scale and
    /// the aligned error above L. The set's corridor ([`PreparedSet::corridor`]) holds every
    /// primitive's tabulated point at each u: a sample farther than that from it fails every
    /// placement of the pairing at once. Each bound carries 1e-9 of room for rounding.
    pub(super) fn screen_corridor(
        &self,
        state: &mut ScreenState,
        a: usize,
        b: usize,
        frame: &ChordFrame,
        budget: f64,
    ) -> Corridor {
        let m = b - a + 1;
        if m <= 2 * SCREEN {
            return Corridor::Unscreened;
        }
        let level = self.level;
        if level.is_none() && !budget.is_finite() {
            return Corridor::Unscreened;
        }
        let chord = frame.scale;
        state.delta = self.prepared.slack(self.source) + self.rounding(a, chord);
        state.far = level.map_or(f64::INFINITY, |l| {
            (l * ROOM / chord + state.delta).powi(2) * ROOM
        });
        let pairings: &[Pairing] = match self.alignment.pairing() {
            Some(p) => &[p][..],
            None => &[Pairing::ArcLength, Pairing::Time][..],
        };
        let radial = self.wide || self.traj.dim() == 3;
        // The samples in the chord frame, each computed when first read.
        let mut have_q = 0u32;
        state.open = 0;
        for &pairing in pairings {
            let by_arc = pairing == Pairing::ArcLength;
            let lane = &mut state.lanes[state.open];
            lane.by_arc = by_arc;
            let position = self.screen_position(a, b, by_arc);
            // Each sample's least squared distance to any placement, the middle first; out at
            // the first that lies too far.
            let corridor = self.prepared.corridor(by_arc, radial);
            let mut gap = [(0.0f64, 0u8); SCREEN + 1];
            let mut within = true;
            for &j in &CORRIDOR_ORDER {
                if have_q & (1 << j) == 0 {
                    let k = a + j * (m - 1) / SCREEN;
                    state.q[j] = if self.wide {
                        self.about_chord(a, b, k, chord)
                    } else {
                        frame.to_chord(self.traj.point(k))
                    };
                    have_q |= 1 << j;
                }
                let q = state.q[j];
                lane.at[j] = position(j);
                let y = if radial { radius(q) } else { q.y };
                gap[j] = (gap2(&corridor[lane.at[j].entry().0], q.x, y), j as u8);
                if gap[j].0 > state.far {
                    within = false;
                    break;
                }
            }
            if within {
                gap.sort_unstable_by(|x, y| y.0.total_cmp(&x.0));
                lane.order = gap.map(|g| usize::from(g.1));
                state.open += 1;
            }
        }
        if state.open == 0 {
            Corridor::Fails
        } else {
            Corridor::Open
        }
    }

    /// The screen's failing test against boxes, ready to ask of many segments
    /// ([`CorridorTest`]); `None` where it has no level to test against, and for folded
    /// segments (D >= 4), which it leaves to the screen.
    pub(super) fn corridor_test(&self) -> Option<CorridorTest<'_>> {
        let level = self.level?;
        if self.wide {
            return None;
        }
        let radial = self.traj.dim() == 3;
        let lane = |by_arc: bool| (by_arc, self.prepared.corridors(by_arc, radial));
        let lanes = match self.alignment.pairing() {
            Some(p) => [Some(lane(p == Pairing::ArcLength)), None],
            None => [Some(lane(true)), Some(lane(false))],
        };
        Some(CorridorTest {
            traj: self.traj,
            arc: &self.arc,
            times: &self.times,
            lanes,
            level,
            slack: self.prepared.slack(self.source),
            tiny: self.tiny,
            radial,
        })
    }

    /// The screen's second step, after [`FitContext::screen_corridor`] answered `Open` for
    /// [a, b]: whether its screening samples show that whichever primitive, mirror flag, roll
    /// and pairing a fit keeps, it fails the stop test or costs `budget` or more
    /// ([`SegmentFit::cost`]).
    ///
    /// Placement by placement over the pairings the corridor left open: one *fails* as in
    /// [`FitContext::screen_corridor`], and *costs too much* when its table score over the
    /// screening samples is at least (sqrt(budget) / scale + sqrt(SCREEN + 1) delta)^2: the
    /// exact squared error over them, hence over all samples, is then at least `budget` (the
    /// ends are exact, the other samples add non-negative terms; a folded segment, D >= 4, is
    /// screened for failing only, its score needing the fold). Each placement is read until
    /// one of the two shows (samples farthest from the corridor first, the previous fit's
    /// primitive first), and the first placement that shows neither ends the screen:
    /// `Screened::Open`.
    pub(super) fn screen_placements(
        &self,
        scratch: &mut Scratch,
        frame: &ChordFrame,
        budget: f64,
    ) -> Screened {
        let state = &scratch.screen;
        let chord = frame.scale;
        let dear = if budget.is_finite() {
            ((budget.max(0.0)).sqrt() * ROOM / chord + ((SCREEN + 1) as f64).sqrt() * state.delta)
                .powi(2)
                * ROOM
        } else {
            f64::INFINITY
        };
        let radial = self.wide || self.traj.dim() == 3;
        let mirror = self.source.allows_mirror();
        let hint = scratch.ranking.hint.min(self.source.len() - 1);
        let mut all_fail = true;
        for lane in &state.lanes[..state.open] {
            let samples = Screening {
                q: &state.q,
                at: &lane.at,
                order: lane.order,
                by_arc: lane.by_arc,
                far: state.far,
                dear,
            };
            // The previous fit's primitive first (often the best again), then group by group:
            // a group whose box already fails or costs too much rules out all its leaves.
            let (fails, open) = if radial {
                self.screen_rolled(hint, &samples)
            } else {
                self.screen_planar(hint, &samples, mirror)
            };
            if open {
                return Screened::Open;
            }
            all_fail &= fails;
            for group in &self.prepared.corridors(lane.by_arc, radial).groups {
                match screen_group(group, &samples, radial) {
                    Screened::Fails => continue,
                    Screened::TooCostly => {
                        all_fail = false;
                        continue;
                    }
                    Screened::Open => {}
                }
                for leaf in group.leaves.iter().filter(|l| l.primitive != hint) {
                    let (fails, open) = if radial {
                        self.screen_rolled(leaf.primitive, &samples)
                    } else {
                        self.screen_leaf(*leaf, &samples)
                    };
                    if open {
                        return Screened::Open;
                    }
                    all_fail &= fails;
                }
            }
        }
        if all_fail {
            Screened::Fails
        } else {
            Screened::TooCostly
        }
    }

    /// One placement in the plane on the screening samples ([`FitContext::screen_placements`]):
    /// (it fails, it shows neither failing nor costing too much).
    fn screen_leaf(&self, leaf: Leaf, samples: &Screening<'_>) -> (bool, bool) {
        let Screening {
            q,
            at,
            order,
            by_arc,
            far,
            dear,
        } = *samples;
        let ramps = self.prepared.ramps(leaf.primitive, by_arc);
        let sign = if leaf.mirrored { -1.0 } else { 1.0 };
        let mut sum = 0.0;
        for &k in &order {
            let (cx, cy) = at[k].planar(ramps);
            let d = (q[k].x - cx).powi(2) + (q[k].y - sign * cy).powi(2);
            if d > far {
                return (true, false);
            }
            sum += d;
            if sum >= dear {
                return (false, false);
            }
        }
        (false, true)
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
            let radial = radius(q[k]) - radius(c);
            if (q[k].x - c.x).powi(2) + radial * radial > far {
                return (true, false);
            }
        }
        if self.wide || !dear.is_finite() {
            // A folded segment's score needs its fold: only failing is screened.
            return (false, true);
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

    /// Sample k of a segment [a, b] in D >= 4 dimensions as (x, r, 0) in chord lengths:
    /// x = (p_k - p_a) . e1 / scale along the chord, r = |w_k| / scale its distance from the
    /// chord's line (w_k the part of p_k - p_a orthogonal to e1). A primitive laid in the
    /// segment's fold (rolled about the chord) has its point at x_c and lateral distance r_c =
    /// sqrt(y_c^2 + z_c^2), and |p_k - c|^2 >= (x - x_c)^2 + (r - r_c)^2 in R^D, so the screen
    /// reads a folded segment as it reads a 3D one, without folding it.
    fn about_chord(&self, a: usize, b: usize, k: usize, chord: f64) -> Vec3 {
        let (pa, pb, pk) = (
            self.traj.sample(a),
            self.traj.sample(b),
            self.traj.sample(k),
        );
        let along = |d: usize| (pb[d] - pa[d]) / chord;
        let x: f64 = (0..pa.len()).map(|d| (pk[d] - pa[d]) * along(d)).sum();
        let r2: f64 = (0..pa.len())
            .map(|d| (pk[d] - pa[d] - x * along(d)).powi(2))
            .sum();
        Vec3::new(x / chord, r2.sqrt() / chord, 0.0)
    }

    /// The table position of screening sample j (0..=SCREEN) of [a, b] (m > 2 `SCREEN`
    /// samples) under arc-length (`by_arc`) or time pairing: the alignment parameter as
    /// [`FitContext::align`] computes it ([`normalised`](crate::alignment)), at the sample.
    fn screen_position(&self, a: usize, b: usize, by_arc: bool) -> impl Fn(usize) -> TablePos {
        let u = screening_u(pairing_params(&self.arc, &self.times, a, b, by_arc), a, b);
        move |j| TablePos::of(u(j))
    }
}

/// A group of placements on the screening samples ([`FitContext::screen_placements`]): each
/// leaf's tabulated point lies in the group's box at its interval, so a sample farther from the
/// box than `far` fails every leaf, and squared distances from the boxes summing to `dear` or
/// more make every leaf cost too much (in (x, radius) when `radial`: no roll brings a point
/// nearer than that).
fn screen_group(group: &Group, samples: &Screening<'_>, radial: bool) -> Screened {
    let mut sum = 0.0;
    for &k in &samples.order {
        let q = samples.q[k];
        let y = if radial { radius(q) } else { q.y };
        let gap = gap2(&group.boxes[samples.at[k].entry().0], q.x, y);
        if gap > samples.far {
            return Screened::Fails;
        }
        sum += gap;
        if sum >= samples.dear {
            return Screened::TooCostly;
        }
    }
    Screened::Open
}
