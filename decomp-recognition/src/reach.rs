//! How far from its class a demonstration may lie and still belong to it: each class's reach,
//! measured on the model's own references, the model's reach (their median), and the score
//! that compares a prediction's distance with it (the threshold of `decomp classify predict
//! --reject-score`).

use std::collections::BTreeMap;

use rayon::prelude::*;

use crate::{Error, Model, Prediction, Result, dtw_within};

/// The reach of every class of a model, and of the model.
///
/// A class's reach r_c is the largest, over its references k, of the distance from k to the
/// nearest other reference of the class (leave-one-out, the same [`crate::dtw`] distance as
/// predictions):
///
/// r_c = max_{k in c} min_{j in c, j != k} d(k, j).
///
/// The model's reach R is the median of r_c over the classes with two references or more (a
/// model without such a class has none: [`Error::NoReach`]). A prediction at distance d has the
/// score s = d / R: s <= 1 when the input is no farther from its nearest reference than the
/// farthest training member of a typical class was from the rest of its class.
///
/// Why one reach for the model rather than each class's own (measured: train on the UCI
/// letters `*_01` to `*_05`, predict `*_06` to `*_10` and the 271 UNIPEN word strokes, minjerk-51):
/// with the class's own reach a score of 1.5 keeps 97 of 100 held-out letters but turns away
/// only 233 of 270 words, as one loose class (a reference far from the rest of its class)
/// reaches far; with the median 1.5 keeps 98 letters and turns away 261 words, as well as
/// the best single distance chosen on the held-out letters themselves (262 words at 97
/// letters). A class with one reference, or with r_c = 0, needs no reach of its own.
///
/// ```
/// use decomp_core::{Options, Trajectory};
/// use decomp_recognition::{Model, Reaches};
/// let set = primitives_minjerk::builtin("minjerk-7")?;
/// let line = |y: f64| Trajectory::from_xy(&[[0.0, 0.0], [1.0, y], [2.0, 0.0]]).unwrap();
/// let items: Vec<_> = [0.1, 0.2, 0.3, -0.1, -0.2, -0.3]
///     .iter()
///     .map(|&y| (format!("{y}"), (if y > 0.0 { "up" } else { "down" }).to_string(), line(y)))
///     .collect();
/// let model = Model::train(&set, &Options::default(), &items)?;
/// let reaches = Reaches::of(&model)?;
/// let p = model.predict(&set, &line(0.25))?;
/// assert_eq!(p.label, "up");
/// assert!(reaches.score(&p) <= 1.0, "a bend like the class's own");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Reaches {
    /// Each class's reach, by label (classes of two references or more).
    by_class: BTreeMap<String, f64>,
    /// The median of the classes' reaches: the model's.
    model: f64,
}

impl Reaches {
    /// The reaches of `model`'s classes (its references compared within each class only: for
    /// classes of m references, m (m - 1) distances, in parallel).
    pub fn of(model: &Model) -> Result<Reaches> {
        let refs = &model.references;
        let nearest_of_class: Vec<Option<f64>> = (0..refs.len())
            .into_par_iter()
            .map(|k| {
                let mut best = f64::INFINITY;
                let mut any = false;
                for (j, other) in refs.iter().enumerate() {
                    if j != k && other.label == refs[k].label {
                        any = true;
                        let d =
                            dtw_within(&refs[k].descriptor, &other.descriptor, model.band, best);
                        best = best.min(d);
                    }
                }
                any.then_some(best)
            })
            .collect();
        let mut own: BTreeMap<String, f64> = BTreeMap::new();
        for (r, d) in refs.iter().zip(&nearest_of_class) {
            if let Some(d) = d {
                let reach = own.entry(r.label.clone()).or_insert(0.0);
                *reach = reach.max(*d);
            }
        }
        if own.is_empty() {
            return Err(Error::NoReach);
        }
        let mut reaches: Vec<f64> = own.values().copied().collect();
        reaches.sort_by(f64::total_cmp);
        let n = reaches.len();
        let model = if n % 2 == 1 {
            reaches[n / 2]
        } else {
            0.5 * (reaches[n / 2 - 1] + reaches[n / 2])
        };
        Ok(Reaches {
            by_class: own,
            model,
        })
    }

    /// The model's reach R: the median of its classes' reaches.
    pub fn model(&self) -> f64 {
        self.model
    }

    /// The reach r_c of class `label` (None for a label the model does not have, or a class of
    /// one reference).
    pub fn of_class(&self, label: &str) -> Option<f64> {
        self.by_class.get(label).copied()
    }

    /// The score of a prediction: its distance over the model's reach (see [`Reaches`]);
    /// when R = 0 (every class's references coincide), 0 at distance 0 and infinite beyond.
    pub fn score(&self, p: &Prediction) -> f64 {
        if self.model > 0.0 {
            p.distance / self.model
        } else if p.distance == 0.0 {
            0.0
        } else {
            f64::INFINITY
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Curve, Reference};

    fn reference(label: &str, y: f64) -> Reference {
        let mut descriptor = Curve::new(3);
        for k in 0..8 {
            let x = k as f64 / 7.0;
            descriptor.push(&[x, y * (3.0 * x).sin(), 0.0]);
        }
        Reference {
            name: format!("{label}{y}"),
            label: label.to_string(),
            descriptor,
            elapsed: Vec::new(),
            path_length: 0.0,
            pace: Vec::new(),
        }
    }

    fn model(refs: Vec<Reference>) -> Model {
        Model {
            version: crate::MODEL_VERSION,
            set: "s".into(),
            options: decomp_core::Options::default(),
            band: 4,
            references: refs,
            time_weight: 0.0,
            length_weight: 0.0,
            pace_weight: 0.0,
        }
    }

    #[test]
    fn a_reach_is_the_farthest_nearest_neighbour_within_the_class() {
        let m = model(vec![
            reference("a", 0.0),
            reference("a", 0.1),
            reference("a", 0.5),
            reference("b", 1.0),
            reference("b", 1.2),
            reference("c", 2.0),
        ]);
        let d = |i: usize, j: usize| {
            crate::dtw(
                &m.references[i].descriptor,
                &m.references[j].descriptor,
                m.band,
            )
        };
        let r = Reaches::of(&m).unwrap();
        // a: nearest neighbours 0.1 (of 0.0 and 0.1) and 0.5 -> 0.1: the largest is 0.5's.
        let a = d(0, 1).max(d(1, 0)).max(d(2, 1).min(d(2, 0)));
        assert!((r.of_class("a").unwrap() - a).abs() < 1e-12);
        assert!((r.of_class("b").unwrap() - d(3, 4)).abs() < 1e-12);
        // c has one reference and no reach; the model's is the median of a's and b's.
        assert_eq!(r.of_class("c"), None);
        let median = 0.5 * (r.of_class("a").unwrap() + r.of_class("b").unwrap());
        assert!((r.model() - median).abs() < 1e-12);
        let p = |label: &str, distance: f64| Prediction {
            label: label.into(),
            distance,
            runner_up: None,
        };
        assert!((r.score(&p("b", 2.0 * median)) - 2.0).abs() < 1e-9);
        assert_eq!(r.score(&p("z", 0.0)), 0.0);
    }

    #[test]
    fn a_model_of_single_references_has_no_reach() {
        let m = model(vec![reference("a", 0.0), reference("b", 1.0)]);
        assert!(matches!(Reaches::of(&m), Err(Error::NoReach)));
    }
}
