//! `decomp`: reads demonstrated trajectories as sequences of movement primitives.

mod animate;
mod batch;
mod classify;
mod decompose;
mod demo;
mod dmp;
mod error;
mod eval;
mod generate;
mod input;
mod interrupt;
mod io;
mod learn;
mod picture;
mod plot;
mod report;
mod result;
mod sets;
mod solve_args;
mod stream;
mod summary;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use error::CliResult;
use io::{out, outln};

/// Reads a demonstrated trajectory (handwriting, a drawing, a robot demonstration; 2D or 3D) as a
/// sequence of movement primitives.
#[derive(Debug, Parser)]
#[command(
    name = "decomp",
    version,
    after_help = "Examples:
  decomp demo
  decomp decompose letter.csv --set minjerk-7 --json result.json --svg result.svg
  decomp batch letters/ --out results/
  tail -f arm.log | decomp stream --brush 0.01
  decomp plot results/a_01.json --png a_01.png
  decomp animate letter.csv --out steps.gif
  decomp sets show minjerk-7 --svg minjerk-7.svg
  decomp dmp learn a.csv b.csv --out mine.ron && decomp decompose word.csv --set mine.ron

Exit codes: 0 success, 1 runtime failure, 2 bad input or usage."
)]
struct Cli {
    /// Lets set files load plugin libraries, which run code of their own (docs/sets.md).
    #[arg(long, global = true)]
    allow_plugins: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Decomposes one trajectory (one or more strokes) into primitives.
    Decompose(decompose::DecomposeArgs),
    /// Decomposes many inputs in parallel: one result per input and a summary table.
    Batch(batch::BatchArgs),
    /// Reads a demonstration from standard input as it arrives and writes each segment once
    /// it is final (JSON lines).
    Stream(stream::StreamArgs),
    /// Draws a saved result as SVG or PNG.
    Plot(plot::PlotArgs),
    /// Animates the decomposition step by step (SVG or GIF).
    Animate(animate::AnimateArgs),
    /// Writes one self-contained HTML page to browse many results and evaluations.
    Report(report::ReportArgs),
    /// Lists, samples and shows primitive sets.
    #[command(subcommand)]
    Sets(SetsCommand),
    /// Decomposes built-in handwriting samples with both paper sets and draws the result.
    Demo(demo::DemoArgs),
    /// Writes synthetic trajectories drawn by known primitives (the paper's Section III-B test).
    Generate(generate::GenerateArgs),
    /// Evaluates sets x strategies over datasets: segments, errors, recovery, retention, time.
    Eval(eval::EvalArgs),
    /// Learns a primitive repertoire from a corpus: fine decomposition, clustering, refinement.
    Learn(learn::LearnArgs),
    /// Dynamic Movement Primitives: learns DMP sets from demonstrations.
    #[command(subcommand)]
    Dmp(dmp::DmpCommand),
    /// Recognition from the decomposition: trains a model on labelled data, labels new inputs.
    #[command(subcommand)]
    Classify(classify::ClassifyCommand),
}

#[derive(Debug, Subcommand)]
enum SetsCommand {
    /// Lists the built-in sets.
    #[command(after_help = "Examples:
  decomp sets list
  decomp sets show minjerk-51")]
    List,
    /// Describes a set: its primitives as a table, optionally a gallery picture (the paper's Fig. 2).
    #[command(after_help = "Examples:
  decomp sets show minjerk-7
  decomp sets show minjerk-51 --svg minjerk-51.svg
  decomp sets show my-set.ron --png my-set.png --size 160x120")]
    Show {
        /// A built-in name or the path of a RON file.
        #[arg(value_name = "NAME|PATH")]
        set: String,
        #[command(flatten)]
        picture: GalleryArgs,
    },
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
    /// Rewrites a set file of an older dialect (`MinJerkSpec(...)`, `DmpSet(...)`) in the one format.
    #[command(after_help = "Examples:
  decomp sets convert old-set.ron --out new-set.ron")]
    Convert {
        /// The set file to convert.
        #[arg(value_name = "OLD.ron")]
        set: std::path::PathBuf,
        /// The file to write (`-` for standard output).
        #[arg(long, value_name = "NEW.ron")]
        out: std::path::PathBuf,
    },
}

/// Picture flags of `sets show`.
#[derive(Debug, Clone, clap::Args)]
struct GalleryArgs {
    /// Writes the gallery as SVG.
    #[arg(long, value_name = "PATH")]
    svg: Option<std::path::PathBuf>,
    /// Writes the gallery as PNG.
    #[arg(long, value_name = "PATH")]
    png: Option<std::path::PathBuf>,
    /// Size of one primitive's panel, pixels.
    #[arg(long, value_name = "WxH", default_value = "160x120", value_parser = picture::parse_size)]
    size: (u32, u32),
}

impl GalleryArgs {
    fn render(&self, g: &decomp_render::Gallery, cols: usize) -> CliResult<picture::Rendered> {
        let args = picture::PictureArgs {
            svg: self.svg.clone(),
            png: self.png.clone(),
            size: self.size,
            no_names: true,
            draw_brush: false,
            view: picture::ViewArgs::default(),
        };
        args.check()?;
        args.render(g, cols)
    }
}

fn run(cli: Cli) -> CliResult {
    let registry = sets::registry(cli.allow_plugins);
    let registry = &registry;
    match cli.command {
        Command::Decompose(args) => decompose::run(registry, &args),
        Command::Batch(args) => batch::run(registry, &args),
        Command::Stream(args) => stream::run(registry, &args),
        Command::Plot(args) => plot::run(&args),
        Command::Report(args) => report::run(&args),
        Command::Animate(args) => animate::run(registry, &args),
        Command::Sets(SetsCommand::Show { set, picture }) => {
            let s = sets::resolve(registry, &set)?;
            out!("{}", sets::describe(&s));
            let gallery = decomp_render::Gallery::new(&s);
            out!("{}", gallery.table());
            let cols = (gallery.len() as f64).sqrt().ceil() as usize;
            for path in picture.render(&gallery, cols.max(1))?.write()? {
                outln!("picture: {}", error::display(&path));
            }
            Ok(())
        }
        Command::Demo(args) => demo::run(&args),
        Command::Generate(args) => generate::run(registry, &args),
        Command::Eval(args) => eval::run(registry, &args),
        Command::Dmp(command) => dmp::run(&command),
        Command::Learn(args) => learn::run(&args),
        Command::Classify(command) => classify::run(registry, &command),
        Command::Sets(SetsCommand::List) => {
            out!("{}", sets::list()?);
            Ok(())
        }
        Command::Sets(SetsCommand::Convert { set, out }) => {
            eprint!("{}", sets::convert(registry, &set, &out)?);
            Ok(())
        }
        Command::Sets(SetsCommand::Sample { set, samples }) => {
            let s = sets::resolve(registry, &set)?;
            out!("{}", sets::sample(&s, samples)?);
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
