//! `decomp learn`: a primitive repertoire learned from a corpus of demonstrations.

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use primitives_dmp::DmpConfig;
use primitives_learned::{RepertoireOptions, Round, learn_repertoire};

use crate::error::{CliError, CliResult, display};
use crate::eval::{SplitArgs, load};
use crate::input::ReadArgs;
use crate::io::{check_writable, outln, write_atomic};

/// `decomp learn` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp learn data/uci_chartraj --size 15 --precision 0.05 --out uci15.ron
  decomp learn letters/ --size 10 --dmp --out letters-dmp.ron
  decomp learn data/uci_chartraj --size 15 --precision 0.05 --out uci15.ron --train-fraction 0.5
  decomp eval data/uci_chartraj --sets minjerk-7,uci15.ron --train-fraction 0.5")]
pub struct LearnArgs {
    /// Corpora: folders of CSV files, or `synthetic:N:SEED[:NOISE]` (as `decomp eval` reads them).
    #[arg(required = true, value_name = "DATA")]
    pub data: Vec<String>,
    /// Number of primitives, the straight line included.
    #[arg(long, value_name = "K")]
    pub size: usize,
    /// Where to write the set (RON).
    #[arg(long, value_name = "SET.ron")]
    pub out: PathBuf,
    /// The set's precision (brush width as a fraction of the drawing area).
    #[arg(long, default_value_t = 0.05, value_name = "P")]
    pub precision: f64,
    /// Seed of the clustering.
    #[arg(long, default_value_t = 1, value_name = "S")]
    pub seed: u64,
    /// Write the primitives as DMPs (30 basis functions) learned from the sampled ones.
    #[arg(long)]
    pub dmp: bool,
    /// Leave the straight line out of the set.
    #[arg(long)]
    pub no_straight: bool,
    /// Let every primitive also read its mirror image: a segment and its reflection about the
    /// chord are clustered as one shape, and the set is written with `mirror: true` [default for
    /// 2D corpora, which it reads with fewer segments on every corpus measured; 3D corpora turn
    /// a primitive over by its roll about the chord instead].
    #[arg(long, conflicts_with = "no_mirror")]
    pub mirror: bool,
    /// Learns without mirror images (the default for 3D and joint-space corpora).
    #[arg(long)]
    pub no_mirror: bool,
    /// Precisions of the first readings by the 51-set, as multiples of --precision; the one
    /// whose set reads the corpus with fewest segments is kept.
    #[arg(long, value_delimiter = ',', default_values_t = primitives_learned::FIRST_READINGS, value_name = "F,...")]
    pub first_readings: Vec<f64>,
    /// How segments are resampled into shapes: by normalised time, by normalised arc length, or
    /// both, each giving its candidate sets; the one that reads the corpus with fewest segments
    /// is kept.
    #[arg(long, value_delimiter = ',', default_values_t = primitives_learned::SHAPE_PAIRINGS, value_name = "PAIRING,...",
          value_parser = crate::solve_args::values(&decomp_core::Pairing::ALL, |a| a.as_str(), |a| a.about()))]
    pub pairings: Vec<decomp_core::Pairing>,
    /// Refinement rounds (each reads the corpus once; the round of fewest segments is kept).
    #[arg(long, default_value_t = 16, value_name = "N")]
    pub rounds: usize,
    /// Worker threads (default: one per core); the set is the same for any number.
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    #[command(flatten)]
    pub split: SplitArgs,
    #[command(flatten)]
    pub read: ReadArgs,
}

/// Runs `decomp learn`.
pub fn run(args: &LearnArgs) -> CliResult {
    check_writable(&args.out)?;
    crate::io::threads(args.jobs)?;
    let mut corpus = vec![];
    let read = args.read.options()?;
    for spec in &args.data {
        let data = args.split.part(load(spec, &read)?, true)?;
        // A set learned without some of its corpus would differ silently: refuse instead.
        if let Some(u) = data.unreadable.first() {
            return Err(CliError::input(format!(
                "{}: {} (and {} more unreadable); a corpus is learned from whole",
                crate::error::display(&std::path::Path::new(spec).join(&u.file)),
                u.reason,
                data.unreadable.len() - 1
            )));
        }
        corpus.extend(data.items.into_iter().map(|i| i.trajectory));
    }
    let name = args
        .out
        .file_stem()
        .map_or_else(|| "learned".into(), |s| s.to_string_lossy().into_owned());
    let planar = corpus.first().is_some_and(|t| t.dim() == 2);
    let mirror = args.mirror || (planar && !args.no_mirror);
    let options = RepertoireOptions {
        name,
        size: args.size,
        precision: args.precision,
        seed: args.seed,
        straight: !args.no_straight,
        rounds: args.rounds,
        dmp: args.dmp.then(DmpConfig::default),
        first_readings: args.first_readings.clone(),
        pairings: args.pairings.clone(),
        mirror,
        ..RepertoireOptions::default()
    };
    let readings = &args.first_readings;
    let candidates = readings.len() * args.pairings.len();
    let bar = std::io::stderr().is_terminal().then(|| {
        let b = ProgressBar::new(candidates as u64);
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} candidate {pos}/{len} {elapsed} {msg}")
        {
            b.set_style(style);
        }
        b.set_message(format!("reading {} demonstrations", corpus.len()));
        b
    });
    let report = |r: Round| {
        let scale = readings[r.reading];
        let pairing = args
            .pairings
            .iter()
            .position(|&p| p == r.pairing)
            .unwrap_or(0);
        match &bar {
            Some(b) => {
                b.set_position((r.reading * args.pairings.len() + pairing) as u64);
                b.set_message(format!("round {}: {} segments", r.round, r.segments));
            }
            None => eprintln!(
                "first reading at {scale} x precision, {} shapes, round {}: {} segments",
                r.pairing, r.round, r.segments
            ),
        }
    };
    let learned =
        learn_repertoire(&corpus, &options, &report).map_err(|e| CliError::input(e.to_string()))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    write_atomic(&args.out, learned.spec.to_ron().as_bytes())?;
    let kept = learned.rounds.first().map_or(0, |r| r.reading);
    outln!(
        "{} demonstrations; kept the first reading at {} x precision ({} segments), {} shapes",
        corpus.len(),
        readings[kept],
        learned.fine_segments,
        learned.pairing
    );
    for r in &learned.rounds {
        outln!("round {}: {} segments", r.round, r.segments);
    }
    let best = learned.rounds.iter().map(|r| r.segments).min().unwrap_or(0);
    outln!(
        "set `{}`: {} primitives ({}{}), precision {}, {} segments on the corpus -> {}",
        options.name,
        args.size,
        if args.dmp { "DMPs" } else { "sampled" },
        if mirror { ", with mirror images" } else { "" },
        args.precision,
        best,
        display(&args.out)
    );
    Ok(())
}
