//! Results as the command writes and reads them: one record per stroke.

use decomp_core::{Brush, Decomposer, Decomposition, DecompositionRecord, Options, Trajectory};
use serde::{Deserialize, Serialize};

use crate::error::{CliError, CliResult};
use crate::input::Demonstration;
use crate::sets::BoxedSet;

/// A decomposed multi-stroke demonstration: one record per stroke, in order.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct StrokesFile {
    /// The input, as named on the command line.
    pub input: String,
    /// One result per stroke.
    pub strokes: Vec<DecompositionRecord>,
}

/// A result file: a single record for a one-stroke input (the schema in the README), or
/// [`StrokesFile`] for several strokes.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ResultFile {
    /// Several strokes.
    Strokes(StrokesFile),
    /// One stroke.
    Single(Box<DecompositionRecord>),
}

impl ResultFile {
    /// The file for `results` of the strokes of `demo`, each with its samples.
    pub fn new(demo: &Demonstration, results: &[Decomposition]) -> Self {
        let mut records: Vec<DecompositionRecord> = results
            .iter()
            .zip(&demo.strokes)
            .map(|(r, t)| r.to_record().with_demonstration(t))
            .collect();
        if records.len() == 1 {
            ResultFile::Single(Box::new(records.remove(0)))
        } else {
            ResultFile::Strokes(StrokesFile {
                input: demo.label.clone(),
                strokes: records,
            })
        }
    }

    /// The per-stroke records.
    pub fn strokes(&self) -> &[DecompositionRecord] {
        match self {
            ResultFile::Strokes(s) => &s.strokes,
            ResultFile::Single(r) => std::slice::from_ref(r),
        }
    }

    /// Pretty JSON with a final newline.
    pub fn to_json(&self) -> CliResult<String> {
        serde_json::to_string_pretty(self)
            .map(|s| s + "\n")
            .map_err(|e| CliError::runtime(e.to_string()))
    }
}

/// All samples of all strokes as one trajectory (for quantities of the whole drawing).
fn concatenated(strokes: &[Trajectory]) -> decomp_core::Result<Trajectory> {
    let dim = strokes.iter().map(Trajectory::dim).max().unwrap_or(2);
    let points = strokes.iter().flat_map(|t| t.points().iter().copied());
    Trajectory::new(dim, points.collect())
}

/// A decomposer for `set` (its tables built once, to share between inputs and threads).
pub fn decomposer(set: &BoxedSet) -> CliResult<Decomposer<'_, BoxedSet>> {
    Decomposer::new(set).map_err(|e| CliError::input(format!("set {}: {e}", set.name())))
}

/// Decomposes every stroke of `demo`. The strokes share one drawing area, so the automatic
/// brush and the noise estimate are taken over all their samples together; a given brush or
/// noise level is used as it is.
pub fn solve_demonstration(
    decomposer: &Decomposer<'_, BoxedSet>,
    options: Options,
    demo: &Demonstration,
) -> CliResult<Vec<Decomposition>> {
    let input_err = |e: decomp_core::Error| CliError::input(format!("{}: {e}", demo.label));
    let mut options = options;
    if demo.strokes.len() > 1 {
        let all = concatenated(&demo.strokes).map_err(input_err)?;
        if matches!(options.brush, Brush::Auto | Brush::Floored(_)) {
            let precision = options.precision.unwrap_or(decomposer.source().precision());
            options.brush = Brush::Width(options.brush.width(precision, &all).map_err(input_err)?);
        }
        if options.noise.is_none() {
            options.noise = Some(all.noise_sigma());
        }
    }
    demo.strokes
        .iter()
        .enumerate()
        .map(|(k, t)| {
            decomposer.decompose_with(t, &options).map_err(|e| {
                if demo.strokes.len() > 1 {
                    CliError::input(format!("{}: stroke {}: {e}", demo.label, k + 1))
                } else {
                    input_err(e)
                }
            })
        })
        .collect()
}
