//! Primitive sets from Python: by name or RON file, shared by reference between calls.

use std::sync::{Arc, Mutex, OnceLock};

use decomp_core::{Decomposer, PrimitiveSource, Tables};
use numpy::{PyArray2, PyArrayMethods};
use primitives_learned::{BoxedSet, Registry};
use pyo3::prelude::*;

use crate::error;

/// A primitive set: its name, precision (the brush as a fraction of the drawing area), its
/// primitives' names, and samples of each primitive in its chord frame (from (0, 0) to (1, 0)).
#[pyclass(module = "decomp", name = "Set", frozen)]
pub struct Set {
    pub(crate) inner: Arc<BoxedSet>,
    /// Its tables, built by the first decomposition and shared by the later ones.
    tables: Arc<OnceLock<Tables>>,
    /// What it was made from (for pickling).
    source: Source,
}

/// Where a [`Set`] came from.
enum Source {
    /// A built-in name or a set file, and whether plugins were allowed.
    Loaded(String, bool),
    /// A `decomp.PrimitiveSet` written in Python, tabulated.
    Python(Py<PyAny>),
    /// A set file's text (a learned repertoire, or `Set.from_ron`), and whether plugins were
    /// allowed.
    Ron(String, bool),
}

/// The registry as Python uses it: plugins as the caller said, and a `UserWarning` for each set
/// file written in an older dialect (it reads as before; `decomp sets convert` rewrites it).
fn registry(allow_plugins: bool) -> Registry {
    Registry::new()
        .allow_plugins(allow_plugins)
        .on_note(|note| {
            Python::attach(|py| {
                let message = std::ffi::CString::new(note.to_string()).unwrap_or_default();
                let category = py.get_type::<pyo3::exceptions::PyUserWarning>();
                // A warning filter set to "error" raises; the set still loads, as documented.
                let _ = PyErr::warn(py, &category, &message, 1);
            })
        })
}

impl Set {
    /// Loads a built-in set or a set file.
    pub(crate) fn load(name: &str, allow_plugins: bool) -> PyResult<Set> {
        let set = registry(allow_plugins).resolve(name).map_err(error)?;
        Ok(Set {
            inner: Arc::new(set),
            tables: Arc::default(),
            source: Source::Loaded(name.to_string(), allow_plugins),
        })
    }

    /// Builds the set a RON text describes (the format of set files, `docs/sets.md`); file
    /// names in it are relative to the working directory.
    pub(crate) fn from_ron(text: &str, allow_plugins: bool) -> PyResult<Set> {
        let set = registry(allow_plugins)
            .from_ron_str(text, std::path::Path::new("."))
            .map_err(error)?;
        Ok(Set {
            inner: Arc::new(set),
            tables: Arc::default(),
            source: Source::Ron(text.to_string(), allow_plugins),
        })
    }

    /// Tabulates a set written in Python (a `decomp.PrimitiveSet`): each primitive's `eval` is
    /// called once, at `samples` uniform times, and the points become a sampled set (a C2
    /// spline through them; see `SampledSet`), validated like any other set. An exception
    /// raised by `eval` reaches the caller unchanged.
    pub(crate) fn tabulate(object: &Bound<'_, PyAny>) -> PyResult<Set> {
        let py = object.py();
        let attr = |name: &str| object.getattr(name);
        let name: String = attr("name")?
            .extract()
            .map_err(|_| error("a PrimitiveSet's `name` must be a string"))?;
        let precision: f64 = attr("precision")?
            .extract()
            .map_err(|_| error(format!("set {name}: `precision` must be a number")))?;
        let names: Vec<String> = attr("names")?
            .extract()
            .map_err(|_| error(format!("set {name}: `names` must be a list of strings")))?;
        let dim: usize = attr("dim")?
            .extract()
            .map_err(|_| error(format!("set {name}: `dim` must be 2 or 3")))?;
        let mirror: bool = attr("mirror")?
            .extract()
            .map_err(|_| error(format!("set {name}: `mirror` must be True or False")))?;
        let samples: usize = attr("samples")?
            .extract()
            .map_err(|_| error(format!("set {name}: `samples` must be a whole number")))?;
        if !(primitives_learned::MIN_POINTS..=100_000).contains(&samples) {
            return Err(error(format!(
                "set {name}: `samples` must lie in {}..=100000, got {samples}",
                primitives_learned::MIN_POINTS
            )));
        }
        if names.is_empty() || names.len() > decomp_core::MAX_PRIMITIVES {
            return Err(error(format!(
                "set {name}: `names` must name 1 to {} primitives, got {}",
                decomp_core::MAX_PRIMITIVES,
                names.len()
            )));
        }
        let s: Vec<f64> = (0..samples)
            .map(|k| k as f64 / (samples - 1) as f64)
            .collect();
        let times = numpy::PyArray1::from_vec(py, s);
        let mut primitives = Vec::with_capacity(names.len());
        for (i, n) in names.iter().enumerate() {
            let value = object.call_method1("eval", (i, times.clone()))?;
            let points = crate::points::rows(&value, dim)
                .map_err(|e| error(format!("set {name}: eval({i}, s) of `{n}`: {e}")))?;
            primitives.push((n.clone(), points));
        }
        let set = primitives_learned::SampledSet::new(name, precision, dim, primitives, true)
            .map_err(error)?
            .with_mirror(mirror);
        Ok(Set {
            inner: Arc::new(Box::new(set)),
            tables: Arc::default(),
            source: Source::Python(object.clone().unbind()),
        })
    }
}

#[pymethods]
impl Set {
    /// The set a RON text describes, in the format of set files.
    ///
    /// Parameters
    /// ----------
    /// text : str
    ///     A set file's text (``docs/sets.md``; what ``Repertoire.ron`` and ``Set.ron`` hold).
    /// allow_plugins : bool, default False
    ///     Whether a text that names a plugin library may load it.
    ///
    /// Returns
    /// -------
    /// Set
    #[staticmethod]
    #[pyo3(name = "from_ron", signature = (text, allow_plugins = false))]
    fn py_from_ron(text: &str, allow_plugins: bool) -> PyResult<Set> {
        Set::from_ron(text, allow_plugins)
    }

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

    /// The set's RON text, for a set made from one (`decomp.dmp_learn`, `Set.from_ron`): write
    /// it to a file and the command line reads the same set; `None` for a built-in set, a set
    /// file (its text is the file) or a set written in Python.
    #[getter]
    fn ron(&self) -> Option<String> {
        match &self.source {
            Source::Ron(text, _) => Some(text.clone()),
            _ => None,
        }
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    /// Samples one primitive in its chord frame.
    ///
    /// Parameters
    /// ----------
    /// index : int
    ///     The primitive (its place in ``names``).
    /// n : int, default 101
    ///     Points, at uniform normalised time from 0 to 1.
    ///
    /// Returns
    /// -------
    /// ndarray of shape (n, dim)
    ///     From (0, 0) to (1, 0); read-only.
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

    /// Runs one DMP of a DMP set as the dynamical system it is, from a start to a goal.
    ///
    /// Parameters
    /// ----------
    /// index : int
    ///     The DMP (its place in ``names``).
    /// start, goal : sequence of float
    ///     Points of the set's dimension; they must differ.
    /// duration : float
    ///     The movement's duration tau, seconds.
    /// dt : float, default 0.01
    ///     The sampling step, seconds.
    /// run_for : float, optional
    ///     How long to run (default ``duration``; longer lets it settle at the goal).
    ///
    /// Returns
    /// -------
    /// times : ndarray of shape (n,)
    /// positions, velocities : ndarray of shape (n, dim)
    ///
    /// Raises
    /// ------
    /// DecompError
    ///     For a set that is not a DMP set given by its weights (``decomp.dmp_learn``, or a
    ///     file ``decomp dmp learn`` wrote), an index beyond it, or a bad point or time.
    #[pyo3(signature = (index, start, goal, duration, dt = 0.01, *, run_for = None))]
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn rollout<'py>(
        &self,
        py: Python<'py>,
        index: usize,
        start: Vec<f64>,
        goal: Vec<f64>,
        duration: f64,
        dt: f64,
        run_for: Option<f64>,
    ) -> PyResult<(
        Bound<'py, numpy::PyArray1<f64>>,
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray2<f64>>,
    )> {
        let text = match &self.source {
            Source::Ron(text, _) => text.clone(),
            Source::Loaded(name, _) if std::path::Path::new(name).is_file() => {
                decomp_io::read_text(std::path::Path::new(name)).map_err(error)?
            }
            _ => {
                return Err(error(format!(
                    "set {}: rollout runs the DMPs of a DMP set (decomp.dmp_learn, or a file decomp dmp learn wrote)",
                    self.inner.name()
                )));
            }
        };
        let set = primitives_dmp::DmpSet::from_ron_str(&text, std::path::Path::new(".")).map_err(
            |e| {
                error(format!(
                    "set {}: rollout runs the DMPs of a DMP set given by its weights: {e}",
                    self.inner.name()
                ))
            },
        )?;
        let dmp = set.dmps().get(index).ok_or_else(|| {
            error(format!(
                "primitive {index} does not exist: the set has {}",
                set.dmps().len()
            ))
        })?;
        let dim = self.inner.dim();
        let point = |what: &str, v: &[f64]| -> PyResult<decomp_core::Vec3> {
            if v.len() != dim || !v.iter().all(|x| x.is_finite()) {
                return Err(error(format!(
                    "{what} must be {dim} finite numbers, got {v:?}"
                )));
            }
            Ok(decomp_core::Vec3::new(
                v[0],
                v[1],
                v.get(2).copied().unwrap_or(0.0),
            ))
        };
        let (a, b) = (point("start", &start)?, point("goal", &goal)?);
        let frame = decomp_core::ChordFrame::between(dim, a, b)
            .ok_or_else(|| error("start and goal must differ"))?;
        let run = dmp
            .rollout(&frame, duration, dt, run_for.unwrap_or(duration))
            .map_err(error)?;
        let rows = |v: &[decomp_core::Vec3]| -> Vec<Vec<f64>> {
            v.iter().map(|p| p.as_slice()[..dim].to_vec()).collect()
        };
        Ok((
            numpy::PyArray1::from_vec(py, run.times),
            PyArray2::from_vec2(py, &rows(&run.positions)).map_err(error)?,
            PyArray2::from_vec2(py, &rows(&run.velocities)).map_err(error)?,
        ))
    }

    fn __repr__(&self) -> String {
        format!(
            "<decomp.Set {} ({} primitives, precision {})>",
            self.inner.name(),
            self.inner.len(),
            self.inner.precision()
        )
    }

    /// Pickled as what it was made from (a name or file, or the Python set), and made again
    /// when unpickled.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let module = py.import("decomp")?;
        match &slf.get().source {
            Source::Loaded(name, allow) => Ok((
                module.getattr("load_set")?,
                (name.clone(), *allow).into_pyobject(py)?.into_any(),
            )),
            Source::Python(object) => Ok((
                module.getattr("_decomp")?.getattr("tabulate")?,
                (object.clone_ref(py),).into_pyobject(py)?.into_any(),
            )),
            Source::Ron(text, allow) => Ok((
                module.getattr("Set")?.getattr("from_ron")?,
                (text.clone(), *allow).into_pyobject(py)?.into_any(),
            )),
        }
    }
}

/// A set as a call uses it: the set and its tables, once built.
#[derive(Clone)]
pub(crate) struct Handle {
    set: Arc<BoxedSet>,
    tables: Arc<OnceLock<Tables>>,
}

impl Handle {
    fn of(set: &Set) -> Self {
        Handle {
            set: set.inner.clone(),
            tables: set.tables.clone(),
        }
    }

    /// The set's name.
    pub(crate) fn name(&self) -> &str {
        self.set.name()
    }

    /// The set itself, shared.
    pub(crate) fn shared(&self) -> Arc<BoxedSet> {
        self.set.clone()
    }

    /// A decomposer for the set: its tables built on first use, shared afterwards.
    pub(crate) fn decomposer(&self) -> PyResult<Decomposer<'_, BoxedSet>> {
        let fail = |e: decomp_core::Error| error(format!("set {}: {e}", self.set.name()));
        match self.tables.get() {
            Some(t) => Decomposer::with_tables(&*self.set, t).map_err(fail),
            None => {
                let d = Decomposer::new(&*self.set).map_err(fail)?;
                let _ = self.tables.set(d.tables());
                Ok(d)
            }
        }
    }
}

/// Built-in sets loaded by name, kept for later calls (files are read again each time: they
/// may change).
static BUILTIN: Mutex<Vec<(String, bool, Handle)>> = Mutex::new(Vec::new());

/// The set a call names: a `Set`, a `PrimitiveSet`, a name or a path (default `minjerk-51`).
pub(crate) fn set_of(set: Option<&Bound<'_, PyAny>>, allow_plugins: bool) -> PyResult<Handle> {
    let by_name = |name: &str| -> PyResult<Handle> {
        let builtin = primitives_learned::is_builtin(name);
        if builtin
            && let Ok(cache) = BUILTIN.lock()
            && let Some((_, _, h)) = cache
                .iter()
                .find(|(n, a, _)| n == name && *a == allow_plugins)
        {
            return Ok(h.clone());
        }
        let h = Handle::of(&Set::load(name, allow_plugins)?);
        if builtin && let Ok(mut cache) = BUILTIN.lock() {
            cache.push((name.to_string(), allow_plugins, h.clone()));
        }
        Ok(h)
    };
    match set {
        None => by_name("minjerk-51"),
        Some(s) => {
            if let Ok(set) = s.cast::<Set>() {
                return Ok(Handle::of(set.get()));
            }
            if s.hasattr("eval")? && !s.is_instance_of::<pyo3::types::PyString>() {
                return Ok(Handle::of(&Set::tabulate(s)?));
            }
            let name: String = s.extract().map_err(|_| {
                error(
                    "set must be a decomp.Set, a decomp.PrimitiveSet, a set's name or a RON \
                     file's path",
                )
            })?;
            by_name(&name)
        }
    }
}
