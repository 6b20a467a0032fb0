//! Fitting the best primitive of a set to one segment [a, b] of a demonstration.

use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};

use crate::alignment::normalised;
use crate::{
    Acceptance, Alignment, ChordFrame, Outside, PreparedSet, PrimitiveSource, SegmentEvidence,
    Trajectory, Vec3,
};

/// The best primitive of a set on the segment [start, end] and how well it does.
///
/// Errors are time-aligned (or arc-length aligned) point-wise comparisons between the samples
/// p_start..=p_end and the fitted primitive x_hat, with M the dimension and N = end - start + 1:
///
/// - `mse` = (1 / MN) sum_k |p_k - x_hat_k|^2 (Eq. 1), which chooses the best primitive;
/// - `me` = max_k (1 / M) |p_k - x_hat_k|^2 (Eq. 2), attained at sample `pme`;
/// - `max_distance` = max_k |p_k - x_hat_k| in input units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentFit {
    /// First sample index.
    pub start: usize,
    /// Last sample index.
    pub end: usize,
    /// Index of the best primitive in the set.
    pub primitive: usize,
    /// The placement of the primitive; `None` when the chord has (nearly) zero length and the
    /// segment is drawn as a dwell at p_start.
    pub frame: Option<ChordFrame>,
    /// Mean squared error (Eq. 1), input units squared.
    pub mse: f64,
    /// Maximum error (Eq. 2), input units squared.
    pub me: f64,
    /// Sample index of the maximum error (the paper's PME); for a dwell, the sample farthest from
    /// p_start.
    pub pme: usize,
    /// Largest Euclidean distance between a sample and its reproduction, input units.
    pub max_distance: f64,
    /// Sum of squared Euclidean errors over the segment's samples.
    pub sse: f64,
    /// The paper's boxFlag: the demonstration leaves the area of focus.
    pub out_of_focus: bool,
    /// The stop test rejected the fit: the segment still shows a feature.
    pub needs_work: bool,
    /// How the samples were paired with the primitive: `Time` or `ArcLength`.
    pub pairing: Alignment,
}

impl SegmentFit {
    /// Whether the segment can be split at `pme` (it lies strictly inside).
    pub fn splittable(&self) -> bool {
        self.pme > self.start && self.pme < self.end
    }
}

/// Samples scored per primitive when screening a long segment.
const SCREEN: usize = 16;
/// Fewest primitives kept after screening.
const SHORTLIST_MIN: usize = 1;
/// Most primitives kept after screening.
const SHORTLIST_MAX: usize = 4;

/// Per-trajectory fitting context: the set, its tables, the options and a cache of fits.
pub(crate) struct Fitter<'a, S: ?Sized> {
    source: &'a S,
    prepared: &'a PreparedSet,
    traj: &'a Trajectory,
    alignment: Alignment,
    /// The pairing in use for the current fit: `Time` or `ArcLength`.
    pairing: Alignment,
    /// Chord length of the segment being fitted.
    chord: f64,
    acceptance: &'a dyn Acceptance,
    pub(crate) brush: f64,
    /// Measurement noise sigma, input units.
    noise: f64,
    arc: Vec<f64>,
    tiny: f64,
    cache: HashMap<(usize, usize), SegmentFit, BuildHasherDefault<PairHasher>>,
    u: Vec<f64>,
    s: Vec<f64>,
    q: Vec<Vec3>,
    c: Vec<Vec3>,
    outside: Vec<Outside>,
    errors: Vec<f64>,
    time_u: Vec<f64>,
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
            source,
            prepared,
            traj,
            alignment,
            pairing: if alignment == Alignment::Time {
                Alignment::Time
            } else {
                Alignment::ArcLength
            },
            chord: 1.0,
            acceptance,
            brush,
            noise,
            arc: traj.cumulative_arc_length(),
            tiny: 1e-9 * extent,
            cache: HashMap::default(),
            u: Vec::new(),
            s: Vec::new(),
            q: Vec::new(),
            c: Vec::new(),
            outside: Vec::new(),
            errors: Vec::new(),
            time_u: Vec::new(),
        }
    }

    pub(crate) fn trajectory(&self) -> &'a Trajectory {
        self.traj
    }

    /// A fitting context for another trajectory with the same set, options and brush.
    pub(crate) fn for_trajectory<'b>(&self, traj: &'b Trajectory) -> Fitter<'b, S>
    where
        'a: 'b,
    {
        Fitter::new(
            self.source,
            self.prepared,
            traj,
            self.alignment,
            self.acceptance,
            self.brush,
            self.noise,
        )
    }

    /// The chord frame of [a, b], or `None` when the chord is (nearly) zero.
    fn base_frame(&self, a: usize, b: usize) -> Option<ChordFrame> {
        let (pa, pb) = (self.traj.point(a), self.traj.point(b));
        ChordFrame::between(self.traj.dim(), pa, pb).filter(|f| f.scale > self.tiny)
    }

    /// Normalised alignment parameters u_k of the segment into `self.u`.
    fn align(&mut self, a: usize, b: usize) {
        match self.pairing {
            Alignment::ArcLength if self.arc[b] > self.arc[a] => {
                let arc = &self.arc;
                normalised(|k| arc[k], a, b, &mut self.u)
            }
            _ => {
                let t = self.traj;
                normalised(|k| t.time(k), a, b, &mut self.u)
            }
        }
    }

    /// Primitive parameters s_k for primitive `i` into `self.s`, from alignment parameters `u`.
    fn params(&mut self, i: usize, u: &[f64]) {
        self.s.clear();
        match self.pairing {
            Alignment::ArcLength => {
                let p = self.prepared;
                self.s.extend(u.iter().map(|&u| p.param_at_arc(i, u)));
            }
            _ => self.s.extend_from_slice(u),
        }
    }

    /// Evaluates primitive `i` at `self.s` into `self.c`.
    fn eval(&mut self, i: usize) {
        self.c.resize(self.s.len(), Vec3::zeros());
        self.source.eval_into(i, &self.s, &mut self.c);
    }

    /// Whether [a, b] certainly fails the stop test, known without a fit: the test rejects
    /// segments that leave the area of focus, and a sample of [a, b] mapped into the chord frame
    /// of (a, b) lies beyond the area's bounding box widened by the test's margin. A fit would
    /// raise the boxFlag for that sample (the area holds every primitive, and mirror images when
    /// the set allows them), so skipping such segments changes no result. The bounding box keeps
    /// the check to a few operations per sample; segments that leave the area only between box
    /// and hull are left to the fit.
    pub(crate) fn surely_fails(&self, a: usize, b: usize) -> bool {
        if let Some(f) = self.cache.get(&(a, b)) {
            return f.needs_work;
        }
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

    /// The best primitive on [a, b] (a < b), cached.
    pub(crate) fn fit(&mut self, a: usize, b: usize) -> SegmentFit {
        if let Some(f) = self.cache.get(&(a, b)) {
            return *f;
        }
        let f = match self.base_frame(a, b) {
            Some(frame) => self.fit_chord(a, b, frame),
            None => self.fit_dwell(a, b),
        };
        self.cache.insert((a, b), f);
        f
    }

    fn fit_dwell(&mut self, a: usize, b: usize) -> SegmentFit {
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
        let dim = self.traj.dim() as f64;
        let n = (b - a + 1) as f64;
        let max_distance = worst.sqrt();
        SegmentFit {
            start: a,
            end: b,
            primitive: 0,
            frame: None,
            mse: sse / (dim * n),
            me: worst / dim,
            pme,
            max_distance,
            sse,
            out_of_focus: max_distance > self.brush / 2.0,
            needs_work: max_distance > self.brush / 2.0,
            pairing: self.pairing,
        }
    }

    fn fit_chord(&mut self, a: usize, b: usize, frame: ChordFrame) -> SegmentFit {
        let planar = self.traj.dim() == 2;
        self.q.clear();
        self.q
            .extend((a..=b).map(|k| frame.to_chord(self.traj.point(k))));
        self.chord = frame.scale;
        let (i, mirrored, roll) = if self.alignment == Alignment::Best {
            // Time parameters into `time_u`, arc-length ones into `u`, both buffers reused.
            self.pairing = Alignment::Time;
            self.align(a, b);
            std::mem::swap(&mut self.u, &mut self.time_u);
            self.pairing = Alignment::ArcLength;
            self.align(a, b);
            let time_u = std::mem::take(&mut self.time_u);
            let chosen = self.choose(planar, Some(&time_u));
            self.time_u = time_u;
            if self.pairing == Alignment::Time {
                std::mem::swap(&mut self.u, &mut self.time_u);
            }
            chosen
        } else {
            self.align(a, b);
            self.choose(planar, None)
        };
        let frame = frame.rolled(roll).mirror(mirrored);
        let u = std::mem::take(&mut self.u);
        self.params(i, &u);
        self.u = u;
        self.eval(i);
        self.evaluate(a, b, i, frame, planar)
    }

    /// The primitive (with mirror flag and roll) of least squared error on the chord-frame
    /// samples `self.q` at `self.u` (Eq. 1).
    ///
    /// Long segments are screened first: every primitive is scored on `SCREEN + 1` evenly spread
    /// samples, and only a shortlist (those within 1.5 times the best screening score, at least
    /// `SHORTLIST_MIN` and at most `SHORTLIST_MAX`) is scored on all samples.
    ///
    /// With `time_u` (alignment `Best`), each shortlisted primitive is also scored under time
    /// pairing, and `self.pairing` is left at the pairing of the winner.
    fn choose(&mut self, planar: bool, time_u: Option<&[f64]>) -> (usize, bool, f64) {
        let m = self.q.len();
        let all = self.source.len();
        let q = std::mem::take(&mut self.q);
        let u = std::mem::take(&mut self.u);
        let mut best = (f64::INFINITY, 0, false, 0.0);
        let mut shortlist: Vec<usize> = Vec::new();
        if m > 2 * SCREEN && all > SHORTLIST_MAX {
            let idx = (0..=SCREEN).map(|j| j * (m - 1) / SCREEN);
            let (qs, us): (Vec<Vec3>, Vec<f64>) = idx.map(|k| (q[k], u[k])).unzip();
            let mut scores: Vec<(f64, usize)> = (0..all)
                .map(|i| (self.score(i, &qs, &us, planar).0, i))
                .collect();
            scores.sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            let bound = 1.5 * scores[0].0;
            let keep = scores
                .iter()
                .enumerate()
                .take_while(|(rank, (e, _))| {
                    *rank < SHORTLIST_MIN || (*e <= bound && *rank < SHORTLIST_MAX)
                })
                .count();
            shortlist.extend(scores[..keep].iter().map(|&(_, i)| i));
            for &(_, i) in &scores[..keep] {
                let (e, mirrored, roll) = self.score(i, &q, &u, planar);
                if e < best.0 || (e == best.0 && i < best.1) {
                    best = (e, i, mirrored, roll);
                }
            }
        } else {
            let mut scores = Vec::with_capacity(all);
            for i in 0..all {
                let (e, mirrored, roll) = self.score(i, &q, &u, planar);
                scores.push((e, i));
                if e < best.0 {
                    best = (e, i, mirrored, roll);
                }
            }
            if time_u.is_some() {
                scores.sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
                shortlist.extend(scores.iter().take(SHORTLIST_MAX).map(|&(_, i)| i));
            }
        }
        let mut pairing = self.pairing;
        // Time pairing can only matter where arc length leaves a visible residual: skip it when
        // the winner's RMS error (chord-frame units, `self.q` being scaled by the chord) is
        // below a quarter of the brush.
        let good = best.0 / m as f64 <= (0.25 * self.brush / self.chord).powi(2);
        if let Some(tu) = time_u.filter(|_| !good) {
            // The best few under arc-length pairing, once more under time pairing.
            let configured = self.pairing;
            self.pairing = Alignment::Time;
            for i in shortlist {
                let (e, mirrored, roll) = self.score(i, &q, tu, planar);
                if e < best.0 {
                    best = (e, i, mirrored, roll);
                    pairing = Alignment::Time;
                }
            }
            self.pairing = configured;
        }
        self.pairing = pairing;
        self.q = q;
        self.u = u;
        (best.1, best.2, best.3)
    }

    /// Least squared error of primitive `i` against chord-frame samples `q` at alignment
    /// parameters `u`, over the mirror image (2D, when allowed) or the roll about the chord (3D),
    /// on the set's tables (linear interpolation between 257 points, about 1e-4 chord lengths
    /// off): it ranks the primitives; the winner is then evaluated exactly.
    fn score(&mut self, i: usize, q: &[Vec3], u: &[f64], planar: bool) -> (f64, bool, f64) {
        let by_arc = self.pairing == Alignment::ArcLength;
        let p = self.prepared;
        self.c.clear();
        self.c.extend(u.iter().map(|&u| p.tabulated(i, u, by_arc)));
        self.fit_error(q, planar)
    }

    /// The least squared error of `self.c` against `q` over the mirror image or the roll.
    fn fit_error(&self, q: &[Vec3], planar: bool) -> (f64, bool, f64) {
        let (mut sx, mut syz, mut dot, mut cross) = (0.0, 0.0, 0.0, 0.0);
        for (q, c) in q.iter().zip(&self.c) {
            sx += (q.x - c.x).powi(2);
            syz += q.y * q.y + q.z * q.z + c.y * c.y + c.z * c.z;
            dot += q.y * c.y + q.z * c.z;
            cross += q.z * c.y - q.y * c.z;
        }
        if planar {
            let plain = sx + syz - 2.0 * dot;
            let mirrored = sx + syz + 2.0 * dot;
            if self.prepared.mirror && mirrored < plain {
                (mirrored, true, 0.0)
            } else {
                (plain, false, 0.0)
            }
        } else {
            // argmin over the roll phi of sum |q - R_x(phi) c|^2: phi = atan2(cross, dot).
            (sx + syz - 2.0 * dot.hypot(cross), false, cross.atan2(dot))
        }
    }

    /// Errors, focus and stop test of primitive `i` placed by `frame` on [a, b]; expects
    /// `self.c` to hold the primitive at the segment's parameters.
    fn evaluate(
        &mut self,
        a: usize,
        b: usize,
        i: usize,
        frame: ChordFrame,
        planar: bool,
    ) -> SegmentFit {
        let (mut sse, mut worst, mut pme) = (0.0, 0.0, a);
        self.errors.clear();
        for (j, k) in (a..=b).enumerate() {
            let p = self.traj.point(k);
            let x_hat = if k == a || k == b {
                p
            } else {
                frame.to_world(self.c[j])
            };
            let e = (p - x_hat).norm_squared();
            sse += e;
            if e > worst {
                worst = e;
                pme = k;
            }
            self.errors.push(e.sqrt());
        }
        // The distance to the curve is at most the aligned error, so only a sample whose aligned
        // error exceeds the stop test's reach can lie beyond it; only a sample outside the band
        // can leave the area of focus, which contains the curve. Both checks run on those samples
        // alone, in the primitive's own frame (roll and mirror undone).
        let reach = self.acceptance.reach() * self.brush;
        let focus = self.prepared.focus(self.traj.dim());
        let margin = self.acceptance.focus_margin() * self.brush / frame.scale;
        let mut out_of_focus = false;
        for (j, &e) in self.errors.iter().enumerate() {
            if e > margin * frame.scale
                && !focus.contains(frame.to_chord(self.traj.point(a + j)), margin)
            {
                out_of_focus = true;
                break;
            }
        }
        self.outside.clear();
        let errors = std::mem::take(&mut self.errors);
        let template = SegmentEvidence {
            brush: self.brush,
            reach,
            chord: frame.scale,
            errors: &errors,
            outside: &[],
            out_of_focus,
            planar,
            noise: self.noise,
        };
        let mut verdict = None;
        for (j, &e) in errors.iter().enumerate() {
            if e <= reach {
                continue;
            }
            let q = frame.to_chord(self.traj.point(a + j));
            let (offset, side) = self.prepared.lateral(i, q);
            let distance = offset.norm() * frame.scale;
            if distance <= reach {
                continue;
            }
            self.outside.push(Outside {
                offset_index: j,
                distance,
                side,
                offset: offset * frame.scale,
            });
            let partial = SegmentEvidence {
                outside: &self.outside,
                ..template
            };
            verdict = self.acceptance.early_verdict(&partial);
            if verdict.is_some() {
                break;
            }
        }
        let dim = self.traj.dim() as f64;
        let n = (b - a + 1) as f64;
        let accepted = verdict.unwrap_or_else(|| {
            self.acceptance.accepts(&SegmentEvidence {
                outside: &self.outside,
                ..template
            })
        });
        self.errors = errors;
        let needs_work = !accepted;
        SegmentFit {
            start: a,
            end: b,
            primitive: i,
            frame: Some(frame),
            mse: sse / (dim * n),
            me: worst / dim,
            pme,
            max_distance: worst.sqrt(),
            sse,
            out_of_focus,
            needs_work,
            pairing: self.pairing,
        }
    }

    /// Appends the reproduction of `fit` for samples start..end (the last sample excluded) to
    /// `out`; the first point is exactly p_start.
    pub(crate) fn reproduce(&mut self, fit: &SegmentFit, out: &mut Vec<Vec3>) {
        let (a, b) = (fit.start, fit.end);
        let Some(frame) = fit.frame else {
            out.extend(std::iter::repeat_n(self.traj.point(a), b - a));
            return;
        };
        self.pairing = fit.pairing;
        self.align(a, b);
        let u = std::mem::take(&mut self.u);
        self.params(fit.primitive, &u);
        self.u = u;
        self.eval(fit.primitive);
        out.push(self.traj.point(a));
        out.extend(self.c[1..b - a].iter().map(|&c| frame.to_world(c)));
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

    #[test]
    fn the_focus_precheck_never_rejects_what_a_fit_accepts() {
        // A wandering curve: loops and straight runs, 120 samples.
        let pts: Vec<[f64; 2]> = (0..120)
            .map(|k| {
                let t = k as f64 / 20.0;
                [t + 0.8 * (1.3 * t).sin(), 0.6 * (0.9 * t).cos() * t]
            })
            .collect();
        let traj = Trajectory::from_xy(&pts).unwrap();
        let prepared = PreparedSet::new(&Bumps).unwrap();
        let (mut pruned, mut total) = (0, 0);
        for rule in [StopRule::WITHIN, StopRule::Crossing, StopRule::Band] {
            let mut fitter =
                Fitter::new(&Bumps, &prepared, &traj, Alignment::Best, &rule, 0.3, 0.0);
            for a in (0..118).step_by(3) {
                for b in (a + 2..120).step_by(5) {
                    total += 1;
                    if fitter.surely_fails(a, b) {
                        pruned += 1;
                        assert!(
                            fitter.fit(a, b).needs_work,
                            "{rule:?}: [{a}, {b}] pruned but accepted"
                        );
                    }
                }
            }
        }
        // The check must prune something to be worth having.
        assert!(pruned > total / 10, "{pruned} of {total} pruned");
    }
}
