//! `decomp generate`: synthetic trajectories with known decompositions (Section III-B).

use std::path::PathBuf;

use clap::Args;
use decomp_core::PrimitiveSource;
use decomp_eval::{SyntheticSpec, TRUTH_FILE, TruthEntry, TruthFile, synthetic_case};

use crate::error::{CliError, CliResult, display};
use crate::io::{outln, write_atomic};
use crate::sets::resolve;

/// `decomp generate` arguments.
#[derive(Debug, Clone, Args)]
#[command(after_help = "Examples:
  decomp generate --out synth                      # the paper's test: 100 x 3 minjerk-51 primitives
  decomp generate --out noisy --noise 0.01 --seed 7
  decomp generate --out joints --dim 7              # primitives laid in R^7
  decomp eval synth --strategy paper,refined,optimal")]
pub struct GenerateArgs {
    /// Folder to write `synthetic-NNNN.csv` files and `truth.json` into (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Number of trajectories.
    #[arg(long, default_value_t = 100)]
    pub count: usize,
    /// Series seed: the same seed gives the same files on every machine.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Set to draw primitives from (uniformly).
    #[arg(long, default_value = "minjerk-51", value_name = "NAME|PATH")]
    pub set: String,
    /// Primitives per trajectory.
    #[arg(long, default_value_t = 3)]
    pub parts: usize,
    /// Uniform noise of +-F x the bounding box's longest side per coordinate (0.01 = +-1 %).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "F",
        allow_negative_numbers = true
    )]
    pub noise: f64,
    /// Samples per unit of chord length.
    #[arg(long, default_value_t = 100.0)]
    pub samples_per_unit: f64,
    /// Dimension D of the trajectories (2 to 64): in D >= 3 each planar primitive is laid in a
    /// random plane through its chord in R^D (a joint-space test).
    #[arg(long, default_value_t = 2, value_name = "D")]
    pub dim: usize,
}

/// Runs `decomp generate`.
pub fn run(registry: &primitives_learned::Registry, args: &GenerateArgs) -> CliResult {
    let set = resolve(registry, &args.set)?;
    let spec = SyntheticSpec {
        parts: args.parts,
        noise: args.noise,
        samples_per_unit: args.samples_per_unit,
        dim: args.dim,
        ..SyntheticSpec::default()
    };
    spec.check().map_err(|e| CliError::input(e.to_string()))?;
    // Draw everything first: nothing is written if any case fails.
    let mut cases = Vec::with_capacity(args.count);
    for i in 0..args.count {
        cases.push(
            synthetic_case(&set, &spec, args.seed, i as u64)
                .map_err(|e| CliError::input(e.to_string()))?,
        );
    }
    std::fs::create_dir_all(&args.out)
        .map_err(|e| CliError::runtime(format!("{}: cannot create: {e}", display(&args.out))))?;
    let mut truth = TruthFile {
        spec,
        seed: args.seed,
        set: set.name().to_string(),
        trajectories: Vec::with_capacity(cases.len()),
    };
    for (i, c) in cases.iter().enumerate() {
        let file = format!("synthetic-{i:04}.csv");
        write_atomic(
            &args.out.join(&file),
            decomp_io::write_csv(&c.trajectory).as_bytes(),
        )?;
        truth.trajectories.push(TruthEntry {
            file,
            breakpoints: c.breakpoints.clone(),
            primitives: c
                .primitives
                .iter()
                .map(|&p| set.primitive_name(p).to_string())
                .collect(),
            clean: (spec.noise > 0.0)
                .then(|| (0..c.clean.len()).map(|k| c.clean.coords(k)).collect()),
        });
    }
    let json =
        serde_json::to_string_pretty(&truth).map_err(|e| CliError::runtime(e.to_string()))?;
    write_atomic(&args.out.join(TRUTH_FILE), (json + "\n").as_bytes())?;
    outln!(
        "wrote {} trajectories of {} primitives from {} (seed {}) and {} to {}",
        cases.len(),
        spec.parts,
        set.name(),
        args.seed,
        TRUTH_FILE,
        display(&args.out)
    );
    Ok(())
}
