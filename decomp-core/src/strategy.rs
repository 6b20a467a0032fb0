//! The decomposition strategies.

use crate::names::named_enum;
use crate::{Alignment, Anchors, StopRule};

/// How the solver searches for decomposition points.
///
/// All strategies share one fitting path and one stop test ([`Acceptance`](crate::Acceptance));
/// they differ in how they choose where to split. Each counts its work in iterations of its
/// main loop, which [`Options::max_iterations`](crate::Options::max_iterations) caps: a split
/// tried (`paper`), a split tried or a round of moves, merges and splits (`refined`), a
/// candidate decomposition point expanded by the dynamic programme (`optimal`).
///
/// Work, for n samples and P primitives: a fit of a segment of L samples evaluates at most
/// L P samples (fewer: primitives are screened and their scores cut short). `paper` fits two
/// segments per iteration and two more for each point Algorithm 2 removes; `refined` solves a copy of at most 100 samples first, then
/// places the points at finer and finer resolution (each level a tenth of the step before),
/// where each pass tries O(points) moves of O(log n) positions and merges runs of at most 16
/// segments; `optimal` expands at most 120 candidates plus the refined points, each against at
/// most 32 beyond 242 of them. The default cap of 4 n + 100 iterations bounds every loop, and
/// [`Options::time_limit`](crate::Options::time_limit) bounds the time (`docs/scaling.md`
/// measures time against n: exponents of at most 1.1 per decade).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
#[non_exhaustive]
pub enum Strategy {
    /// The paper's greedy loop: Algorithms 1-3 (Section II and Appendix B).
    Paper,
    /// The paper's process with a better split point, then moving, merging and re-splitting
    /// decomposition points until nothing changes. The default.
    #[default]
    Refined,
    /// The fewest segments that all pass the stop test, the least total squared error among
    /// those (dynamic programming); the reference bound for the others.
    Optimal,
}

named_enum!(Strategy, "strategy", {
    Paper => "paper", "The paper's greedy loop (Algorithms 1-3)";
    Refined => "refined", "The paper's process with better split points, then moves, merges and re-splits";
    Optimal => "optimal", "The fewest segments that pass the stop test (dynamic programming; slower)";
});

impl Strategy {
    /// The stop test used unless one is given: the paper's literal "intersection" (crossing) for
    /// `paper`, [`StopRule::WITHIN`] for `refined` and `optimal` (measured in `docs/quality.md`).
    pub fn default_stop_rule(self) -> &'static StopRule {
        match self {
            Strategy::Paper => &StopRule::Crossing,
            Strategy::Refined | Strategy::Optimal => &StopRule::WITHIN,
        }
    }

    /// The alignment used unless one is given: arc length for `paper`, the better of time and
    /// arc length per segment ([`Alignment::Best`]) for `refined` and `optimal` (measured in
    /// `docs/quality.md`).
    pub fn default_alignment(self) -> Alignment {
        match self {
            Strategy::Paper => Alignment::ArcLength,
            Strategy::Refined | Strategy::Optimal => Alignment::Best,
        }
    }

    /// Where the primitives' ends are placed unless told: on the samples for `paper` (as in the
    /// paper), at their least-squares positions for `refined` and `optimal` (measured in
    /// `docs/quality.md`).
    pub fn default_anchors(self) -> Anchors {
        match self {
            Strategy::Paper => Anchors::Samples,
            Strategy::Refined | Strategy::Optimal => Anchors::LeastSquares,
        }
    }
}
