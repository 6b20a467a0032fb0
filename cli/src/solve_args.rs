//! The solver flags shared by every command that decomposes: set, strategy, alignment, stop
//! test, brush, noise, anchors and rests.

use std::str::FromStr;

use clap::Args;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use decomp_core::{
    Alignment, Anchors, Brush, Decomposer, Decomposition, Options, RestRule, StopRule, Strategy,
    Trajectory,
};

use crate::error::{CliError, CliResult};
use crate::sets::{BoxedSet, resolve};

/// A clap value parser for a core enum: its values (with their descriptions for `--help`) are
/// the enum's own spellings, parsed by its `FromStr`, so the command line, the options and the
/// JSON record name every value the same way.
pub fn values<T>(
    all: &[T],
    name: fn(&T) -> &'static str,
    about: fn(&T) -> &'static str,
) -> impl TypedValueParser<Value = T>
where
    T: FromStr<Err = decomp_core::Error> + Clone + Send + Sync + 'static,
{
    let possible: Vec<PossibleValue> = all
        .iter()
        .map(|v| PossibleValue::new(name(v)).help(about(v)))
        .collect();
    PossibleValuesParser::new(possible).try_map(|s: String| s.parse::<T>())
}

/// `--strategy`'s parser.
pub fn strategy_values() -> impl TypedValueParser<Value = Strategy> {
    values(&Strategy::ALL, |s| s.as_str(), |s| s.about())
}

/// The set and strategy of a decomposition, plus its [`TuneArgs`].
#[derive(Debug, Clone, Args)]
pub struct SolveArgs {
    /// Primitive set: a built-in name (minjerk-51, minjerk-7) or the path of a RON file.
    #[arg(long, default_value = "minjerk-51", value_name = "NAME|PATH")]
    pub set: String,
    /// Search strategy.
    #[arg(long, value_parser = strategy_values(), default_value_t = Strategy::Refined)]
    pub strategy: Strategy,
    #[command(flatten)]
    pub tune: TuneArgs,
}

/// Solver options shared by every command that decomposes.
#[derive(Debug, Clone, Args)]
pub struct TuneArgs {
    /// How samples are paired with primitive points [default: arclength for paper, best for
    /// refined and optimal].
    #[arg(long, value_parser = values(&Alignment::ALL, |a| a.as_str(), |a| a.about()))]
    pub align: Option<Alignment>,
    /// The stop test [default: crossing for paper, within for refined and optimal].
    #[arg(long, value_parser = values(&StopRule::ALL, |r| r.kind(), |r| r.about()))]
    pub stop_rule: Option<StopRule>,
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
    #[arg(long, value_parser = values(&Anchors::ALL, |a| a.as_str(), |a| a.about()))]
    pub anchors: Option<Anchors>,
    /// Shortest rest (the trajectory still within 4 sigma of its noise): `0.5s` for inputs with
    /// times, `80` samples for inputs without, both as `0.5s,80`, or `off` to read every
    /// sample as movement [default: 0.25s,50].
    #[arg(long, value_name = "SECONDSs|SAMPLES|off", allow_hyphen_values = true)]
    pub min_rest: Option<String>,
    /// Time limit per trajectory (each stroke of an input), seconds: a run that runs out keeps
    /// the decomposition it has, marked `termination: timeout` in the result and the summary.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub timeout: Option<f64>,
}

/// Parses `--min-rest` ([`RestRule::parse`]).
pub fn rest_rule(text: &str) -> CliResult<Option<RestRule>> {
    RestRule::parse(text).map_err(|e| CliError::input(format!("--min-rest: {e}")))
}

impl SolveArgs {
    /// The solver options these flags ask for.
    pub fn options(&self) -> CliResult<Options> {
        let mut o = self.tune.options()?;
        o.strategy = self.strategy;
        Ok(o)
    }

    /// The chosen set, through the command's registry.
    pub fn set(&self, registry: &primitives_learned::Registry) -> CliResult<BoxedSet> {
        resolve(registry, &self.set)
    }
}

impl TuneArgs {
    /// The solver options these flags ask for (default strategy).
    pub fn options(&self) -> CliResult<Options> {
        let mut o = Options::default();
        o.alignment = self.align;
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return Err(CliError::input(format!(
                "--tolerance must be finite and > 0, got {}",
                self.tolerance
            )));
        }
        o.stop_rule = self.stop_rule.map(|r| match r {
            StopRule::Within(_) => StopRule::Within(self.tolerance),
            other => other,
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
        o.anchors = self.anchors;
        if let Some(text) = &self.min_rest {
            o.rests = rest_rule(text)?;
        }
        if let Some(t) = self.timeout {
            if !(t.is_finite() && t > 0.0) {
                return Err(CliError::input(format!(
                    "--timeout must be a finite number of seconds > 0, got {t}"
                )));
            }
            o.time_limit = Some(std::time::Duration::from_secs_f64(t.min(1e9)));
        }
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
