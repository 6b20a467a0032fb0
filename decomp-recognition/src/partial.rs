//! Early recognition: a demonstration labelled from its beginning, compared with the
//! beginnings of the references (issue 27).

use decomp_core::{Decomposer, PrimitiveSource, Trajectory};

use crate::{
    Curve, DESCRIPTOR_POINTS, Error, Model, Prediction, Result, descriptor, drawn, dtw_within,
};

/// The beginnings of a reference that a partial demonstration is compared with: its descriptor
/// cut after k of its points, k = `PREFIX_STEP`, 2 `PREFIX_STEP`, ..., [`DESCRIPTOR_POINTS`].
pub const PREFIX_STEP: usize = 4;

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

impl Model {
    /// The label of a demonstration seen in part, from `drawn`, the curve its reading has drawn
    /// so far ([`crate::drawn`]), against the beginning of every reference that fits it best:
    /// the reference's descriptor cut after k of its points (k a multiple of [`PREFIX_STEP`]),
    /// made a descriptor again, compared with `drawn`'s descriptor by DTW as [`Model::nearest`]
    /// compares whole ones. A reference's distance is its least over k, so the query need not
    /// say how much of the movement it is (docs/algorithm.md, Section 19, measures it).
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
    /// assert_eq!(model.nearest_partial(&drawn(&set, &r))?.label, "L");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn nearest_partial(&self, drawn: &Curve) -> Result<Prediction> {
        self.partial_search(drawn, None)
    }

    /// The label of the first `fraction` (0 < fraction <= 1) of `trajectory`'s samples (at
    /// least two): that beginning decomposed with `decomposer` (of the model's set) under the
    /// model's options, and its drawn curve judged by [`Model::nearest_partial`]. How early a
    /// movement can be recognised (`decomp classify predict --partial F`).
    pub fn predict_partial_with<S: PrimitiveSource + ?Sized>(
        &self,
        decomposer: &Decomposer<'_, S>,
        trajectory: &Trajectory,
        fraction: f64,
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
        let n = ((fraction * trajectory.len() as f64).ceil() as usize).clamp(2, trajectory.len());
        let begun = trajectory.part(0..n)?;
        let r = decomposer.decompose_with(&begun, &self.options)?;
        self.nearest_partial(&drawn(set, &r))
    }

    /// [`Model::nearest_partial`] among all references but reference `index` (leave-one-out).
    pub fn nearest_partial_excluding(&self, drawn: &Curve, index: usize) -> Result<Prediction> {
        self.partial_search(drawn, Some(index))
    }

    fn partial_search(&self, drawn: &Curve, skip: Option<usize>) -> Result<Prediction> {
        let query = descriptor(drawn);
        self.search_by(&query, skip, |reference, bound| {
            let mut best = f64::INFINITY;
            for k in (PREFIX_STEP..=DESCRIPTOR_POINTS).step_by(PREFIX_STEP) {
                let b = beginning(&reference.descriptor, k);
                best = best.min(dtw_within(&query, &b, self.band, bound.min(best)));
            }
            best
        })
    }
}
