//! Primitive sets from Python: by name or RON file, shared by reference between calls.

use std::sync::Arc;

use decomp_core::{Decomposer, PrimitiveSource};
use numpy::{PyArray2, PyArrayMethods};
use primitives_learned::{BoxedSet, Registry};
use pyo3::prelude::*;

use crate::error;

/// A primitive set: its name, precision (the brush as a fraction of the drawing area), its
/// primitives' names, and samples of each primitive in its chord frame (from (0, 0) to (1, 0)).
#[pyclass(module = "decomp", name = "Set", frozen)]
pub struct Set {
    pub(crate) inner: Arc<BoxedSet>,
    /// What it was loaded from (for `repr` and pickling).
    pub(crate) source: (String, bool),
}

impl Set {
    /// Loads a built-in set or a set file.
    pub(crate) fn load(name: &str, allow_plugins: bool) -> PyResult<Set> {
        let set = Registry::new()
            .allow_plugins(allow_plugins)
            .resolve(name)
            .map_err(error)?;
        Ok(Set {
            inner: Arc::new(set),
            source: (name.to_string(), allow_plugins),
        })
    }
}

#[pymethods]
impl Set {
    /// The set's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// Brush width as a fraction of the drawing area's shortest side.
    #[getter]
    fn precision(&self) -> f64 {
        self.inner.precision()
    }

    /// The primitives' names, in index order.
    #[getter]
    fn names(&self) -> Vec<String> {
        (0..self.inner.len())
            .map(|i| self.inner.primitive_name(i).to_string())
            .collect()
    }

    /// Dimension of the primitives (2 or 3).
    #[getter]
    fn dim(&self) -> usize {
        self.inner.dim()
    }

    /// Whether mirror images about the chord are members too.
    #[getter]
    fn mirror(&self) -> bool {
        self.inner.allows_mirror()
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    /// `n` points of primitive `index` at uniform normalised time, as an `(n, dim)` array.
    #[pyo3(signature = (index, n = 101))]
    fn sample<'py>(
        &self,
        py: Python<'py>,
        index: usize,
        n: usize,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        if index >= self.inner.len() {
            return Err(error(format!(
                "primitive {index} does not exist: the set has {}",
                self.inner.len()
            )));
        }
        if n < 2 {
            return Err(error("sample at least 2 points"));
        }
        let dim = self.inner.dim();
        let rows: Vec<Vec<f64>> = self
            .inner
            .sample(index, n)
            .iter()
            .map(|p| p.as_slice()[..dim].to_vec())
            .collect();
        let array = PyArray2::from_vec2(py, &rows).map_err(error)?;
        array.readonly();
        Ok(array)
    }

    fn __repr__(&self) -> String {
        format!(
            "<decomp.Set {} ({} primitives, precision {})>",
            self.inner.name(),
            self.inner.len(),
            self.inner.precision()
        )
    }

    /// Pickled as what it was loaded from, and loaded again when unpickled.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, bool))> {
        let load = slf.py().import("decomp")?.getattr("load_set")?;
        Ok((load, slf.get().source.clone()))
    }
}

/// The set a call names: a `Set`, a name or a path (default `minjerk-51`).
pub(crate) fn set_of(
    set: Option<&Bound<'_, PyAny>>,
    allow_plugins: bool,
) -> PyResult<Arc<BoxedSet>> {
    match set {
        None => Ok(Set::load("minjerk-51", allow_plugins)?.inner),
        Some(s) => {
            if let Ok(set) = s.cast::<Set>() {
                return Ok(set.get().inner.clone());
            }
            let name: String = s.extract().map_err(|_| {
                error("set must be a decomp.Set, a set's name or a RON file's path")
            })?;
            Ok(Set::load(&name, allow_plugins)?.inner)
        }
    }
}

/// A decomposer for `set` (its tables built now).
pub(crate) fn decomposer(set: &BoxedSet) -> PyResult<Decomposer<'_, BoxedSet>> {
    Decomposer::new(set).map_err(|e| error(format!("set {}: {e}", set.name())))
}
