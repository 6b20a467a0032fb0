//! A drawing of several strokes (pen-down movements): one drawing area, so one brush and one
//! noise level for all its strokes.

use crate::{Brush, Decomposer, Decomposition, Options, PrimitiveSource, Result, Trajectory};

impl Trajectory {
    /// All samples of all `strokes` as one trajectory, in order (for quantities of a whole
    /// drawing: its extent, its noise); of the largest dimension among them.
    ///
    /// ```
    /// use decomp_core::Trajectory;
    /// let a = Trajectory::from_xy(&[[0.0, 0.0], [1.0, 0.0]])?;
    /// let b = Trajectory::from_xy(&[[5.0, 5.0], [6.0, 5.0]])?;
    /// assert_eq!(Trajectory::concatenated(&[a, b])?.len(), 4);
    /// # Ok::<(), decomp_core::Error>(())
    /// ```
    pub fn concatenated(strokes: &[Trajectory]) -> Result<Trajectory> {
        let dim = strokes.iter().map(Trajectory::dim).max().unwrap_or(2);
        if dim > 3 {
            // Joint-space strokes have one dimension: no lower one is lifted into it.
            let mut coords = Vec::new();
            for (index, t) in strokes.iter().enumerate() {
                if t.dim() != dim {
                    return Err(crate::Error::RaggedSample {
                        index,
                        expected: dim,
                        found: t.dim(),
                    });
                }
                coords.extend((0..t.len()).flat_map(|k| t.sample(k)));
            }
            return Trajectory::from_flat(dim, coords);
        }
        let points = strokes.iter().flat_map(|t| t.points().iter().copied());
        Trajectory::new(dim, points.collect())
    }
}

impl<S: PrimitiveSource + ?Sized> Decomposer<'_, S> {
    /// Decomposes every stroke of a drawing under `options`. The strokes share one drawing
    /// area: with more than one stroke, an automatic brush ([`Brush::Auto`],
    /// [`Brush::Floored`]) is the width of the whole drawing's, and the noise level
    /// (when not given) is estimated over all the strokes' samples together
    /// ([`Trajectory::concatenated`]); a given brush or noise is used as it is. One stroke is
    /// read exactly as [`Decomposer::decompose_with`] reads it. A failing stroke's error carries
    /// its 1-based number.
    ///
    /// ```
    /// use decomp_core::{Decomposer, Options, PrimitiveSource, Trajectory, Vec3};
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
    /// let strokes = [
    ///     Trajectory::from_xy(&[[0.0, 0.0], [0.1, 0.0]])?,
    ///     Trajectory::from_xy(&[[0.0, 1.0], [10.0, 1.0]])?,
    /// ];
    /// let results = Decomposer::new(&Line)?.decompose_drawing(&strokes, &Options::default())?;
    /// assert_eq!(results.len(), 2);
    /// assert_eq!(results[0].brush, results[1].brush);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn decompose_drawing(
        &self,
        strokes: &[Trajectory],
        options: &Options,
    ) -> std::result::Result<Vec<Decomposition>, StrokeError> {
        let mut options = *options;
        let whole = |error| StrokeError {
            stroke: None,
            error,
        };
        let several = strokes.len() > 1;
        if several {
            let all = Trajectory::concatenated(strokes).map_err(whole)?;
            if matches!(options.brush, Brush::Auto | Brush::Floored(_)) {
                let precision = options.precision.unwrap_or(self.source().precision());
                options.brush = Brush::Width(options.brush.width(precision, &all).map_err(whole)?);
            }
            if options.noise.is_none() {
                options.noise = Some(all.noise_sigma());
            }
        }
        strokes
            .iter()
            .enumerate()
            .map(|(k, t)| {
                self.decompose_with(t, &options)
                    .map_err(|error| StrokeError {
                        stroke: several.then_some(k + 1),
                        error,
                    })
            })
            .collect()
    }
}

/// A stroke of a drawing that could not be decomposed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{error}", stroke.map_or_else(String::new, |k| format!("stroke {k}: ")))]
pub struct StrokeError {
    /// The stroke's 1-based number; `None` for the drawing as a whole, or its only stroke.
    pub stroke: Option<usize>,
    /// What the solver said.
    pub error: crate::Error,
}
