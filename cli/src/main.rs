//! `decomp`: reads demonstrated trajectories as sequences of movement primitives.

mod decompose;
mod demo;
mod error;
mod eval;
mod generate;
mod io;
mod render;
mod sets;
mod summary;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use error::CliResult;

/// Reads a demonstrated trajectory (handwriting, a drawing, a robot demonstration; 2D or 3D) as a
/// sequence of movement primitives.
#[derive(Debug, Parser)]
#[command(
    name = "decomp",
    version,
    after_help = "Examples:
  decomp demo
  decomp decompose letter.csv --set minjerk-7 --json result.json
  decomp sets list

Exit codes: 0 success, 1 runtime failure, 2 bad input or usage."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Decomposes one trajectory into primitives.
    Decompose(decompose::DecomposeArgs),
    /// Lists, samples and shows primitive sets.
    #[command(subcommand)]
    Sets(SetsCommand),
    /// Decomposes built-in handwriting samples with both paper sets and draws the result.
    Demo(demo::DemoArgs),
    /// Writes synthetic trajectories drawn by known primitives (the paper's Section III-B test).
    Generate(generate::GenerateArgs),
    /// Evaluates sets x strategies over datasets: segments, errors, recovery, retention, time.
    Eval(eval::EvalArgs),
}

#[derive(Debug, Subcommand)]
enum SetsCommand {
    /// Lists the built-in sets.
    List,
    /// Prints every primitive of a set at N uniform parameters, as JSON.
    #[command(after_help = "Examples:
  decomp sets sample minjerk-7 --samples 50
  decomp sets sample my-set.ron --samples 100 > my-set.json")]
    Sample {
        /// A built-in name or the path of a RON file.
        #[arg(value_name = "NAME|PATH")]
        set: String,
        /// Points per primitive, uniform in [0, 1].
        #[arg(long, default_value_t = 100)]
        samples: usize,
    },
}

fn run(cli: Cli) -> CliResult {
    match cli.command {
        Command::Decompose(args) => decompose::run(&args),
        Command::Demo(args) => demo::run(&args),
        Command::Generate(args) => generate::run(&args),
        Command::Eval(args) => eval::run(&args),
        Command::Sets(SetsCommand::List) => {
            print!("{}", sets::list()?);
            Ok(())
        }
        Command::Sets(SetsCommand::Sample { set, samples }) => {
            let s = sets::resolve(&set)?;
            print!("{}", sets::sample(&s, samples)?);
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("decomp: {e}");
            ExitCode::from(e.code)
        }
    }
}
