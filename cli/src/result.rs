//! Results as the command writes and reads them: one record per stroke (`decomp-io`'s result
//! files), and the decomposition of a drawing's strokes with one brush.

use decomp_core::{Decomposer, Decomposition, Options};

pub use decomp_io::ResultFile;

use crate::error::{CliError, CliResult};
use crate::input::Demonstration;
use crate::sets::BoxedSet;

/// A decomposer for `set` (its tables built once, to share between inputs and threads).
pub fn decomposer(set: &BoxedSet) -> CliResult<Decomposer<'_, BoxedSet>> {
    Decomposer::new(set).map_err(|e| CliError::input(format!("set {}: {e}", set.name())))
}

/// Decomposes every stroke of `demo` with one brush and noise level for the drawing
/// ([`Decomposer::decompose_drawing`]); errors name the input and the stroke.
pub fn solve_demonstration(
    decomposer: &Decomposer<'_, BoxedSet>,
    options: Options,
    demo: &Demonstration,
) -> CliResult<Vec<Decomposition>> {
    decomposer
        .decompose_drawing(&demo.strokes, &options)
        .map_err(|e| CliError::input(format!("{}: {e}", demo.label)))
}
