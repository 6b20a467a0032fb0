//! The solver's entry points: [`Decomposer`] and [`decompose`].

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::anchors::{fit_anchors, fit_anchors_wide};
use crate::clock::Clock;
use crate::fitter::Fitter;
use crate::optimal::Optimum;
use crate::paper::PaperLoop;
use crate::refined::RefinedLoop;
use crate::search::{Given, Run, Search};
use crate::{
    Acceptance, Alignment, Anchors, Brush, Decomposition, Error, Options, PreparedSet,
    PrimitiveSource, Rest, Result, Segment, SegmentKind, StopRule, Strategy, Termination,
    Trajectory,
};

/// Decomposes trajectories with one primitive set; reuses the set's tables across calls.
///
/// Generic over any [`PrimitiveSource`], including `dyn PrimitiveSource`.
///
/// ```
/// use decomp_core::{Decomposer, PrimitiveSource, Strategy, Trajectory, Vec3};
///
/// struct Line;
/// impl PrimitiveSource for Line {
///     fn name(&self) -> &str { "line" }
///     fn precision(&self) -> f64 { 0.05 }
///     fn len(&self) -> usize { 1 }
///     fn primitive_name(&self, _: usize) -> &str { "straight" }
///     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
///         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
///     }
/// }
///
/// // An L: two straight strokes at a right angle.
/// let pts: Vec<[f64; 2]> = (0..=20).map(|k| if k <= 10 { [0.0, 1.0 - k as f64 / 10.0] }
///                                             else { [(k - 10) as f64 / 10.0, 0.0] }).collect();
/// let traj = Trajectory::from_xy(&pts)?;
/// let set: &dyn PrimitiveSource = &Line;
/// let result = Decomposer::new(set)?.strategy(Strategy::Paper).decompose(&traj)?;
/// assert_eq!(result.decomposition_points(), vec![0, 10, 20]);
/// assert!(result.max_error < 1e-12);
/// # Ok::<(), decomp_core::Error>(())
/// ```
pub struct Decomposer<'s, S: ?Sized> {
    source: &'s S,
    prepared: Arc<PreparedSet>,
    options: Options,
    acceptance: Option<Box<dyn Acceptance + Send + Sync + 's>>,
}

impl<'s, S: PrimitiveSource + ?Sized> Decomposer<'s, S> {
    /// Validates and tabulates `source`; default [`Options`].
    pub fn new(source: &'s S) -> Result<Self> {
        Ok(Decomposer {
            prepared: Arc::new(PreparedSet::new(source)?),
            source,
            options: Options::default(),
            acceptance: None,
        })
    }

    /// The set's tables, to build further decomposers of the same set without tabulating it
    /// again ([`Decomposer::with_tables`]): for callers that cannot keep one decomposer, such as
    /// bindings that own the set elsewhere.
    pub fn tables(&self) -> Tables {
        Tables {
            prepared: self.prepared.clone(),
            fingerprint: Arc::new(Fingerprint::of(self.source)),
        }
    }

    /// A decomposer for `source` with tables built before ([`Decomposer::tables`]), default
    /// [`Options`]. Cheap: the tables are shared. The tables must be `source`'s: its name,
    /// size, dimension, mirroring and a point of every primitive are compared, and a mismatch
    /// is an error.
    ///
    /// ```
    /// # use decomp_core::{Decomposer, PrimitiveSource, Trajectory, Vec3};
    /// # struct Line;
    /// # impl PrimitiveSource for Line {
    /// #     fn name(&self) -> &str { "line" }
    /// #     fn precision(&self) -> f64 { 0.05 }
    /// #     fn len(&self) -> usize { 1 }
    /// #     fn primitive_name(&self, _: usize) -> &str { "straight" }
    /// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
    /// #         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
    /// #     }
    /// # }
    /// let tables = Decomposer::new(&Line)?.tables();
    /// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])?;
    /// let again = Decomposer::with_tables(&Line, &tables)?;
    /// assert_eq!(again.decompose(&t)?.segments.len(), 1);
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn with_tables(source: &'s S, tables: &Tables) -> Result<Self> {
        if *tables.fingerprint != Fingerprint::of(source) {
            return Err(Error::InvalidOption {
                name: "tables",
                message: format!(
                    "the tables were built for set `{}`, not for this `{}`",
                    tables.fingerprint.name,
                    source.name()
                ),
            });
        }
        Ok(Decomposer {
            prepared: tables.prepared.clone(),
            source,
            options: Options::default(),
            acceptance: None,
        })
    }

    /// A decomposer for `source` with tables known to be its own (built from it in this crate):
    /// [`Decomposer::with_tables`] without the check.
    pub(crate) fn trusted(source: &'s S, tables: &Tables) -> Self {
        Decomposer {
            prepared: tables.prepared.clone(),
            source,
            options: Options::default(),
            acceptance: None,
        }
    }

    /// Replaces all options.
    pub fn options(mut self, options: Options) -> Self {
        self.options = options;
        self
    }

    /// Sets the strategy.
    pub fn strategy(mut self, strategy: Strategy) -> Self {
        self.options.strategy = strategy;
        self
    }

    /// Sets the alignment.
    pub fn alignment(mut self, alignment: Alignment) -> Self {
        self.options.alignment = Some(alignment);
        self
    }

    /// Sets the built-in stop test.
    pub fn stop_rule(mut self, rule: StopRule) -> Self {
        self.options.stop_rule = Some(rule);
        self.acceptance = None;
        self
    }

    /// Sets how the brush width is obtained.
    pub fn brush(mut self, brush: Brush) -> Self {
        self.options.brush = brush;
        self
    }

    /// Sets the measurement noise sigma (input units) instead of estimating it.
    pub fn noise(mut self, sigma: f64) -> Self {
        self.options.noise = Some(sigma);
        self
    }

    /// Sets where the primitives' ends are placed.
    pub fn anchors(mut self, anchors: Anchors) -> Self {
        self.options.anchors = Some(anchors);
        self
    }

    /// Overrides the set's precision.
    pub fn precision(mut self, precision: f64) -> Self {
        self.options.precision = Some(precision);
        self
    }

    /// Uses a custom stop test instead of the built-in [`StopRule`].
    pub fn with_acceptance(mut self, acceptance: impl Acceptance + Send + Sync + 's) -> Self {
        self.acceptance = Some(Box::new(acceptance));
        self
    }

    /// The current options.
    pub fn current_options(&self) -> &Options {
        &self.options
    }

    /// The primitive set.
    pub fn source(&self) -> &'s S {
        self.source
    }

    /// Decomposes `trajectory` into a sequence of the set's primitives.
    pub fn decompose(&self, trajectory: &Trajectory) -> Result<Decomposition> {
        self.solve(trajectory, None, &self.options, None)
    }

    /// The reading of `trajectory` with the given decomposition points (strictly increasing,
    /// from 0 to n - 1): the best primitive of each segment, its errors and the stop test's
    /// verdict. Scores a segmentation from elsewhere (a ground truth, a hand labelling).
    ///
    /// ```
    /// # use decomp_core::{Decomposer, PrimitiveSource, Trajectory, Vec3};
    /// # struct Line;
    /// # impl PrimitiveSource for Line {
    /// #     fn name(&self) -> &str { "line" }
    /// #     fn precision(&self) -> f64 { 0.05 }
    /// #     fn len(&self) -> usize { 1 }
    /// #     fn primitive_name(&self, _: usize) -> &str { "straight" }
    /// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
    /// #         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
    /// #     }
    /// # }
    /// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [2.0, 2.0]])?;
    /// let r = Decomposer::new(&Line)?.decompose_at(&t, &[0, 2, 4])?;
    /// assert_eq!(r.segments.len(), 2);
    /// assert!(r.max_error < 1e-12 && r.segments.iter().all(|s| s.accepted));
    /// assert!(Decomposer::new(&Line)?.decompose_at(&t, &[0, 3, 2, 4]).is_err());
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn decompose_at(&self, trajectory: &Trajectory, points: &[usize]) -> Result<Decomposition> {
        self.decompose_at_with(trajectory, points, &self.options)
    }

    /// Decomposes `trajectory` under other options than this decomposer's (the set's tables and
    /// any custom stop test are reused): for callers that share one decomposer between
    /// threads and vary, say, the brush per input.
    pub fn decompose_with(
        &self,
        trajectory: &Trajectory,
        options: &Options,
    ) -> Result<Decomposition> {
        self.solve(trajectory, None, options, None)
    }

    /// [`Decomposer::decompose_at`] under other options than this decomposer's.
    pub fn decompose_at_with(
        &self,
        trajectory: &Trajectory,
        points: &[usize],
        options: &Options,
    ) -> Result<Decomposition> {
        let n = trajectory.len();
        let valid = points.len() >= 2
            && points[0] == 0
            && points[points.len() - 1] == n - 1
            && points.windows(2).all(|w| w[0] < w[1]);
        if !valid {
            return Err(Error::InvalidOption {
                name: "points",
                message: format!(
                    "decomposition points must increase strictly from 0 to {}",
                    n - 1
                ),
            });
        }
        self.solve(trajectory, Some(points), options, None)
    }

    /// The decomposition after each step of `result`'s history, as `result` was found (the
    /// paper's support video): each step's decomposition points read as
    /// [`Decomposer::decompose_at`] reads them, under this decomposer's options with `result`'s
    /// brush and noise level (so every step meets the same stop test), and `result`'s rests kept
    /// as rests in every step. The last step's segments are `result`'s.
    ///
    /// ```
    /// # use decomp_core::{Decomposer, PrimitiveSource, Trajectory, Vec3};
    /// # struct Line;
    /// # impl PrimitiveSource for Line {
    /// #     fn name(&self) -> &str { "line" }
    /// #     fn precision(&self) -> f64 { 0.05 }
    /// #     fn len(&self) -> usize { 1 }
    /// #     fn primitive_name(&self, _: usize) -> &str { "straight" }
    /// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
    /// #         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
    /// #     }
    /// # }
    /// let corner: Vec<[f64; 2]> = (0..=40)
    ///     .map(|k| if k <= 20 { [k as f64, 0.0] } else { [20.0, (k - 20) as f64] })
    ///     .collect();
    /// let t = Trajectory::from_xy(&corner)?;
    /// let d = Decomposer::new(&Line)?;
    /// let result = d.decompose(&t)?;
    /// let steps = d.steps(&t, &result)?;
    /// assert_eq!(steps.len(), result.history.len());
    /// assert_eq!(steps[0].segments.len(), 1);
    /// assert_eq!(steps.last().unwrap().decomposition_points(), result.decomposition_points());
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn steps(
        &self,
        trajectory: &Trajectory,
        result: &Decomposition,
    ) -> Result<Vec<Decomposition>> {
        let o = Options {
            brush: Brush::Width(result.brush),
            noise: Some(result.noise),
            rests: None,
            ..self.options
        };
        let rests: Vec<Rest> = result
            .segments
            .iter()
            .filter(|s| s.kind == SegmentKind::Rest)
            .map(|s| Rest {
                start: s.start,
                end: s.end,
            })
            .collect();
        result
            .history
            .iter()
            .map(|points| {
                if rests.is_empty() {
                    return self.decompose_at_with(trajectory, points, &o);
                }
                let r = self.resolve(trajectory, &o)?;
                let clock = Clock::until(None);
                self.around_rests(trajectory, &rests, &o, &r, &clock, Some(points))
            })
            .collect()
    }

    /// Resolve the options, search, assemble the result; `clock` is the run's time limit when
    /// this is part of a larger run (a movement between rests), else it starts now.
    pub(crate) fn solve(
        &self,
        trajectory: &Trajectory,
        given: Option<&[usize]>,
        o: &Options,
        clock: Option<&Clock>,
    ) -> Result<Decomposition> {
        let r = self.resolve(trajectory, o)?;
        let clock = match clock {
            Some(c) => c.clone(),
            None => Clock::until(time_limit(o)?.map(|t| Instant::now() + t)),
        };
        if let (None, Some(rule)) = (given, &o.rests) {
            rule.validate()?;
            let rests = trajectory.rests(rule, r.noise);
            if !rests.is_empty() {
                return self.around_rests(trajectory, &rests, o, &r, &clock, None);
            }
        }
        let mut fitter = Fitter::new(
            self.source,
            &self.prepared,
            trajectory,
            r.alignment,
            r.acceptance,
            r.brush,
            r.noise,
        )
        .with_angle_tolerance(o.angle_tolerance)
        .with_clock(clock);
        let cap = o.max_iterations.unwrap_or(4 * trajectory.len() + 100);
        let run = match (given, o.strategy) {
            (Some(points), _) => Given { points }.search(&mut fitter),
            (None, Strategy::Paper) => PaperLoop { cap }.search(&mut fitter),
            (None, Strategy::Refined) => RefinedLoop { cap }.search(&mut fitter),
            (None, Strategy::Optimal) => Optimum { cap }.search(&mut fitter),
        };
        let mut run = run;
        if fitter.timed_out() {
            run.termination = Termination::Timeout;
            run.record();
        }
        Ok(self.assemble(&mut fitter, run, &r, o))
    }

    /// The options of one decomposition made concrete: the strategy's defaults filled in, the
    /// brush measured on `trajectory`, the noise estimated or checked.
    fn resolve<'a>(&'a self, trajectory: &Trajectory, o: &'a Options) -> Result<Resolved<'a>> {
        let source = self.source;
        if source.dim() > trajectory.dim() {
            return Err(Error::DimensionMismatch {
                set: source.name().to_string(),
                set_dim: source.dim(),
                trajectory_dim: trajectory.dim(),
            });
        }
        let precision = o.precision.unwrap_or(source.precision());
        let brush = o.brush.width(precision, trajectory)?;
        let acceptance: &dyn Acceptance = match &self.acceptance {
            Some(a) => a,
            None => o
                .stop_rule
                .as_ref()
                .unwrap_or(o.strategy.default_stop_rule()),
        };
        let noise = match o.noise {
            Some(sigma) if sigma.is_finite() && sigma >= 0.0 => sigma,
            Some(sigma) => {
                return Err(Error::InvalidOption {
                    name: "noise",
                    message: format!("must be finite and >= 0, got {sigma}"),
                });
            }
            None => trajectory.noise_sigma(),
        };
        Ok(Resolved {
            precision,
            brush,
            acceptance,
            alignment: o.alignment.unwrap_or(o.strategy.default_alignment()),
            noise,
            // In D >= 4 dimensions least-squares anchors cost more than the search (numerical
            // Jacobians of D x D blocks; docs/quality.md, "Joint space"): asked for, not default.
            anchors: o.anchors.unwrap_or(if trajectory.is_wide() {
                Anchors::Samples
            } else {
                o.strategy.default_anchors()
            }),
        })
    }

    /// The decomposition from a search's run: segments, the reproduction (anchors fitted when
    /// asked), errors and the record of the search.
    fn assemble(
        &self,
        fitter: &mut Fitter<'_, S>,
        run: Run,
        r: &Resolved<'_>,
        o: &Options,
    ) -> Decomposition {
        let trajectory = fitter.trajectory();
        let mut reproduction = Vec::with_capacity(trajectory.len());
        let mut wide = Vec::new();
        let mut segments = Vec::with_capacity(run.partition.segments());
        let mut sse = 0.0;
        for f in run.partition.fits() {
            let placement = if trajectory.is_wide() {
                fitter.reproduce_wide(f, &mut wide)
            } else {
                fitter.reproduce(f, &mut reproduction);
                None
            };
            sse += f.sse;
            // A primitive's own orientation channel, where it has one (else the record
            // measures the geodesic, as the stop test did).
            let orientation = trajectory
                .orientations()
                .filter(|_| f.frame.is_some())
                .and_then(|o| {
                    let mut own = false;
                    let turn = o.segment_by(
                        f.start,
                        f.end,
                        |k| trajectory.time(k),
                        |start, end, s, out| {
                            own = self
                                .source
                                .orientations_into(f.primitive(), start, end, s, out);
                            own
                        },
                    );
                    own.then_some(turn)
                });
            segments.push(Segment {
                start: f.start,
                end: f.end,
                kind: SegmentKind::Movement {
                    primitive: f.primitive(),
                    name: self.source.primitive_name(f.primitive()).to_string(),
                    frame: f.frame,
                    placement,
                },
                mse: f.mse(),
                me: f.me(),
                max_error: f.max_distance(),
                fit_error: f.max_distance(),
                out_of_focus: f.out_of_focus,
                accepted: !f.needs_work,
                orientation,
            });
        }
        if trajectory.is_wide() {
            wide.extend_from_slice(trajectory.sample(trajectory.len() - 1));
            let d = trajectory.dim();
            reproduction.extend(
                wide.chunks_exact(d)
                    .map(|p| crate::Vec3::new(p[0], p[1], p[2])),
            );
        } else {
            reproduction.push(trajectory.point(trajectory.len() - 1));
        }
        let anchors = match r.anchors {
            Anchors::LeastSquares
                if trajectory.is_wide()
                    && fit_anchors_wide(trajectory, &mut segments, &mut wide) =>
            {
                let d = trajectory.dim();
                for (q, p) in reproduction.iter_mut().zip(wide.chunks_exact(d)) {
                    *q = crate::Vec3::new(p[0], p[1], p[2]);
                }
                sse = (0..trajectory.len())
                    .map(|k| {
                        crate::trajectory::squared_distance(
                            trajectory.sample(k),
                            &wide[k * d..(k + 1) * d],
                        )
                    })
                    .sum();
                Anchors::LeastSquares
            }
            Anchors::LeastSquares if fit_anchors(trajectory, &mut segments, &mut reproduction) => {
                sse = trajectory
                    .points()
                    .iter()
                    .zip(&reproduction)
                    .map(|(p, q)| (p - q).norm_squared())
                    .sum();
                Anchors::LeastSquares
            }
            _ => Anchors::Samples,
        };
        // With anchors on the samples, shared decomposition points have zero error, so summing
        // segment errors counts each sample's error once.
        r.decomposition(
            self.source.name(),
            o.strategy,
            Assembled {
                anchors,
                dim: trajectory.dim(),
                segments,
                reproduction,
                reproduction_nd: wide,
                history: run.history,
                iterations: run.iterations,
                termination: run.termination,
                sse,
            },
        )
    }
}

/// A primitive set's tables, as [`Decomposer::new`] builds them (the set validated, sampled,
/// its areas of focus and arc-length tables), shared between decomposers of that set
/// ([`Decomposer::with_tables`]).
#[derive(Debug, Clone)]
pub struct Tables {
    prepared: Arc<PreparedSet>,
    fingerprint: Arc<Fingerprint>,
}

/// What identifies a set for its tables: name, size, dimension, mirroring and each primitive at
/// one parameter.
#[derive(Debug, Clone, PartialEq)]
struct Fingerprint {
    name: String,
    len: usize,
    dim: usize,
    mirror: bool,
    points: Vec<crate::Vec3>,
}

impl Fingerprint {
    fn of<S: PrimitiveSource + ?Sized>(source: &S) -> Self {
        Fingerprint {
            name: source.name().to_string(),
            len: source.len(),
            dim: source.dim(),
            mirror: source.allows_mirror(),
            points: (0..source.len()).map(|i| source.eval(i, 0.371)).collect(),
        }
    }
}

/// The time limit of `o` as a duration, checked.
fn time_limit(o: &Options) -> Result<Option<Duration>> {
    match o.time_limit {
        Some(t) if t.is_zero() => Err(Error::InvalidOption {
            name: "time_limit",
            message: "must be longer than zero".into(),
        }),
        t => Ok(t),
    }
}

/// The options of one decomposition, made concrete for its trajectory.
pub(crate) struct Resolved<'a> {
    pub(crate) precision: f64,
    pub(crate) brush: f64,
    pub(crate) acceptance: &'a dyn Acceptance,
    pub(crate) alignment: Alignment,
    pub(crate) noise: f64,
    pub(crate) anchors: Anchors,
}

/// What a search (or the readings around rests) made, for [`Resolved::decomposition`].
pub(crate) struct Assembled {
    /// Where the primitives' ends were placed.
    pub(crate) anchors: Anchors,
    /// The trajectory's dimension.
    pub(crate) dim: usize,
    /// The segments, in order, contiguous over all samples.
    pub(crate) segments: Vec<Segment>,
    /// One reproduced point per sample (of D >= 4 dimensions, its first three coordinates).
    pub(crate) reproduction: Vec<crate::Vec3>,
    /// Of D >= 4 dimensions: the reproduction, D coordinates per sample; empty otherwise.
    pub(crate) reproduction_nd: Vec<f64>,
    /// The decomposition points after each step.
    pub(crate) history: Vec<Vec<usize>>,
    /// Iterations of the strategies' main loops.
    pub(crate) iterations: usize,
    /// Why the search stopped.
    pub(crate) termination: Termination,
    /// The summed squared distance of every sample from its reproduction, each sample counted
    /// once.
    pub(crate) sse: f64,
}

impl Resolved<'_> {
    /// The one place a [`Decomposition`] is made: these options as resolved, and what was
    /// assembled. Its largest error is its largest segment's; its rmse is
    /// sqrt(sse / n) over the n samples.
    pub(crate) fn decomposition(
        &self,
        set: &str,
        strategy: Strategy,
        a: Assembled,
    ) -> Decomposition {
        let max_error = a.segments.iter().map(|s| s.max_error).fold(0.0, f64::max);
        let rmse = (a.sse / a.reproduction.len() as f64).sqrt();
        Decomposition {
            set: set.to_string(),
            strategy,
            alignment: self.alignment,
            stop_rule: self.acceptance.label(),
            precision: self.precision,
            brush: self.brush,
            noise: self.noise,
            anchors: a.anchors,
            dim: a.dim,
            segments: a.segments,
            reproduction: a.reproduction,
            reproduction_nd: a.reproduction_nd,
            history: a.history,
            iterations: a.iterations,
            termination: a.termination,
            max_error,
            rmse,
            stop_level: self
                .acceptance
                .rejects_beyond(self.brush, crate::noise::allowed_noise(self.noise, a.dim)),
        }
    }
}

/// Decomposes `trajectory` with `source` under `options`: [`Decomposer`] in one call.
///
/// ```
/// # use decomp_core::{decompose, Options, PrimitiveSource, Trajectory, Vec3};
/// # struct Line;
/// # impl PrimitiveSource for Line {
/// #     fn name(&self) -> &str { "line" }
/// #     fn precision(&self) -> f64 { 0.05 }
/// #     fn len(&self) -> usize { 1 }
/// #     fn primitive_name(&self, _: usize) -> &str { "straight" }
/// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
/// #         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
/// #     }
/// # }
/// let traj = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])?;
/// let result = decompose(&Line, &traj, &Options::default())?;
/// assert_eq!(result.segments.len(), 1);
/// # Ok::<(), decomp_core::Error>(())
/// ```
pub fn decompose<S: PrimitiveSource + ?Sized>(
    source: &S,
    trajectory: &Trajectory,
    options: &Options,
) -> Result<Decomposition> {
    Decomposer::new(source)?
        .options(*options)
        .decompose(trajectory)
}
