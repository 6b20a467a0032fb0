//! Recognition from Python: a classifier trained on labelled demonstrations that labels new
//! ones from their decompositions alone (`decomp_recognition::Model`, the model `decomp classify`
//! writes and reads, so models pass between the two).

use decomp_recognition::Model;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::options::solver_options;
use crate::points::{trajectories, trajectory};
use crate::set::{Handle, set_of};
use crate::{DecompError, error, pool};

/// The label a `Classifier` gives a demonstration.
#[pyclass(module = "decomp", name = "Prediction", frozen, get_all)]
#[derive(Clone)]
pub struct Prediction {
    /// The nearest reference's class.
    label: String,
    /// Its distance (dynamic time warping of the shapes the decompositions draw).
    distance: f64,
    /// The nearest other class, if the model has another class.
    runner_up: Option<String>,
    /// Its distance.
    runner_up_distance: Option<f64>,
}

#[pymethods]
impl Prediction {
    fn __repr__(&self) -> String {
        match (&self.runner_up, self.runner_up_distance) {
            (Some(r), Some(d)) => format!(
                "<decomp.Prediction {:?} at {:.4} (next {r:?} at {d:.4})>",
                self.label, self.distance
            ),
            _ => format!(
                "<decomp.Prediction {:?} at {:.4}>",
                self.label, self.distance
            ),
        }
    }
}

impl From<decomp_recognition::Prediction> for Prediction {
    fn from(p: decomp_recognition::Prediction) -> Self {
        let (runner_up, runner_up_distance) = p.runner_up.unzip();
        Prediction {
            label: p.label,
            distance: p.distance,
            runner_up,
            runner_up_distance,
        }
    }
}

/// A classifier: labelled demonstrations decomposed with one set, each kept as the shape its
/// symbols draw (each segment's primitive placed by its transform, never the raw samples); a
/// new demonstration is decomposed the same way and labelled by the nearest shape.
///
/// The same model as `decomp classify train` writes: `to_json` and `from_json` pass it to and
/// from the command line.
#[pyclass(module = "decomp", name = "Classifier", frozen)]
pub struct Classifier {
    pub(crate) model: Model,
    set: Handle,
    /// The `set` it was trained or read with (None: the default, or the model's own name),
    /// and whether plugins were allowed: what pickling needs to find the set again.
    set_arg: Option<Py<PyAny>>,
    allow_plugins: bool,
}

impl Classifier {
    fn label_all(
        &self,
        py: Python<'_>,
        demonstrations: &Bound<'_, PyAny>,
        jobs: Option<usize>,
    ) -> PyResult<Vec<Prediction>> {
        let trajectories = trajectories(demonstrations)?;
        let decomposer = self.set.decomposer()?;
        let pool = pool(jobs)?;
        let found = py.detach(|| {
            pool.install(|| {
                trajectories
                    .par_iter()
                    .enumerate()
                    .map(|(k, t)| {
                        self.model
                            .predict_with(&decomposer, t)
                            .map_err(|e| format!("demonstration {k}: {e}"))
                    })
                    .collect::<Vec<_>>()
            })
        });
        found
            .into_iter()
            .map(|p| p.map(Prediction::from).map_err(DecompError::new_err))
            .collect()
    }
}

#[pymethods]
impl Classifier {
    /// Trains a classifier on labelled demonstrations, as ``decomp classify train`` does.
    ///
    /// Each demonstration is decomposed with ``set`` and the solver options; the model keeps the
    /// shape its symbols draw. The model is the same whatever ``jobs`` is.
    ///
    /// Parameters
    /// ----------
    /// demonstrations : sequence of array_like or Demonstration
    ///     ``(n, D)`` arrays (or one-stroke demonstrations), one per labelled example.
    /// labels : sequence of str
    ///     One non-empty label per demonstration.
    /// set, strategy, allow_plugins, **options
    ///     As for ``decompose``.
    /// jobs : int, optional
    ///     Worker threads (default: one per core), with the GIL released.
    ///
    /// Returns
    /// -------
    /// Classifier
    #[staticmethod]
    #[pyo3(signature = (demonstrations, labels, set = None, strategy = None, *, jobs = None, allow_plugins = false, **options))]
    #[allow(clippy::too_many_arguments)]
    fn train(
        py: Python<'_>,
        demonstrations: &Bound<'_, PyAny>,
        labels: Vec<String>,
        set: Option<&Bound<'_, PyAny>>,
        strategy: Option<&str>,
        jobs: Option<usize>,
        allow_plugins: bool,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Classifier> {
        let set_arg = set;
        let handle = set_of(set, allow_plugins)?;
        let o = solver_options(strategy, options)?;
        let trajectories = trajectories(demonstrations)?;
        if labels.len() != trajectories.len() {
            return Err(error(format!(
                "{} demonstrations but {} labels",
                trajectories.len(),
                labels.len()
            )));
        }
        let items: Vec<(String, String, decomp_core::Trajectory)> = trajectories
            .into_iter()
            .zip(labels)
            .enumerate()
            .map(|(k, (t, l))| (format!("demonstration {k}"), l, t))
            .collect();
        let decomposer = handle.decomposer()?;
        let pool = pool(jobs)?;
        let model = py
            .detach(|| pool.install(|| Model::train_with(&decomposer, &o, &items)))
            .map_err(error)?;
        drop(decomposer);
        Ok(Classifier {
            model,
            set: handle,
            set_arg: set_arg.map(|s| s.clone().unbind()),
            allow_plugins,
        })
    }

    /// Reads a model written by ``to_json`` or ``decomp classify train``.
    ///
    /// Parameters
    /// ----------
    /// text : str
    ///     The model's JSON.
    /// set : Set, str or path, optional
    ///     The model's set when it is a set file (default: found by the name the model holds); a set
    ///     of another name is refused.
    /// allow_plugins : bool, default False
    ///     Whether the set file may load a plugin library.
    ///
    /// Returns
    /// -------
    /// Classifier
    #[staticmethod]
    #[pyo3(signature = (text, set = None, allow_plugins = false))]
    fn from_json(
        py: Python<'_>,
        text: &str,
        set: Option<&Bound<'_, PyAny>>,
        allow_plugins: bool,
    ) -> PyResult<Classifier> {
        let model = Model::from_json(text).map_err(error)?;
        let handle = match set {
            Some(s) => set_of(Some(s), allow_plugins)?,
            None => set_of(
                Some(pyo3::types::PyString::new(py, &model.set).as_any()),
                allow_plugins,
            )?,
        };
        if handle.name() != model.set {
            return Err(error(format!(
                "the model was trained with set `{}`, not `{}`",
                model.set,
                handle.name()
            )));
        }
        Ok(Classifier {
            model,
            set: handle,
            set_arg: set.map(|s| s.clone().unbind()),
            allow_plugins,
        })
    }

    /// Labels one demonstration.
    ///
    /// Parameters
    /// ----------
    /// points : array_like of shape (n, D), or Demonstration of one stroke
    ///
    /// Returns
    /// -------
    /// Prediction
    ///     The nearest reference's label and distance, and the nearest other class's.
    fn predict(&self, py: Python<'_>, points: &Bound<'_, PyAny>) -> PyResult<Prediction> {
        let t = trajectory(points)?;
        let decomposer = self.set.decomposer()?;
        let p = py
            .detach(|| self.model.predict_with(&decomposer, &t))
            .map_err(error)?;
        Ok(p.into())
    }

    /// Labels a list of demonstrations in parallel, with the GIL released.
    ///
    /// Parameters
    /// ----------
    /// demonstrations : sequence of array_like or Demonstration
    /// jobs : int, optional
    ///     Worker threads (default: one per core); the labels are the same whatever it is.
    ///
    /// Returns
    /// -------
    /// list of Prediction
    ///     In the order of the inputs.
    #[pyo3(signature = (demonstrations, *, jobs = None))]
    fn predict_many(
        &self,
        py: Python<'_>,
        demonstrations: &Bound<'_, PyAny>,
        jobs: Option<usize>,
    ) -> PyResult<Vec<Prediction>> {
        self.label_all(py, demonstrations, jobs)
    }

    /// The classes, sorted.
    #[getter]
    fn labels(&self) -> Vec<String> {
        let mut l: Vec<String> = self
            .model
            .references
            .iter()
            .map(|r| r.label.clone())
            .collect();
        l.sort_unstable();
        l.dedup();
        l
    }

    /// The name of the set the model decomposes with.
    #[getter]
    fn set_name(&self) -> String {
        self.model.set.clone()
    }

    /// References (labelled demonstrations) in the model.
    fn __len__(&self) -> usize {
        self.model.references.len()
    }

    /// The model as the JSON `decomp classify` reads.
    fn to_json(&self) -> String {
        self.model.to_json()
    }

    fn __repr__(&self) -> String {
        format!(
            "<decomp.Classifier {} references of {} classes, set {}>",
            self.model.references.len(),
            self.labels().len(),
            self.model.set
        )
    }

    /// Pickled as its JSON and the set it was given.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let c = slf.get();
        let from_json = py
            .import("decomp")?
            .getattr("Classifier")?
            .getattr("from_json")?;
        let set = c.set_arg.as_ref().map(|s| s.clone_ref(py));
        Ok((
            from_json,
            (c.model.to_json(), set, c.allow_plugins)
                .into_pyobject(py)?
                .into_any(),
        ))
    }
}
