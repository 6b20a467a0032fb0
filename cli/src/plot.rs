//! `decomp plot`: draws a saved result.

use std::path::PathBuf;

use clap::Args;

use crate::error::{CliError, CliResult, display};
use crate::io::{outln, read_text};
use crate::picture::PictureArgs;
use crate::result::ResultFile;
use decomp_render::{Panel, title};

/// `decomp plot` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp decompose letter.csv --json result.json
  decomp plot result.json --svg result.svg --draw-brush
  decomp plot result.json --png result.png --size 1024x768")]
pub struct PlotArgs {
    /// A result written by `decompose --json` or `batch`; `-` reads stdin.
    pub result: PathBuf,
    #[command(flatten)]
    pub picture: PictureArgs,
}

/// Reads a result file, checking that it can be drawn.
pub fn read_result(path: &std::path::Path) -> CliResult<ResultFile> {
    let text = read_text(path)?;
    let file = ResultFile::from_json(&text).map_err(|e| {
        CliError::in_file(path, e)
            .hint("expected the JSON that `decomp decompose --json` or `decomp batch` writes")
    })?;
    Ok(file)
}

/// Runs `decomp plot`.
pub fn run(args: &PlotArgs) -> CliResult {
    if args.picture.svg.is_none() && args.picture.png.is_none() {
        return Err(CliError::input(
            "nothing to draw: give --svg PATH and/or --png PATH",
        ));
    }
    args.picture.check()?;
    let file = read_result(&args.result)?;
    if file.is_compact() {
        return Err(CliError::input(format!(
            "{}: a compact result (written with --compact: no reproduction or demonstration \
             samples) cannot be drawn; decompose again without --compact",
            display(&args.result)
        )));
    }
    let label = match &file {
        ResultFile::Strokes(s) => s.input.clone(),
        ResultFile::Single(_) => display(&args.result),
    };
    let panels = [Panel {
        title: title(&label, file.strokes()),
        strokes: file.strokes(),
        style: args.picture.style(),
    }];
    for path in args.picture.render(&panels[..], 1)?.write()? {
        outln!("picture: {}", display(&path));
    }
    Ok(())
}
