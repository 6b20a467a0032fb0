//! Demonstrations from Python: any `(n, D)` array-like of numbers, 2 <= D <= 64 (pen
//! positions, 3D points, joint angles).

use decomp_core::{MAX_DIM, Trajectory, Vec3};
use numpy::{AllowTypeChange, PyArrayLike2, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::{DecompError, error};

/// The trajectory of an array-like of samples, one row each: float64 arrays are read in place
/// (any layout), integer arrays and nested lists converted; NaN, infinity, too few samples and
/// other shapes are refused with the solver's message. A `Demonstration` of one stroke is that
/// stroke (with its times and orientations).
pub(crate) fn trajectory(points: &Bound<'_, PyAny>) -> PyResult<Trajectory> {
    // A demonstration read from a file (`decomp.read`) of one stroke is that stroke, with its
    // times and orientations.
    if let Ok(d) = points.cast::<crate::read::Demonstration>() {
        return match d.get().inner.strokes.as_slice() {
            [t] => Ok(t.clone()),
            more => Err(error(format!(
                "{}: a demonstration of {} strokes where one stroke is read (give one of its `strokes`, or decompose it whole)",
                d.get().inner.label,
                more.len()
            ))),
        };
    }
    let array: PyArrayLike2<'_, f64, AllowTypeChange> = points.extract().map_err(|e| {
        error(format!(
            "points must be an (n, D) array of numbers, 2 <= D <= {MAX_DIM}: {e}"
        ))
    })?;
    let shape = array.shape();
    if !(2..=MAX_DIM).contains(&shape[1]) {
        return Err(error(format!(
            "points must be an (n, D) array, 2 <= D <= {MAX_DIM}, got shape ({}, {})",
            shape[0], shape[1]
        )));
    }
    let dim = shape[1];
    if dim > 3 {
        let coords: Vec<f64> = array.as_array().iter().copied().collect();
        return Trajectory::from_flat(dim, coords).map_err(error);
    }
    let points: Vec<Vec3> = array
        .as_array()
        .rows()
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], if dim == 3 { r[2] } else { 0.0 }))
        .collect();
    Trajectory::new(dim, points).map_err(error)
}

/// `t` with the orientations of an `(n, 4)` array-like of quaternions `[x, y, z, w]`, one per
/// sample (a pose demonstration); normalised, signs made continuous, a zero or non-finite one
/// refused naming its row.
pub(crate) fn with_orientations(t: Trajectory, q: &Bound<'_, PyAny>) -> PyResult<Trajectory> {
    let array: PyArrayLike2<'_, f64, AllowTypeChange> = q.extract().map_err(|e| {
        error(format!(
            "orientations must be an (n, 4) array of quaternions [x, y, z, w]: {e}"
        ))
    })?;
    let shape = array.shape();
    if shape[1] != 4 || shape[0] != t.len() {
        return Err(error(format!(
            "orientations must be an array of shape ({}, 4), one [x, y, z, w] per sample, got ({}, {})",
            t.len(),
            shape[0],
            shape[1]
        )));
    }
    let rows: Vec<[f64; 4]> = array
        .as_array()
        .rows()
        .into_iter()
        .map(|r| [r[0], r[1], r[2], r[3]])
        .collect();
    let o = decomp_core::Orientations::new(&rows).map_err(error)?;
    t.with_orientations(o).map_err(error)
}

/// The points an `eval` returned: an `(n, dim)` array-like of finite numbers, as `Vec3`s.
pub(crate) fn rows(value: &Bound<'_, PyAny>, dim: usize) -> Result<Vec<Vec3>, String> {
    let array: PyArrayLike2<'_, f64, AllowTypeChange> = value
        .extract()
        .map_err(|e| format!("expected an (n, {dim}) array of numbers: {e}"))?;
    let shape = array.shape();
    if shape[1] != dim {
        return Err(format!(
            "expected an array of shape (n, {dim}), got ({}, {})",
            shape[0], shape[1]
        ));
    }
    Ok(array
        .as_array()
        .rows()
        .into_iter()
        .map(|r| Vec3::new(r[0], r[1], if dim == 3 { r[2] } else { 0.0 }))
        .collect())
}

/// Every demonstration of an iterable, each as [`trajectory`] reads it; an error names the
/// demonstration by its place in the list.
pub(crate) fn trajectories(demonstrations: &Bound<'_, PyAny>) -> PyResult<Vec<Trajectory>> {
    demonstrations
        .try_iter()?
        .enumerate()
        .map(|(k, item)| {
            trajectory(&item?).map_err(|e| DecompError::new_err(format!("demonstration {k}: {e}")))
        })
        .collect()
}
