//! Judging recognition (`decomp eval --classify`): every classifier of issue 16 on the same
//! labelled data in one run - the baselines on the raw samples and the classifiers that read
//! only the decomposition's symbols - by leave-one-out or on a held-out part, optionally with
//! noise added to the demonstrations being classified.

use std::time::Instant;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use decomp_core::{Decomposer, Options, PrimitiveSource, Strategy, Trajectory};

use decomp_recognition::{
    Curve, DTW_BAND, MODEL_VERSION, Model, Reference, SegmentSequence, descriptor, drawn, dtw,
    segment_edit_distance,
};

use crate::{Dataset, Error, Result, with_noise};

/// A classifier `recognition` judges; all are 1-nearest-neighbour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
#[non_exhaustive]
pub enum Method {
    /// Baseline: Euclidean distance between the raw samples' descriptors.
    RawEuclidean,
    /// Baseline: [`dtw`] between the raw samples' descriptors.
    RawDtw,
    /// Baseline of early recognition: [`dtw`] between the descriptors of the raw samples of the
    /// query's first fraction and of each reference's same fraction (told how much of each
    /// reference to compare).
    RawDtwToldFraction,
    /// [`Model`]'s classifier: [`dtw`] between the descriptors of the curves the symbols draw.
    SymbolsDtw,
    /// [`segment_edit_distance`] between the sequences of segments.
    SymbolsEdit,
    /// Early recognition ([`Model::nearest_partial`]): the curve the symbols of the query's
    /// first fraction draw against the beginnings of the references, with the model's clock.
    SymbolsBeginnings,
}

impl Method {
    /// How reports name it.
    pub fn describe(self) -> &'static str {
        match self {
            Method::RawEuclidean => "raw samples, Euclidean",
            Method::RawDtw => "raw samples, DTW",
            Method::SymbolsDtw => "symbols, drawn curve DTW",
            Method::SymbolsEdit => "symbols, segment edit distance",
            Method::RawDtwToldFraction => "raw samples, DTW against the same fraction",
            Method::SymbolsBeginnings => "symbols, beginnings of the references",
        }
    }
}

/// Noise added to the demonstrations being classified (never to the references): the
/// synthetic series' model ([`with_noise`]), item k of the query part drawn from stream k.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Noise {
    /// +-amplitude x the bounding box's longest side per coordinate (0.01 = +-1 %).
    pub amplitude: f64,
    /// The noise seed.
    pub seed: u64,
}

/// The accuracy of one classifier on one dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RecognitionRow {
    /// The dataset (the query part's name when split).
    pub dataset: String,
    /// The classifier.
    pub method: Method,
    /// The primitive set, for the classifiers that read a decomposition.
    pub set: Option<String>,
    /// The strategy, likewise.
    pub strategy: Option<String>,
    /// `leave-one-out`, or `held out` (references and queries from the two parts of a split).
    pub protocol: String,
    /// Labelled references.
    pub references: usize,
    /// Demonstrations classified.
    pub queries: usize,
    /// Demonstrations whose decomposition failed (a failed query counts as wrong, a failed
    /// reference is left out).
    pub failures: usize,
    /// Queries of a class that has no reference (a split can leave a class out): no
    /// nearest-neighbour classifier can get them right.
    pub without_reference: usize,
    /// For early recognition, the first fraction of each query's samples classified; None: the
    /// whole demonstration.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fraction: Option<f64>,
    /// Share classified right.
    pub accuracy: f64,
    /// The 95 % Wilson score interval of `accuracy` ([`wilson`]).
    #[serde(default)]
    pub accuracy_interval: (f64, f64),
    /// The noise added to the queries for `accuracy_noisy`.
    pub noise: Option<f64>,
    /// Share classified right with the noise added.
    pub accuracy_noisy: Option<f64>,
    /// The mistakes on the clean queries: (true class, class given, how many times), most
    /// frequent first, then by name; a failed decomposition is given the class `(failed)`.
    #[serde(default)]
    pub confusions: Vec<(String, String, usize)>,
    /// Mean time of the nearest-reference search per query, milliseconds, after the
    /// decomposition and the descriptor (one thread per query).
    pub ms_per_query: f64,
}

/// All rows of one recognition run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Recognition {
    /// Baselines first, then one row per set, strategy and symbolic classifier.
    pub rows: Vec<RecognitionRow>,
}

/// What one classifier needs of one demonstration.
#[derive(Debug, Clone)]
enum Reading {
    Curve(Curve),
    Sequence(SegmentSequence),
    Failed,
}

fn labels(data: &Dataset) -> Result<Vec<String>> {
    data.items
        .iter()
        .map(|i| {
            i.label
                .clone()
                .filter(|l| !l.trim().is_empty())
                .ok_or_else(|| {
                    Error::Recognition(format!(
                        "{}: {} has no label (recognition needs labelled data)",
                        data.name, i.name
                    ))
                })
        })
        .collect()
}

/// The labels of the references and of the queries (the references themselves when
/// `leave_one_out`); an error when there are too few references to classify with.
pub(crate) fn both_labels(
    references: &Dataset,
    queries: &Dataset,
    leave_one_out: bool,
) -> Result<(Vec<String>, Vec<String>)> {
    let reference_labels = labels(references)?;
    if reference_labels.is_empty() || (leave_one_out && reference_labels.len() < 2) {
        return Err(Error::Recognition(format!(
            "{}: too few labelled demonstrations to classify ({})",
            references.name,
            reference_labels.len()
        )));
    }
    let truth = labels(queries)?;
    Ok((reference_labels, truth))
}

/// 1-NN predictions of `queries` among `references` under `distance` (ties to the earlier
/// reference; reference `k` skipped for query `k` when `leave_one_out`), and the mean search
/// time in milliseconds.
fn predict(
    queries: &[Reading],
    references: &[Reading],
    labels: &[String],
    leave_one_out: bool,
    distance: &(dyn Fn(&Reading, &Reading) -> Option<f64> + Sync),
) -> (Vec<Option<String>>, f64) {
    let found: Vec<(Option<String>, f64)> = queries
        .par_iter()
        .with_max_len(1) // one item per piece of work, so that no worker idles at the end
        .enumerate()
        .map(|(i, q)| {
            let t0 = Instant::now();
            let mut best: Option<(f64, usize)> = None;
            for (j, r) in references.iter().enumerate() {
                if leave_one_out && i == j {
                    continue;
                }
                if let Some(d) = distance(q, r)
                    && best.is_none_or(|(b, _)| d < b)
                {
                    best = Some((d, j));
                }
            }
            let ms = t0.elapsed().as_secs_f64() * 1e3;
            (best.map(|(_, j)| labels[j].clone()), ms)
        })
        .collect();
    let ms = found.iter().map(|f| f.1).sum::<f64>() / found.len().max(1) as f64;
    (found.into_iter().map(|f| f.0).collect(), ms)
}

pub(crate) fn share_right(predicted: &[Option<String>], truth: &[String]) -> f64 {
    let right = predicted
        .iter()
        .zip(truth)
        .filter(|(p, t)| p.as_deref() == Some(t.as_str()))
        .count();
    right as f64 / truth.len().max(1) as f64
}

/// The 95 % Wilson score interval of a share of `right` out of `n` (z = 1.96): the range of
/// true accuracies that the observed one does not reject, which stays inside [0, 1] and is
/// sensible near 100 % where the normal approximation is not; (0, 1) when n = 0.
///
/// ```
/// let (lo, hi) = decomp_eval::wilson(194, 200);
/// assert!(lo > 0.93 && lo < 0.94 && hi > 0.98 && hi < 0.99);
/// assert_eq!(decomp_eval::wilson(0, 0), (0.0, 1.0));
/// ```
pub fn wilson(right: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let (z, n) = (1.959_963_984_540_054, n as f64);
    let p = right as f64 / n;
    let denominator = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denominator;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denominator;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// The mistakes of `predicted` against `truth`: (true class, class given, count) for every pair
/// that differs, most frequent first, then by name; `None` (no prediction) counts as
/// `(failed)`.
///
/// ```
/// let truth = ["a", "a", "b", "b"].map(String::from);
/// let given = [Some("a"), Some("b"), Some("a"), None].map(|g| g.map(String::from));
/// let c = decomp_eval::confusions(&given, &truth);
/// assert_eq!(c[0], ("a".into(), "b".into(), 1));
/// assert_eq!(c.len(), 3);
/// ```
pub fn confusions(predicted: &[Option<String>], truth: &[String]) -> Vec<(String, String, usize)> {
    let mut count: std::collections::BTreeMap<(&str, &str), usize> = Default::default();
    for (p, t) in predicted.iter().zip(truth) {
        let given = p.as_deref().unwrap_or("(failed)");
        if given != t {
            *count.entry((t.as_str(), given)).or_default() += 1;
        }
    }
    let mut out: Vec<(String, String, usize)> = count
        .into_iter()
        .map(|((t, g), n)| (t.to_string(), g.to_string(), n))
        .collect();
    out.sort_by(|a, b| b.2.cmp(&a.2).then_with(|| (&a.0, &a.1).cmp(&(&b.0, &b.1))));
    out
}

fn euclid(a: &Reading, b: &Reading) -> Option<f64> {
    match (a, b) {
        (Reading::Curve(a), Reading::Curve(b)) => Some(a.squared_distance(b)),
        _ => None,
    }
}

fn warped(a: &Reading, b: &Reading) -> Option<f64> {
    match (a, b) {
        (Reading::Curve(a), Reading::Curve(b)) => Some(dtw(a, b, DTW_BAND)),
        _ => None,
    }
}

fn edited(a: &Reading, b: &Reading) -> Option<f64> {
    match (a, b) {
        (Reading::Sequence(a), Reading::Sequence(b)) => Some(segment_edit_distance(a, b)),
        _ => None,
    }
}

/// The query demonstrations, clean and (with `noise`) noisy.
fn query_trajectories(queries: &Dataset, noise: Option<Noise>) -> Result<Vec<Trajectory>> {
    match noise {
        None => Ok(Vec::new()),
        Some(n) => queries
            .items
            .iter()
            .enumerate()
            .map(|(k, i)| with_noise(&i.trajectory, n.amplitude, n.seed, k as u64))
            .collect(),
    }
}

/// Judges every classifier on labelled data: with `queries` = None, leave-one-out over
/// `references` (each demonstration classified among all the others); otherwise each of
/// `queries` classified among `references`. The baselines ([`Method::RawEuclidean`],
/// [`Method::RawDtw`]) read the raw samples; for every set and strategy the symbolic
/// classifiers ([`Method::SymbolsDtw`], [`Method::SymbolsEdit`]) read only the decompositions
/// (other options from `base`). With `noise`, each accuracy is measured again with noise added
/// to the queries. Work runs on rayon's pool; accuracies do not depend on the thread count.
///
/// ```
/// use decomp_core::{Options, Strategy, Trajectory};
/// use decomp_eval::{Dataset, Item, Method, recognition};
/// let stroke = |points: &[[f64; 2]], label: &str| Item {
///     name: label.into(),
///     trajectory: Trajectory::from_xy(points).unwrap(),
///     truth: None,
///     clean: None,
///     label: Some(label.into()),
/// };
/// let data = Dataset {
///     name: "strokes".into(),
///     items: vec![
///         stroke(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]], "-"),
///         stroke(&[[0.0, 0.1], [1.0, 0.1], [2.1, 0.1]], "-"),
///         stroke(&[[0.0, 0.0], [0.0, 1.0], [0.0, 2.0]], "|"),
///         stroke(&[[0.2, 0.0], [0.2, 1.0], [0.2, 2.2]], "|"),
///     ],
///     unreadable: vec![],
///     skipped: vec![],
///     notes: vec![],
/// };
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let r = recognition(&data, None, &[&set], &[Strategy::Refined], &Options::default(), None)?;
/// assert!(r.rows.iter().all(|row| row.accuracy == 1.0));
/// assert_eq!(r.rows[2].method, Method::SymbolsDtw);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn recognition<S: PrimitiveSource + Sync + ?Sized>(
    references: &Dataset,
    queries: Option<&Dataset>,
    sets: &[&S],
    strategies: &[Strategy],
    base: &Options,
    noise: Option<Noise>,
) -> Result<Recognition> {
    let leave_one_out = queries.is_none();
    let queries = queries.unwrap_or(references);
    let (reference_labels, truth) = both_labels(references, queries, leave_one_out)?;
    let noisy = query_trajectories(queries, noise)?;
    let protocol = if leave_one_out {
        "leave-one-out"
    } else {
        "held out"
    };
    let without_reference = truth
        .iter()
        .filter(|t| !reference_labels.contains(t))
        .count();
    let row = |method: Method, set: Option<&str>, strategy: Option<Strategy>| RecognitionRow {
        dataset: queries.name.clone(),
        method,
        set: set.map(str::to_string),
        strategy: strategy.map(|s| s.as_str().to_string()),
        protocol: protocol.to_string(),
        references: reference_labels.len(),
        queries: truth.len(),
        failures: 0,
        without_reference,
        fraction: None,
        accuracy: 0.0,
        accuracy_interval: (0.0, 1.0),
        noise: noise.map(|n| n.amplitude),
        accuracy_noisy: None,
        confusions: Vec::new(),
        ms_per_query: 0.0,
    };
    // A row with the accuracy of `clean` predictions (and their search time), of `noisy` ones.
    let judged = |mut r: RecognitionRow,
                  (clean, ms): (Vec<Option<String>>, f64),
                  noisy: Option<Vec<Option<String>>>,
                  failures: usize| {
        r.accuracy = share_right(&clean, &truth);
        r.confusions = confusions(&clean, &truth);
        let wrong: usize = r.confusions.iter().map(|c| c.2).sum();
        r.accuracy_interval = wilson(truth.len() - wrong, truth.len());
        r.ms_per_query = ms;
        r.failures = failures;
        r.accuracy_noisy = noisy.map(|p| share_right(&p, &truth));
        r
    };
    let mut rows = Vec::new();
    // The baselines.
    let raw = |t: &[Trajectory]| -> Vec<Reading> {
        t.par_iter()
            .with_max_len(1) // one item per piece of work, so that no worker idles at the end
            .map(|t| Reading::Curve(descriptor(&Curve::of_trajectory(t))))
            .collect()
    };
    let traj =
        |d: &Dataset| -> Vec<Trajectory> { d.items.iter().map(|i| i.trajectory.clone()).collect() };
    let (reference_trajectories, query_trajectories) = (traj(references), traj(queries));
    let (raw_refs, raw_queries, raw_noisy) = (
        raw(&reference_trajectories),
        raw(&query_trajectories),
        raw(&noisy),
    );
    type Distance = fn(&Reading, &Reading) -> Option<f64>;
    for (method, distance) in [
        (Method::RawEuclidean, euclid as Distance),
        (Method::RawDtw, warped as Distance),
    ] {
        let clean = predict(
            &raw_queries,
            &raw_refs,
            &reference_labels,
            leave_one_out,
            &distance,
        );
        let noisy = noise.map(|_| {
            predict(
                &raw_noisy,
                &raw_refs,
                &reference_labels,
                leave_one_out,
                &distance,
            )
            .0
        });
        rows.push(judged(row(method, None, None), clean, noisy, 0));
    }
    // The symbolic classifiers.
    for set in sets {
        for &strategy in strategies {
            let mut o = *base;
            o.strategy = strategy;
            let d = Decomposer::new(*set)?.options(o);
            let read = |t: &[Trajectory]| -> Vec<(Reading, Reading)> {
                t.par_iter()
                    .with_max_len(1) // one item per piece of work, so that no worker idles at the end
                    .map(|t| match d.decompose(t) {
                        Ok(r) => (
                            Reading::Curve(descriptor(&drawn(*set, &r))),
                            Reading::Sequence(SegmentSequence::of(*set, &r)),
                        ),
                        Err(_) => (Reading::Failed, Reading::Failed),
                    })
                    .collect()
            };
            let (curves_r, sequences_r): (Vec<_>, Vec<_>) =
                read(&reference_trajectories).into_iter().unzip();
            // Leave-one-out classifies the references themselves.
            let held_out: (Vec<_>, Vec<_>) = if leave_one_out {
                (Vec::new(), Vec::new())
            } else {
                read(&query_trajectories).into_iter().unzip()
            };
            let (curves_q, sequences_q): (&[Reading], &[Reading]) = if leave_one_out {
                (&curves_r, &sequences_r)
            } else {
                (&held_out.0, &held_out.1)
            };
            let (curves_n, sequences_n): (Vec<_>, Vec<_>) = read(&noisy).into_iter().unzip();
            let failed = |v: &[Reading]| v.iter().filter(|r| matches!(r, Reading::Failed)).count();
            let failures = if leave_one_out {
                failed(&curves_r)
            } else {
                failed(&curves_r) + failed(curves_q)
            };
            // The drawn-curve DTW is judged through the model `decomp classify` uses, so that
            // its figures (and its pruned search's time) are the command's.
            // References whose decomposition failed are not in the model: `index[k]` is where
            // reference k is in it.
            let mut index = vec![None; curves_r.len()];
            let mut model_references = Vec::with_capacity(curves_r.len());
            for (k, (c, l)) in curves_r.iter().zip(&reference_labels).enumerate() {
                if let Reading::Curve(c) = c {
                    index[k] = Some(model_references.len());
                    model_references.push(Reference {
                        name: references.items[k].name.clone(),
                        label: l.clone(),
                        descriptor: c.clone(),
                        elapsed: Vec::new(),
                        path_length: 0.0,
                        pace: Vec::new(),
                    });
                }
            }
            let model = Model {
                version: MODEL_VERSION,
                set: set.name().to_string(),
                options: o,
                band: DTW_BAND,
                references: model_references,
                // Whole curves only: early recognition is judged by `early_recognition`.
                time_weight: 0.0,
                length_weight: 0.0,
                pace_weight: 0.0,
            };
            let by_model = |q: &[Reading]| -> (Vec<Option<String>>, f64) {
                let found: Vec<(Option<String>, f64)> = q
                    .par_iter()
                    .with_max_len(1) // one item per piece of work, so that no worker idles at the end
                    .enumerate()
                    .map(|(i, q)| {
                        let Reading::Curve(q) = q else {
                            return (None, 0.0);
                        };
                        let t0 = Instant::now();
                        let p = match index.get(i).copied().flatten() {
                            Some(m) if leave_one_out => model.nearest_excluding(q, m),
                            _ => model.nearest(q),
                        };
                        (p.ok().map(|p| p.label), t0.elapsed().as_secs_f64() * 1e3)
                    })
                    .collect();
                let ms = found.iter().map(|f| f.1).sum::<f64>() / found.len().max(1) as f64;
                (found.into_iter().map(|f| f.0).collect(), ms)
            };
            let symbols = |m: Method| row(m, Some(set.name()), Some(strategy));
            let noisy = noise.map(|_| by_model(&curves_n).0);
            rows.push(judged(
                symbols(Method::SymbolsDtw),
                by_model(curves_q),
                noisy,
                failures,
            ));
            let clean = predict(
                sequences_q,
                &sequences_r,
                &reference_labels,
                leave_one_out,
                &edited,
            );
            let noisy = noise.map(|_| {
                predict(
                    &sequences_n,
                    &sequences_r,
                    &reference_labels,
                    leave_one_out,
                    &edited,
                )
                .0
            });
            rows.push(judged(symbols(Method::SymbolsEdit), clean, noisy, failures));
        }
    }
    Ok(Recognition { rows })
}

impl Recognition {
    /// The rows as a markdown table (the noise column only when noise was added).
    pub fn markdown(&self) -> String {
        let noisy = self.rows.iter().any(|r| r.accuracy_noisy.is_some());
        let partial = self.rows.iter().any(|r| r.fraction.is_some());
        let mut s = String::from("| dataset | classifier | set | strategy | protocol |");
        if partial {
            s += " first fraction |";
        }
        s += " references / queries | accuracy (95 % interval) |";
        if noisy {
            let amp = self.rows.iter().find_map(|r| r.noise).unwrap_or(0.0);
            s += &format!(" with +-{:.1} % noise |", 100.0 * amp);
        }
        s += " ms / query |\n|---|---|---|---|---|---|---|";
        if partial {
            s += "---|";
        }
        s += if noisy { "---|---|\n" } else { "---|\n" };
        for r in &self.rows {
            let mut failed = String::new();
            if r.failures > 0 {
                failed += &format!(" ({} failed)", r.failures);
            }
            if r.without_reference > 0 {
                failed += &format!(" ({} of a class with no reference)", r.without_reference);
            }
            s += &format!(
                "| {} | {} | {} | {} | {} |",
                r.dataset,
                r.method.describe(),
                r.set.as_deref().unwrap_or("-"),
                r.strategy.as_deref().unwrap_or("-"),
                r.protocol,
            );
            if partial {
                s += &match r.fraction {
                    Some(f) => format!(" {f} |"),
                    None => " whole |".into(),
                };
            }
            s += &format!(
                " {} / {}{failed} | {:.1} % ({:.1}-{:.1}) |",
                r.references,
                r.queries,
                100.0 * r.accuracy,
                100.0 * r.accuracy_interval.0,
                100.0 * r.accuracy_interval.1
            );
            if noisy {
                s += &match r.accuracy_noisy {
                    Some(a) => format!(" {:.1} % |", 100.0 * a),
                    None => " - |".into(),
                };
            }
            s += &format!(" {:.3} |\n", r.ms_per_query);
        }
        s
    }
}
