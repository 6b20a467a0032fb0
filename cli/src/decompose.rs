//! `decomp decompose`: one trajectory, one set, one strategy.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use decomp_core::{
    Alignment, Anchors, Brush, Decomposer, Decomposition, Options, StopRule, Strategy, Trajectory,
};

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::write_atomic;
use crate::io::{out, outln};
use crate::picture::PictureArgs;
use crate::render::Panel;
use crate::result::{ResultFile, decomposer, solve_demonstration};
use crate::sets::{BoxedSet, resolve};
use crate::summary::summary;

/// Search strategy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StrategyArg {
    /// The paper's greedy loop (Algorithms 1-3).
    Paper,
    /// The paper's process with better split points, then moves, merges and re-splits.
    Refined,
    /// The fewest segments that pass the stop test (dynamic programming; slower).
    Optimal,
}

impl StrategyArg {
    /// The solver's strategy.
    pub fn strategy(self) -> Strategy {
        match self {
            StrategyArg::Paper => Strategy::Paper,
            StrategyArg::Refined => Strategy::Refined,
            StrategyArg::Optimal => Strategy::Optimal,
        }
    }
}

/// Sample-to-primitive pairing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AlignArg {
    /// Equal normalised time (the paper's Appendix A).
    Time,
    /// Equal normalised arc length.
    Arclength,
    /// Per segment, time or arc length, whichever fits the best primitive better.
    Best,
}

/// Stop test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StopArg {
    /// Needs work while the demonstration crosses the brush band from one side to the other.
    Crossing,
    /// Needs work while any sample lies outside the brush band.
    Band,
    /// Needs work while a sample is farther than --tolerance brush widths from its paired primitive point.
    Within,
}

/// Where the primitives' ends lie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AnchorsArg {
    /// On the decomposition points' samples (the paper's placement).
    Samples,
    /// Where they explain all samples best (least squares; 2D).
    LeastSquares,
}

/// The set and strategy of a decomposition, plus its [`TuneArgs`].
#[derive(Debug, Clone, Args)]
pub struct SolveArgs {
    /// Primitive set: a built-in name (minjerk-51, minjerk-7) or the path of a RON file.
    #[arg(long, default_value = "minjerk-51", value_name = "NAME|PATH")]
    pub set: String,
    /// Search strategy.
    #[arg(long, value_enum, default_value_t = StrategyArg::Refined)]
    pub strategy: StrategyArg,
    #[command(flatten)]
    pub tune: TuneArgs,
}

/// Solver options shared by every command that decomposes.
#[derive(Debug, Clone, Args)]
pub struct TuneArgs {
    /// How samples are paired with primitive points [default: arclength for paper, best for
    /// refined and optimal].
    #[arg(long, value_enum)]
    pub align: Option<AlignArg>,
    /// The stop test [default: crossing for paper, within for refined and optimal].
    #[arg(long, value_enum)]
    pub stop_rule: Option<StopArg>,
    /// Tolerance of `--stop-rule within`: the largest aligned error accepted, in brush widths.
    #[arg(long, value_name = "F", default_value_t = StopRule::DEFAULT_TOLERANCE, allow_negative_numbers = true)]
    pub tolerance: f64,
    /// Overrides the set's precision (brush width as a fraction of the drawing area).
    #[arg(long, value_name = "F", allow_negative_numbers = true)]
    pub precision: Option<f64>,
    /// Shortest side of the drawing area, input units (default: from the demonstration).
    #[arg(
        long,
        value_name = "LEN",
        conflicts_with = "brush",
        allow_negative_numbers = true
    )]
    pub drawing_area: Option<f64>,
    /// Brush width in input units (overrides precision and drawing area).
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub brush: Option<f64>,
    /// The automatic drawing area is at least F times as wide as long [default: 0.5].
    #[arg(long, value_name = "F", conflicts_with_all = ["brush", "drawing_area"], allow_negative_numbers = true)]
    pub area_floor: Option<f64>,
    /// Measurement noise sigma in input units that the within test allows 3 sigma for; `auto`
    /// estimates it from the demonstration, 0 treats the data as exact.
    #[arg(
        long,
        value_name = "auto|SIGMA",
        default_value = "auto",
        allow_negative_numbers = true
    )]
    pub noise: String,
    /// Where the primitives' ends lie [default: samples for paper, least-squares for refined and
    /// optimal].
    #[arg(long, value_enum)]
    pub anchors: Option<AnchorsArg>,
}

impl SolveArgs {
    /// The solver options these flags ask for.
    pub fn options(&self) -> CliResult<Options> {
        let mut o = self.tune.options()?;
        o.strategy = self.strategy.strategy();
        Ok(o)
    }

    /// The chosen set.
    pub fn set(&self) -> CliResult<BoxedSet> {
        resolve(&self.set)
    }
}

impl TuneArgs {
    /// The solver options these flags ask for (default strategy).
    pub fn options(&self) -> CliResult<Options> {
        let mut o = Options::default();
        o.alignment = self.align.map(|a| match a {
            AlignArg::Time => Alignment::Time,
            AlignArg::Arclength => Alignment::ArcLength,
            AlignArg::Best => Alignment::Best,
        });
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(CliError::input(format!(
                "--tolerance must be finite and > 0, got {}",
                self.tolerance
            )));
        }
        o.stop_rule = self.stop_rule.map(|r| match r {
            StopArg::Crossing => StopRule::Crossing,
            StopArg::Band => StopRule::Band,
            StopArg::Within => StopRule::Within(self.tolerance),
        });
        o.precision = self.precision;
        o.brush = match (self.brush, self.drawing_area, self.area_floor) {
            (Some(w), _, _) => Brush::Width(w),
            (None, Some(side), _) => Brush::DrawingArea(side),
            (None, None, Some(f)) => Brush::Floored(f),
            (None, None, None) => Brush::Auto,
        };
        o.noise = match self.noise.as_str() {
            "auto" => None,
            v => match v.parse::<f64>() {
                Ok(sigma) if sigma.is_finite() && sigma >= 0.0 => Some(sigma),
                _ => {
                    return Err(CliError::input(format!(
                        "--noise must be `auto` or a finite number >= 0, got `{v}`"
                    )));
                }
            },
        };
        o.anchors = self.anchors.map(|a| match a {
            AnchorsArg::Samples => Anchors::Samples,
            AnchorsArg::LeastSquares => Anchors::LeastSquares,
        });
        Ok(o)
    }
}

/// Runs the solver, turning its errors into messages about `label`.
pub fn solve(
    set: &BoxedSet,
    options: Options,
    traj: &Trajectory,
    label: &str,
) -> CliResult<Decomposition> {
    let d =
        Decomposer::new(set).map_err(|e| CliError::input(format!("set {}: {e}", set.name())))?;
    d.options(options)
        .decompose(traj)
        .map_err(|e| CliError::input(format!("{label}: {e}")))
}

/// What `decompose` prints on standard output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OutputFormat {
    /// A summary for people.
    Text,
    /// The result file (the schema in the README).
    Json,
    /// One row per segment.
    Csv,
}

/// `decomp decompose` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp decompose letter.csv
  decomp decompose letter.csv --set minjerk-7 --json result.json --svg result.svg
  decomp decompose word.csv --columns x=px,y=py,stroke=id --png word.png
  cat letter.csv | decomp decompose - --format json > result.json
  decomp decompose letter.csv --format csv | column -s, -t")]
pub struct DecomposeArgs {
    /// Input: CSV (header x,y or x,y,z, optional t and stroke; or 2-3 numbers per line) or JSON
    /// points; blank lines or a stroke column separate strokes; `-` reads stdin.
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
    #[command(flatten)]
    pub picture: PictureArgs,
}

/// Quotes a CSV field when it holds a comma, a quote or a line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The segments of every stroke as CSV, one row per segment.
pub fn segments_csv(file: &ResultFile) -> String {
    let mut out = String::from(
        "stroke,segment,start,end,primitive,primitive_index,origin_x,origin_y,origin_z,scale,angle,mirrored,max_error,mse,accepted\n",
    );
    for (k, r) in file.strokes().iter().enumerate() {
        for (i, s) in r.segments.iter().enumerate() {
            let o = &s.transform.origin;
            let c = |j: usize| o.get(j).copied().unwrap_or(0.0);
            out += &format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                k + 1,
                i + 1,
                s.start,
                s.end,
                csv_field(&s.primitive),
                s.primitive_index,
                c(0),
                c(1),
                c(2),
                s.transform.scale,
                s.transform.angle,
                s.transform.mirrored,
                s.max_error,
                s.mse,
                s.accepted
            );
        }
    }
    out
}

/// The panel title of a result.
pub fn title(label: &str, strokes: &[decomp_core::DecompositionRecord]) -> String {
    let segments: usize = strokes.iter().map(|r| r.segments.len()).sum();
    let set = strokes.first().map_or("", |r| r.set.as_str());
    let strategy = strokes.first().map_or("", |r| r.strategy.as_str());
    let s = if strokes.len() > 1 {
        format!(" | {} strokes", strokes.len())
    } else {
        String::new()
    };
    format!("{label} | {set} | {strategy} | {segments} segments{s}")
}

/// Runs `decomp decompose`.
pub fn run(args: &DecomposeArgs) -> CliResult {
    let demo = read_demonstration(&args.input, &args.read.options()?)?;
    let set = args.solve.set()?;
    let results = solve_demonstration(&decomposer(&set)?, args.solve.options()?, &demo)?;
    let file = ResultFile::new(&demo, &results);
    // Render everything before writing anything, so an error leaves no file behind.
    let json = file.to_json()?;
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
    let text: String = results
        .iter()
        .enumerate()
        .map(|(k, r)| {
            let label = if results.len() > 1 {
                format!("{} stroke {}", demo.label, k + 1)
            } else {
                demo.label.clone()
            };
            summary(&label, r)
        })
        .collect();
    match args.format {
        OutputFormat::Text if file_to_stdout => eprint!("{text}"),
        OutputFormat::Text => out!("{text}"),
        OutputFormat::Json => out!("{json}"),
        OutputFormat::Csv => out!("{}", segments_csv(&file)),
    }
    if let Some(path) = &args.json {
        write_atomic(path, json.as_bytes())?;
    }
    for path in pictures.write()? {
        if args.format == OutputFormat::Text && !file_to_stdout {
            outln!("picture: {}", display(&path));
        }
    }
    Ok(())
}
