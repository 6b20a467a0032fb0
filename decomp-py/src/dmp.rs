//! `decomp.dmp_learn`: a DMP set learned from demonstrations, as `decomp dmp learn` does.

use primitives_dmp::{DmpConfig, DmpSet, LearnOptions, Learner, Method};
use pyo3::prelude::*;

use crate::points::{trajectory, with_orientations};
use crate::set::Set;
use crate::{DecompError, error};

/// Learns one DMP per demonstration, as ``decomp dmp learn`` does.
///
/// (``docs/algorithm.md``, Sections 13 and 18.) The same samples and options give the same set,
/// bit for bit, as the command line.
///
/// Parameters
/// ----------
/// demonstrations : sequence of array_like or Demonstration
///     ``(n, 2)`` or ``(n, 3)`` arrays (or one-stroke demonstrations).
/// names : sequence of str, optional
///     The DMPs' names (default ``dmp-0``, ``dmp-1``, ...).
/// orientations : sequence of array_like or None, optional
///     Per demonstration, ``(n, 4)`` quaternions ``[x, y, z, w]`` (or None): a Cartesian DMP with
///     an orientation channel.
/// times : sequence of sequence of float, optional
///     Per demonstration, time stamps in seconds.
/// basis : int
///     Gaussian basis functions per dimension.
/// method : {"positions", "ridge", "lwr"}, default "positions"
///     How the weights are fitted.
/// regularization : float, optional
///     Lambda (default per method).
/// from_rest : bool, default False
///     Start every DMP at rest.
/// precision : float
///     The set's precision (the brush as a fraction of the drawing area).
/// name : str, default "dmp"
///     The set's name.
///
/// Returns
/// -------
/// Set
///     Its RON text in ``Set.ron``: write it to a file and the command line reads it;
///     ``Set.rollout`` runs its DMPs.
#[pyfunction]
#[pyo3(signature = (demonstrations, *, names = None, orientations = None, times = None, basis = primitives_dmp::DEFAULT_BASIS, method = "positions", regularization = None, from_rest = false, precision = decomp_core::DEFAULT_PRECISION, name = "dmp"))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn dmp_learn(
    py: Python<'_>,
    demonstrations: &Bound<'_, PyAny>,
    names: Option<Vec<String>>,
    orientations: Option<Vec<Option<Bound<'_, PyAny>>>>,
    times: Option<Vec<Vec<f64>>>,
    basis: usize,
    method: &str,
    regularization: Option<f64>,
    from_rest: bool,
    precision: f64,
    name: &str,
) -> PyResult<Set> {
    let method: Method = method.parse().map_err(error)?;
    let learner = Learner::with_options(
        DmpConfig::with_basis(basis),
        LearnOptions {
            method,
            regularization,
            start_velocity: !from_rest,
            ..LearnOptions::default()
        },
    )
    .map_err(error)?;
    let items: Vec<Bound<'_, PyAny>> = demonstrations.try_iter()?.collect::<PyResult<_>>()?;
    let count = items.len();
    for (what, n) in [
        ("names", names.as_ref().map(Vec::len)),
        ("orientations", orientations.as_ref().map(Vec::len)),
        ("times", times.as_ref().map(Vec::len)),
    ] {
        if let Some(n) = n.filter(|&n| n != count) {
            return Err(error(format!(
                "{what} has {n} entries for {count} demonstrations"
            )));
        }
    }
    let mut demos = Vec::with_capacity(count);
    for (k, item) in items.iter().enumerate() {
        let at = |e: PyErr| DecompError::new_err(format!("demonstration {k}: {e}"));
        let mut t = trajectory(item).map_err(at)?;
        if let Some(stamps) = times.as_ref().map(|t| t[k].clone()) {
            t = t.with_times(stamps).map_err(|e| at(error(e)))?;
        }
        if let Some(q) = orientations.as_ref().and_then(|o| o[k].as_ref()) {
            t = with_orientations(t, q).map_err(at)?;
        }
        let label = names
            .as_ref()
            .map_or_else(|| format!("dmp-{k}"), |n| n[k].clone());
        demos.push((label, t));
    }
    let set = py
        .detach(|| DmpSet::from_demonstrations(name, precision, &demos, &learner))
        .map_err(error)?
        .0;
    Set::from_ron(&set.to_ron(), false)
}
