//! A drawing of several strokes: one drawing area, so one brush and one noise level for all.

use decomp_core::{Brush, Decomposer, Decomposition, Options, PrimitiveSource, Trajectory};

use crate::{Demonstration, Result};

/// All samples of all strokes as one trajectory (for quantities of the whole drawing).
pub fn concatenated(strokes: &[Trajectory]) -> decomp_core::Result<Trajectory> {
    let dim = strokes.iter().map(Trajectory::dim).max().unwrap_or(2);
    let points = strokes.iter().flat_map(|t| t.points().iter().copied());
    Trajectory::new(dim, points.collect())
}

/// Decomposes every stroke of `demo`. The strokes share one drawing area, so the automatic
/// brush ([`Brush::Auto`], [`Brush::Floored`]) and the noise estimate are taken over all their
/// samples together; a given brush or noise level is used as it is. A failing stroke's error is
/// returned with its 1-based number.
///
/// ```
/// use decomp_core::{Decomposer, Options, PrimitiveSource, Vec3};
/// use decomp_io::{Demonstration, ReadOptions, decompose_drawing};
/// # struct Line;
/// # impl PrimitiveSource for Line {
/// #     fn name(&self) -> &str { "line" }
/// #     fn precision(&self) -> f64 { 0.05 }
/// #     fn len(&self) -> usize { 1 }
/// #     fn primitive_name(&self, _: usize) -> &str { "straight" }
/// #     fn eval_into(&self, _: usize, s: &[f64], out: &mut [Vec3]) {
/// #         for (o, &s) in out.iter_mut().zip(s) { *o = Vec3::new(s, 0.0, 0.0); }
/// #     }
/// # }
/// // A small stroke and a large one: both drawn with the brush of the whole drawing.
/// let text = "x,y\n0,0\n0.1,0\n\n0,1\n10,1\n";
/// let demo = Demonstration::from_text(text, "two.csv", &ReadOptions::default())?;
/// let results = decompose_drawing(&Decomposer::new(&Line)?, Options::default(), &demo)?;
/// assert_eq!(results.len(), 2);
/// assert_eq!(results[0].brush, results[1].brush);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn decompose_drawing<S: PrimitiveSource + ?Sized>(
    decomposer: &Decomposer<'_, S>,
    options: Options,
    demo: &Demonstration,
) -> Result<Vec<Decomposition>, StrokeError> {
    let mut options = options;
    let whole = |e| StrokeError {
        stroke: None,
        error: e,
    };
    if demo.strokes.len() > 1 {
        let all = concatenated(&demo.strokes).map_err(whole)?;
        if matches!(options.brush, Brush::Auto | Brush::Floored(_)) {
            let precision = options.precision.unwrap_or(decomposer.source().precision());
            options.brush = Brush::Width(options.brush.width(precision, &all).map_err(whole)?);
        }
        if options.noise.is_none() {
            options.noise = Some(all.noise_sigma());
        }
    }
    let several = demo.strokes.len() > 1;
    demo.strokes
        .iter()
        .enumerate()
        .map(|(k, t)| {
            decomposer
                .decompose_with(t, &options)
                .map_err(|error| StrokeError {
                    stroke: several.then_some(k + 1),
                    error,
                })
        })
        .collect()
}

/// A stroke of a drawing that could not be decomposed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{error}", stroke.map_or_else(String::new, |k| format!("stroke {k}: ")))]
pub struct StrokeError {
    /// The stroke's 1-based number; `None` for the drawing as a whole, or its only stroke.
    pub stroke: Option<usize>,
    /// What the solver said.
    pub error: decomp_core::Error,
}
