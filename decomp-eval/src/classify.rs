//! Recognition from the decomposition: a demonstration is labelled by the labelled
//! demonstration whose decomposition draws the nearest shape. Only the symbols are used - each
//! segment's primitive placed by its transform ([`drawn`]) - never the raw samples; shapes are
//! compared as [`descriptor`]s by dynamic time warping ([`dtw`]). Measured in
//! `decomp-eval/examples/classify_probe.rs` (issue 16).

use decomp_core::{Decomposer, Decomposition, Options, PrimitiveSource, Trajectory, Vec3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::{Error, Result, descriptor};

/// Version of the model file; a model of another version is refused.
pub const MODEL_VERSION: u32 = 1;

/// Points per segment when a decomposition is drawn from its symbols.
pub const POINTS_PER_SEGMENT: usize = 33;

/// The warping band of [`dtw`] used by models, in descriptor points (of 64).
pub const DTW_BAND: usize = 10;

/// The curve a decomposition draws from its symbols alone: each segment's primitive sampled at
/// [`POINTS_PER_SEGMENT`] uniform times in its chord frame and placed by the segment's
/// transform; a rest or a dwell is the point it holds.
pub fn drawn<S: PrimitiveSource + ?Sized>(set: &S, r: &Decomposition) -> Vec<Vec3> {
    let mut out = Vec::new();
    for s in &r.segments {
        match (s.primitive(), s.frame()) {
            (Some(primitive), Some(frame)) if primitive < set.len() => out.extend(
                set.sample(primitive, POINTS_PER_SEGMENT)
                    .into_iter()
                    .map(|c| frame.to_world(c)),
            ),
            _ => out.push(r.reproduction[s.start]),
        }
    }
    out
}

/// Dynamic time warping distance between two curves of equal length: the least sum of squared
/// point distances along a monotone path from (0, 0) to (n - 1, n - 1) that stays within `band`
/// points of the diagonal. O(n band) work.
///
/// ```
/// use decomp_core::Vec3;
/// use decomp_eval::dtw;
/// let a: Vec<Vec3> = (0..8).map(|k| Vec3::new(k as f64, 0.0, 0.0)).collect();
/// let mut b = a.clone();
/// b.insert(1, a[0]);
/// b.pop();
/// // A curve that lingers one step at its start is nearer under warping than point by point.
/// let plain: f64 = a.iter().zip(&b).map(|(p, q)| (p - q).norm_squared()).sum();
/// assert!(dtw(&a, &b, 2) < plain);
/// ```
pub fn dtw(a: &[Vec3], b: &[Vec3], band: usize) -> f64 {
    dtw_within(a, b, band, f64::INFINITY)
}

/// [`dtw`], abandoned as soon as every path is longer than `bound` (then the answer is
/// infinity): the nearest-neighbour search passes the distance of the nearest reference so far.
/// Two rows of the band are kept, so a call allocates O(n).
pub fn dtw_within(a: &[Vec3], b: &[Vec3], band: usize, bound: f64) -> f64 {
    warp(a, |j| b[j], b.len(), band, bound)
}

/// [`dtw_within`] against a curve of `m` points given by `b` (so that a model's stored
/// descriptors are read in place).
fn warp(a: &[Vec3], b: impl Fn(usize) -> Vec3, m: usize, band: usize, bound: f64) -> f64 {
    let n = a.len().min(m);
    if n == 0 {
        return 0.0;
    }
    let mut prev = vec![f64::INFINITY; n + 2];
    let mut cur = vec![f64::INFINITY; n + 2];
    prev[0] = 0.0;
    for i in 1..=n {
        let (lo, hi) = (i.saturating_sub(band).max(1), (i + band).min(n));
        cur[lo - 1..=hi + 1].fill(f64::INFINITY);
        let mut row_min = f64::INFINITY;
        for j in lo..=hi {
            let best = prev[j].min(cur[j - 1]).min(prev[j - 1]);
            let c = (a[i - 1] - b(j - 1)).norm_squared() + best;
            cur[j] = c;
            row_min = row_min.min(c);
        }
        if row_min > bound {
            return f64::INFINITY;
        }
        std::mem::swap(&mut prev, &mut cur);
    }
    prev[n]
}

/// One labelled reference of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// Where it came from (a file name).
    pub name: String,
    /// Its class.
    pub label: String,
    /// The descriptor of the curve its decomposition draws, `[x, y, z]` per point.
    pub descriptor: Vec<[f64; 3]>,
}

/// A classifier: the references' descriptors, the set and the solver options that made them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Model {
    /// [`MODEL_VERSION`].
    pub version: u32,
    /// The primitive set's name; a demonstration to classify is decomposed with it.
    pub set: String,
    /// The solver options.
    pub options: Options,
    /// The warping band.
    pub band: usize,
    /// The labelled references.
    pub references: Vec<Reference>,
}

/// A label given to a demonstration, with how near it is and the nearest other class.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Prediction {
    /// The nearest reference's class.
    pub label: String,
    /// Its distance ([`dtw`] of the descriptors).
    pub distance: f64,
    /// The nearest reference of another class and its distance, if there is another class.
    pub runner_up: Option<(String, f64)>,
}

fn points(d: &[Vec3]) -> Vec<[f64; 3]> {
    d.iter().map(|p| [p.x, p.y, p.z]).collect()
}

impl Model {
    /// Trains on `(name, label, demonstration)` triples: every demonstration decomposed with
    /// `set` under `options` (in parallel; the model does not depend on the number of threads).
    /// At least one demonstration and every label non-empty.
    pub fn train<S: PrimitiveSource + Sync + ?Sized>(
        set: &S,
        options: &Options,
        items: &[(String, String, Trajectory)],
    ) -> Result<Model> {
        Model::train_with(&Decomposer::new(set)?, options, items)
    }

    /// [`Model::train`] with a decomposer of the set (whose tables are then not built again).
    pub fn train_with<S: PrimitiveSource + Sync + ?Sized>(
        decomposer: &Decomposer<'_, S>,
        options: &Options,
        items: &[(String, String, Trajectory)],
    ) -> Result<Model> {
        let set = decomposer.source();
        if items.is_empty() {
            return Err(Error::Classifier(
                "no labelled demonstration to train on".into(),
            ));
        }
        if let Some((name, _, _)) = items.iter().find(|(_, label, _)| label.trim().is_empty()) {
            return Err(Error::Classifier(format!("{name} has an empty label")));
        }
        let references = items
            .par_iter()
            .with_max_len(1) // one item per piece of work, so that no worker idles at the end
            .map(|(name, label, t)| {
                let r = decomposer.decompose_with(t, options)?;
                Ok(Reference {
                    name: name.clone(),
                    label: label.clone(),
                    descriptor: points(&descriptor(&drawn(set, &r))),
                })
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Model {
            version: MODEL_VERSION,
            set: set.name().to_string(),
            options: *options,
            band: DTW_BAND,
            references,
        })
    }

    /// The label of the reference whose descriptor is nearest to that of `trajectory`'s
    /// decomposition with `set` (which must be the model's set), with the runner-up class.
    pub fn predict<S: PrimitiveSource + ?Sized>(
        &self,
        set: &S,
        trajectory: &Trajectory,
    ) -> Result<Prediction> {
        let d = Decomposer::new(set)?.options(self.options);
        self.predict_with(&d, trajectory)
    }

    /// [`Model::predict`] with a decomposer of the model's set (built once for many inputs).
    pub fn predict_with<S: PrimitiveSource + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        trajectory: &Trajectory,
    ) -> Result<Prediction> {
        let set = decomposer.source();
        if set.name() != self.set {
            return Err(Error::Classifier(format!(
                "the model was trained with set `{}`, not `{}`",
                self.set,
                set.name()
            )));
        }
        let r = decomposer.decompose_with(trajectory, &self.options)?;
        self.nearest(&descriptor(&drawn(set, &r)))
    }

    /// The prediction for a descriptor ([`descriptor`] of a [`drawn`] curve): the nearest
    /// reference's class and distance, and the nearest other class's.
    pub fn nearest(&self, query: &[Vec3]) -> Result<Prediction> {
        self.search(query, None)
    }

    /// [`Model::nearest`] among all references but reference `index`: the leave-one-out
    /// prediction for a reference's own demonstration (how `decomp eval --classify` judges a
    /// model without a separate test set).
    pub fn nearest_excluding(&self, query: &[Vec3], index: usize) -> Result<Prediction> {
        self.search(query, Some(index))
    }

    fn search(&self, query: &[Vec3], skip: Option<usize>) -> Result<Prediction> {
        // The nearest reference of each class, each search abandoned once it cannot beat the
        // second nearest class so far (all that a prediction reports).
        let mut best: Vec<(f64, &str)> = Vec::new();
        for (k, reference) in self.references.iter().enumerate() {
            if skip == Some(k) {
                continue;
            }
            let label = reference.label.as_str();
            let bound = match (best.iter().position(|b| b.1 == label), best.len()) {
                (Some(k), _) => best[k].0.max(best.get(1).map_or(f64::INFINITY, |b| b.0)),
                (None, 0 | 1) => f64::INFINITY,
                (None, _) => best[1].0,
            };
            let stored = &reference.descriptor;
            let point = |j: usize| Vec3::new(stored[j][0], stored[j][1], stored[j][2]);
            let d = warp(query, point, stored.len(), self.band, bound);
            match best.iter().position(|b| b.1 == label) {
                // Ties go to the earlier reference, so predictions are deterministic.
                Some(k) if d < best[k].0 => best[k].0 = d,
                Some(_) => {}
                // A class abandoned beyond the second nearest cannot be among the first two.
                None if d.is_finite() || best.len() < 2 => best.push((d, label)),
                None => {}
            }
            best.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let (distance, label) = *best
            .first()
            .ok_or_else(|| Error::Classifier("the model has no reference".into()))?;
        let runner_up = best.get(1).map(|(d, l)| (l.to_string(), *d));
        Ok(Prediction {
            label: label.to_string(),
            distance,
            runner_up,
        })
    }

    /// The model as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Reads a model written by [`Model::to_json`]; another version, or references with
    /// descriptors of different lengths, are refused.
    pub fn from_json(text: &str) -> Result<Model> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let version = serde_json::from_str::<serde_json::Value>(text)
            .ok()
            .and_then(|v| v.get("version").and_then(serde_json::Value::as_u64));
        match version {
            Some(v) if v == u64::from(MODEL_VERSION) => {}
            Some(v) => {
                return Err(Error::Classifier(format!(
                    "the model is of version {v}; this decomp reads version {MODEL_VERSION} \
                     (train it again)"
                )));
            }
            None => {
                return Err(Error::Classifier(
                    "not a decomp classifier model (no `version`)".into(),
                ));
            }
        }
        let model: Model = serde_json::from_str(text).map_err(|e| {
            Error::Classifier(format!(
                "line {}, column {}: not a decomp classifier model: {e}",
                e.line(),
                e.column()
            ))
        })?;
        let n = crate::DESCRIPTOR_POINTS;
        if let Some(r) = model.references.iter().find(|r| r.descriptor.len() != n) {
            return Err(Error::Classifier(format!(
                "reference {} has {} descriptor points, expected {n}",
                r.name,
                r.descriptor.len()
            )));
        }
        Ok(model)
    }
}
