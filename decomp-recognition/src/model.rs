//! Recognition from the decomposition: a demonstration is labelled by the labelled
//! demonstration whose decomposition draws the nearest shape. Only the symbols are used - each
//! segment's primitive placed by its transform ([`drawn`]) - never the raw samples; shapes are
//! compared as [`descriptor`]s by dynamic time warping ([`crate::dtw`]). Measured in
//! `decomp-eval/examples/classify_probe.rs` (issue 16).

use decomp_core::{Decomposer, Options, PrimitiveSource, Trajectory};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::progress::course;
use crate::{
    Curve, DESCRIPTOR_POINTS, DTW_BAND, Error, Progress, Result, descriptor, drawn, dtw_within,
};

/// Version of the model file; a model of another version is refused.
pub const MODEL_VERSION: u32 = 1;

/// One labelled reference of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Reference {
    /// Where it came from (a file name).
    pub name: String,
    /// Its class.
    pub label: String,
    /// The descriptor of the curve its decomposition draws: `[x, y, z]` per point for a 2D or
    /// 3D demonstration, D coordinates per point for one in R^D.
    pub descriptor: Curve,
    /// For each descriptor point, how many samples of the demonstration had been read when it
    /// covered the same share of its path (from 1; fractions between samples): the clock that
    /// early recognition compares a partial demonstration's length with
    /// ([`Model::nearest_partial`]). Empty in models written before it existed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub elapsed: Vec<f64>,
    /// The length of the demonstration's path (its samples', in the data's units); at its k-th
    /// descriptor point it had drawn (k - 1) / 63 of it. 0 in models written before it existed.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub path_length: f64,
    /// For each descriptor point, the demonstration's pace there ([`crate::Progress::pace`]):
    /// near 0 where it comes to rest. Empty in models written before it existed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pace: Vec<f64>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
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
    /// The weight of the clock in early recognition: how much a beginning of a reference is
    /// penalised for having taken another number of samples than the partial demonstration
    /// ([`Model::nearest_partial`]); chosen at training by leave-one-out over the references'
    /// own beginnings. 0 in models written before it existed.
    #[serde(default)]
    pub time_weight: f64,
    /// The weight of the path length in early recognition: how much a beginning of a reference
    /// is penalised for having drawn a path of another length; chosen with the clock's.
    #[serde(default)]
    pub length_weight: f64,
    /// The weight of the pace in early recognition: how much a beginning of a reference is
    /// penalised for moving at another share of its mean speed (under way, or coming to rest);
    /// chosen with the clock's.
    #[serde(default)]
    pub pace_weight: f64,
}

/// A label given to a demonstration, with how near it is and the nearest other class.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Prediction {
    /// The nearest reference's class.
    pub label: String,
    /// Its distance ([`crate::dtw`] of the descriptors).
    pub distance: f64,
    /// The nearest reference of another class and its distance, if there is another class.
    pub runner_up: Option<(String, f64)>,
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
            return Err(Error::NoTrainingData);
        }
        if let Some((name, _, _)) = items.iter().find(|(_, label, _)| label.trim().is_empty()) {
            return Err(Error::EmptyLabel { name: name.clone() });
        }
        // Plane and space demonstrations compare (width 3); one in R^D only with others in R^D.
        let width = |t: &Trajectory| if t.is_wide() { t.dim() } else { 3 };
        let expected = width(&items[0].2);
        if let Some((name, _, t)) = items.iter().find(|(_, _, t)| width(t) != expected) {
            return Err(Error::OtherDimension {
                name: name.clone(),
                dim: t.dim(),
                width: expected,
            });
        }
        let references = items
            .par_iter()
            .with_max_len(1) // one item per piece of work, so that no worker idles at the end
            .map(|(name, label, t)| {
                let r = decomposer.decompose_with(t, options)?;
                let (elapsed, pace) = course(t);
                Ok(Reference {
                    name: name.clone(),
                    label: label.clone(),
                    descriptor: descriptor(&drawn(set, &r)),
                    elapsed,
                    path_length: Progress::of(t).path_length(),
                    pace,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let mut model = Model {
            version: MODEL_VERSION,
            set: set.name().to_string(),
            options: *options,
            band: DTW_BAND,
            references,
            time_weight: 0.0,
            length_weight: 0.0,
            pace_weight: 0.0,
        };
        model.fit_weights(decomposer, items)?;
        Ok(model)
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
            return Err(Error::OtherSet {
                model: self.set.clone(),
                given: set.name().to_string(),
            });
        }
        let width = if trajectory.is_wide() {
            trajectory.dim()
        } else {
            3
        };
        if width != self.width() {
            return Err(Error::OtherDimension {
                name: "the demonstration".into(),
                dim: trajectory.dim(),
                width: self.width(),
            });
        }
        let r = decomposer.decompose_with(trajectory, &self.options)?;
        self.nearest(&descriptor(&drawn(set, &r)))
    }

    /// The prediction for a descriptor ([`descriptor`] of a [`drawn`] curve): the nearest
    /// reference's class and distance, and the nearest other class's.
    pub fn nearest(&self, query: &Curve) -> Result<Prediction> {
        self.search(query, None)
    }

    /// [`Model::nearest`] among all references but reference `index`: the leave-one-out
    /// prediction for a reference's own demonstration (how `decomp eval --classify` judges a
    /// model without a separate test set).
    pub fn nearest_excluding(&self, query: &Curve, index: usize) -> Result<Prediction> {
        self.search(query, Some(index))
    }

    /// Coordinates per point of the references' descriptors: 3 for a model of 2D and 3D
    /// demonstrations, D for one of demonstrations in R^D.
    pub fn width(&self) -> usize {
        self.references.first().map_or(3, |r| r.descriptor.width())
    }

    fn search(&self, query: &Curve, skip: Option<usize>) -> Result<Prediction> {
        self.search_by(query, skip, |reference, bound| {
            dtw_within(query, &reference.descriptor, self.band, bound)
        })
    }

    /// The nearest reference of each class under `distance(reference, bound)` (which may give
    /// up, infinity, once it exceeds `bound`): the prediction for `query`.
    pub(crate) fn search_by(
        &self,
        query: &Curve,
        skip: Option<usize>,
        distance: impl Fn(&Reference, f64) -> f64,
    ) -> Result<Prediction> {
        if query.width() != self.width() {
            return Err(Error::OtherDimension {
                name: "the query".into(),
                dim: query.width(),
                width: self.width(),
            });
        }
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
            let d = distance(reference, bound);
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
        let (distance, label) = *best.first().ok_or(Error::NoReference)?;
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
                return Err(Error::Version { found: v });
            }
            None => {
                return Err(Error::NotAModel {
                    message: "no `version`".into(),
                });
            }
        }
        let model: Model = serde_json::from_str(text).map_err(|e| Error::NotAModel {
            message: format!("line {}, column {}: {e}", e.line(), e.column()),
        })?;
        let width = model.width();
        if let Some(r) = model
            .references
            .iter()
            .find(|r| r.descriptor.width() != width)
        {
            return Err(Error::NotAModel {
                message: format!(
                    "reference {} has points of {} coordinates, the first reference's have {width}",
                    r.name,
                    r.descriptor.width()
                ),
            });
        }
        for r in &model.references {
            let cues = [
                ("elapsed", &r.elapsed, f64::MIN_POSITIVE),
                ("pace", &r.pace, 0.0),
            ];
            for (field, values, least) in cues {
                if !values.is_empty()
                    && (values.len() != DESCRIPTOR_POINTS
                        || values.iter().any(|e| !(e.is_finite() && *e >= least)))
                {
                    return Err(Error::NotAModel {
                        message: format!(
                            "reference {} has `{field}` of {} values, not {DESCRIPTOR_POINTS} {}",
                            r.name,
                            values.len(),
                            if least > 0.0 {
                                "positive numbers"
                            } else {
                                "numbers >= 0"
                            }
                        ),
                    });
                }
            }
            if !(r.path_length.is_finite() && r.path_length >= 0.0) {
                return Err(Error::NotAModel {
                    message: format!(
                        "reference {} has `path_length` {}, not a number >= 0",
                        r.name, r.path_length
                    ),
                });
            }
        }
        for (field, w) in [
            ("time_weight", model.time_weight),
            ("length_weight", model.length_weight),
            ("pace_weight", model.pace_weight),
        ] {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::NotAModel {
                    message: format!("`{field}` is {w}, not a number >= 0"),
                });
            }
        }
        if let Some(r) = model
            .references
            .iter()
            .find(|r| r.descriptor.len() != DESCRIPTOR_POINTS)
        {
            return Err(Error::Descriptor {
                name: r.name.clone(),
                points: r.descriptor.len(),
            });
        }
        Ok(model)
    }
}
