//! The solver flags shared by every command that decomposes, made from the one table of solver
//! options in the core ([`SOLVER_OPTIONS`]), from which the Python package's keyword arguments
//! are made too: names, defaults, values, help.

use std::str::FromStr;

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches};
use decomp_core::{
    Decomposer, Decomposition, OptionDefault, OptionSpec, OptionValues, Options, SET,
    SOLVER_OPTIONS, STRATEGY, Strategy, Trajectory, ValueKind,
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

/// The heading solver options are listed under in `--help`.
const HEADING: &str = "Solver options";

/// The clap argument of one solver option, from its spec: the flag, placeholder, help (with
/// the default, or how it is decided), names to choose from, conflicts.
fn arg(spec: &OptionSpec) -> Arg {
    let mut a = Arg::new(spec.name)
        .long(spec.flag()[2..].to_string())
        .value_name(spec.value_name)
        .action(ArgAction::Set)
        .allow_negative_numbers(true)
        .help_heading(HEADING);
    a = match spec.default {
        OptionDefault::Value(v) => a.help(spec.help).default_value(v),
        OptionDefault::Decided(how) => a.help(format!("{} [default: {how}]", spec.help)),
    };
    if spec.kind == ValueKind::Text {
        // `--min-rest -1s` reaches the option's own check, which says what is wrong.
        a = a.allow_hyphen_values(true);
    }
    if spec.kind == ValueKind::Name {
        let possible: Vec<PossibleValue> = (spec.values)()
            .into_iter()
            .map(|(name, about)| PossibleValue::new(name).help(about))
            .collect();
        a = a.value_parser(PossibleValuesParser::new(possible));
    }
    a.conflicts_with_all(spec.conflicts)
}

/// Adds the solver options `keep` selects to `cmd`.
fn augment(cmd: clap::Command, keep: fn(&str) -> bool) -> clap::Command {
    cmd.args(SOLVER_OPTIONS.iter().filter(|o| keep(o.name)).map(arg))
}

/// The options `keep` selects that the command line gave (defaults are the spec's).
fn given(m: &ArgMatches, keep: fn(&str) -> bool) -> OptionValues {
    let mut values = OptionValues::default();
    for o in SOLVER_OPTIONS.iter().filter(|o| keep(o.name)) {
        let explicit = m.value_source(o.name) == Some(ValueSource::CommandLine);
        if let (true, Some(v)) = (explicit, m.get_one::<String>(o.name)) {
            // Names come from the spec's table, so the option is known.
            let _ = values.set(o.name, v.clone());
        }
    }
    values
}

fn all_but_set_and_strategy(name: &str) -> bool {
    name != SET && name != STRATEGY
}

fn all_but_set(name: &str) -> bool {
    name != SET
}

/// A solver option's error as the command line words it: the flag, then what is wrong.
pub fn option_error(e: decomp_core::Error) -> CliError {
    match e {
        decomp_core::Error::InvalidOption { name, message } => {
            let flag = decomp_core::solver_option(name).map_or(name.to_string(), |o| o.flag());
            CliError::input(format!("{flag}: {message}"))
        }
        e => CliError::input(e.to_string()),
    }
}

/// Every solver option ([`SOLVER_OPTIONS`]): the set, the strategy and the [`TuneArgs`].
#[derive(Debug, Clone)]
pub struct SolveArgs {
    /// The primitive set's name or path.
    pub set: String,
    values: OptionValues,
}

/// The solver options but the set and the strategy (for commands that take lists of those).
#[derive(Debug, Clone)]
pub struct TuneArgs {
    values: OptionValues,
}

impl clap::FromArgMatches for SolveArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let set = m.get_one::<String>(SET).cloned().unwrap_or_default();
        Ok(SolveArgs {
            set,
            values: given(m, all_but_set),
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl clap::Args for SolveArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        augment(cmd, |_| true)
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl clap::FromArgMatches for TuneArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        Ok(TuneArgs {
            values: given(m, all_but_set_and_strategy),
        })
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        *self = Self::from_arg_matches(m)?;
        Ok(())
    }
}

impl clap::Args for TuneArgs {
    fn augment_args(cmd: clap::Command) -> clap::Command {
        augment(cmd, all_but_set_and_strategy)
    }

    fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
        Self::augment_args(cmd)
    }
}

impl SolveArgs {
    /// The solver options these flags ask for.
    pub fn options(&self) -> CliResult<Options> {
        self.values.options().map_err(option_error)
    }

    /// The chosen set, through the command's registry.
    pub fn set(&self, registry: &primitives_learned::Registry) -> CliResult<BoxedSet> {
        resolve(registry, &self.set)
    }
}

impl TuneArgs {
    /// The solver options these flags ask for (default strategy).
    pub fn options(&self) -> CliResult<Options> {
        self.values.options().map_err(option_error)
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
