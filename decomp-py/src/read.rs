//! Demonstrations read as the command line reads them: `decomp.read(path, **input_options)`
//! is `decomp-io`'s reader with the flags of `decomp decompose` as keywords, and a
//! `Demonstration` holds the strokes, their times and orientations, the dots and the notes.

use std::path::Path;

use decomp_core::Trajectory;
use decomp_io::{ColumnSpec, Format, ReadOptions, TimeUnit};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::points::trajectory;
use crate::{DecompError, error};

/// A demonstration: one or more strokes (pen-down movements) in order, each an `(n, D)` array
/// with optional times (seconds) and orientations, plus the dots (strokes of one sample) and
/// what reading it decided (`notes`). `decomp.read` makes one from a file; the constructor
/// from arrays: `Demonstration([xy1, xy2], times=[t1, t2], label="w")`.
#[pyclass(module = "decomp", name = "Demonstration", frozen)]
#[derive(Clone)]
pub struct Demonstration {
    pub(crate) inner: decomp_io::Demonstration,
}

fn rows(t: &Trajectory) -> Vec<Vec<f64>> {
    (0..t.len()).map(|k| t.coords(k)).collect()
}

impl Demonstration {
    /// A demonstration of `strokes` (array-likes), as the constructor makes it.
    pub(crate) fn from_strokes(
        strokes: &[Bound<'_, PyAny>],
        times: Option<Vec<Option<Vec<f64>>>>,
    ) -> PyResult<Self> {
        let list = pyo3::types::PyList::new(strokes[0].py(), strokes)?;
        Demonstration::py_new(list.as_any(), times, None, String::new())
    }
}

#[pymethods]
impl Demonstration {
    /// Strokes from arrays: each an `(n, D)` array-like, 2 <= D <= 64, of at least two
    /// samples; `times` one array of time stamps (seconds) per stroke, or None;
    /// `orientations` one `(n, 4)` array of quaternions `[x, y, z, w]` per stroke, or None.
    #[new]
    #[pyo3(signature = (strokes, *, times = None, orientations = None, label = String::new()))]
    fn py_new(
        strokes: &Bound<'_, PyAny>,
        times: Option<Vec<Option<Vec<f64>>>>,
        orientations: Option<Vec<Option<Bound<'_, PyAny>>>>,
        label: String,
    ) -> PyResult<Self> {
        let items: Vec<Bound<'_, PyAny>> = strokes.try_iter()?.collect::<PyResult<_>>()?;
        if items.is_empty() {
            return Err(error("a demonstration needs at least one stroke"));
        }
        for (what, n) in [
            ("times", times.as_ref().map(Vec::len)),
            ("orientations", orientations.as_ref().map(Vec::len)),
        ] {
            if let Some(n) = n.filter(|&n| n != items.len()) {
                return Err(error(format!(
                    "{what} has {n} entries for {} strokes",
                    items.len()
                )));
            }
        }
        let mut out = Vec::with_capacity(items.len());
        for (k, item) in items.iter().enumerate() {
            let at = |e: PyErr| DecompError::new_err(format!("stroke {k}: {e}"));
            let mut t = trajectory(item).map_err(at)?;
            if let Some(stamps) = times.as_ref().and_then(|t| t[k].clone()) {
                t = t.with_times(stamps).map_err(|e| at(error(e)))?;
            }
            if let Some(q) = orientations.as_ref().and_then(|o| o[k].as_ref()) {
                t = crate::points::with_orientations(t, q).map_err(at)?;
            }
            out.push(t);
        }
        let dim = out[0].dim();
        if let Some(k) = out.iter().position(|t| t.dim() != dim) {
            return Err(error(format!(
                "stroke {k} has {} coordinates a sample, stroke 0 has {dim}",
                out[k].dim()
            )));
        }
        Ok(Demonstration {
            inner: decomp_io::Demonstration::of_strokes(label, out),
        })
    }

    /// How the input is named in results and pictures (the path given to `read`).
    #[getter]
    fn label(&self) -> String {
        self.inner.label.clone()
    }

    /// The strokes, each an `(n, D)` float64 array.
    #[getter]
    fn strokes<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyArray2<f64>>>> {
        self.inner
            .strokes
            .iter()
            .map(|t| PyArray2::from_vec2(py, &rows(t)).map_err(error))
            .collect()
    }

    /// Each stroke's time stamps in seconds (a float64 array), or None where it has none.
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Vec<Option<Bound<'py, PyArray1<f64>>>> {
        self.inner
            .strokes
            .iter()
            .map(|t| t.times().map(|s| PyArray1::from_slice(py, s)))
            .collect()
    }

    /// Each stroke's orientations as an `(n, 4)` array of unit quaternions `[x, y, z, w]`, or
    /// None where it has none.
    #[getter]
    fn orientations<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<Vec<Option<Bound<'py, PyArray2<f64>>>>> {
        self.inner
            .strokes
            .iter()
            .map(|t| {
                t.orientations()
                    .map(|o| {
                        let q: Vec<Vec<f64>> = (0..o.len()).map(|k| o.get(k).to_vec()).collect();
                        PyArray2::from_vec2(py, &q).map_err(error)
                    })
                    .transpose()
            })
            .collect()
    }

    /// The dots (strokes of a single sample): `(before, point)` pairs, `before` the number of
    /// strokes before the dot, `point` its coordinates.
    #[getter]
    fn dots(&self) -> Vec<(usize, Vec<f64>)> {
        let dim = self.dim();
        self.inner
            .dots
            .iter()
            .map(|d| (d.before, d.point.as_slice()[..dim.min(3)].to_vec()))
            .collect()
    }

    /// What the reader decided that a user should hear of (the time stamps' unit, the columns
    /// it chose), as the command line's notes say it.
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.inner.notes.clone()
    }

    /// Coordinates a sample (2, 3, or D of a joint-space demonstration).
    #[getter]
    fn dim(&self) -> usize {
        self.inner.strokes.first().map_or(2, Trajectory::dim)
    }

    /// Samples in all strokes (dots not counted).
    #[getter]
    fn samples(&self) -> usize {
        self.inner.strokes.iter().map(Trajectory::len).sum()
    }

    /// Pickled as its strokes, times, orientations, dots, notes and label.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let py = slf.py();
        let d = slf.get();
        let dots: Vec<(usize, Vec<f64>, usize, &str)> = d
            .inner
            .dots
            .iter()
            .map(|x| (x.before, x.point.as_slice().to_vec(), x.at, x.unit))
            .collect();
        let args = (
            d.inner.label.clone(),
            d.strokes(py)?,
            d.times(py),
            d.orientations(py)?,
            dots,
            d.inner.notes.clone(),
        )
            .into_pyobject(py)?
            .into_any();
        Ok((slf.getattr("_restore")?, args))
    }

    /// Made again when unpickled.
    #[staticmethod]
    fn _restore(
        label: String,
        strokes: &Bound<'_, PyAny>,
        times: Vec<Option<Vec<f64>>>,
        orientations: Vec<Option<Bound<'_, PyAny>>>,
        dots: Vec<(usize, Vec<f64>, usize, String)>,
        notes: Vec<String>,
    ) -> PyResult<Self> {
        let mut d = Demonstration::py_new(strokes, Some(times), Some(orientations), label)?;
        d.inner.dots = dots
            .into_iter()
            .map(|(before, p, at, unit)| decomp_io::Dot {
                before,
                point: {
                    let c = |k: usize| p.get(k).copied().unwrap_or(0.0);
                    decomp_core::Vec3::new(c(0), c(1), c(2))
                },
                at,
                unit: if unit == "line" { "line" } else { "stroke" },
            })
            .collect();
        d.inner.notes = notes;
        Ok(d)
    }

    /// The number of strokes.
    fn __len__(&self) -> usize {
        self.inner.strokes.len()
    }

    fn __repr__(&self) -> String {
        let timed = self.inner.strokes.iter().all(|t| t.times().is_some());
        format!(
            "<decomp.Demonstration {:?}: {} stroke{}, {} samples in {}D{}{}>",
            self.inner.label,
            self.inner.strokes.len(),
            if self.inner.strokes.len() == 1 {
                ""
            } else {
                "s"
            },
            self.samples(),
            self.dim(),
            if timed { ", timed" } else { "" },
            match self.inner.dots.len() {
                0 => String::new(),
                n => format!(", {n} dot{}", if n == 1 { "" } else { "s" }),
            }
        )
    }
}

/// Reads a demonstration from a CSV or JSON file as ``decomp decompose FILE`` does.
///
/// Byte-order marks and CRLF are read, other encodings than UTF-8 refused, as on the command
/// line; a note says what reading decided (the columns chosen, the time stamps' unit).
///
/// Parameters
/// ----------
/// path : str or path
///     A CSV file (a header naming x, y, z, t, stroke, pen or robot-export columns, or 2-64
///     unnamed columns), a JSON file of points or strokes, or a Quick, Draw! ``.ndjson``
///     file (its first drawing).
/// columns : str, optional
///     ``"x=COL,y=COL[,z=COL][,t=COL][,stroke=COL]"``, COL a header name or a 1-based
///     position (``--columns``).
/// format : {"csv", "json"}, optional
///     Default: from the extension, else JSON if the text starts with ``[`` or ``{``.
/// delimiter : {",", ";", "tab", "space"}, optional
///     Default: from the first line.
/// decimal_comma : bool, optional
///     Read ``0,5`` as 0.5 (default: with ``;`` and tab delimiters only).
/// pen : str or int, optional
///     A pen column (0/1 or pressure): only pen-down samples are read, a stroke ends where
///     the pen lifts.
/// pen_threshold : float, default 0.0
///     The pen is down above this value.
/// time_unit : {"s", "ms", "us", "ns", "auto"}, optional
///     The time stamps' unit (default ``auto``: from the column's name, dates, or the rate).
///
/// Returns
/// -------
/// Demonstration
///     Its strokes as float64 arrays, their times in seconds, orientations, dots and notes.
///
/// Raises
/// ------
/// DecompError
///     Naming the file, the line and the problem.
#[pyfunction]
#[pyo3(signature = (path, *, columns = None, format = None, delimiter = None, decimal_comma = None, pen = None, pen_threshold = 0.0, time_unit = None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn read(
    path: std::path::PathBuf,
    columns: Option<&str>,
    format: Option<&str>,
    delimiter: Option<&str>,
    decimal_comma: Option<bool>,
    pen: Option<&Bound<'_, PyAny>>,
    pen_threshold: f64,
    time_unit: Option<&str>,
) -> PyResult<Demonstration> {
    let name = path.display().to_string();
    let at = |e: String| error(format!("{name}: {e}"));
    let columns = columns
        .map(ColumnSpec::parse)
        .transpose()
        .map_err(|e| at(format!("columns: {e}")))?;
    let format = match format {
        None => None,
        Some("csv") => Some(Format::Csv),
        Some("json") => Some(Format::Json),
        Some(other) => return Err(at(format!("format: `csv` or `json`, got `{other}`"))),
    };
    let delimiter = match delimiter {
        None => None,
        Some("," | "comma") => Some(','),
        Some(";" | "semicolon") => Some(';'),
        Some("tab" | "\\t" | "\t") => Some('\t'),
        Some("space" | "whitespace" | " ") => Some(' '),
        Some(other) => {
            return Err(at(format!(
                "delimiter: `,`, `;`, `tab` or `space`, got `{other}`"
            )));
        }
    };
    let pen = pen
        .map(|p| -> PyResult<String> {
            if let Ok(k) = p.extract::<usize>() {
                Ok(k.to_string())
            } else {
                p.extract::<String>()
            }
        })
        .transpose()?;
    let time_unit: Option<TimeUnit> = match time_unit {
        None => None,
        Some(u) => TimeUnit::parse(u).map_err(|e| at(format!("time_unit: {e}")))?,
    };
    let options = ReadOptions {
        format,
        columns,
        delimiter,
        decimal_comma,
        pen: pen.as_deref().map(decomp_io::Column::parse),
        pen_threshold,
        time_unit,
    };
    let text = decomp_io::read_text(Path::new(&path)).map_err(error)?;
    let inner = decomp_io::Demonstration::from_text(&text, &name, &options)
        .map_err(|e| at(e.to_string()))?;
    Ok(Demonstration { inner })
}
