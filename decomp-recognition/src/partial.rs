//! Early recognition: a demonstration labelled from its beginning, compared with the
//! beginnings of the references (issue 27).
//!
//! A beginning of reference r is its descriptor cut after k of its points (k a multiple of
//! [`PREFIX_STEP`]) and made a descriptor again, b(r, k). A partial demonstration q of n samples,
//! whose reading so far draws the descriptor d(q), is at distance
//!
//! D(q, r) = min over k of [ DTW(d(q), b(r, k)) + w ln^2(n / e(r, k)) ]
//!
//! from r, where e(r, k) is the number of samples r's reading had drawn on reaching its k-th
//! descriptor point ([`Reference::elapsed`]) and w the model's [`Model::time_weight`]. The first
//! term compares shapes; the second, the clock, says how plausible it is that a movement of the
//! reference's class is that far along after n samples: without it a finished `c` is the
//! beginning of a `d`, and the first half of a `g` a finished `a`. w is chosen when the model is
//! trained, by leave-one-out over the references' own beginnings (docs/algorithm.md, Section 19).

use decomp_core::{Decomposer, PrimitiveSource, Trajectory};
use rayon::prelude::*;

use crate::descriptor::resample_values_by_arc_length;
use crate::{
    Curve, DESCRIPTOR_POINTS, Error, Model, Prediction, Reference, Result, descriptor, drawn,
    dtw_within,
};

/// The beginnings of a reference that a partial demonstration is compared with: its descriptor
/// cut after k of its points, k = `PREFIX_STEP`, 2 `PREFIX_STEP`, ..., [`DESCRIPTOR_POINTS`].
pub const PREFIX_STEP: usize = 4;

/// The weights of the clock a model chooses among at training ([`Model::time_weight`]).
pub const TIME_WEIGHTS: [f64; 9] = [0.0, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0];

/// The fractions of each reference's samples whose beginnings choose the clock's weight.
const FIT_FRACTIONS: [f64; 4] = [0.3, 0.5, 0.7, 1.0];

/// At most this many references are cut into beginnings to choose the clock's weight (evenly
/// spaced through the model), which bounds training time on large corpora.
const FIT_REFERENCES: usize = 128;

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

/// For each of [`DESCRIPTOR_POINTS`] points uniform in arc length along the demonstration
/// `t`, how many of its samples lead up to it (from 1; fractions between samples):
/// [`Reference::elapsed`], the descriptor's k-th point taken to be reached when the
/// demonstration has covered the same share of its path. Measured on the samples rather than
/// on the reproduction, whose primitives may pair samples by arc length (a segment's last,
/// still samples all on its end) and then reach the end before the samples do.
pub(crate) fn elapsed(t: &Trajectory) -> Vec<f64> {
    let samples: Vec<f64> = (1..=t.len()).map(|k| k as f64).collect();
    resample_values_by_arc_length(&Curve::of_trajectory(t), &samples, DESCRIPTOR_POINTS)
}

/// The samples of `t` up to the last one that moved (differs from the one before): the clock
/// of a partial demonstration, which, like [`Reference::elapsed`], stops when its path does
/// (what [`Model::predict_partial_with`] passes to [`Model::nearest_partial`]).
///
/// ```
/// use decomp_core::Trajectory;
/// let t = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 0.0], [2.0, 0.0]])?;
/// assert_eq!(decomp_recognition::moving_samples(&t), 3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn moving_samples(t: &Trajectory) -> usize {
    (1..t.len())
        .rev()
        .find(|&k| t.sample(k) != t.sample(k - 1))
        .map_or(1, |k| k + 1)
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

/// The clock's term without its weight: ln^2(n / e), 0 when either is unknown.
fn clock(samples: f64, elapsed: Option<&f64>) -> f64 {
    match elapsed {
        Some(&e) if e > 0.0 && samples > 0.0 => (samples / e).ln().powi(2),
        _ => 0.0,
    }
}

impl Model {
    /// The label of a demonstration seen in part, `samples` samples long, from `drawn`, the
    /// curve its reading has drawn so far ([`crate::drawn`]): the reference of least distance
    /// D(q, r) = min over k of [ DTW(d(q), b(r, k)) + w ln^2(samples / e(r, k)) ], where b(r, k)
    /// is the reference's descriptor cut after k of its points (k a multiple of
    /// [`PREFIX_STEP`]) and made a descriptor again, e(r, k) the samples its reading had drawn
    /// there ([`Reference::elapsed`]) and w the [`Model::time_weight`]. The query need not say
    /// how much of the movement it is (docs/algorithm.md, Section 19, measures it).
    ///
    /// ```
    /// use decomp_core::{Decomposer, Options, Trajectory};
    /// use decomp_recognition::{Model, drawn};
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
    /// assert_eq!(model.nearest_partial(&drawn(&set, &r), begun.len())?.label, "L");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn nearest_partial(&self, drawn: &Curve, samples: usize) -> Result<Prediction> {
        self.partial_search(drawn, samples, None)
    }

    /// The label of the first `fraction` (0 < fraction <= 1) of `trajectory`'s samples (at
    /// least two): that beginning decomposed with `decomposer` (of the model's set) under the
    /// model's options, and its drawn curve judged by [`Model::nearest_partial`], its length
    /// counted to its last sample that moved. How early a
    /// movement can be recognised (`decomp classify predict --partial F`).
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
        self.partial_search(&drawn(set, &r), moving_samples(&begun), skip)
    }

    /// [`Model::nearest_partial`] among all references but reference `index` (leave-one-out).
    pub fn nearest_partial_excluding(
        &self,
        drawn: &Curve,
        samples: usize,
        index: usize,
    ) -> Result<Prediction> {
        self.partial_search(drawn, samples, Some(index))
    }

    fn partial_search(
        &self,
        drawn: &Curve,
        samples: usize,
        skip: Option<usize>,
    ) -> Result<Prediction> {
        let query = descriptor(drawn);
        let (n, w) = (samples as f64, self.time_weight);
        self.search_by(&query, skip, |reference, bound| {
            let mut best = f64::INFINITY;
            for k in (PREFIX_STEP..=DESCRIPTOR_POINTS).step_by(PREFIX_STEP) {
                let penalty = w * clock(n, reference.elapsed.get(k - 1));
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

    /// The clock's weight ([`Model::time_weight`]) that labels most beginnings of the
    /// references right: each of up to [`FIT_REFERENCES`] references cut to its first 30, 50,
    /// 70 and 100 % of samples, decomposed, and labelled by the other references under each
    /// weight of [`TIME_WEIGHTS`]; ties go to the smaller weight. 0 with one class.
    pub(crate) fn fit_time_weight<S: PrimitiveSource + Sync + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        items: &[(String, String, Trajectory)],
    ) -> Result<f64> {
        let first = self.references.first().map(|r| r.label.as_str());
        if self
            .references
            .iter()
            .all(|r| Some(r.label.as_str()) == first)
        {
            return Ok(0.0);
        }
        let set = decomposer.source();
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
                let samples = moving_samples(&begun) as f64;
                Ok(self.labels_by_weight(&descriptor(&drawn(set, &r)), samples, i))
            })
            .collect::<Result<Vec<_>>>()?;
        let mut best = (0, 0.0);
        for (j, &w) in TIME_WEIGHTS.iter().enumerate() {
            let count = right
                .iter()
                .zip(&cases)
                .filter(|(labels, (i, _))| labels[j] == self.references[*i].label)
                .count();
            if count > best.0 {
                best = (count, w);
            }
        }
        Ok(best.1)
    }

    /// For each weight of [`TIME_WEIGHTS`], the label of the nearest beginning of a reference
    /// other than `skip` to the descriptor `query` of `samples` samples. Exact: a beginning's
    /// DTW is abandoned only once no weight could choose it.
    fn labels_by_weight(&self, query: &Curve, samples: f64, skip: usize) -> Vec<&str> {
        let mut best: Vec<(f64, &str)> = vec![(f64::INFINITY, ""); TIME_WEIGHTS.len()];
        for (i, reference) in self.references.iter().enumerate() {
            if i == skip {
                continue;
            }
            self.beginnings_against(reference, query, samples, &mut best);
        }
        best.into_iter().map(|(_, label)| label).collect()
    }

    fn beginnings_against<'a>(
        &self,
        reference: &'a Reference,
        query: &Curve,
        samples: f64,
        best: &mut [(f64, &'a str)],
    ) {
        for k in (PREFIX_STEP..=DESCRIPTOR_POINTS).step_by(PREFIX_STEP) {
            let c = clock(samples, reference.elapsed.get(k - 1));
            let bound = TIME_WEIGHTS
                .iter()
                .zip(best.iter())
                .map(|(w, b)| b.0 - w * c)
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
            for (w, b) in TIME_WEIGHTS.iter().zip(best.iter_mut()) {
                let v = d + w * c;
                // Ties go to the earlier reference, as in every search of the model.
                if v < b.0 {
                    *b = (v, reference.label.as_str());
                }
            }
        }
    }
}
