//! Results in Python: the decomposition points, the segments (which primitive, where, turned
//! and scaled how), the reproduction, the errors, and the same JSON as the command line.

use std::sync::OnceLock;

use decomp_core::{Decomposition, DecompositionRecord, SegmentRecord, Trajectory};
use decomp_io::ResultFile;
use numpy::PyArray2;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error;

/// A decomposition of one demonstration.
///
/// The plain record (what the JSON holds) is made on first use, so a call that only needs a
/// few numbers does not convert every point.
#[pyclass(module = "decomp", name = "Result", frozen)]
pub struct DecompResult {
    /// The solver's result and its input, until the record is made from them.
    solved: Option<(Decomposition, Trajectory)>,
    record: OnceLock<DecompositionRecord>,
    /// The demonstration's name in drawings.
    label: Option<String>,
}

impl DecompResult {
    pub(crate) fn new(decomposition: Decomposition, trajectory: Trajectory) -> Self {
        DecompResult {
            solved: Some((decomposition, trajectory)),
            record: OnceLock::new(),
            label: None,
        }
    }

    pub(crate) fn with_label(mut self, label: Option<String>) -> Self {
        self.label = label;
        self
    }

    pub(crate) fn of_record(record: DecompositionRecord) -> Self {
        DecompResult {
            solved: None,
            record: OnceLock::from(record),
            label: None,
        }
    }

    fn record(&self) -> &DecompositionRecord {
        self.record.get_or_init(|| match &self.solved {
            Some((d, t)) => d.to_record().with_demonstration(t),
            // A result made from a record has it from the start.
            None => unreachable!("a DecompResult holds its record or what makes it"),
        })
    }
}

fn array<'py>(py: Python<'py>, rows: &[Vec<f64>]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    PyArray2::from_vec2(py, rows).map_err(error)
}

#[pymethods]
impl DecompResult {
    /// Reads one stroke's result from the JSON that ``to_json`` and ``decomp decompose --json``
    /// write (``Drawing.from_json`` reads every result file, several strokes too).
    ///
    /// Parameters
    /// ----------
    /// text : str
    ///     The JSON.
    ///
    /// Returns
    /// -------
    /// Result
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        match ResultFile::from_json(text).map_err(error)? {
            ResultFile::Single(r) => Ok(DecompResult::of_record(*r)),
            ResultFile::Strokes(_) => Err(error(
                "the JSON holds several strokes; a Result is one stroke's (decomp.Drawing.from_json reads every result file)",
            )),
        }
    }

    /// The decomposition points: 0, every segment boundary, n - 1.
    #[getter]
    fn decomposition_points(&self) -> Vec<usize> {
        self.record().decomposition_points.clone()
    }

    /// The segments, in order.
    #[getter]
    fn segments(&self) -> Vec<Segment> {
        self.record()
            .segments
            .iter()
            .map(|s| Segment { record: s.clone() })
            .collect()
    }

    /// The reproduction, one point per sample: an `(n, dim)` float64 array.
    #[getter]
    fn reproduction<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array(py, &self.record().reproduction)
    }

    /// The demonstration's samples, an `(n, dim)` float64 array.
    #[getter]
    fn demonstration<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        array(py, &self.record().demonstration)
    }

    /// Largest distance between a sample and its reproduction, input units.
    #[getter]
    fn max_error(&self) -> f64 {
        self.record().max_error
    }

    /// Root mean squared distance over all samples, input units.
    #[getter]
    fn rmse(&self) -> f64 {
        self.record().rmse
    }

    /// The brush width, input units.
    #[getter]
    fn brush(&self) -> f64 {
        self.record().brush
    }

    /// The measurement noise the stop test allowed for, input units.
    #[getter]
    fn noise(&self) -> f64 {
        self.record().noise
    }

    /// The set's precision (after any override).
    #[getter]
    fn precision(&self) -> f64 {
        self.record().precision
    }

    /// The primitive set's name.
    #[getter]
    fn set(&self) -> String {
        self.record().set.clone()
    }

    /// The strategy (`paper`, `refined`, `optimal`).
    #[getter]
    fn strategy(&self) -> String {
        self.record().strategy.to_string()
    }

    /// Why the solver stopped (`converged`, `cycle`, `iteration-cap`, `timeout`).
    #[getter]
    fn termination(&self) -> String {
        self.record().termination.to_string()
    }

    /// Number of samples.
    #[getter]
    fn samples(&self) -> usize {
        self.record().samples
    }

    /// Dimension of the input (2 or 3).
    #[getter]
    fn dim(&self) -> usize {
        self.record().dim
    }

    /// The decomposition points after each accepted step of the strategy, first to last (the
    /// JSON's `history`; `decomp animate` draws one frame per step).
    #[getter]
    fn history(&self) -> Vec<Vec<usize>> {
        self.record().history.clone()
    }

    /// Iterations of the strategy's main loop.
    #[getter]
    fn iterations(&self) -> usize {
        self.record().iterations
    }

    /// How samples were paired with primitive points: `"time"` or `"arclength"`.
    #[getter]
    fn alignment(&self) -> String {
        self.record().alignment.to_string()
    }

    /// The stop test, as its flag writes it (`"within:1.25"`, ...).
    #[getter]
    fn stop_rule(&self) -> String {
        self.record().stop_rule.clone()
    }

    /// The aligned error beyond which the stop test rejects every segment (input units), or
    /// None for a test without one.
    #[getter]
    fn stop_level(&self) -> Option<f64> {
        self.record().stop_level
    }

    /// Where the primitives' ends lie: `"samples"` or `"least-squares"`.
    #[getter]
    fn anchors(&self) -> String {
        self.record().anchors.to_string()
    }

    /// The demonstration's time stamps in seconds (a float64 array), or None when it had none.
    #[getter]
    fn times<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray1<f64>>> {
        let t = &self.record().times;
        (!t.is_empty()).then(|| numpy::PyArray1::from_slice(py, t))
    }

    /// The demonstration's orientations, an `(n, 4)` array of quaternions `[x, y, z, w]`, or
    /// None for a demonstration of positions only.
    #[getter]
    fn orientations<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyArray2<f64>>>> {
        let o = &self.record().orientations;
        if o.is_empty() {
            return Ok(None);
        }
        let rows: Vec<Vec<f64>> = o.iter().map(|q| q.to_vec()).collect();
        array(py, &rows).map(Some)
    }

    /// Segments drawn by a primitive (neither rests nor dots): the count tables report.
    #[getter]
    fn movements(&self) -> usize {
        self.record().movements()
    }

    /// One CSV row per segment: what `decomp decompose --format csv` prints.
    fn to_csv(&self) -> String {
        decomp_io::segments_csv(&ResultFile::Single(Box::new(self.record().clone())))
    }

    /// One row per segment, the columns of `to_csv()` (pandas, an optional dependency:
    /// `pip install pandas`).
    fn to_dataframe<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        dataframe(py, self.to_csv())
    }

    /// Draws the result with matplotlib, in the colours and marks of the SVG.
    ///
    /// The demonstration in grey, each movement in its colour, rests as rings, the decomposition
    /// points as white dots.
    ///
    /// Parameters
    /// ----------
    /// ax : matplotlib Axes, optional
    ///     Where to draw (default: a new figure's axes).
    /// names : bool, default True
    ///     Write each movement's primitive name beside it.
    ///
    /// Returns
    /// -------
    /// matplotlib Axes
    #[pyo3(signature = (ax = None, *, names = true))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<Bound<'py, PyAny>>,
        names: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let title = decomp_render::title(
            slf.get().label.as_deref().unwrap_or(""),
            std::slice::from_ref(slf.get().record()),
        );
        py.import("decomp._plot")?
            .call_method1("plot", (vec![slf.clone()], ax, names, title))
    }

    /// The same JSON as `decomp decompose --json` writes for this demonstration.
    fn to_json(&self) -> PyResult<String> {
        ResultFile::Single(Box::new(self.record().clone()))
            .to_json()
            .map_err(error)
    }

    fn __len__(&self) -> usize {
        self.record().segments.len()
    }

    /// The name given to `decompose(..., label=...)`, or None.
    #[getter]
    fn label(&self) -> Option<String> {
        self.label.clone()
    }

    /// Draws the decomposition as SVG with the command line's renderer.
    ///
    /// ``svg()`` is the text ``decomp decompose FILE --svg`` writes when ``label`` is FILE.
    ///
    /// Parameters
    /// ----------
    /// label : str, optional
    ///     The title's name (default: the result's label).
    /// names : bool, default True
    ///     Write the primitives' names (``--no-names`` is False).
    /// brush : bool, default False
    ///     Shade the brush band (``--draw-brush``).
    /// size : (int, int), default (640, 480)
    ///     Width and height, pixels (``--size``).
    /// view : str, default "all"
    ///     The view of 3D and joint-space data (``--view``).
    /// flip_y : bool, default False
    ///     Draw y downwards (``--flip-y``).
    ///
    /// Returns
    /// -------
    /// str
    #[pyo3(signature = (*, label = None, names = true, brush = false, size = (640, 480), view = "all", flip_y = false))]
    fn svg(
        &self,
        label: Option<&str>,
        names: bool,
        brush: bool,
        size: (u32, u32),
        view: &str,
        flip_y: bool,
    ) -> PyResult<String> {
        let label = label.or(self.label.as_deref()).unwrap_or("");
        svg_of(
            std::slice::from_ref(self.record()),
            label,
            names,
            brush,
            size,
            view,
            flip_y,
        )
    }

    /// The decomposition drawn as SVG for notebooks: [`DecompResult::svg`] with its defaults.
    fn _repr_svg_(&self) -> PyResult<String> {
        self.svg(None, true, false, (640, 480), "all", false)
    }

    fn __repr__(&self) -> String {
        let r = self.record();
        let ratio = if r.brush > 0.0 {
            r.max_error / r.brush
        } else {
            0.0
        };
        format!(
            "<decomp.Result: {} segments of {} ({}), {} samples, max error {:.4} ({:.2} brush), {}>",
            r.movements(),
            r.set,
            r.strategy,
            r.samples,
            r.max_error,
            ratio,
            r.termination
        )
    }

    /// Pickled as its JSON.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let from_json = slf.getattr("from_json")?;
        Ok((from_json, (slf.get().to_json()?,)))
    }
}

/// The `pandas.DataFrame` of a CSV text (pandas imported on first use, with a clear error
/// when it is missing).
pub(crate) fn dataframe(py: Python<'_>, csv: String) -> PyResult<Bound<'_, PyAny>> {
    let pandas = py.import("pandas").map_err(|_| {
        pyo3::exceptions::PyImportError::new_err("to_dataframe needs pandas: pip install pandas")
    })?;
    let text = py.import("io")?.call_method1("StringIO", (csv,))?;
    pandas.call_method1("read_csv", (text,))
}

/// `strokes` drawn as `decomp decompose --svg` draws them, titled by `label`.
pub(crate) fn svg_of(
    strokes: &[DecompositionRecord],
    label: &str,
    names: bool,
    brush: bool,
    size: (u32, u32),
    view: &str,
    flip_y: bool,
) -> PyResult<String> {
    let view =
        decomp_render::View3::parse(view).map_err(pyo3::exceptions::PyValueError::new_err)?;
    let panels = [decomp_render::Panel {
        title: decomp_render::title(label, strokes),
        strokes,
        style: decomp_render::Style {
            names,
            brush,
            view,
            flip_y,
        },
    }];
    decomp_render::svg(&panels[..], 1, size)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
}

/// One segment: the samples `start..=end` drawn by one primitive (or a rest, or a dot).
#[pyclass(module = "decomp", name = "Segment", frozen)]
#[derive(Clone)]
pub struct Segment {
    record: SegmentRecord,
}

#[pymethods]
impl Segment {
    /// First sample index.
    #[getter]
    fn start(&self) -> usize {
        self.record.start
    }

    /// Last sample index.
    #[getter]
    fn end(&self) -> usize {
        self.record.end
    }

    /// The primitive's name (`rest` for a rest).
    #[getter]
    fn primitive(&self) -> String {
        self.record.primitive.clone()
    }

    /// The primitive's index in its set.
    #[getter]
    fn primitive_index(&self) -> usize {
        self.record.primitive_index
    }

    /// Largest distance between a sample and its reproduction, input units.
    #[getter]
    fn max_error(&self) -> f64 {
        self.record.max_error
    }

    /// Mean squared error (the paper's Eq. 1).
    #[getter]
    fn mse(&self) -> f64 {
        self.record.mse
    }

    /// Whether the stop test accepted the segment.
    #[getter]
    fn accepted(&self) -> bool {
        self.record.accepted
    }

    /// What drew the segment: `"movement"` (a primitive), `"rest"` (the demonstration still
    /// within its noise) or `"dot"` (a stroke of one sample), as the JSON's `kind`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.record.kind().as_str()
    }

    /// Whether the segment is a rest (the same as `kind == "rest"`).
    #[getter]
    fn rest(&self) -> bool {
        self.record.kind() == decomp_core::KindLabel::Rest
    }

    /// Times of the first and last sample, when the input had times.
    #[getter]
    fn times(&self) -> Option<(f64, f64)> {
        self.record.t_start.zip(self.record.t_end)
    }

    /// The placement x = origin + scale * rotation * M * c: a dict of `origin` (list), `scale`,
    /// `angle` (radians, in the xy plane), `rotation` (rows) and `mirrored`.
    #[getter]
    fn transform<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let t = &self.record.transform;
        let d = PyDict::new(py);
        d.set_item("origin", t.origin.clone())?;
        d.set_item("scale", t.scale)?;
        d.set_item("angle", t.angle)?;
        d.set_item("rotation", t.rotation.clone())?;
        d.set_item("mirrored", t.mirrored)?;
        Ok(d)
    }

    fn __repr__(&self) -> String {
        let s = &self.record;
        format!(
            "<decomp.Segment {}..{} {} (max error {:.4}{})>",
            s.start,
            s.end,
            s.primitive,
            s.max_error,
            if s.accepted { "" } else { ", not accepted" }
        )
    }
}
