//! `decomp decompose`: one demonstration, one set, one strategy.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::{check_writable, out, outln, write_atomic_with};
use crate::picture::PictureArgs;
use crate::result::{ResultFile, decomposer, solve_demonstration};
use crate::solve_args::SolveArgs;
use crate::summary::summary;
use decomp_io::segments_csv;
use decomp_render::{Panel, title};

/// What `decompose` prints on standard output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OutputFormat {
    /// A summary for people.
    Text,
    /// The result file (the schema in docs/guide/src/json-result.md).
    Json,
    /// One row per segment.
    Csv,
}

/// `decomp decompose` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp decompose letter.csv
  decomp decompose letter.csv --set minjerk-7 --json result.json --svg result.svg
  decomp decompose tablet.csv --columns x=px,y=py,stroke=id --png tablet.png
  cat letter.csv | decomp decompose - --format json > result.json
  decomp decompose letter.csv --format csv > segments.csv
  decomp decompose letter.csv --json summary.json --compact  # the symbols without per-sample arrays")]
pub struct DecomposeArgs {
    /// Input: CSV (header x,y or x,y,z or numbered joints j1..jD, optional t and stroke; or 2 to
    /// 64 numbers per line) or JSON points; blank lines or a stroke column separate strokes;
    /// `-` reads stdin.
    pub input: PathBuf,
    #[command(flatten)]
    pub read: ReadArgs,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// What to print on standard output.
    #[arg(long, value_enum, default_value_t = OutputFormat::Text)]
    pub format: OutputFormat,
    /// Writes the result as JSON to this path (`-` for stdout; the summary then goes to stderr).
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// The JSON result without its per-sample arrays (reproduction, demonstration, times):
    /// the segments, errors and history only, a few kilobytes for any length (cannot be
    /// drawn by `plot`).
    #[arg(long)]
    pub compact: bool,
    #[command(flatten)]
    pub picture: PictureArgs,
}

/// Runs `decomp decompose`.
pub fn run(registry: &primitives_learned::Registry, args: &DecomposeArgs) -> CliResult {
    if let Some(p) = &args.json {
        check_writable(p)?;
    }
    args.picture.check()?;
    if args.compact && args.json.is_none() && args.format != OutputFormat::Json {
        return Err(CliError::input(
            "--compact shapes the JSON result: give --json PATH or --format json",
        ));
    }
    let demo = read_demonstration(&args.input, &args.read.options()?)?;
    crate::input::say_notes(&demo);
    let set = args.solve.set(registry)?;
    let results = solve_demonstration(&decomposer(&set)?, args.solve.options()?, &demo)?;
    let file = ResultFile::new(&demo, &results);
    // Render the pictures before writing anything, so an error leaves no file behind; the JSON
    // is streamed to its file (through a temporary one) or to standard output, never held
    // whole (10^6 samples make about 100 MB of it).
    let compact = args.compact.then(|| file.compact());
    let written = compact.as_ref().unwrap_or(&file);
    let write_json =
        |w: &mut dyn std::io::Write| written.write_json(w).map_err(std::io::Error::other);
    let pictures = args.picture.render(
        &[Panel {
            title: title(&demo.label, file.strokes()),
            strokes: file.strokes(),
            style: args.picture.style(),
        }][..],
        1,
    )?;
    // Standard output carries at most one file: the JSON result, a picture, or the
    // --format json|csv table; the text summary then moves to standard error.
    let dash = |p: &Option<PathBuf>| p.as_deref() == Some(std::path::Path::new("-"));
    let to_stdout = [
        dash(&args.json),
        dash(&args.picture.svg),
        dash(&args.picture.png),
        args.format != OutputFormat::Text,
    ];
    if to_stdout.iter().filter(|&&b| b).count() > 1 {
        return Err(CliError::input(
            "more than one output goes to standard output (`-` paths, --format json|csv); choose one",
        ));
    }
    let file_to_stdout = to_stdout[..3].iter().any(|&b| b);
    for (k, d) in demo.dots.iter().enumerate() {
        eprintln!(
            "note: {}: stroke {} ({} {}) is a single sample: kept as a dot",
            demo.label,
            d.before + k + 1,
            if demo.label.ends_with(".json") {
                "stroke"
            } else {
                "line"
            },
            d.at
        );
    }
    let strokes = results.len() + demo.dots.len();
    let text: String = results
        .iter()
        .enumerate()
        .map(|(k, r)| {
            // Strokes count in the input's order, the dots among them.
            let number = k + 1 + demo.dots.iter().filter(|d| d.before <= k).count();
            let label = if strokes > 1 {
                format!("{} stroke {number}", demo.label)
            } else {
                demo.label.clone()
            };
            summary(&label, r, file.strokes().get(number - 1))
        })
        .collect();
    match args.format {
        OutputFormat::Text if file_to_stdout => eprint!("{text}"),
        OutputFormat::Text => out!("{text}"),
        OutputFormat::Json => write_atomic_with(std::path::Path::new("-"), write_json)?,
        OutputFormat::Csv => out!("{}", segments_csv(&file)),
    }
    if let Some(path) = &args.json {
        write_atomic_with(path, write_json)?;
    }
    for path in pictures.write()? {
        if args.format == OutputFormat::Text && !file_to_stdout {
            outln!("picture: {}", display(&path));
        }
    }
    Ok(())
}
