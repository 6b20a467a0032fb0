//! The solver flags shared by every command that decomposes: set, strategy, alignment, stop
//! test, brush, noise and anchors.

use clap::{Args, ValueEnum};
use decomp_core::{
    Alignment, Anchors, Brush, Decomposer, Decomposition, Options, StopRule, Strategy, Trajectory,
};

use crate::error::{CliError, CliResult};
use crate::sets::{BoxedSet, resolve};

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
    /// Where they explain all samples best (least squares).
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
