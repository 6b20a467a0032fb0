//! `decomp` for Python: the solver on numpy arrays, primitive sets by name or RON file, and
//! corpora decomposed in parallel with the GIL released. The Python package (`python/decomp`)
//! re-exports this extension module, `decomp._decomp`.

mod classify;
mod dmp;
mod drawing;
mod learn;
mod options;
mod points;
mod read;
mod result;
mod set;
mod stream;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::options::solver_options;
use crate::points::trajectory;
use crate::result::{DecompResult, Segment};
use crate::set::{Set, set_of};

create_exception!(
    _decomp,
    DecompError,
    PyValueError,
    "A demonstration, a set or an option decomp cannot use; the message says which and why."
);

/// A pool of `jobs` threads (default: one per core); 0 is refused.
pub(crate) fn pool(jobs: Option<usize>) -> PyResult<rayon::ThreadPool> {
    if jobs == Some(0) {
        return Err(DecompError::new_err("jobs must be at least 1"));
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(error)
}

/// An error of the solver or a set, as the command line words it.
pub(crate) fn error(e: impl std::fmt::Display) -> PyErr {
    DecompError::new_err(e.to_string())
}

/// Decomposes one demonstration into a sequence of the set's primitives.
///
/// Parameters
/// ----------
/// points : array_like of shape (n, D), list of such arrays, or Demonstration
///     The samples, one row each (2 <= D <= 64: pen positions, 3D points, joint angles); a
///     list of strokes (each an ``(n, D)`` array); or a whole demonstration read by
///     ``decomp.read`` (or made by ``decomp.Demonstration``).
/// set : Set, PrimitiveSet, str or path, optional
///     The primitive set: a `Set`, a set written in Python, a built-in name or a RON set
///     file (default ``"minjerk-51"``).
/// strategy : {"paper", "refined", "optimal"}, optional
///     The strategy (default: the command line's, ``decomp.solver_options()`` says which).
/// allow_plugins : bool, default False
///     Whether a set file may load a plugin library (code of its own).
/// label : str, optional
///     The demonstration's name in drawings (the command line puts the input's path there).
/// times : array_like of shape (n,), optional
///     One time stamp per sample, seconds: rests and the result's times use them. Only with
///     an array (a Demonstration carries its own; give a list of strokes' times to
///     ``decomp.Demonstration``).
/// orientations : array_like of shape (n, 4), optional
///     Quaternions ``[x, y, z, w]``, one per sample: a pose demonstration, whose segments also
///     reproduce the orientation and split where it leaves them by more than
///     ``angle_tolerance`` degrees. Only with an array.
/// **options
///     Every solver option of ``decomp decompose``, named as its flag with ``_`` for ``-``
///     (``align``, ``stop_rule``, ``tolerance``, ``precision``, ``drawing_area``, ``brush``,
///     ``area_floor``, ``noise``, ``anchors``, ``min_rest``, ``timeout``,
///     ``angle_tolerance``, ``max_iterations``): the flag's text or its Python value
///     (``min_rest=50``, ``min_rest="0.25s"``, ``min_rest=False``, ``timeout=2.5``, None for
///     the default).
///
/// Returns
/// -------
/// Result
///     For an array: the decomposition points, the segments and the reproduction.
/// Drawing
///     For a Demonstration or a list of strokes: one Result per stroke, every stroke read with the brush and noise
///     of the whole drawing; its ``to_json()`` is what ``decomp decompose PATH --json`` writes.
///
/// Raises
/// ------
/// DecompError
///     For samples, a set or an option decomp cannot use; the message says which and why.
#[pyfunction]
#[pyo3(signature = (points, set = None, strategy = None, *, allow_plugins = false, label = None, times = None, orientations = None, **options))]
#[allow(clippy::too_many_arguments)]
fn decompose(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
    strategy: Option<&str>,
    allow_plugins: bool,
    label: Option<String>,
    times: Option<Vec<f64>>,
    orientations: Option<&Bound<'_, PyAny>>,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Py<PyAny>> {
    let set = set_of(set, allow_plugins)?;
    let o = solver_options(strategy, options)?;
    let decomposer = set.decomposer()?;
    // A whole demonstration, a list of strokes made one, or one stroke's samples.
    let read = match points.cast::<read::Demonstration>() {
        Ok(demo) => Err(demo.get().inner.clone()),
        Err(_) => match trajectory(points) {
            Ok(t) => Ok(t),
            Err(e) => match strokes_of(points) {
                Some(strokes) => Err(read::Demonstration::from_strokes(&strokes, None)?.inner),
                None => return Err(e),
            },
        },
    };
    let mut t = match read {
        Ok(t) => t,
        Err(demo) => {
            if times.is_some() || orientations.is_some() {
                return Err(error(
                    "a Demonstration carries its own times and orientations; give them to its constructor",
                ));
            }
            let results = py
                .detach(|| decomposer.decompose_drawing(&demo.strokes, &o))
                .map_err(|e| error(format!("{}: {e}", demo.label)))?;
            let drawing = drawing::Drawing {
                file: decomp_io::ResultFile::new(&demo, &results),
                label: label.unwrap_or_else(|| demo.label.clone()),
            };
            return Ok(Py::new(py, drawing)?.into_any());
        }
    };
    if let Some(stamps) = times {
        t = t.with_times(stamps).map_err(error)?;
    }
    if let Some(q) = orientations {
        t = points::with_orientations(t, q)?;
    }
    let r = py
        .detach(|| decomposer.decompose_with(&t, &o))
        .map_err(error)?;
    Ok(Py::new(py, DecompResult::new(r, t).with_label(label))?.into_any())
}

/// `points` as a list of strokes, when it is a list or tuple of two or more array-likes that
/// are each two-dimensional (numpy arrays, or lists of rows).
fn strokes_of<'py>(points: &Bound<'py, PyAny>) -> Option<Vec<Bound<'py, PyAny>>> {
    if !(points.is_instance_of::<pyo3::types::PyList>()
        || points.is_instance_of::<pyo3::types::PyTuple>())
    {
        return None;
    }
    let items: Vec<Bound<'py, PyAny>> = points.try_iter().ok()?.collect::<PyResult<_>>().ok()?;
    let two_d = |item: &Bound<'py, PyAny>| {
        item.extract::<numpy::PyArrayLike2<'py, f64, numpy::AllowTypeChange>>()
            .is_ok()
    };
    (items.len() >= 2 && items.iter().all(two_d)).then_some(items)
}

/// Decomposes every demonstration of a list with one set and one set of options, in parallel.
///
/// The GIL is released while the work runs; the results are in the order of the inputs and
/// the same whatever ``jobs`` is.
///
/// Parameters
/// ----------
/// demonstrations : iterable of array_like or Demonstration
///     Each an ``(n, D)`` array-like (giving a Result) or a Demonstration (giving a Drawing),
///     as ``decompose`` takes them.
/// set, strategy, allow_plugins, **options
///     As for ``decompose``.
/// jobs : int, optional
///     Worker threads (default: one per core).
/// errors : {"raise", "return"}, default "raise"
///     ``"raise"`` raises the first failure, naming the item; ``"return"`` puts the
///     ``DecompError`` in the failed item's place and goes on.
///
/// Returns
/// -------
/// list of Result, Drawing or DecompError
#[pyfunction]
#[pyo3(signature = (demonstrations, set = None, strategy = None, *, jobs = None, allow_plugins = false, errors = "raise", **options))]
#[allow(clippy::too_many_arguments)]
fn decompose_many(
    py: Python<'_>,
    demonstrations: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
    strategy: Option<&str>,
    jobs: Option<usize>,
    allow_plugins: bool,
    errors: &str,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<Vec<Py<PyAny>>> {
    let keep_going = match errors {
        "raise" => false,
        "return" => true,
        other => {
            return Err(error(format!(
                "errors: \"raise\" or \"return\", got {other:?}"
            )));
        }
    };
    let set = set_of(set, allow_plugins)?;
    let o = solver_options(strategy, options)?;
    // Each item read on the Python side first; one that cannot be read fails alone.
    let mut items: Vec<Result<Item, String>> = Vec::new();
    for (k, item) in demonstrations.try_iter()?.enumerate() {
        let item = item?;
        let read = if let Ok(d) = item.cast::<read::Demonstration>() {
            Ok(Item::Drawing(d.get().inner.clone()))
        } else {
            trajectory(&item)
                .map(Item::Stroke)
                .map_err(|e| e.to_string())
        };
        let read = read.map_err(|e| format!("demonstration {k}: {e}"));
        if !keep_going && let Err(e) = &read {
            return Err(DecompError::new_err(e.clone()));
        }
        items.push(read);
    }
    let pool = pool(jobs)?;
    let decomposer = set.decomposer()?;
    let results: Vec<Result<Solved, String>> = py.detach(|| {
        pool.install(|| {
            items
                .into_par_iter()
                .enumerate()
                .map(|(k, item)| {
                    let at = |e: String| format!("demonstration {k}: {e}");
                    match item? {
                        Item::Stroke(t) => decomposer
                            .decompose_with(&t, &o)
                            .map(|r| Solved::Stroke(Box::new(r), t))
                            .map_err(|e| at(e.to_string())),
                        Item::Drawing(d) => match decomposer.decompose_drawing(&d.strokes, &o) {
                            Ok(r) => {
                                Ok(Solved::Drawing(decomp_io::ResultFile::new(&d, &r), d.label))
                            }
                            Err(e) => Err(at(format!("{}: {e}", d.label))),
                        },
                    }
                })
                .collect()
        })
    });
    let mut out = Vec::with_capacity(results.len());
    for r in results {
        let object = match r {
            Ok(Solved::Stroke(d, t)) => Py::new(py, DecompResult::new(*d, t))?.into_any(),
            Ok(Solved::Drawing(file, label)) => {
                Py::new(py, drawing::Drawing { file, label })?.into_any()
            }
            Err(e) if keep_going => DecompError::new_err(e).into_value(py).into_any(),
            Err(e) => return Err(DecompError::new_err(e)),
        };
        out.push(object);
    }
    Ok(out)
}

/// An item of `decompose_many`: one stroke, or a whole demonstration.
enum Item {
    Stroke(decomp_core::Trajectory),
    Drawing(decomp_io::Demonstration),
}

/// What an item gave.
enum Solved {
    Stroke(Box<decomp_core::Decomposition>, decomp_core::Trajectory),
    Drawing(decomp_io::ResultFile, String),
}

/// A primitive set by built-in name or RON set file.
///
/// Parameters
/// ----------
/// name : str or path
///     A built-in name (``"minjerk-51"``, ``"minjerk-7"``) or a set file.
/// allow_plugins : bool, default False
///     Whether a set file that names a plugin library may load it (a plugin runs code of its
///     own).
///
/// Returns
/// -------
/// Set
#[pyfunction]
#[pyo3(signature = (name, allow_plugins = false))]
fn load_set(name: &str, allow_plugins: bool) -> PyResult<Set> {
    Set::load(name, allow_plugins)
}

/// Tabulates a primitive set written in Python into a ``Set``.
///
/// Parameters
/// ----------
/// set : PrimitiveSet
///     A ``decomp.PrimitiveSet`` subclass instance; its ``eval`` runs once per primitive.
///
/// Returns
/// -------
/// Set
///     Reusable without calling back into Python.
#[pyfunction]
fn tabulate(set: &Bound<'_, PyAny>) -> PyResult<Set> {
    Set::tabulate(set)
}

#[pymodule]
fn _decomp(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("DecompError", m.py().get_type::<DecompError>())?;
    // The drawing's colours and widths, for the matplotlib drawing to match the SVG.
    let style = PyDict::new(m.py());
    let palette: Vec<String> = decomp_render::PALETTE.iter().map(|c| c.hex()).collect();
    style.set_item("palette", palette)?;
    style.set_item("demonstration", decomp_render::DEMONSTRATION.hex())?;
    style.set_item("demonstration_width", decomp_render::DEMONSTRATION_WIDTH)?;
    style.set_item("segment_width", decomp_render::SEGMENT_WIDTH)?;
    style.set_item("rest", decomp_render::REST.hex())?;
    m.add("_STYLE", style)?;
    m.add_class::<DecompResult>()?;
    m.add_class::<classify::Classifier>()?;
    m.add_class::<classify::Prediction>()?;
    m.add_class::<Segment>()?;
    m.add_class::<read::Demonstration>()?;
    m.add_class::<drawing::Drawing>()?;
    m.add_class::<Set>()?;
    m.add_class::<learn::Repertoire>()?;
    m.add_class::<stream::Stream>()?;
    m.add_function(wrap_pyfunction!(decompose, m)?)?;
    m.add_function(wrap_pyfunction!(decompose_many, m)?)?;
    m.add_function(wrap_pyfunction!(load_set, m)?)?;
    m.add_function(wrap_pyfunction!(read::read, m)?)?;
    m.add_function(wrap_pyfunction!(learn::learn, m)?)?;
    m.add_function(wrap_pyfunction!(dmp::dmp_learn, m)?)?;
    m.add_function(wrap_pyfunction!(tabulate, m)?)?;
    m.add_function(wrap_pyfunction!(options::solver_options_table, m)?)?;
    Ok(())
}
