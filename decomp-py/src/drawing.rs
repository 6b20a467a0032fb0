//! The decomposition of a whole demonstration read from a file: one `Result` per stroke (dots
//! among them), the JSON the command line writes for it, and its picture.

use decomp_io::ResultFile;
use pyo3::prelude::*;

use crate::error;
use crate::result::DecompResult;

/// A decomposed demonstration of one or more strokes, as `decompose(decomp.read(path))` gives
/// it: `strokes` holds one `Result` per stroke, dots (strokes of one sample) in their places;
/// `to_json()` is what `decomp decompose PATH --json` writes (one record for a one-stroke
/// input, `{"input", "strokes"}` for several), and `svg()` what `--svg` draws.
#[pyclass(module = "decomp", name = "Drawing", frozen)]
pub struct Drawing {
    pub(crate) file: ResultFile,
    pub(crate) label: String,
}

#[pymethods]
impl Drawing {
    /// Reads any result file the command line writes (``decompose --json``, ``batch``): one
    /// stroke's record or several strokes', ``--compact`` too.
    ///
    /// Parameters
    /// ----------
    /// text : str
    ///     The JSON.
    ///
    /// Returns
    /// -------
    /// Drawing
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<Self> {
        let file = ResultFile::from_json(text).map_err(error)?;
        let label = match &file {
            ResultFile::Strokes(s) => s.input.clone(),
            ResultFile::Single(_) => String::new(),
        };
        Ok(Drawing { file, label })
    }

    /// The input's name (the path given to `read`).
    #[getter]
    fn label(&self) -> String {
        self.label.clone()
    }

    /// One `Result` per stroke, dots included, in the input's order.
    #[getter]
    fn strokes(&self) -> Vec<DecompResult> {
        self.file
            .strokes()
            .iter()
            .map(|r| DecompResult::of_record(r.clone()).with_label(Some(self.label.clone())))
            .collect()
    }

    /// Movements (segments that are neither rests nor dots) in all strokes.
    #[getter]
    fn movements(&self) -> usize {
        self.file.strokes().iter().map(|r| r.movements()).sum()
    }

    /// Whether it was written without the per-sample arrays (`--compact`).
    #[getter]
    fn compact(&self) -> bool {
        self.file.is_compact()
    }

    /// One CSV row per segment of every stroke: what `decomp decompose PATH --format csv`
    /// prints.
    fn to_csv(&self) -> String {
        decomp_io::segments_csv(&self.file)
    }

    /// One row per segment of every stroke, the columns of `to_csv()` (pandas).
    fn to_dataframe<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        crate::result::dataframe(py, self.to_csv())
    }

    /// Draws every stroke with matplotlib, as ``Result.plot`` does.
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
        &self,
        py: Python<'py>,
        ax: Option<Bound<'py, PyAny>>,
        names: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        if self.file.is_compact() {
            return Err(error(
                "a compact result has no samples to draw (write it without --compact)",
            ));
        }
        let title = decomp_render::title(&self.label, self.file.strokes());
        py.import("decomp._plot")?
            .call_method1("plot", (self.strokes(), ax, names, title))
    }

    /// The same JSON as `decomp decompose PATH --json`.
    fn to_json(&self) -> PyResult<String> {
        self.file.to_json().map_err(error)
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
        if self.file.is_compact() {
            return Err(error(
                "a compact result has no samples to draw (write it without --compact)",
            ));
        }
        let label = label.unwrap_or(&self.label);
        crate::result::svg_of(self.file.strokes(), label, names, brush, size, view, flip_y)
    }

    /// The drawing as SVG for notebooks.
    fn _repr_svg_(&self) -> PyResult<String> {
        self.svg(None, true, false, (640, 480), "all", false)
    }

    fn __len__(&self) -> usize {
        self.file.strokes().len()
    }

    fn __getitem__(&self, k: isize) -> PyResult<DecompResult> {
        let n = self.file.strokes().len() as isize;
        let i = if k < 0 { k + n } else { k };
        if !(0..n).contains(&i) {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "stroke {k} of a drawing of {n}"
            )));
        }
        Ok(
            DecompResult::of_record(self.file.strokes()[i as usize].clone())
                .with_label(Some(self.label.clone())),
        )
    }

    fn __repr__(&self) -> String {
        let strokes = self.file.strokes();
        format!(
            "<decomp.Drawing {:?}: {} stroke{}, {} movements of {} ({})>",
            self.label,
            strokes.len(),
            if strokes.len() == 1 { "" } else { "s" },
            self.movements(),
            strokes.first().map_or("", |r| r.set.as_str()),
            strokes
                .first()
                .map_or(String::new(), |r| r.strategy.to_string()),
        )
    }

    /// Pickled as its JSON and its label.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
        let unpickle = slf.getattr("_from_json_labelled")?;
        Ok((unpickle, (slf.get().to_json()?, slf.get().label.clone())))
    }

    /// `from_json` with the label a pickled drawing had.
    #[staticmethod]
    fn _from_json_labelled(text: &str, label: String) -> PyResult<Self> {
        let file = ResultFile::from_json(text).map_err(error)?;
        Ok(Drawing { file, label })
    }
}
