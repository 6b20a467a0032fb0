//! [`Options`]: what a decomposition is asked to do, with a builder method per field.

use std::time::Duration;

use serde::{Deserialize, Serialize};

use crate::{Alignment, Anchors, Brush, RestRule, StopRule, Strategy};
#[cfg(doc)]
use crate::{Decomposer, SegmentKind, Termination, Trajectory};

/// Options of a decomposition. `Default` is the refined strategy with its own stop test and
/// alignment ([`Strategy::default_stop_rule`], [`Strategy::default_alignment`]) and the
/// automatic brush.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
#[non_exhaustive]
pub struct Options {
    /// The search strategy.
    pub strategy: Strategy,
    /// How samples are paired with primitive points; `None`: the strategy's default.
    pub alignment: Option<Alignment>,
    /// The built-in stop test (replaced by [`Decomposer::with_acceptance`]); `None`: the
    /// strategy's default.
    pub stop_rule: Option<StopRule>,
    /// How the brush width is obtained.
    pub brush: Brush,
    /// Overrides the set's precision (fraction of the drawing area).
    pub precision: Option<f64>,
    /// Caps the iterations of the strategy's main loop (see [`Strategy`]); default 4 n + 100
    /// for n samples. A capped run returns what it has, with termination `IterationCap`.
    pub max_iterations: Option<usize>,
    /// Measurement noise sigma per coordinate, input units; `None`: estimated from the
    /// trajectory ([`Trajectory::noise_sigma`]). `Some(0.0)` treats the data as exact.
    pub noise: Option<f64>,
    /// Where the primitives' ends are placed; `None`: the strategy's default
    /// ([`Strategy::default_anchors`]).
    pub anchors: Option<Anchors>,
    /// How rests (the trajectory still within its noise, [`Trajectory::rests`]) are found;
    /// the movements between them are decomposed and each rest becomes a segment of kind
    /// [`SegmentKind::Rest`]. `None` reads the whole trajectory as movement. Default
    /// [`RestRule::default`]. Decompositions at given points ([`Decomposer::decompose_at`])
    /// ignore it.
    pub rests: Option<RestRule>,
    /// A time limit for one decomposition (> 0); `None`: none. Written in JSON as seconds. When
    /// it runs out, the strategy stops at its next unit of work and the result is the decomposition it
    /// has (contiguous segments over all samples, some perhaps failing the stop test), with
    /// termination [`Termination::Timeout`](crate::Termination::Timeout). The clock is read
    /// between fits, so a run overshoots by at most one fit of the longest segment.
    #[serde(with = "seconds")]
    pub time_limit: Option<Duration>,
    /// For a pose demonstration ([`Trajectory::with_orientations`]): the largest angle, radians
    /// (> 0), between a sample's orientation and its segment's reproduced orientation (the
    /// geodesic between the segment's end orientations, with its timing) that the stop test
    /// accepts; a segment that turns off its geodesic by more needs work and is split where it
    /// is farthest off. Default [`DEFAULT_ANGLE_TOLERANCE`] degrees. Position-only input ignores it.
    pub angle_tolerance: f64,
}

/// Builder methods, one per field, so that options can be made outside this crate:
///
/// ```
/// use std::time::Duration;
/// use decomp_core::{Alignment, Options, Strategy};
/// let o = Options::default()
///     .strategy(Strategy::Paper)
///     .alignment(Alignment::Time)
///     .time_limit(Duration::from_millis(500))
///     .rests(None);
/// assert_eq!((o.strategy, o.alignment, o.rests), (Strategy::Paper, Some(Alignment::Time), None));
/// ```
impl Options {
    /// Sets [`Options::strategy`].
    pub fn strategy(mut self, strategy: Strategy) -> Self {
        self.strategy = strategy;
        self
    }
    /// Sets [`Options::alignment`] (unset: the strategy's).
    pub fn alignment(mut self, alignment: Alignment) -> Self {
        self.alignment = Some(alignment);
        self
    }
    /// Sets [`Options::stop_rule`] (unset: the strategy's).
    pub fn stop_rule(mut self, rule: StopRule) -> Self {
        self.stop_rule = Some(rule);
        self
    }
    /// Sets [`Options::brush`].
    pub fn brush(mut self, brush: Brush) -> Self {
        self.brush = brush;
        self
    }
    /// Sets [`Options::precision`] (unset: the set's).
    pub fn precision(mut self, precision: f64) -> Self {
        self.precision = Some(precision);
        self
    }
    /// Sets [`Options::max_iterations`] (unset: 4 n + 100).
    pub fn max_iterations(mut self, cap: usize) -> Self {
        self.max_iterations = Some(cap);
        self
    }
    /// Sets [`Options::noise`], input units (unset: estimated).
    pub fn noise(mut self, sigma: f64) -> Self {
        self.noise = Some(sigma);
        self
    }
    /// Sets [`Options::anchors`] (unset: the strategy's).
    pub fn anchors(mut self, anchors: Anchors) -> Self {
        self.anchors = Some(anchors);
        self
    }
    /// Sets [`Options::rests`]; `None` reads every sample as movement.
    pub fn rests(mut self, rule: Option<RestRule>) -> Self {
        self.rests = rule;
        self
    }
    /// Sets [`Options::time_limit`].
    pub fn time_limit(mut self, limit: Duration) -> Self {
        self.time_limit = Some(limit);
        self
    }
    /// Sets [`Options::angle_tolerance`], radians.
    pub fn angle_tolerance(mut self, radians: f64) -> Self {
        self.angle_tolerance = radians;
        self
    }
}

/// An optional duration as seconds in JSON (`null` for none), as the option was written before
/// it was a `Duration`.
mod seconds {
    use std::time::Duration;

    use serde::{Deserialize, Deserializer, Serializer};

    pub(super) fn serialize<S: Serializer>(d: &Option<Duration>, s: S) -> Result<S::Ok, S::Error> {
        match d {
            Some(d) => s.serialize_some(&d.as_secs_f64()),
            None => s.serialize_none(),
        }
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Option<Duration>, D::Error> {
        match Option::<f64>::deserialize(d)? {
            None => Ok(None),
            Some(t) if t.is_finite() && t > 0.0 => Ok(Some(Duration::from_secs_f64(t.min(1e9)))),
            Some(t) => Err(serde::de::Error::custom(format!(
                "time_limit must be a finite number of seconds > 0, got {t}"
            ))),
        }
    }
}

impl Default for Options {
    fn default() -> Self {
        Options {
            strategy: Strategy::default(),
            alignment: None,
            stop_rule: None,
            brush: Brush::default(),
            precision: None,
            max_iterations: None,
            noise: None,
            anchors: None,
            rests: Some(RestRule::default()),
            time_limit: None,
            angle_tolerance: DEFAULT_ANGLE_TOLERANCE.to_radians(),
        }
    }
}

/// The default [`Options::angle_tolerance`], degrees: chosen on synthetic pose logs with one to
/// three wrist turns of their own minimum-jerk timing (docs/algorithm.md, Section 17).
pub const DEFAULT_ANGLE_TOLERANCE: f64 = 15.0;
