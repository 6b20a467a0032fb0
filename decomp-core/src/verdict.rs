//! The stop test's verdict, reached incrementally: the samples outside the reach are pushed one
//! at a time, and the answer comes as soon as it is known.

use crate::{Acceptance, Outside, SegmentEvidence, StopRule, Vec3};

/// A stop test's judgement of one fitted segment in progress.
///
/// Made by [`Acceptance::verdict`] from the evidence that is complete before the geometric search
/// (the aligned errors, the boxFlag); the solver then pushes every sample farther than the
/// test's reach from the curve, in order, and stops at the first `Some`. A verdict must not
/// change its answer once given, and `finish` must agree with [`Acceptance::accepts`] on the
/// whole evidence.
///
/// ```
/// use decomp_core::{Acceptance, Outside, SegmentEvidence, StopRule};
/// let e = SegmentEvidence { brush: 0.4, reach: 0.2, chord: 1.0, errors: &[0.0, 0.3, 0.3, 0.0],
///                           outside: &[], out_of_focus: false, planar: true, noise: 0.0 };
/// let mut v = StopRule::Crossing.verdict(e);
/// let left = Outside { offset_index: 1, distance: 0.3, side: 1.0, ..Default::default() };
/// let right = Outside { offset_index: 2, distance: 0.3, side: -1.0, ..Default::default() };
/// assert_eq!(v.push(left), None);          // one side only: not known yet
/// assert_eq!(v.push(right), Some(false));  // both sides: the segment needs work
/// ```
pub trait Verdict {
    /// One more sample outside the reach, in order; `Some(accepted)` once the verdict is known.
    fn push(&mut self, outside: Outside) -> Option<bool>;

    /// The verdict after every sample outside the reach has been pushed.
    fn finish(&mut self) -> bool;
}

/// The verdict of any [`Acceptance`] from its batch methods: gathers the samples pushed, asks
/// [`Acceptance::early_verdict`] after each and [`Acceptance::accepts`] at the end. Linear per
/// push only when those are; built-in rules have their own verdicts.
pub struct Replay<'e, A: ?Sized> {
    acceptance: &'e A,
    evidence: SegmentEvidence<'e>,
    outside: Vec<Outside>,
    known: Option<bool>,
}

impl<'e, A: Acceptance + ?Sized> Replay<'e, A> {
    /// A replaying verdict of `acceptance` on `evidence` (whose `outside` is ignored).
    pub fn new(acceptance: &'e A, evidence: SegmentEvidence<'e>) -> Self {
        Replay {
            acceptance,
            evidence,
            outside: Vec::new(),
            known: None,
        }
    }

    fn evidence(&self) -> SegmentEvidence<'_> {
        SegmentEvidence {
            outside: &self.outside,
            ..self.evidence
        }
    }
}

impl<A: Acceptance + ?Sized> Verdict for Replay<'_, A> {
    fn push(&mut self, outside: Outside) -> Option<bool> {
        if self.known.is_none() {
            self.outside.push(outside);
            self.known = self.acceptance.early_verdict(&self.evidence());
        }
        self.known
    }

    fn finish(&mut self) -> bool {
        match self.known {
            Some(v) => v,
            None => self.acceptance.accepts(&self.evidence()),
        }
    }
}

/// The built-in rules' verdicts, each O(1) per push in 2D.
pub(crate) enum RuleVerdict {
    /// Decided before any push (the boxFlag, or `Within`, which needs no geometric evidence).
    Known(bool),
    /// `Band`: rejected at the first sample beyond half the brush.
    Band { half: f64 },
    /// `Crossing` in 2D: rejected once samples beyond half the brush lie on both sides.
    Sides { half: f64, left: bool, right: bool },
    /// `Crossing` in 3D: rejected once two offsets beyond half the brush point in opposite
    /// directions; keeps the extreme rays of the cone the offsets span.
    Opposite { half: f64, rays: Cone },
}

impl RuleVerdict {
    pub(crate) fn new(rule: StopRule, evidence: &SegmentEvidence<'_>) -> Self {
        let half = evidence.brush / 2.0;
        match rule {
            _ if evidence.out_of_focus => RuleVerdict::Known(false),
            StopRule::Within(_) => RuleVerdict::Known(rule.accepts(evidence)),
            StopRule::Band => RuleVerdict::Band { half },
            StopRule::Crossing if evidence.planar => RuleVerdict::Sides {
                half,
                left: false,
                right: false,
            },
            StopRule::Crossing => RuleVerdict::Opposite {
                half,
                rays: Cone::default(),
            },
        }
    }
}

impl Verdict for RuleVerdict {
    fn push(&mut self, o: Outside) -> Option<bool> {
        match self {
            RuleVerdict::Known(v) => return Some(*v),
            RuleVerdict::Band { half } if o.distance > *half => {
                *self = RuleVerdict::Known(false);
            }
            RuleVerdict::Sides { half, left, right } if o.distance > *half => {
                *left |= o.side > 0.0;
                *right |= o.side < 0.0;
                if *left && *right {
                    *self = RuleVerdict::Known(false);
                }
            }
            RuleVerdict::Opposite { half, rays } if o.distance > *half => {
                if rays.opposes(o.offset) {
                    *self = RuleVerdict::Known(false);
                } else {
                    rays.add(o.offset);
                }
            }
            _ => {}
        }
        match self {
            RuleVerdict::Known(v) => Some(*v),
            _ => None,
        }
    }

    fn finish(&mut self) -> bool {
        match self {
            RuleVerdict::Known(v) => *v,
            // Nothing pushed decided against the segment.
            _ => true,
        }
    }
}

/// Offsets (3D) no two of which point in opposite directions (pairwise dot products >= 0), kept
/// as the extreme rays of the convex cone they span. A vector v has a negative dot product with
/// some offset exactly when it has one with an extreme ray, since every offset is a non-negative
/// combination of them; so only those are kept and checked.
///
/// The first offset a is the cone's axis: every later one has v . a >= 0 (or it would oppose a).
/// Those with v . a > 0 are projected centrally onto the plane v . a = 1, where non-negative
/// combinations of rays become convex combinations of points, so the extreme rays are the
/// vertices of the points' convex hull; the few with v . a = 0 (at the rim) are kept as they are.
/// A push costs O(h log h) for h hull vertices, which stay few on real data (the offsets of a
/// curve bowing to one side sweep a narrow fan).
#[derive(Debug, Default)]
pub(crate) struct Cone {
    /// The axis a (unit) and two unit vectors completing an orthonormal basis.
    axis: Option<[Vec3; 3]>,
    /// Hull vertices of the projected offsets, counter-clockwise: (x, y) in the plane and the
    /// offset itself.
    hull: Vec<([f64; 2], Vec3)>,
    /// Offsets perpendicular to the axis (within rounding), not projected.
    rim: Vec<Vec3>,
}

impl Cone {
    /// Whether `v` has a negative dot product with some offset added so far.
    fn opposes(&self, v: Vec3) -> bool {
        self.hull
            .iter()
            .map(|h| &h.1)
            .chain(&self.rim)
            .any(|r| r.dot(&v) < 0.0)
    }

    /// Rays kept.
    #[cfg(test)]
    fn rays(&self) -> usize {
        self.hull.len() + self.rim.len()
    }

    /// Adds `v` (which opposes no offset so far).
    fn add(&mut self, v: Vec3) {
        let norm = v.norm();
        if norm.is_nan() || norm <= 0.0 {
            return;
        }
        let Some([a, e2, e3]) = self.axis else {
            let a = v / norm;
            let k = a.iamin();
            let mut axis = Vec3::zeros();
            axis[k] = 1.0;
            let e2 = (axis - a * a.dot(&axis)).normalize();
            self.axis = Some([a, e2, a.cross(&e2)]);
            self.hull.push(([0.0, 0.0], v));
            return;
        };
        let d = v.dot(&a);
        if d <= 1e-9 * norm {
            self.rim.push(v);
            return;
        }
        let p = [v.dot(&e2) / d, v.dot(&e3) / d];
        if inside(&self.hull, p) {
            return;
        }
        self.hull.push((p, v));
        self.hull = convex_hull(std::mem::take(&mut self.hull));
    }
}

/// z of (b - a) x (c - a): > 0 when a, b, c turn counter-clockwise.
fn turn(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Whether `p` lies in the convex polygon `hull` (counter-clockwise), its boundary included.
/// A polygon of one or two vertices holds only its vertices and the segment between them.
fn inside(hull: &[([f64; 2], Vec3)], p: [f64; 2]) -> bool {
    match hull {
        [] => false,
        [(a, _)] => *a == p,
        [(a, _), (b, _)] => {
            turn(*a, *b, p) == 0.0
                && (p[0] - a[0]) * (p[0] - b[0]) <= 0.0
                && (p[1] - a[1]) * (p[1] - b[1]) <= 0.0
        }
        _ => (0..hull.len()).all(|i| turn(hull[i].0, hull[(i + 1) % hull.len()].0, p) >= 0.0),
    }
}

/// Andrew's monotone chain: the convex hull's vertices, counter-clockwise, collinear points
/// dropped.
fn convex_hull(mut points: Vec<([f64; 2], Vec3)>) -> Vec<([f64; 2], Vec3)> {
    points.sort_by(|x, y| x.0[0].total_cmp(&y.0[0]).then(x.0[1].total_cmp(&y.0[1])));
    points.dedup_by(|x, y| x.0 == y.0);
    if points.len() < 3 {
        return points;
    }
    let mut hull: Vec<([f64; 2], Vec3)> = Vec::with_capacity(points.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &([f64; 2], Vec3)>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for p in ordered {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2].0, hull[hull.len() - 1].0, p.0) <= 0.0
            {
                hull.pop();
            }
            hull.push(*p);
        }
        // The last point of each chain starts the other.
        hull.pop();
    }
    hull
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    /// The built-in verdicts agree with the batch rule on random evidence, pushed in order.
    #[test]
    fn incremental_verdicts_agree_with_the_batch_rule() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for case in 0..4000 {
            let planar = case % 2 == 0;
            let brush = 0.4;
            let n = rng.random_range(0..if planar { 12 } else { 60 });
            let outside: Vec<Outside> = (0..n)
                .map(|k| {
                    let mut offset = Vec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        if planar {
                            0.0
                        } else {
                            rng.random_range(-1.0..1.0)
                        },
                    );
                    // Offsets often nearly parallel, as on real curves.
                    if rng.random_range(0.0..1.0) < 0.6 {
                        offset = Vec3::new(0.1 * offset.x, 1.0, 0.1 * offset.z);
                    }
                    let distance = rng.random_range(0.2..0.4);
                    Outside {
                        offset_index: k,
                        distance,
                        side: offset.y.signum(),
                        offset: offset.normalize() * distance,
                    }
                })
                .collect();
            let errors: Vec<f64> = outside.iter().map(|o| o.distance + 0.01).collect();
            let evidence = SegmentEvidence {
                brush,
                reach: brush / 2.0,
                chord: 1.0,
                errors: &errors,
                outside: &outside,
                out_of_focus: case % 17 == 0,
                planar,
                noise: 0.0,
            };
            for rule in StopRule::ALL {
                let batch = rule.accepts(&evidence);
                let mut v = rule.verdict(SegmentEvidence {
                    outside: &[],
                    ..evidence
                });
                let mut early = None;
                for o in &outside {
                    early = v.push(*o);
                    if early.is_some() {
                        break;
                    }
                }
                let verdict = early.unwrap_or_else(|| v.finish());
                assert_eq!(verdict, batch, "{rule:?}, case {case}: {outside:?}");
                // The replaying verdict agrees too.
                let mut r = Replay::new(&rule, evidence);
                let replayed = outside
                    .iter()
                    .find_map(|o| r.push(*o))
                    .unwrap_or_else(|| r.finish());
                assert_eq!(replayed, batch, "{rule:?} replayed, case {case}");
            }
        }
    }

    #[test]
    fn the_cone_keeps_few_rays_for_offsets_on_one_side() {
        // Offsets sweeping a quarter turn about the chord, as a curve bowing to one side does:
        // the cone keeps its two rims.
        let mut cone = Cone::default();
        for k in 0..=1000 {
            let phi = std::f64::consts::FRAC_PI_2 * k as f64 / 1000.0;
            let v = Vec3::new(0.0, phi.cos(), phi.sin());
            assert!(!cone.opposes(v));
            cone.add(v);
        }
        assert!(cone.rays() <= 3, "{} rays", cone.rays());
        assert!(cone.opposes(Vec3::new(0.0, -1.0, -0.1)));
        assert!(!cone.opposes(Vec3::new(1.0, 0.0, 0.0)));
        // Random offsets in a fan of 40 degrees about y: the hull keeps a few dozen of 10^4.
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut cone = Cone::default();
        let mut all = vec![];
        for _ in 0..10_000 {
            let (phi, r) = (
                rng.random_range(0.0..std::f64::consts::TAU),
                rng.random_range(0.0..0.35),
            );
            let v = Vec3::new(r * phi.cos(), 1.0, r * phi.sin());
            assert!(!cone.opposes(v));
            cone.add(v);
            all.push(v);
        }
        assert!(cone.rays() < 100, "{} rays", cone.rays());
        // It answers as the full list does.
        for _ in 0..2000 {
            let w = Vec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-0.5..0.5),
                rng.random_range(-1.0..1.0),
            );
            assert_eq!(
                cone.opposes(w),
                all.iter().any(|r| r.dot(&w) < 0.0),
                "{w:?}"
            );
        }
    }
}
