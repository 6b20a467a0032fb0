//! The decomposition strategies.

use serde::{Deserialize, Serialize};

/// How the solver searches for decomposition points.
///
/// All strategies share one fitting path ([`SegmentFit`](crate::SegmentFit)) and one stop test
/// ([`Acceptance`](crate::Acceptance)); they differ in how they choose where to split.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Strategy {
    /// The paper's greedy loop: Algorithms 1-3 (Section II and Appendix B).
    #[default]
    Paper,
    /// The paper's loop, then moving, merging and re-splitting decomposition points until
    /// nothing changes.
    Refined,
    /// The fewest segments that all pass the stop test, smallest maximum error among those
    /// (dynamic programming); the reference bound for the others.
    Optimal,
}

impl Strategy {
    /// All strategies.
    pub const ALL: [Strategy; 3] = [Strategy::Paper, Strategy::Refined, Strategy::Optimal];

    /// The strategy's name: `paper`, `refined`, `optimal`.
    pub fn as_str(self) -> &'static str {
        match self {
            Strategy::Paper => "paper",
            Strategy::Refined => "refined",
            Strategy::Optimal => "optimal",
        }
    }

    /// Parses [`Strategy::as_str`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.as_str() == name)
    }
}
