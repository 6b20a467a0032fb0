//! The stop test: does a fitted primitive leave a feature of the demonstration uncaptured?

use serde::{Deserialize, Serialize};

use crate::Vec3;

/// Where one demonstration sample lies relative to the fitted primitive's curve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Lateral {
    /// Euclidean distance from the sample to the nearest point of the curve, in input units.
    pub distance: f64,
    /// Side of the curve in 2D: +1 left of the direction of travel, -1 right, 0 on it or in 3D.
    pub side: f64,
    /// Offset from the nearest curve point to the sample, in the primitive's own chord frame
    /// scaled to input units (so its length is `distance`).
    pub offset: Vec3,
}

/// What a stop test sees of one fitted segment.
#[derive(Debug, Clone, Copy)]
pub struct SegmentEvidence<'a> {
    /// Brush width w in input units; the band is the set of points within w / 2 of the curve.
    pub brush: f64,
    /// Chord length of the segment in input units.
    pub chord: f64,
    /// Each sample's position relative to the fitted curve, first to last.
    pub lateral: &'a [Lateral],
    /// Each sample's time-aligned Euclidean error, in input units.
    pub errors: &'a [f64],
    /// The paper's boxFlag: some sample lies outside the area of focus widened by w / 2.
    pub out_of_focus: bool,
    /// Whether the comparison is planar (2D), where "side" is defined.
    pub planar: bool,
}

impl SegmentEvidence<'_> {
    /// Whether some sample lies outside the brush band (distance > w / 2).
    pub fn leaves_band(&self) -> bool {
        let h = self.brush / 2.0;
        self.lateral.iter().any(|l| l.distance > h)
    }

    /// Whether the demonstration passes from one side of the brush band to the other: samples
    /// beyond w / 2 on both sides (2D), or two samples beyond w / 2 whose offsets point in opposite
    /// directions (3D, offset dot product < 0).
    pub fn crosses(&self) -> bool {
        let h = self.brush / 2.0;
        let outside = self.lateral.iter().filter(|l| l.distance > h);
        if self.planar {
            let (mut left, mut right) = (false, false);
            for l in outside {
                left |= l.side > 0.0;
                right |= l.side < 0.0;
                if left && right {
                    return true;
                }
            }
            false
        } else {
            let offsets: Vec<Vec3> = outside.map(|l| l.offset).collect();
            offsets
                .iter()
                .enumerate()
                .any(|(i, a)| offsets[i + 1..].iter().any(|b| a.dot(b) < 0.0))
        }
    }

    /// Largest distance from a sample to the curve, in input units.
    pub fn max_lateral(&self) -> f64 {
        self.lateral.iter().map(|l| l.distance).fold(0.0, f64::max)
    }
}

/// The stop test of the decomposition (Section II-B): whether a segment's best primitive is
/// accepted as the final interpretation of that part, or the demonstration still shows a
/// feature that further decomposition should capture.
///
/// ```
/// use decomp_core::{Acceptance, Lateral, SegmentEvidence, StopRule};
/// let lateral = [Lateral { distance: 0.3, side: 1.0, ..Default::default() },
///                Lateral { distance: 0.3, side: -1.0, ..Default::default() }];
/// let e = SegmentEvidence { brush: 0.4, chord: 1.0, lateral: &lateral, errors: &[0.3, 0.3],
///                           out_of_focus: false, planar: true };
/// assert!(!StopRule::Crossing.accepts(&e)); // beyond w/2 = 0.2 on both sides
/// assert!(!StopRule::Band.accepts(&e));
/// ```
pub trait Acceptance {
    /// Short name, as shown in results.
    fn name(&self) -> &str;

    /// `true` when the segment needs no further decomposition.
    fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool;
}

impl<T: Acceptance + ?Sized> Acceptance for &T {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool {
        (**self).accepts(evidence)
    }
}

impl<T: Acceptance + ?Sized> Acceptance for Box<T> {
    fn name(&self) -> &str {
        (**self).name()
    }
    fn accepts(&self, evidence: &SegmentEvidence<'_>) -> bool {
        (**self).accepts(evidence)
    }
}

/// The built-in readings of the paper's "intersection" between primitive and demonstration.
///
/// Both also reject a segment whose demonstration leaves the area of focus (the paper's
/// boxFlag). See `docs/algorithm.md` for the measurements behind each.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum StopRule {
    /// Needs work while the demonstration passes from one side of the brush band to the other.
    #[default]
    Crossing,
    /// Needs work while any sample lies outside the brush band.
    Band,
}

impl StopRule {
    /// All built-in rules.
    pub const ALL: [StopRule; 2] = [StopRule::Crossing, StopRule::Band];

    /// The rule's name: `crossing` or `band`.
    pub fn as_str(self) -> &'static str {
        match self {
            StopRule::Crossing => "crossing",
            StopRule::Band => "band",
        }
    }

    /// Parses [`StopRule::as_str`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.as_str() == name)
    }
}

impl Acceptance for StopRule {
    fn name(&self) -> &str {
        self.as_str()
    }

    fn accepts(&self, e: &SegmentEvidence<'_>) -> bool {
        if e.out_of_focus {
            return false;
        }
        match self {
            StopRule::Crossing => !e.crosses(),
            StopRule::Band => !e.leaves_band(),
        }
    }
}
