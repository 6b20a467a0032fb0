//! Reading a demonstration while it happens: [`Stream`], the decomposer that is fed samples as
//! they arrive and hands back each segment once it is final.
//!
//! The stream keeps a *window*: the samples from the last final decomposition point to the
//! newest. Each time the window has grown by an eighth (at least [`STREAM_STEP`] samples), it
//! is decomposed as a file would be, with the stream's brush and noise. The reading's last
//! segment is a movement still in progress, and so is every run of movements ending with it
//! whose samples together read as the *beginning* of one primitive of the set (the primitive
//! c(sigma s) on its own chord, sigma from 1/4 to 1): a decomposition point inside such a run
//! may only be where the window's end cuts a primitive. The segments before the movement in
//! progress are final. The last final point is then placed where the final segment before it,
//! read as a whole primitive, and the samples after it, read as a beginning, fit best together
//! (anywhere between the decomposition point before it and the window's end, found on a grid
//! of [`PLACEMENT_GRID`] points refined by halving), and the window starts there. Nothing final is read
//! again, so no later sample changes it. The moments of reading depend on the samples alone
//! (their count), never on how they were pushed, so a stream reads the same whatever its
//! chunks. docs/algorithm.md, Section 19, says why and what it costs against the offline
//! reading.

mod reading;
mod sample;

pub use sample::{FinalSegment, Sample, StreamSummary};

use crate::prefixes::Prefixes;
use crate::trajectory::coordinate_name;
use crate::{
    Anchors, Brush, Decomposer, Error, MAX_COORDINATE, MAX_DIM, Options, Orientations,
    PrimitiveSource, Result, Segment, Tables, Trajectory,
};

/// Samples at the start of a stream from which its noise is estimated when it is not given
/// ([`Trajectory::noise_sigma`] of them, strokes joined as a drawing's are): enough for the
/// estimator's medians, and a bound on what the estimate keeps.
pub const STREAM_NOISE_SAMPLES: usize = 4096;

/// The most samples a stream's window holds: a movement that runs this long without a
/// decomposition point is cut in two halves, the first final. This bounds a stream's memory.
pub const STREAM_WINDOW: usize = 8192;

/// Points of the first grid on which the last final decomposition point is placed between the
/// final segment before it and the movement in progress after it (then refined around the
/// best, halving the step).
pub const PLACEMENT_GRID: usize = 8;

/// The fewest new samples between two readings of the window (and the window's length at its
/// first reading, twice this).
pub const STREAM_STEP: usize = 8;

/// The samples not yet final: from the last final decomposition point to the newest.
#[derive(Debug, Default)]
struct Window {
    coords: Vec<f64>,
    times: Vec<f64>,
    orientations: Vec<[f64; 4]>,
}

/// A decomposer fed samples as they arrive (a logger, a tablet, a robot watching a person).
///
/// Push samples ([`Stream::push`], [`Stream::extend`]); each call returns the segments that have
/// become final, in order. [`Stream::end_stroke`] ends a stroke (a pen lift) and
/// [`Stream::finish`] the stream, each returning the rest. The set, options and stop tests are
/// those of a [`Decomposer`], except that
/// - the brush must be given, as a width ([`Brush::Width`]) or a drawing area
///   ([`Brush::DrawingArea`]): the extent of a stream is not known while it is read;
/// - the noise, when not given, is estimated from the first [`STREAM_NOISE_SAMPLES`] samples, as
///   they come (0 before [`crate::MIN_NOISE_SAMPLES`]);
/// - the primitives' ends are on the decomposition points' samples ([`Anchors::Samples`]):
///   a final segment cannot move its end when its successor is found, so least-squares anchors
///   are refused.
///
/// Memory is bounded by [`STREAM_WINDOW`] and [`STREAM_NOISE_SAMPLES`] samples, whatever the
/// stream's length.
///
/// ```
/// use decomp_core::{Brush, Options, PrimitiveSource, Sample, Stream, Vec3};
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
/// let options = Options::default().brush(Brush::DrawingArea(1.0));
/// let mut stream = Stream::new(&Line, options)?;
/// // An L: down 100 samples, then right 100, pushed one sample at a time.
/// let mut written = Vec::new();
/// for k in 0..=200 {
///     let p = if k <= 100 { [0.0, 1.0 - k as f64 / 100.0] } else { [(k - 100) as f64 / 100.0, 0.0] };
///     written.extend(stream.push(&Sample::at(&p))?);
/// }
/// // The downstroke was final before the input ended.
/// assert_eq!(written.len(), 1);
/// assert_eq!((written[0].segment.start, written[0].segment.end), (0, 100));
/// assert!(written[0].final_at < 200);
/// let (rest, summary) = stream.finish()?;
/// assert_eq!((rest.len(), summary.segments, summary.samples), (1, 2, 201));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct Stream<S> {
    /// The set (inside its beginnings: what a movement in progress is read as) and the tables
    /// of both.
    beginnings: Prefixes<S>,
    tables: StreamTables,
    options: Options,
    brush: f64,
    dim: Option<usize>,
    timed: Option<bool>,
    oriented: Option<bool>,
    window: Window,
    /// The stream index of the window's first sample.
    offset: usize,
    read: usize,
    next_reading: usize,
    stroke: usize,
    noise: NoiseEstimate,
    sse: f64,
    max_error: f64,
    segments: usize,
    movements: usize,
    last_noise: f64,
    /// The window's last reading after its final segments (stream indices).
    in_progress: Vec<Segment>,
}

/// The noise: given, or estimated from the stream's first samples.
#[derive(Debug)]
enum NoiseEstimate {
    Given(f64),
    Estimated {
        coords: Vec<f64>,
        /// The estimate and the number of samples it was made from.
        cached: Option<(usize, f64)>,
    },
}

/// The tables a stream uses: its set's and those of the set's beginnings. Streams of one set
/// share them ([`Stream::tables`], [`Stream::with_tables`]).
#[derive(Debug, Clone)]
pub struct StreamTables {
    set: Tables,
    beginnings: Tables,
}

impl<S: PrimitiveSource> Stream<S> {
    /// A stream of `set` (by value: `&set`, a `Box` or an `Arc` of one) read with `options`,
    /// which must give the brush (a width or a drawing area) and may not ask for least-squares
    /// anchors. Tabulates the set and the beginnings of its primitives (what a movement in
    /// progress is read as).
    pub fn new(set: S, options: Options) -> Result<Self> {
        Self::build(set, options, None)
    }

    /// [`Stream::new`] with the tables of another stream of the same set
    /// ([`Stream::tables`]); tables of another set are an error.
    pub fn with_tables(set: S, options: Options, tables: &StreamTables) -> Result<Self> {
        Self::build(set, options, Some(tables))
    }

    /// The tables, for [`Stream::with_tables`].
    pub fn tables(&self) -> StreamTables {
        self.tables.clone()
    }

    fn build(set: S, options: Options, tables: Option<&StreamTables>) -> Result<Self> {
        let mut options = options;
        let precision = options.precision.unwrap_or(set.precision());
        let brush = match options.brush {
            Brush::Width(w) if w.is_finite() && w > 0.0 => w,
            Brush::DrawingArea(side) if side.is_finite() && side > 0.0 => precision * side,
            Brush::Width(_) | Brush::DrawingArea(_) => {
                return Err(Error::InvalidOption {
                    name: "brush",
                    message: "the brush width and the drawing area must be finite and > 0".into(),
                });
            }
            _ => {
                return Err(Error::InvalidOption {
                    name: "brush",
                    message: "a stream needs the drawing area or the brush width: its extent is \
                              not known while it is read"
                        .into(),
                });
            }
        };
        if options.anchors == Some(Anchors::LeastSquares) {
            return Err(Error::InvalidOption {
                name: "anchors",
                message: "a stream places the primitives' ends on samples: a final segment \
                          cannot move its end when the next one is found"
                    .into(),
            });
        }
        options.brush = Brush::Width(brush);
        options.anchors = Some(Anchors::Samples);
        let noise = match options.noise {
            Some(sigma) if sigma.is_finite() && sigma >= 0.0 => NoiseEstimate::Given(sigma),
            Some(sigma) => {
                return Err(Error::InvalidOption {
                    name: "noise",
                    message: format!("must be finite and >= 0, got {sigma}"),
                });
            }
            None => NoiseEstimate::Estimated {
                coords: Vec::new(),
                cached: None,
            },
        };
        let set_tables = match tables {
            Some(t) => Decomposer::with_tables(&set, &t.set)?.tables(),
            None => Decomposer::new(&set)?.tables(),
        };
        let beginnings = Prefixes::new(set);
        let beginning_tables = match tables {
            Some(t) => Decomposer::with_tables(&beginnings, &t.beginnings)?.tables(),
            None => Decomposer::new(&beginnings)?.tables(),
        };
        Ok(Stream {
            beginnings,
            tables: StreamTables {
                set: set_tables,
                beginnings: beginning_tables,
            },
            options,
            brush,
            dim: None,
            timed: None,
            oriented: None,
            window: Window::default(),
            offset: 0,
            read: 0,
            next_reading: 2 * STREAM_STEP,
            stroke: 1,
            noise,
            sse: 0.0,
            max_error: 0.0,
            segments: 0,
            movements: 0,
            last_noise: 0.0,
            in_progress: Vec::new(),
        })
    }

    /// The primitive set the stream reads with.
    pub fn source(&self) -> &S {
        self.beginnings.set()
    }

    /// Samples read so far.
    pub fn samples(&self) -> usize {
        self.read
    }

    /// The brush width, input units.
    pub fn brush(&self) -> f64 {
        self.brush
    }

    /// How the samples not yet final read as of the window's last reading: the segments after
    /// the final ones (stream indices, like [`FinalSegment::segment`]'s), the last of them a
    /// movement in progress. Provisional: a later sample may change every one of them; empty
    /// after a stroke's end. Samples pushed since the last reading are in none of them.
    pub fn in_progress(&self) -> &[Segment] {
        &self.in_progress
    }

    /// How the samples not yet final read now, the newest included: the window decomposed as
    /// at a reading (with the last reading's noise), without changing the stream - nothing
    /// becomes final and the next reading is where it was, so the stream reads the same whether
    /// or not this is asked. Stream indices, like [`Stream::in_progress`]; empty when fewer than
    /// two samples are pending. Costs one decomposition of the window.
    pub fn read_ahead(&self) -> Result<Vec<Segment>> {
        if self.window_len() < 2 {
            return Ok(Vec::new());
        }
        let options = Options {
            noise: Some(self.last_noise),
            ..self.options
        };
        let r = self
            .decomposer()
            .decompose_with(&self.window_trajectory()?, &options)?;
        let offset = self.offset;
        Ok(r.segments
            .into_iter()
            .map(|mut s| {
                s.start += offset;
                s.end += offset;
                s
            })
            .collect())
    }

    /// Samples held, not yet final (at most [`STREAM_WINDOW`]).
    pub fn pending(&self) -> usize {
        self.window_len()
    }

    /// Adds one sample; returns the segments that became final with it (usually none).
    pub fn push(&mut self, sample: &Sample<'_>) -> Result<Vec<FinalSegment>> {
        self.accept(sample)?;
        if self.window_len() >= self.next_reading {
            self.read_window(false)
        } else {
            Ok(Vec::new())
        }
    }

    /// Adds every sample of `samples` (their times and orientations too); returns the segments
    /// that became final. The same as pushing them one by one.
    pub fn extend(&mut self, samples: &Trajectory) -> Result<Vec<FinalSegment>> {
        let mut out = Vec::new();
        let orientations = samples.orientations();
        for k in 0..samples.len() {
            let mut s = Sample::at(samples.sample(k));
            if samples.times().is_some() {
                s = s.timed(samples.time(k));
            }
            if let Some(o) = orientations {
                s = s.oriented(o.get(k));
            }
            out.extend(self.push(&s)?);
        }
        Ok(out)
    }

    /// Ends the current stroke (a pen lift): its remaining samples are read as a file's last
    /// part and every segment is final. A stroke of one sample is a dot. The next sample starts
    /// a new stroke.
    pub fn end_stroke(&mut self) -> Result<Vec<FinalSegment>> {
        let had = self.window_len() > 0;
        let out = self.read_window(true)?;
        if had {
            self.stroke += 1;
        }
        Ok(out)
    }

    /// Ends the stream: the remaining segments, and what it read.
    pub fn finish(mut self) -> Result<(Vec<FinalSegment>, StreamSummary)> {
        let open = self.window_len() > 0;
        let out = self.read_window(true)?;
        // Strokes ended, and the one still open.
        let strokes = self.stroke - 1 + usize::from(open);
        let summary = StreamSummary {
            samples: self.read,
            segments: self.segments,
            movements: self.movements,
            strokes,
            max_error: self.max_error,
            rmse: if self.read == 0 {
                0.0
            } else {
                (self.sse / self.read as f64).sqrt()
            },
            brush: self.brush,
            noise: self.last_noise,
        };
        Ok((out, summary))
    }

    fn window_len(&self) -> usize {
        self.window.coords.len() / self.dim.unwrap_or(2)
    }

    /// Checks `sample` against the stream's first and appends it to the window.
    fn accept(&mut self, sample: &Sample<'_>) -> Result<()> {
        let index = self.read;
        let d = sample.coords.len();
        let dim = *self.dim.get_or_insert(d);
        if !(2..=MAX_DIM).contains(&d) {
            self.dim = self.dim.filter(|_| index > 0);
            return Err(Error::Dimension(d));
        }
        if d != dim {
            return Err(Error::RaggedSample {
                index,
                expected: dim,
                found: d,
            });
        }
        let set = self.beginnings.set();
        if set.dim() > dim {
            return Err(Error::DimensionMismatch {
                set: set.name().to_string(),
                set_dim: set.dim(),
                trajectory_dim: dim,
            });
        }
        for (c, &v) in sample.coords.iter().enumerate() {
            if !v.is_finite() {
                return Err(Error::NonFinite {
                    index,
                    what: coordinate_name(dim, c),
                });
            }
            if v.abs() > MAX_COORDINATE {
                return Err(Error::OutOfRange {
                    index,
                    what: coordinate_name(dim, c),
                    value: v,
                });
            }
        }
        let timed = *self.timed.get_or_insert(sample.time.is_some());
        if timed != sample.time.is_some() {
            return Err(Error::InvalidOption {
                name: "time",
                message: format!(
                    "sample {index} {} a time stamp and the first {}",
                    if timed { "lacks" } else { "has" },
                    if timed { "has one" } else { "has none" }
                ),
            });
        }
        if let Some(t) = sample.time {
            if !t.is_finite() {
                return Err(Error::NonFinite { index, what: "t" });
            }
            if let Some(&previous) = self.window.times.last()
                && t <= previous
            {
                return Err(Error::TimeNotIncreasing {
                    index,
                    previous,
                    value: t,
                });
            }
        }
        let oriented = *self.oriented.get_or_insert(sample.orientation.is_some());
        if oriented != sample.orientation.is_some() {
            return Err(Error::Orientation {
                index,
                message: if oriented {
                    "missing where the first sample had one".into()
                } else {
                    "given where the first sample had none".into()
                },
            });
        }
        if let Some(q) = sample.orientation {
            Orientations::new(&[q]).map_err(|e| match e {
                Error::Orientation { message, .. } => Error::Orientation { index, message },
                other => other,
            })?;
        }
        self.window.coords.extend_from_slice(sample.coords);
        if let Some(t) = sample.time {
            self.window.times.push(t);
        }
        if let Some(q) = sample.orientation {
            self.window.orientations.push(q);
        }
        if let NoiseEstimate::Estimated { coords, .. } = &mut self.noise
            && coords.len() < STREAM_NOISE_SAMPLES * dim
        {
            coords.extend_from_slice(sample.coords);
        }
        self.read += 1;
        Ok(())
    }

    /// The noise sigma for the next reading.
    fn noise_sigma(&mut self) -> Result<f64> {
        let dim = self.dim.unwrap_or(2);
        match &mut self.noise {
            NoiseEstimate::Given(sigma) => Ok(*sigma),
            NoiseEstimate::Estimated { coords, cached } => {
                let n = coords.len() / dim;
                // Estimated again each time the samples behind it have grown by an eighth.
                if let Some((m, sigma)) = *cached
                    && (n < m + m.div_ceil(8) || m >= STREAM_NOISE_SAMPLES)
                    && m >= crate::MIN_NOISE_SAMPLES
                {
                    return Ok(sigma);
                }
                let sigma = if n < crate::MIN_NOISE_SAMPLES {
                    0.0
                } else {
                    Trajectory::from_flat(dim, coords.clone())?.noise_sigma()
                };
                *cached = Some((n, sigma));
                Ok(sigma)
            }
        }
    }

    /// The window as a trajectory.
    fn window_trajectory(&self) -> Result<Trajectory> {
        let dim = self.dim.unwrap_or(2);
        let mut t = Trajectory::from_flat(dim, self.window.coords.clone())?;
        if self.timed == Some(true) {
            t = t.with_times(self.window.times.clone())?;
        }
        if !self.window.orientations.is_empty() {
            t = t.with_orientations(Orientations::new(&self.window.orientations)?)?;
        }
        Ok(t)
    }
}
