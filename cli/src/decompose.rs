//! `decomp decompose`: one trajectory, one set, one strategy.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use decomp_core::{
    Alignment, Brush, Decomposer, Decomposition, Options, StopRule, Strategy, Trajectory,
};

use crate::error::{CliError, CliResult, display};
use crate::io::{read_trajectory, write_atomic};
use crate::render::{Panel, svg};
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
    /// How samples are paired with primitive points [default: arclength].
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

/// `decomp decompose` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp decompose letter.csv
  decomp decompose letter.csv --set minjerk-7 --json result.json --svg result.svg
  cat letter.csv | decomp decompose - --json - > result.json")]
pub struct DecomposeArgs {
    /// Input CSV (header x,y or x,y,z, optional t; or 2-3 numbers per line); `-` reads stdin.
    pub input: PathBuf,
    #[command(flatten)]
    pub solve: SolveArgs,
    /// Writes the result as JSON to this path (`-` for stdout; the summary then goes to stderr).
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Writes a picture of the decomposition as SVG.
    #[arg(long, value_name = "PATH")]
    pub svg: Option<PathBuf>,
}

/// The result as pretty JSON (the schema in the README).
pub fn to_json(r: &Decomposition) -> CliResult<String> {
    serde_json::to_string_pretty(&r.to_record())
        .map(|s| s + "\n")
        .map_err(|e| CliError::runtime(e.to_string()))
}

/// Runs `decomp decompose`.
pub fn run(args: &DecomposeArgs) -> CliResult {
    let traj = read_trajectory(&args.input)?;
    let set = args.solve.set()?;
    let label = display(&args.input);
    let result = solve(&set, args.solve.options()?, &traj, &label)?;
    // Render everything before writing anything, so an error leaves no file behind.
    let json = args.json.as_ref().map(|_| to_json(&result)).transpose()?;
    let picture = match &args.svg {
        Some(_) => Some(svg(
            &[Panel {
                title: format!(
                    "{label} | {} | {} segments",
                    result.set,
                    result.segments.len()
                ),
                demonstration: traj.points(),
                result: &result,
            }],
            1,
            (640, 480),
        )?),
        None => None,
    };
    let text = summary(&label, &result);
    let json_to_stdout = args.json.as_deref() == Some(std::path::Path::new("-"));
    if json_to_stdout {
        eprint!("{text}");
    } else {
        print!("{text}");
    }
    if let (Some(path), Some(j)) = (&args.json, json) {
        write_atomic(path, j.as_bytes())?;
    }
    if let (Some(path), Some(p)) = (&args.svg, picture) {
        write_atomic(path, p.as_bytes())?;
        if !json_to_stdout {
            println!("picture: {}", display(path));
        }
    }
    Ok(())
}
