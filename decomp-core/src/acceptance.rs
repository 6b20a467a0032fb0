//! The stop test: does a fitted primitive leave a feature of the demonstration uncaptured?

use serde::{Deserialize, Serialize};

use crate::verdict::RuleVerdict;
use crate::{NOISE_ALLOWANCE, Replay, Vec3, Verdict};

/// A demonstration sample that lies outside the brush band of the fitted primitive.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outside {
    /// Position of the sample within the segment (0 is the segment's first sample).
    pub offset_index: usize,
    /// Euclidean distance from the sample to the nearest point of the curve, input units (> w/2).
    pub distance: f64,
    /// Side of the curve in 2D: +1 left of the direction of travel, -1 right; 0 in 3D.
    pub side: f64,
    /// Offset from the nearest curve point to the sample, in the primitive's own chord frame
    /// scaled to input units (its length is `distance`).
    pub offset: Vec3,
}

/// What a stop test sees of one fitted segment.
#[derive(Debug, Clone, Copy)]
pub struct SegmentEvidence<'a> {
    /// Brush width w in input units; the band is the set of points within w / 2 of the curve.
    pub brush: f64,
    /// `outside` lists the samples farther than this from the curve (input units): the stop
    /// test's [`Acceptance::reach`] times w.
    pub reach: f64,
    /// Chord length of the segment in input units.
    pub chord: f64,
    /// Each sample's time-aligned (or arc-length aligned) Euclidean error, input units.
    pub errors: &'a [f64],
    /// The samples farther than `reach` from the curve, in order. The geometric distance never
    /// exceeds the aligned error, so only samples with `errors[k] > reach` can appear here.
    pub outside: &'a [Outside],
    /// The paper's boxFlag: some sample lies outside the area of focus widened by w / 2.
    pub out_of_focus: bool,
    /// Whether the comparison is planar (2D), where "side" is defined.
    pub planar: bool,
    /// Measurement noise of the demonstration, sigma per coordinate in input units
    /// ([`crate::Trajectory::noise_sigma`], or as given in the options; 0 for exact data).
    pub noise: f64,
}

impl SegmentEvidence<'_> {
    /// The samples farther than `d` from the curve; complete for `d >= reach`.
    pub fn beyond(&self, d: f64) -> impl Iterator<Item = &Outside> + '_ {
        self.outside.iter().filter(move |o| o.distance > d)
    }

    /// Whether some sample lies farther than `d` from the curve (`d >= reach`).
    pub fn leaves(&self, d: f64) -> bool {
        self.beyond(d).next().is_some()
    }

    /// Whether some sample lies outside the brush band (distance > w / 2; needs reach <= w / 2).
    pub fn leaves_band(&self) -> bool {
        self.leaves(self.brush / 2.0)
    }

    /// Whether the demonstration passes from one side of the brush band to the other (needs
    /// reach <= w / 2): samples beyond w / 2 on both sides (2D), or two samples beyond w / 2 whose
    /// offsets point in opposite directions (3D, offset dot product < 0).
    pub fn crosses(&self) -> bool {
        let h = self.brush / 2.0;
        if self.planar {
            self.beyond(h).any(|o| o.side > 0.0) && self.beyond(h).any(|o| o.side < 0.0)
        } else {
            let o: Vec<&Outside> = self.beyond(h).collect();
            o.iter()
                .enumerate()
                .any(|(i, a)| o[i + 1..].iter().any(|b| a.offset.dot(&b.offset) < 0.0))
        }
    }

    /// Largest geometric distance from a sample outside the band to the curve (0 when none is).
    pub fn max_outside(&self) -> f64 {
        self.outside.iter().map(|o| o.distance).fold(0.0, f64::max)
    }

    /// Largest aligned error, input units.
    pub fn max_error(&self) -> f64 {
        self.errors.iter().copied().fold(0.0, f64::max)
    }
}

/// The stop test of the decomposition (Section II-B): whether a segment's best primitive is
/// accepted as the final interpretation of that part, or the demonstration still shows a
/// feature that further decomposition should capture.
///
/// ```
/// use decomp_core::{Acceptance, Outside, SegmentEvidence, StopRule};
/// let outside = [Outside { offset_index: 1, distance: 0.3, side: 1.0, ..Default::default() },
///                Outside { offset_index: 2, distance: 0.3, side: -1.0, ..Default::default() }];
/// let e = SegmentEvidence { brush: 0.4, reach: 0.2, chord: 1.0, errors: &[0.0, 0.3, 0.3, 0.0],
///                           outside: &outside, out_of_focus: false, planar: true,
///                           noise: 0.0 };
/// assert!(!StopRule::Crossing.accepts(&e)); // beyond w/2 = 0.2 on both sides
/// assert!(!StopRule::Band.accepts(&e));
/// ```
pub trait Acceptance {
    /// Short name.
    fn name(&self) -> &str;

    /// The name with its parameters, as shown in results; default [`Acceptance::name`].
    fn label(&self) -> String {
        self.name().to_string()
    }

    /// `true` when the segment needs no further decomposition.
    fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool;

    /// How far outside the area of focus, in brush widths, a sample may lie before the segment
    /// counts as leaving it (the paper's boxFlag); default 0.5 (half the brush).
    fn focus_margin(&self) -> f64 {
        0.5
    }

    /// How far from the curve, in brush widths, samples must lie to be listed in
    /// [`SegmentEvidence::outside`]; default 0.5 (the band's edge). A larger reach saves work.
    fn reach(&self) -> f64 {
        0.5
    }

    /// Whether this test rejects every segment that leaves the area of focus
    /// ([`SegmentEvidence::out_of_focus`]); default `false`. When `true`, the solver may skip
    /// fitting a segment whose samples leave the area (a check far cheaper than a fit).
    fn rejects_out_of_focus(&self) -> bool {
        false
    }

    /// An aligned error (input units) beyond which this test rejects every segment: a segment
    /// with a sample's [`SegmentEvidence::errors`] above it needs work, whatever else the
    /// evidence says. `None` (the default) when there is no such level. Lets a search rank a
    /// candidate segment as failing from a lower bound on its errors, without evaluating it.
    fn rejects_beyond(&self, brush: f64, noise: f64) -> Option<f64> {
        let _ = (brush, noise);
        None
    }

    /// A verdict from partial evidence, to save work: called after each sample found outside the
    /// band, with `outside` holding those found so far (`errors` and `out_of_focus` are complete).
    /// `Some(v)` ends the search and `v` is the verdict; `None` (the default) asks for the rest.
    fn early_verdict(&self, partial: &SegmentEvidence<'_>) -> Option<bool> {
        let _ = partial;
        None
    }

    /// The verdict on one segment, reached incrementally: `evidence` holds what is complete
    /// before the geometric search (its `outside` is ignored), and the solver pushes the samples
    /// outside the reach one by one ([`Verdict`]). The default replays
    /// [`Acceptance::early_verdict`] and [`Acceptance::accepts`] on the samples gathered
    /// ([`Replay`]); a test whose batch check is not linear should give its own.
    fn verdict<'e>(&'e self, evidence: SegmentEvidence<'e>) -> Box<dyn Verdict + 'e> {
        Box::new(Replay::new(self, evidence))
    }
}

macro_rules! forward_acceptance {
    ($($ty:ty),*) => {$(
        impl<T: Acceptance + ?Sized> Acceptance for $ty {
            fn name(&self) -> &str { (**self).name() }
            fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool { (**self).accepts(evidence) }
            fn early_verdict(&self, partial: &SegmentEvidence<'_>) -> Option<bool> {
                (**self).early_verdict(partial)
            }
            fn reach(&self) -> f64 { (**self).reach() }
            fn focus_margin(&self) -> f64 { (**self).focus_margin() }
            fn rejects_out_of_focus(&self) -> bool { (**self).rejects_out_of_focus() }
            fn rejects_beyond(&self, brush: f64, noise: f64) -> Option<f64> {
                (**self).rejects_beyond(brush, noise)
            }
            fn label(&self) -> String { (**self).label() }
            fn verdict<'e>(&'e self, evidence: SegmentEvidence<'e>) -> Box<dyn Verdict + 'e> {
                (**self).verdict(evidence)
            }
        }
    )*};
}

forward_acceptance!(&T, Box<T>);

/// The built-in readings of the paper's "intersection" between primitive and demonstration.
///
/// Both also reject a segment whose demonstration leaves the area of focus (the paper's
/// boxFlag). See `docs/algorithm.md` for the measurements behind each.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum StopRule {
    /// Needs work while the demonstration passes from one side of the brush band to the other.
    #[default]
    Crossing,
    /// Needs work while any sample lies outside the brush band.
    Band,
    /// Needs work while any sample's aligned error (its distance to the primitive point it is
    /// paired with, see [`Alignment`](crate::Alignment)) exceeds `tolerance x w + 3 sigma`, where
    /// sigma is the demonstration's measurement noise ([`SegmentEvidence::noise`],
    /// [`NOISE_ALLOWANCE`]): the brush bounds what the primitive set cannot draw, the noise term
    /// what the recording cannot show. The default of the refined and optimal strategies is
    /// [`StopRule::WITHIN`].
    Within(f64),
}

impl StopRule {
    /// The tolerance of the refined and optimal strategies' default rule, in brush widths, chosen
    /// by measurement (`docs/quality.md`).
    pub const DEFAULT_TOLERANCE: f64 = 1.25;

    /// The refined and optimal strategies' default rule.
    pub const WITHIN: StopRule = StopRule::Within(Self::DEFAULT_TOLERANCE);

    /// The built-in rules, with the default tolerance.
    pub const ALL: [StopRule; 3] = [StopRule::Crossing, StopRule::Band, StopRule::WITHIN];

    /// The rule's kind: `crossing`, `band` or `within`.
    pub fn kind(self) -> &'static str {
        match self {
            StopRule::Crossing => "crossing",
            StopRule::Band => "band",
            StopRule::Within(_) => "within",
        }
    }

    /// A one-line description of the rule's kind (for `--help`).
    pub fn about(self) -> &'static str {
        match self {
            StopRule::Crossing => {
                "Needs work while the demonstration crosses the brush band from one side to the other"
            }
            StopRule::Band => "Needs work while any sample lies outside the brush band",
            StopRule::Within(_) => {
                "Needs work while a sample is farther than --tolerance brush widths from its paired primitive point"
            }
        }
    }
}

/// The rule's one spelling: `crossing`, `band` or `within:F` (as results record it).
impl std::fmt::Display for StopRule {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StopRule::Within(t) => write!(f, "within:{t}"),
            other => f.write_str(other.kind()),
        }
    }
}

/// Parses `crossing`, `band`, `within:F` (F finite and > 0) or `within` (the default tolerance).
impl std::str::FromStr for StopRule {
    type Err = crate::Error;

    fn from_str(name: &str) -> crate::Result<Self> {
        let unknown = || crate::Error::UnknownName {
            kind: "stop rule",
            name: name.to_string(),
            expected: "crossing, band, within, within:F (F > 0)".into(),
        };
        match name.split_once(':') {
            Some(("within", f)) => f
                .parse::<f64>()
                .ok()
                .filter(|f| f.is_finite() && *f > 0.0)
                .map(StopRule::Within)
                .ok_or_else(unknown),
            Some(_) => Err(unknown()),
            None => Self::ALL
                .into_iter()
                .find(|r| r.kind() == name)
                .ok_or_else(unknown),
        }
    }
}

impl Serialize for StopRule {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for StopRule {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = <std::borrow::Cow<'de, str>>::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

impl Acceptance for StopRule {
    fn name(&self) -> &str {
        self.kind()
    }

    fn label(&self) -> String {
        self.to_string()
    }

    fn accepts(&self, e: &SegmentEvidence<'_>) -> bool {
        if e.out_of_focus {
            return false;
        }
        match self {
            StopRule::Crossing => !e.crosses(),
            StopRule::Band => !e.leaves_band(),
            StopRule::Within(f) => e.max_error() <= f * e.brush + NOISE_ALLOWANCE * e.noise,
        }
    }

    fn focus_margin(&self) -> f64 {
        match self {
            // A sample the tolerance accepts does not leave the area of focus either.
            StopRule::Within(f) => f.max(0.5),
            _ => 0.5,
        }
    }

    fn reach(&self) -> f64 {
        match self {
            // Needs no geometric evidence: the aligned errors decide.
            StopRule::Within(_) => f64::INFINITY,
            _ => 0.5,
        }
    }

    fn rejects_out_of_focus(&self) -> bool {
        true
    }

    fn rejects_beyond(&self, brush: f64, noise: f64) -> Option<f64> {
        match self {
            StopRule::Within(f) => Some(f * brush + NOISE_ALLOWANCE * noise),
            // The band and crossing rules look at distances to the curve, which an aligned
            // error only bounds from above.
            _ => None,
        }
    }

    fn early_verdict(&self, partial: &SegmentEvidence<'_>) -> Option<bool> {
        // More samples outside the band never turn a rejection into an acceptance.
        (!self.accepts(partial)).then_some(false)
    }

    /// O(1) per sample pushed in 2D: sides seen (crossing), a sample beyond the band (band);
    /// `within` is decided from the aligned errors before any push.
    fn verdict<'e>(&'e self, evidence: SegmentEvidence<'e>) -> Box<dyn Verdict + 'e> {
        Box::new(RuleVerdict::new(*self, &evidence))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rule_rejects_every_segment_with_an_error_beyond_its_level() {
        for (rule, noise) in [(StopRule::WITHIN, 0.0), (StopRule::Within(0.5), 0.01)] {
            let level = rule.rejects_beyond(0.2, noise).unwrap();
            for (error, accepted) in [(level * (1.0 - 1e-9), true), (level * (1.0 + 1e-9), false)] {
                let errors = [0.0, 0.5 * level, error, 0.0];
                let e = SegmentEvidence {
                    brush: 0.2,
                    reach: 0.1,
                    chord: 1.0,
                    errors: &errors,
                    outside: &[],
                    out_of_focus: false,
                    planar: true,
                    noise,
                };
                assert_eq!(rule.accepts(&e), accepted, "{rule} at {error}");
                // Through the forwarding impls too.
                let boxed: Box<dyn Acceptance> = Box::new(rule);
                assert_eq!(boxed.rejects_beyond(0.2, noise), Some(level));
            }
        }
        // Distances to the curve decide the band and crossing rules: no such level.
        assert_eq!(StopRule::Band.rejects_beyond(0.2, 0.0), None);
        assert_eq!(StopRule::Crossing.rejects_beyond(0.2, 0.0), None);
    }
}
