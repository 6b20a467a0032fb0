//! Early recognition: a demonstration labelled from its beginning, compared with the
//! beginnings of the references (issue 27).
//!
//! A beginning of reference r is its descriptor cut after k of its points (k a multiple of
//! [`PREFIX_STEP`]) and made a descriptor again, b(r, k). A partial demonstration q whose
//! reading so far draws the descriptor d(q), n samples long with a path of length L and a pace
//! σ ([`Progress`]), is at distance
//!
//! D(q, r) = min over k of [ DTW(d(q), b(r, k)) + w_t ln^2(n / e(r, k))
//!                           + w_l ln^2(L / l(r, k)) + w_p (σ - σ(r, k))^2 ]
//!
//! from r, where e(r, k), l(r, k) and σ(r, k) are the samples, path length and pace r's
//! demonstration had when it reached its k-th descriptor point ([`Reference::elapsed`],
//! [`Reference::path_length`], [`Reference::pace`]) and the w the model's weights
//! ([`Model::time_weight`], [`Model::length_weight`], [`Model::pace_weight`]). The first term
//! compares shapes; the others say how plausible it is that a movement of the reference's class
//! is that far along: without them a finished `c` is the beginning of a `d`, and the first half
//! of a `g` a finished `a` (which ends slowing down, where the `g` is still under way). The
//! weights are chosen when the model is trained, by leave-one-out over the references' own
//! beginnings (docs/algorithm.md, Section 19).

use decomp_core::{Decomposer, PrimitiveSource, Trajectory};
use rayon::prelude::*;

use crate::{
    Curve, DESCRIPTOR_POINTS, Error, Model, Prediction, Progress, Reference, Result, descriptor,
    drawn, dtw_within,
};

/// The beginnings of a reference that a partial demonstration is compared with: its descriptor
/// cut after k of its points, k = `PREFIX_STEP`, 2 `PREFIX_STEP`, ..., [`DESCRIPTOR_POINTS`].
pub const PREFIX_STEP: usize = 4;

/// The weights of the clock a model chooses among at training ([`Model::time_weight`]).
pub const TIME_WEIGHTS: [f64; 9] = [0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0];

/// The weights of the path length a model chooses among ([`Model::length_weight`]).
pub const LENGTH_WEIGHTS: [f64; 7] = [0.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0];

/// The weights of the pace a model chooses among ([`Model::pace_weight`]).
pub const PACE_WEIGHTS: [f64; 7] = [0.0, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0];

/// The fractions of each reference's samples whose beginnings choose the weights.
const FIT_FRACTIONS: [f64; 9] = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];

/// At most this many references are cut into beginnings to choose the weights (evenly spaced
/// through the model), which bounds training time on large corpora.
const FIT_REFERENCES: usize = 128;

/// The weights of early recognition's three cues: the clock, the path length and the pace.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Weights([f64; 3]);

impl Weights {
    /// Every combination of [`TIME_WEIGHTS`], [`LENGTH_WEIGHTS`] and [`PACE_WEIGHTS`], in
    /// lexicographic order (smaller weights first).
    fn grid() -> Vec<Weights> {
        let mut all = Vec::new();
        for t in TIME_WEIGHTS {
            for l in LENGTH_WEIGHTS {
                for p in PACE_WEIGHTS {
                    all.push(Weights([t, l, p]));
                }
            }
        }
        all
    }

    /// The weighted sum of the cues' terms.
    fn of(&self, terms: &[f64; 3]) -> f64 {
        self.0.iter().zip(terms).map(|(w, t)| w * t).sum()
    }
}

/// The descriptor of the first `k` points of a descriptor (itself a descriptor: resampled to
/// [`DESCRIPTOR_POINTS`] by arc length, centred, unit RMS); all of them: the descriptor.
fn beginning(d: &Curve, k: usize) -> Curve {
    if k >= d.len() {
        return d.clone();
    }
    let mut c = Curve::new(d.width());
    for p in d.points().take(k) {
        c.push(p);
    }
    descriptor(&c)
}

/// The cues' terms without their weights, for reference r's beginning after its `k`-th
/// descriptor point: ln^2(n / e(r, k)), ln^2(L / l(r, k)), (σ - σ(r, k))^2; each 0 when either
/// side does not know it (a model written before the cue existed, a query that has not moved).
fn terms(progress: &Progress, reference: &Reference, k: usize) -> [f64; 3] {
    let log_ratio = |a: f64, b: f64| {
        if a > 0.0 && b > 0.0 {
            (a / b).ln().powi(2)
        } else {
            0.0
        }
    };
    let clock = reference
        .elapsed
        .get(k - 1)
        .map_or(0.0, |&e| log_ratio(progress.samples() as f64, e));
    let share = (k - 1) as f64 / (DESCRIPTOR_POINTS - 1) as f64;
    let length = log_ratio(progress.path_length(), reference.path_length * share);
    let pace = match reference.pace.get(k - 1) {
        Some(&p) if progress.path_length() > 0.0 => (progress.pace() - p).powi(2),
        _ => 0.0,
    };
    [clock, length, pace]
}

/// The first `fraction` (0 < fraction <= 1) of a trajectory's samples, ceil(fraction x n) of
/// them and at least two: the beginning [`Model::predict_partial_with`] labels.
///
/// ```
/// use decomp_core::Trajectory;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [4.0, 0.0]])?;
/// assert_eq!(decomp_recognition::first_part(&t, 0.5)?.len(), 3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn first_part(trajectory: &Trajectory, fraction: f64) -> Result<Trajectory> {
    let n = ((fraction * trajectory.len() as f64).ceil() as usize).clamp(2, trajectory.len());
    Ok(trajectory.part(0..n)?)
}

impl Model {
    /// The weights of the three cues, in the order of [`Weights`].
    fn weights(&self) -> Weights {
        Weights([self.time_weight, self.length_weight, self.pace_weight])
    }

    /// The label of a demonstration seen in part, from `drawn`, the curve its reading has drawn
    /// so far ([`crate::drawn`]), and `progress`, how far its samples have come: the reference
    /// of least distance D(q, r) = min over k of [ DTW(d(q), b(r, k)) + w_t ln^2(n / e(r, k)) +
    /// w_l ln^2(L / l(r, k)) + w_p (σ - σ(r, k))^2 ] (the module's documentation), where b(r, k)
    /// is the reference's descriptor cut after k of its points (k a multiple of
    /// [`PREFIX_STEP`]) and made a descriptor again. The query need not say how much of the
    /// movement it is (docs/algorithm.md, Section 19, measures it).
    ///
    /// ```
    /// use decomp_core::{Decomposer, Options, Trajectory};
    /// use decomp_recognition::{Model, Progress, drawn};
    /// let set = primitives_minjerk::builtin("minjerk-7")?;
    /// let line = |points: &[[f64; 2]]| Trajectory::from_xy(points).unwrap();
    /// let items = vec![
    ///     ("l".to_string(), "L".to_string(), line(&[[0.0, 2.0], [0.0, 1.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])),
    ///     ("v".to_string(), "V".to_string(), line(&[[0.0, 2.0], [0.5, 1.0], [1.0, 0.0], [1.5, 1.0], [2.0, 2.0]])),
    /// ];
    /// let model = Model::train(&set, &Options::default(), &items)?;
    /// // The L's first stroke and a bit of its foot.
    /// let begun = line(&[[0.0, 2.0], [0.0, 1.0], [0.0, 0.0], [0.4, 0.0]]);
    /// let r = Decomposer::new(&set)?.decompose(&begun)?;
    /// assert_eq!(model.nearest_partial(&drawn(&set, &r), &Progress::of(&begun))?.label, "L");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn nearest_partial(&self, drawn: &Curve, progress: &Progress) -> Result<Prediction> {
        self.partial_search(drawn, progress, None)
    }

    /// The label of the first `fraction` (0 < fraction <= 1) of `trajectory`'s samples (at
    /// least two): that beginning decomposed with `decomposer` (of the model's set) under the
    /// model's options, and its drawn curve and [`Progress`] judged by
    /// [`Model::nearest_partial`]. How early a movement can be recognised
    /// (`decomp classify predict --partial F`).
    pub fn predict_partial_with<S: PrimitiveSource + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        trajectory: &Trajectory,
        fraction: f64,
    ) -> Result<Prediction> {
        self.predict_partial_skipping(decomposer, trajectory, fraction, None)
    }

    /// [`Model::predict_partial_with`] among all references but reference `index`: the
    /// leave-one-out prediction for the beginning of a reference's own demonstration.
    pub fn predict_partial_excluding_with<S: PrimitiveSource + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        trajectory: &Trajectory,
        fraction: f64,
        index: usize,
    ) -> Result<Prediction> {
        self.predict_partial_skipping(decomposer, trajectory, fraction, Some(index))
    }

    fn predict_partial_skipping<S: PrimitiveSource + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        trajectory: &Trajectory,
        fraction: f64,
        skip: Option<usize>,
    ) -> Result<Prediction> {
        if !(fraction > 0.0 && fraction <= 1.0) {
            return Err(Error::Fraction(fraction));
        }
        let set = decomposer.source();
        if set.name() != self.set {
            return Err(Error::OtherSet {
                model: self.set.clone(),
                given: set.name().to_string(),
            });
        }
        let begun = first_part(trajectory, fraction)?;
        let r = decomposer.decompose_with(&begun, &self.options)?;
        self.partial_search(&drawn(set, &r), &Progress::of(&begun), skip)
    }

    /// [`Model::nearest_partial`] among all references but reference `index` (leave-one-out).
    pub fn nearest_partial_excluding(
        &self,
        drawn: &Curve,
        progress: &Progress,
        index: usize,
    ) -> Result<Prediction> {
        self.partial_search(drawn, progress, Some(index))
    }

    fn partial_search(
        &self,
        drawn: &Curve,
        progress: &Progress,
        skip: Option<usize>,
    ) -> Result<Prediction> {
        let query = descriptor(drawn);
        let weights = self.weights();
        self.search_by(&query, skip, |reference, bound| {
            let mut best = f64::INFINITY;
            for k in (PREFIX_STEP..=DESCRIPTOR_POINTS).step_by(PREFIX_STEP) {
                let penalty = weights.of(&terms(progress, reference, k));
                let within = bound.min(best) - penalty;
                if within < 0.0 {
                    continue;
                }
                let b = beginning(&reference.descriptor, k);
                best = best.min(dtw_within(&query, &b, self.band, within) + penalty);
            }
            best
        })
    }

    /// The weights ([`Model::time_weight`], [`Model::length_weight`], [`Model::pace_weight`])
    /// that label most beginnings of the references right: each of up to [`FIT_REFERENCES`]
    /// references cut to its first 20, 30, ..., 100 % of samples, decomposed, and labelled by
    /// the other references under each combination of [`TIME_WEIGHTS`], [`LENGTH_WEIGHTS`] and
    /// [`PACE_WEIGHTS`]; ties go to the first in lexicographic order (smaller weights first).
    /// All 0 with one class.
    pub(crate) fn fit_weights<S: PrimitiveSource + Sync + ?Sized>(
        &mut self,
        decomposer: &Decomposer<'_, S>,
        items: &[(String, String, Trajectory)],
    ) -> Result<()> {
        let first = self.references.first().map(|r| r.label.as_str());
        if self
            .references
            .iter()
            .all(|r| Some(r.label.as_str()) == first)
        {
            return Ok(());
        }
        let set = decomposer.source();
        let grid = Weights::grid();
        let stride = items.len().div_ceil(FIT_REFERENCES).max(1);
        let cases: Vec<(usize, f64)> = (0..items.len())
            .step_by(stride)
            .flat_map(|i| FIT_FRACTIONS.map(|f| (i, f)))
            .collect();
        let right = cases
            .par_iter()
            .with_max_len(1)
            .map(|&(i, f)| {
                let begun = first_part(&items[i].2, f)?;
                let r = decomposer.decompose_with(&begun, &self.options)?;
                let query = descriptor(&drawn(set, &r));
                let labels = self.labels_by_weights(&query, &Progress::of(&begun), i, &grid);
                Ok(labels
                    .iter()
                    .map(|l| *l == self.references[i].label)
                    .collect::<Vec<bool>>())
            })
            .collect::<Result<Vec<_>>>()?;
        let mut best = (0, Weights([0.0; 3]));
        for (j, w) in grid.iter().enumerate() {
            let count = right.iter().filter(|r| r[j]).count();
            if count > best.0 {
                best = (count, *w);
            }
        }
        [self.time_weight, self.length_weight, self.pace_weight] = best.1.0;
        Ok(())
    }

    /// For each weights of `grid`, the label of the nearest beginning of a reference other than
    /// `skip` to the descriptor `query` of a demonstration that has come as far as `progress`.
    /// Exact: a beginning's DTW is abandoned only once no weights could choose it.
    fn labels_by_weights(
        &self,
        query: &Curve,
        progress: &Progress,
        skip: usize,
        grid: &[Weights],
    ) -> Vec<&str> {
        let mut best: Vec<(f64, &str)> = vec![(f64::INFINITY, ""); grid.len()];
        for (i, reference) in self.references.iter().enumerate() {
            if i == skip {
                continue;
            }
            for k in (PREFIX_STEP..=DESCRIPTOR_POINTS).step_by(PREFIX_STEP) {
                let terms = terms(progress, reference, k);
                let bound = grid
                    .iter()
                    .zip(&best)
                    .map(|(w, b)| b.0 - w.of(&terms))
                    .fold(f64::NEG_INFINITY, f64::max);
                if bound < 0.0 {
                    continue;
                }
                let d = dtw_within(
                    query,
                    &beginning(&reference.descriptor, k),
                    self.band,
                    bound,
                );
                if !d.is_finite() {
                    continue;
                }
                for (w, b) in grid.iter().zip(best.iter_mut()) {
                    let v = d + w.of(&terms);
                    // Ties go to the earlier reference, as in every search of the model.
                    if v < b.0 {
                        *b = (v, reference.label.as_str());
                    }
                }
            }
        }
        best.into_iter().map(|(_, label)| label).collect()
    }
}
