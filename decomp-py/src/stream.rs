//! `decomp.Stream`: a demonstration read while it happens, as `decomp stream` reads it.

use std::sync::Arc;

use decomp_core::PrimitiveSource;
use decomp_core::{FinalSegment, Sample, Stream as CoreStream, StreamSummary};
use decomp_recognition::{Model, StreamLabels};
use primitives_learned::BoxedSet;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::classify::Classifier;

use crate::options::solver_options;
use crate::points::{trajectory, with_orientations};
use crate::set::set_of;
use crate::{DecompError, error};

/// A decomposer fed samples as they arrive: `push` an `(n, D)` array (one sample or many; with
/// `times` and `orientations` when the stream has them) and get back the segments that became
/// final, each a dict with the fields of a result's segment, `stroke` and `final_at` (the
/// samples read when it was written), as `decomp stream` writes them. `end_stroke()` ends a
/// stroke (a pen lift); `finish()` returns the rest and what was read
/// (`{"samples", "segments", "movements", "strokes", "max_error", "rmse", "brush", "noise"}`).
/// The brush must be given, `drawing_area=` or `brush=`: a stream's extent is not known while
/// it is read. Every other keyword is a solver option, as for `decompose`.
///
/// With `model=` (a `Classifier`, or the path of a model `decomp classify train` wrote, of the
/// stream's set) the lists also hold label dicts, `{"label", "at", "distance", "runner_up",
/// "runner_up_distance"}`, where `decomp stream --model` writes label lines: each time segments
/// become final or the label of the reading so far changes, and, from `finish()`, the label of
/// the whole reading with `"final": True`.
#[pyclass(module = "decomp", name = "Stream")]
pub struct Stream {
    inner: Option<CoreStream<Arc<BoxedSet>>>,
    set: Arc<BoxedSet>,
    labels: Option<StreamLabels>,
}

/// The model `model=` names: a `Classifier`, or a model file's path.
fn model_of(model: &Bound<'_, PyAny>) -> PyResult<Model> {
    if let Ok(c) = model.cast::<Classifier>() {
        return Ok(c.get().model.clone());
    }
    let path: std::path::PathBuf = model
        .extract()
        .map_err(|_| DecompError::new_err("model= is a Classifier or the path of a model file"))?;
    let text = std::fs::read_to_string(&path)
        .map_err(|e| DecompError::new_err(format!("{}: {e}", path.display())))?;
    Model::from_json(&text).map_err(|e| DecompError::new_err(format!("{}: {e}", path.display())))
}

/// A label line as a dict.
fn label<'py>(py: Python<'py>, line: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?
        .call_method1("loads", (line.to_string(),))
}

impl Stream {
    /// The segments that became final, as dicts, followed by the label they bring (if any).
    fn lines<'py>(
        &mut self,
        py: Python<'py>,
        finals: &[FinalSegment],
        at: usize,
        out: &mut Vec<Bound<'py, PyAny>>,
    ) -> PyResult<()> {
        out.extend(segments(py, finals)?);
        if let Some(labels) = self.labels.as_mut() {
            // While the stream is open, the reading so far; once it has finished, the rest.
            let said = match self.inner.as_ref() {
                Some(stream) => labels.update(stream, finals),
                None => labels.finished(&*self.set, finals),
            };
            if let Some(p) = said.map_err(error)? {
                out.push(label(py, &p.stream_line(at, false))?);
            }
        }
        Ok(())
    }
}

fn closed() -> PyErr {
    DecompError::new_err("the stream has finished")
}

/// A final segment as the dict `decomp stream` writes as a line.
fn segment<'py>(py: Python<'py>, s: &FinalSegment) -> PyResult<Bound<'py, PyAny>> {
    let mut v = serde_json::to_value(&s.record).map_err(error)?;
    if let Some(o) = v.as_object_mut() {
        o.insert("stroke".into(), s.stroke.into());
        o.insert("final_at".into(), s.final_at.into());
    }
    py.import("json")?.call_method1("loads", (v.to_string(),))
}

fn segments<'py>(py: Python<'py>, list: &[FinalSegment]) -> PyResult<Vec<Bound<'py, PyAny>>> {
    list.iter().map(|s| segment(py, s)).collect()
}

fn summary<'py>(py: Python<'py>, s: &StreamSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("samples", s.samples)?;
    d.set_item("segments", s.segments)?;
    d.set_item("movements", s.movements)?;
    d.set_item("strokes", s.strokes)?;
    d.set_item("max_error", s.max_error)?;
    d.set_item("rmse", s.rmse)?;
    d.set_item("brush", s.brush)?;
    d.set_item("noise", s.noise)?;
    Ok(d)
}

#[pymethods]
impl Stream {
    #[new]
    #[pyo3(signature = (set = None, strategy = None, *, model = None, allow_plugins = false, **options))]
    fn new(
        set: Option<&Bound<'_, PyAny>>,
        strategy: Option<&str>,
        model: Option<&Bound<'_, PyAny>>,
        allow_plugins: bool,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let handle = set_of(set, allow_plugins)?;
        let o = solver_options(strategy, options)?;
        if !matches!(
            o.brush,
            decomp_core::Brush::Width(_) | decomp_core::Brush::DrawingArea(_)
        ) {
            return Err(DecompError::new_err(
                "a stream needs drawing_area= or brush=: its extent is not known while it is read",
            ));
        }
        let set = handle.shared();
        let labels = match model {
            None => None,
            Some(m) => {
                let model = model_of(m)?;
                if model.set != set.name() {
                    return Err(DecompError::new_err(format!(
                        "the model reads demonstrations with set `{}`, the stream's is `{}`",
                        model.set,
                        set.name()
                    )));
                }
                Some(StreamLabels::new(model))
            }
        };
        let inner = CoreStream::new(set.clone(), o).map_err(error)?;
        Ok(Stream {
            inner: Some(inner),
            set,
            labels,
        })
    }

    /// Adds samples as they arrive.
    ///
    /// Parameters
    /// ----------
    /// points : array_like of shape (n, D) or (D,)
    ///     One sample or many.
    /// times : array_like of shape (n,), optional
    ///     Their time stamps, seconds, when the stream has them.
    /// orientations : array_like of shape (n, 4), optional
    ///     Their quaternions ``[x, y, z, w]``, for a pose stream.
    ///
    /// Returns
    /// -------
    /// list of dict
    ///     The segments that became final (and label dicts with ``model=``).
    #[pyo3(signature = (points, *, times = None, orientations = None))]
    fn push<'py>(
        &mut self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        times: Option<Vec<f64>>,
        orientations: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Vec<Bound<'py, PyAny>>> {
        self.inner.as_ref().ok_or_else(closed)?;
        let np = py.import("numpy")?;
        let rows = np.call_method1("atleast_2d", (points,))?;
        let one = |rows: &Bound<'py, PyAny>| -> PyResult<decomp_core::Trajectory> {
            // A trajectory needs two samples: a lone sample is read beside a copy of itself.
            let n: usize = rows.getattr("shape")?.get_item(0)?.extract()?;
            if n == 1 {
                let doubled = np.call_method1("repeat", (rows, 2, 0))?;
                return trajectory(&doubled);
            }
            trajectory(rows)
        };
        let t = one(&rows)?;
        let n: usize = rows.getattr("shape")?.get_item(0)?.extract()?;
        let t = match orientations {
            Some(q) => {
                let q = np.call_method1("atleast_2d", (q,))?;
                let q = if n == 1 {
                    np.call_method1("repeat", (q, 2, 0))?
                } else {
                    q
                };
                with_orientations(t, &q)?
            }
            None => t,
        };
        if let Some(times) = &times
            && times.len() != n
        {
            return Err(error(format!("{} times for {n} samples", times.len())));
        }
        let orientation = t.orientations().cloned();
        let mut out = Vec::new();
        for k in 0..n {
            let mut s = Sample::at(t.sample(k));
            if let Some(times) = &times {
                s = s.timed(times[k]);
            }
            if let Some(o) = &orientation {
                s = s.oriented(o.get(k));
            }
            let stream = self.inner.as_mut().ok_or_else(closed)?;
            let finals = stream.push(&s).map_err(error)?;
            if let Some(labels) = self.labels.as_mut() {
                labels.observe(t.sample(k));
            }
            let at = stream.samples();
            self.lines(py, &finals, at, &mut out)?;
        }
        Ok(out)
    }

    /// Ends the current stroke (a pen lift); returns its remaining segments.
    fn end_stroke<'py>(&mut self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let stream = self.inner.as_mut().ok_or_else(closed)?;
        let finals = stream.end_stroke().map_err(error)?;
        let at = stream.samples();
        let mut out = Vec::new();
        self.lines(py, &finals, at, &mut out)?;
        Ok(out)
    }

    /// Ends the stream: the remaining segments and what was read.
    #[allow(clippy::type_complexity)]
    fn finish<'py>(
        &mut self,
        py: Python<'py>,
    ) -> PyResult<(Vec<Bound<'py, PyAny>>, Bound<'py, PyDict>)> {
        let stream = self.inner.take().ok_or_else(closed)?;
        let (rest, s) = stream.finish().map_err(error)?;
        let mut out = Vec::new();
        self.lines(py, &rest, s.samples, &mut out)?;
        if let Some(labels) = &self.labels
            && let Some(p) = labels.last().map_err(error)?
        {
            out.push(label(py, &p.stream_line(s.samples, true))?);
        }
        Ok((out, summary(py, &s)?))
    }

    /// Samples read so far.
    #[getter]
    fn samples(&self) -> PyResult<usize> {
        Ok(self.inner.as_ref().ok_or_else(closed)?.samples())
    }
}
