//! `decomp.Stream`: a demonstration read while it happens, as `decomp stream` reads it.

use std::sync::Arc;

use decomp_core::{FinalSegment, Sample, Stream as CoreStream, StreamSummary};
use primitives_learned::BoxedSet;
use pyo3::prelude::*;
use pyo3::types::PyDict;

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
#[pyclass(module = "decomp", name = "Stream")]
pub struct Stream {
    inner: Option<CoreStream<Arc<BoxedSet>>>,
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
    #[pyo3(signature = (set = None, strategy = None, *, allow_plugins = false, **options))]
    fn new(
        set: Option<&Bound<'_, PyAny>>,
        strategy: Option<&str>,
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
        let inner = CoreStream::new(handle.shared(), o).map_err(error)?;
        Ok(Stream { inner: Some(inner) })
    }

    /// Adds samples, an `(n, D)` array-like (a single sample may be a 1-D array of its D
    /// coordinates), with `times` (n seconds) and `orientations` (an `(n, 4)` array) when the
    /// stream has them; returns the segments that became final.
    #[pyo3(signature = (points, *, times = None, orientations = None))]
    fn push<'py>(
        &mut self,
        py: Python<'py>,
        points: &Bound<'py, PyAny>,
        times: Option<Vec<f64>>,
        orientations: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let stream = self.inner.as_mut().ok_or_else(closed)?;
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
            out.extend(stream.push(&s).map_err(error)?);
        }
        segments(py, &out)
    }

    /// Ends the current stroke (a pen lift); returns its remaining segments.
    fn end_stroke<'py>(&mut self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let stream = self.inner.as_mut().ok_or_else(closed)?;
        let out = stream.end_stroke().map_err(error)?;
        segments(py, &out)
    }

    /// Ends the stream: the remaining segments and what was read.
    #[allow(clippy::type_complexity)]
    fn finish<'py>(
        &mut self,
        py: Python<'py>,
    ) -> PyResult<(Vec<Bound<'py, PyAny>>, Bound<'py, PyDict>)> {
        let stream = self.inner.take().ok_or_else(closed)?;
        let (rest, s) = stream.finish().map_err(error)?;
        Ok((segments(py, &rest)?, summary(py, &s)?))
    }

    /// Samples read so far.
    #[getter]
    fn samples(&self) -> PyResult<usize> {
        Ok(self.inner.as_ref().ok_or_else(closed)?.samples())
    }
}
