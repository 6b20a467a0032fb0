//! Learning a primitive repertoire from a corpus of demonstrations: [`learn_repertoire`].

use decomp_core::{Anchors, Decomposer, Pairing, PrimitiveSource, Trajectory};
use primitives_dmp::{DmpConfig, DmpSet, Learner, Method};
use rayon::prelude::*;

use crate::cluster::{Fold, Shape, distance2, kmeans};
use crate::shape::{points, segment_shape, span_shape, straight};
use crate::spec::{Points, SampledEntry, SetSpec, Source};
use crate::{Error, Result, SampledSet};

/// How a repertoire is learned ([`learn_repertoire`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RepertoireOptions {
    /// The set's name.
    pub name: String,
    /// Number of primitives K, the straight line included when `straight`.
    pub size: usize,
    /// The set's precision (its brush): the corpus is read at this precision while refining.
    pub precision: f64,
    /// Seed of the clustering; the same seed gives the same set whatever the number of threads.
    pub seed: u64,
    /// Whether the straight line is one of the K primitives (fixed, never re-estimated).
    pub straight: bool,
    /// Refinement rounds at most (each decomposes the corpus once).
    pub rounds: usize,
    /// How segments are resampled into shapes: at uniform normalised time
    /// ([`Pairing::Time`]) or normalised arc length ([`Pairing::ArcLength`]); each gives
    /// one candidate set per first reading (default [`SHAPE_PAIRINGS`]). `Best` is refused: the
    /// solver chooses it per segment, a shape needs one.
    pub pairings: Vec<Pairing>,
    /// k-means++ restarts; the clustering with the least within-cluster error is kept.
    pub restarts: usize,
    /// Write the primitives as DMPs with this configuration instead of sampled curves.
    pub dmp: Option<DmpConfig>,
    /// Precisions of the first readings, as multiples of `precision` (default
    /// [`FIRST_READINGS`]); each gives one candidate set.
    pub first_readings: Vec<f64>,
    /// Whether the set allows mirror images (2D only): a segment and its reflection about the
    /// chord are then one shape, folded together in the clustering, and every primitive reads
    /// both.
    pub mirror: bool,
}

impl Default for RepertoireOptions {
    fn default() -> Self {
        RepertoireOptions {
            name: "learned".into(),
            size: 15,
            precision: 0.05,
            seed: 1,
            straight: true,
            rounds: 16,
            restarts: 4,
            pairings: SHAPE_PAIRINGS.to_vec(),
            dmp: None,
            first_readings: FIRST_READINGS.to_vec(),
            mirror: false,
        }
    }
}

/// One refinement round: the corpus read with the set of that round.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Round {
    /// Which first reading the set came from: an index into
    /// [`RepertoireOptions::first_readings`].
    pub reading: usize,
    /// How its shapes were resampled (one of [`RepertoireOptions::pairings`]).
    pub pairing: Pairing,
    /// 0 for the set from clustering, then 1, 2, ...
    pub round: usize,
    /// Segments of the whole corpus.
    pub segments: usize,
}

/// A learned repertoire: its description (sampled or DMP) and the rounds that made it.
#[derive(Debug, Clone)]
pub struct Repertoire {
    /// The set, ready to write ([`SetSpec::to_ron`]).
    pub spec: SetSpec,
    /// The set as sampled curves (also when `spec` is written as DMPs).
    pub set: SampledSet,
    /// Segments of the first reading the kept set's clusters came from.
    pub fine_segments: usize,
    /// How the kept set's shapes were resampled.
    pub pairing: Pairing,
    /// Each round's segment count, for the first reading kept; the set is that of the round with
    /// the fewest.
    pub rounds: Vec<Round>,
}

/// Learns a repertoire of `options.size` primitives from `corpus`:
///
/// 1. read every demonstration with the paper's 51-set (refined strategy, anchors on the samples)
///    at each precision of `first_readings` ([`FIRST_READINGS`]: half to twice the target's);
///    each reading and each of `pairings` gives one candidate set through steps 2-4, and the
///    candidate that reads the corpus with the fewest segments is kept;
/// 2. map every segment to its chord frame (the similarity of its end samples, so the shape
///    distance below is invariant to it) and resample it at [`SHAPE_POINTS`](crate::SHAPE_POINTS) uniform values of
///    the pairing's parameter: normalised time, or normalised arc length (the pairing the
///    solver's `Best` alignment keeps on most handwriting), linear between samples;
/// 3. cluster the shapes by k-means++ (mean squared distance between corresponding points;
///    `restarts` seeded restarts, the least within-cluster error kept) into K primitives, or
///    K - 1 and the straight line; with `mirror`, a shape and its reflection about the chord
///    count as one (the distance is the smaller of the two), so a cluster gathers both;
/// 4. refine: read the corpus with the set (refined strategy at the target precision) and move
///    each primitive to the mean of the segments it was fitted to (in its own chord frame, mirror
///    images unfolded), for `rounds` rounds or until the primitives stop moving; the last round
///    of fewest segments is kept (the count does not fall steadily: a round that reads worse is
///    often followed by one that reads better);
/// 5. join (for the kept candidate): pairs of primitives that often follow each other are tried
///    as one longer primitive in place of the least used one, kept when the refined set then
///    reads the corpus with fewer segments.
///
/// `progress` is told of every round. Deterministic for a seed: demonstrations are read in
/// parallel but collected in order, and the clustering is sequential.
///
/// ```
/// use decomp_core::{Pairing, PrimitiveSource};
/// use decomp_eval::{SyntheticSpec, synthetic_case};
/// use primitives_learned::{RepertoireOptions, learn_repertoire};
///
/// // Ten demonstrations drawn from the paper's 7-set, learned as four primitives.
/// let truth = primitives_minjerk::builtin("minjerk-7")?;
/// let corpus: Vec<_> = (0..10)
///     .map(|i| synthetic_case(&truth, &SyntheticSpec::default(), 1, i).map(|c| c.trajectory))
///     .collect::<Result<_, _>>()?;
/// let options = RepertoireOptions {
///     size: 4,
///     first_readings: vec![1.0],
///     pairings: vec![Pairing::ArcLength],
///     rounds: 2,
///     ..RepertoireOptions::default()
/// };
/// let learned = learn_repertoire(&corpus, &options, &|round| println!("{round:?}"))?;
/// assert_eq!(learned.set.len(), 4);
/// assert_eq!(learned.pairing, Pairing::ArcLength);
/// assert!(learned.spec.to_ron().contains("Sampled"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn learn_repertoire(
    corpus: &[Trajectory],
    options: &RepertoireOptions,
    progress: &(dyn Fn(Round) + Sync),
) -> Result<Repertoire> {
    let invalid = |message: String| Error::InvalidSet {
        set: options.name.clone(),
        message,
    };
    if corpus.is_empty() {
        return Err(invalid("the corpus is empty".into()));
    }
    if options.size == 0 || options.size == 1 && options.straight {
        return Err(invalid(format!(
            "the set needs at least {} primitive{}, got --size {}",
            1 + usize::from(options.straight),
            if options.straight {
                "s (the straight line and one more)"
            } else {
                ""
            },
            options.size
        )));
    }
    if !(options.precision.is_finite() && options.precision > 0.0) {
        return Err(invalid(format!(
            "precision must be finite and > 0, got {}",
            options.precision
        )));
    }
    if options.first_readings.is_empty()
        || options
            .first_readings
            .iter()
            .any(|f| !(f.is_finite() && *f > 0.0))
    {
        return Err(invalid(format!(
            "first readings must be finite multiples > 0 of the precision, got {:?}",
            options.first_readings
        )));
    }
    if options.pairings.is_empty() {
        return Err(invalid(
            "shapes are resampled by `time`, `arclength` or both; no pairing was given".into(),
        ));
    }
    let dim = corpus[0].dim();
    if let Some(t) = corpus.iter().position(|t| t.dim() != dim) {
        return Err(invalid(format!(
            "demonstration {t} is {}D, the first is {dim}D",
            corpus[t].dim()
        )));
    }
    // A joint-space corpus (D >= 4) learns 3D primitives: the shapes of its segments' folds,
    // the space its segments are read in (docs/algorithm.md, Section 1).
    let trajectory_dim = dim;
    let dim = dim.min(3);
    if options.mirror && dim != 2 {
        return Err(invalid(format!(
            "mirror images apply to 2D sets; this corpus is {trajectory_dim}D, where the roll about the chord already turns a planar primitive over"
        )));
    }
    let first_set = primitives_minjerk::builtin("minjerk-51")?;
    let clusters = options.size - usize::from(options.straight);
    // One candidate per first reading; the one that reads the corpus with fewest segments wins.
    let mut best: Option<Candidate> = None;
    for (scale_index, &scale) in options.first_readings.iter().enumerate() {
        let first = Decomposer::new(&first_set)?
            .precision(options.precision * scale)
            .anchors(Anchors::Samples);
        let reading = read(&first, corpus)?;
        for &pairing in &options.pairings {
            let shapes: Vec<Shape> = reading
                .iter()
                .flat_map(|(t, r)| {
                    r.segments
                        .iter()
                        .filter_map(|s| segment_shape(&corpus[*t], s, pairing))
                })
                .collect();
            if shapes.len() < clusters {
                if best.is_some() {
                    continue;
                }
                return Err(invalid(format!(
                    "the corpus reads as {} segments, fewer than the {clusters} primitives to learn from them",
                    shapes.len()
                )));
            }
            let fold = Fold::new(options.mirror, dim);
            let mut centres = kmeans(&shapes, clusters, options.seed, options.restarts, fold);
            if options.straight {
                centres.insert(0, straight(dim));
            }
            let origin = Origin {
                reading: scale_index,
                pairing,
                first_segments: shapes.len(),
            };
            let candidate = refine(corpus, options, dim, centres, origin, progress)?;
            if best
                .as_ref()
                .is_none_or(|b| candidate.segments < b.segments)
            {
                best = Some(candidate);
            }
        }
    }
    let Some(best) = best else {
        return Err(invalid("no first reading gave enough segments".into()));
    };
    let Candidate {
        centres,
        rounds,
        origin,
        ..
    } = join_pairs(corpus, options, dim, best, progress)?;
    let set = sampled(options, dim, &centres)?;
    let mirror = options.mirror.then_some(true);
    let spec = match &options.dmp {
        None => SetSpec {
            name: Some(options.name.clone()),
            precision: Some(options.precision),
            mirror,
            source: Source::Sampled {
                normalized: true,
                primitives: (0..set.len())
                    .map(|i| SampledEntry {
                        name: set.primitive_name(i).to_string(),
                        points: Some(Points {
                            dim,
                            points: points(&centres[i], dim),
                        }),
                        file: None,
                    })
                    .collect(),
            },
        },
        Some(config) => {
            let learner = Learner::new(*config, Method::Positions)?;
            let dmps = DmpSet::imitate(&set, &learner)?.with_name(options.name.clone());
            let written = dmps.to_spec();
            let primitives_dmp::DmpSetSource::Dmp(source) = written.source;
            SetSpec {
                name: written.name,
                precision: written.precision,
                mirror,
                source: Source::Dmp(source),
            }
        }
    };
    Ok(Repertoire {
        spec,
        set,
        fine_segments: origin.first_segments,
        pairing: origin.pairing,
        rounds,
    })
}

/// Precisions of the first readings, as multiples of the target precision (Section 14 of
/// `docs/algorithm.md`: readings coarser than the target give longer, more telling segments).
pub const FIRST_READINGS: [f64; 4] = [0.5, 1.0, 1.5, 2.0];

/// How segments are resampled into shapes, each giving its candidate sets: by normalised time
/// (the paper's pairing, robust to noise) and by normalised arc length (the pairing the solver
/// keeps on clean handwriting); Section 14 of `docs/algorithm.md`.
pub const SHAPE_PAIRINGS: [Pairing; 2] = [Pairing::Time, Pairing::ArcLength];

/// Where a candidate's clusters came from.
#[derive(Debug, Clone, Copy)]
struct Origin {
    /// Index of its first reading.
    reading: usize,
    /// How its shapes are resampled.
    pairing: Pairing,
    /// Segments of that first reading.
    first_segments: usize,
}

/// A set learned from one first reading and one pairing.
struct Candidate {
    centres: Vec<Shape>,
    segments: usize,
    rounds: Vec<Round>,
    origin: Origin,
}

/// Refinement from `centres`: read the corpus with the set, move each primitive to the mean of
/// the segments it was fitted to, for `options.rounds` rounds or until nothing moves; the set of
/// the last round with the fewest segments.
fn refine(
    corpus: &[Trajectory],
    options: &RepertoireOptions,
    dim: usize,
    mut centres: Vec<Shape>,
    origin: Origin,
    progress: &(dyn Fn(Round) + Sync),
) -> Result<Candidate> {
    let mut best: Option<(usize, Vec<Shape>)> = None;
    let mut rounds = vec![];
    for round in 0..=options.rounds {
        let results = read_with(corpus, options, dim, &centres)?;
        let segments: usize = results.iter().map(|(_, r)| r.fitted_segments()).sum();
        let step = Round {
            reading: origin.reading,
            pairing: origin.pairing,
            round,
            segments,
        };
        progress(step);
        rounds.push(step);
        // As few segments as the best round: keep this one, whose primitives sit closer to the
        // segments they read. More: go on all the same (Section 14 of docs/algorithm.md: the
        // count wanders before it settles).
        if best.as_ref().is_none_or(|(n, _)| segments <= *n) {
            best = Some((segments, centres.clone()));
        }
        let mut sums = vec![vec![0.0; centres[0].len()]; centres.len()];
        let mut counts = vec![0usize; centres.len()];
        for (t, r) in &results {
            for s in &r.segments {
                let Some(primitive) = s.primitive() else {
                    continue;
                };
                if let Some(v) = segment_shape(&corpus[*t], s, origin.pairing) {
                    sums[primitive]
                        .iter_mut()
                        .zip(&v)
                        .for_each(|(a, b)| *a += b);
                    counts[primitive] += 1;
                }
            }
        }
        let mut moved: f64 = 0.0;
        for (i, c) in centres.iter_mut().enumerate() {
            if counts[i] > 0 && !(options.straight && i == 0) {
                let mean: Shape = sums[i].iter().map(|v| v / counts[i] as f64).collect();
                moved = moved.max(distance2(&mean, c));
                *c = mean;
            }
        }
        if moved < 1e-12 {
            break;
        }
    }
    let (segments, centres) = best.unwrap_or((usize::MAX, centres));
    Ok(Candidate {
        centres,
        segments,
        rounds,
        origin,
    })
}

/// Where a run of segments lies: trajectory, first sample, last sample.
type Span = (usize, usize, usize);

/// Pairs of neighbouring primitives tried as one per step.
const JOIN_TRIALS: usize = 3;

/// Joins primitives that often follow each other into one longer primitive - the paper's
/// Section IV: "sequences of primitives could lead to the learning of a new longer primitive" -
/// like byte-pair encoding on the corpus's readings: the most frequent neighbouring pairs (up to
/// [`JOIN_TRIALS`]) are tried in turn, the pair's joined segments (mapped by their own chord)
/// averaged into a primitive that replaces the least used one, and the set refined; a trial is
/// kept when the corpus then reads with fewer segments. At most `size` joins.
fn join_pairs(
    corpus: &[Trajectory],
    options: &RepertoireOptions,
    dim: usize,
    mut best: Candidate,
    progress: &(dyn Fn(Round) + Sync),
) -> Result<Candidate> {
    let fixed = usize::from(options.straight);
    if best.centres.len() <= fixed + 1 {
        return Ok(best);
    }
    for _ in 0..options.size {
        let results = read_with(corpus, options, dim, &best.centres)?;
        let mut usage = vec![0usize; best.centres.len()];
        let mut pairs: std::collections::BTreeMap<(usize, usize), Vec<Span>> = Default::default();
        for (t, r) in &results {
            for p in r.segments.iter().filter_map(|s| s.primitive()) {
                usage[p] += 1;
            }
            for w in r.segments.windows(2) {
                if let (Some(a), Some(b), true) = (
                    w[0].primitive(),
                    w[1].primitive(),
                    w[0].frame().is_some() && w[1].frame().is_some(),
                ) {
                    let key = (a, b);
                    pairs
                        .entry(key)
                        .or_default()
                        .push((*t, w[0].start, w[1].end));
                }
            }
        }
        let mut ranked: Vec<_> = pairs.into_iter().collect();
        // Most frequent first; the key breaks ties, so the order is the same on every run.
        ranked.sort_by(|a, b| b.1.len().cmp(&a.1.len()).then(a.0.cmp(&b.0)));
        let victim = (fixed..usage.len())
            .min_by_key(|&i| (usage[i], std::cmp::Reverse(i)))
            .unwrap_or(fixed);
        let mut joined = false;
        for (_, occurrences) in ranked.iter().take(JOIN_TRIALS) {
            let shapes: Vec<Shape> = occurrences
                .iter()
                .filter_map(|&(t, a, b)| span_shape(&corpus[t], a, b, best.origin.pairing))
                .collect();
            let Some(mean) = Fold::new(options.mirror, dim).mean(&shapes) else {
                continue;
            };
            let mut trial = best.centres.clone();
            trial[victim] = mean;
            let candidate = refine(corpus, options, dim, trial, best.origin, progress)?;
            if candidate.segments < best.segments {
                let mut rounds = std::mem::take(&mut best.rounds);
                rounds.extend(candidate.rounds.iter().copied());
                best = Candidate {
                    rounds,
                    ..candidate
                };
                joined = true;
                break;
            }
        }
        if !joined {
            break;
        }
    }
    Ok(best)
}

/// The corpus read with the set whose primitives are `centres` (refined strategy, the target
/// precision, anchors on the samples).
fn read_with(
    corpus: &[Trajectory],
    options: &RepertoireOptions,
    dim: usize,
    centres: &[Shape],
) -> Result<Vec<(usize, decomp_core::Decomposition)>> {
    let set = sampled(options, dim, centres)?;
    let reader = Decomposer::new(&set)?
        .precision(options.precision)
        .anchors(Anchors::Samples);
    read(&reader, corpus)
}

/// Every demonstration read by `decomposer`, in parallel, collected in order.
fn read<S: PrimitiveSource + Sync + ?Sized>(
    decomposer: &Decomposer<'_, S>,
    corpus: &[Trajectory],
) -> Result<Vec<(usize, decomp_core::Decomposition)>> {
    corpus
        .par_iter()
        .with_max_len(1) // one item per piece of work, so that no worker idles at the end
        .enumerate()
        .map(|(t, traj)| {
            decomposer
                .decompose(traj)
                .map(|r| (t, r))
                .map_err(Error::from)
        })
        .collect()
}

fn sampled(options: &RepertoireOptions, dim: usize, centres: &[Shape]) -> Result<SampledSet> {
    let straight = options.straight;
    let named = centres
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let n = if straight && i == 0 {
                "straight".to_string()
            } else {
                format!("p{:02}", i + usize::from(!straight))
            };
            (n, points(c, dim))
        })
        .collect();
    Ok(
        SampledSet::new(&options.name, options.precision, dim, named, true)?
            .with_mirror(options.mirror),
    )
}
