//! `decomp dmp learn`: a DMP set learned from demonstrations, one DMP per file.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use decomp_core::PrimitiveSource;
use primitives_dmp::{DmpConfig, DmpSet, LearnOptions, Learner, Method};

use crate::error::{CliError, CliResult, display};
use crate::input::{ReadArgs, read_demonstration};
use crate::io::{check_writable, out, outln, write_atomic};

/// `decomp dmp` subcommands.
#[derive(Debug, Subcommand)]
pub enum DmpCommand {
    /// Learns one DMP per demonstration and writes them as a set (RON).
    #[command(after_help = "Examples:
  decomp dmp learn a.csv b.csv c.csv --out letters.ron
  decomp dmp learn demos/*.csv --basis 50 --method ridge --precision 0.05 --out mine.ron
  decomp decompose word.csv --set letters.ron
  decomp sets show letters.ron --svg letters.svg
  decomp dmp learn arm-log.csv --movements --out reaches.ron   # one DMP per reach of the log
  decomp decompose arm-log.csv --set reaches.ron               # the log read back as its reaches

Each file holds one stroke; its DMP is named after the file. The set reloads bit for bit.
A pose demonstration (columns qx, qy, qz, qw beside the positions) gives a Cartesian DMP: the
positions' DMP and an orientation DMP on the same phase (docs/algorithm.md, Section 18).")]
    Learn(LearnArgs),
}

/// The movements of `stroke` between its rests, as minjerk-51 reads it with the default options
/// (each movement's ends placed in the rests beside it), named `STEM-1`, `STEM-2`, ...; the
/// whole stroke, named `STEM`, when it has no rest.
fn movements(
    stroke: &decomp_core::Trajectory,
    stem: &str,
) -> Result<Vec<(String, decomp_core::Trajectory)>, String> {
    let set = primitives_minjerk::builtin("minjerk-51").map_err(|e| e.to_string())?;
    let reading = decomp_core::Decomposer::new(&set)
        .and_then(|d| d.decompose(stroke))
        .map_err(|e| e.to_string())?;
    // Runs of movement segments between rests: (first sample, last sample).
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut open: Option<(usize, usize)> = None;
    for s in &reading.segments {
        match (s.is_movement(), &mut open) {
            (true, Some(run)) => run.1 = s.end,
            (true, None) => open = Some((s.start, s.end)),
            (false, _) => runs.extend(open.take()),
        }
    }
    runs.extend(open);
    if runs.len() <= 1 && reading.segments.iter().all(|s| s.is_movement()) {
        return Ok(vec![(stem.to_string(), stroke.clone())]);
    }
    runs.iter()
        .enumerate()
        .map(|(i, &(a, b))| {
            let piece = stroke.part(a..b + 1).map_err(|e| e.to_string())?;
            Ok((format!("{stem}-{}", i + 1), piece))
        })
        .collect()
}

/// `decomp dmp learn` arguments.
#[derive(Debug, Clone, Args)]
pub struct LearnArgs {
    /// Demonstrations, one stroke each (CSV or JSON, as `decompose` reads them).
    #[arg(required = true, value_name = "DEMO")]
    pub inputs: Vec<PathBuf>,
    /// Where to write the set (RON).
    #[arg(long, value_name = "SET.ron")]
    pub out: PathBuf,
    /// Gaussian basis functions per dimension.
    #[arg(long, default_value_t = primitives_dmp::DEFAULT_BASIS)]
    pub basis: usize,
    /// How weights are learned: positions (least squares on the rolled-out positions), ridge or
    /// lwr (regression on the forcing term).
    #[arg(long, default_value = "positions", value_name = "METHOD")]
    pub method: Method,
    /// Regularisation lambda: the normal matrix G becomes G + lambda diag(G) [default: 1e-9 for
    /// positions, 1e-6 for ridge].
    #[arg(long, value_name = "LAMBDA")]
    pub regularization: Option<f64>,
    /// Start every DMP at rest instead of at its demonstration's velocity.
    #[arg(long)]
    pub from_rest: bool,
    /// The set's precision (brush width as a fraction of the drawing area).
    #[arg(long, default_value_t = decomp_core::DEFAULT_PRECISION, value_name = "P")]
    pub precision: f64,
    /// Leaves out (with a warning) demonstrations whose start and end nearly coincide, instead of
    /// stopping at the first.
    #[arg(long)]
    pub skip_closed: bool,
    /// Learns one DMP from each movement between the rests of each demonstration (a log of
    /// reaches with pauses between them), named FILE-1, FILE-2, ...: the movements minjerk-51
    /// reads between the rests, their ends placed inside the rests where the movement fits best.
    #[arg(long)]
    pub movements: bool,
    /// The set's name [default: the output file's stem].
    #[arg(long)]
    pub name: Option<String>,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// Runs `decomp dmp`.
pub fn run(command: &DmpCommand) -> CliResult {
    match command {
        DmpCommand::Learn(args) => learn(args),
    }
}

fn learn(args: &LearnArgs) -> CliResult {
    check_writable(&args.out)?;
    if !(args.precision.is_finite() && args.precision > 0.0) {
        return Err(CliError::input(format!(
            "--precision must be a finite number > 0, got {}",
            args.precision
        )));
    }
    let learner = Learner::with_options(
        DmpConfig::with_basis(args.basis),
        LearnOptions {
            method: args.method,
            regularization: args.regularization,
            start_velocity: !args.from_rest,
            ..LearnOptions::default()
        },
    )
    .map_err(|e| match e {
        // Configuration errors name the parameter, which is the flag of the same name.
        primitives_dmp::Error::Config { .. } => CliError::input(format!("--{e}")),
        e => CliError::input(e.to_string()),
    })?;
    let options = args.read.options()?;
    let mut dmps = Vec::with_capacity(args.inputs.len());
    let mut rows = Vec::with_capacity(args.inputs.len());
    for path in &args.inputs {
        let demo = read_demonstration(path, &options)?;
        crate::input::say_notes(&demo);
        let [stroke] = demo.strokes.as_slice() else {
            return Err(CliError::in_file(
                path,
                format!(
                    "has {} strokes; a DMP is learned from one movement, so give one stroke per file",
                    demo.strokes.len()
                ),
            ));
        };
        let stem = path
            .file_stem()
            .map_or_else(|| demo.label.clone(), |s| s.to_string_lossy().into_owned());
        let pieces = if args.movements {
            movements(stroke, &stem).map_err(|e| CliError::in_file(path, e))?
        } else {
            vec![(stem, stroke.clone())]
        };
        for (name, piece) in pieces {
            if dmps.iter().any(|(n, _)| *n == name) {
                return Err(CliError::in_file(
                    path,
                    format!(
                        "a second demonstration named `{name}`; DMPs are named after their files"
                    ),
                ));
            }
            let learned = match learner.learn(&piece) {
                Err(e @ primitives_dmp::Error::NoChord { .. }) if args.skip_closed => {
                    eprintln!("decomp: skipping {} ({name}): {e}", display(path));
                    continue;
                }
                other => other.map_err(|e| CliError::in_file(path, e))?,
            };
            rows.push((
                name.clone(),
                piece.len(),
                learned.fit,
                learned.orientation_fit,
            ));
            dmps.push((name, learned.dmp));
        }
    }
    if dmps.is_empty() {
        return Err(CliError::input("no demonstration could be learned"));
    }
    let name = args.name.clone().unwrap_or_else(|| {
        args.out
            .file_stem()
            .map_or_else(|| "dmp".into(), |s| s.to_string_lossy().into_owned())
    });
    let set =
        DmpSet::new(name, args.precision, dmps).map_err(|e| CliError::input(e.to_string()))?;
    let cartesian = set
        .dmps()
        .iter()
        .filter(|d| d.orientation().is_some())
        .count();
    write_atomic(&args.out, set.to_ron().as_bytes())?;
    let width = rows.iter().map(|r| r.0.len()).max().unwrap_or(4).max(4);
    let poses = rows.iter().any(|r| r.3.is_some());
    if poses {
        outln!(
            "{:<width$}  samples  max error  rms error  (% of the chord)  max angle  rms angle",
            "name"
        );
    } else {
        outln!(
            "{:<width$}  samples  max error  rms error  (% of the chord)",
            "name"
        );
    }
    for (name, samples, fit, angle) in &rows {
        let line = format!(
            "{name:<width$}  {samples:>7}  {:>8.3} %  {:>7.3} %",
            100.0 * fit.max,
            100.0 * fit.rms
        );
        match angle {
            Some(a) => outln!(
                "{line}                   {:>7.3} deg  {:>5.3} deg",
                a.max.to_degrees(),
                a.rms.to_degrees()
            ),
            None if poses => outln!("{line}                   (no orientation)"),
            None => outln!("{line}"),
        }
    }
    out!(
        "set `{}`: {} DMPs{}, {} basis functions, method {}, precision {} -> {}\n",
        set.name(),
        set.len(),
        if cartesian > 0 {
            format!(" ({cartesian} with orientation)")
        } else {
            String::new()
        },
        args.basis,
        args.method,
        args.precision,
        display(&args.out)
    );
    Ok(())
}
