//! `decomp.learn`: a primitive repertoire learned from demonstrations, as `decomp learn` does.

use decomp_core::Pairing;
use primitives_learned::{FIRST_READINGS, RepertoireOptions, SHAPE_PAIRINGS, learn_repertoire};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::points::trajectories;
use crate::set::Set;
use crate::{error, pool};

/// A repertoire learned by `decomp.learn`: the set, ready to decompose with, its RON text (a set
/// file: write it to disk and `load_set` or the command line reads it back), and how it was
/// learned.
#[pyclass(module = "decomp", name = "Repertoire", frozen)]
pub struct Repertoire {
    set: Py<Set>,
    ron: String,
    pairing: Pairing,
    first_reading: f64,
    rounds: Vec<(f64, Pairing, usize, usize)>,
}

#[pymethods]
impl Repertoire {
    /// The learned set (a `decomp.Set`).
    #[getter]
    fn set(&self, py: Python<'_>) -> Py<Set> {
        self.set.clone_ref(py)
    }

    /// The set as a RON set file's text.
    #[getter]
    fn ron(&self) -> &str {
        &self.ron
    }

    /// How the kept set's segments were resampled into shapes: `"time"` or `"arclength"`.
    #[getter]
    fn pairing(&self) -> &'static str {
        self.pairing.as_str()
    }

    /// The precision of the first reading the kept set came from, as a multiple of the set's.
    #[getter]
    fn first_reading(&self) -> f64 {
        self.first_reading
    }

    /// The fewest segments a round of the kept set's refinement read the corpus with.
    #[getter]
    fn segments(&self) -> usize {
        self.rounds.iter().map(|r| r.3).min().unwrap_or(0)
    }

    /// Every refinement round of the kept set, in order: dicts with `first_reading`, `pairing`,
    /// `round` and `segments` (the corpus's segment count with that round's set).
    #[getter]
    fn rounds<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.rounds
            .iter()
            .map(|&(reading, pairing, round, segments)| {
                let d = PyDict::new(py);
                d.set_item("first_reading", reading)?;
                d.set_item("pairing", pairing.as_str())?;
                d.set_item("round", round)?;
                d.set_item("segments", segments)?;
                Ok(d)
            })
            .collect()
    }

    /// Made again from its text and learning record when unpickled.
    #[staticmethod]
    fn _restore(
        py: Python<'_>,
        ron: String,
        pairing: &str,
        first_reading: f64,
        rounds: Vec<(f64, String, usize, usize)>,
    ) -> PyResult<Repertoire> {
        let alignment = |name: &str| name.parse::<Pairing>().map_err(error);
        Ok(Repertoire {
            set: Py::new(py, Set::from_ron(&ron, false)?)?,
            pairing: alignment(pairing)?,
            first_reading,
            rounds: rounds
                .into_iter()
                .map(|(f, p, r, n)| Ok((f, alignment(&p)?, r, n)))
                .collect::<PyResult<_>>()?,
            ron,
        })
    }

    /// Pickled as its RON text and learning record.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let this = slf.get();
        let rounds: Vec<(f64, &str, usize, usize)> = this
            .rounds
            .iter()
            .map(|&(f, p, r, n)| (f, p.as_str(), r, n))
            .collect();
        let args = (
            this.ron.clone(),
            this.pairing.as_str(),
            this.first_reading,
            rounds,
        );
        Ok((
            py.get_type::<Repertoire>().getattr("_restore")?,
            args.into_pyobject(py)?.into_any(),
        ))
    }

    fn __repr__(&self) -> String {
        let set = self.set.get();
        format!(
            "<decomp.Repertoire {} ({} primitives, {} shapes, {} segments on its corpus)>",
            set.inner.name(),
            set.inner.len(),
            self.pairing.as_str(),
            self.segments()
        )
    }
}

/// Learns a repertoire of primitives from demonstrations, as ``decomp learn`` does.
///
/// (``docs/algorithm.md``, Section 14.) First readings with the paper's 51-set at each of
/// ``first_readings`` times ``precision``, chord-frame shapes resampled by each of ``pairings``,
/// k-means++ from ``seed``, ``rounds`` rounds of refinement, joining; of the candidates, the one
/// that reads the corpus with the fewest segments. The set is the same whatever ``jobs`` is.
///
/// Parameters
/// ----------
/// demonstrations : sequence of array_like or Demonstration
///     ``(n, 2)`` or ``(n, 3)`` arrays (or one-stroke demonstrations).
/// size : int
///     Primitives in the repertoire (the straight line included when ``straight``).
/// precision : float, default 0.05
///     The repertoire's precision.
/// seed : int, default 1
///     The k-means++ seed.
/// mirror : bool, optional
///     Let every primitive read its reflection about the chord too (default: for 2D
///     demonstrations).
/// straight : bool, default True
///     Keep the straight line among the primitives.
/// dmp : bool, default False
///     Write the primitives as DMPs.
/// rounds : int, default 16
///     Rounds of refinement.
/// pairings : sequence of {"time", "arclength"}, optional
///     How shapes are resampled (default: both).
/// first_readings : sequence of float, optional
///     Multiples of ``precision`` for the first readings.
/// name : str, default "learned"
///     The set's name.
/// jobs : int, optional
///     Worker threads (default: one per core), with the GIL released.
///
/// Returns
/// -------
/// Repertoire
///     Its ``set``, its RON text ``ron`` (a set file) and how it was learned.
#[pyfunction]
#[pyo3(signature = (demonstrations, size, *, precision = 0.05, seed = 1, mirror = None, straight = true, dmp = false, rounds = 16, pairings = None, first_readings = None, name = "learned", jobs = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn learn(
    py: Python<'_>,
    demonstrations: &Bound<'_, PyAny>,
    size: usize,
    precision: f64,
    seed: u64,
    mirror: Option<bool>,
    straight: bool,
    dmp: bool,
    rounds: usize,
    pairings: Option<Vec<String>>,
    first_readings: Option<Vec<f64>>,
    name: &str,
    jobs: Option<usize>,
) -> PyResult<Repertoire> {
    let pairings = match pairings {
        None => SHAPE_PAIRINGS.to_vec(),
        Some(names) => names
            .iter()
            .map(|n| n.parse::<Pairing>().map_err(error))
            .collect::<PyResult<_>>()?,
    };
    let options = RepertoireOptions {
        name: name.to_string(),
        size,
        precision,
        seed,
        straight,
        rounds,
        pairings,
        dmp: dmp.then(primitives_dmp::DmpConfig::default),
        first_readings: first_readings.unwrap_or_else(|| FIRST_READINGS.to_vec()),
        ..RepertoireOptions::default()
    };
    let corpus = trajectories(demonstrations)?;
    let planar = corpus.first().is_some_and(|t| t.dim() == 2);
    let options = RepertoireOptions {
        mirror: mirror.unwrap_or(planar),
        ..options
    };
    let pool = pool(jobs)?;
    let learned = py
        .detach(|| pool.install(|| learn_repertoire(&corpus, &options, &|_| {})))
        .map_err(error)?;
    let ron = learned.spec.to_ron();
    let set = Py::new(py, Set::from_ron(&ron, false)?)?;
    let reading = |r: usize| options.first_readings.get(r).copied().unwrap_or(f64::NAN);
    Ok(Repertoire {
        set,
        ron,
        pairing: learned.pairing,
        first_reading: reading(learned.rounds.first().map_or(0, |r| r.reading)),
        rounds: learned
            .rounds
            .iter()
            .map(|r| (reading(r.reading), r.pairing, r.round, r.segments))
            .collect(),
    })
}
